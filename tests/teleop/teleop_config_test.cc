#include "teleop/teleop_config.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace handjog::teleop {
namespace {

TEST(TeleopConfigTest, DefaultsAreTheThesisNumbers) {
  const TeleopConfig c;
  EXPECT_EQ(c.dead_band_translation_m, 0.100);
  EXPECT_EQ(c.dead_band_rotation_rad, 0.5);
  EXPECT_EQ(c.joint_tilt_threshold_rad, 0.5);
  EXPECT_EQ(c.base_linear_speed_mps, 0.040);
  EXPECT_EQ(c.base_angular_speed_radps, 0.1);
  EXPECT_EQ(c.base_joint_speed_radps, 0.2);
  EXPECT_EQ(c.speed, SpeedOption::kMedium);
  EXPECT_TRUE(c.sphere_modulation);
  EXPECT_EQ(c.modulation_reference_m, 0.150);
  EXPECT_EQ(c.disengage_after_loss_s, 2.5);
  for (bool on : c.dimension_enabled) EXPECT_TRUE(on);
  EXPECT_NO_THROW(ValidateTeleopConfig(c));
}

TEST(TeleopConfigTest, SpeedFactorsPerOption) {
  TeleopConfig c;
  c.speed = SpeedOption::kSlow;
  EXPECT_EQ(CartesianSpeedFactor(c), 0.5);
  EXPECT_EQ(JointSpeedFactor(c), 0.5);
  c.speed = SpeedOption::kMedium;
  EXPECT_EQ(CartesianSpeedFactor(c), 1.0);
  EXPECT_EQ(JointSpeedFactor(c), 1.0);
  c.speed = SpeedOption::kFast;
  EXPECT_EQ(CartesianSpeedFactor(c), 3.0);
  EXPECT_EQ(JointSpeedFactor(c), 1.5);
}

TEST(TeleopConfigTest, BadValuesThrowNamingTheField) {
  TeleopConfig c;
  c.base_linear_speed_mps = -0.04;
  try {
    ValidateTeleopConfig(c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "TeleopConfig.base_linear_speed_mps must be a non-negative finite number"),
              std::string::npos)
        << e.what();
  }
  c = TeleopConfig{};
  c.modulation_reference_m = 0.0;
  EXPECT_THROW(ValidateTeleopConfig(c), std::invalid_argument);
  c = TeleopConfig{};
  c.joint_speed_factors[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ValidateTeleopConfig(c), std::invalid_argument);
  c = TeleopConfig{};
  c.speed = static_cast<SpeedOption>(7);
  EXPECT_THROW(ValidateTeleopConfig(c), std::invalid_argument);
}

}  // namespace
}  // namespace handjog::teleop
