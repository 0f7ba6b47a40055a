// Runs over preloaded resources (the model shared, the URDF and safety config
// loaded once) give what runs loading their own files give, bit for bit; resources
// that do not serve a scenario, or a timestep the shared model does not have, are
// refused with a message.

#include "scenario/scenario_resources.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "common/files.h"
#include "core/errors.h"
#include "scenario/runner.h"
#include "scenario/scenario_spec.h"

namespace handjog::scenario {
namespace {

using handjog::testing::kRoot;

ScenarioResources CellResources(const std::string& safety = "models/cell_safety.yaml") {
  return ScenarioResources(kRoot + "/models/lab_cell.xml", kRoot + "/models/irb140.urdf",
                           kRoot + "/" + safety);
}

ScenarioResult RunOver(const ScenarioSpec& spec, const ScenarioResources* resources) {
  RunOptions o;
  o.render = false;
  o.write = false;
  o.resources = resources;
  return RunScenario(spec, o);
}

TEST(ScenarioResources, ARunOverThemIsTheRunThatLoadsItsFiles) {
  const ScenarioResources res = CellResources();
  // a teaching scenario too: its action library lives in a directory of its own
  for (const char* name : {"safety_wall_table.yaml", "teach_record_play.yaml"}) {
    const ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/" + name);
    ASSERT_TRUE(res.Serves(spec)) << name;
    const ScenarioResult own = RunOver(spec, nullptr);
    const ScenarioResult shared = RunOver(spec, &res);
    EXPECT_TRUE(own.passed) << name;
    EXPECT_EQ(shared.passed, own.passed) << name;
    ASSERT_EQ(shared.expectations.size(), own.expectations.size()) << name;
    for (std::size_t i = 0; i < own.expectations.size(); ++i) {
      EXPECT_EQ(shared.expectations[i].name, own.expectations[i].name);
      EXPECT_EQ(shared.expectations[i].measured, own.expectations[i].measured)
          << name << " " << own.expectations[i].name;
      EXPECT_EQ(shared.expectations[i].detail, own.expectations[i].detail);
    }
    EXPECT_EQ(shared.report["status_cycles"], own.report["status_cycles"]) << name;
    EXPECT_EQ(shared.report["teach"], own.report["teach"]) << name;
    ASSERT_EQ(shared.recording.samples.size(), own.recording.samples.size()) << name;
  }
}

TEST(ScenarioResources, OtherFilesAreRefused) {
  const ScenarioResources res = CellResources("tests/fixtures/safety_zones_off.yaml");
  const ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/safety_wall_table.yaml");
  EXPECT_FALSE(res.Serves(spec));
  try {
    RunOver(spec, &res);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              spec.file + ": the preloaded resources (" + res.cell_path() + ", " +
                  res.robot_path() + ", " + res.safety_path() + ") are not the scenario's");
  }
}

TEST(ScenarioResources, ATimestepTheSharedModelLacksIsAnInputError) {
  const ScenarioResources res = CellResources();
  ScenarioSpec spec = LoadScenario(kRoot + "/scenarios/safety_wall_table.yaml");
  spec.physics_dt_s = 0.0005;
  try {
    RunOver(spec, &res);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              spec.file + ": physics_dt_s: physics timestep 0.000500 s: the twin shares its "
                          "model (read-only), whose step is 0.001000 s");
  }
  // the same step as the model's is no change
  spec.physics_dt_s = 0.001;
  EXPECT_TRUE(RunOver(spec, &res).passed);
}

}  // namespace
}  // namespace handjog::scenario
