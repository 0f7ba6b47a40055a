#pragma once
// The suite report: DIR/index.html, one row per scenario with its verdict, key
// figures, a thumbnail and links to its report, frames, plots, series and video.
// Self-contained: inline CSS, no script, no external asset, so it opens offline.

#include <string>
#include <vector>

#include "scenario/runner.h"

namespace handjog::scenario {

// Writes out_dir/index.html (atomically, via a .tmp file) and returns its path.
// Links are relative to out_dir, where RunScenario wrote each <name>/ folder. The
// page lists `results` and every other scenario already reported in out_dir
// (<name>/report.json), so separate runs into one folder (one CTest per scenario)
// add up to one suite. Throws std::runtime_error when the file cannot be written.
std::string WriteSuiteReport(const std::vector<ScenarioResult>& results,
                             const std::string& out_dir);

// A result read back from a report.json RunScenario wrote (name, verdict,
// expectations, files; no recording). Empty name when the file is not one.
ScenarioResult LoadReportedResult(const std::string& report_path);

// The page itself (for tests).
std::string SuiteReportHtml(const std::vector<ScenarioResult>& results,
                            const std::string& out_dir);

// Escapes & < > " ' for HTML text and attributes.
std::string HtmlEscape(const std::string& s);

}  // namespace handjog::scenario
