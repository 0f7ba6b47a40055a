#pragma once
// The scenario runner: loads a scenario, runs the full control stack closed loop
// against the MuJoCo twin on one simulated clock (deterministic, lockstep, faster
// than real time), judges the expectations from ground truth, renders the frames
// asked for and writes DIR/<name>/report.json.

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "log/mcap_writer.h"
#include "scenario/monitors.h"
#include "scenario/live_view.h"
#include "scenario/series_recorder.h"
#include "scenario/scenario_plots.h"
#include "scenario/scenario_resources.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {

struct RunOptions {
  std::string out_dir = "out";   // reports and frames go to out_dir/<name>/
  bool render = true;            // render the frames the scenario asks for
  bool write = true;             // write report.json and frames
  bool video = false;            // also write out_dir/<name>/video.mp4 (needs render)
  bool view = false;             // show the run in a window (live_view.h), paced
  LiveViewOptions view_options;
  std::string view_snapshot;     // with view: write the last frame shown here (PNG)
  // the cell model, URDF and safety config loaded once (not owned; must serve the
  // scenario: ScenarioResources::Serves); null: loaded from the scenario's files
  const ScenarioResources* resources = nullptr;
  // written into report.json as "run_id": the reports of one run (one invocation,
  // or one CTest run of many processes) carry the same id, so the suite page shows
  // that run only (suite_report.h); empty: no id written
  std::string run_id;
  // not owned; when set, every use of OSMesa (the frames, the video, the plots) holds
  // it, so runs on several threads render one at a time (render/plot.h allows one
  // thread at a time) while their physics runs in parallel
  std::mutex* render_mutex = nullptr;
  // also write out_dir/<name>/run.mcap (mcap_observer.h), listed in report.json as
  // "mcap" (needs write)
  bool mcap = false;
  // write the run's MCAP to this file instead (with or without write); empty: as `mcap`
  std::string mcap_path;
  log::McapOptions mcap_options;
  // the log's thread (McapRunInfo::threaded, queue_slots); the file is the same
  // either way, which tests show
  bool mcap_threaded = true;
  int mcap_queue_slots = 128;
};

struct ScenarioResult {
  std::string name;
  bool passed = false;
  std::vector<ExpectationResult> expectations;
  std::optional<double> first_failure_s;   // s, the earliest failed_at_s; empty if passed
  std::string report_path;       // empty when not written
  std::vector<std::string> frames;  // the stills (at least one when rendered)
  std::string failure_frame;     // the frame of the first failure; empty if passed
  nlohmann::json report;         // what report.json holds
  Recording recording;           // one sample per control cycle (series_recorder.h)
  PlotFiles plots;               // empty paths when not rendered
  std::string video;             // video.mp4 path, empty when not asked for
  std::string mcap;              // run.mcap path, empty when not asked for
  long view_frames = 0;          // frames shown in the window
};

// The control stack's configuration for a scenario's robot, safety config, mode and
// options (what `handjog run` uses too, from its flags). Loads the URDF and the
// safety file: throws InputError for either.
stack::StackConfig MakeStackConfig(const ScenarioSpec& spec);
// Same over a robot model and safety config already loaded (spec.robot and
// spec.safety are not read).
stack::StackConfig MakeStackConfig(const ScenarioSpec& spec, const kinematics::RobotModel& robot,
                                   const safety::SafetyConfig& safety);

// Runs one scenario. Throws InputError for bad input (files, names, values) before
// anything moves; a failed expectation is a result, not an exception. With
// options.resources set, the run loads only the trace: the twin gets its own
// mjData over the shared model (whose timestep a physics_dt_s may not change), so
// runs on several threads may share one ScenarioResources. Throws
// std::invalid_argument when those resources do not serve the scenario.
ScenarioResult RunScenario(const ScenarioSpec& spec, const RunOptions& options);

}  // namespace handjog::scenario
