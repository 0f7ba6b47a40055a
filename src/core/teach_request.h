#pragma once
// The seam between the menu (teleop) and the teaching mode (teach): what the user
// asked the action library to do this cycle, and the list of recorded actions the
// menu pages through. Both modules use these types; neither includes the other.

#include <cstdint>

namespace handjog {

// What the user asked the action library to do.
enum class TeachAction : std::uint8_t {
  kNone = 0,
  kRecord,      // start/arm a recording (the teach module decides what claps mean)
  kPlay,        // play action `index`
  kRename,      // rename action `index`
  kDelete,      // delete action `index`
  kBuildStart,  // begin composing a new action
  kBuildAdd,    // append action `index` to the one being built
  kBuildRest,   // append a rest
  kBuildDone,   // finish the built action
};

// One cycle's teach request (kNone when nothing was asked).
struct TeachRequest {
  TeachAction action = TeachAction::kNone;
  int index = -1;   // the chosen action's index in the catalog, or -1
};

// The recorded actions, as the teach module sees them. The menu reads it to page the
// action list; both calls must be real-time safe and stay valid while plugged in.
class ActionCatalog {
 public:
  virtual ~ActionCatalog() = default;
  virtual int size() const noexcept = 0;
  // name of action 0 <= index < size(); a stable C string
  virtual const char* name(int index) const noexcept = 0;
};

}  // namespace handjog
