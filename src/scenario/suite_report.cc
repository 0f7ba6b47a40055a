#include "scenario/suite_report.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

namespace handjog::scenario {
namespace fs = std::filesystem;
namespace {

constexpr char kStyle[] = R"(
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:24px;color:#222;background:#fafafa}
h1{font-size:22px;margin:0 0 4px}
p.sum{margin:0 0 16px;color:#555}
table{border-collapse:collapse;width:100%;background:#fff;box-shadow:0 1px 3px rgba(0,0,0,.15)}
th,td{border-bottom:1px solid #ddd;padding:8px 10px;vertical-align:top;text-align:left;font-size:13px}
th{background:#2d3e50;color:#fff;font-weight:600}
td.v{font-weight:700;font-size:14px;white-space:nowrap}
.pass{color:#fff;background:#2e7d32;border-radius:4px;padding:2px 8px}
.fail{color:#fff;background:#c62828;border-radius:4px;padding:2px 8px}
img.thumb{width:200px;border:1px solid #ccc;display:block}
ul{margin:0;padding-left:16px}
li.ok{color:#2e7d32} li.bad{color:#c62828;font-weight:600}
.d{color:#555}
a{color:#1565c0}
.links a{margin-right:8px;white-space:nowrap}
td.n{white-space:nowrap}
)";

// A path written under out_dir, relative to it, with '/' separators.
std::string Rel(const std::string& path, const std::string& out_dir) {
  if (path.empty()) return "";
  const fs::path base = fs::path(out_dir).lexically_normal();
  const fs::path p = fs::path(path).lexically_normal();
  return p.lexically_relative(base.has_filename() ? base : base.parent_path()).generic_string();
}

std::string Link(const std::string& href, const std::string& text) {
  return "<a href=\"" + HtmlEscape(href) + "\">" + HtmlEscape(text) + "</a>";
}

std::string Fmt(double v, const char* f = "%.2f") {
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

}  // namespace

std::string HtmlEscape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string SuiteReportHtml(const std::vector<ScenarioResult>& results,
                            const std::string& out_dir) {
  int passed = 0;
  for (const auto& r : results) passed += r.passed ? 1 : 0;
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                  "<title>handjog scenarios</title><style>";
  h += kStyle;
  h += "</style></head><body>\n<h1>handjog scenario suite</h1>\n<p class=\"sum\">" +
       std::to_string(results.size()) + " scenarios: " + std::to_string(passed) + " passed, " +
       std::to_string(results.size() - passed) +
       " failed. Verdicts come from the MuJoCo twin's ground truth.</p>\n";
  h += "<table><thead><tr><th>scenario</th><th>verdict</th><th>thumbnail</th>"
       "<th>expectations</th><th>key figures</th><th>files</th></tr></thead><tbody>\n";
  for (const auto& r : results) {
    const nlohmann::json& j = r.report;
    h += "<tr id=\"" + HtmlEscape(r.name) + "\"><td class=\"n\"><b>" + HtmlEscape(r.name) +
         "</b><br><span class=\"d\">" + HtmlEscape(j.value("description", "")) + "</span></td>";
    h += std::string("<td class=\"v\"><span class=\"") + (r.passed ? "pass\">PASS" : "fail\">FAIL") +
         "</span></td>";

    // thumbnail: the middle frame, else the response plot
    std::string thumb;
    if (!r.frames.empty()) thumb = Rel(r.frames[r.frames.size() / 2], out_dir);
    else if (!r.plots.response.empty()) thumb = Rel(r.plots.response, out_dir);
    h += "<td>";
    if (!thumb.empty())
      h += "<a href=\"" + HtmlEscape(thumb) + "\"><img class=\"thumb\" src=\"" + HtmlEscape(thumb) +
           "\" alt=\"" + HtmlEscape(r.name) + "\"></a>";
    else
      h += "<span class=\"d\">not rendered</span>";
    h += "</td><td><ul>";
    for (const auto& e : r.expectations)
      h += std::string("<li class=\"") + (e.passed ? "ok" : "bad") + "\">" +
           (e.passed ? "ok " : "FAIL ") + HtmlEscape(e.name) + ": " + HtmlEscape(e.detail) + "</li>";
    h += "</ul></td><td>";

    // key figures: time, cycles, the safety codes raised and what each expectation measured
    h += "sim " + Fmt(j.value("sim_time_s", 0.0), "%.1f") + " s in " +
         Fmt(j.value("wall_time_s", 0.0)) + " s wall<br>";
    h += std::to_string(j.value("control_cycles", 0L)) + " cycles, " +
         std::to_string(j.value("engaged_cycles", 0L)) + " engaged<br>";
    if (j.contains("status_cycles"))
      for (const auto& [code, n] : j["status_cycles"].items())
        if (code != "ok" && n.get<long>() > 0)
          h += HtmlEscape(code) + ": " + std::to_string(n.get<long>()) + " cycles<br>";
    for (const auto& e : r.expectations)
      if (!e.unit.empty())
        h += HtmlEscape(e.name) + ": " + Fmt(e.measured) + " " + HtmlEscape(e.unit) +
             " (limit " + Fmt(e.limit) + ")<br>";
    h += "</td><td class=\"links\">";
    if (!r.report_path.empty()) h += Link(Rel(r.report_path, out_dir), "report.json") + "<br>";
    if (!r.plots.response.empty())
      h += "plots: " + Link(Rel(r.plots.response, out_dir), "response") +
           Link(Rel(r.plots.walls, out_dir), "walls") +
           Link(Rel(r.plots.timeline, out_dir), "timeline") +
           (r.plots.paths.empty() ? "" : Link(Rel(r.plots.paths, out_dir), "paths")) + "<br>";
    if (!r.video.empty()) h += Link(Rel(r.video, out_dir), "video.mp4") + "<br>";
    if (j.contains("series")) h += Link(r.name + "/" + j["series"].get<std::string>(), "series.csv") + "<br>";
    if (!r.frames.empty()) {
      h += "frames:";
      for (const auto& f : r.frames) {
        const std::string rel = Rel(f, out_dir);
        h += " " + Link(rel, fs::path(f).stem().string().substr(6));
      }
    }
    h += "</td></tr>\n";
  }
  h += "</tbody></table>\n</body></html>\n";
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
  if (j.contains("expectations") && j["expectations"].is_array())
    for (const nlohmann::json& e : j["expectations"]) {
      if (!e.is_object()) continue;
      ExpectationResult x;
      x.name = e.value("name", "");
      x.passed = e.value("passed", false);
      x.detail = e.value("detail", "");
      r.expectations.push_back(x);
    }
  if (j.contains("frames") && j["frames"].is_array())
    for (const nlohmann::json& f : j["frames"])
      if (f.is_string()) r.frames.push_back((dir / f.get<std::string>()).string());
  if (j.contains("plots") && j["plots"].is_object()) {
    const nlohmann::json& p = j["plots"];
    if (p.value("response", "") != "") r.plots.response = (dir / p.value("response", "")).string();
    if (p.value("walls", "") != "") r.plots.walls = (dir / p.value("walls", "")).string();
    if (p.value("timeline", "") != "") r.plots.timeline = (dir / p.value("timeline", "")).string();
    if (p.value("paths", "") != "") r.plots.paths = (dir / p.value("paths", "")).string();
  }
  if (j.contains("video") && j["video"].is_string()) r.video = (dir / j["video"].get<std::string>()).string();
  return r;
}

std::string WriteSuiteReport(const std::vector<ScenarioResult>& results,
                             const std::string& out_dir) {
  const fs::path path = fs::path(out_dir) / "index.html";
  // a name of its own: runs into the same folder may write the index at once
  const fs::path tmp = fs::path(out_dir) / ("index.html." + std::to_string(::getpid()) + ".tmp");
  fs::create_directories(out_dir);
  // this run's results, then what earlier runs reported here, by name
  std::vector<ScenarioResult> all = results;
  std::set<std::string> seen;
  for (const ScenarioResult& r : results) seen.insert(r.name);
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(out_dir, ec)) {
    const fs::path report = e.path() / "report.json";
    if (!e.is_directory(ec) || !fs::exists(report, ec)) continue;
    ScenarioResult r = LoadReportedResult(report.string());
    if (r.name.empty() || seen.count(r.name) != 0) continue;
    seen.insert(r.name);
    all.push_back(std::move(r));
  }
  std::sort(all.begin(), all.end(),
            [](const ScenarioResult& a, const ScenarioResult& b) { return a.name < b.name; });
  {
    std::ofstream out(tmp);
    out << SuiteReportHtml(all, out_dir);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
  return path.string();
}

}  // namespace handjog::scenario
