// `handjog run --backend egm:...` against `handjog egm-sim --connect ...`: both real
// binaries over loopback UDP, each paced by the wall clock. The robot side's own
// MuJoCo ground truth (its last line) must rest where the in-process twin rests, as
// over LabComm (tests/integration/run_backend_test.cc); when the PC's run ends the
// robot side coasts on until EGM's timeout and says it stopped.

#include <signal.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/files.h"

namespace handjog::testing {
namespace {

namespace fs = std::filesystem;

const std::string kTrace = "trace:" + kRoot + "/traces/wall_stop.yaml";

TEST(EgmSim, RunOverEgmSimEndsWhereTheInProcessTwinEnds) {
  const std::array<double, 3> reference = InProcessTcpMm(kTrace);
  ASSERT_FALSE(std::isnan(reference[0]));

  const fs::path dir = TempDir("egmsim_run");
  // a loaded machine stalls either process for 100 ms and more: the PC's link
  // timeout (50 ms by default) is raised so that a stall is no lost link
  ChildProcess run = Handjog({"run", "--input", kTrace, "--backend", "egm:127.0.0.1:0", "--egm-timeout", "0.5",
                              "--out", dir.string()});
  const std::string line = run.WaitForLine("listening on UDP 127.0.0.1:", In(20.0));
  ASSERT_FALSE(line.empty()) << run.output();
  const int port = std::stoi(line.substr(line.find("127.0.0.1:") + 10));
  ChildProcess robot = Handjog({"egm-sim", "--connect", "127.0.0.1:" + std::to_string(port), "--cell",
                                kRoot + "/models/lab_cell.xml"});
  ASSERT_FALSE(robot.WaitForLine("egm-sim: the PC answers", In(20.0)).empty()) << robot.output();
  run.Wait(In(60.0));
  ASSERT_EQ(run.exit_code(), 0) << run.output();
  // the PC is gone: the robot side coasts (at rest here) until its 1 s timeout, then stops
  EXPECT_FALSE(robot.WaitForLine("egm-sim: no reference for 1 s (CommTimeout): EGM stopped", In(10.0)).empty())
      << robot.output();
  robot.Kill(SIGTERM);
  ASSERT_EQ(robot.exit_code(), 0) << robot.output();

  const nlohmann::json j = ReadJson(dir / "run.json");
  EXPECT_EQ(j["link"]["links_lost"].get<int>(), 0);
  EXPECT_EQ(j["physics_steps"].get<long>(), 0) << "over EGM the controller steps nothing";
  EXPECT_GT(j["status_cycles"]["scaled_for_wall"].get<long>() + j["status_cycles"]["halt_wall"].get<long>(), 0)
      << "the trace drives into the table guard";
  const std::string out = robot.output();
  EXPECT_NE(out.find(" 0 refused, 1 timeout(s), 0 restart(s)"), std::string::npos) << out;
  // the robot side's own ground truth rests where the in-process twin rests; 2 mm as
  // over LabComm (cycles a loaded machine skips, each worth < 1 mm at 250 mm/s)
  const std::array<double, 3> end = LastTcpMm(out);
  ASSERT_FALSE(std::isnan(end[0])) << out;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(end[i], reference[i], 2.0) << "axis " << i << "\n" << out;
  EXPECT_GT(end[2], 220.0) << "above the table guard (models/cell_safety.yaml)";
}

}  // namespace
}  // namespace handjog::testing
