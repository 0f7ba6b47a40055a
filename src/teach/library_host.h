#pragma once
// TeachHost: the teaching mode's side outside the control cycle. After each Step it
// acts on what the cycle asked (StepResult::teach, ::teach_status) with the action
// library: saves a finished recording (named by the date and time of the clock,
// "YYYY-MM-DD_HH-MM-SS", "_2", "_3"... when taken), starts a playback of the chosen
// action, renames by gesture (appends "_renamed_N", the least free N >= 1, since a
// hand cannot type a name), deletes, and builds (Build: the chosen actions in order,
// "Rest" adds a 1 s rest, Done composes, validates against the cell and saves it as
// "build_YYYY-MM-DD_HH-MM-SS"). Every failure becomes a log line; nothing throws
// into the loop. Not real-time (file system): call between Steps.

#include <cstdint>
#include <string>
#include <vector>

#include "stack/control_stack.h"
#include "teach/action_library.h"
#include "teach/trajectory.h"

namespace handjog::stack {

class TeachHost {
 public:
  // `epoch_unix_s`: the wall-clock time (UTC) of stack time 0, for names.
  TeachHost(ControlStack* stack, teach::ActionLibrary* library, std::string cell,
            std::int64_t epoch_unix_s);
  TeachHost(const TeachHost&) = delete;
  TeachHost& operator=(const TeachHost&) = delete;

  // Acts on the last Step's result at stack time `now`; returns what it did (or "").
  std::string AfterStep(const StepResult& r, TimeNs now);

  const std::vector<std::string>& log() const { return log_; }
  // Names saved by recordings, in order.
  const std::vector<std::string>& recorded() const { return recorded_; }

 private:
  std::string Handle(const StepResult& r, TimeNs now);
  std::string FreeName(const std::string& base) const;
  std::string Stamp(TimeNs now) const;

  // the library's names as the menu's action list
  class Catalog final : public teleop::ActionCatalog {
   public:
    explicit Catalog(const teach::ActionLibrary* lib) : lib_(lib) {}
    int size() const noexcept override { return lib_->size(); }
    const char* name(int index) const noexcept override { return lib_->name(index); }

   private:
    const teach::ActionLibrary* lib_;
  };

  ControlStack* stack_;
  teach::ActionLibrary* library_;
  std::string cell_;
  std::int64_t epoch_;
  Catalog catalog_;
  std::vector<teach::BuildItem> build_;
  std::vector<std::string> log_;
  std::vector<std::string> recorded_;
};

}  // namespace handjog::stack
