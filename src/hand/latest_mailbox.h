#pragma once
// LatestMailbox<T>: a single-producer / single-consumer latest-value mailbox (a
// triple buffer). The producer (a reader thread) publishes values; the consumer (the
// control cycle) takes the newest one not taken yet. Neither side ever waits, locks
// or allocates; a value is never torn (each side only touches its own slot and the
// slots change hands by one atomic exchange). Values the consumer had no time to take
// are overwritten: only the newest matters.

#include <array>
#include <atomic>
#include <cstdint>

namespace handjog::hand {

template <typename T>
class LatestMailbox {
 public:
  // Producer only. Copies `value` into the back slot and makes it the newest.
  void Publish(const T& value) noexcept {
    slots_[back_] = value;
    // hand the back slot over as the middle one, marked fresh; take the old middle
    const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh),
                                              std::memory_order_acq_rel);
    back_ = old & kIndex;
  }

  // Consumer only. If a value was published since the last Take, copies the newest
  // to *out and returns true; otherwise leaves *out alone and returns false.
  bool Take(T* out) noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndex;
    *out = slots_[front_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;                // producer's slot
  std::uint8_t front_ = 1;               // consumer's slot
  std::atomic<std::uint8_t> middle_{2};  // the slot in between, | kFresh when new
};

}  // namespace handjog::hand
