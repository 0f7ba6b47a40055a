#include "scenario/junit_report.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "render/xml_text.h"

namespace handjog::scenario {
namespace {

std::string Num(double v, const char* f = "%.4g") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string Attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + render::XmlEscape(value) + "\"";
}

}  // namespace
std::string MeasuredVsLimit(const ExpectationResult& e) {
  const std::string unit = e.unit.empty() ? "" : " " + e.unit;
  return "measured " + Num(e.measured) + unit + ", limit " + Num(e.limit) + unit;
}

std::string JUnitXml(const std::vector<ScenarioResult>& results, const JUnitSuite& suite) {
  int failures = 0;
  for (const ScenarioResult& r : results) failures += r.passed ? 0 : 1;
  const std::string counts = Attr("tests", std::to_string(results.size())) +
                             Attr("failures", std::to_string(failures)) + Attr("errors", "0");
  const std::string time = Attr("time", Num(suite.time_s, "%.3f"));
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites" + Attr("name", "handjog") + counts + time + ">\n";
  x += "  <testsuite" + Attr("name", "handjog.scenario") + counts + Attr("skipped", "0") + time;
  if (!suite.timestamp.empty()) x += Attr("timestamp", suite.timestamp);
  x += ">\n";
  if (!suite.run_id.empty())
    x += "    <properties>\n      <property" + Attr("name", "run_id") + Attr("value", suite.run_id) +
         "/>\n    </properties>\n";
  for (const ScenarioResult& r : results) {
    x += "    <testcase" + Attr("name", r.name) + Attr("classname", "handjog.scenario") +
         Attr("time", Num(r.report.value("wall_time_s", 0.0), "%.3f")) +
         Attr("assertions", std::to_string(r.expectations.size()));
    if (r.passed && r.report_path.empty()) {
      x += "/>\n";
      continue;
    }
    x += ">\n";
    // each failing expectation: measured vs limit in the message, what a person
    // needs to look further in the body
    for (const ExpectationResult& e : r.expectations) {
      if (e.passed) continue;
      std::string body = e.detail + "\n";
      if (e.failed_at_s) body += "first failed at " + Num(*e.failed_at_s, "%.3f") + " s simulated\n";
      if (!r.report_path.empty()) body += "report: " + r.report_path + "\n";
      x += "      <failure" + Attr("message", e.name + ": " + MeasuredVsLimit(e)) +
           Attr("type", "expectation") + ">" + render::XmlEscape(body) + "</failure>\n";
    }
    if (!r.report_path.empty())
      x += "      <system-out>" + render::XmlEscape("report: " + r.report_path) + "</system-out>\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

void WriteJUnit(const std::string& path, const std::vector<ScenarioResult>& results,
                const JUnitSuite& suite) {
  namespace fs = std::filesystem;
  const fs::path tmp = path + "." + std::to_string(::getpid()) + ".tmp";
  {
    std::ofstream out(tmp);
    out << JUnitXml(results, suite);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

}  // namespace handjog::scenario
