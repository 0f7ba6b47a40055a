// `handjog run` with the flag that switches to hardware: the same trace drives the
// twin in process (--backend sim) and over a real LabComm link on loopback
// (--backend labcomm:listen:..., with `handjog extctrl-sim --connect` as the robot
// side, both wire contracts). The robot must end where the in-process twin ends,
// judged by the MuJoCo ground truth each side reports, not by the controller.

#include <signal.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"


namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using handjog::testing::kRoot;
using handjog::testing::ReadJson;
using handjog::testing::TempDir;

using handjog::testing::ChildProcess;

ChildProcess Handjog(const std::vector<std::string>& args) {
  return ChildProcess(HANDJOG_BINARY, args);
}

Clock::time_point In(double s) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

int ExitCode(ChildProcess& c, double timeout_s) {
  c.Wait(In(timeout_s));
  return c.exit_code();
}

std::array<double, 3> ParseTcp(const std::string& text) {
  const std::regex re(R"(tcp \[(-?[0-9.]+) (-?[0-9.]+) (-?[0-9.]+)\] mm)");
  std::array<double, 3> p{NAN, NAN, NAN};
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    p = {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])};
  return p;
}

const std::string kTrace = "trace:" + kRoot + "/traces/wall_stop.yaml";

// The in-process reference: where the twin's TCP ends (MuJoCo site, mm).
std::array<double, 3> RunInProcess() {
  const fs::path dir = TempDir("sim");
  ChildProcess run = Handjog({"run", "--input", kTrace, "--backend", "sim", "--out", dir.string()});
  EXPECT_EQ(ExitCode(run, 40.0), 0) << run.output();
  const nlohmann::json j = ReadJson(dir / "run.json");
  return {j["tcp_mm"][0].get<double>(), j["tcp_mm"][1].get<double>(), j["tcp_mm"][2].get<double>()};
}

const std::array<double, 3>& InProcessEnd() {
  static const std::array<double, 3> end = RunInProcess();
  return end;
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
  const std::array<double, 3> end = ParseTcp(robot_out);
  ASSERT_FALSE(std::isnan(end[0])) << robot_out;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(end[i], reference[i], 2.0) << "axis " << i << "\n" << robot_out;
  EXPECT_GT(end[2], 220.0) << "above the table guard (models/cell_safety.yaml)";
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
