#pragma once
// TeachHook: the teaching mode's between-cycles side of one run, the same for the
// lockstep loop (scenarios) and the live loop (`handjog run`): the action library
// in a directory, the LibraryHost that acts on the stack's TeachCycle after every
// cycle (saves recordings, starts playbacks, renames, deletes, builds), and the
// library's names plugged into the menu's action list. Not real-time: the loops
// call it between cycles (closed_loop.h, BetweenCycles).

#include <cstdint>
#include <cstdio>
#include <string>

#include "scenario/closed_loop.h"
#include "stack/control_stack.h"
#include "teach/action_library.h"
#include "teach/library_host.h"

namespace handjog::scenario {

class TeachHook final : public BetweenCycles {
 public:
  // Opens (creating it if needed: it records into it) the library in `dir` and plugs its names into
  // the stack's menu; the stack must be configured and outlive the hook. `cell`:
  // the cell's name, saved with each action; `epoch_unix_s`: the wall-clock time
  // (UTC, s) of loop time 0, for the actions' names. `echo` (may be null) gets one
  // line per thing done. Throws InputError when the library cannot be opened.
  TeachHook(stack::ControlStack* stack, const std::string& dir, std::string cell,
            std::int64_t epoch_unix_s, std::FILE* echo = nullptr);
  // Unplugs the names from the menu.
  ~TeachHook() override;
  TeachHook(const TeachHook&) = delete;
  TeachHook& operator=(const TeachHook&) = delete;

  void AfterCycle(TimeNs now) override;
  // The wall-clock time (UTC, s) of loop time 0 (LibraryHost::set_epoch).
  void set_epoch(std::int64_t epoch_unix_s) { host_.set_epoch(epoch_unix_s); }

  const teach::LibraryHost& host() const { return host_; }
  const teach::ActionLibrary& library() const { return library_; }

 private:
  stack::ControlStack* stack_;
  teach::ActionLibrary library_;
  teach::LibraryHost host_;
  std::FILE* echo_;
};

}  // namespace handjog::scenario
