// What the stack itself reports, judged where the control guide's promise IS that
// state: engagement over a window, the sequence of menus shown. Kinds and
// parameters: expectation_kinds.h.

#include <string>
#include <string_view>
#include <vector>

#include "config/yaml_reader.h"
#include "scenario/expectation_kinds.h"
#include "scenario/monitor_util.h"
#include "teleop/menu.h"

namespace handjog::scenario {
namespace internal {
namespace {

class Engaged final : public Monitor {
 public:
  struct Spec {
    Window window;
    bool value = false;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"from_s", "to_s", "value"});
    Spec s;
    s.window = ReadWindow(r, f, "from_s", "to_s", false);
    if (const YAML::Node* n = f.Find("value")) s.value = r.Bool(*n, "value");
    return s;
  }
  Engaged(const Spec& s, const MonitorContext&) : spec_(s) {}
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend&) override {
    if (!spec_.window.Contains(now)) {
      Judge(now, false);
      return;
    }
    ++cycles_;
    if (step.engaged != spec_.value) {
      if (wrong_ == 0) first_wrong_ = NsToSeconds(now);
      ++wrong_;
    }
    Judge(now, step.engaged != spec_.value);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r = Result(std::string("engaged(") + (spec_.value ? "true" : "false") + ")" +
                                     spec_.window.Text(),
                                 "cycles", static_cast<double>(wrong_), 0);
    r.passed = cycles_ > 0 && wrong_ == 0;
    r.figures = {{"cycles", static_cast<double>(cycles_)}};
    r.detail = cycles_ == 0 ? "no control cycle in the window"
               : wrong_ == 0
                   ? "engaged was " + std::string(spec_.value ? "true" : "false") + " in all " +
                         std::to_string(cycles_) + " cycles"
                   : std::to_string(wrong_) + " cycles differ, the first at t = " +
                         Fmt(first_wrong_);
    return r;
  }

 private:
  Spec spec_;
  long cycles_ = 0, wrong_ = 0;
  double first_wrong_ = 0.0;
};

class MenuSequence final : public Monitor {
 public:
  struct Spec {
    std::vector<std::string> menus;
  };
  static Spec Parse(const YamlReader& r, const ExpectationSpec& e) {
    const YamlFields f = Params(r, e, {"menus"});
    const YAML::Node& m = f.Require("menus");
    if (!m.IsSequence() || m.size() == 0) r.Fail(m, "menus must be a non-empty list of menu names");
    Spec s;
    for (const auto& x : m) {
      const std::string name = r.Name(x, "menu");
      bool known = false;
      for (int i = 0; i < static_cast<int>(teleop::MenuId::kCount); ++i)
        known = known || teleop::MenuName(static_cast<teleop::MenuId>(i)) == name;
      if (!known)
        r.Fail(x, "unknown menu '" + name +
                      "' (known: main, teaching, joint, linear, options, imitation, speed, "
                      "scaling, dimensions, action_list)");
      s.menus.push_back(name);
    }
    return s;
  }
  MenuSequence(const Spec& s, const MonitorContext&) : spec_(s) {}
  void OnCycle(TimeNs now, const stack::StepResult& step, const backend::SimBackend&) override {
    const std::string_view name = teleop::MenuName(step.menu.current());
    if (seen_.empty() || seen_.back() != name) {
      seen_.emplace_back(name);
      // a menu off the expected sequence fails it from here on
      const std::size_t i = seen_.size() - 1;
      off_sequence_ = off_sequence_ || i >= spec_.menus.size() || spec_.menus[i] != name;
    }
    Judge(now, off_sequence_);
  }
  ExpectationResult Finish(const backend::SimBackend&) override {
    ExpectationResult r = Result("menu_sequence", "menus", static_cast<double>(seen_.size()),
                                 static_cast<double>(spec_.menus.size()));
    r.passed = seen_ == spec_.menus;
    std::string got;
    for (const auto& m : seen_) got += (got.empty() ? "" : " > ") + m;
    r.detail = "menus shown: " + got;
    return r;
  }

 private:
  Spec spec_;
  std::vector<std::string> seen_;
  bool off_sequence_ = false;
};

}  // namespace
}  // namespace internal

constinit const MonitorFactory kEngagedMonitor = internal::FactoryOf<internal::Engaged>();
constinit const MonitorFactory kMenuSequenceMonitor = internal::FactoryOf<internal::MenuSequence>();

}  // namespace handjog::scenario
