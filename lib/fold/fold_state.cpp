#include "fold/fold_state.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "util/error.h"

namespace cf::fold {
namespace {

using Json = nlohmann::json;

std::string hex_double(double x) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::hex);
  return std::string(buf, r.ptr);
}

double parse_hex_double(const std::string& s, const std::string& name) {
  double x = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x, std::chars_format::hex);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) throw Error(name, "malformed number \"" + s + "\"");
  return x;
}

}  // namespace

std::string input_hash(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

// Rigid motions as arrays of 12 hex floats (R row by row, then t).
std::string motions_text(const std::vector<primo::RigidMotion>& motions) {
  std::string out = "[";
  for (size_t u = 0; u < motions.size(); ++u) {
    const primo::RigidMotion& m = motions[u];
    out += u ? ",\n    [" : "\n    [";
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) out += "\"" + hex_double(m.R(i, j)) + "\",";
    for (int i = 0; i < 3; ++i) out += "\"" + hex_double(m.t(i)) + (i < 2 ? "\"," : "\"");
    out += "]";
  }
  out += motions.empty() ? "]" : "\n  ]";
  return out;
}

std::vector<primo::RigidMotion> parse_motions(const Json& list, const std::string& name, const std::string& key) {
  std::vector<primo::RigidMotion> out;
  for (const Json& m : list) {
    if (m.size() != 12) throw Error(name, "a unit motion needs 12 numbers", key);
    primo::RigidMotion r;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) r.R(i, k) = parse_hex_double(m[static_cast<size_t>(i * 3 + k)].get<std::string>(), name);
    for (int i = 0; i < 3; ++i) r.t(i) = parse_hex_double(m[static_cast<size_t>(9 + i)].get<std::string>(), name);
    out.push_back(r);
  }
  return out;
}

}  // namespace

std::string state_text(const FoldState& s) {
  std::string out = "{\n  \"step\": " + std::to_string(s.step) + ",\n  \"input_hash\": " + Json(s.input_hash).dump() +
                    ",\n  \"options\": " + s.options_json + ",\n  \"unit_motions\": " +
                    motions_text(s.motions) + ",\n  \"previous_unit_motions\": " +
                    motions_text(s.previous_motions) + "\n}\n";
  return out;
}

FoldState parse_state(const std::string& text, const std::string& name) {
  FoldState s;
  try {
    const Json j = Json::parse(text);
    s.step = j.at("step").get<int>();
    s.input_hash = j.at("input_hash").get<std::string>();
    s.options_json = j.at("options").dump();
    s.motions = parse_motions(j.at("unit_motions"), name, "unit_motions");
    s.previous_motions = parse_motions(j.at("previous_unit_motions"), name, "previous_unit_motions");
  } catch (const Json::exception& e) {
    throw Error(name, std::string("not a state.json of curvefold-fold: ") + e.what());
  }
  return s;
}

}  // namespace cf::fold
