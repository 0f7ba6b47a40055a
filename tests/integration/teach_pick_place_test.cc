// Teaching mode through the whole stack: scenarios/teach_pick_place.yaml records a
// pick-and-place demonstration by gestures in the twin (traces/teach_pick_place.yaml);
// the recorded action is segmented (in process and with `handjog actions segment`)
// and the boundaries are checked against the pauses the trace scripts; the
// recording and its carry segment are played back with `handjog actions play`.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"
#include "hand/trace.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"
#include "teach/action_library.h"
#include "teach/trajectory.h"

namespace handjog {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testing::ChildProcess;

using testing::kRoot;
const std::string kBinary = HANDJOG_BINARY;

// A still interval of the scripted hands (recording time, s).
struct Pause {
  double start = 0.0, end = 0.0;
};

// Where the scripted sphere (the palms' midpoint) is inside linear commandment's
// dead band around the origin captured at `t_start` (the clap that started the
// recording and engaged motion): there the jog commands no motion. The still runs
// strictly between two moving runs, in recording time.
std::vector<Pause> ScriptedPauses(const hand::Trace& trace, double t_start, double t_end,
                                  double half_band_m) {
  std::vector<Pause> pauses;
  bool have_origin = false, seen_motion = false, moving = false;
  Vector3d origin = Vector3d::Zero();
  double still_since = 0.0;
  for (const HandFrame& f : trace.frames) {
    const double t = NsToSeconds(f.timestamp);
    if (t < t_start || t > t_end || !f.both_present()) continue;
    const Vector3d c = 0.5 * (f.left().palm_position + f.right().palm_position);
    if (!have_origin) {
      origin = c;
      have_origin = true;
    }
    const bool now_moving = (c - origin).cwiseAbs().maxCoeff() > half_band_m;
    if (now_moving && !moving && seen_motion) pauses.push_back({still_since - t_start, t - t_start});
    if (!now_moving && moving) still_since = t;
    seen_motion |= now_moving;
    moving = now_moving;
  }
  return pauses;
}

TEST(TeachPickPlace, RecordedByGesturesSegmentsAtItsPauses) {
  const fs::path out = testing::TempDir("");
  scenario::RunOptions o;
  o.out_dir = out.string();
  o.render = false;
  const scenario::ScenarioSpec spec = scenario::LoadScenario(kRoot + "/scenarios/teach_pick_place.yaml");
  const scenario::ScenarioResult r = scenario::RunScenario(spec, o);
  ASSERT_TRUE(r.passed) << r.report.dump(2);

  // the one recording of the run, from the teach log: "t=T s: recorded NAME (N samples)"
  std::string name;
  double t_end = 0.0;
  long samples = 0;
  const std::regex recorded(R"(t=([0-9.]+) s: recorded (\S+) \(([0-9]+) samples\))");
  for (const auto& line : r.report["teach"]) {
    std::smatch m;
    const std::string text = line.get<std::string>();
    if (!std::regex_search(text, m, recorded)) continue;
    ASSERT_TRUE(name.empty()) << "more than one recording: " << text;
    t_end = std::stod(m[1]);
    name = m[2];
    samples = std::stol(m[3]);
  }
  ASSERT_FALSE(name.empty()) << r.report["teach"].dump();
  const fs::path lib_dir = out / spec.name / "actions";
  const teach::ActionLibrary lib(lib_dir.string());
  const teach::Action action = lib.Load(name);
  ASSERT_EQ(static_cast<long>(action.samples.size()), samples);
  EXPECT_EQ(action.source, "gesture");
  // the recording's first sample is the cycle of the starting clap (to a cycle)
  const double t_start = t_end - static_cast<double>(samples - 1) * action.period_s;

  // the pauses the trace scripts, in recording time
  const hand::Trace trace = hand::LoadTraceFile(spec.trace);
  const std::vector<Pause> pauses = ScriptedPauses(trace, t_start, t_end, 0.100);
  ASSERT_EQ(pauses.size(), 2u) << "the trace scripts a grasp pause and a release pause";
  // the gripper closes in the first and opens in the second
  auto gripper_at = [&action](double t) {
    const auto k = static_cast<std::size_t>(std::lround(t / action.period_s));
    return action.samples[std::min(k, action.samples.size() - 1)].gripper;
  };
  EXPECT_EQ(gripper_at(pauses[0].start), 0.0);
  EXPECT_EQ(gripper_at(pauses[0].end), 1.0);
  EXPECT_EQ(gripper_at(pauses[1].start), 1.0);
  EXPECT_EQ(gripper_at(pauses[1].end), 0.0);

  // approach | grasp | carry | release | retreat: cut at each pause's start and end
  const teach::Segmentation seg = teach::Segment(action);
  ASSERT_GE(seg.pieces.size(), 3u);
  ASSERT_LE(seg.pieces.size(), 5u);
  ASSERT_EQ(seg.pieces.size(), 5u);
  const double want[4] = {pauses[0].start, pauses[0].end, pauses[1].start, pauses[1].end};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(seg.boundaries_s[i], want[i], 0.2) << "boundary " << i + 1;
  const teach::Action grasp = teach::PieceOf(action, seg.pieces[1], 2);
  const teach::Action release = teach::PieceOf(action, seg.pieces[3], 4);
  EXPECT_EQ(grasp.samples.front().gripper, 0.0);
  EXPECT_EQ(grasp.samples.back().gripper, 1.0);
  EXPECT_EQ(release.samples.front().gripper, 1.0);
  EXPECT_EQ(release.samples.back().gripper, 0.0);
  std::printf("[ figures ] recorded %s: %ld samples, %.3f s (trace %.3f .. %.3f s)\n",
              name.c_str(), samples, action.duration_s(), t_start, t_end);
  for (int i = 0; i < 4; ++i)
    std::printf("[ figures ] boundary %d at %.3f s, scripted pause %s at %.3f s: off by %+.3f s\n",
                i + 1, seg.boundaries_s[i], i % 2 == 0 ? "start" : "end  ", want[i],
                seg.boundaries_s[i] - want[i]);

  // the command line gives the same cuts and saves the five pieces
  ChildProcess cli(kBinary, {"actions", "--library", lib_dir.string(), "segment", name});
  cli.Wait(Clock::now() + std::chrono::seconds(60));
  ASSERT_EQ(cli.exit_code(), 0) << cli.output();
  char expect_line[160];
  std::snprintf(expect_line, sizeof expect_line, "%s: 5 segment(s), boundaries at %.3f %.3f %.3f %.3f s",
                name.c_str(), seg.boundaries_s[0], seg.boundaries_s[1], seg.boundaries_s[2],
                seg.boundaries_s[3]);
  EXPECT_NE(cli.output().find(expect_line), std::string::npos) << cli.output();
  std::size_t pieces_samples = 0;
  for (int k = 1; k <= 5; ++k) {
    const teach::Action piece = lib.Load(name + "_seg" + std::to_string(k));
    pieces_samples += piece.samples.size();
    EXPECT_EQ(piece.samples.front().q, action.samples[seg.pieces[k - 1].begin].q);
  }
  EXPECT_EQ(pieces_samples, action.samples.size() + 4);   // neighbours share a boundary sample

  // played back through the cell's safety filter on the twin: inside the limits and
  // on the recorded path
  for (const std::string& play : {name, name + "_seg3"}) {
    const fs::path play_out = out / ("play_" + play);
    ChildProcess p(kBinary, {"actions", "--library", lib_dir.string(), "play", play, "--out",
                             play_out.string()});
    p.Wait(Clock::now() + std::chrono::seconds(120));
    ASSERT_EQ(p.exit_code(), 0) << p.output();
    const nlohmann::json j = testing::ReadJson(play_out / "play.json");
    EXPECT_TRUE(j["inside_limits"].get<bool>()) << j.dump();
    EXPECT_GT(j["min_wall_distance_mm"].get<double>(), 0.0);
    EXPECT_LT(j["joint_excess_rad"].get<double>(), 0.0);
    EXPECT_LE(j["peak_tcp_speed_mm_s"].get<double>(), 255.0);
    EXPECT_EQ(j["limited_cycles"].get<long>(), 0);
    EXPECT_LT(j["tcp_rms_mm"].get<double>(), 1.0);
    std::printf("[ figures ] actions play %s: exit 0, tcp rms %.3f mm (max %.3f), closest wall "
                "%s %.1f mm, peak %.1f mm/s, %ld of %ld cycles held back\n",
                play.c_str(), j["tcp_rms_mm"].get<double>(), j["tcp_max_mm"].get<double>(),
                j["nearest_wall"].get<std::string>().c_str(), j["min_wall_distance_mm"].get<double>(),
                j["peak_tcp_speed_mm_s"].get<double>(), j["limited_cycles"].get<long>(),
                j["cycles"].get<long>());
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace handjog
