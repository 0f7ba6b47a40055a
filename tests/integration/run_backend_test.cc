// The robot side under an evil controller: absurd references over LabComm leave
// the twin inside its joint ranges and the cell's walls, on MuJoCo's ground truth.
//
// `labcomm dump --listen`: a stream cut by the peer closing is judged as a file's
// end is (exit 2, one line naming the offset), and an error is printed once.
//
// `handjog run` with the flag that switches to hardware: the same trace drives the
// twin in process (--backend sim) and over a real LabComm link on loopback
// (--backend labcomm:listen:..., with `handjog extctrl-sim --connect` as the robot
// side, both wire contracts). The robot must end where the in-process twin ends,
// judged by the MuJoCo ground truth each side reports, not by the controller.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "backend/labcomm/extctrl_twin.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "common/child_process.h"
#include "common/files.h"
#include "scenario/monitors_safety.h"

namespace handjog::testing {
namespace {

namespace fs = std::filesystem;

const std::string kTrace = "trace:" + kRoot + "/traces/wall_stop.yaml";

// The in-process reference, run once: where the twin's TCP ends (MuJoCo site, mm).
const std::array<double, 3>& InProcessEnd() {
  static const std::array<double, 3> end = InProcessTcpMm(kTrace);
  return end;
}

// A robot side that goes away during the session: the run holds (halt_link_lost),
// writes its report, and its exit code says the environment failed (3), in one line.
TEST(RunBackend, ALinkLostDuringTheSessionExitsThree) {
  const fs::path dir = TempDir("lost");
  ChildProcess run = Handjog({"run", "--input", kTrace, "--backend", "labcomm:listen:127.0.0.1:0",
                              "--duration", "3", "--out", dir.string()});
  const std::string line = run.WaitForLine("listening on 127.0.0.1:", In(10.0));
  ASSERT_FALSE(line.empty()) << run.output();
  const std::string port = line.substr(line.find("127.0.0.1:") + 10, 5);
  ChildProcess robot = Handjog({"extctrl-sim", "--connect", "127.0.0.1:" + std::to_string(std::stoi(port)),
                                "--cell", kRoot + "/models/lab_cell.xml"});
  ASSERT_FALSE(run.WaitForLine("robot side connected", In(20.0)).empty()) << run.output();
  robot.Kill(SIGKILL);
  EXPECT_EQ(ExitCode(run, 40.0), 3) << run.output();
  const std::string out = run.output();
  EXPECT_NE(out.find("handjog: run: the link to the robot side was lost 1 time(s)"), std::string::npos)
      << out;
  const nlohmann::json j = ReadJson(dir / "run.json");
  EXPECT_GT(j["status_cycles"]["halt_link_lost"].get<long>(), 0);
}

void ExpectSameEndOverTheLink(const std::string& wire, const std::string& version) {
  const std::array<double, 3>& reference = InProcessEnd();
  const fs::path dir = TempDir(wire + version);
  ChildProcess run = Handjog({"run", "--input", kTrace, "--backend", "labcomm:listen:127.0.0.1:0",
                              "--wire", wire, "--labcomm-version", version, "--out", dir.string()});
  const std::string line = run.WaitForLine("listening on 127.0.0.1:", In(10.0));
  ASSERT_FALSE(line.empty()) << run.output();
  const std::string port = line.substr(line.find("127.0.0.1:") + 10, 5);
  ChildProcess robot = Handjog({"extctrl-sim", "--connect", "127.0.0.1:" + std::to_string(std::stoi(port)),
                                "--wire", wire, "--labcomm-version", version,
                                "--cell", kRoot + "/models/lab_cell.xml"});
  ASSERT_EQ(ExitCode(run, 40.0), 0) << run.output();
  robot.Kill(SIGTERM);
  ASSERT_EQ(robot.exit_code(), 0) << robot.output();

  const nlohmann::json j = ReadJson(dir / "run.json");
  EXPECT_EQ(j["link"]["connections"].get<int>(), 1);
  EXPECT_EQ(j["link"]["wire"].get<std::string>(), wire);
  EXPECT_EQ(j["physics_steps"].get<long>(), 0) << "over the link the controller steps nothing";
  EXPECT_EQ(j["status_cycles"]["halt_link_lost"].get<long>(), 0);
  EXPECT_GT(j["status_cycles"]["scaled_for_wall"].get<long>() +
                j["status_cycles"]["halt_wall"].get<long>(),
            0)
      << "the trace drives into the table guard";
  // the robot side's own MuJoCo ground truth: it moved, and it rests where the
  // in-process twin rests (the same wall stops both; 2 mm leaves room for cycles
  // the wall clock skips on a loaded machine, each worth < 1 mm at 250 mm/s)
  const std::string robot_out = robot.output();
  const std::array<double, 3> end = LastTcpMm(robot_out);
  ASSERT_FALSE(std::isnan(end[0])) << robot_out;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(end[i], reference[i], 2.0) << "axis " << i << "\n" << robot_out;
  EXPECT_GT(end[2], 220.0) << "above the table guard (models/cell_safety.yaml)";
}

// the lines of `text` that hold `needle`
std::vector<std::string> LinesWith(const std::string& text, const std::string& needle) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t nl; (nl = text.find('\n', from)) != std::string::npos; from = nl + 1) {
    const std::string line = text.substr(from, nl - from);
    if (line.find(needle) != std::string::npos) out.push_back(line);
  }
  return out;
}

// Runs `labcomm dump --listen`, connects, sends the file's bytes, closes; returns the
// exit code and everything it printed.
std::pair<int, std::string> DumpOverTcp(const std::string& file) {
  ChildProcess dump = Handjog({"labcomm", "dump", "--listen", "127.0.0.1:0"});
  const std::string line = dump.WaitForLine("listening on 127.0.0.1:", In(10.0));
  EXPECT_FALSE(line.empty()) << dump.output();
  if (line.empty()) return {-1, dump.output()};
  const int port = std::stoi(line.substr(line.find("127.0.0.1:") + 10));
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  const std::string bytes = ReadText(file);
  EXPECT_EQ(::send(fd, bytes.data(), bytes.size(), 0), static_cast<ssize_t>(bytes.size()));
  ::close(fd);
  const int code = ExitCode(dump, 10.0);
  return {code, dump.output()};
}

// Runs `labcomm dump FILE`; returns the exit code and the output.
std::pair<int, std::string> DumpFile(const std::string& file) {
  ChildProcess dump = Handjog({"labcomm", "dump", file});
  const int code = ExitCode(dump, 10.0);
  return {code, dump.output()};
}

// "handjog: SOURCE: byte N: what" -> "byte N: what"
std::string AfterSource(const std::string& line) {
  const std::size_t at = line.find(": byte ");
  return at == std::string::npos ? line : line.substr(at + 2);
}

TEST(LabcommDumpListen, ACutStreamIsBadInputWithTheLineFileModePrints) {
  const std::string cut = kRoot + "/tests/hostile/labcomm/cut_2014.bin";
  const auto [file_code, file_out] = DumpFile(cut);
  const auto [tcp_code, tcp_out] = DumpOverTcp(cut);
  EXPECT_EQ(file_code, 2) << file_out;
  EXPECT_EQ(tcp_code, 2) << tcp_out;
  const std::vector<std::string> file_err = LinesWith(file_out, "handjog: ");
  const std::vector<std::string> tcp_err = LinesWith(tcp_out, "handjog: ");
  ASSERT_EQ(file_err.size(), 1u) << file_out;
  ASSERT_EQ(tcp_err.size(), 1u) << tcp_out;
  EXPECT_EQ(tcp_err[0], "handjog: 127.0.0.1: byte 57: the stream ends inside sample 0x40 'leap2extctrl' (42 bytes of it)");
  EXPECT_EQ(AfterSource(tcp_err[0]), AfterSource(file_err[0]));
  // what came complete was shown, and no "closed after" verdict of a clean end
  EXPECT_EQ(LinesWith(tcp_out, "declare 0x40").size(), 1u) << tcp_out;
  EXPECT_TRUE(LinesWith(tcp_out, "connection closed after").empty()) << tcp_out;
}

TEST(LabcommDumpListen, ADecodingErrorIsPrintedOnce) {
  const std::string bad = kRoot + "/tests/hostile/labcomm/unknown_tag_2013.bin";
  const auto [code, out] = DumpOverTcp(bad);
  EXPECT_EQ(code, 2) << out;
  const std::vector<std::string> err = LinesWith(out, "unknown tag");
  ASSERT_EQ(err.size(), 1u) << out;
  EXPECT_EQ(err[0], "handjog: 127.0.0.1: byte 50: unknown tag 0x07 (LabComm 2013 cannot skip it)");
}

TEST(LabcommDumpListen, AWholeStreamEndsCleanly) {
  const std::string good = kRoot + "/tests/hostile/labcomm/typedef_2013.bin";
  const auto [code, out] = DumpOverTcp(good);
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(LinesWith(out, "0x41 state {p: [1, 2, 3], n: 255}").size(), 1u) << out;
  EXPECT_EQ(LinesWith(out, "connection closed after 65 bytes").size(), 1u) << out;
}

// An evil controller over a real LabComm link (loopback, lockstep): 1e300 rad,
// beyond the range, a step of 10x the top speed, NaN, then sane references. Judged
// on MuJoCo's qpos and the robot's geoms against the cell's virtual walls.
TEST(ExtctrlTwinGroundTruth, AbsurdReferencesLeaveTheTwinInItsRangesAndWalls) {
  using namespace handjog;
  std::unique_ptr<backend::SimBackend> sim = backend::SimBackend::Load(kRoot + "/models/lab_cell.xml");
  Vector6d q0;
  q0 << 0, 0, 0, 0, M_PI / 2, 0;
  sim->Reset(q0, 0.0);
  const scenario::SafetyGroundTruth truth(*sim);
  backend::TwinOptions to;
  to.endpoint = backend::LinkEndpoint{true, "127.0.0.1", 0};
  to.timeout_s = 0;
  backend::ExtctrlTwin twin(*sim, to);
  backend::LinkOptions lo;
  lo.timeout_s = 0;
  backend::LinkBackend link(backend::LinkEndpoint{false, "127.0.0.1", twin.port()}, lo);
  for (int i = 0; i < 200 && (link.state() != backend::LinkState::kConnected ||
                              twin.state() != backend::LinkState::kConnected); ++i) {
    link.WaitConnected(0.01);
    twin.Poll();
  }
  ASSERT_EQ(link.state(), backend::LinkState::kConnected);
  ASSERT_EQ(twin.state(), backend::LinkState::kConnected);

  constexpr double kT = 0.004;
  const int steps = static_cast<int>(std::lround(kT / (sim->model()->opt.timestep)));
  const auto& joints = truth.cell().joints();
  std::vector<double> wall(static_cast<std::size_t>(truth.num_walls()));
  std::vector<int> geom(wall.size());
  double range_margin = INFINITY, wall_margin = INFINITY, drift = 0.0;
  bool evil = false;
  // one control cycle: the reference over the link, one period of physics, judged
  auto cycle = [&](const JointCommand& c) {
    link.WriteCommand(c);
    ASSERT_TRUE(twin.ReceiveCommand(2.0));
    for (int k = 0; k < steps; ++k) {
      sim->Step();
      const Vector6d q = truth.cell().Positions(sim->data());
      for (int i = 0; i < kNumJoints; ++i)
        range_margin = std::min({range_margin, q[i] - joints[i].lower, joints[i].upper - q[i]});
      truth.WallClearances(sim->data(), wall.data(), geom.data());
      for (double w : wall) wall_margin = std::min(wall_margin, w);
      if (evil) drift = std::max(drift, (q - q0).cwiseAbs().maxCoeff());
    }
  };
  JointCommand hold;
  hold.position = q0;
  for (int k = 0; k < 50; ++k) cycle(hold);
  ASSERT_GT(wall_margin, 0.0) << "the start pose is inside the walls";

  evil = true;
  const double top1 = backend::Irb140MaxJointSpeed()[0];
  for (int k = 0; k < 50; ++k) {
    JointCommand c = hold;
    c.position[0] = 1e300;
    cycle(c);
    c.position[0] = joints[0].upper + 1.0;
    cycle(c);
    c.position[0] = q0[0] + 10 * top1 * kT;   // 10x joint 1's top speed
    cycle(c);
    c.position[0] = NAN;
    cycle(c);
  }
  EXPECT_EQ(twin.refused(backend::Refusal::kOutOfRange), 100);
  EXPECT_EQ(twin.refused(backend::Refusal::kTooFast), 50);
  EXPECT_EQ(twin.refused(backend::Refusal::kNonFinite), 50);
  EXPECT_EQ(twin.commands(), 50);
  EXPECT_LT(drift, 1e-3) << "the twin held still under the absurd references (rad)";
  evil = false;

  // sane again: joint 1 jogged at 0.5 rad/s for 1 s is followed
  JointCommand jog = hold;
  jog.velocity[0] = 0.5;
  for (int k = 0; k < 250; ++k) {
    jog.position[0] = q0[0] + 0.5 * kT * k;
    cycle(jog);
  }
  EXPECT_EQ(twin.commands(), 300);
  EXPECT_FALSE(twin.holding());
  const Vector6d q = truth.cell().Positions(sim->data());
  EXPECT_NEAR(q[0], q0[0] + 0.5 * kT * 250, 0.01) << "the twin follows again";
  EXPECT_GT(range_margin, 0.0) << "inside every joint range throughout (rad)";
  EXPECT_GT(wall_margin, 0.0) << "inside every virtual wall throughout (m)";
  std::printf("ground truth: least range margin %.3f rad, least wall clearance %.1f mm, drift %.2g rad\n",
              range_margin, wall_margin * 1e3, drift);
}

TEST(RunBackend, JointContractOverLabcommEndsWhereTheTwinEnds) {
  ExpectSameEndOverTheLink("joint", "2014");
}

TEST(RunBackend, LegacyContractOverLabcommEndsWhereTheTwinEnds) {
  ExpectSameEndOverTheLink("legacy", "2006");
}

TEST(RunBackend, BadBackendFlagsAreOneLineExitTwo) {
  const fs::path dir = TempDir("bad");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", "--input", kTrace, "--backend", "ethercat"},
        std::vector<std::string>{"run", "--input", kTrace, "--backend", "labcomm:listen:99999"},
        std::vector<std::string>{"run", "--input", kTrace, "--backend", "labcomm", "--wire", "rs232"},
        std::vector<std::string>{"run", "--input", kTrace, "--backend", "labcomm", "--labcomm-version", "2020"}}) {
    ChildProcess c = Handjog(args);
    EXPECT_EQ(ExitCode(c, 10.0), 2) << args[4];
    const std::string out = c.output();
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_NE(out.find("--"), std::string::npos) << "names the flag: " << out;
  }
}

}  // namespace
}  // namespace handjog::testing
