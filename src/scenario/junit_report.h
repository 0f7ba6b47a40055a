#pragma once
// JUnit XML for CI: `handjog scenario --junit FILE`. One <testsuite
// name="handjog.scenario"> inside <testsuites>, one <testcase classname="handjog.scenario"
// name="<scenario>" time="<wall s>"> per scenario, and one <failure> per failing
// expectation whose message says measured vs limit and whose body adds the detail,
// the failure's instant and the report's path. The shape is the Jenkins / Surefire
// one that GitHub Actions reporters, GitLab and Jenkins read; tests/junit.xsd is
// its schema and a test validates our output against it with xmllint.

#include <string>
#include <vector>

#include "scenario/runner.h"

namespace handjog::scenario {

// What the <testsuite> element says besides its cases.
struct JUnitSuite {
  std::string run_id;        // a <property name="run_id">, when not empty
  std::string timestamp;     // UTC start, "2026-12-17T14:08:18" (no zone, as the schema wants)
  double time_s = 0.0;       // the suite's wall time
};

// The XML document for `results`, in their order.
std::string JUnitXml(const std::vector<ScenarioResult>& results, const JUnitSuite& suite);

// Writes JUnitXml to `path` through a temporary beside it and a rename. Throws
// std::runtime_error when it cannot be written.
void WriteJUnit(const std::string& path, const std::vector<ScenarioResult>& results,
                const JUnitSuite& suite);

// "measured 9.51 mm, limit 0 mm": an expectation's figure against its limit.
std::string MeasuredVsLimit(const ExpectationResult& e);

// (XML text: render::XmlEscape, render/xml_text.h)

}  // namespace handjog::scenario
