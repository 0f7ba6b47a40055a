#pragma once
// MuJoCo's messages through handjog's own handlers: never a MUJOCO_LOG.TXT in the
// user's current directory (MuJoCo's default handlers append to one there), never a
// "Press Enter to exit". MuJoCo has one process-wide pair of handlers
// (mju_user_warning, mju_user_error) with no context argument, so a warning finds
// its twin through a per-thread capture:
// - a warning raised on a thread inside a WarningCapture is kept by that capture
//   (SimBackend captures around its own physics, so its warnings reach the scenario
//   report through physics_ok);
// - any other warning is one line on stderr: "handjog: MuJoCo warning: TEXT";
// - an error means MuJoCo cannot go on (out of memory, its stack overflowed): one line
//   on stderr, "handjog: MuJoCo error: TEXT", then exit code 3 (the environment
//   failed), as MuJoCo's own handler exits.
// MuJoCo 2.2.2's model compiler swaps these handlers for its own while mj_loadXML
// runs and restores them after: load models on one thread at a time (handjog does).

#include <array>
#include <cstddef>
#include <string>

namespace handjog::backend {

// The warnings MuJoCo raised during one twin's physics, as MuJoCo words them. MuJoCo
// reports each kind once per mjData until mj_resetData (the count of every
// occurrence is in mjData::warning), so a few entries hold them all. Fixed capacity:
// adding never allocates.
class MujocoWarnings {
 public:
  static constexpr int kCapacity = 8;    // mjNWARNING kinds, each reported once
  static constexpr int kMaxChars = 240;  // a longer text is cut here

  // Keeps `text` (cut to kMaxChars); past kCapacity only counts it. Real-time safe.
  void Add(const char* text) noexcept;
  // Forgets every warning. Real-time safe.
  void Clear() noexcept;

  // Number of texts kept, and of those counted past the capacity.
  int size() const { return size_; }
  int dropped() const { return dropped_; }
  // The i-th text kept, 0 <= i < size().
  const char* text(int i) const { return texts_[static_cast<std::size_t>(i)].data(); }
  // Every text kept, joined by "; ", then "; N more" for the dropped ones; "" when
  // there is none. Allocates: for reports.
  std::string Joined() const;

 private:
  std::array<std::array<char, kMaxChars + 1>, kCapacity> texts_{};
  int size_ = 0;
  int dropped_ = 0;
};

// Sets mju_user_warning and mju_user_error to handjog's handlers, once per process.
// Thread-safe; later calls do nothing. SimBackend calls it before it loads or shares
// a model, so every program that steps a twin has them.
void InstallMujocoHandlers();

// While it lives, MuJoCo warnings raised on this thread go to `sink` (not null); the
// capture active before it is restored when it ends, so captures nest. Real-time
// safe: two thread-local stores.
class WarningCapture {
 public:
  explicit WarningCapture(MujocoWarnings* sink) noexcept;
  ~WarningCapture();
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;

 private:
  MujocoWarnings* previous_;
};

}  // namespace handjog::backend
