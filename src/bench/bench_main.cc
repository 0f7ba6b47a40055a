// handjog-bench: every performance figure of the project in one run, printed as a
// table and written as JSON (--json FILE). `handjog bench` runs this binary.
//
//   control cycle    ControlStack::Step over 1e6 cycles: p50 / p99 / max, heap
//                    allocations per cycle
//   kinematics       FK + Jacobian, DLS step, analytic IK (8 solutions), side by side
//                    with Orocos KDL loaded from the same URDF (Google Benchmark)
//   throughput       real-time factor of a closed-loop scenario without and with
//                    rendering at 25 fps, and raw MuJoCo stepping of the same model
//   render           ms per 640x480 frame (the video's fast quality; stills' quality too)
//   LabComm          encode and decode per sample, loopback round trip p50 / p99
//   fuzz             the safety fuzz campaign's throughput on one thread and on every
//                    core, and the scaling efficiency between the two
//   mcap             the MCAP writer: MB/s and messages/s, uncompressed, zstd and lz4
//                    (Google Benchmark, src/bench/mcap_bench.cc)
// Timings are measured here and never asserted in tests.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <nlohmann/json.hpp>

#include "core/allocation_counter.h"  // replaces operator new: this binary only
#include "mcap_bench.h"                 // beside this file
#include "app/progress.h"
#include "backend/egm/egm_bench.h"
#include "backend/labcomm/link_bench.h"
#include "backend/sim/sim_backend.h"
#include "core/data_paths.h"
#include "hand/trace.h"
#include "hand/trace_source.h"
#include "kinematics/kinematics.h"
#include "render/offscreen_renderer.h"
#include "safety/safety_config.h"
#include "safety/safety_config_yaml.h"
#include "scenario/closed_loop.h"
#include "scenario/mcap_observer.h"
#include "scenario/frame_writer.h"
#include "scenario/fuzz.h"
#include "scenario/monitors.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"
#include "stack/control_stack.h"

namespace handjog::bench {
namespace {

// The progress line under the bench's output (a terminal only, app/progress.h):
// erased while a line is printed, drawn again after each step.
struct BenchProgress {
  app::Progress line;
  long done = 0;
  void Step() { line.Update(++done); }
};

using Clock = std::chrono::steady_clock;
// the data folder (core/data_paths.h); without one, the current directory, so a
// missing file is named as the user would look for it
const std::string kRoot = [] {
  const DataDir d = FindDataDir();
  return d.origin == DataOrigin::kNone ? std::string(".") : d.path.string();
}();

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// CPU time of the whole process, every thread, in s (precise: not the tick's)
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

struct Figures {
  nlohmann::json values;   // name -> number
  nlohmann::json targets;  // name -> "<= x" / ">= x"
  nlohmann::json met;      // name -> bool
  void Set(const std::string& k, double v) { values[k] = v; }
  void Target(const std::string& k, const char* op, double bound) {
    const double v = values[k].get<double>();
    char b[32];
    std::snprintf(b, sizeof(b), "%g", bound);
    targets[k] = std::string(op) + " " + b;
    met[k] = std::string(op) == "<=" ? v <= bound : v >= bound;
  }
};

// The wall_stop scenario as every loop here drives it: its files, the stack's config
// (the robot, the cell's safety config, the fast speed option) and its trace.
struct WallStopRun {
  scenario::ScenarioSpec spec;
  stack::StackConfig config;
  hand::Trace trace;
};

WallStopRun LoadWallStop() {
  WallStopRun w;
  w.spec = scenario::LoadScenario(kRoot + "/scenarios/wall_stop.yaml");
  w.config.robot = kinematics::RobotModel::FromUrdfFile(w.spec.robot);
  w.config.safety = safety::LoadSafetyConfig(w.spec.safety);
  w.config.teleop.speed = teleop::SpeedOption::kFast;
  w.trace = hand::LoadTraceFile(w.spec.trace);
  return w;
}

// ---- control cycle --------------------------------------------------------------

// The cycle's tail is mostly the host's noise (a virtual machine's steal time), so one
// run's p99 means little: the cycle is measured in kRounds rounds, each reporting
// its p50 and p99, and the figures are the median round's with the spread of p99
// across rounds. In the same rounds the twin (MuJoCo, the same cell) follows the
// commands and each of its physics steps is timed too: the cycle's cost as a
// multiple of one mj_step holds from one machine to the next where microseconds
// do not.
constexpr int kRounds = 5;

struct CycleRound {
  double p50_us = 0.0, p99_us = 0.0, max_us = 0.0, step_p50_us = 0.0;
};

double Median(std::vector<double> v) { return Percentile(std::move(v), 0.5); }

void BenchControlCycle(long cycles, Figures* f, BenchProgress* progress) {
  const WallStopRun w = LoadWallStop();
  stack::ControlStack stack;
  stack.Configure(w.config);
  const std::unique_ptr<backend::SimBackend> twin = backend::SimBackend::Load(w.spec.cell);

  // the wall_stop trace over and over (clap, jog into the wall, clap), the twin
  // following the commands; frames keep increasing timestamps
  const long per_round = std::max(1L, cycles / kRounds);
  std::vector<double> us(static_cast<std::size_t>(per_round));
  std::vector<double> step_us;
  step_us.reserve(static_cast<std::size_t>(per_round) * 8);
  const TimeNs period = SecondsToNs(0.004);
  const TimeNs episode = SecondsToNs(w.trace.duration_s) + period;
  HandFrame frame;
  long allocations = 0;
  std::vector<CycleRound> rounds;
  // one continuous run cut into rounds: an episode cut at a round's end goes on in
  // the next (restarting it there would leave the engage claps out of step)
  TimeNs now = 0;
  std::size_t next = w.trace.frames.size();
  TimeNs episode_start = -episode;  // the first cycle starts an episode
  for (int round = 0; round < kRounds; ++round) {
    step_us.clear();
    for (long c = 0; c < per_round; ++c, now += period) {
      if (now - episode_start >= episode) {
        episode_start = now;
        next = 0;
        twin->Reset(w.spec.start_q, w.spec.start_gripper);
        stack.Start(twin->ReadState(), now);
      }
      const HandFrame* fresh = nullptr;
      while (next < w.trace.frames.size() && w.trace.frames[next].timestamp + episode_start <= now) {
        frame = w.trace.frames[next++];
        frame.timestamp += episode_start;
        fresh = &frame;
      }
      const RobotState state = twin->ReadState();
      const long allocations_before = AllocationCount();
      const auto t0 = Clock::now();
      const stack::StepResult& r = stack.Step(now, fresh, state);
      const auto t1 = Clock::now();
      allocations += AllocationCount() - allocations_before;
      us[static_cast<std::size_t>(c)] = Seconds(t1 - t0) * 1e6;
      twin->WriteCommand(r.command);
      // the physics up to the next cycle, each step timed
      const TimeNs until = twin->time() + period;
      while (twin->time() + twin->timestep() <= until) {
        const auto s0 = Clock::now();
        twin->Step();
        step_us.push_back(Seconds(Clock::now() - s0) * 1e6);
      }
    }
    CycleRound cr;
    cr.p50_us = Percentile(us, 0.50);
    cr.p99_us = Percentile(us, 0.99);
    cr.max_us = *std::max_element(us.begin(), us.end());
    cr.step_p50_us = Percentile(step_us, 0.50);
    progress->line.Clear();
    std::printf("  round %d: %ld cycles, p50 %.2f us, p99 %.2f us, max %.1f us; mj_step p50 %.2f us\n",
                round + 1, per_round, cr.p50_us, cr.p99_us, cr.max_us, cr.step_p50_us);
    std::fflush(stdout);
    progress->Step();
    rounds.push_back(cr);
  }
  std::vector<double> p50, p99, step;
  double max_us = 0.0;
  for (const CycleRound& r : rounds) {
    p50.push_back(r.p50_us);
    p99.push_back(r.p99_us);
    step.push_back(r.step_p50_us);
    max_us = std::max(max_us, r.max_us);
  }
  const double step_p50 = Median(step);
  f->Set("cycle_p50_us", Median(p50));
  f->Set("cycle_p99_us", Median(p99));
  f->Set("cycle_p99_min_us", *std::min_element(p99.begin(), p99.end()));
  f->Set("cycle_p99_max_us", *std::max_element(p99.begin(), p99.end()));
  f->Set("cycle_max_us", max_us);
  f->Set("mj_step_p50_us", step_p50);
  f->Set("cycle_p50_per_mj_step", Median(p50) / step_p50);
  f->Set("cycle_p99_per_mj_step", Median(p99) / step_p50);
  f->Set("cycle_allocs", static_cast<double>(allocations) / static_cast<double>(per_round * kRounds));
  f->Set("cycle_count", static_cast<double>(per_round * kRounds));
  f->Target("cycle_p99_us", "<=", 10.0);
  f->Target("cycle_allocs", "<=", 0.0);
}

// ---- kinematics, ours and KDL's ---------------------------------------------------

struct KinematicsFixture {
  kinematics::RobotModel model = kinematics::RobotModel::FromUrdfFile(kRoot + "/models/irb140.urdf");
  KDL::Chain chain;
  std::vector<Vector6d> poses;
  KinematicsFixture() {
    KDL::Tree tree;
    if (!kdl_parser::treeFromFile(kRoot + "/models/irb140.urdf", tree) ||
        !tree.getChain("base_link", "tcp", chain))
      throw std::runtime_error("KDL cannot load models/irb140.urdf");
    std::mt19937 rng(7);
    for (int i = 0; i < 1024; ++i) {
      Vector6d q;
      for (int j = 0; j < kNumJoints; ++j) {
        std::uniform_real_distribution<double> u(model.lower()[j] * 0.9, model.upper()[j] * 0.9);
        q[j] = u(rng);
      }
      poses.push_back(q);
    }
  }
};

KinematicsFixture& Kin() {
  static KinematicsFixture k;
  return k;
}

void BM_FkJacobian(benchmark::State& s) {
  auto& k = Kin();
  kinematics::ChainFrames frames;
  std::size_t i = 0;
  for (auto _ : s) {
    kinematics::ComputeFrames(k.model, k.poses[i++ & 1023], &frames);
    Matrix6d j = kinematics::JacobianFromFrames(k.model, frames);
    benchmark::DoNotOptimize(j);
    benchmark::DoNotOptimize(frames);
  }
}

void BM_KdlFkJacobian(benchmark::State& s) {
  auto& k = Kin();
  KDL::ChainFkSolverPos_recursive fk(k.chain);
  KDL::ChainJntToJacSolver jac(k.chain);
  KDL::JntArray q(6);
  KDL::Frame frame;
  KDL::Jacobian j(6);
  std::size_t i = 0;
  for (auto _ : s) {
    const Vector6d& p = k.poses[i++ & 1023];
    for (int n = 0; n < 6; ++n) q(n) = p[n];
    fk.JntToCart(q, frame);
    jac.JntToJac(q, j);
    benchmark::DoNotOptimize(frame);
    benchmark::DoNotOptimize(j);
  }
}

void BM_DlsStep(benchmark::State& s) {
  auto& k = Kin();
  Vector6d twist;
  twist << 0.1, -0.05, 0.02, 0.1, 0.0, -0.1;
  std::size_t i = 0;
  for (auto _ : s) {
    // the cycle's route (safety_filter.cc): a Cholesky proves the Jacobian regular,
    // the eigenvalues only near a singularity, then the damped solve
    const Matrix6d j = kinematics::TcpJacobian(k.model, k.poses[i++ & 1023]);
    const double sigma = kinematics::SingularValuesAbove(j, 0.04) ? 0.04 : kinematics::MinSingularValueFast(j);
    Vector6d qd = kinematics::DampedLeastSquares(j, twist, sigma < 0.04 ? 0.05 : 0.0);
    benchmark::DoNotOptimize(qd);
  }
}

void BM_AnalyticIk(benchmark::State& s) {
  auto& k = Kin();
  std::vector<Isometry3d> targets;
  for (const auto& q : k.poses) targets.push_back(kinematics::TcpPose(k.model, q));
  std::array<Vector6d, 8> solutions;
  std::size_t i = 0;
  for (auto _ : s) {
    int n = kinematics::AnalyticIk(k.model, targets[i++ & 1023], &solutions);
    benchmark::DoNotOptimize(n);
    benchmark::DoNotOptimize(solutions);
  }
}

void BM_KdlIk(benchmark::State& s) {
  auto& k = Kin();
  KDL::ChainFkSolverPos_recursive fk(k.chain);
  KDL::ChainIkSolverPos_LMA ik(k.chain);
  std::vector<KDL::Frame> targets;
  for (const auto& q : k.poses) {
    KDL::JntArray jq(6);
    for (int n = 0; n < 6; ++n) jq(n) = q[n];
    KDL::Frame f;
    fk.JntToCart(jq, f);
    targets.push_back(f);
  }
  KDL::JntArray seed(6), out(6);
  std::size_t i = 0;
  for (auto _ : s) {
    // a seed a little off the answer, as a jogging IK would have
    const Vector6d& q = k.poses[i & 1023];
    for (int n = 0; n < 6; ++n) seed(n) = q[n] + 0.1;
    int r = ik.CartToJnt(seed, targets[i++ & 1023], out);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(out);
  }
}

// largest |FK(IK(pose)) - pose| over the fixture, position and rotation
double AnalyticIkError() {
  auto& k = Kin();
  double worst = 0.0;
  std::array<Vector6d, 8> solutions;
  for (const auto& q : k.poses) {
    const Isometry3d target = kinematics::TcpPose(k.model, q);
    const int n = kinematics::AnalyticIk(k.model, target, &solutions);
    for (int i = 0; i < n; ++i) {
      const Isometry3d back = kinematics::TcpPose(k.model, solutions[i]);
      worst = std::max(worst, (back.translation() - target.translation()).norm());
      worst = std::max(worst, kinematics::RotationError(back.linear(), target.linear()).norm());
    }
  }
  return worst;
}

class Collect : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) ns[r.benchmark_name()] = r.GetAdjustedRealTime();
  }
  std::map<std::string, double> ns;
};

void BenchKinematics(Figures* f) {
  benchmark::RegisterBenchmark("fk_jac", BM_FkJacobian);
  benchmark::RegisterBenchmark("kdl_fk_jac", BM_KdlFkJacobian);
  benchmark::RegisterBenchmark("dls_step", BM_DlsStep);
  benchmark::RegisterBenchmark("ik_analytic", BM_AnalyticIk);
  benchmark::RegisterBenchmark("kdl_ik", BM_KdlIk);
  Collect c;
  benchmark::RunSpecifiedBenchmarks(&c);
  f->Set("fk_jac_ns", c.ns["fk_jac"]);
  f->Set("kdl_fk_jac_ns", c.ns["kdl_fk_jac"]);
  f->Set("dls_step_ns", c.ns["dls_step"]);
  f->Set("ik_analytic_ns", c.ns["ik_analytic"]);
  f->Set("kdl_ik_ns", c.ns["kdl_ik"]);
  f->Set("fk_jac_speedup_vs_kdl", c.ns["kdl_fk_jac"] / c.ns["fk_jac"]);
  f->Set("ik_analytic_max_error", AnalyticIkError());
  f->Target("fk_jac_speedup_vs_kdl", ">=", 3.0);
  f->Target("ik_analytic_max_error", "<=", 1e-10);
}

// ---- closed-loop throughput and rendering ----------------------------------------

// renders every 40 ms of sim time into memory (no PNG), as a 25 fps video does:
// in the fast quality the video observer uses (scenario/video_observer.cc)
class Render25 final : public scenario::LoopObserver {
 public:
  explicit Render25(const backend::SimBackend& twin, render::RenderQuality quality)
      : r_(twin.model(), 640, 480, quality) {
    cam_.fixed_camera = "overview";
  }
  void OnPhysicsStep(const backend::SimBackend& twin) override {
    if (twin.time() < next_) return;
    next_ += SecondsToNs(0.04);
    auto& sim = const_cast<backend::SimBackend&>(twin);
    const auto t0 = Clock::now();
    r_.Render(sim.model(), sim.mutable_data(), cam_, scenario::StatusHud("bench", twin.time(), step_), &image_);
    render_s += Seconds(Clock::now() - t0);
    ++frames;
  }
  void OnCycle(TimeNs, const stack::StepResult& s, const backend::SimBackend&) override { step_ = s; }
  double render_s = 0.0;
  long frames = 0;

 private:
  render::OffscreenRenderer r_;
  render::CameraSpec cam_;
  render::Image image_;
  stack::StepResult step_{};
  TimeNs next_ = 0;
};

struct LoopRun {
  double wall_s = 0.0;
  double cpu_s = 0.0;   // the process's CPU time over the runs, every thread
  double sim_s = 0.0;
  long steps = 0;
  double render_ms = 0.0;
};

// `mcap`: with the MCAP log attached as `scenario --mcap` attaches it (zstd chunks,
// into a temporary file), its opening and closing timed with the run
LoopRun RunWallStop(bool render, int repeats,
                    render::RenderQuality quality = render::RenderQuality::kFast,
                    bool mcap = false) {
  const WallStopRun w = LoadWallStop();
  LoopRun out;
  const std::string log_file =
      (std::filesystem::temp_directory_path() / ("handjog_bench_" + std::to_string(::getpid()) + ".mcap"))
          .string();
  for (int k = 0; k < repeats; ++k) {
    auto twin = backend::SimBackend::Load(w.spec.cell);
    twin->Reset(w.spec.start_q);
    stack::ControlStack stack;
    stack.Configure(w.config);
    hand::TraceSource trace_source(w.trace);
    scenario::FrameTap source(trace_source);
    std::unique_ptr<Render25> r;
    std::vector<scenario::LoopObserver*> observers;
    if (render) {
      r = std::make_unique<Render25>(*twin, quality);
      observers.push_back(r.get());
    }
    const TimeNs end = SecondsToNs(w.trace.duration_s);
    const auto t0 = Clock::now();
    const double c0 = ProcessCpuSeconds();
    std::unique_ptr<scenario::McapObserver> mcap_log;
    if (mcap) {
      log::McapOptions mo;
      mo.compression = log::McapCompression::kZstd;
      scenario::McapRunInfo info;
      info.name = w.spec.name;
      info.robot_urdf = w.spec.robot;
      info.wall_margin_m = w.config.safety.wall_margin;
      mcap_log = std::make_unique<scenario::McapObserver>(log_file, mo, *twin, stack, info);
      mcap_log->set_frame_tap(&source);
      observers.push_back(mcap_log.get());
    }
    scenario::RunClosedLoop(stack, source, *twin, scenario::LoopLink{}, end, SecondsToNs(0.004), observers);
    if (mcap_log) mcap_log->Finish(end, {});
    out.wall_s += Seconds(Clock::now() - t0);
    out.cpu_s += ProcessCpuSeconds() - c0;
    out.sim_s += w.trace.duration_s;
    out.steps += end / twin->timestep();
    if (r) out.render_ms += r->render_s * 1e3 / static_cast<double>(std::max(1L, r->frames)) / repeats;
  }
  std::error_code ec;
  std::filesystem::remove(log_file, ec);
  return out;
}

// every command the stack sent in one closed-loop run (untimed)
class CommandLog final : public scenario::LoopObserver {
 public:
  void OnCycle(TimeNs, const stack::StepResult& s, const backend::SimBackend&) override {
    commands.push_back(s.command);
  }
  std::vector<JointCommand> commands;
};

// The commands the stack sent in one closed-loop run of the wall-stop trace (untimed).
std::vector<JointCommand> RecordWallStopCommands(const WallStopRun& w) {
  CommandLog log;
  auto twin = backend::SimBackend::Load(w.spec.cell);
  twin->Reset(w.spec.start_q);
  stack::ControlStack stack;
  stack.Configure(w.config);
  hand::TraceSource source(w.trace);
  scenario::RunClosedLoop(stack, source, *twin, scenario::LoopLink{}, SecondsToNs(w.trace.duration_s),
                          SecondsToNs(0.004), {&log});
  return std::move(log.commands);
}

// The twin alone: the same model and axis drives fed the very commands the stack
// sent in the closed loop (so the physics, contacts and all, is the same), the
// same number of physics steps, no stack, no hand source, no observers. Returns
// the run's seconds.
double RawMujocoSeconds(const WallStopRun& w, const std::vector<JointCommand>& commands) {
  const TimeNs end = SecondsToNs(w.trace.duration_s);
  const TimeNs period = SecondsToNs(0.004);
  auto twin = backend::SimBackend::Load(w.spec.cell);
  twin->Reset(w.spec.start_q);
  const TimeNs dt = twin->timestep();
  const auto t0 = Clock::now();
  std::size_t next = 0;
  for (TimeNs t = 0; t <= end; t += dt) {
    if (t % period == 0 && next < commands.size()) twin->WriteCommand(commands[next++]);
    if (t == end) break;
    twin->Step();
  }
  return Seconds(Clock::now() - t0);
}

void BenchThroughput(Figures* f) {
  // the stack, raw MuJoCo on the stack's commands, and the stack with the log, in
  // turns, one run each, so that the host's drift falls on all alike: each ratio is
  // the median turn's
  const WallStopRun wall_stop = LoadWallStop();
  const std::vector<JointCommand> commands = RecordWallStopCommands(wall_stop);
  LoopRun closed, logged;
  double raw = 0.0;
  std::vector<double> mcap_ratio, mcap_cpu_ratio, overhead;
  for (int k = 0; k < 5; ++k) {
    const LoopRun a = RunWallStop(false, 1);
    const double raw_s = RawMujocoSeconds(wall_stop, commands);
    const LoopRun b = RunWallStop(false, 1, render::RenderQuality::kFast, true);
    raw += raw_s;
    overhead.push_back(a.wall_s / raw_s);
    mcap_ratio.push_back(a.wall_s / b.wall_s);
    mcap_cpu_ratio.push_back(b.cpu_s / a.cpu_s);
    for (auto [sum, run] : {std::pair{&closed, &a}, std::pair{&logged, &b}}) {
      sum->wall_s += run->wall_s;
      sum->cpu_s += run->cpu_s;
      sum->sim_s += run->sim_s;
      sum->steps += run->steps;
    }
  }
  const LoopRun rendered = RunWallStop(true, 1);
  // the still frames' quality (shadows, reflections, multisampling), for comparison
  const LoopRun stills = RunWallStop(true, 1, render::RenderQuality::kQuality);
  f->Set("render_quality_ms_per_frame", stills.render_ms);
  f->Set("rtf_no_render", closed.sim_s / closed.wall_s);
  f->Set("rtf_render", rendered.sim_s / rendered.wall_s);
  f->Set("rtf_raw_mujoco", closed.sim_s / raw);
  // the MCAP log attached: its speed, and as a share of the speed without it
  f->Set("rtf_closed_loop_mcap", logged.sim_s / logged.wall_s);
  f->Set("rtf_mcap_ratio", Median(mcap_ratio));
  f->Set("rtf_mcap_ratio_min", *std::min_element(mcap_ratio.begin(), mcap_ratio.end()));
  f->Set("rtf_mcap_ratio_max", *std::max_element(mcap_ratio.begin(), mcap_ratio.end()));
  // what the log costs in CPU time, its thread included (1: nothing)
  f->Set("mcap_cpu_ratio", Median(mcap_cpu_ratio));
  // the closed loop over raw MuJoCo, turn by turn
  f->Set("stack_overhead_ratio", Median(overhead));
  f->Set("stack_overhead_ratio_min", *std::min_element(overhead.begin(), overhead.end()));
  f->Set("stack_overhead_ratio_max", *std::max_element(overhead.begin(), overhead.end()));
  f->Set("render_ms_per_frame", rendered.render_ms);
  f->Target("rtf_no_render", ">=", 50.0);
  f->Target("rtf_render", ">=", 5.0);
  f->Target("stack_overhead_ratio", "<=", 1.05);   // issue 18
  f->Target("rtf_mcap_ratio", ">=", 0.9);
  f->Target("render_ms_per_frame", "<=", 20.0);
}

// ---- LabComm ----------------------------------------------------------------------

void BenchLabcomm(int samples, Figures* f) {
  // the sample the controller sends every cycle in the default setup: LabComm 2014,
  // joint_reference (the legacy leap2extctrl is in the table too)
  for (const backend::CodecTiming& t : backend::TimeCodec(samples)) {
    const std::string k = std::string("labcomm_") + labcomm::VersionName(t.version) + "_" + t.sample;
    f->Set(k + "_encode_ns", t.encode_ns);
    f->Set(k + "_decode_ns", t.decode_ns);
    if (t.version == labcomm::Version::k2014 && t.sample == "joint_reference") {
      f->Set("labcomm_encode_ns", t.encode_ns);
      f->Set("labcomm_decode_ns", t.decode_ns);
    }
  }
  const std::vector<double> rtt = backend::TimeLoopbackRoundTrips(samples);
  f->Set("labcomm_rtt_p50_us", backend::Percentile(rtt, 0.5));
  f->Set("labcomm_rtt_p99_us", backend::Percentile(rtt, 0.99));
  f->Set("labcomm_rtt_max_us", *std::max_element(rtt.begin(), rtt.end()));
  f->Target("labcomm_rtt_p99_us", "<=", 200.0);
}

// ---- EGM ---------------------------------------------------------------------------

void BenchEgm(int samples, Figures* f) {
  // the PC's side of one EGM cycle: read the controller's EgmRobot, answer it
  const backend::EgmCodecTiming t = backend::TimeEgmCodec(samples);
  f->Set("egm_robot_bytes", t.robot_bytes);
  f->Set("egm_sensor_bytes", t.sensor_bytes);
  f->Set("egm_decode_ns", t.decode_ns);
  f->Set("egm_encode_ns", t.encode_ns);
  // UDP on loopback, beside LabComm's TCP round trip (the same 200 us target: a
  // small part of EGM's 4 ms cycle)
  const std::vector<double> rtt = backend::TimeEgmLoopbackRoundTrips(samples);
  f->Set("egm_rtt_p50_us", backend::Percentile(rtt, 0.5));
  f->Set("egm_rtt_p99_us", backend::Percentile(rtt, 0.99));
  f->Set("egm_rtt_max_us", *std::max_element(rtt.begin(), rtt.end()));
  f->Target("egm_rtt_p99_us", "<=", 200.0);
}

// ---- fuzz throughput ---------------------------------------------------------------

// The safety fuzz as `handjog fuzz` runs it over the lab cell (its own safety config:
// no failures, so no shrinking re-runs), the same campaign once on one thread and
// once on every core: simulated seconds per wall second per core, and the scaling
// efficiency throughput_N / (N x throughput_1). The same ratio in simulated seconds
// per CPU second (user + system) tells a scaling problem of the program (contended
// cache lines or allocator: more CPU for the same work) from a busy host (threads
// waiting for a core: less wall throughput at the same CPU cost); a lock would show
// as wall efficiency lost with the CPU figure near 1 on an idle machine. Heap
// allocations are not counted meanwhile: the counter is one atomic every thread's
// operator new would bump, a shared cache line `handjog fuzz` (no counter) lacks.
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

void BenchFuzz(bool quick, Figures* f) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("handjog-bench-fuzz-" + std::to_string(getpid()));
  scenario::FuzzOptions o;
  o.seed = 1;
  o.traces = quick ? 4 * cores : 24 * cores;  // 4 s each: about 7 s on one thread
  o.shrink_runs = 0;
  o.cell = kRoot + "/models/lab_cell.xml";
  o.robot = kRoot + "/models/irb140.urdf";
  o.safety = kRoot + "/models/cell_safety.yaml";
  CountAllocations(false);
  struct Rate {
    double per_wall_s_per_core = 0.0, per_cpu_s = 0.0;
  };
  auto throughput = [&](int jobs) {
    o.jobs = jobs;
    o.out_dir = (dir / ("jobs" + std::to_string(jobs))).string();
    const double cpu0 = CpuSeconds();
    const scenario::FuzzResult r = scenario::RunFuzz(o);
    const double cpu_s = CpuSeconds() - cpu0;
    const double sim_s = r.json["sim_time_s"].get<double>();
    return Rate{sim_s / r.json["wall_time_s"].get<double>() / jobs, sim_s / cpu_s};
  };
  const Rate one = throughput(1);
  const Rate all = cores > 1 ? throughput(cores) : one;
  CountAllocations(true);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  f->Set("fuzz_cores", cores);
  f->Set("fuzz_sims_per_wall_s_per_core", one.per_wall_s_per_core);
  f->Set("fuzz_sims_per_core_jobs_n", all.per_wall_s_per_core);
  f->Set("fuzz_scaling_efficiency", all.per_wall_s_per_core / one.per_wall_s_per_core);
  f->Set("fuzz_cpu_scaling_efficiency", all.per_cpu_s / one.per_cpu_s);
  f->Target("fuzz_scaling_efficiency", ">=", 0.85);
}

}  // namespace
}  // namespace handjog::bench

int main(int argc, char** argv) {
  using namespace handjog::bench;
  std::string json_path;
  std::string only;   // one part: cycle | kinematics | throughput | labcomm | egm | fuzz | mcap
  long cycles = 1000000;
  bool quick = false;
  std::vector<char*> bench_args = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      json_path = argv[++i];
    } else if (a == "--cycles" && i + 1 < argc) {
      cycles = std::atol(argv[++i]);
      if (cycles <= 0) {
        std::fprintf(stderr, "handjog bench: --cycles must be a positive number\n");
        return 2;
      }
    } else if (a == "--only" && i + 1 < argc) {
      only = argv[++i];
      if (only != "cycle" && only != "kinematics" && only != "throughput" && only != "labcomm" &&
          only != "egm" && only != "fuzz" && only != "mcap") {
        std::fprintf(stderr,
                     "handjog bench: --only takes cycle, kinematics, throughput, labcomm, egm, fuzz or "
                     "mcap, not '%s'\n",
                     only.c_str());
        return 2;
      }
    } else if (a == "--quick") {
      quick = true;
      cycles = 20000;
      static char min_time[] = "--benchmark_min_time=0.05";
      bench_args.push_back(min_time);
    } else if (a == "-h" || a == "--help") {
      std::printf("usage: handjog bench [--json FILE] [--cycles N] [--quick] [--only PART]\n"
                  "  PART: cycle | kinematics | throughput | labcomm | egm | fuzz | mcap (default: all)\n");
      return 0;
    } else {
      std::fprintf(stderr, "handjog bench: unknown argument '%s' (see handjog bench --help)\n", a.c_str());
      return 2;
    }
  }
  int bargc = static_cast<int>(bench_args.size());
  benchmark::Initialize(&bargc, bench_args.data());

  Figures f;
  auto part = [&](const char* name) { return only.empty() || only == name; };
  // the steps: each round of the cycle, then each other part
  const long steps = (part("cycle") ? kRounds : 0) + (part("kinematics") ? 1 : 0) +
                     (part("throughput") ? 1 : 0) + (part("labcomm") ? 1 : 0) +
                     (part("egm") ? 1 : 0);
  BenchProgress progress{handjog::app::Progress("bench steps", steps)};
  // a part's first line, the progress under it
  const auto begin = [&](const std::string& what) {
    progress.line.Clear();
    std::printf("%s\n", what.c_str());
    std::fflush(stdout);
    progress.line.Update(progress.done);
  };
  try {
    if (part("cycle")) {
      begin("control cycle: " + std::to_string(cycles) + " cycles...");
      BenchControlCycle(cycles, &f, &progress);
    }
    if (part("kinematics")) {
      // Google Benchmark prints its own table: no progress line over it
      begin("kinematics (Google Benchmark, ours vs Orocos KDL)...");
      progress.line.Clear();
      BenchKinematics(&f);
      progress.Step();
    }
    if (part("throughput")) {
      begin("closed-loop throughput and rendering...");
      BenchThroughput(&f);
      progress.Step();
    }
    if (part("labcomm")) {
      begin("LabComm codec and loopback round trip...");
      BenchLabcomm(cycles >= 1000000 ? 20000 : 2000, &f);
      progress.Step();
    }
    if (part("egm")) {
      begin("EGM codec and loopback round trip...");
      BenchEgm(cycles >= 1000000 ? 20000 : 2000, &f);
      progress.Step();
    }
    if (part("fuzz")) {
      std::printf("fuzz throughput, one thread and every core...\n");
      BenchFuzz(quick, &f);
    }
    if (part("mcap")) {
      // Google Benchmark prints its own table
      begin("MCAP writer (Google Benchmark)...");
      progress.line.Clear();
      const McapWriterFigures m = BenchMcapWriter();
      f.Set("mcap_write_mb_s", m.none_mb_s);
      f.Set("mcap_write_msgs_s", m.none_msgs_s);
      f.Set("mcap_write_zstd_mb_s", m.zstd_mb_s);
      f.Set("mcap_write_zstd_msgs_s", m.zstd_msgs_s);
      f.Set("mcap_write_lz4_mb_s", m.lz4_mb_s);
      f.Set("mcap_write_lz4_msgs_s", m.lz4_msgs_s);
      f.Set("mcap_zstd_ratio", m.zstd_ratio);
      f.Set("mcap_payload_bytes", m.payload_bytes);
    }
  } catch (const std::exception& e) {
    progress.line.Clear();
    std::fprintf(stderr, "handjog bench: %s\n", e.what());
    return 2;
  }
  progress.line.Clear();

  std::printf("\n%-26s %14s   %-10s %s\n", "figure", "value", "target", "");
  for (auto it = f.values.begin(); it != f.values.end(); ++it) {
    const std::string k = it.key();
    const std::string target = f.targets.contains(k) ? f.targets[k].get<std::string>() : "";
    const char* verdict = !f.met.contains(k) ? "" : f.met[k].get<bool>() ? "met" : "NOT MET";
    std::printf("%-26s %14.4g   %-10s %s\n", k.c_str(), it.value().get<double>(), target.c_str(),
                verdict);
  }
  if (!json_path.empty()) {
    nlohmann::json j = f.values;
    j["targets"] = f.targets;
    j["met"] = f.met;
    std::ofstream out(json_path);
    out << j.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "handjog bench: cannot write %s\n", json_path.c_str());
      return 3;
    }
    std::printf("\nwrote %s\n", json_path.c_str());
  }
  return 0;
}
