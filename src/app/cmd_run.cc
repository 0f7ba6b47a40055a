// handjog run --input trace:FILE|leap[:HOST:PORT]
//     [--backend sim | labcomm[:listen:[HOST:]PORT | :connect:HOST:PORT] | egm[:[HOST:]PORT]]
//     [--labcomm-version 2014|2014-pre|2013|2006] [--wire joint|legacy] [--egm-timeout S]
//     [--egm-robot HOST[:PORT]]
//     [--duration S] [--out DIR] [--view] [--library DIR]
// Live teleoperation in real time from a trace or a Leap tracker: of the MuJoCo twin
// in process (sim), of a robot over the LabComm link (the lab's ExtCtrl, or
// `handjog extctrl-sim`), or of an ABB controller over EGM (UDP, the PC listening
// on 6510 by default as EGM's UdpUc expects; or `handjog egm-sim`), with the same
// control stack. --view opens a window.
// The teaching mode works as in a scenario: recordings made by gestures are saved
// to the action library (--library, default actions/<cell>/ like `handjog
// actions`) between cycles, and the menu's action list plays, renames, deletes and
// builds the library's actions.

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/flags.h"
#include "app/stop_signal.h"
#include "backend/egm/egm_backend.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "core/data_paths.h"
#include "core/errors.h"
#include "hand/leap_websocket_source.h"
#include "hand/trace.h"
#include "hand/trace_source.h"
#include "scenario/hand_view.h"
#include "scenario/labcomm_loop.h"
#include "scenario/live_loop.h"
#include "scenario/live_view.h"
#include "scenario/mcap_observer.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"
#include "scenario/teach_hook.h"
#include "stack/control_stack.h"
#include "teach/action_library.h"

namespace handjog::app {
namespace {

struct RunArgs {
  std::string input;
  std::string backend = "sim";
  double duration_s = 0.0;
  std::string out;
  std::string mcap;                       // the session as an MCAP log (empty: none)
  std::string mcap_compression = "zstd";
  std::string cell = InDataDir("models/lab_cell.xml");
  std::string robot = InDataDir("models/irb140.urdf");
  std::string safety = InDataDir("models/cell_safety.yaml");
  std::string mode = "linear";
  std::string speed = "medium";
  int joint = 1;
  std::string scaling = "normal";
  std::string labcomm_version = "2014";
  std::string wire = "joint";
  double egm_timeout_s = 0.05;
  std::string egm_robot;  // HOST[:PORT]; "": the first accepted EgmRobot's address
  bool view = false;
  std::string library;   // the action library; empty: actions/<cell>/
};

// What --input names.
struct InputSpec {
  bool leap = false;
  std::string file;             // trace:FILE
  hand::LeapEndpoint endpoint;  // leap[:HOST:PORT]
};

InputSpec ParseInput(const std::string& text) {
  InputSpec in;
  if (text.rfind("trace:", 0) == 0 && text.size() > 6) {
    in.file = text.substr(6);
    return in;
  }
  if (text == "leap") {
    in.leap = true;
    return in;
  }
  if (text.rfind("leap:", 0) == 0 && text.size() > 5) {
    in.leap = true;
    in.endpoint = hand::ParseLeapEndpoint(text.substr(5));
    return in;
  }
  throw InputError("", 0, "--input '" + text + "': expected trace:FILE, leap or leap:HOST:PORT");
}

std::atomic<bool> g_window_closed{false};
bool StopOrWindowClosed() { return StopRequested() || g_window_closed.load(); }

enum class BackendKind { kSim, kLabcomm, kEgm };

BackendKind ParseBackendKind(const std::string& backend) {
  if (backend == "sim") return BackendKind::kSim;
  if (backend == "labcomm" || backend.rfind("labcomm:", 0) == 0) return BackendKind::kLabcomm;
  if (backend == "egm" || backend.rfind("egm:", 0) == 0) return BackendKind::kEgm;
  throw InputError("", 0, "--backend '" + backend +
                              "': unknown backend (expected sim, labcomm, labcomm:listen:PORT, "
                              "labcomm:connect:HOST:PORT, egm or egm:[HOST:]PORT)");
}

std::string JointsDeg(const Vector6d& q) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%.1f %.1f %.1f %.1f %.1f %.1f] deg", q[0] * 180 / M_PI,
                q[1] * 180 / M_PI, q[2] * 180 / M_PI, q[3] * 180 / M_PI, q[4] * 180 / M_PI,
                q[5] * 180 / M_PI);
  return buf;
}

// Waits for the controller's EgmRobot stream to say motors on and EGM running,
// answering every message meanwhile with a hold at the measured joints (the
// controller expects an answer to each, and holds where it is on this one). Prints
// each change of the link's state. False when the user stopped (Ctrl-C) first.
bool WaitForEgmRobot(backend::EgmBackend& egm) {
  backend::EgmLinkState shown = backend::EgmLinkState::kWaiting;
  while (!StopRequested()) {
    egm.WaitState(0.05);
    const RobotState s = egm.ReadState();
    if (egm.state() != shown && egm.state() != backend::EgmLinkState::kRunning) {
      shown = egm.state();
      std::printf("egm: robot %s: %s (motors %s, EGM %s, RAPID %s); waiting for motors on and "
                  "EGM running\n",
                  egm.peer_text().c_str(), backend::EgmLinkStateName(shown),
                  egm::MotorStateName(egm.feedback().motors), egm::MciStateName(egm.feedback().mci),
                  egm::RapidStateName(egm.feedback().rapid));
      std::fflush(stdout);
    }
    if (egm.accepted() > 0) {
      JointCommand hold;
      hold.position = s.position;
      egm.WriteCommand(hold);
    }
    if (s.valid) return true;
  }
  return false;
}

// Waits for the robot side to connect and send its first state; false when the
// user stopped (Ctrl-C) or `limit_s` (> 0) passed first.
bool WaitForRobot(backend::LinkBackend& link, double limit_s) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  while (!StopRequested() && (limit_s <= 0.0 || elapsed() < limit_s)) {
    if (link.state() != backend::LinkState::kConnected) {
      link.WaitConnected(0.05);
      continue;
    }
    if (link.WaitState(0.05)) return true;
  }
  return false;
}

void PrintStatus(const scenario::LiveStatus& s, void* user) {
  const auto* source = static_cast<const hand::LeapWebSocketSource*>(user);
  std::string codes;
  for (int c = 0; c < kNumSafetyCodes; ++c) {
    const auto code = static_cast<SafetyCode>(c);
    if (s.status.Has(code)) codes += (codes.empty() ? "" : ",") + std::string(SafetyCodeName(code));
  }
  // a cycle late by a period or more is counted, whether or not a deadline was skipped
  std::printf("t %7.1f s | cycles %ld (%ld late by a period or more, %ld skipped, worst late %.2f ms)"
              " | frames %ld",
              NsToSeconds(s.now), s.cycles, s.late_cycles, s.overruns, s.max_lateness * 1e-6,
              s.fresh_frames);
  if (source != nullptr) {
    const hand::LeapSourceStats ls = source->stats();
    long dropped = 0;
    for (const long d : ls.drops) dropped += d;
    std::printf(" | leap %s%s, %ld dropped", ls.connected ? "connected" : "disconnected",
                source->stale() ? " STALE" : "", dropped);
  }
  std::printf(" | %s | tcp [%.0f %.0f %.0f] mm | safety %s\n", s.engaged ? "engaged" : "disengaged",
              s.tcp.x() * 1e3, s.tcp.y() * 1e3, s.tcp.z() * 1e3, codes.empty() ? "ok" : codes.c_str());
  std::fflush(stdout);
}

int Run(const RunArgs& a) {
  // configure everything before anything moves: bad input stops here
  const BackendKind kind = ParseBackendKind(a.backend);
  const bool over_link = kind != BackendKind::kSim;
  egm::UdpAddress egm_robot{"", 0};
  if (!a.egm_robot.empty()) {
    if (kind != BackendKind::kEgm) throw InputError("", 0, "--egm-robot: only with --backend egm");
    egm_robot = egm::ParseUdpHost(a.egm_robot, "--egm-robot");
  }
  const InputSpec input = ParseInput(a.input);
  // the same options as a scenario file's, checked the same way
  scenario::ScenarioSpec spec;
  spec.robot = a.robot;
  spec.safety = a.safety;
  spec.mode = a.mode;
  spec.joint = a.joint;
  spec.speed = a.speed;
  spec.scaling = a.scaling;
  if (a.mode != "linear" && a.mode != "joint" && a.mode != "imitation" && a.mode != "menu")
    throw InputError("", 0, "--mode '" + a.mode + "': expected linear, joint, imitation or menu");
  if (a.speed != "slow" && a.speed != "medium" && a.speed != "fast")
    throw InputError("", 0, "--speed '" + a.speed + "': expected slow, medium or fast");
  if (a.scaling != "precise" && a.scaling != "normal" && a.scaling != "big")
    throw InputError("", 0, "--scaling '" + a.scaling + "': expected precise, normal or big");
  backend::LinkOptions link_options;
  link_options.version = backend::ParseLabcommVersion(a.labcomm_version, "--labcomm-version");
  link_options.wire = backend::ParseWireContract(a.wire, "--wire");
  link_options.type_bindings = link_options.version == labcomm::Version::k2014Pre;
  const stack::StackConfig config = scenario::MakeStackConfig(spec);
  stack::ControlStack stack;
  try {
    stack.Configure(config);
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, e.what());
  }
  hand::Trace trace;
  if (!input.leap) trace = hand::LoadTraceFile(input.file);
  // the report's folder is proved writable now, not after the session (exit 3)
  if (!a.out.empty()) PrepareOutputDir(a.out);
  log::McapOptions mcap_options;
  mcap_options.compression = log::ParseMcapCompression(a.mcap_compression, "--mcap-compression");
  if (!a.mcap.empty()) PrepareOutputFile(a.mcap);
  // the teaching mode's library, hosted between cycles (the clock's epoch is set
  // when the loop's clock starts)
  const std::string cell_name = std::filesystem::path(a.cell).stem().string();
  const std::string library_dir =
      a.library.empty() ? teach::DefaultLibraryDir(cell_name) : a.library;
  std::error_code ec;
  if (std::filesystem::exists(library_dir, ec) && !std::filesystem::is_directory(library_dir, ec))
    throw InputError("", 0, "--library " + library_dir + ": not a directory");
  scenario::TeachHook teach(&stack, library_dir, cell_name, 0, stdout);
  // in process: the twin; over the link: the mirror the window and status show
  std::unique_ptr<backend::SimBackend> twin = backend::SimBackend::Load(a.cell);
  Vector6d q0;
  q0 << 0.0, 0.0, 0.0, 0.0, 90.0 * M_PI / 180.0, 0.0;  // the scenarios' start pose
  twin->Reset(q0, 0.0);

  InstallStopSignal();
  scenario::KinematicsTwistMap twist(config.robot);
  std::unique_ptr<backend::LinkBackend> link;
  std::unique_ptr<backend::EgmBackend> egm;
  backend::RobotBackend* robot_link = nullptr;  // the loop's robot: link or egm
  if (kind == BackendKind::kEgm) {
    backend::EgmLinkOptions egm_options;
    egm_options.timeout_s = a.egm_timeout_s;
    egm_options.robot_host = egm_robot.host;
    egm_options.robot_port = egm_robot.port;
    egm = backend::MakeEgmBackend(a.backend, egm_options);
    robot_link = egm.get();
    const std::string only_from =
        egm_robot.host.empty() ? ""
        : egm_robot.port == 0  ? ", only from " + egm_robot.host
                               : ", only from " + egm_robot.host + ":" + std::to_string(egm_robot.port);
    std::printf("backend: EGM joint mode, listening on UDP %s:%u; waiting for the robot's EgmRobot "
                "stream (timeout %.0f ms%s)\n",
                egm->local().host.c_str(), egm->port(), egm->options().timeout_s * 1e3, only_from.c_str());
    std::fflush(stdout);
    if (!WaitForEgmRobot(*egm)) {
      std::printf("stopped before the robot side connected\n");
      return kExitOk;
    }
    const RobotState s = egm->ReadState();
    twin->Reset(s.position, s.gripper);
    std::printf("robot side connected: EGM from %s, joints %s\n", egm->peer_text().c_str(),
                JointsDeg(s.position).c_str());
  }
  if (kind == BackendKind::kLabcomm) {
    link_options.twist = &twist;
    link = backend::MakeLinkBackend(a.backend, link_options);
    const backend::LinkEndpoint& e = link->peer().config().endpoint;
    std::printf("backend: LabComm %s, %s contract, %s %s:%u; waiting for the robot side\n",
                labcomm::VersionName(link_options.version), backend::WireContractName(link_options.wire),
                e.listen ? "listening on" : "connecting to", e.host.c_str(), link->port());
    std::fflush(stdout);
    if (!WaitForRobot(*link, 0.0)) {
      std::printf("stopped before the robot side connected\n");
      return kExitOk;
    }
    const RobotState s = link->ReadState();
    twin->Reset(s.position, s.gripper);
    std::printf("robot side connected: joints [%.1f %.1f %.1f %.1f %.1f %.1f] deg\n",
                s.position[0] * 180 / M_PI, s.position[1] * 180 / M_PI, s.position[2] * 180 / M_PI,
                s.position[3] * 180 / M_PI, s.position[4] * 180 / M_PI, s.position[5] * 180 / M_PI);
    robot_link = link.get();
  }

  // the hand source, on the loop's clock, which starts now; actions recorded by
  // gestures are named by the wall clock (UTC) from here
  scenario::LiveOptions options;
  options.origin = std::chrono::steady_clock::now();
  teach.set_epoch(static_cast<std::int64_t>(std::time(nullptr)));
  options.between = &teach;
  options.period = SecondsToNs(config.period_s);
  options.duration = SecondsToNs(a.duration_s);
  options.stop = &StopRequested;
  options.on_status = &PrintStatus;
  std::unique_ptr<hand::HandSource> source;
  const hand::LeapWebSocketSource* leap = nullptr;
  if (input.leap) {
    hand::LeapSourceOptions lo;
    lo.endpoint = input.endpoint;
    lo.origin = options.origin;
    // the one stale-input limit: the client's STALE is the stack's hold
    lo.stale_after_ns = SecondsToNs(config.watchdog.stale_input_s);
    auto s = std::make_unique<hand::LeapWebSocketSource>(lo);
    leap = s.get();
    source = std::move(s);
    std::printf("input: ws://%s:%u%s\n", lo.endpoint.host.c_str(), lo.endpoint.port,
                lo.endpoint.path.c_str());
  } else {
    if (options.duration == 0) options.duration = SecondsToNs(trace.duration_s);
    source = std::make_unique<hand::TraceSource>(trace, 0);
    std::printf("input: %s (%zu frames, %.3f s)\n", input.file.c_str(), trace.frames.size(),
                trace.duration_s);
  }
  options.user = const_cast<hand::LeapWebSocketSource*>(leap);
  if (!over_link)
    std::printf("backend: sim (%s), control every %.1f ms; Ctrl-C stops\n", a.cell.c_str(),
                config.period_s * 1e3);
  else
    std::printf("control every %.1f ms over the link; Ctrl-C stops\n", config.period_s * 1e3);
  std::printf("library: %s (%d action(s))\n", teach.library().dir().c_str(),
              teach.library().size());
  std::fflush(stdout);

  // the window: the same rendering and overlay as `handjog view`, on this (the
  // main) thread; the loop runs on its own and hands it snapshots without waiting
  std::vector<scenario::LoopObserver*> observers;
  scenario::HandView hands(stack);
  std::unique_ptr<scenario::ViewFeed> feed;
  if (a.view) {
    feed = std::make_unique<scenario::ViewFeed>("handjog run", &hands);
    observers = {&hands, feed.get()};
    options.stop = &StopOrWindowClosed;
  }

  // the MCAP log on the loop's clock, the raw hands from a tap on the source
  scenario::FrameTap tap(*source);
  std::unique_ptr<scenario::McapObserver> mcap;
  if (!a.mcap.empty()) {
    scenario::McapRunInfo info;
    info.name = "run " + a.input;
    info.robot_urdf = a.robot;
    info.wall_margin_m = config.safety.wall_margin;
    mcap = std::make_unique<scenario::McapObserver>(a.mcap, mcap_options, *twin, stack, info);
    mcap->set_frame_tap(&tap);
    observers.push_back(mcap.get());
  }

  scenario::LiveStats stats;
  long view_frames = 0;
  if (!feed) {
    stats = scenario::RunLiveLoop(stack, tap, *twin, options, observers, robot_link);
  } else {
    std::thread loop;
    scenario::LiveViewOptions v;
    v.title = "handjog run: " + a.input;
    v.width = 800;
    v.height = 600;
    v.quality = render::RenderQuality::kFast;  // software GL shares the loop's cores
    try {
      const bool user_closed = scenario::RunWindow(
          *feed, twin->model(), v,
          [&] {
            loop = std::thread([&] {
              stats = scenario::RunLiveLoop(stack, tap, *twin, options, observers, robot_link);
              feed->Close();
            });
          },
          &view_frames);
      if (user_closed) g_window_closed.store(true);
    } catch (const std::runtime_error& e) {
      // no window: the loop never started, nothing moved (or, should drawing fail
      // later, stop the loop first)
      if (loop.joinable()) {
        g_window_closed.store(true);
        loop.join();
      }
      throw std::runtime_error(std::string("--view: ") + e.what());
    }
    loop.join();
  }
  std::printf("stopped after %.1f s: %ld cycles (%ld late by a period or more, %ld skipped), "
              "%ld physics steps%s\n",
              NsToSeconds(stats.last.now), stats.last.cycles, stats.last.late_cycles,
              stats.last.overruns,
              stats.physics_steps,
              g_window_closed.load() ? " (window closed)" : StopRequested() ? " (Ctrl-C)" : "");
  if (feed)
    std::printf("view: %ld frames shown, %ld snapshots skipped while the window drew\n",
                view_frames, feed->skipped());
  if (link) std::printf("link: %s%s%s\n", backend::LinkStateName(link->state()),
                        *link->reason() ? ", " : "", link->reason());
  std::string egm_refused;  // "truncated 2, joint_jump 1"
  if (egm) {
    for (int r = 0; r < egm::kNumEgmRefusals; ++r) {
      const auto why = static_cast<egm::EgmRefusal>(r);
      if (egm->refused(why) == 0) continue;
      egm_refused += (egm_refused.empty() ? "" : ", ") + std::string(egm::EgmRefusalName(why)) + " " +
                     std::to_string(egm->refused(why));
    }
    std::printf("link: egm %s%s%s; %ld EgmRobot accepted, %ld answered, %ld refused%s%s%s\n",
                backend::EgmLinkStateName(egm->state()), *egm->reason() ? ", " : "", egm->reason(),
                static_cast<long>(egm->accepted()), static_cast<long>(egm->replies()),
                static_cast<long>(egm->refused()), egm_refused.empty() ? "" : " (",
                egm_refused.c_str(), egm_refused.empty() ? "" : ")");
  }
  if (mcap) {
    mcap->Finish(stats.last.now, {});
    std::printf("mcap: %s (%llu messages)\n", mcap->path().c_str(),
                static_cast<unsigned long long>(mcap->message_count()));
  }

  if (!a.out.empty()) {
    nlohmann::json j;
    j["input"] = a.input;
    j["backend"] = a.backend;
    j["wall_time_s"] = NsToSeconds(stats.last.now);
    j["control_cycles"] = stats.last.cycles;
    j["fresh_frames"] = stats.last.fresh_frames;
    j["overruns"] = stats.last.overruns;  // deadlines skipped
    j["late_cycles"] = stats.last.late_cycles;
    j["max_lateness_ms"] = stats.last.max_lateness * 1e-6;
    j["max_between_ms"] = stats.last.max_between * 1e-6;
    j["library"] = teach.library().dir();
    j["teach"] = teach.host().log();
    j["recorded"] = teach.host().recorded();
    j["physics_steps"] = stats.physics_steps;
    j["tcp_mm"] = {stats.last.tcp.x() * 1e3, stats.last.tcp.y() * 1e3, stats.last.tcp.z() * 1e3};
    if (feed) j["view_frames"] = view_frames;
    if (link) {
      j["link"]["state"] = backend::LinkStateName(link->state());
      j["link"]["reason"] = link->reason();
      j["link"]["connections"] = link->peer().connections();
      j["link"]["version"] = labcomm::VersionName(link_options.version);
      j["link"]["wire"] = backend::WireContractName(link_options.wire);
    }
    if (egm) {
      nlohmann::json& l = j["link"];
      l["protocol"] = "egm";
      l["state"] = backend::EgmLinkStateName(egm->state());
      l["reason"] = egm->reason();
      l["peer"] = egm->peer_text();
      l["links_lost"] = egm->links_lost();
      l["received"] = egm->received();
      l["accepted"] = egm->accepted();
      l["replies"] = egm->replies();
      for (int r = 0; r < egm::kNumEgmRefusals; ++r)
        l["refused"][egm::EgmRefusalName(static_cast<egm::EgmRefusal>(r))] =
            egm->refused(static_cast<egm::EgmRefusal>(r));
    }
    for (int c = 0; c < kNumSafetyCodes; ++c)
      j["status_cycles"][std::string(SafetyCodeName(static_cast<SafetyCode>(c)))] =
          stats.code_cycles[c];
    if (leap != nullptr) {
      const hand::LeapSourceStats ls = leap->stats();
      j["leap"]["frames"] = ls.frames;
      j["leap"]["connects"] = ls.connects;
      for (int r = 0; r < hand::kNumLeapDrops; ++r)
        j["leap"]["drops"][hand::LeapDropName(static_cast<hand::LeapDrop>(r))] = ls.drops[r];
    }
    const std::string path = a.out + "/run.json";
    {
      std::ofstream o(path + ".tmp");
      o << j.dump(2) << "\n";
      o.close();
      if (!o) throw EnvironmentError(path + ": cannot write the report");
    }
    std::filesystem::rename(path + ".tmp", path);
    std::printf("report: %s\n", path.c_str());
  }
  // the session's verdict on its peers, after the report is written: a robot link
  // lost on the way, or a Leap never reached, is not a good run
  if (link && link->link_was_lost()) {
    std::fprintf(stderr, "handjog: run: the link to the robot side was lost %d time(s)%s%s\n",
                 link->links_lost(), *link->reason() ? ": " : "", link->reason());
    return kExitInternal;
  }
  if (egm && egm->link_was_lost()) {
    std::fprintf(stderr, "handjog: run: the link to the robot side was lost %d time(s)%s%s\n",
                 egm->links_lost(), *egm->reason() ? ": " : "", egm->reason());
    return kExitInternal;
  }
  if (leap != nullptr && leap->stats().connects == 0) {
    const hand::LeapError e = leap->last_error();
    std::fprintf(stderr, "handjog: run: no Leap session: %s\n",
                 e.text.empty() ? "the service was never reached" : e.text.c_str());
    return hand::IsBadInput(e.failure) ? kExitBadInput : kExitInternal;
  }
  return kExitOk;
}

}  // namespace

void AddRunCommand(CLI::App& app, Commands* out) {
  CLI::App* cmd = app.add_subcommand("run", "live teleoperation of the twin in real time");
  auto args = std::make_shared<RunArgs>();
  cmd->add_option("--input", args->input, "trace:FILE, leap or leap:HOST:PORT")->required();
  cmd->add_option("--backend", args->backend,
                  "sim, labcomm (listen on 9513), labcomm:listen:[HOST:]PORT, "
                  "labcomm:connect:HOST:PORT, egm (EGM over UDP, listen on 6510) or "
                  "egm:[HOST:]PORT")
      ->capture_default_str();
  cmd->add_option("--labcomm-version", args->labcomm_version, "2014 | 2014-pre | 2013 | 2006")
      ->capture_default_str();
  cmd->add_option("--wire", args->wire, "joint | legacy (leap2extctrl as the original)")
      ->capture_default_str();
  cmd->add_option("--egm-timeout", args->egm_timeout_s,
                  "egm: seconds without an EgmRobot before the link counts as lost (above the "
                  "controller's sample rate)")
      ->check(InRange(0.008, 5.0))
      ->capture_default_str();
  cmd->add_option("--egm-robot", args->egm_robot,
                  "egm: only the controller at HOST (dotted IPv4) and, when given, PORT is heard; "
                  "default: the first valid EgmRobot's host is pinned");
  cmd->add_flag("--view", args->view, "show the twin in a window (GLFW) with the overlay");
  cmd->add_option("--duration", args->duration_s,
                  "seconds (0: the trace's length, or until Ctrl-C for leap)")
      ->check(InRange(0.0, 86400.0));
  cmd->add_option("--out", args->out, "write DIR/run.json at the end")->check(kOutputDir);
  cmd->add_option("--mcap", args->mcap, "also write the session as an MCAP log for Foxglove to FILE")
      ->check(kOutputFile);
  cmd->add_option("--mcap-compression", args->mcap_compression,
                  "MCAP chunk compression: none, zstd or lz4 (default zstd)")
      ->check(kMcapCompression);
  cmd->add_option("--library", args->library,
                  "the teaching mode's action library (default: actions/<cell>/)");
  cmd->add_option("--cell", args->cell, "MJCF of the cell")->capture_default_str();
  cmd->add_option("--robot", args->robot, "URDF of the arm")->capture_default_str();
  cmd->add_option("--safety", args->safety, "safety config")->capture_default_str();
  cmd->add_option("--mode", args->mode, "linear, joint, imitation or menu (start at the main menu)")
      ->capture_default_str();
  cmd->add_option("--joint", args->joint, "joint mode: the joint to start on, 1..6")
      ->check(CLI::Range(1, 6))
      ->capture_default_str();
  cmd->add_option("--scaling", args->scaling, "imitation: precise, normal or big")->capture_default_str();
  cmd->add_option("--speed", args->speed, "slow, medium or fast")->capture_default_str();
  out->push_back({cmd, [args] { return Run(*args); }});
}

}  // namespace handjog::app
