#include "scenario/monitors.h"

#include <cmath>
#include <string>

#include "core/errors.h"
#include "scenario/expectation_kinds.h"
#include "scenario/monitor_util.h"

namespace handjog::scenario {
namespace {

using internal::Result;

class PhysicsOk final : public Monitor {
 public:
  void OnPhysicsStep(const backend::SimBackend& sim) override {
    const mjData* d = sim.data();
    bool finite = true;
    for (int i = 0; i < sim.model()->nq; ++i)
      if (!std::isfinite(d->qpos[i])) finite = false;
    finite_ = finite_ && finite;
    // failing at the step that raised a warning, and while the state is not finite
    const long warnings = sim.warning_count();
    Judge(sim.time(), !finite || warnings > warnings_seen_);
    warnings_seen_ = warnings;
  }
  ExpectationResult Finish(const backend::SimBackend& sim) override {
    OnPhysicsStep(sim);
    ExpectationResult r = Result("physics_ok", "warnings", sim.warning_count(), 0);
    r.passed = finite_ && sim.warning_count() == 0;
    r.detail = !finite_ ? "the state became non-finite"
                        : (sim.warning_count() == 0 ? "no MuJoCo warning"
                                                    : std::to_string(sim.warning_count()) +
                                                          " MuJoCo warnings" +
                                                          (sim.warnings().size() > 0
                                                               ? ": " + sim.warnings().Joined()
                                                               : ""));
    return r;
  }

 private:
  bool finite_ = true;
  long warnings_seen_ = 0;
};

const MonitorFactory& FindKind(const ExpectationSpec& e, const std::string& file) {
  for (const ExpectationKind& k : kExpectationKinds)
    if (e.kind == k.name) return *k.factory;
  std::string known;
  for (const ExpectationKind& k : kExpectationKinds)
    known += (known.empty() ? "" : ", ") + std::string(k.name);
  throw InputError(file, e.line, "unknown expectation '" + e.kind + "' (known: " + known + ")");
}

}  // namespace

void ValidateExpectation(const ExpectationSpec& e, const std::string& file) {
  FindKind(e, file).validate(e, file);
}

std::unique_ptr<Monitor> MakeMonitor(const ExpectationSpec& e, const MonitorContext& c) {
  return FindKind(e, c.file).make(e, c);
}

std::unique_ptr<Monitor> MakePhysicsMonitor() { return std::make_unique<PhysicsOk>(); }

}  // namespace handjog::scenario
