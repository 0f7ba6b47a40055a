#include "core/spsc_ring.h"

#include <algorithm>

namespace handjog {

// Each side announces that it sleeps (a *_waiting_ flag, under the mutex) before it
// reads the other's counter, and each side moves its counter before it reads the
// other's flag; with sequentially consistent atomics one of the two sees the other,
// so a wake-up is never lost, and the mutex is only taken by a side that sleeps or
// wakes a sleeper.

SpscRing::SpscRing(std::size_t slots, std::size_t wake_batch)
    : slots_(std::max<std::size_t>(1, slots)),
      wake_(std::clamp<std::size_t>(wake_batch, 1, std::max<std::size_t>(1, slots))) {}

std::size_t SpscRing::Acquire() {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  if (tail - head_.load() >= slots_) {
    std::unique_lock<std::mutex> lock(mutex_);
    consumer_cv_.notify_one();   // a full ring is a batch, whatever the batch's size
    producer_waiting_ = true;
    producer_cv_.wait(lock, [&] { return tail - head_.load() < slots_; });
    producer_waiting_ = false;
  }
  return static_cast<std::size_t>(tail % slots_);
}

void SpscRing::Publish() {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed) + 1;
  tail_.store(tail);
  if (consumer_waiting_.load() && tail - head_.load() >= wake_) {
    std::lock_guard<std::mutex> lock(mutex_);
    consumer_cv_.notify_one();
  }
}

void SpscRing::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  consumer_cv_.notify_one();
}

bool SpscRing::Take(std::size_t* slot) {
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  if (head == tail_.load()) {
    std::unique_lock<std::mutex> lock(mutex_);
    consumer_waiting_ = true;
    consumer_cv_.wait(lock, [&] { return tail_.load() - head >= wake_ || closed_; });
    consumer_waiting_ = false;
    if (head == tail_.load()) return false;   // closed, and nothing is left
  }
  *slot = static_cast<std::size_t>(head % slots_);
  return true;
}

void SpscRing::Release() {
  head_.store(head_.load(std::memory_order_relaxed) + 1);
  if (producer_waiting_.load()) {
    std::lock_guard<std::mutex> lock(mutex_);
    producer_cv_.notify_one();
  }
}

}  // namespace handjog
