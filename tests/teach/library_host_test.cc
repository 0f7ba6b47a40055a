// LibraryHost: the teaching mode between cycles, on a real library directory and a
// TeachCycle driven by hand: recordings saved under the clock's date and time,
// playbacks started, renames, deletes and builds by the menu's requests, every
// failure a log line.

#include "teach/library_host.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "teach_fixture.h"

namespace handjog::teach {
namespace {

using testing::Cell;
using testing::Deg;
using testing::Home;
using testing::Robot;
using testing::ScratchDir;

// 2026-01-01T00:00:00 UTC
constexpr std::int64_t kEpoch = 1767225600;

TeachRequest Ask(TeachAction action, int index = -1) { return {action, index}; }

class LibraryHostTest : public ::testing::Test {
 protected:
  LibraryHostTest() : library_(ScratchDir()) {
    cycle_.Configure(Robot(), Cell(), 0.004, 10.0);
    LibraryHostConfig c;
    c.robot = Robot();
    c.safety = Cell();
    c.period_s = 0.004;
    c.cell = "lab_cell";
    c.epoch_unix_s = kEpoch;
    host_ = std::make_unique<LibraryHost>(&cycle_, &library_, c);
  }

  // one control cycle's teach part with the filter's command at `q`
  void Cycle(const TeachRequest& ask, bool clap, const Vector6d& q) {
    MotionRequest request;
    cycle_.BeforeFilter(ask, clap, false, q, &request);
    JointCommand c;
    c.position = q;
    cycle_.AfterFilter(c, q);
  }
  // records the poses of `samples`: Record, a clap with the first, ..., a clap
  void Record(const std::vector<ActionSample>& samples) {
    Cycle(Ask(TeachAction::kRecord), false, samples.front().q);
    for (std::size_t k = 0; k < samples.size(); ++k) Cycle({}, k == 0, samples[k].q);
    Cycle({}, true, samples.back().q);
  }
  // a smooth move of joint 1 by `deg` from home, inside every limit of the cell
  static std::vector<ActionSample> Move(double deg) {
    return JointBlend(Robot(), Home(), Home() + Deg(deg, 0, 0, 0, 0, 0), 0.0,
                      PlanningLimits(Robot(), Cell()), 0.004);
  }
  // saves Move(deg) as `name`, taught on `hash`, and refreshes the list
  void Store(const std::string& name, double deg, std::uint64_t hash = Robot().hash()) {
    Action a;
    a.name = name;
    a.created = "2026-01-01T00:00:00";
    a.source = "test";
    a.robot_hash = hash;
    a.cell = "lab_cell";
    a.samples = Move(deg);
    library_.Save(a);
    library_.Refresh();
  }

  TeachCycle cycle_;
  ActionLibrary library_;
  std::unique_ptr<LibraryHost> host_;
};

TEST_F(LibraryHostTest, ARecordingIsSavedUnderTheClocksDateAndTime) {
  const std::vector<ActionSample> move = Move(10.0);
  Record(move);
  ASSERT_TRUE(cycle_.status().recorded);
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(6.25)),
            "t=6.250 s: recorded 2026-01-01_00-00-06 (" + std::to_string(move.size()) +
                " samples)");
  const Action a = library_.Load("2026-01-01_00-00-06");
  EXPECT_EQ(a.created, "2026-01-01T00:00:06");
  EXPECT_EQ(a.source, "gesture");
  EXPECT_EQ(a.cell, "lab_cell");
  EXPECT_EQ(a.robot_hash, Robot().hash());
  ASSERT_EQ(a.samples.size(), move.size());
  // the file keeps 9 significant digits of each joint (%.9g, action.cc): within half
  // a unit of the 9th digit, at most 5e-9 relative (plus the parse's last bit)
  for (std::size_t k = 0; k < move.size(); ++k)
    for (int j = 0; j < kNumJoints; ++j)
      EXPECT_NEAR(a.samples[k].q[j], move[k].q[j], 5.1e-9 * std::abs(move[k].q[j])) << k << " " << j;
  // a second one in the same second takes the next free name
  const std::vector<ActionSample> back = Move(-10.0);
  Record(back);
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(6.9)),
            "t=6.900 s: recorded 2026-01-01_00-00-06_2 (" + std::to_string(back.size()) +
                " samples)");
  EXPECT_EQ(host_->recorded(), (std::vector<std::string>{"2026-01-01_00-00-06",
                                                         "2026-01-01_00-00-06_2"}));
  // the menu's list shows both
  ASSERT_EQ(host_->catalog().size(), 2);
  EXPECT_STREQ(host_->catalog().name(1), "2026-01-01_00-00-06_2");
  EXPECT_EQ(host_->log().size(), 2u);
}

TEST_F(LibraryHostTest, AOneSampleRecordingIsDropped) {
  Cycle(Ask(TeachAction::kRecord), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(1.0)), "t=1.000 s: record armed: the next clap starts it");
  Cycle({}, true, Home());
  Cycle({}, true, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(1.008)), "t=1.008 s: recording too short, dropped");
  EXPECT_EQ(library_.size(), 0);
}

TEST_F(LibraryHostTest, PlayStartsTheChosenActionOnTheCycle) {
  Record(Move(10.0));
  host_->AfterCycle(SecondsToNs(2.0));
  Cycle(Ask(TeachAction::kPlay, 0), false, Home() + Deg(10.0, 0, 0, 0, 0, 0));
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(3.0)), "t=3.000 s: playing 2026-01-01_00-00-02");
  EXPECT_TRUE(cycle_.player().active());
  // from where the last cycle's reference is: the recording's end, back to its start
  EXPECT_GT(cycle_.player().approach_samples(), 10u);
  EXPECT_EQ(cycle_.player().plan().front().q, Home() + Deg(10.0, 0, 0, 0, 0, 0));
}

TEST_F(LibraryHostTest, AnActionOfAnotherRobotIsNotPlayed) {
  Store("foreign", 5.0, Robot().hash() + 1);
  Cycle(Ask(TeachAction::kPlay, 0), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(0.5)),
            "t=0.500 s: not playing foreign: taught on another robot model");
  EXPECT_FALSE(cycle_.player().active());
}

TEST_F(LibraryHostTest, RenameTakesTheLeastFreeNumberAndDeleteRemoves) {
  for (const char* n : {"wave", "wave_renamed_1", "wave_renamed_3"}) Store(n, 5.0);
  // list order: wave, wave_renamed_1, wave_renamed_3
  Cycle(Ask(TeachAction::kRename, 0), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(1.0)), "t=1.000 s: renamed wave -> wave_renamed_2");
  EXPECT_FALSE(library_.Exists("wave"));
  ASSERT_EQ(library_.size(), 3);
  EXPECT_STREQ(host_->catalog().name(1), "wave_renamed_2");
  Cycle(Ask(TeachAction::kDelete, 2), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(2.0)), "t=2.000 s: deleted wave_renamed_3");
  EXPECT_EQ(library_.names(), (std::vector<std::string>{"wave_renamed_1", "wave_renamed_2"}));
}

TEST_F(LibraryHostTest, BuildComposesRestsAndSavesAValidatedAction) {
  Store("out", 10.0);
  Cycle(Ask(TeachAction::kBuildDone), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(0.1)), "t=0.100 s: build: nothing chosen, nothing saved");
  Cycle(Ask(TeachAction::kBuildStart), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(1.0)), "t=1.000 s: build started");
  Cycle(Ask(TeachAction::kBuildAdd, 0), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(1.5)), "t=1.500 s: build: + out");
  Cycle(Ask(TeachAction::kBuildRest), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(2.0)), "t=2.000 s: build: + rest 1 s");
  Cycle(Ask(TeachAction::kBuildAdd, 0), false, Home());
  host_->AfterCycle(SecondsToNs(2.5));
  Cycle(Ask(TeachAction::kBuildDone), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(12.0)), "t=12.000 s: built build_2026-01-01_00-00-12");
  const Action built = library_.Load("build_2026-01-01_00-00-12");
  EXPECT_EQ(built.source, "build: gestures");
  EXPECT_EQ(built.robot_hash, Robot().hash());
  EXPECT_EQ(built.cell, "lab_cell");
  // out, 1 s at its end, the blend back to its start, out again
  const Action same = Compose({{"out", 1, 0.0}, {"", 1, 1.0}, {"out", 1, 0.0}},
                              [&](const std::string& n) { return library_.Load(n); }, Robot(),
                              PlanningLimits(Robot(), Cell()), 0.004);
  ASSERT_EQ(built.samples.size(), same.samples.size());
  EXPECT_EQ(built.samples.back().q, same.samples.back().q);
  EXPECT_TRUE(ValidateAction(built, Robot(), Cell()).empty());
}

TEST_F(LibraryHostTest, AFailureIsALogLineNeverAThrow) {
  Cycle(Ask(TeachAction::kPlay, 5), false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(1.0)), "teach: no action at list index 5");
  EXPECT_EQ(host_->log(), (std::vector<std::string>{"teach: no action at list index 5"}));
  // nothing asked: nothing done, nothing logged
  Cycle({}, false, Home());
  EXPECT_EQ(host_->AfterCycle(SecondsToNs(1.004)), "");
  EXPECT_EQ(host_->log().size(), 1u);
}

}  // namespace
}  // namespace handjog::teach
