#include "teach/library_host.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <utility>

#include "core/errors.h"

namespace handjog::teach {

LibraryHost::LibraryHost(TeachCycle* cycle, ActionLibrary* library, LibraryHostConfig config)
    : cycle_(cycle), library_(library), config_(std::move(config)), catalog_(library) {
  library_->Refresh();
}

std::string LibraryHost::Stamp(TimeNs now) const {
  return NameFromTime(config_.epoch_unix_s +
                      static_cast<std::int64_t>(std::floor(NsToSeconds(now))));
}

std::string LibraryHost::Created(TimeNs now) const {
  return IsoFromTime(config_.epoch_unix_s +
                     static_cast<std::int64_t>(std::floor(NsToSeconds(now))));
}

std::string LibraryHost::FreeName(const std::string& base) const {
  if (!library_->Exists(base)) return base;
  for (int n = 2;; ++n) {
    const std::string c = base + "_" + std::to_string(n);
    if (!library_->Exists(c)) return c;
  }
}

std::string LibraryHost::AfterCycle(TimeNs now) {
  std::string what;
  try {
    what = Handle(now);
  } catch (const std::exception& e) {
    what = std::string("teach: ") + e.what();
  }
  if (!what.empty()) log_.push_back(what);
  return what;
}

void LibraryHost::SaveNew(Action* a, const std::string& base, const char* source, TimeNs now) {
  a->name = FreeName(base);
  a->created = Created(now);
  a->source = source;
  a->robot_hash = config_.robot.hash();
  a->cell = config_.cell;
  library_->Save(*a);
  library_->Refresh();
}

std::string LibraryHost::Handle(TimeNs now) {
  const TeachStatus& status = cycle_->status();
  char at_text[32];
  std::snprintf(at_text, sizeof at_text, "t=%.3f s: ", NsToSeconds(now));
  const std::string at = at_text;
  // a recording ended: save it
  if (status.recorded) {
    Action a = cycle_->TakeRecording();
    if (a.samples.size() < 2) return at + "recording too short, dropped";
    SaveNew(&a, Stamp(now), "gesture", now);
    recorded_.push_back(a.name);
    return at + "recorded " + a.name + " (" + std::to_string(a.samples.size()) + " samples)";
  }
  const TeachRequest& ask = status.request;
  auto chosen = [&]() -> std::string {
    if (ask.index < 0 || ask.index >= library_->size())
      throw InputError("no action at list index " + std::to_string(ask.index));
    return library_->name(ask.index);
  };
  switch (ask.action) {
    case TeachAction::kRecord:
      return at + "record armed: the next clap starts it";
    case TeachAction::kPlay: {
      const std::string name = chosen();
      const Action a = library_->Load(name);
      if (a.robot_hash != config_.robot.hash())
        return at + "not playing " + name + ": taught on another robot model";
      cycle_->StartPlayback(a);
      return at + "playing " + name;
    }
    case TeachAction::kRename: {
      const std::string name = chosen();
      const std::string base = name.substr(0, std::min<std::size_t>(name.size(), 48)) + "_renamed_";
      int n = 1;
      while (library_->Exists(base + std::to_string(n))) ++n;
      library_->Rename(name, base + std::to_string(n));
      library_->Refresh();
      return at + "renamed " + name + " -> " + base + std::to_string(n);
    }
    case TeachAction::kDelete: {
      const std::string name = chosen();
      library_->Delete(name);
      library_->Refresh();
      return at + "deleted " + name;
    }
    case TeachAction::kBuildStart:
      build_.clear();
      return at + "build started";
    case TeachAction::kBuildAdd: {
      BuildItem it;
      it.name = chosen();
      build_.push_back(it);
      return at + "build: + " + it.name;
    }
    case TeachAction::kBuildRest: {
      BuildItem it;
      it.rest_s = 1.0;
      build_.push_back(it);
      return at + "build: + rest 1 s";
    }
    case TeachAction::kBuildDone: {
      if (build_.empty()) return at + "build: nothing chosen, nothing saved";
      Action a = Compose(
          build_, [this](const std::string& n) { return library_->Load(n); }, config_.robot,
          PlanningLimits(config_.robot, config_.safety), config_.period_s);
      build_.clear();
      const std::vector<std::string> problems = ValidateAction(a, config_.robot, config_.safety);
      if (!problems.empty()) return at + "build refused: " + problems.front();
      SaveNew(&a, "build_" + Stamp(now), "build: gestures", now);
      return at + "built " + a.name;
    }
    case TeachAction::kNone: break;
  }
  if (status.play_done) return at + "playback ended";
  return "";
}

}  // namespace handjog::teach
