#pragma once
// SpscRing: the hand-off of slots from one producer thread to one consumer thread
// (the MCAP log's snapshots: scenario/mcap_observer.h). It counts; the caller owns
// the slots, an array of size() made before either thread starts. The producer fills
// slot Acquire() and Publish()es it; the consumer reads slot Take() and Release()s
// it. Slots pass in order and none is dropped: a full ring makes Acquire wait. The
// consumer sleeps until `wake_batch` slots are waiting (or the ring is full, or it is
// closed), so the two threads do not meet in the kernel for every slot.
//
// Acquire, Publish and Close are the producer's; Take and Release the consumer's.
// No call allocates.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>

namespace handjog {

class SpscRing {
 public:
  // slots >= 1 (0 counts as 1); wake_batch is clamped to [1, slots]
  SpscRing(std::size_t slots, std::size_t wake_batch);
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  std::size_t size() const { return slots_; }

  // The producer's side. The index of the slot to fill next (the same until it is
  // published); waits while the consumer holds every slot.
  std::size_t Acquire();
  // The acquired slot is the consumer's now.
  void Publish();
  // No more slots: the consumer takes what is published, then Take returns false.
  void Close();

  // The consumer's side. The next published slot, waiting for one; false once the
  // ring is closed and every published slot was taken.
  bool Take(std::size_t* slot);
  // The taken slot is free again.
  void Release();

 private:
  const std::size_t slots_;
  const std::size_t wake_;
  // slots published (tail_) and released (head_), counting up: tail_ - head_ are
  // the consumer's
  std::atomic<std::uint64_t> head_{0}, tail_{0};
  std::mutex mutex_;
  std::condition_variable consumer_cv_, producer_cv_;
  std::atomic<bool> consumer_waiting_{false}, producer_waiting_{false};
  bool closed_ = false;   // under mutex_
};

}  // namespace handjog
