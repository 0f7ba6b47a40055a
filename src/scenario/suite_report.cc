#include "scenario/suite_report.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "render/xml_text.h"
#include "scenario/junit_report.h"

namespace handjog::scenario {
namespace fs = std::filesystem;
namespace {

// fixed columns, wrapped text: a long description or file name never pushes a
// column off-screen
constexpr char kStyle[] = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:24px;color:#222;background:#fafafa}
h1{font-size:22px;margin:0 0 4px}
h2{font-size:17px;margin:28px 0 4px}
p.sum{margin:0 0 16px;color:#555}
p.sum a{color:#c62828;font-weight:600}
table{border-collapse:collapse;width:100%;table-layout:fixed;background:#fff;box-shadow:0 1px 3px rgba(0,0,0,.15)}
th,td{border-bottom:1px solid #ddd;padding:8px 10px;vertical-align:top;text-align:left;font-size:13px;overflow-wrap:anywhere}
th{background:#2d3e50;color:#fff;font-weight:600}
col.v{width:80px} col.n{width:24%} col.t{width:222px} col.f{width:24%}
.pass{color:#fff;background:#2e7d32;border-radius:4px;padding:2px 8px;font-weight:700;white-space:nowrap}
.fail{color:#fff;background:#c62828;border-radius:4px;padding:2px 8px;font-weight:700;white-space:nowrap}
tr.failed td{background:#fff5f5}
img.thumb{width:200px;max-width:100%;border:1px solid #ccc;display:block}
video{width:200px;max-width:100%;display:block;margin-top:6px}
ul{margin:0;padding-left:16px}
li.ok{color:#2e7d32} li.bad{color:#c62828;font-weight:600}
.d{color:#555}
.fig{color:#333}
a{color:#1565c0}
.links a{margin-right:8px}
code.cmd{display:block;margin-top:6px;padding:4px 6px;background:#f1f3f5;border:1px solid #ddd;
 font-size:12px;user-select:all;-webkit-user-select:all;white-space:pre-wrap;overflow-wrap:anywhere}
)";

// A path written under out_dir, relative to it, with '/' separators.
std::string Rel(const fs::path& path, const std::string& out_dir) {
  const fs::path base = fs::path(out_dir).lexically_normal();
  return path.lexically_normal()
      .lexically_relative(base.has_filename() ? base : base.parent_path())
      .generic_string();
}

std::string Link(const std::string& href, const std::string& text) {
  return "<a href=\"" + HtmlEscape(href) + "\">" + HtmlEscape(text) + "</a>";
}

std::string Fmt(double v, const char* f = "%.2f") {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

// A file the report names (relative to its folder), or "" when it names none.
std::string ReportFile(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) return "";
  const nlohmann::json& v = j[key];
  if (v.is_string()) return v.get<std::string>();
  // an object naming its file
  if (v.is_object())
    for (const char* k : {"file", "path"})
      if (v.contains(k) && v[k].is_string()) return v[k].get<std::string>();
  return "";
}

// One row of this run's table.
std::string Row(const ScenarioResult& r, const std::string& out_dir) {
  const nlohmann::json& j = r.report;
  const fs::path dir = fs::path(r.report_path).parent_path();
  const auto href = [&](const std::string& f) { return Rel(dir / f, out_dir); };
  std::string h = "<tr id=\"" + HtmlEscape(r.name) + "\"" + (r.passed ? "" : " class=\"failed\"") + ">";
  h += std::string("<td><span class=\"") + (r.passed ? "pass\">PASS" : "fail\">FAIL") + "</span></td>";

  // the name, the description, the run's key figures
  h += "<td><b>" + HtmlEscape(r.name) + "</b><br><span class=\"d\">" +
       HtmlEscape(j.value("description", "")) + "</span><br><span class=\"fig\">sim " +
       Fmt(j.value("sim_time_s", 0.0), "%.1f") + " s in " + Fmt(j.value("wall_time_s", 0.0)) +
       " s wall, " + std::to_string(j.value("control_cycles", 0L)) + " cycles (" +
       std::to_string(j.value("engaged_cycles", 0L)) + " engaged)";
  if (j.contains("status_cycles") && j["status_cycles"].is_object())
    for (const auto& [code, n] : j["status_cycles"].items())
      if (code != "ok" && n.is_number() && n.get<long>() > 0)
        h += "<br>" + HtmlEscape(code) + ": " + std::to_string(n.get<long>()) + " cycles";
  h += "</span></td>";

  // thumbnail: the frame at the failure, else the first frame; never a plot
  std::string thumb = ReportFile(j, "failure_frame");
  if (thumb.empty() && j.contains("frames") && j["frames"].is_array() && !j["frames"].empty() &&
      j["frames"][0].is_string())
    thumb = j["frames"][0].get<std::string>();
  h += "<td>";
  if (!thumb.empty())
    h += "<a href=\"" + HtmlEscape(href(thumb)) + "\"><img class=\"thumb\" src=\"" +
         HtmlEscape(href(thumb)) + "\" alt=\"" + HtmlEscape(r.name + ": " + thumb) + "\"></a>";
  else
    h += "<span class=\"d\">no frame rendered</span>";
  const std::string video = ReportFile(j, "video");
  if (!video.empty())
    h += "<video controls preload=\"metadata\" src=\"" + HtmlEscape(href(video)) + "\"></video>";
  h += "</td>";

  // the expectations, the failing ones first with measured vs limit and their instant
  h += "<td><ul>";
  for (int pass = 0; pass < 2; ++pass)
    for (const ExpectationResult& e : r.expectations) {
      if (e.passed != (pass == 1)) continue;
      h += std::string("<li class=\"") + (e.passed ? "ok\">ok " : "bad\">FAIL ") + HtmlEscape(e.name);
      if (!e.passed) {
        h += ": " + HtmlEscape(MeasuredVsLimit(e));
        if (e.failed_at_s) h += ", at " + Fmt(*e.failed_at_s, "%.3f") + " s";
      }
      h += "<br><span class=\"d\">" + HtmlEscape(e.detail) + "</span></li>";
    }
  h += "</ul></td>";

  // the files, and the command that replays the scenario
  h += "<td class=\"links\">" + Link(Rel(r.report_path, out_dir), "report.json");
  const std::string series = ReportFile(j, "series");
  if (!series.empty()) h += Link(href(series), series);
  if (!video.empty()) h += Link(href(video), video);
  if (j.contains("plots") && j["plots"].is_object()) {
    h += "<br>plots:";
    for (const auto& [what, f] : j["plots"].items())
      if (f.is_string() && !f.get<std::string>().empty()) h += " " + Link(href(f.get<std::string>()), what);
  }
  if (j.contains("frames") && j["frames"].is_array() && !j["frames"].empty()) {
    h += "<br>frames:";
    for (const nlohmann::json& f : j["frames"])
      if (f.is_string()) h += " " + Link(href(f.get<std::string>()), fs::path(f.get<std::string>()).stem().string());
  }
  if (j.contains("file") && j["file"].is_string()) {
    std::string cmd = "handjog scenario " + ShellQuote(j["file"].get<std::string>()) + " --out " +
                      ShellQuote(out_dir);
    if (!video.empty()) cmd += " --video";
    h += "<br>replay:<code class=\"cmd\">" + HtmlEscape(cmd) + "</code>";
  }
  h += "</td></tr>\n";
  return h;
}

}  // namespace

std::string HtmlEscape(const std::string& s) { return render::XmlEscape(s); }

std::string ShellQuote(const std::string& s) {
  const bool safe = !s.empty() && s.find_first_not_of(
                                      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                      "0123456789_-./=:+,@%") == std::string::npos;
  if (safe) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string SuiteReportHtml(const std::vector<ScenarioResult>& results,
                            const std::vector<ScenarioResult>& earlier,
                            const std::string& out_dir, const std::string& run_id) {
  // failures first, then by name
  std::vector<const ScenarioResult*> rows;
  for (const ScenarioResult& r : results) rows.push_back(&r);
  std::stable_sort(rows.begin(), rows.end(), [](const ScenarioResult* a, const ScenarioResult* b) {
    if (a->passed != b->passed) return !a->passed;
    return a->name < b->name;
  });
  int passed = 0;
  for (const auto& r : results) passed += r.passed ? 1 : 0;
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                  "<title>handjog scenarios</title><style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>handjog scenario suite</h1>\n<p class=\"sum\">" +
       std::to_string(results.size()) + (results.size() == 1 ? " scenario: " : " scenarios: ") +
       std::to_string(passed) + " passed, " +
       std::to_string(results.size() - passed) + " failed";
  if (passed < static_cast<int>(results.size())) {
    h += ":";
    for (const ScenarioResult* r : rows)
      if (!r->passed) h += " <a href=\"#" + HtmlEscape(r->name) + "\">" + HtmlEscape(r->name) + "</a>";
  }
  h += ". Verdicts come from the MuJoCo twin's ground truth.";
  if (!run_id.empty()) h += " Run " + HtmlEscape(run_id) + ".";
  h += "</p>\n";
  h += "<table><colgroup><col class=\"v\"><col class=\"n\"><col class=\"t\"><col><col class=\"f\">"
       "</colgroup><thead><tr><th>verdict</th><th>scenario</th><th>frame</th>"
       "<th>expectations</th><th>files</th></tr></thead><tbody>\n";
  for (const ScenarioResult* r : rows) h += Row(*r, out_dir);
  h += "</tbody></table>\n";

  // what earlier runs left in the folder, newest first, apart from this run
  if (!earlier.empty()) {
    std::vector<const ScenarioResult*> old;
    for (const ScenarioResult& r : earlier) old.push_back(&r);
    std::stable_sort(old.begin(), old.end(), [](const ScenarioResult* a, const ScenarioResult* b) {
      const std::string ta = a->report.value("finished_at", ""), tb = b->report.value("finished_at", "");
      return ta != tb ? ta > tb : a->name < b->name;
    });
    h += "<h2 id=\"earlier\">Earlier runs in this folder</h2>\n<p class=\"d\">" +
         std::to_string(old.size()) +
         " reports not of this run (<code>handjog scenario --clean</code> removes them).</p>\n"
         "<table class=\"earlier\"><colgroup><col class=\"v\"><col class=\"n\"><col><col>"
         "</colgroup><thead><tr><th>verdict</th><th>scenario</th><th>finished (UTC)</th>"
         "<th>run</th></tr></thead><tbody>\n";
    for (const ScenarioResult* r : old) {
      const std::string at = r->report.value("finished_at", "");
      h += std::string("<tr id=\"earlier-") + HtmlEscape(r->name) + "\"><td><span class=\"" +
           (r->passed ? "pass\">PASS" : "fail\">FAIL") + "</span></td><td>" +
           Link(Rel(r->report_path, out_dir), r->name) + "</td><td>" +
           HtmlEscape(at.empty() ? "unknown" : at) + "</td><td>" +
           HtmlEscape(r->report.value("run_id", "")) + "</td></tr>\n";
    }
    h += "</tbody></table>\n";
  }
  h += "</body></html>\n";
  return h;
}

ScenarioResult LoadReportedResult(const std::string& report_path) {
  ScenarioResult r;
  std::ifstream in(report_path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("scenario") || !j["scenario"].is_string() ||
      !j.contains("passed") || !j["passed"].is_boolean())
    return r;  // half-written by a run still going, or not ours: left out
  const fs::path dir = fs::path(report_path).parent_path();
  r.name = j["scenario"].get<std::string>();
  r.passed = j["passed"].get<bool>();
  r.report = j;
  r.report_path = report_path;
  const auto number = [](const nlohmann::json& o, const char* k) {
    return o.contains(k) && o[k].is_number() ? o[k].get<double>() : 0.0;
  };
  if (j.contains("first_failure_s") && j["first_failure_s"].is_number())
    r.first_failure_s = j["first_failure_s"].get<double>();
  if (j.contains("expectations") && j["expectations"].is_array())
    for (const nlohmann::json& e : j["expectations"]) {
      if (!e.is_object()) continue;
      ExpectationResult x;
      x.name = e.value("name", "");
      x.passed = e.value("passed", false);
      x.detail = e.value("detail", "");
      x.measured = number(e, "measured");
      x.limit = number(e, "limit");
      x.unit = e.contains("unit") && e["unit"].is_string() ? e["unit"].get<std::string>() : "";
      if (e.contains("failed_at_s") && e["failed_at_s"].is_number())
        x.failed_at_s = e["failed_at_s"].get<double>();
      r.expectations.push_back(x);
    }
  if (j.contains("frames") && j["frames"].is_array())
    for (const nlohmann::json& f : j["frames"])
      if (f.is_string()) r.frames.push_back((dir / f.get<std::string>()).string());
  if (j.contains("plots") && j["plots"].is_object()) {
    const nlohmann::json& p = j["plots"];
    const auto plot = [&](const char* k) {
      return p.contains(k) && p[k].is_string() && !p[k].get<std::string>().empty()
                 ? (dir / p[k].get<std::string>()).string()
                 : std::string();
    };
    r.plots.response = plot("response");
    r.plots.walls = plot("walls");
    r.plots.timeline = plot("timeline");
    r.plots.paths = plot("paths");
  }
  if (j.contains("video") && j["video"].is_string()) r.video = (dir / j["video"].get<std::string>()).string();
  return r;
}

int CleanReports(const std::string& out_dir) {
  int removed = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(out_dir, ec)) {
    const fs::path report = e.path() / "report.json";
    if (!e.is_directory(ec) || e.is_symlink(ec) || !fs::is_regular_file(report, ec)) continue;
    if (LoadReportedResult(report.string()).name.empty()) continue;  // not a handjog report
    fs::remove_all(e.path(), ec);
    if (ec) throw std::runtime_error("cannot remove " + e.path().string() + ": " + ec.message());
    ++removed;
  }
  return removed;
}

std::string WriteSuiteReport(const std::vector<ScenarioResult>& results,
                             const std::string& out_dir, const std::string& run_id) {
  const fs::path path = fs::path(out_dir) / "index.html";
  // a name of its own: runs into the same folder may write the index at once
  const fs::path tmp = fs::path(out_dir) / ("index.html." + std::to_string(::getpid()) + ".tmp");
  fs::create_directories(out_dir);
  // this run's results, those of its other processes (the same run id), and the
  // reports earlier runs left here
  std::vector<ScenarioResult> now = results, earlier;
  std::set<std::string> seen;
  for (const ScenarioResult& r : results) seen.insert(r.name);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(out_dir, ec)) {
    const fs::path report = e.path() / "report.json";
    if (!e.is_directory(ec) || !fs::exists(report, ec)) continue;
    ScenarioResult r = LoadReportedResult(report.string());
    if (r.name.empty() || seen.count(r.name) != 0) continue;
    seen.insert(r.name);
    const bool ours = !run_id.empty() && r.report.value("run_id", "") == run_id;
    (ours ? now : earlier).push_back(std::move(r));
  }
  {
    std::ofstream out(tmp);
    out << SuiteReportHtml(now, earlier, out_dir, run_id);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
  return path.string();
}

}  // namespace handjog::scenario
