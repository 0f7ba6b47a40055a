#include "teach/action.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <istream>
#include <utility>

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
  // the header a listing reads instead of the samples
  field("sample_count", a.samples.size());
  field("duration_s", a.duration_s());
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

// every key of the file, in the order ActionToJson writes them
constexpr const char* kKeys[] = {"format",   "version",      "name",       "created",
                                 "source",   "robot_hash",   "cell",       "period_s",
                                 "sample_count", "duration_s", "samples"};

std::string ValidKeys() {
  std::string s;
  for (const char* k : kKeys) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

const json& Field(const json& j, const char* key, json::value_t type, const std::string& origin) {
  auto it = j.find(key);
  if (it == j.end()) throw InputError(origin, 0, std::string("missing \"") + key + "\"");
  const bool ok = type == json::value_t::number_float ? it->is_number() : it->type() == type;
  if (!ok) throw InputError(origin, 0, std::string("\"") + key + "\" has the wrong type");
  return *it;
}

// The header fields of `j` (a JSON object); "samples" is not looked at.
ActionHeader CheckHeader(const json& j, const std::string& origin) {
  if (Field(j, "format", json::value_t::string, origin).get<std::string>() != kActionFormat)
    throw InputError(origin, 0, "\"format\" is not \"handjog-action\"");
  const json& ver = Field(j, "version", json::value_t::number_float, origin);
  if (!ver.is_number_integer() || ver.get<long>() != kActionVersion)
    throw InputError(origin, 0, "unsupported version " + ver.dump() + " (this build reads 1)");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : kKeys) known = known || it.key() == k;
    if (!known)
      throw InputError(origin, 0, "unknown key '" + it.key() + "' (valid: " + ValidKeys() + ")");
  }
  ActionHeader h;
  Action& a = h.meta;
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
  const bool has_count = j.contains("sample_count"), has_duration = j.contains("duration_s");
  if (has_count != has_duration)
    throw InputError(origin, 0, "\"sample_count\" and \"duration_s\" go together, one is missing");
  if (has_count) {
    const json& n = Field(j, "sample_count", json::value_t::number_float, origin);
    if (!n.is_number_integer() || n.get<long long>() < 1)
      throw InputError(origin, 0, "\"sample_count\" is not a whole number >= 1");
    const json& d = Field(j, "duration_s", json::value_t::number_float, origin);
    h.sample_count = n.get<std::size_t>();
    h.duration_s = d.get<double>();
    if (!std::isfinite(h.duration_s) || h.duration_s < 0.0)
      throw InputError(origin, 0, "\"duration_s\" is not a finite number >= 0");
    const std::string over = CapProblem(h.sample_count, h.duration_s);
    if (!over.empty()) throw InputError(origin, 0, "the action is " + over);
    const double expect = static_cast<double>(h.sample_count - 1) * a.period_s;
    if (std::abs(h.duration_s - expect) > 2e-6 + 1e-9 * static_cast<double>(h.sample_count))
      throw InputError(origin, 0, "\"duration_s\" is not (sample_count - 1) * period_s");
    h.counted = true;
  }
  return h;
}

// The SAX side of ReadActionHeader: the top object's values up to the "samples"
// key (containers kept as empty placeholders, so that a mistyped field is still
// named), then stop.
class HeaderSax {
 public:
  json top = json::object();
  bool reached_samples = false;
  bool not_object = false;
  std::string error;

  bool null() { return Value(nullptr); }
  bool boolean(bool v) { return Value(v); }
  bool number_integer(json::number_integer_t v) { return Value(v); }
  bool number_unsigned(json::number_unsigned_t v) { return Value(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return Value(v); }
  bool string(json::string_t& v) { return Value(v); }
  bool binary(json::binary_t&) { return Value(nullptr); }
  bool start_object(std::size_t) { return Open(json::object()); }
  bool start_array(std::size_t) {
    if (depth_ == 0) return Top();
    return Open(json::array());
  }
  bool end_object() { return --depth_, true; }
  bool end_array() { return --depth_, true; }
  bool key(json::string_t& k) {
    if (depth_ != 1) return true;
    key_ = k;
    if (k == "samples") {
      reached_samples = true;
      return false;   // stop: the header ends here
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) {
    error = e.what();
    return false;
  }

 private:
  bool Top() {
    not_object = true;
    return false;
  }
  template <typename T>
  bool Value(T&& v) {
    if (depth_ == 0) return Top();
    if (depth_ == 1) top[key_] = std::forward<T>(v);
    return true;
  }
  bool Open(json placeholder) {
    if (depth_ == 1) top[key_] = std::move(placeholder);
    ++depth_;
    return true;
  }
  int depth_ = 0;
  std::string key_;
};

}  // namespace

std::string ActionCapText() {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f s and %zu samples", kMaxActionSeconds, kMaxActionSamples);
  return buf;
}

std::string CapProblem(std::size_t samples, double duration_s) {
  if (samples <= kMaxActionSamples && duration_s <= kMaxActionSeconds + 1e-6) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.1f s and %zu samples, over the cap of one action (%s)",
                duration_s, samples, ActionCapText().c_str());
  return buf;
}

ActionHeader ReadActionHeader(std::istream& in, const std::string& origin) {
  HeaderSax sax;
  json::sax_parse(in, &sax);
  if (!sax.error.empty()) throw InputError(origin, 0, "not valid JSON (" + sax.error + ")");
  if (sax.not_object) throw InputError(origin, 0, "not a JSON object");
  ActionHeader h = CheckHeader(sax.top, origin);
  if (!sax.reached_samples) throw InputError(origin, 0, "missing \"samples\"");
  return h;
}

Action ActionFromJson(const std::string& text, const std::string& origin) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {   // a syntax error, or a number past a double
    throw InputError(origin, 0, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(origin, 0, "not a JSON object");
  ActionHeader h = CheckHeader(j, origin);
  Action a = std::move(h.meta);
  const json& samples = Field(j, "samples", json::value_t::array, origin);
  if (samples.empty()) throw InputError(origin, 0, "\"samples\" is empty");
  // the cap before the samples are converted (their times are checked below)
  const std::string over =
      CapProblem(samples.size(), static_cast<double>(samples.size() - 1) * a.period_s);
  if (!over.empty()) throw InputError(origin, 0, "the action is " + over);
  if (h.counted && h.sample_count != samples.size())
    throw InputError(origin, 0, "\"sample_count\" is " + std::to_string(h.sample_count) +
                                    " but the file has " + std::to_string(samples.size()) +
                                    " samples");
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
