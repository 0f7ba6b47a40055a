// The hostile-input suites: one folder per input format under tests/hostile/ (scenario,
// trace, recording, action, safety, cli, leap, labcomm), each with the bad inputs
// themselves and a cases.yaml that says, per case, how `handjog` is run on it and what
// it must answer. Every case is one ctest test (Hostile/Case.Refused/<format>_<name>).
//
// A case:
//   - name: rate_zero                      # unique in its folder
//     args: [trace, expand, "{here}/x.yaml", -o, "{tmp}/x.jsonl", --rate, "0"]
//     exit: 2                              # the exit code (README: the exit-code rule)
//     error: "--rate"                      # text the one stderr line holds
//     copy: {"{here}/lib": "{tmp}/lib"}    # optional: set up before the run
//     stdin: "{here}/bytes.bin"            # optional: fed to the program's stdin
//     write: [{path: "{tmp}/big.jsonl", head: "[", body: "0,", repeat: 1000, tail: "0]\n"}]
//                                          # optional: a large input made for the run
//                                          # (head + body x repeat + tail), not stored
//     absent: ["{tmp}/x.jsonl"]            # optional: must not exist afterwards
//     unchanged: ["{tmp}/lib"]             # optional: byte-identical afterwards
//     stdout: "text"                       # optional: text stdout holds
// {here} is the case's folder in the checkout, {tmp} a fresh folder for the case (the
// program's working directory), {root} the checkout.
//
// Besides its exit code, a refusal must be one line on stderr: no stack of messages,
// no line printed twice, no crash, no partial output (absent, unchanged).

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "common/child_process.h"
#include "common/files.h"

namespace handjog::testing {
namespace {

namespace fs = std::filesystem;

struct GeneratedFile {
  std::string path, head, body, tail;
  long repeat = 0;
};

struct HostileCase {
  std::string format;  // the folder
  std::string name;
  std::vector<std::string> args;
  int exit = 2;
  std::string error;
  std::map<std::string, std::string> copy;
  std::vector<GeneratedFile> write;
  std::string stdin_file;
  std::vector<std::string> absent;
  std::vector<std::string> unchanged;
  std::string stdout_text;
};

// the case's name in gtest's and ctest's listings
void PrintTo(const HostileCase& c, std::ostream* os) { *os << c.format << "/" << c.name; }

std::vector<std::string> Strings(const YAML::Node& n) {
  std::vector<std::string> out;
  if (n) {
    for (const auto& v : n) out.push_back(v.as<std::string>());
  }
  return out;
}

// Every cases.yaml under tests/hostile/; a malformed manifest is itself a failing case.
std::vector<HostileCase> LoadCases() {
  std::vector<HostileCase> cases;
  const fs::path top = fs::path(kRoot) / "tests" / "hostile";
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(top))
    if (e.is_directory() && fs::exists(e.path() / "cases.yaml")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& dir : dirs) {
    const std::string format = dir.filename().string();
    YAML::Node doc;
    try {
      doc = YAML::LoadFile((dir / "cases.yaml").string());
    } catch (const YAML::Exception& e) {
      HostileCase bad;
      bad.format = format;
      bad.name = "manifest";
      bad.error = std::string("cases.yaml does not parse: ") + e.what();
      bad.exit = -100;
      cases.push_back(bad);
      continue;
    }
    for (const auto& n : doc) {
      HostileCase c;
      c.format = format;
      c.name = n["name"].as<std::string>();
      c.args = Strings(n["args"]);
      c.exit = n["exit"].as<int>();
      c.error = n["error"] ? n["error"].as<std::string>() : "";
      if (n["copy"])
        for (const auto& kv : n["copy"]) c.copy[kv.first.as<std::string>()] = kv.second.as<std::string>();
      if (n["write"]) {
        for (const auto& w : n["write"]) {
          GeneratedFile g;
          g.path = w["path"].as<std::string>();
          g.head = w["head"] ? w["head"].as<std::string>() : "";
          g.body = w["body"] ? w["body"].as<std::string>() : "";
          g.tail = w["tail"] ? w["tail"].as<std::string>() : "";
          g.repeat = w["repeat"] ? w["repeat"].as<long>() : 0;
          c.write.push_back(g);
        }
      }
      c.stdin_file = n["stdin"] ? n["stdin"].as<std::string>() : "";
      c.absent = Strings(n["absent"]);
      c.unchanged = Strings(n["unchanged"]);
      c.stdout_text = n["stdout"] ? n["stdout"].as<std::string>() : "";
      cases.push_back(c);
    }
  }
  return cases;
}

std::string Expand(std::string s, const HostileCase& c, const fs::path& tmp) {
  const std::map<std::string, std::string> vars = {
      {"{here}", (fs::path(kRoot) / "tests" / "hostile" / c.format).string()},
      {"{tmp}", tmp.string()},
      {"{root}", kRoot}};
  for (const auto& [k, v] : vars)
    for (std::size_t at = s.find(k); at != std::string::npos; at = s.find(k, at + v.size()))
      s.replace(at, k.size(), v);
  return s;
}

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// The bytes of a file, or of every file under a folder (path and content).
std::string Snapshot(const fs::path& p) {
  if (!fs::exists(p)) return "(absent)";
  if (!fs::is_directory(p)) return ReadText(p);
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(p)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string s;
  for (const auto& f : files)
    s += fs::relative(f, p).string() + "\n" + (fs::is_directory(f) ? "" : ReadText(f)) + "\n";
  return s;
}

class Case : public ::testing::TestWithParam<HostileCase> {};

TEST_P(Case, Refused) {
  const HostileCase& c = GetParam();
  ASSERT_NE(c.exit, -100) << c.error;
  const fs::path tmp = TempDir(c.format + "_" + c.name);
  for (const auto& [from, to] : c.copy)
    fs::copy(Expand(from, c, tmp), Expand(to, c, tmp), fs::copy_options::recursive);
  for (const GeneratedFile& g : c.write) {
    std::ofstream o(Expand(g.path, c, tmp), std::ios::binary);
    o << g.head;
    for (long i = 0; i < g.repeat; ++i) o << g.body;
    o << g.tail;
    ASSERT_TRUE(o.good()) << "cannot write " << g.path;
  }
  std::map<std::string, std::string> before;
  for (const auto& u : c.unchanged) before[u] = Snapshot(Expand(u, c, tmp));

  std::string cmd = "cd " + Quote(tmp.string()) + " && timeout 120 " + Quote(HANDJOG_BINARY);
  for (const auto& a : c.args) cmd += " " + Quote(Expand(a, c, tmp));
  cmd += " < " + (c.stdin_file.empty() ? std::string("/dev/null") : Quote(Expand(c.stdin_file, c, tmp)));
  cmd += " > .stdout 2> .stderr";
  const CommandResult r = RunCommand(cmd);
  const std::string err = ReadText(tmp / ".stderr");
  const std::string out = ReadText(tmp / ".stdout");
  SCOPED_TRACE("command: " + cmd + "\nstderr:\n" + err + "\nstdout:\n" + out);

  EXPECT_EQ(r.exit_code, c.exit);
  if (c.exit == 2 || c.exit == 3) {
    // one line, ending in a newline
    ASSERT_FALSE(err.empty()) << "nothing on stderr";
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "not one line";
    EXPECT_EQ(err.back(), '\n');
    EXPECT_NE(err.find(c.error), std::string::npos) << "the line does not say: " << c.error;
  }
  if (!c.stdout_text.empty()) {
    EXPECT_NE(out.find(c.stdout_text), std::string::npos) << c.stdout_text;
  }
  for (const auto& a : c.absent) {
    EXPECT_FALSE(fs::exists(Expand(a, c, tmp))) << a << " was left behind";
  }
  for (const auto& u : c.unchanged) {
    EXPECT_EQ(Snapshot(Expand(u, c, tmp)), before[u]) << u << " changed";
  }
}

INSTANTIATE_TEST_SUITE_P(Hostile, Case, ::testing::ValuesIn(LoadCases()),
                         [](const ::testing::TestParamInfo<HostileCase>& info) {
                           std::string n = info.param.format + "_" + info.param.name;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace handjog::testing
