#include "backend/sim/mujoco_messages.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include <mujoco/mujoco.h>

namespace handjog::backend {
namespace {

// exit code of a failed environment (the command line's kExitInternal)
constexpr int kExitEnvironment = 3;

// the capture of this thread's warnings; null: none (MuJoCo's handlers carry no
// context, so this is the one way from a warning to its twin)
thread_local MujocoWarnings* t_capture = nullptr;

void OnWarning(const char* text) {
  if (t_capture != nullptr) {
    t_capture->Add(text);
    return;
  }
  std::fprintf(stderr, "handjog: MuJoCo warning: %s\n", text);
}

[[noreturn]] void OnError(const char* text) {
  // MuJoCo expects this handler not to return: its state is not safe to continue
  std::fprintf(stderr, "handjog: MuJoCo error: %s\n", text);
  std::fflush(nullptr);
  std::_Exit(kExitEnvironment);
}

}  // namespace

void MujocoWarnings::Add(const char* text) noexcept {
  if (size_ == kCapacity) {
    ++dropped_;
    return;
  }
  // copy up to kMaxChars, always terminated
  std::array<char, kMaxChars + 1>& slot = texts_[static_cast<std::size_t>(size_)];
  ++size_;
  constexpr std::size_t kMax = kMaxChars;
  std::size_t n = 0;
  for (; text != nullptr && text[n] != '\0' && n < kMax; ++n) slot[n] = text[n];
  slot[n] = '\0';
}

void MujocoWarnings::Clear() noexcept {
  size_ = 0;
  dropped_ = 0;
}

std::string MujocoWarnings::Joined() const {
  std::string s;
  for (int i = 0; i < size_; ++i) {
    if (i > 0) s += "; ";
    s += text(i);
  }
  if (dropped_ > 0) s += "; " + std::to_string(dropped_) + " more";
  return s;
}

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = &OnWarning;
    mju_user_error = &OnError;
  });
}

WarningCapture::WarningCapture(MujocoWarnings* sink) noexcept : previous_(t_capture) {
  t_capture = sink;
}

WarningCapture::~WarningCapture() { t_capture = previous_; }

}  // namespace handjog::backend
