#include "scenario/monitors_teach.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "config/yaml_reader.h"
#include "core/errors.h"

namespace handjog::scenario {
namespace {

using config::YamlFields;
using config::YamlReader;

Vector3d Site(const backend::SimBackend& sim, int site) {
  const double* x = sim.data()->site_xpos + 3 * site;
  return {x[0], x[1], x[2]};
}

int TcpSite(const backend::SimBackend& sim, const std::string& file, int line) {
  const int id = mj_name2id(sim.model(), mjOBJ_SITE, "tcp");
  if (id < 0) throw InputError(file, line, "the cell has no site 'tcp'");
  return id;
}

std::string Fmt(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

class TeachReplay final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double max_rms_mm = 1.0;
    double min_record_s = 1.0;
    int recording = 1;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f(r, e.params, e.kind, {"max_rms_mm", "min_record_s", "recording"}, {}, e.line);
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("max_rms_mm")) s.max_rms_mm = r.Positive(*n, "max_rms_mm");
    if (const YAML::Node* n = f.Find("min_record_s")) s.min_record_s = r.NonNegative(*n, "min_record_s");
    if (const YAML::Node* n = f.Find("recording")) s.recording = r.Integer(*n, "recording", 1, 1000);
    return s;
  }
  TeachReplay(const Spec& s, const MonitorContext& c)
      : spec_(s), site_(TcpSite(c.sim, c.file, s.line)) {}

  void OnCycle(TimeNs, const stack::StepResult& step, const backend::SimBackend& twin) override {
    const teach::TeachStatus& t = step.teach_status;
    // the chosen recording: the twin's TCP at each recorded sample
    if (t.recording || t.recorded) {
      if (!in_recording_) {
        in_recording_ = true;
        ++recordings_;
        if (recordings_ == spec_.recording) rec_.clear();
      }
      if (recordings_ == spec_.recording &&
          static_cast<std::size_t>(t.record_samples) == rec_.size() + 1)
        rec_.push_back(Site(twin, site_));
    }
    if (!t.recording) in_recording_ = false;
    // the first playback after it: the twin's TCP at each played sample
    if (recordings_ >= spec_.recording && !rec_.empty() && !play_finished_) {
      if (t.play_sample >= 0) {
        playing_ = true;
        const auto k = static_cast<std::size_t>(t.play_sample);
        if (k == play_.size()) play_.push_back(Site(twin, site_));
      }
      if (playing_ && (t.play_done || t.play_sample < 0)) play_finished_ = true;
    }
  }

  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "teach_replay";
    r.unit = "mm";
    r.limit = spec_.max_rms_mm;
    // the playback commands every recorded sample but the last (it is where it ends)
    const std::size_t n = std::min(rec_.size(), play_.size());
    double sum = 0.0, worst = 0.0, path = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double e = (rec_[k] - play_[k]).norm();
      sum += e * e;
      worst = std::max(worst, e);
      if (k > 0) path += (rec_[k] - rec_[k - 1]).norm();
    }
    r.measured = n ? std::sqrt(sum / static_cast<double>(n)) * 1e3 : 0.0;
    const double record_s = static_cast<double>(rec_.size()) * 0.004;
    const bool covered = !rec_.empty() && play_.size() + 1 >= rec_.size();
    r.passed = covered && record_s >= spec_.min_record_s && r.measured <= r.limit;
    if (rec_.empty())
      r.detail = "no recording " + std::to_string(spec_.recording) + " was made";
    else if (play_.empty())
      r.detail = "the recording (" + std::to_string(rec_.size()) + " samples) was never played";
    else
      r.detail = "recorded " + std::to_string(rec_.size()) + " samples (" + Fmt(path * 1e3, 1) +
                 " mm of TCP path), replayed " + std::to_string(play_.size()) + ": rms " +
                 Fmt(r.measured, 4) + " mm, max " + Fmt(worst * 1e3, 4) + " mm" +
                 (covered ? "" : " (the playback stopped early)") +
                 (record_s >= spec_.min_record_s ? "" : " (recording shorter than min_record_s)");
    r.figures = {{"recorded_samples", static_cast<double>(rec_.size())},
                 {"played_samples", static_cast<double>(play_.size())},
                 {"tcp_path_mm", path * 1e3},
                 {"max_mm", worst * 1e3}};
    return r;
  }

 private:
  Spec spec_;
  int site_;
  bool in_recording_ = false;
  int recordings_ = 0;
  std::vector<Vector3d> rec_, play_;
  bool playing_ = false, play_finished_ = false;
};

class TeachPlayComplete final : public Monitor {
 public:
  struct Spec {
    int line = 0;
    double min_played_s = 1.0;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f(r, e.params, e.kind, {"min_played_s"}, {}, e.line);
    Spec s;
    s.line = e.line;
    if (const YAML::Node* n = f.Find("min_played_s")) s.min_played_s = r.NonNegative(*n, "min_played_s");
    return s;
  }
  TeachPlayComplete(const Spec& s, const MonitorContext&) : spec_(s) {}
  void OnCycle(TimeNs, const stack::StepResult& step, const backend::SimBackend&) override {
    const teach::TeachStatus& t = step.teach_status;
    if (t.play_sample >= 0) {
      ++cycles_;
      last_sample_ = t.play_sample;
    }
    // a playback that ends by itself holds no request left: it was not stopped
    if (t.play_done && cycles_ > 0) {
      done_ = true;
      best_s_ = std::max(best_s_, static_cast<double>(cycles_) * 0.004);
      completed_ += !t.play_stopped && last_sample_ + 1 == cycles_ ? 1 : 0;
      cycles_ = 0;
    }
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r;
    r.name = "teach_play_complete";
    r.unit = "s";
    r.measured = best_s_;
    r.limit = spec_.min_played_s;
    r.passed = done_ && completed_ > 0 && best_s_ >= spec_.min_played_s;
    r.detail = done_ ? std::to_string(completed_) + " playback(s) ran to the end, the longest " +
                           Fmt(best_s_, 3) + " s"
                     : "no playback ended";
    return r;
  }

 private:
  Spec spec_;
  long cycles_ = 0;
  long last_sample_ = -1;
  int completed_ = 0;
  bool done_ = false;
  double best_s_ = 0.0;
};

}  // namespace

void ValidateTeachReplay(const ExpectationSpec& e, const std::string& file) {
  (void)TeachReplay::Parse(YamlReader(file), e);
}
std::unique_ptr<Monitor> MakeTeachReplay(const ExpectationSpec& e, const MonitorContext& c) {
  return std::make_unique<TeachReplay>(TeachReplay::Parse(YamlReader(c.file), e), c);
}
void ValidateTeachPlayComplete(const ExpectationSpec& e, const std::string& file) {
  (void)TeachPlayComplete::Parse(YamlReader(file), e);
}
std::unique_ptr<Monitor> MakeTeachPlayComplete(const ExpectationSpec& e, const MonitorContext& c) {
  return std::make_unique<TeachPlayComplete>(TeachPlayComplete::Parse(YamlReader(c.file), e), c);
}

}  // namespace handjog::scenario
