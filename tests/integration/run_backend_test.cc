// `handjog run` with the flag that switches to hardware: the same trace drives the
// twin in process (--backend sim) and over a real LabComm link on loopback
// (--backend labcomm:listen:..., with `handjog extctrl-sim --connect` as the robot
// side, both wire contracts). The robot must end where the in-process twin ends,
// judged by the MuJoCo ground truth each side reports, not by the controller.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
const std::string kRoot = HANDJOG_SOURCE_DIR;

// A handjog child process with stdout+stderr in a file; killed when this ends.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& log) : log_(log) {
    pid_ = fork();
    if (pid_ == 0) {
      FILE* f = std::fopen(log.c_str(), "w");
      if (f == nullptr) _exit(127);
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
      alarm(60);  // never outlive the test
      std::vector<char*> argv;
      std::string bin = HANDJOG_BINARY;
      argv.push_back(bin.data());
      std::vector<std::string> copy = args;
      for (std::string& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      if (chdir(HANDJOG_SOURCE_DIR) != 0) _exit(127);
      execv(bin.c_str(), argv.data());
      _exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  std::string Output() const {
    std::ifstream in(log_);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Waits until the output matches `pattern` (first group returned) or timeout.
  std::string WaitFor(const std::string& pattern, double timeout_s) const {
    const std::regex re(pattern);
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < end) {
      std::smatch m;
      const std::string out = Output();
      if (std::regex_search(out, m, re)) return m.size() > 1 ? m[1].str() : m[0].str();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return "";
  }
  void Signal(int sig) const { kill(pid_, sig); }
  // Exit code, or -1 when it did not exit within timeout_s (then killed).
  int Wait(double timeout_s) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (Clock::now() < end) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        waited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool waited_ = false;
};

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("handjog_run_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::array<double, 3> ParseTcp(const std::string& text) {
  const std::regex re(R"(tcp \[(-?[0-9.]+) (-?[0-9.]+) (-?[0-9.]+)\] mm)");
  std::array<double, 3> p{NAN, NAN, NAN};
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    p = {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])};
  return p;
}

const std::string kTrace = "trace:traces/wall_stop.yaml";

// The in-process reference: where the twin's TCP ends (MuJoCo site, mm).
std::array<double, 3> RunInProcess() {
  const fs::path dir = TempDir("sim");
  Child run({"run", "--input", kTrace, "--backend", "sim", "--out", dir.string()}, dir / "log");
  EXPECT_EQ(run.Wait(40.0), 0) << run.Output();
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
  Child run({"run", "--input", kTrace, "--backend", "labcomm:listen:127.0.0.1:0", "--wire", wire,
             "--labcomm-version", version, "--out", dir.string()},
            dir / "run.log");
  const std::string port = run.WaitFor(R"(listening on 127\.0\.0\.1:([0-9]+))", 10.0);
  ASSERT_FALSE(port.empty()) << run.Output();
  Child robot({"extctrl-sim", "--connect", "127.0.0.1:" + port, "--wire", wire,
               "--labcomm-version", version},
              dir / "robot.log");
  ASSERT_EQ(run.Wait(40.0), 0) << run.Output();
  robot.Signal(SIGTERM);
  ASSERT_EQ(robot.Wait(5.0), 0) << robot.Output();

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
  const std::array<double, 3> end = ParseTcp(robot.Output());
  ASSERT_FALSE(std::isnan(end[0])) << robot.Output();
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(end[i], reference[i], 2.0) << "axis " << i << "\n" << robot.Output();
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
    Child c(args, dir / "log");
    EXPECT_EQ(c.Wait(10.0), 2) << args[4];
    const std::string out = c.Output();
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_NE(out.find("--"), std::string::npos) << "names the flag: " << out;
  }
}

}  // namespace
