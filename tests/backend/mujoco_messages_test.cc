// MuJoCo's warnings through handjog's handlers: a twin keeps what MuJoCo said while
// it stepped, on whatever thread; anything else is one line on stderr; never a
// MUJOCO_LOG.TXT in the current directory.

#include "backend/sim/mujoco_messages.h"

#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "backend/sim/sim_backend.h"
#include "common/files.h"

namespace handjog::backend {
namespace {

namespace fs = std::filesystem;

const std::string kFullCell =
    ::handjog::testing::kRoot + "/tests/fixtures/contact_buffer_full.xml";
// what MuJoCo 2.2.2 says about that cell, at t = 0 (the reset's forward pass)
const std::string kFullText =
    "Pre-allocated contact buffer is full. Increase nconmax above 2. Time = 0.0000.";

// each test runs in an empty folder of its own, so a MUJOCO_LOG.TXT would show
class MujocoMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    InstallMujocoHandlers();
    old_cwd_ = fs::current_path();
    dir_ = ::handjog::testing::TempDir("");
    fs::current_path(dir_);
  }
  void TearDown() override {
    EXPECT_FALSE(fs::exists(dir_ / "MUJOCO_LOG.TXT"));
    fs::current_path(old_cwd_);
    fs::remove_all(dir_);
  }

  fs::path old_cwd_, dir_;
};

TEST(MujocoWarnings, KeepsTextsInOrderAndJoinsThem) {
  MujocoWarnings w;
  EXPECT_EQ(w.Joined(), "");
  w.Add("first");
  w.Add("second");
  EXPECT_EQ(w.size(), 2);
  EXPECT_EQ(std::string(w.text(0)), "first");
  EXPECT_EQ(std::string(w.text(1)), "second");
  EXPECT_EQ(w.Joined(), "first; second");
  w.Clear();
  EXPECT_EQ(w.size(), 0);
  EXPECT_EQ(w.Joined(), "");
}

TEST(MujocoWarnings, CutsALongText) {
  MujocoWarnings w;
  const std::string long_text(300, 'x');
  w.Add(long_text.c_str());
  EXPECT_EQ(std::string(w.text(0)), std::string(MujocoWarnings::kMaxChars, 'x'));
}

TEST(MujocoWarnings, CountsWhatIsPastItsCapacity) {
  MujocoWarnings w;
  for (int i = 0; i < MujocoWarnings::kCapacity + 2; ++i) w.Add(std::to_string(i).c_str());
  EXPECT_EQ(w.size(), MujocoWarnings::kCapacity);
  EXPECT_EQ(w.dropped(), 2);
  EXPECT_EQ(w.Joined(), "0; 1; 2; 3; 4; 5; 6; 7; 2 more");
}

TEST_F(MujocoMessages, ACaptureKeepsItsThreadsWarningsAndNests) {
  MujocoWarnings outer, inner;
  ::testing::internal::CaptureStderr();
  {
    const WarningCapture a(&outer);
    mju_warning("one");
    {
      const WarningCapture b(&inner);
      mju_warning("two");
    }
    mju_warning("three");
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(outer.Joined(), "one; three");
  EXPECT_EQ(inner.Joined(), "two");
}

TEST_F(MujocoMessages, AWarningOutsideACaptureIsOneLineOnStderr) {
  ::testing::internal::CaptureStderr();
  mju_warning("nobody's");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "handjog: MuJoCo warning: nobody's\n");
}

TEST_F(MujocoMessages, ATwinKeepsWhatMujocoSaidWhileItStepped) {
  ::testing::internal::CaptureStderr();
  std::unique_ptr<SimBackend> sim = SimBackend::Load(kFullCell);
  sim->Reset(Vector6d::Zero());
  // MuJoCo says it once per kind; every collision pass counts
  for (int i = 0; i < 10; ++i) sim->Step();
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(sim->warnings().size(), 1);
  EXPECT_EQ(sim->warnings().Joined(), kFullText);
  EXPECT_EQ(sim->warning_count(), 11);  // the reset's forward pass + 10 steps
  // a reset forgets, then the reset's own forward pass warns again
  sim->Reset(Vector6d::Zero());
  EXPECT_EQ(sim->warnings().Joined(), kFullText);
  EXPECT_EQ(sim->warning_count(), 1);
}

TEST_F(MujocoMessages, TwinsOnTwoThreadsKeepTheirOwn) {
  const MjModelPtr model = LoadMjcf(kFullCell);
  std::unique_ptr<SimBackend> a = SimBackend::Share(model.get(), kFullCell);
  std::unique_ptr<SimBackend> b = SimBackend::Share(model.get(), kFullCell);
  MujocoWarnings main_thread;
  ::testing::internal::CaptureStderr();
  {
    const WarningCapture here(&main_thread);
    // both reset and step on threads of their own
    auto run = [](SimBackend* sim, int steps) {
      sim->Reset(Vector6d::Zero());
      for (int i = 0; i < steps; ++i) sim->Step();
    };
    std::thread ta(run, a.get(), 200);
    std::thread tb(run, b.get(), 300);
    ta.join();
    tb.join();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(main_thread.size(), 0);
  EXPECT_EQ(a->warnings().Joined(), kFullText);
  EXPECT_EQ(b->warnings().Joined(), kFullText);
  // and each count is its own twin's: that of the same run alone on this thread
  // (MuJoCo counts the collision passes that overflow, fewer once the crate settles)
  auto alone = [&model](int steps) {
    std::unique_ptr<SimBackend> sim = SimBackend::Share(model.get(), kFullCell);
    sim->Reset(Vector6d::Zero());
    for (int i = 0; i < steps; ++i) sim->Step();
    return sim->warning_count();
  };
  EXPECT_EQ(a->warning_count(), alone(200));
  EXPECT_EQ(b->warning_count(), alone(300));
  EXPECT_NE(a->warning_count(), b->warning_count());
}

}  // namespace
}  // namespace handjog::backend
