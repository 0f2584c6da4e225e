#include "fold/fold_state.h"

#include <charconv>
#include <cstdint>
#include <cstdio>

#include "io/json.h"
#include "util/error.h"

namespace cf::fold {
namespace {

std::string hex_double(double x) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::hex);
  return std::string(buf, r.ptr);
}

double parse_hex_double(const io::JsonValue& v) {
  const std::string s = v.string();
  double x = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x, std::chars_format::hex);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) v.fail("malformed number \"" + s + "\"");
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

// Rigid motions as arrays of 12 hex floats (R row by row, then t), one per line.
void write_motions(io::JsonWriter& w, const std::vector<primo::RigidMotion>& motions) {
  w.begin_array();
  for (const primo::RigidMotion& m : motions) {
    w.begin_array(io::JsonWriter::Layout::kInline);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) w.string(hex_double(m.R(i, j)));
    for (int i = 0; i < 3; ++i) w.string(hex_double(m.t(i)));
    w.end_array();
  }
  w.end_array();
}

std::vector<primo::RigidMotion> parse_motions(const io::JsonValue& list) {
  std::vector<primo::RigidMotion> out;
  for (const io::JsonValue& m : list.elements()) {
    if (m.size() != 12) m.fail("a unit motion needs 12 numbers");
    primo::RigidMotion r;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) r.R(i, k) = parse_hex_double(m[static_cast<size_t>(i * 3 + k)]);
    for (int i = 0; i < 3; ++i) r.t(i) = parse_hex_double(m[static_cast<size_t>(9 + i)]);
    out.push_back(r);
  }
  return out;
}

}  // namespace

std::string state_text(const FoldState& s) {
  io::JsonWriter w;
  w.begin_object();
  w.key("step").integer(s.step);
  w.key("input_hash").string(s.input_hash);
  w.key("options").raw(s.options_json);
  write_motions(w.key("unit_motions"), s.motions);
  write_motions(w.key("previous_unit_motions"), s.previous_motions);
  w.key("drive_offsets").begin_array(io::JsonWriter::Layout::kInline);
  for (double x : s.drive_offsets) w.string(hex_double(x));
  w.end_array();
  w.key("previous_drive_offsets").begin_array(io::JsonWriter::Layout::kInline);
  for (double x : s.previous_drive_offsets) w.string(hex_double(x));
  w.end_array();
  w.end_object();
  return w.text();
}

FoldState parse_state(const std::string& text, const std::string& name) {
  const io::JsonValue j = io::parse_json(text, name);
  j.allow_keys({"step", "input_hash", "options", "unit_motions", "previous_unit_motions", "drive_offsets",
                "previous_drive_offsets"});
  FoldState s;
  s.step = static_cast<int>(j.at("step").integer(0, 1 << 30));
  s.input_hash = j.at("input_hash").string();
  const io::JsonValue options = j.at("options");
  if (!options.is_object()) options.fail("expected an object, found " + options.type_name());
  s.options_json = options.dump();
  s.motions = parse_motions(j.at("unit_motions"));
  s.previous_motions = parse_motions(j.at("previous_unit_motions"));
  // Absent in the states of runs before driving lines tracked their mean.
  if (const auto offsets = j.find("drive_offsets"))
    for (const io::JsonValue& x : offsets->elements()) s.drive_offsets.push_back(parse_hex_double(x));
  // Absent in the states of runs before the offsets were predicted too.
  if (const auto offsets = j.find("previous_drive_offsets"))
    for (const io::JsonValue& x : offsets->elements()) s.previous_drive_offsets.push_back(parse_hex_double(x));
  return s;
}

}  // namespace cf::fold
