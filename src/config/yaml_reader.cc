#include "config/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace handjog::config {
namespace {

std::string Join(std::initializer_list<std::string_view> names) {
  std::string s;
  for (const std::string_view n : names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}

}  // namespace

int LineOf(const YAML::Node& n) {
  if (!n.IsDefined()) return 0;
  const YAML::Mark m = n.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

std::string Quote(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

std::string FormatNumber(double x) {
  char buf[64];
  if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.1f", x);
    return buf;
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

YAML::Node ParseYaml(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin, e.mark.is_null() ? 0 : e.mark.line + 1,
                     "YAML syntax error: " + e.msg);
  }
}

std::string ReadFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read the " + what);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void YamlReader::Fail(int line, const std::string& what) const {
  throw InputError(origin_, line, what);
}

void YamlReader::Fail(const YAML::Node& at, const std::string& what) const {
  Fail(LineOf(at), what);
}

double YamlReader::Number(const YAML::Node& n, const std::string& name) const {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    Fail(n, name + " must be a number, not " + Quote(n));
  return v;
}

double YamlReader::Positive(const YAML::Node& n, const std::string& name) const {
  const double v = Number(n, name);
  if (!(v > 0.0)) Fail(n, name + " must be > 0, not " + FormatNumber(v));
  return v;
}

double YamlReader::NonNegative(const YAML::Node& n, const std::string& name) const {
  const double v = Number(n, name);
  if (!(v >= 0.0)) Fail(n, name + " must be >= 0, not " + FormatNumber(v));
  return v;
}

double YamlReader::InRange(const YAML::Node& n, const std::string& name, double lo,
                           double hi) const {
  const double v = Number(n, name);
  if (v < lo || v > hi)
    Fail(n, name + " " + FormatNumber(v) + " is outside [" + FormatNumber(lo) + ", " +
                FormatNumber(hi) + "]");
  return v;
}

int YamlReader::Integer(const YAML::Node& n, const std::string& name, int lo, int hi) const {
  const double v = Number(n, name);
  if (v != std::floor(v)) Fail(n, name + " must be a whole number, not " + Quote(n));
  if (v < lo || v > hi)
    Fail(n, name + " " + FormatNumber(v) + " is outside [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  return static_cast<int>(v);
}

Vector3d YamlReader::Vec3(const YAML::Node& n, const std::string& name) const {
  if (!n.IsSequence() || n.size() != 3)
    Fail(n, name + " must be a list of 3 numbers, not " + Quote(n));
  return Vector3d(Number(n[0], name + "[0]"), Number(n[1], name + "[1]"),
                  Number(n[2], name + "[2]"));
}

std::vector<double> YamlReader::Numbers(const YAML::Node& n, const std::string& name,
                                        std::size_t size) const {
  if (!n.IsSequence() || n.size() != size)
    Fail(n, name + " must be a list of " + std::to_string(size) + " numbers, not " + Quote(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < size; ++i)
    out.push_back(Number(n[i], name + "[" + std::to_string(i) + "]"));
  return out;
}

std::string YamlReader::Name(const YAML::Node& n, const std::string& name) const {
  if (!n.IsScalar()) Fail(n, name + " must be a name, not " + Quote(n));
  return n.Scalar();
}

bool YamlReader::Bool(const YAML::Node& n, const std::string& name) const {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    Fail(n, name + " must be true or false, not " + Quote(n));
  return v;
}

std::string YamlReader::OneOf(const YAML::Node& n, const std::string& name,
                              std::initializer_list<std::string_view> choices) const {
  const std::string v = Name(n, name);
  if (std::find(choices.begin(), choices.end(), v) == choices.end())
    Fail(n, "unknown " + name + " '" + v + "' (expected one of: " + Join(choices) + ")");
  return v;
}

YamlFields::YamlFields(const YamlReader& r, const YAML::Node& map, std::string what,
                       std::initializer_list<std::string_view> allowed,
                       std::initializer_list<std::string_view> nullable, int null_line)
    : r_(r), what_(std::move(what)), line_(std::max(1, LineOf(map))) {
  if (map.IsNull() && null_line > 0) {
    line_ = null_line;
    return;
  }
  if (!map.IsMap()) r.Fail(map, what_ + " must be a mapping, not " + Quote(map));
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node& key = it->first;
    if (!key.IsScalar()) r.Fail(key, "keys of " + what_ + " must be plain names");
    const std::string& k = key.Scalar();
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      r.Fail(key, "unknown key '" + k + "' in " + what_ + " (expected one of: " +
                      Join(allowed) + ")");
    for (const Entry& e : entries_)
      if (e.name == k) r.Fail(key, "duplicate key '" + k + "' in " + what_);
    if (it->second.IsNull() && std::find(nullable.begin(), nullable.end(), k) == nullable.end())
      r.Fail(key, "'" + k + "' in " + what_ + " has no value");
    entries_.push_back({k, LineOf(key), it->second});
  }
}

const YAML::Node* YamlFields::Find(std::string_view key) const {
  const Entry* e = Get(key);
  return e == nullptr ? nullptr : &e->value;
}

const YAML::Node& YamlFields::Require(std::string_view key) const {
  const YAML::Node* n = Find(key);
  if (n == nullptr) r_.Fail(line_, what_ + " needs '" + std::string(key) + "'");
  return *n;
}

int YamlFields::KeyLine(std::string_view key) const {
  const Entry* e = Get(key);
  return e == nullptr ? 0 : e->key_line;
}

const YamlFields::Entry* YamlFields::Get(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.name == key) return &e;
  return nullptr;
}

}  // namespace handjog::config
