#pragma once
// The tests' files: the source tree they read (models/, scenarios/, traces/,
// tests/fixtures/), a fresh scratch directory per test, and whole-file text and
// JSON. kRoot comes from the build (HANDJOG_TEST_ROOT, tests/common in
// CMakeLists.txt): the tests' own path to the checkout, whatever the installed
// binary uses to find its data.

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

namespace handjog::testing {

// The source tree's root (no trailing slash).
inline const std::string kRoot = HANDJOG_TEST_ROOT;

// A fresh, empty directory for the running test, under the system's temp dir:
// handjog_<pid>_<Suite>.<Test>_<name> (outside a test, the suite's name alone).
// The pid keeps two test processes apart (two build trees on one machine run the
// same test at once); emptied when it exists, and left behind to look at.
inline std::filesystem::path TempDir(const std::string& name) {
  const ::testing::UnitTest* u = ::testing::UnitTest::GetInstance();
  std::string owner = "tests";
  if (const ::testing::TestInfo* t = u->current_test_info())
    owner = std::string(t->test_suite_name()) + "." + t->name();
  else if (const ::testing::TestSuite* s = u->current_test_suite())
    owner = s->name();
  // parameterized names hold '/'
  std::string dir = "handjog_" + std::to_string(::getpid()) + "_" + owner +
                    (name.empty() ? "" : "_" + name);
  for (char& c : dir)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '_';
  const std::filesystem::path d = std::filesystem::temp_directory_path() / dir;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The whole file; throws std::runtime_error when it cannot be read.
inline std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to the file (replacing it) and returns its path as a string.
inline std::string WriteText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// The file parsed as JSON; throws (std::runtime_error, nlohmann's parse_error)
// when it cannot be read or is not JSON.
inline nlohmann::json ReadJson(const std::filesystem::path& p) {
  return nlohmann::json::parse(ReadText(p));
}

}  // namespace handjog::testing
