// handjog extctrl-sim --listen [HOST:]PORT | --connect HOST:PORT
//     [--labcomm-version 2014|2014-pre|2013|2006] [--wire legacy|joint]
//     [--cell models/lab_cell.xml] [--start-pose-deg J1,..,J6] [--period-s 0.004]
//
// The robot side of the LabComm link in front of the MuJoCo twin: decodes the
// commands, integrates (legacy) or tracks (joint) them, runs the drives' watchdog
// (no command for 3 cycles -> decelerate to standstill), steps physics in real
// time and sends extctrl2leap / joint_state back. Runs until SIGINT / SIGTERM.
// It refuses references outside the joint ranges, non-finite, or faster than the
// joint speed limits (holding the last accepted one) and counts them by reason in
// its last line.

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/flags.h"
#include "backend/labcomm/extctrl_twin.h"
#include "backend/labcomm/link_backend.h"
#include "backend/sim/sim_backend.h"
#include "core/data_paths.h"
#include "core/errors.h"

namespace handjog::app {
namespace {

std::atomic<bool> g_stop{false};

void OnExtctrlStop(int) { g_stop.store(true); }

struct ExtctrlArgs {
  std::string listen;
  std::string connect;
  std::string version = "2014";
  std::string wire = "joint";
  std::string cell = "models/lab_cell.xml";
  std::vector<double> start_deg = {0, 0, 0, 0, 90, 0};
  double period_s = 0.004;
};

int RunExtctrl(const ExtctrlArgs& a) {
  if (a.listen.empty() == a.connect.empty())
    throw InputError("extctrl-sim: give either --listen PORT or --connect HOST:PORT");
  backend::TwinOptions o;
  o.endpoint = a.listen.empty() ? backend::ParseLinkEndpoint("connect:" + a.connect, "--connect")
                                : backend::ParseLinkEndpoint("listen:" + a.listen, "--listen");
  o.version = backend::ParseLabcommVersion(a.version, "--labcomm-version");
  o.wire = backend::ParseWireContract(a.wire, "--wire");
  o.type_bindings = o.version == labcomm::Version::k2014Pre;
  if (!(a.period_s >= 1e-4 && a.period_s <= 0.1))
    throw InputError("--period-s: must be within 0.0001..0.1 s");
  o.period_s = a.period_s;
  if (a.start_deg.size() != kNumJoints)
    throw InputError("--start-pose-deg: needs 6 joint angles in degrees");
  Vector6d q;
  for (int i = 0; i < kNumJoints; ++i) {
    if (!std::isfinite(a.start_deg[i])) throw InputError("--start-pose-deg: not a number");
    q[i] = a.start_deg[i] * M_PI / 180.0;
  }
  backend::DriveConfig drive;
  drive.watchdog_s = 3 * a.period_s;  // three missed cycles, then decelerate
  // a relative model path falls back to the data folder, as scenario files do
  const std::string cell = ResolveDataPath(a.cell);
  std::unique_ptr<backend::SimBackend> sim = backend::SimBackend::Load(cell, drive);
  sim->Reset(q, 0.0);
  backend::ExtctrlTwin twin(*sim, o);
  std::signal(SIGINT, OnExtctrlStop);
  std::signal(SIGTERM, OnExtctrlStop);
  const int connections = twin.Run(g_stop, stdout);
  // where the twin ended, from MuJoCo: what a test of the controller side checks
  const mjData* d = sim->data();
  const int tcp = sim->tcp_site();
  // the references it refused (and held through), by reason
  std::printf("extctrl-sim: stopped after %d connection(s), %lld commands, %lld refused (%s %lld, %s %lld, "
              "%s %lld); tcp [%.2f %.2f %.2f] mm\n",
              connections, static_cast<long long>(twin.commands()), static_cast<long long>(twin.refused()),
              backend::RefusalName(backend::Refusal::kNonFinite),
              static_cast<long long>(twin.refused(backend::Refusal::kNonFinite)),
              backend::RefusalName(backend::Refusal::kOutOfRange),
              static_cast<long long>(twin.refused(backend::Refusal::kOutOfRange)),
              backend::RefusalName(backend::Refusal::kTooFast),
              static_cast<long long>(twin.refused(backend::Refusal::kTooFast)), d->site_xpos[3 * tcp] * 1e3,
              d->site_xpos[3 * tcp + 1] * 1e3, d->site_xpos[3 * tcp + 2] * 1e3);
  return kExitOk;
}

}  // namespace

void AddExtctrlCommand(CLI::App& app, Commands* out) {
  auto args = std::make_shared<ExtctrlArgs>();
  CLI::App* c = app.add_subcommand("extctrl-sim", "the robot side of a LabComm link, in front of the MuJoCo twin");
  c->add_option("--listen", args->listen, "[HOST:]PORT to accept the controller on");
  c->add_option("--connect", args->connect, "HOST:PORT of the controller (the lab PC listened on 9513)");
  c->add_option("--labcomm-version", args->version, "2014 | 2014-pre | 2013 | 2006 (default 2014)");
  c->add_option("--wire", args->wire, "legacy | joint (default joint)");
  c->add_option("--cell", args->cell, "MJCF of the cell (default models/lab_cell.xml)");
  c->add_option("--start-pose-deg", args->start_deg, "start joint angles, degrees")
      ->delimiter(',')
      ->check(InRange(-360.0, 360.0));
  c->add_option("--period-s", args->period_s, "control period in s (default 0.004)")
      ->check(InRange(0.001, 0.1));
  out->push_back({c, [args] { return RunExtctrl(*args); }});
}

}  // namespace handjog::app
