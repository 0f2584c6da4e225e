#include "io/json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "util/atomic_file.h"
#include "util/check.h"
#include "util/error.h"
#include "util/number_format.h"
#include "util/text.h"

namespace cf::io {

using Json = nlohmann::json;

struct JsonValue::Document {
  Json root;
  std::string file;
};

namespace {

const Json& node_of(const void* node) { return *static_cast<const Json*>(node); }

std::string quote_key(std::string_view key) { return "'" + std::string(key) + "'"; }

// Writes a parsed value by JsonWriter's rules (used by dump()).
void write_value(JsonWriter& w, const Json& j) {
  switch (j.type()) {
    case Json::value_t::object:
      w.begin_object(JsonWriter::Layout::kInline);
      for (const auto& [key, value] : j.items()) {
        w.key(key);
        write_value(w, value);
      }
      w.end_object();
      break;
    case Json::value_t::array:
      w.begin_array(JsonWriter::Layout::kInline);
      for (const Json& value : j) write_value(w, value);
      w.end_array();
      break;
    case Json::value_t::string:
      w.string(j.get_ref<const std::string&>());
      break;
    case Json::value_t::boolean:
      w.boolean(j.get<bool>());
      break;
    case Json::value_t::number_integer:
      w.integer(j.get<long long>());
      break;
    case Json::value_t::number_unsigned:
      w.raw(std::to_string(j.get<unsigned long long>()));
      break;
    case Json::value_t::number_float:
      w.number(j.get<double>());
      break;
    default:
      w.null();
  }
}

}  // namespace

std::string json_path(std::string_view parent, std::string_view key) {
  std::string p(parent);
  if (!p.empty()) p += '.';
  p += key;
  return p;
}

std::string json_path(std::string_view parent, size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

// --- reading -----------------------------------------------------------------

JsonValue::JsonValue(std::shared_ptr<const Document> doc, const void* node, std::string path)
    : m_doc(std::move(doc)), m_node(node), m_path(std::move(path)) {}

const std::string& JsonValue::file() const { return m_doc->file; }

std::string JsonValue::where() const { return m_path.empty() ? std::string(kJsonTopLevel) : m_path; }

void JsonValue::fail(const std::string& what) const { throw Error(file(), what, where()); }

bool JsonValue::is_null() const { return node_of(m_node).is_null(); }
bool JsonValue::is_object() const { return node_of(m_node).is_object(); }
bool JsonValue::is_array() const { return node_of(m_node).is_array(); }
bool JsonValue::is_string() const { return node_of(m_node).is_string(); }
bool JsonValue::is_number() const { return node_of(m_node).is_number(); }
bool JsonValue::is_boolean() const { return node_of(m_node).is_boolean(); }

std::string JsonValue::type_name() const {
  const Json& j = node_of(m_node);
  return j.is_null() ? "null" : j.type_name();
}

void JsonValue::expect(bool ok, std::string_view expected) const {
  if (!ok) fail("expected " + std::string(expected) + ", found " + type_name());
}

double JsonValue::number() const {
  expect(is_number(), "a number");
  const double x = node_of(m_node).get<double>();
  if (!std::isfinite(x)) fail("number is not finite");
  return x;
}

long long JsonValue::integer(long long min, long long max) const {
  const std::string expected = "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  expect(is_number(), expected);
  const double x = node_of(m_node).get<double>();
  if (!(x == std::floor(x) && x >= static_cast<double>(min) && x <= static_cast<double>(max)))
    fail("expected " + expected + ", found " + format_number(x));
  return static_cast<long long>(x);
}

int JsonValue::index(size_t bound, std::string_view of) const {
  expect(is_number(), "an index");
  const double x = node_of(m_node).get<double>();
  if (x != std::floor(x)) fail("expected an index, found " + format_number(x));
  if (x < 0 || x >= static_cast<double>(bound)) {
    std::string what = "index " + format_number(x) + " out of range";
    if (!of.empty()) what += " (" + std::to_string(bound) + " " + std::string(of) + ")";
    fail(what);
  }
  return static_cast<int>(x);
}

bool JsonValue::boolean() const {
  expect(is_boolean(), "true or false");
  return node_of(m_node).get<bool>();
}

std::string JsonValue::string() const {
  expect(is_string(), "a string");
  return node_of(m_node).get<std::string>();
}

std::vector<JsonValue> JsonValue::elements() const {
  expect(is_array(), "an array");
  const Json& j = node_of(m_node);
  std::vector<JsonValue> out;
  out.reserve(j.size());
  for (size_t i = 0; i < j.size(); ++i) out.push_back(JsonValue(m_doc, &j[i], json_path(m_path, i)));
  return out;
}

std::vector<double> JsonValue::numbers(size_t count) const {
  if (!is_array() || size() != count) fail("expected an array of " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const JsonValue& v : elements()) out.push_back(v.number());
  return out;
}

size_t JsonValue::size() const {
  expect(is_array(), "an array");
  return node_of(m_node).size();
}

JsonValue JsonValue::operator[](size_t i) const {
  CHECK_LT(i, size());
  return JsonValue(m_doc, &node_of(m_node)[i], json_path(m_path, i));
}

std::vector<std::string> JsonValue::keys() const {
  expect(is_object(), "an object");
  std::vector<std::string> out;
  for (const auto& item : node_of(m_node).items()) out.push_back(item.key());
  return out;
}

std::optional<JsonValue> JsonValue::find(std::string_view key) const {
  expect(is_object(), "an object");
  const Json& j = node_of(m_node);
  const auto it = j.find(key);
  if (it == j.end()) return std::nullopt;
  return JsonValue(m_doc, &*it, json_path(m_path, key));
}

JsonValue JsonValue::at(std::string_view key) const {
  std::optional<JsonValue> v = find(key);
  if (!v) fail("missing key " + quote_key(key));
  return *v;
}

void JsonValue::allow_keys(std::initializer_list<std::string_view> allowed) const {
  for (const std::string& key : keys())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw Error(file(), "unknown key " + quote_key(key), json_path(m_path, key));
}

std::string JsonValue::dump() const {
  JsonWriter w;
  write_value(w, node_of(m_node));
  return w.value_text();
}

JsonObject::JsonObject(JsonValue value) : m_value(std::move(value)) {
  m_value.keys();  // fails unless an object
}

std::optional<JsonValue> JsonObject::get(std::string_view key) {
  m_read.emplace_back(key);
  return m_value.find(key);
}

JsonValue JsonObject::required(std::string_view key) {
  m_read.emplace_back(key);
  return m_value.at(key);
}

void JsonObject::finish() const {
  for (const std::string& key : m_value.keys())
    if (std::find(m_read.begin(), m_read.end(), key) == m_read.end())
      throw Error(m_value.file(), "unknown key " + quote_key(key), json_path(m_value.path(), key));
}

JsonValue parse_json(const std::string& text, const std::string& file) {
  if (is_blank(text)) throw Error(file, "empty file");
  auto doc = std::make_shared<JsonValue::Document>();
  doc->file = file;
  try {
    // Nesting is bounded while parsing: 10^5 levels parse, but would
    // overflow the stack of what walks the document afterwards.
    constexpr int kMaxDepth = 512;
    doc->root = Json::parse(text, [&](int depth, Json::parse_event_t, Json&) {
      if (depth > kMaxDepth) throw Error(file, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
      return true;
    });
  } catch (const Json::parse_error& e) {
    // nlohmann says "[json.exception.parse_error.101] parse error at line 2,
    // column 5: REASON": keep its line and its reason.
    const std::string message = e.what();
    const size_t at_line = message.find("at line ");
    const size_t colon = message.find(": ", at_line == std::string::npos ? 0 : at_line);
    const std::string reason = colon == std::string::npos ? message : message.substr(colon + 2);
    long line = 1;
    if (at_line != std::string::npos) line = std::strtol(message.c_str() + at_line + 8, nullptr, 10);
    throw Error(file, "malformed JSON: " + reason, "line " + std::to_string(line));
  } catch (const Json::exception& e) {
    // out_of_range.406 "number overflow parsing '1e999'": no position, so
    // the line is that of the number's first appearance.
    const std::string message = e.what();
    const size_t q1 = message.find('\''), q2 = message.rfind('\'');
    const size_t at = q1 < q2 ? text.find(message.substr(q1 + 1, q2 - q1 - 1)) : std::string::npos;
    const long line = at == std::string::npos ? 1 : line_at(text, at);
    const size_t bracket = message.find("] ");
    throw Error(file, "malformed JSON: " + message.substr(bracket == std::string::npos ? 0 : bracket + 2),
                "line " + std::to_string(line));
  }
  const void* root = &doc->root;
  return JsonValue(std::move(doc), root, "");
}

JsonValue read_json(const std::filesystem::path& path) { return parse_json(read_file(path), path.string()); }

// --- writing -----------------------------------------------------------------

std::string json_quoted(std::string_view s) {
  std::string o = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\b':
        o += "\\b";
        break;
      case '\f':
        o += "\\f";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\r':
        o += "\\r";
        break;
      case '\t':
        o += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += ch;
        }
    }
  }
  return o + "\"";
}

bool JsonWriter::inline_here() const {
  return std::any_of(m_levels.begin(), m_levels.end(), [](const Level& l) { return l.layout == Layout::kInline; });
}

// Separator and indentation before a member (key) or an array element.
void JsonWriter::separate() {
  if (m_levels.empty()) {
    CHECK(m_out.empty());  // one document per writer
    return;
  }
  Level& top = m_levels.back();
  const bool is_inline = inline_here();
  if (!top.empty) m_out += is_inline && top.object ? ", " : ",";
  top.empty = false;
  if (!is_inline) {
    m_out += '\n';
    m_out.append(2 * m_levels.size(), ' ');
  }
}

void JsonWriter::open(bool object, Layout layout) {
  if (m_after_key)
    m_after_key = false;
  else
    separate();
  m_out += object ? '{' : '[';
  m_levels.push_back({object, layout});
}

void JsonWriter::close(bool object) {
  CHECK(!m_levels.empty() && m_levels.back().object == object && !m_after_key);
  const bool lines = !inline_here() && !m_levels.back().empty;
  m_levels.pop_back();
  if (lines) {
    m_out += '\n';
    m_out.append(2 * m_levels.size(), ' ');
  }
  m_out += object ? '}' : ']';
}

JsonWriter& JsonWriter::begin_object(Layout layout) {
  open(true, layout);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  close(true);
  return *this;
}
JsonWriter& JsonWriter::begin_array(Layout layout) {
  open(false, layout);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  close(false);
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  CHECK(!m_levels.empty() && m_levels.back().object && !m_after_key);
  separate();
  m_out += json_quoted(name);
  m_out += ": ";
  m_after_key = true;
  return *this;
}

JsonWriter& JsonWriter::raw(std::string_view json) {
  if (m_after_key)
    m_after_key = false;
  else {
    CHECK(m_levels.empty() || !m_levels.back().object);
    separate();
  }
  m_out += json;
  return *this;
}

JsonWriter& JsonWriter::number(double x) {
  if (!std::isfinite(x)) return raw("null");
  std::string s;
  append_number(s, x);
  return raw(s);
}
JsonWriter& JsonWriter::integer(long long x) { return raw(std::to_string(x)); }
JsonWriter& JsonWriter::boolean(bool b) { return raw(b ? "true" : "false"); }
JsonWriter& JsonWriter::string(std::string_view s) { return raw(json_quoted(s)); }
JsonWriter& JsonWriter::null() { return raw("null"); }

const std::string& JsonWriter::value_text() const {
  CHECK(m_levels.empty() && !m_after_key);
  return m_out;
}

std::string JsonWriter::text() const { return value_text() + "\n"; }

}  // namespace cf::io
