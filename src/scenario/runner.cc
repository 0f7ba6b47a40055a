#include "scenario/runner.h"

#include <stdlib.h>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <system_error>

#include "backend/sim/sim_backend.h"
#include "core/errors.h"
#include "hand/trace.h"
#include "hand/trace_source.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config_yaml.h"
#include "scenario/closed_loop.h"
#include "scenario/frame_writer.h"
#include "scenario/egm_loop.h"
#include "scenario/labcomm_loop.h"
#include "scenario/mcap_observer.h"
#include "scenario/monitors_safety.h"
#include "scenario/hand_view.h"
#include "scenario/live_view.h"
#include "scenario/scenario_plots.h"
#include "scenario/series_recorder.h"
#include "scenario/teach_hook.h"
#include "scenario/video_observer.h"
#include "safety/safety_config.h"
#include "stack/control_stack.h"

namespace handjog::scenario {
namespace fs = std::filesystem;

stack::StackConfig MakeStackConfig(const ScenarioSpec& spec) {
  return MakeStackConfig(spec, kinematics::RobotModel::FromUrdfFile(spec.robot),
                         safety::LoadSafetyConfig(spec.safety));
}

stack::StackConfig MakeStackConfig(const ScenarioSpec& spec, const kinematics::RobotModel& robot,
                                   const safety::SafetyConfig& safety) {
  stack::StackConfig c;
  c.robot = robot;
  c.safety = safety;
  c.period_s = spec.control_period_s;
  c.mode = spec.mode == "joint"       ? teleop::TeleopMode::kJoint
           : spec.mode == "imitation" ? teleop::TeleopMode::kImitation
           : spec.mode == "menu"      ? teleop::TeleopMode::kIdle
                                      : teleop::TeleopMode::kLinear;
  c.teleop.scaling = spec.scaling == "precise" ? teleop::ImitationScaling::kPrecise
                     : spec.scaling == "big"   ? teleop::ImitationScaling::kBig
                                               : teleop::ImitationScaling::kNormal;
  static const char* const kDims[] = {"trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"};
  for (const std::string& d : spec.neglect)
    for (int i = 0; i < 6; ++i)
      if (d == kDims[i]) c.teleop.dimension_enabled[i] = false;
  c.teleop.single_dimension_lock = spec.single_dimension_lock;
  c.teleop.plane_control = spec.plane_control;
  c.teleop.thumb_gestures = spec.thumb_gestures;
  c.teleop.imitation_cutoff_hz = spec.imitation_cutoff_hz;
  c.joint = spec.joint - 1;
  c.teleop.sphere_modulation = spec.sphere_modulation;
  c.teleop.speed = spec.speed == "slow"   ? teleop::SpeedOption::kSlow
                   : spec.speed == "fast" ? teleop::SpeedOption::kFast
                                          : teleop::SpeedOption::kMedium;
  return c;
}

namespace {

// The twin and the controller must agree on the arm, or nothing else means much.
void CheckModelsAgree(const ScenarioSpec& spec, const kinematics::RobotModel& robot,
                      const backend::SimBackend& sim) {
  const Isometry3d tcp = kinematics::TcpPose(robot, spec.start_q);
  const int site = sim.tcp_site();
  const Vector3d p(sim.data()->site_xpos[3 * site], sim.data()->site_xpos[3 * site + 1],
                   sim.data()->site_xpos[3 * site + 2]);
  const double err = (tcp.translation() - p).norm();
  if (err > 1e-6)
    throw InputError(spec.file, 0,
                     "the URDF " + spec.robot + " and the MJCF " + spec.cell +
                         " disagree on the TCP position by " + std::to_string(err * 1e3) + " mm");
}

// A fresh, empty directory of its own for a run's action library: mkdtemp makes the
// name unique, so runs on two threads (or two processes) never share one.
fs::path MakeTempLibraryDir(const std::string& scenario) {
  std::string templ =
      (fs::temp_directory_path() / ("handjog_actions_" + scenario + "_XXXXXX")).string();
  if (!::mkdtemp(templ.data()))
    throw std::runtime_error("cannot make a temporary directory " + templ + ": " +
                             std::error_code(errno, std::generic_category()).message());
  return templ;
}

// Removes a temporary directory when the run ends, however it ends (empty: none).
struct TempDirRemover {
  fs::path dir;
  ~TempDirRemover() {
    std::error_code ec;
    if (!dir.empty()) fs::remove_all(dir, ec);
  }
};

// Holds the render mutex when there is one (RunOptions::render_mutex).
std::unique_lock<std::mutex> RenderLock(std::mutex* m) {
  return m ? std::unique_lock<std::mutex>(*m) : std::unique_lock<std::mutex>();
}

// An observer that renders, run under the render mutex: the physics of runs on
// other threads goes on while this one draws.
class RenderSerialized final : public LoopObserver {
 public:
  RenderSerialized(LoopObserver* inner, std::mutex* m) : inner_(inner), m_(m) {}
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend& twin) override {
    const auto lock = RenderLock(m_);
    inner_->OnCycle(now, step, twin);
  }
  void OnPhysicsStep(const backend::SimBackend& twin) override {
    const auto lock = RenderLock(m_);
    inner_->OnPhysicsStep(twin);
  }

 private:
  LoopObserver* inner_;
  std::mutex* m_;
};

// Ends the frame writer and the video (their GL contexts) under the render mutex,
// however the run ends.
struct RenderersRelease {
  std::mutex* m;
  std::unique_ptr<FrameWriter>* frames;
  std::unique_ptr<VideoObserver>* video;
  ~RenderersRelease() {
    const auto lock = RenderLock(m);
    frames->reset();
    video->reset();
  }
};

// Now as UTC ISO 8601, to the second ("2026-12-17T14:08:18Z").
std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

nlohmann::json ExpectationJson(const ExpectationResult& e) {
  nlohmann::json j = {{"name", e.name},   {"passed", e.passed}, {"measured", e.measured},
                      {"limit", e.limit}, {"unit", e.unit},     {"detail", e.detail}};
  for (const auto& [k, v] : e.figures) j["figures"][k] = v;
  for (const auto& [k, v] : e.labels) j["labels"][k] = v;
  if (e.failed_at_s) j["failed_at_s"] = *e.failed_at_s;
  return j;
}

}  // namespace

ScenarioResult RunScenario(const ScenarioSpec& spec, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();

  // configure everything before anything moves: bad input stops here; files loaded
  // once for many runs come with the options
  const ScenarioResources* shared = options.resources;
  if (shared && !shared->Serves(spec))
    throw std::invalid_argument(spec.file + ": the preloaded resources (" + shared->cell_path() +
                                ", " + shared->robot_path() + ", " + shared->safety_path() +
                                ") are not the scenario's");
  const stack::StackConfig config = shared ? MakeStackConfig(spec, shared->robot(), shared->safety())
                                           : MakeStackConfig(spec);
  const hand::Trace trace = hand::LoadTraceFile(spec.trace);
  // the run's end, and no still asked for past it (with duration_s given, the
  // scenario's reader checked that already)
  const double duration = spec.duration_s > 0.0 ? spec.duration_s : trace.duration_s;
  if (!spec.render.times_s.empty() && spec.render.times_s.back() > duration) {
    char what[160];
    std::snprintf(what, sizeof what,
                  "render time %g s is past the scenario's end (%g s, the length of its trace)",
                  spec.render.times_s.back(), duration);
    throw InputError(spec.file, spec.render.times_line, what);
  }
  std::unique_ptr<backend::SimBackend> sim = shared ? backend::SimBackend::Share(shared->model(), spec.cell)
                                                    : backend::SimBackend::Load(spec.cell);
  if (spec.physics_dt_s > 0.0) {
    try {
      sim->SetTimestep(spec.physics_dt_s);
    } catch (const InputError& e) {
      throw InputError(spec.file, 0, std::string("physics_dt_s: ") + e.what());
    }
  }
  sim->Reset(spec.start_q, spec.start_gripper);
  // a start outside a joint range, beyond a wall or touching an obstacle is bad
  // input, judged on the twin's ground truth like the run itself
  CheckStartState(*sim, spec.file);
  CheckModelsAgree(spec, config.robot, *sim);

  stack::ControlStack stack;
  try {
    stack.Configure(config);
  } catch (const std::invalid_argument& e) {
    throw InputError(spec.file, 0, e.what());
  }
  std::vector<std::unique_ptr<Monitor>> monitors;
  const MonitorContext context{*sim, config.safety, spec.file};
  for (const auto& e : spec.expect) monitors.push_back(MakeMonitor(e, context));
  monitors.push_back(MakePhysicsMonitor());

  // the frame writer checks its camera before the scenario's folder exists; every
  // rendered scenario gets at least one frame (the end, when it asks for none)
  const fs::path dir = fs::path(options.out_dir) / spec.name;
  const TimeNs end = SecondsToNs(duration);
  std::mutex* const render_mutex = options.render_mutex;
  std::unique_ptr<FrameWriter> frames;
  std::unique_ptr<VideoObserver> video;
  const RenderersRelease release{render_mutex, &frames, &video};
  if (options.render && options.write) {
    const auto lock = RenderLock(render_mutex);
    frames = std::make_unique<FrameWriter>(spec, *sim, dir.string(), end,
                                           config.safety.wall_margin);
  }
  if (options.write) fs::create_directories(dir);

  // one simulated clock drives everything
  hand::TraceSource source(trace);
  std::vector<LoopObserver*> observers;
  for (auto& m : monitors) observers.push_back(m.get());
  // teaching mode: a fresh action library for the run (seeded from `actions:`, so a
  // run never changes its inputs), driven by the menu's gestures
  const fs::path lib_dir = options.write ? dir / "actions" : MakeTempLibraryDir(spec.name);
  const TempDirRemover remove_lib{options.write ? fs::path() : lib_dir};
  if (options.write) {
    fs::remove_all(lib_dir);
    fs::create_directories(lib_dir);
  }
  if (!spec.actions.empty())
    for (const auto& e : fs::directory_iterator(spec.actions)) {
      const std::string f = e.path().filename().string();
      if (e.path().extension() == ".json" && f[0] != '.') fs::copy_file(e.path(), lib_dir / f);
    }
  // its host runs between cycles (the observers only observe)
  TeachHook teach(&stack, lib_dir.string(), fs::path(spec.cell).stem().string(), spec.clock_utc_s);
  // the series always runs (plots, series.csv, tests); the hands and the video
  // only when rendering
  const SeriesLimits limits{config.robot.lower(), config.robot.upper(),
                            config.safety.joint_margin, config.safety.wall_margin};
  SeriesRecorder recorder(*sim, limits, static_cast<long>(duration / spec.control_period_s) + 1);
  observers.push_back(&recorder);
  const bool rendering = options.render && options.write;
  HandView hands(stack);
  if (rendering || options.view) observers.push_back(&hands);
  std::vector<std::unique_ptr<RenderSerialized>> serialized;
  const auto add_renderer = [&](LoopObserver* o) {
    if (!render_mutex) return observers.push_back(o);
    serialized.push_back(std::make_unique<RenderSerialized>(o, render_mutex));
    observers.push_back(serialized.back().get());
  };
  // the monitors run before every view: a frame, the video, the window and the log
  // see who fails at their instant
  FailingWatch failing;
  for (std::size_t i = 0; i < monitors.size(); ++i)
    failing.Add(monitors[i].get(), i < spec.expect.size() ? spec.expect[i].kind : "physics_ok");
  if (frames) {
    frames->set_failing_watch(&failing);
    frames->set_hand_view(&hands);
    add_renderer(frames.get());
  }
  if (rendering && options.video) {
    {
      const auto lock = RenderLock(render_mutex);
      video = std::make_unique<VideoObserver>(spec, *sim, (dir / "video.mp4").string(), end, &hands);
    }
    video->set_failing_watch(&failing);
    add_renderer(video.get());
  }
  // backend labcomm: the same stack, over a loopback LabComm link to the twin
  std::unique_ptr<LabcommLoop> wire;
  if (spec.backend == "labcomm")
    wire = std::make_unique<LabcommLoop>(
        *sim, config.robot, backend::ParseLabcommVersion(spec.labcomm_version, spec.file),
        backend::ParseWireContract(spec.wire, spec.file), spec.control_period_s);
  // the MCAP log: after the monitors (it logs their verdicts as they change) and
  // fed the raw hands by a tap on the trace
  FrameTap tap(source);
  std::unique_ptr<McapObserver> mcap;
  const std::string mcap_path = !options.mcap_path.empty()        ? options.mcap_path
                                : options.mcap && options.write ? (dir / "run.mcap").string()
                                                                : std::string();
  if (!mcap_path.empty()) {
    McapRunInfo info;
    info.name = spec.name;
    info.file = spec.file;
    info.robot_urdf = spec.robot;
    info.wall_margin_m = config.safety.wall_margin;
    info.threaded = options.mcap_threaded;
    info.queue_slots = options.mcap_queue_slots;
    mcap = std::make_unique<McapObserver>(mcap_path, options.mcap_options, *sim,
                                          stack, info);
    mcap->set_monitors(failing.monitors(), failing.names());
    mcap->set_frame_tap(&tap);
    observers.push_back(mcap.get());
  }
  // backend egm: the same stack, over loopback UDP to the twin as an EGM robot
  std::unique_ptr<EgmLoop> egm;
  if (spec.backend == "egm") egm = std::make_unique<EgmLoop>(*sim, spec.control_period_s);
  std::unique_ptr<LiveView> view;
  if (options.view) {
    LiveViewOptions v = options.view_options;
    v.capture = !options.view_snapshot.empty();
    view = std::make_unique<LiveView>(*sim, &hands, v);
    view->set_failing_watch(&failing);
    observers.push_back(view.get());
  }
  const LoopLink link = wire ? wire->link() : egm ? egm->link() : LoopLink{};
  const LoopStats stats = RunClosedLoop(stack, tap, *sim, link, end,
                                        SecondsToNs(spec.control_period_s), observers, &teach);
  if (wire && !wire->error().empty())
    throw std::runtime_error(spec.name + ": LabComm link: " + wire->error());
  if (egm && !egm->error().empty()) throw std::runtime_error(spec.name + ": EGM link: " + egm->error());
  ScenarioResult result;
  result.name = spec.name;
  if (video) {
    const auto lock = RenderLock(render_mutex);
    result.video = video->Finish();
  }
  if (view) {
    result.view_frames = view->frames_shown();
    if (!options.view_snapshot.empty() && !view->last_frame().rgb.empty())
      render::WritePng(options.view_snapshot, view->last_frame());
  }
  // the verdicts, each failure with its instant (the end for what only the end judges)
  result.passed = true;
  for (auto& m : monitors) {
    ExpectationResult e = m->Finish(*sim);
    if (!e.passed) {
      const std::optional<TimeNs> at = m->first_failure();
      e.failed_at_s = NsToSeconds(at ? *at : end);
      if (!result.first_failure_s || *e.failed_at_s < *result.first_failure_s)
        result.first_failure_s = e.failed_at_s;
    }
    result.passed = result.passed && e.passed;
    result.expectations.push_back(std::move(e));
  }
  if (mcap) {
    mcap->Finish(end, result.expectations);
    result.mcap = mcap->path();
  }
  // a failing run has a frame of its first failure; when no monitor was failing at
  // any judged instant (what only the end judges), of the final state
  if (frames) {
    if (!result.passed) {
      std::string failed;
      for (const ExpectationResult& e : result.expectations)
        if (!e.passed) failed += (failed.empty() ? "" : ", ") + e.name;
      const auto lock = RenderLock(render_mutex);
      frames->RenderFinalFailure(end, *sim, failed);
    }
    result.frames = frames->frames();
    result.failure_frame = frames->failure_frame();
  }
  result.recording = recorder.recording();
  if (options.write) WriteRecordingCsv(result.recording, (dir / "series.csv").string());
  if (rendering) {
    std::vector<int> joints;
    for (int j : spec.plot_joints) joints.push_back(j - 1);
    // the verdicts are in: every time plot marks the first failure
    PlotMarks marks;
    marks.failure_s = result.first_failure_s;
    for (const ExpectationResult& e : result.expectations)
      if (marks.failure_what.empty() && e.failed_at_s && e.failed_at_s == result.first_failure_s)
        marks.failure_what = e.name;
    const auto lock = RenderLock(render_mutex);
    result.plots = WriteScenarioPlots(result.recording, joints, dir.string(), marks);
  }

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json& j = result.report;
  j["scenario"] = spec.name;
  j["file"] = spec.file;
  j["description"] = spec.description;
  j["passed"] = result.passed;
  j["sim_time_s"] = NsToSeconds(end);
  j["teach"] = teach.host().log();
  j["wall_time_s"] = wall_s;
  if (!options.run_id.empty()) j["run_id"] = options.run_id;
  j["finished_at"] = UtcNow();
  j["control_cycles"] = stats.cycles;
  j["engaged_cycles"] = stats.engaged_cycles;
  j["physics_dt_s"] = NsToSeconds(sim->timestep());
  j["control_period_s"] = spec.control_period_s;
  j["backend"] = spec.backend;
  if (wire) {
    j["wire"] = spec.wire;
    j["labcomm_version"] = spec.labcomm_version;
  }
  if (egm) {
    // what crossed, and what either side refused (a clean run refuses nothing)
    backend::EgmTwin& robot = egm->robot_side();
    j["egm"] = {{"robot_messages", robot.seqno()},
                {"references_accepted", robot.accepted()},
                {"references_refused", robot.refused()},
                {"feedback_refused", egm->controller().refused()},
                {"timeouts", robot.timeouts()}};
  }
  if (result.first_failure_s) {
    j["first_failure_s"] = *result.first_failure_s;
    // the twin's TCP (world, m) at the last control cycle at or before the first
    // failure: where the cycle's /tf in run.mcap puts the tcp frame at that instant
    const CycleSample* at = nullptr;
    for (const CycleSample& c : result.recording.samples)
      if (c.t <= *result.first_failure_s + 1e-9) at = &c;
    if (at) {
      j["tcp_at_failure_m"] = {at->tcp.x(), at->tcp.y(), at->tcp.z()};
      j["tcp_at_failure_cycle_s"] = at->t;
    }
  }
  j["expectations"] = nlohmann::json::array();
  for (const auto& e : result.expectations) j["expectations"].push_back(ExpectationJson(e));
  for (int c = 0; c < kNumSafetyCodes; ++c)
    j["status_cycles"][std::string(SafetyCodeName(static_cast<SafetyCode>(c)))] = stats.code_cycles[c];
  if (options.write) j["series"] = "series.csv";
  if (rendering)
    j["plots"] = {{"response", fs::path(result.plots.response).filename().string()},
                  {"walls", fs::path(result.plots.walls).filename().string()},
                  {"timeline", fs::path(result.plots.timeline).filename().string()},
                  {"paths", fs::path(result.plots.paths).filename().string()}};
  if (video) j["video"] = fs::path(result.video).filename().string();
  if (mcap)
    j["mcap"] = options.mcap_path.empty() ? fs::path(result.mcap).filename().string() : result.mcap;
  j["frames"] = nlohmann::json::array();
  for (const auto& f : result.frames) j["frames"].push_back(fs::path(f).filename().string());
  if (!result.failure_frame.empty())
    j["failure_frame"] = fs::path(result.failure_frame).filename().string();
  if (options.write) {
    const fs::path report = dir / "report.json";
    const fs::path tmp = dir / "report.json.tmp";
    {
      std::ofstream out(tmp);
      out << j.dump(2) << "\n";
      if (!out) throw std::runtime_error("cannot write " + tmp.string());
    }
    fs::rename(tmp, report);
    result.report_path = report.string();
  }
  return result;
}

}  // namespace handjog::scenario
