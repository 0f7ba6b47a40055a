// Killing either side of the LabComm link mid-motion, with real processes over
// loopback: the other side reports the loss (the latency is printed, never
// asserted) and the twin comes to standstill under its own watchdog.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "backend/labcomm/extctrl_twin.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "common/child_process.h"
#include "common/files.h"

namespace handjog::backend {
namespace {

// the two ways a SIGKILLed peer's socket ends: FIN (closed) or RST (reset)
bool PeerGone(const std::string& reason) {
  return reason == "the peer closed the connection" ||
         reason == "receive failed: Connection reset by peer";
}

using Clock = std::chrono::steady_clock;
const std::string kCell = handjog::testing::kRoot + "/models/lab_cell.xml";
constexpr double kPeriod = 0.004;

Vector6d StartPose() {
  Vector6d q;
  q << 0, 0, 0, 0, M_PI / 2, 0;
  return q;
}

// A controller that jogs joint 1 at 0.3 rad/s in real time, forever (child).
[[noreturn]] void ControllerProcess(std::uint16_t port) {
  alarm(20);  // never outlive the test
  LinkOptions o;
  o.timeout_s = 0.05;
  LinkBackend link(LinkEndpoint{false, "127.0.0.1", port}, o);
  JointCommand c;
  bool started = false;
  for (Clock::time_point next = Clock::now();; next += std::chrono::microseconds(4000)) {
    const RobotState s = link.ReadState();
    if (s.valid && !started) {
      c.position = s.position;
      started = true;
    }
    if (started) {
      c.velocity[0] = 0.3;
      link.WriteCommand(c);
      c.position[0] += 0.3 * kPeriod;
    }
    std::this_thread::sleep_until(next);
  }
}

// The robot side in real time, forever (child).
[[noreturn]] void TwinProcess(std::uint16_t port) {
  alarm(20);
  DriveConfig drive;
  drive.watchdog_s = 3 * kPeriod;
  auto sim = SimBackend::Load(kCell, drive);
  sim->Reset(StartPose(), 0.0);
  TwinOptions o;
  o.endpoint = LinkEndpoint{false, "127.0.0.1", port};
  ExtctrlTwin twin(*sim, o);
  std::atomic<bool> never{false};
  twin.Run(never, nullptr);
  _exit(0);
}

TEST(LabcommKill, KillingTheControllerStopsTheTwin) {
  DriveConfig drive;
  drive.watchdog_s = 3 * kPeriod;
  auto sim = SimBackend::Load(kCell, drive);
  sim->Reset(StartPose(), 0.0);
  TwinOptions o;
  o.endpoint = LinkEndpoint{true, "127.0.0.1", 0};
  ExtctrlTwin twin(*sim, o);
  // fork before any thread exists
  testing::ForkedChild controller([&] { ControllerProcess(twin.port()); });

  std::atomic<bool> stop{false};
  std::thread robot([&] { twin.Run(stop, nullptr); });
  // let it move for a while, then kill -9 the controller mid-motion
  const Clock::time_point t0 = Clock::now();
  while (twin.commands() < 100 && Clock::now() - t0 < std::chrono::seconds(5))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const long long commands_before = twin.commands();
  const Clock::time_point killed = Clock::now();
  controller.Kill(SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  stop = true;
  robot.join();

  ASSERT_GE(commands_before, 100) << "the controller never drove the twin";
  EXPECT_EQ(twin.state(), LinkState::kLost);
  // a killed peer shows up as an orderly close or as a reset, whichever its kernel sent
  EXPECT_TRUE(PeerGone(twin.peer().reason())) << twin.peer().reason();
  std::printf("[ figures ] controller killed -> twin reports link loss after %.1f ms\n",
              std::chrono::duration<double, std::milli>(twin.peer().lost_time() - killed).count());
  // it was moving, and now stands still where the watchdog stopped it
  const RobotState s = sim->ReadState();
  EXPECT_GT(s.position[0], StartPose()[0] + 0.1);
  EXPECT_LT(s.velocity.cwiseAbs().maxCoeff(), 1e-3) << s.velocity.transpose();
}

TEST(LabcommKill, KillingTheTwinIsReportedByTheController) {
  LinkOptions o;
  o.timeout_s = 0.05;
  LinkBackend link(LinkEndpoint{true, "127.0.0.1", 0}, o);
  testing::ForkedChild twin_process([&] { TwinProcess(link.port()); });

  // the controller's real-time loop
  JointCommand c;
  bool started = false;
  int valid_cycles = 0;
  Clock::time_point killed{}, reported{};
  const Clock::time_point t0 = Clock::now();
  for (Clock::time_point next = Clock::now(); Clock::now() - t0 < std::chrono::seconds(5);
       next += std::chrono::microseconds(4000)) {
    const RobotState s = link.ReadState();
    if (s.valid) {
      if (!started) c.position = s.position;
      started = true;
      ++valid_cycles;
    }
    if (killed != Clock::time_point{} && !s.valid) {
      reported = Clock::now();
      break;
    }
    if (started) {
      c.velocity[0] = 0.3;
      link.WriteCommand(c);
      c.position[0] += 0.3 * kPeriod;
    }
    if (valid_cycles == 100 && killed == Clock::time_point{}) {
      killed = Clock::now();
      twin_process.Signal(SIGKILL);
    }
    std::this_thread::sleep_until(next);
  }
  twin_process.Kill(SIGKILL);
  ASSERT_NE(killed, Clock::time_point{}) << "the twin never answered";
  ASSERT_NE(reported, Clock::time_point{}) << "the loss was never reported";
  EXPECT_EQ(link.state(), LinkState::kLost);
  EXPECT_TRUE(PeerGone(link.reason())) << link.reason();
  EXPECT_FALSE(link.ReadState().valid);
  std::printf("[ figures ] twin killed -> controller reports link loss after %.1f ms\n",
              std::chrono::duration<double, std::milli>(reported - killed).count());
}

}  // namespace
}  // namespace handjog::backend
