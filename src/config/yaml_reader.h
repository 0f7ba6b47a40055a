#pragma once
// Typed access to YAML configuration files (scenarios, traces, safety configs) with
// load-time errors that name the file and the 1-based line: "FILE:LINE: what".
// Configure-time only: everything here may allocate and throws InputError.

#include <array>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/types.h"

namespace handjog::config {

// 1-based line of a node, 0 when it has none.
int LineOf(const YAML::Node& n);

// How a node reads in a message: 'scalar', "a list", "a mapping", "nothing".
std::string Quote(const YAML::Node& n);

// Shortest text that reads back as x ("2.0" for integers, round-trip otherwise).
std::string FormatNumber(double x);

// Parses YAML text; a syntax error throws InputError naming origin and line.
YAML::Node ParseYaml(const std::string& text, const std::string& origin);

// Reads a whole file; throws InputError(path, 0, "cannot read ...") naming `what`.
std::string ReadFile(const std::string& path, const std::string& what);

// Value readers for one source; every failure names the origin and the node's line.
class YamlReader {
 public:
  explicit YamlReader(std::string origin) : origin_(std::move(origin)) {}
  const std::string& origin() const { return origin_; }

  [[noreturn]] void Fail(int line, const std::string& what) const;
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& what) const;

  // a finite number
  double Number(const YAML::Node& n, const std::string& name) const;
  double Positive(const YAML::Node& n, const std::string& name) const;
  double NonNegative(const YAML::Node& n, const std::string& name) const;
  // a number in [lo, hi]
  double InRange(const YAML::Node& n, const std::string& name, double lo, double hi) const;
  // an integer in [lo, hi]
  int Integer(const YAML::Node& n, const std::string& name, int lo, int hi) const;
  Vector3d Vec3(const YAML::Node& n, const std::string& name) const;
  // a list of exactly `size` numbers
  std::vector<double> Numbers(const YAML::Node& n, const std::string& name,
                              std::size_t size) const;
  // a plain scalar
  std::string Name(const YAML::Node& n, const std::string& name) const;
  bool Bool(const YAML::Node& n, const std::string& name) const;
  // one of the listed words
  std::string OneOf(const YAML::Node& n, const std::string& name,
                    std::initializer_list<std::string_view> choices) const;

 private:
  std::string origin_;
};

// The entries of one YAML mapping, checked against the keys it may hold: unknown
// and duplicate keys fail naming their line; only keys in `nullable` may be left
// without a value.
class YamlFields {
 public:
  // null_line > 0: a null `map` is an empty mapping written at that line
  YamlFields(const YamlReader& r, const YAML::Node& map, std::string what,
             std::initializer_list<std::string_view> allowed,
             std::initializer_list<std::string_view> nullable = {}, int null_line = 0);

  // the value under key, or nullptr
  const YAML::Node* Find(std::string_view key) const;
  // the value under key; fails naming the mapping's line when it is missing
  const YAML::Node& Require(std::string_view key) const;
  // the line of a key that is present (0 if absent)
  int KeyLine(std::string_view key) const;
  // the mapping's own line (1 when it has none, e.g. an empty document)
  int line() const { return line_; }
  const std::string& what() const { return what_; }

 private:
  struct Entry {
    std::string name;
    int key_line = 0;
    YAML::Node value;
  };
  const Entry* Get(std::string_view key) const;

  const YamlReader& r_;
  std::string what_;
  int line_ = 1;
  std::vector<Entry> entries_;
};

}  // namespace handjog::config
