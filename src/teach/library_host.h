#pragma once
// LibraryHost: the teaching mode's part between control cycles, for the scenario
// loop and the live loop alike. After each cycle it acts on what the cycle asked
// (the TeachCycle's status and the menu's request) with the action library: saves
// a finished recording (named by the date and time of the clock,
// "YYYY-MM-DD_HH-MM-SS", "_2", "_3"... when taken), starts a playback of the chosen
// action, renames by gesture (appends "_renamed_N", the least free N >= 1, since a
// hand cannot type a name), deletes, and builds (Build: the chosen actions in order,
// "Rest" adds a 1 s rest, Done composes, validates against the cell and saves it as
// "build_YYYY-MM-DD_HH-MM-SS"). Every failure becomes a log line; nothing throws
// into the loop. Not real-time (file system, planning): call between cycles, on the
// loop's thread.

#include <cstdint>
#include <string>
#include <vector>

#include "core/teach_request.h"
#include "core/types.h"
#include "kinematics/robot_model.h"
#include "safety/safety_config.h"
#include "teach/action_library.h"
#include "teach/teach_cycle.h"
#include "teach/trajectory.h"

namespace handjog::teach {

// What the host needs to know of the run, fixed for its life.
struct LibraryHostConfig {
  kinematics::RobotModel robot;    // the controller's model: its hash goes with each action
  safety::SafetyConfig safety;     // the cell's limits: builds are validated against them
  double period_s = 0.004;         // control period (s): builds are composed at it
  std::string cell;                // the cell's name, saved with each action
  std::int64_t epoch_unix_s = 0;   // wall-clock time (UTC, s) of loop time 0, for names
};

class LibraryHost {
 public:
  // Drives `cycle` (the stack's TeachCycle) with `library`; refreshes the library's
  // name list. Neither is owned; both must outlive the host. Throws InputError when
  // the library cannot be read.
  LibraryHost(TeachCycle* cycle, ActionLibrary* library, LibraryHostConfig config);
  LibraryHost(const LibraryHost&) = delete;
  LibraryHost& operator=(const LibraryHost&) = delete;

  // Acts on the cycle that ran at loop time `now` (ns); returns what it did, as
  // logged ("t=T s: ..."), or "" when there was nothing to do. Never throws.
  std::string AfterCycle(TimeNs now);
  // The wall-clock time (UTC, s) of loop time 0, when it is known only once the
  // loop's clock starts (a live run). Not real-time.
  void set_epoch(std::int64_t epoch_unix_s) { config_.epoch_unix_s = epoch_unix_s; }

  // The library's names for the menu's action list (plug it into the stack).
  const ActionCatalog& catalog() const { return catalog_; }
  const std::vector<std::string>& log() const { return log_; }
  // Names saved by recordings, in order.
  const std::vector<std::string>& recorded() const { return recorded_; }

 private:
  std::string Handle(TimeNs now);
  std::string FreeName(const std::string& base) const;
  std::string Stamp(TimeNs now) const;
  std::string Created(TimeNs now) const;
  // names a new action after `base` (a free name), stamps it and saves it
  void SaveNew(Action* a, const std::string& base, const char* source, TimeNs now);

  // the library's names as the menu's action list
  class Catalog final : public ActionCatalog {
   public:
    explicit Catalog(const ActionLibrary* lib) : lib_(lib) {}
    int size() const noexcept override { return lib_->size(); }
    const char* name(int index) const noexcept override { return lib_->name(index); }

   private:
    const ActionLibrary* lib_;
  };

  TeachCycle* cycle_;
  ActionLibrary* library_;
  LibraryHostConfig config_;
  Catalog catalog_;
  std::vector<BuildItem> build_;
  std::vector<std::string> log_;
  std::vector<std::string> recorded_;
};

}  // namespace handjog::teach
