// Building an action from a SPEC (trajectory.h): the spec's items, and their
// composition with blends between the pieces and rests that hold the pose.

#include "teach/trajectory.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/errors.h"

namespace handjog::teach {

std::vector<BuildItem> ParseBuildSpec(const std::string& spec) {
  auto fail = [&spec](std::size_t k, const std::string& what) -> InputError {
    return InputError("build spec \"" + spec + "\": item " + std::to_string(k) + " " + what);
  };
  std::vector<BuildItem> items;
  if (spec.empty()) throw InputError("build spec is empty");
  std::size_t start = 0;
  for (std::size_t k = 1;; ++k) {
    const std::size_t comma = spec.find(',', start);
    const std::string item =
        spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw fail(k, "is empty");
    BuildItem b;
    if (item.rfind("rest:", 0) == 0) {
      const std::string num = item.substr(5);
      char* end = nullptr;
      b.rest_s = std::strtod(num.c_str(), &end);
      if (num.empty() || end != num.c_str() + num.size() || !std::isfinite(b.rest_s) ||
          !(b.rest_s > 0.0) || b.rest_s > kMaxActionSeconds)
        throw fail(k, "\"" + item + "\": a rest needs seconds in (0, " +
                          std::to_string(static_cast<int>(kMaxActionSeconds)) + "], e.g. rest:1.5");
    } else {
      const std::size_t star = item.find('*');
      b.name = item.substr(0, star);
      const std::string why = NameProblem(b.name);
      if (!why.empty()) throw fail(k, "\"" + item + "\": the name " + why);
      if (star != std::string::npos) {
        const std::string num = item.substr(star + 1);
        char* end = nullptr;
        const long n = std::strtol(num.c_str(), &end, 10);
        if (num.empty() || end != num.c_str() + num.size() || n < 1 || n > 1000)
          throw fail(k, "\"" + item + "\": a repeat needs a count 1..1000, e.g. wave*3");
        b.repeats = static_cast<int>(n);
      }
    }
    items.push_back(b);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

namespace {

void Append(std::vector<ActionSample>* out, const std::vector<ActionSample>& piece,
            double period_s) {
  // the piece's first sample is the last one already there (same pose): skip it
  const std::size_t from = out->empty() ? 0 : 1;
  for (std::size_t k = from; k < piece.size(); ++k) {
    ActionSample s = piece[k];
    s.t = static_cast<double>(out->size()) * period_s;
    out->push_back(s);
  }
}

// Refuses a build that has grown over the cap of one action, at item `k`.
void CheckCap(std::size_t samples, double period_s, std::size_t k) {
  const std::string over =
      CapProblem(samples, static_cast<double>(samples > 0 ? samples - 1 : 0) * period_s);
  if (!over.empty())
    throw InputError("build refused at item " + std::to_string(k) + ": it would be at least " +
                     over);
}

}  // namespace

Action Compose(const std::vector<BuildItem>& items,
               const std::function<Action(const std::string&)>& load,
               const kinematics::RobotModel& model, const MotionLimits& limits,
               double period_s) {
  Action out;
  out.period_s = period_s;
  std::vector<ActionSample>& s = out.samples;
  bool any_action = false;
  std::size_t k = 0;
  for (const BuildItem& item : items) {
    ++k;
    if (item.name.empty()) {
      if (s.empty()) continue;   // a leading rest holds nothing yet; it starts at the first action
      ActionSample hold = s.back();
      hold.qd.setZero();
      s.back().qd.setZero();
      const long n = std::lround(item.rest_s / period_s);
      CheckCap(s.size() + static_cast<std::size_t>(n), period_s, k);
      std::vector<ActionSample> rest(static_cast<std::size_t>(n) + 1, hold);
      Append(&s, rest, period_s);
      continue;
    }
    const Action a = load(item.name);
    if (std::abs(a.period_s - period_s) > 1e-12)
      throw InputError("action \"" + item.name + "\" was taught at period " +
                       std::to_string(a.period_s) + " s, the build at " +
                       std::to_string(period_s) + " s");
    any_action = true;
    for (int r = 0; r < item.repeats; ++r) {
      // a safe transition from where the last piece ended to where this one starts
      if (!s.empty()) {
        s.back().qd.setZero();
        Append(&s, JointBlend(model, s.back().q, a.samples.front().q, s.back().gripper, limits,
                              period_s), period_s);
        s.back().gripper = a.samples.front().gripper;
        CheckCap(s.size(), period_s, k);
      }
      CheckCap(s.size() + a.samples.size() - (s.empty() ? 0 : 1), period_s, k);
      Append(&s, a.samples, period_s);
    }
  }
  if (!any_action) throw InputError("build spec names no action");
  return out;
}

}  // namespace handjog::teach
