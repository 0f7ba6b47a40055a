#pragma once
// The suite report: DIR/index.html, one row per scenario with its verdict, key
// figures, a thumbnail and links to its report, frames, plots, series and video.
// Self-contained: inline CSS, no script, no external asset, so it opens offline.

#include <string>
#include <vector>

#include "scenario/runner.h"

namespace handjog::scenario {

// Writes out_dir/index.html (atomically, via a .tmp file) and returns its path.
// Links are relative to out_dir, where RunScenario wrote each <name>/ folder.
// Throws std::runtime_error when the file cannot be written.
std::string WriteSuiteReport(const std::vector<ScenarioResult>& results,
                             const std::string& out_dir);

// The page itself (for tests).
std::string SuiteReportHtml(const std::vector<ScenarioResult>& results,
                            const std::string& out_dir);

// Escapes & < > " ' for HTML text and attributes.
std::string HtmlEscape(const std::string& s);

}  // namespace handjog::scenario
