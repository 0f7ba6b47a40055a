#include "scenario/runner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "backend/sim/sim_backend.h"
#include "core/errors.h"
#include "hand/trace.h"
#include "hand/trace_source.h"
#include "kinematics/kinematics.h"
#include "kinematics/robot_model.h"
#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "safety/safety_config.h"
#include "stack/control_stack.h"

namespace handjog::scenario {
namespace fs = std::filesystem;
namespace {

stack::StackConfig MakeStackConfig(const ScenarioSpec& spec) {
  stack::StackConfig c;
  c.robot = kinematics::RobotModel::FromUrdfFile(spec.robot);
  c.safety = safety::LoadSafetyConfig(spec.safety);
  c.period_s = spec.control_period_s;
  c.mode = spec.mode == "joint" ? teleop::TeleopMode::kJoint : teleop::TeleopMode::kLinear;
  c.joint = spec.joint - 1;
  c.teleop.sphere_modulation = spec.sphere_modulation;
  c.teleop.speed = spec.speed == "slow"   ? teleop::SpeedOption::kSlow
                   : spec.speed == "fast" ? teleop::SpeedOption::kFast
                                          : teleop::SpeedOption::kMedium;
  return c;
}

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

std::string FrameName(double t) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "frame_%08.3fs.png", t);
  return buf;
}

render::OverlayText Overlay(const ScenarioSpec& spec, TimeNs now, const stack::StepResult& r) {
  char t[64];
  std::snprintf(t, sizeof(t), "%.3f s", NsToSeconds(now));
  char scale[64];
  std::snprintf(scale, sizeof(scale), "%.2f", r.speed_scale);
  render::OverlayText o;
  o.top_left = {"scenario\ntime\nmode\nstate\nspeed factor",
                spec.name + "\n" + t + "\n" + stack::ModeName(r.mode) + "\n" +
                    (r.engaged ? "ENGAGED" : "disengaged (clap to start)") + "\n" + scale};
  o.top_right = {"safety", std::string(SafetyCodeName(r.status.worst))};
  o.bottom_left = {"hands", r.gestures.tracking ? "tracked" : "not tracked"};
  return o;
}

nlohmann::json ExpectationJson(const ExpectationResult& e) {
  nlohmann::json j = {{"name", e.name},   {"passed", e.passed}, {"measured", e.measured},
                      {"limit", e.limit}, {"unit", e.unit},     {"detail", e.detail}};
  for (const auto& [k, v] : e.figures) j["figures"][k] = v;
  return j;
}

}  // namespace

ScenarioResult RunScenario(const ScenarioSpec& spec, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();

  // configure everything before anything moves: bad input stops here
  const stack::StackConfig config = MakeStackConfig(spec);
  const hand::Trace trace = hand::LoadTraceFile(spec.trace);
  std::unique_ptr<backend::SimBackend> sim = backend::SimBackend::Load(spec.cell);
  if (spec.physics_dt_s > 0.0) sim->SetTimestep(spec.physics_dt_s);
  for (int i = 0; i < kNumJoints; ++i) {
    if (spec.start_q[i] < config.robot.lower()[i] || spec.start_q[i] > config.robot.upper()[i])
      throw InputError(spec.file, 0, "start_pose_deg: joint " + std::to_string(i + 1) +
                                         " is outside its range");
  }
  sim->Reset(spec.start_q, spec.start_gripper);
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

  std::unique_ptr<render::OffscreenRenderer> renderer;
  render::CameraSpec camera;
  if (options.render && options.write && !spec.render.times_s.empty()) {
    if (spec.render.camera != "free") {
      if (mj_name2id(sim->model(), mjOBJ_CAMERA, spec.render.camera.c_str()) < 0)
        throw InputError(spec.file, 0, "render camera '" + spec.render.camera + "' is not in " + spec.cell);
      camera.fixed_camera = spec.render.camera;
    }
    renderer = std::make_unique<render::OffscreenRenderer>(sim->model(), spec.render.width,
                                                           spec.render.height);
  }
  const fs::path dir = fs::path(options.out_dir) / spec.name;
  if (options.write) fs::create_directories(dir);

  // one simulated clock drives everything
  const double duration = spec.duration_s > 0.0 ? spec.duration_s : trace.duration_s;
  const TimeNs end = SecondsToNs(duration);
  const TimeNs period = SecondsToNs(spec.control_period_s);
  const TimeNs dt = sim->timestep();
  hand::TraceSource source(trace);
  HandFrame frame;
  stack.Start(sim->ReadState(), 0);
  std::array<long, kNumSafetyCodes> code_cycles{};
  long cycles = 0;
  long engaged_cycles = 0;
  std::vector<double> render_times = spec.render.times_s;
  std::sort(render_times.begin(), render_times.end());
  std::size_t next_render = 0;
  ScenarioResult result;
  result.name = spec.name;
  render::Image image;
  TimeNs next_control = 0;
  for (TimeNs now = 0; now <= end; now += dt) {
    if (now >= next_control) {
      const bool fresh = source.Poll(now, &frame);
      const stack::StepResult& r = stack.Step(now, fresh ? &frame : nullptr, sim->ReadState());
      sim->WriteCommand(r.command);
      for (auto& m : monitors) m->ObserveCycle(now, r);
      ++cycles;
      if (r.engaged) ++engaged_cycles;
      for (int c = 0; c < kNumSafetyCodes; ++c)
        if (r.status.Has(static_cast<SafetyCode>(c))) ++code_cycles[c];
      next_control += period;
    }
    while (renderer && next_render < render_times.size() &&
           SecondsToNs(render_times[next_render]) <= now) {
      renderer->Render(sim->model(), sim->mutable_data(), camera, Overlay(spec, now, stack.last()), &image);
      const fs::path png = dir / FrameName(render_times[next_render]);
      render::WritePng(png.string(), image);
      result.frames.push_back(png.string());
      ++next_render;
    }
    if (now == end) break;
    sim->Step();
    for (auto& m : monitors) m->Observe(*sim);
  }
  mj_forward(sim->model(), sim->mutable_data());

  result.passed = true;
  for (auto& m : monitors) {
    result.expectations.push_back(m->Finish(*sim));
    result.passed = result.passed && result.expectations.back().passed;
  }

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json& j = result.report;
  j["scenario"] = spec.name;
  j["file"] = spec.file;
  j["description"] = spec.description;
  j["passed"] = result.passed;
  j["sim_time_s"] = NsToSeconds(end);
  j["wall_time_s"] = wall_s;
  j["control_cycles"] = cycles;
  j["engaged_cycles"] = engaged_cycles;
  j["physics_dt_s"] = NsToSeconds(dt);
  j["control_period_s"] = spec.control_period_s;
  j["expectations"] = nlohmann::json::array();
  for (const auto& e : result.expectations) j["expectations"].push_back(ExpectationJson(e));
  for (int c = 0; c < kNumSafetyCodes; ++c)
    j["status_cycles"][std::string(SafetyCodeName(static_cast<SafetyCode>(c)))] = code_cycles[c];
  j["frames"] = nlohmann::json::array();
  for (const auto& f : result.frames) j["frames"].push_back(fs::path(f).filename().string());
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
