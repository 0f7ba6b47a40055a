#include "stack/teach_host.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.h"

namespace handjog::stack {

using teleop::TeachAction;

TeachHost::TeachHost(ControlStack* stack, teach::ActionLibrary* library, std::string cell,
                     std::int64_t epoch_unix_s)
    : stack_(stack), library_(library), cell_(std::move(cell)), epoch_(epoch_unix_s),
      catalog_(library) {
  library_->Refresh();
  stack_->SetActionCatalog(&catalog_);
}

std::string TeachHost::Stamp(TimeNs now) const {
  return teach::NameFromTime(epoch_ + static_cast<std::int64_t>(std::floor(NsToSeconds(now))));
}

std::string TeachHost::FreeName(const std::string& base) const {
  if (!library_->Exists(base)) return base;
  for (int n = 2;; ++n) {
    const std::string c = base + "_" + std::to_string(n);
    if (!library_->Exists(c)) return c;
  }
}

std::string TeachHost::AfterStep(const StepResult& r, TimeNs now) {
  std::string what;
  try {
    what = Handle(r, now);
  } catch (const std::exception& e) {
    what = std::string("teach: ") + e.what();
  }
  if (!what.empty()) log_.push_back(what);
  return what;
}

std::string TeachHost::Handle(const StepResult& r, TimeNs now) {
  const double t = NsToSeconds(now);
  char at[32];
  std::snprintf(at, sizeof at, "t=%.3f s: ", t);
  // a recording ended: save it
  if (r.teach_status.recorded) {
    teach::Action a = stack_->TakeRecording();
    if (a.samples.size() < 2) return std::string(at) + "recording too short, dropped";
    a.name = FreeName(Stamp(now));
    a.created = teach::IsoFromTime(epoch_ + static_cast<std::int64_t>(std::floor(t)));
    a.source = "gesture";
    a.robot_hash = stack_->config().robot.hash();
    a.cell = cell_;
    library_->Save(a);
    library_->Refresh();
    recorded_.push_back(a.name);
    return std::string(at) + "recorded " + a.name + " (" + std::to_string(a.samples.size()) +
           " samples)";
  }
  const teleop::TeachRequest& ask = r.teach;
  auto chosen = [&]() -> std::string {
    if (ask.index < 0 || ask.index >= library_->size())
      throw InputError("no action at list index " + std::to_string(ask.index));
    return library_->name(ask.index);
  };
  switch (ask.action) {
    case TeachAction::kRecord:
      return std::string(at) + "record armed: the next clap starts it";
    case TeachAction::kPlay: {
      const std::string name = chosen();
      const teach::Action a = library_->Load(name);
      if (a.robot_hash != stack_->config().robot.hash())
        return std::string(at) + "not playing " + name + ": taught on another robot model";
      stack_->StartPlayback(a);
      return std::string(at) + "playing " + name;
    }
    case TeachAction::kRename: {
      const std::string name = chosen();
      std::string base = name.substr(0, std::min<std::size_t>(name.size(), 48)) + "_renamed_";
      int n = 1;
      while (library_->Exists(base + std::to_string(n))) ++n;
      library_->Rename(name, base + std::to_string(n));
      library_->Refresh();
      return std::string(at) + "renamed " + name + " -> " + base + std::to_string(n);
    }
    case TeachAction::kDelete: {
      const std::string name = chosen();
      library_->Delete(name);
      library_->Refresh();
      return std::string(at) + "deleted " + name;
    }
    case TeachAction::kBuildStart:
      build_.clear();
      return std::string(at) + "build started";
    case TeachAction::kBuildAdd: {
      teach::BuildItem it;
      it.name = chosen();
      build_.push_back(it);
      return std::string(at) + "build: + " + it.name;
    }
    case TeachAction::kBuildRest: {
      teach::BuildItem it;
      it.rest_s = 1.0;
      build_.push_back(it);
      return std::string(at) + "build: + rest 1 s";
    }
    case TeachAction::kBuildDone: {
      if (build_.empty()) return std::string(at) + "build: nothing chosen, nothing saved";
      const StackConfig& c = stack_->config();
      teach::Action a = teach::Compose(
          build_, [this](const std::string& n) { return library_->Load(n); }, c.robot,
          teach::PlanningLimits(c.robot, c.safety), c.period_s);
      build_.clear();
      const std::vector<std::string> problems = teach::ValidateAction(a, c.robot, c.safety);
      if (!problems.empty()) return std::string(at) + "build refused: " + problems.front();
      a.name = FreeName("build_" + Stamp(now));
      a.created = teach::IsoFromTime(epoch_ + static_cast<std::int64_t>(std::floor(t)));
      a.source = "build: gestures";
      a.robot_hash = c.robot.hash();
      a.cell = cell_;
      library_->Save(a);
      library_->Refresh();
      return std::string(at) + "built " + a.name;
    }
    case TeachAction::kNone: break;
  }
  if (r.teach_status.play_done) return std::string(at) + "playback ended";
  return "";
}

}  // namespace handjog::stack
