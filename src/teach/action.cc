#include "teach/action.h"

#include <cmath>
#include <cstdio>
#include <ctime>

#include <nlohmann/json.hpp>

#include "core/errors.h"

namespace handjog::teach {

using nlohmann::json;

std::string NameProblem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > 64) return "is longer than 64 characters";
  if (name[0] == '.') return "starts with a dot";
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return "has a character outside [A-Za-z0-9_.-]";
  }
  return "";
}

void CheckName(const std::string& name) {
  const std::string why = NameProblem(name);
  if (!why.empty()) throw InputError("action name \"" + name + "\" " + why);
}

std::string HashToHex(std::uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return buf;
}

namespace {

std::tm Utc(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return tm;
}

}  // namespace

std::string NameFromTime(std::int64_t unix_s) {
  const std::tm tm = Utc(unix_s);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d_%H-%M-%S", &tm);
  return buf;
}

std::string IsoFromTime(std::int64_t unix_s) {
  const std::tm tm = Utc(unix_s);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string ActionToJson(const Action& a) {
  // one sample per line keeps the file readable and diffable
  std::string s = "{\n";
  auto field = [&s](const char* key, const json& v) {
    s += "  \"";
    s += key;
    s += "\": " + v.dump() + ",\n";
  };
  field("format", kActionFormat);
  field("version", kActionVersion);
  field("name", a.name);
  field("created", a.created);
  field("source", a.source);
  field("robot_hash", HashToHex(a.robot_hash));
  field("cell", a.cell);
  field("period_s", a.period_s);
  s += "  \"samples\": [";
  char buf[64];
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const ActionSample& p = a.samples[i];
    s += i == 0 ? "\n    [" : ",\n    [";
    std::snprintf(buf, sizeof buf, "%.6f", p.t);
    s += buf;
    for (int j = 0; j < kNumJoints; ++j) {
      std::snprintf(buf, sizeof buf, ", %.9g", p.q[j]);
      s += buf;
    }
    for (int j = 0; j < kNumJoints; ++j) {
      std::snprintf(buf, sizeof buf, ", %.9g", p.qd[j]);
      s += buf;
    }
    std::snprintf(buf, sizeof buf, ", %.6g]", p.gripper);
    s += buf;
  }
  s += a.samples.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return s;
}

namespace {

const json& Field(const json& j, const char* key, json::value_t type, const std::string& origin) {
  auto it = j.find(key);
  if (it == j.end()) throw InputError(origin, 0, std::string("missing \"") + key + "\"");
  const bool ok = type == json::value_t::number_float ? it->is_number() : it->type() == type;
  if (!ok) throw InputError(origin, 0, std::string("\"") + key + "\" has the wrong type");
  return *it;
}

}  // namespace

Action ActionFromJson(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(origin, 0, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(origin, 0, "not a JSON object");
  if (Field(j, "format", json::value_t::string, origin).get<std::string>() != kActionFormat)
    throw InputError(origin, 0, "\"format\" is not \"handjog-action\"");
  const json& ver = Field(j, "version", json::value_t::number_float, origin);
  if (!ver.is_number_integer() || ver.get<long>() != kActionVersion)
    throw InputError(origin, 0, "unsupported version " + ver.dump() + " (this build reads 1)");
  Action a;
  a.name = Field(j, "name", json::value_t::string, origin).get<std::string>();
  const std::string why = NameProblem(a.name);
  if (!why.empty()) throw InputError(origin, 0, "\"name\" " + why);
  a.created = Field(j, "created", json::value_t::string, origin).get<std::string>();
  a.source = Field(j, "source", json::value_t::string, origin).get<std::string>();
  a.cell = Field(j, "cell", json::value_t::string, origin).get<std::string>();
  const std::string hex = Field(j, "robot_hash", json::value_t::string, origin).get<std::string>();
  if (hex.size() != 16 || hex.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw InputError(origin, 0, "\"robot_hash\" is not 16 lowercase hex digits");
  a.robot_hash = std::stoull(hex, nullptr, 16);
  a.period_s = Field(j, "period_s", json::value_t::number_float, origin).get<double>();
  if (!(a.period_s > 0.0) || !std::isfinite(a.period_s))
    throw InputError(origin, 0, "\"period_s\" must be positive");
  const json& samples = Field(j, "samples", json::value_t::array, origin);
  if (samples.empty()) throw InputError(origin, 0, "\"samples\" is empty");
  a.samples.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const json& row = samples[i];
    const std::string where = "sample " + std::to_string(i + 1);
    if (!row.is_array() || row.size() != 14)
      throw InputError(origin, 0, where + " is not 14 numbers [t, q1..q6, qd1..qd6, gripper]");
    double v[14];
    for (int k = 0; k < 14; ++k) {
      if (!row[k].is_number()) throw InputError(origin, 0, where + " has a non-number");
      v[k] = row[k].get<double>();
      if (!std::isfinite(v[k])) throw InputError(origin, 0, where + " has a non-finite number");
    }
    ActionSample p;
    p.t = v[0];
    for (int k = 0; k < kNumJoints; ++k) {
      p.q[k] = v[1 + k];
      p.qd[k] = v[7 + k];
    }
    p.gripper = v[13];
    if (p.gripper < 0.0 || p.gripper > 1.0)
      throw InputError(origin, 0, where + ": gripper outside 0..1");
    // evenly spaced at the stored period (to the microsecond the text keeps)
    const double expect = static_cast<double>(i) * a.period_s;
    if (std::abs(p.t - expect) > 2e-6 + 1e-9 * static_cast<double>(i))
      throw InputError(origin, 0, where + ": t is not " + std::to_string(i) + " * period_s");
    a.samples.push_back(p);
  }
  return a;
}

}  // namespace handjog::teach
