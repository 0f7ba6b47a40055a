// `handjog run --backend egm:...` through the real binary against a fake EGM
// controller in this process (tests/common/fake_egm_controller.h), paced like the
// controller: one EgmRobot every 4 ms to the PC's UDP port, the joints following
// every EgmSensor answer (an ideal robot). The same trace ends where the in-process
// twin ends; a controller that goes silent mid-session is a lost link (exit 3, one
// line); a controller on another address than --egm-robot's is never heard; bad
// --backend egm specs are one line, exit 2.

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/fake_egm_controller.h"
#include "common/files.h"

namespace handjog::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kTrace = "trace:" + kRoot + "/traces/wall_stop.yaml";

// The controller on its own thread: an EgmRobot every 4 ms (absolute deadlines)
// until silent_after_s (< 0: never), motors off for the first motors_off_s, reading
// and following the answers meanwhile.
class PacedController {
 public:
  PacedController(std::uint16_t pc_port, double silent_after_s, double motors_off_s = 0.0)
      : robot_(pc_port), silent_after_s_(silent_after_s), motors_off_s_(motors_off_s) {
    robot_.feedback().position << 0, 0, 0, 0, M_PI / 2, 0;  // the scenarios' start pose
    thread_ = std::thread([this] { Loop(); });
  }
  ~PacedController() {
    stop_.store(true);
    thread_.join();
  }
  int answers() const { return answers_.load(); }

 private:
  void Loop() {
    const Clock::time_point t0 = Clock::now();
    Clock::time_point next = t0;
    while (!stop_.load()) {
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      robot_.feedback().motors = t < motors_off_s_ ? handjog::egm::MotorState::kOff
                                                   : handjog::egm::MotorState::kOn;
      if (silent_after_s_ < 0 || t < silent_after_s_) robot_.Send();
      next += std::chrono::milliseconds(4);
      // answers until the next cycle is due
      for (;;) {
        const double left = std::chrono::duration<double>(next - Clock::now()).count();
        if (left <= 0) break;
        if (robot_.Receive(left)) {
          robot_.Follow();
          ++answers_;
        }
      }
      // a test machine that stalled: no burst of catching-up messages
      if (Clock::now() > next + std::chrono::milliseconds(4)) next = Clock::now();
    }
  }

  FakeEgmController robot_;
  double silent_after_s_;
  double motors_off_s_;
  std::atomic<bool> stop_{false};
  std::atomic<int> answers_{0};
  std::thread thread_;
};

std::uint16_t PortFrom(ChildProcess& run) {
  const std::string line = run.WaitForLine("listening on UDP 127.0.0.1:", In(20.0));
  if (line.empty()) return 0;
  return static_cast<std::uint16_t>(std::stoi(line.substr(line.find("127.0.0.1:") + 10)));
}

TEST(RunEgm, TheTraceOverEgmEndsWhereTheInProcessTwinEnds) {
  const std::array<double, 3> reference = InProcessTcpMm(kTrace);
  ASSERT_FALSE(std::isnan(reference[0]));

  const fs::path dir = TempDir("egm_run");
  ChildProcess run = Handjog({"run", "--input", kTrace, "--backend", "egm:127.0.0.1:0", "--out", dir.string()});
  const std::uint16_t port = PortFrom(run);
  ASSERT_NE(port, 0) << run.output();
  PacedController robot(port, -1.0);
  ASSERT_FALSE(run.WaitForLine("robot side connected: EGM from 127.0.0.1:", In(20.0)).empty())
      << run.output();
  run.Wait(In(60.0));
  ASSERT_EQ(run.exit_code(), 0) << run.output();

  const nlohmann::json j = ReadJson(dir / "run.json");
  const nlohmann::json& l = j["link"];
  EXPECT_EQ(l["protocol"].get<std::string>(), "egm");
  EXPECT_EQ(l["state"].get<std::string>(), "running");
  EXPECT_EQ(l["links_lost"].get<int>(), 0);
  EXPECT_GT(l["accepted"].get<long>(), 1000) << "7.5 s at 250 Hz, less what a loaded machine drops";
  EXPECT_GT(l["replies"].get<long>(), 1000);
  for (const auto& [reason, n] : l["refused"].items()) EXPECT_EQ(n.get<long>(), 0) << reason;
  EXPECT_EQ(j["physics_steps"].get<long>(), 0) << "over EGM the controller steps nothing";
  EXPECT_EQ(j["status_cycles"]["halt_link_lost"].get<long>(), 0);
  EXPECT_GT(j["status_cycles"]["scaled_for_wall"].get<long>() + j["status_cycles"]["halt_wall"].get<long>(), 0)
      << "the trace drives into the table guard";
  EXPECT_GT(robot.answers(), 1000);
  // the robot's joints (the mirror posed at them) rest where the in-process twin
  // rests: the same wall stops both; 2 mm as over LabComm (cycles a loaded machine
  // skips, each worth < 1 mm at 250 mm/s)
  const std::array<double, 3> end = TcpMmOf(j);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(end[i], reference[i], 2.0) << "axis " << i;
  EXPECT_GT(end[2], 220.0) << "above the table guard (models/cell_safety.yaml)";
  EXPECT_NE(run.output().find("link: egm running"), std::string::npos) << run.output();
}

// Motors off at first: `run` says so, answers and waits; motors on starts the
// session; then the controller goes silent.
TEST(RunEgm, AControllerGoingSilentIsALostLinkExitThree) {
  const fs::path dir = TempDir("egm_silent");
  ChildProcess run = Handjog({"run", "--input", kTrace, "--backend", "egm:127.0.0.1:0", "--duration", "4",
                              "--out", dir.string()});
  const std::uint16_t port = PortFrom(run);
  ASSERT_NE(port, 0) << run.output();
  PacedController robot(port, 2.5, 0.5);
  EXPECT_FALSE(run.WaitForLine("egm: robot 127.0.0.1:", In(20.0)).empty()) << run.output();
  ASSERT_FALSE(run.WaitForLine("robot side connected", In(20.0)).empty()) << run.output();
  run.Wait(In(60.0));
  EXPECT_EQ(run.exit_code(), 3) << run.output();
  const std::string out = run.output();
  EXPECT_NE(out.find("handjog: run: the link to the robot side was lost 1 time(s): no EgmRobot for 50 ms"),
            std::string::npos)
      << out;
  const nlohmann::json j = ReadJson(dir / "run.json");
  EXPECT_EQ(j["link"]["state"].get<std::string>(), "silent");
  EXPECT_GT(j["status_cycles"]["halt_link_lost"].get<long>(), 0);
  EXPECT_NE(out.find(": motors_off (motors off, EGM running, RAPID running); waiting for motors on and "
                     "EGM running"),
            std::string::npos)
      << out;
  EXPECT_GT(robot.answers(), 100) << "answered while waiting, and during the session";
}

// --egm-robot pins the controller's host before anything arrives: a controller on
// another address streams valid EgmRobots and is never heard nor answered.
TEST(RunEgm, AGivenRobotHostHearsNoOtherController) {
  ChildProcess run = Handjog({"run", "--input", kTrace, "--backend", "egm:127.0.0.1:0", "--egm-robot",
                              "127.0.0.2"});
  const std::uint16_t port = PortFrom(run);
  ASSERT_NE(port, 0) << run.output();
  EXPECT_NE(run.output().find("(timeout 50 ms, only from 127.0.0.2)"), std::string::npos) << run.output();
  {
    PacedController other(port, -1.0);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    EXPECT_EQ(other.answers(), 0);
  }
  run.Kill(SIGINT);
  EXPECT_EQ(run.exit_code(), 0) << run.output();
  const std::string out = run.output();
  EXPECT_EQ(out.find("egm: robot"), std::string::npos) << out;
  EXPECT_NE(out.find("stopped before the robot side connected"), std::string::npos) << out;
}

TEST(RunEgm, BadEgmSpecsAreOneLineExitTwo) {
  for (const std::string spec : {"egm:", "egm:70000", "egm:host.example:6510", "egm:1.2.3:6510", "egmm"}) {
    ChildProcess c = Handjog({"run", "--input", kTrace, "--backend", spec});
    c.Wait(In(20.0));
    EXPECT_EQ(c.exit_code(), 2) << spec << "\n" << c.output();
    const std::string out = c.output();
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_NE(out.find("--backend"), std::string::npos) << "names the flag: " << out;
  }
}

}  // namespace
}  // namespace handjog::testing
