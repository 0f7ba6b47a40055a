#pragma once
// The suite report: DIR/index.html, one row per scenario of this run, failures
// first and each linked from the summary line; a row holds the verdict, the
// description, the failing expectations (measured vs limit), a thumbnail of a real
// frame (the failure frame when there is one), links to the report, plots, series
// and frames, the video inline, and the command that replays the scenario. Reports
// that earlier runs left in DIR are listed apart, with their dates.
// Self-contained: inline CSS, no script, no external asset, so it opens offline.

#include <string>
#include <vector>

#include "scenario/runner.h"

namespace handjog::scenario {

// Writes out_dir/index.html (atomically, via a .tmp file) and returns its path.
// Links are relative to out_dir, where RunScenario wrote each <name>/ folder. This
// run is `results` plus every report in out_dir whose "run_id" is `run_id` (not
// empty): separate processes of one run (one CTest per scenario) add up to one
// suite. Every other report in out_dir is an earlier run's, listed apart. Throws
// std::runtime_error when the file cannot be written.
std::string WriteSuiteReport(const std::vector<ScenarioResult>& results,
                             const std::string& out_dir, const std::string& run_id = "");

// A result read back from a report.json RunScenario wrote (name, verdict,
// expectations with their figures, files; no recording). Empty name when the file
// is not one.
ScenarioResult LoadReportedResult(const std::string& report_path);

// Removes every folder directly under out_dir that holds a handjog report.json
// (LoadReportedResult reads it), and nothing else; returns how many. For
// `handjog scenario --clean`. Throws std::runtime_error when one cannot be removed.
int CleanReports(const std::string& out_dir);

// The page itself (for tests): `results` this run's, `earlier` the other reports.
std::string SuiteReportHtml(const std::vector<ScenarioResult>& results,
                            const std::vector<ScenarioResult>& earlier,
                            const std::string& out_dir, const std::string& run_id = "");

// Escapes & < > " ' for HTML text and attributes.
std::string HtmlEscape(const std::string& s);

// `s` as one shell word: unchanged when it holds only safe characters, else in
// single quotes.
std::string ShellQuote(const std::string& s);

}  // namespace handjog::scenario
