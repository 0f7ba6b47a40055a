// SpscRing: every slot passes from the producer to the consumer once, in order, with
// what the producer wrote in it, for rings of one slot up, batches of one up, and a
// consumer slower or quicker than the producer; Close lets the consumer take what is
// left first. Built twice: in core_tests, and with ThreadSanitizer as
// spsc_ring_tsan_tests (CMakeLists.txt), which fails on a data race in the hand-off.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <thread>
#include <vector>

#include "core/spsc_ring.h"

namespace handjog {
namespace {

// a slot as the log's are: plain data, written whole by the producer, read whole by
// the consumer, with no atomic of its own
struct Payload {
  std::uint64_t sequence = 0;
  std::array<std::uint64_t, 31> words{};
};

std::uint64_t Word(std::uint64_t sequence, std::size_t k) { return sequence * 2654435761u + k; }

struct Outcome {
  std::uint64_t taken = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t torn = 0;
};

// `count` payloads through a ring of `slots` slots waking the consumer in batches of
// `batch`; `spin` busy-work per slot slows one side so that the ring runs full (the
// consumer slow) or empty (the producer slow).
Outcome Pass(std::size_t slots, std::size_t batch, std::uint64_t count, int producer_spin,
             int consumer_spin) {
  SpscRing ring(slots, batch);
  std::vector<Payload> data(ring.size());
  Outcome out;
  std::thread consumer([&] {
    std::size_t i = 0;
    volatile std::uint64_t sink = 0;
    while (ring.Take(&i)) {
      const Payload& p = data[i];
      if (p.sequence != out.taken) ++out.out_of_order;
      for (std::size_t k = 0; k < p.words.size(); ++k)
        if (p.words[k] != Word(p.sequence, k)) {
          ++out.torn;
          break;
        }
      for (int s = 0; s < consumer_spin; ++s) sink = sink + 1;
      ++out.taken;
      ring.Release();
    }
  });
  volatile std::uint64_t sink = 0;
  for (std::uint64_t n = 0; n < count; ++n) {
    Payload& p = data[ring.Acquire()];
    p.sequence = n;
    for (std::size_t k = 0; k < p.words.size(); ++k) p.words[k] = Word(n, k);
    for (int s = 0; s < producer_spin; ++s) sink = sink + 1;
    ring.Publish();
  }
  ring.Close();
  consumer.join();
  return out;
}

TEST(SpscRing, EverySlotPassesOnceInOrderWhole) {
  struct Case {
    std::size_t slots, batch;
    int producer_spin, consumer_spin;
  };
  const Case cases[] = {
      {1, 1, 0, 0},   {1, 8, 0, 0},   {2, 8, 0, 0},     {3, 2, 0, 0},     {8, 8, 0, 0},
      {128, 8, 0, 0}, {128, 8, 0, 300}, {128, 8, 300, 0}, {5, 3, 0, 300},   {5, 3, 300, 0},
  };
  constexpr std::uint64_t kCount = 20000;
  for (const Case& c : cases) {
    const Outcome o = Pass(c.slots, c.batch, kCount, c.producer_spin, c.consumer_spin);
    const std::string what = "slots " + std::to_string(c.slots) + ", batch " +
                             std::to_string(c.batch) + ", spin " +
                             std::to_string(c.producer_spin) + "/" + std::to_string(c.consumer_spin);
    EXPECT_EQ(o.taken, kCount) << what;
    EXPECT_EQ(o.out_of_order, 0u) << what;
    EXPECT_EQ(o.torn, 0u) << what;
  }
}

TEST(SpscRing, CloseLetsTheConsumerTakeWhatIsLeftThenEnds) {
  // three published, fewer than a batch: the consumer sleeps until Close, then takes
  // all three, then Take is false
  SpscRing ring(16, 8);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ring.Acquire(), static_cast<std::size_t>(k));
    ring.Publish();
  }
  std::vector<std::size_t> taken;
  std::thread consumer([&] {
    std::size_t i = 0;
    while (ring.Take(&i)) {
      taken.push_back(i);
      ring.Release();
    }
  });
  ring.Close();
  consumer.join();
  EXPECT_EQ(taken, (std::vector<std::size_t>{0, 1, 2}));
  // a closed, empty ring ends at once
  std::size_t i = 99;
  EXPECT_FALSE(ring.Take(&i));
  EXPECT_EQ(i, 99u);
}

TEST(SpscRing, SizesAreClampedToAtLeastOne) {
  SpscRing ring(0, 0);
  EXPECT_EQ(ring.size(), 1u);
  EXPECT_EQ(ring.Acquire(), 0u);
  ring.Publish();
  std::size_t i = 7;
  ASSERT_TRUE(ring.Take(&i));   // a batch of one: no wait
  EXPECT_EQ(i, 0u);
  ring.Release();
  EXPECT_EQ(ring.Acquire(), 0u);
}

}  // namespace
}  // namespace handjog
