// The one list of expectation kinds (src/scenario/expectation_kinds.h) says what
// the monitors really accept: each row's parameters are exactly the keys its
// monitor reads, in the order its "unknown key" message lists them, and lookups go
// through it.

#include "scenario/expectation_kinds.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.h"
#include "scenario/monitors.h"

namespace handjog::scenario {
namespace {

// The keys a row documents, in order: "wall, point: tcp, sites: [a, b]" gives
// wall, point, sites (commas inside brackets belong to a default).
std::vector<std::string> DocumentedKeys(std::string_view params) {
  std::vector<std::string> keys;
  std::string item;
  int depth = 0;
  const auto flush = [&] {
    const std::size_t colon = item.find(':');
    std::string key = item.substr(0, colon);
    key.erase(0, key.find_first_not_of(' '));
    key.erase(key.find_last_not_of(' ') + 1);
    if (!key.empty()) keys.push_back(key);
    item.clear();
  };
  for (const char c : params) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      flush();
      continue;
    }
    item += c;
  }
  flush();
  return keys;
}

std::string ValidateError(const ExpectationSpec& e) {
  try {
    ValidateExpectation(e, "x.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(ExpectationKinds, DocumentedKeysReadsARow) {
  EXPECT_EQ(DocumentedKeys("wall, point: tcp, max_penetration_mm: 0"),
            (std::vector<std::string>{"wall", "point", "max_penetration_mm"}));
  EXPECT_EQ(DocumentedKeys("menus: [main, linear, ...], allow: [[a, b], ...]"),
            (std::vector<std::string>{"menus", "allow"}));
  EXPECT_EQ(DocumentedKeys(""), std::vector<std::string>{});
}

TEST(ExpectationKinds, EachRowListsExactlyTheKeysItsMonitorAccepts) {
  for (const ExpectationKind& k : kExpectationKinds) {
    std::string keys;
    for (const std::string& key : DocumentedKeys(k.params))
      keys += (keys.empty() ? "" : ", ") + key;
    const ExpectationSpec e{std::string(k.name), 4, YAML::Load("{no_such_key: 1}")};
    EXPECT_EQ(ValidateError(e), "x.yaml:1: unknown key 'no_such_key' in " + std::string(k.name) +
                                    " (expected one of: " + keys + ")");
  }
}

TEST(ExpectationKinds, NamesAreUniqueAndEveryKindHasAFactory) {
  std::set<std::string_view> names;
  for (const ExpectationKind& k : kExpectationKinds) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    ASSERT_NE(k.factory, nullptr) << k.name;
    EXPECT_NE(k.factory->validate, nullptr) << k.name;
    EXPECT_NE(k.factory->make, nullptr) << k.name;
  }
  EXPECT_EQ(names.size(), 22u);
}

TEST(ExpectationKinds, AnUnknownKindListsTheTableInOrder) {
  EXPECT_EQ(ValidateError({"wall_stopp", 9, YAML::Node()}),
            "x.yaml:9: unknown expectation 'wall_stopp' (known: wall_stop, no_contact, "
            "joint_range, joint_limit_stop, tcp_speed_max, moved, tcp_twist, tcp_still, "
            "tcp_circle, joint_jog, pick_and_place, softener_no_peak, engaged, menu_sequence, "
            "teach_replay, teach_play_complete, zone_clearance, no_self_contact, "
            "singularity_crossing, joint_speed_max, angular_speed_max, standstill)");
}

}  // namespace
}  // namespace handjog::scenario
