#pragma once
// JSON files of every stage (FOLD, constraints, state, reports): a strict
// reader whose every complaint reads "FILE: what (json.path)", and a writer
// with one string-escaping rule and shortest round-trip numbers, so equal
// documents give equal bytes. The parser stays inside json.cpp.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cf::io {

/// Name of the document itself in error messages ("c.json: expected an object (top level)").
inline constexpr std::string_view kJsonTopLevel = "top level";

/// Path of an object member: "handles[0]" + "box" -> "handles[0].box" ("" + "box" -> "box").
std::string json_path(std::string_view parent, std::string_view key);
/// Path of an array element: "edges_vertices" + 3 -> "edges_vertices[3]".
std::string json_path(std::string_view parent, size_t index);

/// One value of a parsed document with its path; every accessor checks the
/// type and throws cf::Error(file, "expected X, found Y", path) when wrong.
/// Cheap to copy; keeps its document alive.
class JsonValue {
 public:
  const std::string& file() const;
  /// JSON path ("handles[0].transform"); empty for the document itself.
  const std::string& path() const { return m_path; }
  /// path(), or kJsonTopLevel for the document itself: the "where" of errors.
  std::string where() const;
  /// Throws cf::Error(file(), what, where()).
  [[noreturn]] void fail(const std::string& what) const;

  bool is_null() const;
  bool is_object() const;
  bool is_array() const;
  bool is_string() const;
  bool is_number() const;
  bool is_boolean() const;
  /// "null", "object", "array", "string", "number" or "boolean".
  std::string type_name() const;

  /// A finite number.
  double number() const;
  /// An integral number in [min, max] (2.0 counts as 2).
  long long integer(long long min, long long max) const;
  /// An index into `bound` items named `of` ("vertices"); any non-negative
  /// int when `of` is empty.
  int index(size_t bound = 2147483647u, std::string_view of = "") const;
  bool boolean() const;
  std::string string() const;

  /// Elements of an array, each with its path.
  std::vector<JsonValue> elements() const;
  /// An array of exactly `count` finite numbers.
  std::vector<double> numbers(size_t count) const;
  /// Number of elements of an array.
  size_t size() const;
  /// Element i of an array (i < size()).
  JsonValue operator[](size_t i) const;

  /// Keys of an object, in the document's (sorted) order.
  std::vector<std::string> keys() const;
  /// Member `key` of an object, if present.
  std::optional<JsonValue> find(std::string_view key) const;
  /// Member `key` of an object; "missing key 'key'" at this path when absent.
  JsonValue at(std::string_view key) const;
  /// Checks this is an object whose keys are all in `allowed`; "unknown key 'k'" at its path.
  void allow_keys(std::initializer_list<std::string_view> allowed) const;

  /// Compact JSON text of the value, written by JsonWriter's rules: equal
  /// values give equal text.
  std::string dump() const;

 private:
  struct Document;
  friend JsonValue parse_json(const std::string& text, const std::string& file);
  JsonValue(std::shared_ptr<const Document> doc, const void* node, std::string path);
  void expect(bool ok, std::string_view expected) const;

  std::shared_ptr<const Document> m_doc;
  const void* m_node;  // a node of m_doc's tree
  std::string m_path;
};

/// An object whose every member must be read: finish() reports the first
/// member nobody asked for, so a misspelt key never falls back to a default.
class JsonObject {
 public:
  /// Fails "expected an object, found ..." unless `value` is an object.
  explicit JsonObject(JsonValue value);
  const JsonValue& value() const { return m_value; }
  /// Member `key`, if present; marks it read.
  std::optional<JsonValue> get(std::string_view key);
  /// Member `key`; "missing key 'key'" when absent. Marks it read.
  JsonValue required(std::string_view key);
  /// Throws "unknown key 'k'" for the first member not read.
  void finish() const;

 private:
  JsonValue m_value;
  std::vector<std::string> m_read;
};

/// Parses a JSON document; `file` names it in errors: "empty file",
/// "malformed JSON: reason (line N)".
JsonValue parse_json(const std::string& text, const std::string& file);
/// Reads and parses a JSON file.
JsonValue read_json(const std::filesystem::path& path);

/// `s` as a JSON string literal: quotes, \" \\ \b \f \n \r \t, other control
/// characters as \u00XX, everything else (UTF-8 included) as it is.
std::string json_quoted(std::string_view s);

/// Builds JSON text piece by piece. Containers are laid out on lines (one
/// member per line, indented two spaces per level) or inline ("[1,2]",
/// {"a": 1, "b": 2}); everything inside an inline container is inline.
/// Numbers go through format_number; non-finite ones are written as null.
class JsonWriter {
 public:
  enum class Layout { kLines, kInline };

  JsonWriter& begin_object(Layout layout = Layout::kLines);
  JsonWriter& end_object();
  JsonWriter& begin_array(Layout layout = Layout::kLines);
  JsonWriter& end_array();
  /// Next member's key (inside an object); the value follows.
  JsonWriter& key(std::string_view name);
  JsonWriter& number(double x);
  JsonWriter& integer(long long x);
  JsonWriter& boolean(bool b);
  JsonWriter& string(std::string_view s);
  JsonWriter& null();
  /// Text that already is JSON (a dump(), say), written as it is.
  JsonWriter& raw(std::string_view json);

  /// The document, every container closed, with a final newline.
  std::string text() const;
  /// The document without the final newline (to embed with raw()).
  const std::string& value_text() const;

 private:
  struct Level {
    bool object;
    Layout layout;
    bool empty = true;
  };
  void separate();
  void open(bool object, Layout layout);
  void close(bool object);
  bool inline_here() const;

  std::string m_out;
  std::vector<Level> m_levels;
  bool m_after_key = false;
};

}  // namespace cf::io
