// InputWatchdog: stale input, the softener ramp and link loss, with exact numbers.

#include "safety/input_watchdog.h"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace handjog::safety {
namespace {

constexpr TimeNs kMs = 1'000'000;

TEST(InputStale, StaleExactlyAfterTheLimit) {
  const TimeNs limit = 100 * kMs;
  EXPECT_FALSE(InputStale(0, 0, limit));
  EXPECT_FALSE(InputStale(0, 100 * kMs, limit));
  EXPECT_TRUE(InputStale(0, 100 * kMs + 1, limit));
  EXPECT_FALSE(InputStale(5 * kMs, 105 * kMs, limit));
  EXPECT_TRUE(InputStale(5 * kMs, 105 * kMs + 1, limit));
}

TEST(SoftenerRamp, LinearFromZeroToOneOverSoftenerS) {
  EXPECT_EQ(SoftenerRamp(0, 2.0), 0.0);
  EXPECT_EQ(SoftenerRamp(500 * kMs, 2.0), 0.25);
  EXPECT_EQ(SoftenerRamp(1000 * kMs, 2.0), 0.5);
  EXPECT_EQ(SoftenerRamp(1500 * kMs, 2.0), 0.75);
  EXPECT_EQ(SoftenerRamp(1750 * kMs, 2.0), 0.875);
  EXPECT_LT(SoftenerRamp(2000 * kMs - 1, 2.0), 1.0);   // full only from 2 s on
  EXPECT_EQ(SoftenerRamp(2000 * kMs, 2.0), 1.0);
  EXPECT_EQ(SoftenerRamp(9000 * kMs, 2.0), 1.0);
  // no ramp at all
  EXPECT_EQ(SoftenerRamp(0, 0.0), 1.0);
}

TEST(InputWatchdogConfig, DefaultsAreTheOneStaleLimitAndATwoSecondRamp) {
  const InputWatchdogConfig c;
  EXPECT_EQ(c.stale_input_s, 0.100);
  EXPECT_EQ(c.stale_input_s, kDefaultStaleInputS);
  EXPECT_EQ(c.softener_s, 2.0);
}

TEST(InputWatchdogConfig, ABadValueNamesItsField) {
  InputWatchdog w;
  InputWatchdogConfig c;
  for (double bad : {0.0, -0.1, std::numeric_limits<double>::infinity()}) {
    c.stale_input_s = bad;
    try {
      w.Configure(c);
      ADD_FAILURE() << "stale_input_s " << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "stale_input_s must be positive and finite");
    }
  }
  c = InputWatchdogConfig{};
  c.softener_s = -0.5;
  try {
    w.Configure(c);
    ADD_FAILURE() << "softener_s -0.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "softener_s must be non-negative and finite");
  }
  c.softener_s = 0.0;   // no ramp is a valid choice
  EXPECT_NO_THROW(w.Configure(c));
}

class InputWatchdogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    InputWatchdogConfig c;
    c.stale_input_s = 0.100;
    c.softener_s = 2.0;
    watchdog_.Configure(c);
    watchdog_.Start(0, true);
  }
  // one cycle with a fresh frame of tracked hands (or not), the link up
  const InputVerdict& Fresh(TimeNs now, bool tracked = true) {
    return watchdog_.Update(now, true, tracked, true);
  }
  const InputVerdict& Silent(TimeNs now) { return watchdog_.Update(now, false, true, true); }

  InputWatchdog watchdog_;
};

TEST_F(InputWatchdogTest, StaleExactlyAfterTheLimitSinceTheLastFreshFrame) {
  EXPECT_FALSE(Fresh(0).stale);
  // the hands' gestures say tracked, but no frame came: stale after 100 ms exactly
  EXPECT_FALSE(Silent(100 * kMs).stale);
  EXPECT_TRUE(Silent(100 * kMs).tracking);
  const InputVerdict& v = Silent(100 * kMs + 1);
  EXPECT_TRUE(v.stale);
  EXPECT_FALSE(v.tracking);
  // a fresh frame ends it at once
  EXPECT_FALSE(Fresh(104 * kMs).stale);
  EXPECT_EQ(watchdog_.last_fresh(), 104 * kMs);
}

TEST_F(InputWatchdogTest, StaleFromStartWithoutAnyFrame) {
  watchdog_.Start(1000 * kMs, true);
  EXPECT_FALSE(Silent(1100 * kMs).stale);
  EXPECT_TRUE(Silent(1104 * kMs).stale);
}

TEST_F(InputWatchdogTest, TheFirstSightIsNotSoftened) {
  // not tracked for a second, then tracked: full factor, no ramp
  for (TimeNs t = 0; t < 1000 * kMs; t += 4 * kMs) EXPECT_EQ(Fresh(t, false).softener, 1.0);
  const InputVerdict& v = Fresh(1000 * kMs);
  EXPECT_EQ(v.softener, 1.0);
  EXPECT_FALSE(v.ramping);
}

TEST_F(InputWatchdogTest, RampsAfterALossOverTwoSeconds) {
  Fresh(0);
  Fresh(4 * kMs, false);   // lost
  Fresh(8 * kMs, false);
  // back at 12 ms: 0, then (t - 12 ms) / 2 s
  InputVerdict v = Fresh(12 * kMs);
  EXPECT_EQ(v.softener, 0.0);
  EXPECT_TRUE(v.ramping);
  v = Fresh(512 * kMs);
  EXPECT_EQ(v.softener, 0.25);
  v = Fresh(1012 * kMs);
  EXPECT_EQ(v.softener, 0.5);
  EXPECT_TRUE(v.ramping);
  v = Fresh(1762 * kMs);
  EXPECT_EQ(v.softener, 0.875);
  v = Fresh(2012 * kMs - 4 * kMs);
  EXPECT_LT(v.softener, 1.0);
  EXPECT_TRUE(v.ramping);
  v = Fresh(2012 * kMs);
  EXPECT_EQ(v.softener, 1.0);
  EXPECT_FALSE(v.ramping);
  // and it stays at 1
  EXPECT_EQ(Fresh(3000 * kMs).softener, 1.0);
}

TEST_F(InputWatchdogTest, StaleInputIsALossForTheRamp) {
  Fresh(0);
  // the sensor goes silent: stale from 100 ms + 1 ns on, the ramp starts when
  // fresh frames come back
  EXPECT_TRUE(Silent(104 * kMs).stale);
  EXPECT_TRUE(Silent(200 * kMs).stale);
  const InputVerdict& v = Fresh(204 * kMs);
  EXPECT_FALSE(v.stale);
  EXPECT_EQ(v.softener, 0.0);
  EXPECT_EQ(Fresh(1204 * kMs).softener, 0.5);
}

TEST_F(InputWatchdogTest, ALossDuringTheRampRestartsItFromZero) {
  Fresh(0);
  Fresh(4 * kMs, false);
  Fresh(8 * kMs);
  EXPECT_EQ(Fresh(1008 * kMs).softener, 0.5);
  Fresh(1012 * kMs, false);
  EXPECT_EQ(Fresh(1016 * kMs).softener, 0.0);
  EXPECT_EQ(Fresh(1516 * kMs).softener, 0.25);
}

TEST(InputWatchdog, NoRampWhenSoftenerIsZero) {
  InputWatchdog w;
  InputWatchdogConfig c;
  c.softener_s = 0.0;
  w.Configure(c);
  w.Start(0, true);
  w.Update(0, true, true, true);
  w.Update(4 * kMs, true, false, true);
  const InputVerdict& v = w.Update(8 * kMs, true, true, true);
  EXPECT_EQ(v.softener, 1.0);
  EXPECT_FALSE(v.ramping);
}

TEST(InputWatchdog, LinkLossAndRecovery) {
  InputWatchdog w;
  w.Configure(InputWatchdogConfig{});
  // a first state that is not valid is a lost link
  w.Start(0, false);
  EXPECT_TRUE(w.verdict().link_lost);
  InputVerdict v = w.Update(0, true, true, false);
  EXPECT_TRUE(v.link_lost);
  EXPECT_FALSE(v.link_back);
  // the first valid state says "resynchronise", once
  v = w.Update(4 * kMs, true, true, true);
  EXPECT_FALSE(v.link_lost);
  EXPECT_TRUE(v.link_back);
  v = w.Update(8 * kMs, true, true, true);
  EXPECT_FALSE(v.link_lost);
  EXPECT_FALSE(v.link_back);
  // lost again for two cycles, back on the third
  v = w.Update(12 * kMs, true, true, false);
  EXPECT_TRUE(v.link_lost);
  EXPECT_FALSE(v.link_back);
  v = w.Update(16 * kMs, true, true, false);
  EXPECT_TRUE(v.link_lost);
  v = w.Update(20 * kMs, true, true, true);
  EXPECT_FALSE(v.link_lost);
  EXPECT_TRUE(v.link_back);
  // the link says nothing about the hands: fresh, tracked, not softened
  EXPECT_FALSE(v.stale);
  EXPECT_EQ(v.softener, 1.0);
}

TEST(InputWatchdog, AValidFirstStateIsNoLoss) {
  InputWatchdog w;
  w.Configure(InputWatchdogConfig{});
  w.Start(0, true);
  const InputVerdict& v = w.Update(0, true, true, true);
  EXPECT_FALSE(v.link_lost);
  EXPECT_FALSE(v.link_back);
}

}  // namespace
}  // namespace handjog::safety
