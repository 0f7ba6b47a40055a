// `handjog scenario` as a suite for people and CI: JUnit XML that validates against
// the shipped schema (tests/junit.xsd, xmllint), --filter, --run-id and the suite
// page's earlier runs, and progress that only a terminal sees.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/child_process.h"
#include "common/files.h"

namespace handjog::scenario {
namespace {

namespace fs = std::filesystem;
using handjog::testing::CommandResult;
using handjog::testing::kRoot;
using handjog::testing::ReadText;
using handjog::testing::RunCommand;
using handjog::testing::TempDir;

const std::string kFixture = kRoot + "/tests/fixtures/wall_stop_unguarded.yaml";
const std::string kPassing = kRoot + "/scenarios/wall_stop.yaml";

bool OnPath(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// the binary with these arguments, its stdout and stderr together
CommandResult Handjog(const std::string& args) {
  return RunCommand(std::string(HANDJOG_BINARY) + " " + args + " 2>&1");
}

TEST(ScenarioJUnit, FailingSuiteValidatesAgainstTheSchemaAndNamesTheFailure) {
  if (!OnPath("xmllint"))
    GTEST_SKIP() << "xmllint (Debian's libxml2-utils) not installed: scripts/install-deps.sh --test";
  const fs::path out = TempDir("junit");
  const fs::path xml = out / "ci" / "junit.xml";
  const CommandResult r = Handjog("scenario " + kFixture + " " + kPassing + " --no-render --jobs 2 --out " +
                                  out.string() + " --junit " + xml.string() + " --run-id ci-1");
  ASSERT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("junit: " + xml.string()), std::string::npos) << r.output;

  const CommandResult lint =
      RunCommand("xmllint --noout --schema " + kRoot + "/tests/junit.xsd '" + xml.string() + "' 2>&1");
  EXPECT_EQ(lint.exit_code, 0) << lint.output;
  EXPECT_NE(lint.output.find("validates"), std::string::npos) << lint.output;

  const std::string x = ReadText(xml);
  EXPECT_NE(x.find("<testsuite name=\"handjog.scenario\" tests=\"2\" failures=\"1\" errors=\"0\""),
            std::string::npos) << x;
  EXPECT_NE(x.find("<property name=\"run_id\" value=\"ci-1\"/>"), std::string::npos) << x;
  // the failing case, its failure with measured vs limit, the report's path in the body
  const std::size_t failing = x.find("<testcase name=\"wall_stop_unguarded\" classname=\"handjog.scenario\"");
  const std::size_t passing = x.find("<testcase name=\"wall_stop\" classname=\"handjog.scenario\"");
  ASSERT_NE(failing, std::string::npos) << x;
  ASSERT_NE(passing, std::string::npos) << x;
  EXPECT_LT(failing, passing);  // input order
  const std::size_t f = x.find("<failure message=\"wall_stop(table): measured ", failing);
  ASSERT_NE(f, std::string::npos) << x;
  EXPECT_LT(f, passing);
  EXPECT_NE(x.find(" mm, limit 0 mm\" type=\"expectation\">", f), std::string::npos) << x;
  EXPECT_NE(x.find("report: " + (out / "wall_stop_unguarded" / "report.json").string(), f), std::string::npos) << x;
  // the passing case has none
  EXPECT_EQ(x.find("<failure", passing), std::string::npos) << x;
  fs::remove_all(out);
}

TEST(ScenarioCli, FilterPicksScenariosByGlobAndNoMatchIsExit2) {
  const fs::path out = TempDir("filter");
  const CommandResult none =
      Handjog("scenario " + kFixture + " " + kPassing + " --no-render --filter 'joint_*' --out " + out.string());
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_EQ(none.output,
            "handjog: --filter 'joint_*' matches none of the 2 scenarios (wall_stop_unguarded, wall_stop)\n");
  EXPECT_FALSE(fs::exists(out / "wall_stop"));

  const CommandResult one =
      Handjog("scenario " + kFixture + " " + kPassing + " --no-render --filter 'wall_st?p' --out " + out.string());
  EXPECT_EQ(one.exit_code, 0) << one.output;
  EXPECT_NE(one.output.find("PASS wall_stop "), std::string::npos) << one.output;
  EXPECT_EQ(one.output.find("wall_stop_unguarded"), std::string::npos) << one.output;
  EXPECT_FALSE(fs::exists(out / "wall_stop_unguarded"));
  fs::remove_all(out);
}

TEST(ScenarioCli, BadRunIdAndDuplicateScenarioAreExit2) {
  const fs::path out = TempDir("bad_run_id");
  const CommandResult id = Handjog("scenario " + kPassing + " --run-id 'a b' --out " + out.string());
  EXPECT_EQ(id.exit_code, 2) << id.output;
  EXPECT_NE(id.output.find("holds a character other than A-Z a-z 0-9 . _ -"), std::string::npos) << id.output;
  const CommandResult env = RunCommand("HANDJOG_RUN_ID='x/y' " + std::string(HANDJOG_BINARY) + " scenario " +
                                       kPassing + " --out " + out.string() + " 2>&1");
  EXPECT_EQ(env.exit_code, 2) << env.output;
  EXPECT_EQ(env.output.rfind("handjog: HANDJOG_RUN_ID: the run id 'x/y' holds", 0), 0u) << env.output;
  const CommandResult twice = Handjog("scenario " + kPassing + " " + kPassing + " --out " + out.string());
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  EXPECT_NE(twice.output.find("scenario 'wall_stop' is also"), std::string::npos) << twice.output;
  const CommandResult nothing = Handjog("scenario --out " + out.string());
  EXPECT_EQ(nothing.exit_code, 2) << nothing.output;
  EXPECT_FALSE(fs::exists(out / "wall_stop"));
  fs::remove_all(out);
}

// Two runs into one folder: the second's page shows its own scenario as the suite
// and the first's apart, dated; --clean alone removes both reports, nothing else.
TEST(ScenarioCli, SecondRunListsTheFirstApartAndCleanRemovesReports) {
  const fs::path out = TempDir("two_runs");
  ASSERT_EQ(Handjog("scenario " + kFixture + " --no-render --run-id first --out " + out.string()).exit_code, 1);
  ASSERT_EQ(Handjog("scenario " + kPassing + " --no-render --run-id second --out " + out.string()).exit_code, 0);
  const std::string html = ReadText(out / "index.html");
  EXPECT_NE(html.find("1 scenario: 1 passed, 0 failed."), std::string::npos) << html.substr(0, 3000);
  EXPECT_NE(html.find("<tr id=\"wall_stop\""), std::string::npos);
  const std::size_t earlier = html.find("<tr id=\"earlier-wall_stop_unguarded\"");
  ASSERT_NE(earlier, std::string::npos);
  EXPECT_NE(html.find("</td><td>first</td></tr>", earlier), std::string::npos);  // its run id
  const std::string finished =
      handjog::testing::ReadJson(out / "wall_stop_unguarded" / "report.json").value("finished_at", "");
  ASSERT_EQ(finished.size(), 20u) << finished;  // 2026-12-17T14:08:18Z
  EXPECT_NE(html.find(finished, earlier), std::string::npos);

  fs::create_directories(out / "mine");
  handjog::testing::WriteText(out / "mine" / "notes.txt", "not a report");
  const CommandResult clean = Handjog("scenario --clean --out " + out.string());
  EXPECT_EQ(clean.exit_code, 0) << clean.output;
  EXPECT_EQ(clean.output, "removed 2 earlier report folders from " + out.string() + "\n");
  EXPECT_FALSE(fs::exists(out / "wall_stop"));
  EXPECT_FALSE(fs::exists(out / "wall_stop_unguarded"));
  EXPECT_TRUE(fs::exists(out / "mine" / "notes.txt"));
  fs::remove_all(out);
}

// Progress goes to a terminal only: piped, stderr stays empty; under a pseudo
// terminal (script(1)) the line "scenarios 1/1  elapsed 0:00" is drawn and erased.
TEST(ScenarioCli, ProgressOnlyOnATerminal) {
  const fs::path out = TempDir("progress");
  const std::string cmd = std::string(HANDJOG_BINARY) + " scenario " + kPassing + " --no-render --out " + out.string();
  const CommandResult piped = RunCommand(cmd + " 2>&1 >/dev/null");
  EXPECT_EQ(piped.exit_code, 0) << piped.output;
  EXPECT_EQ(piped.output, "");
  if (!OnPath("script")) GTEST_SKIP() << "script (util-linux) not installed";
  const CommandResult tty = RunCommand("script -qec '" + cmd + "' /dev/null 2>&1");
  EXPECT_EQ(tty.exit_code, 0) << tty.output;
  EXPECT_NE(tty.output.find("\rscenarios 1/1  elapsed 0:0"), std::string::npos) << tty.output;
  EXPECT_NE(tty.output.find("\r\033[K"), std::string::npos) << tty.output;
  fs::remove_all(out);
}

}  // namespace
}  // namespace handjog::scenario
