#include "io/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "error_of.h"
#include "util/error.h"

namespace cf::io {
namespace {

template <typename F>
std::string error_of(F f) {
  return test::error_message(f);
}

TEST(Json, MalformedAndEmptyFilesAreReportedOneWay) {
  EXPECT_EQ(error_of([] { parse_json(" \n\t", "a.json"); }), "a.json: empty file");
  const std::string m = error_of([] { parse_json("{\n\"a\": [1,\n}", "a.json"); });
  EXPECT_EQ(m.rfind("a.json: malformed JSON: syntax error", 0), 0u) << m;
  EXPECT_NE(m.find("(line 3)"), std::string::npos) << m;
  const std::string end = error_of([] { parse_json("{\"a\": [\n", "a.json"); });
  EXPECT_NE(end.find("(line 2)"), std::string::npos) << end;
}

TEST(Json, TypeErrorsNameExpectedFoundAndPath) {
  const JsonValue j = parse_json(R"({"a": {"b": [1, "x", 2.5, -1, true]}})", "f");
  const JsonValue b = j.at("a").at("b");
  EXPECT_EQ(b.path(), "a.b");
  EXPECT_EQ(b[0].number(), 1);
  EXPECT_EQ(error_of([&] { b[1].number(); }), "f: expected a number, found string (a.b[1])");
  EXPECT_EQ(error_of([&] { b[2].index(); }), "f: expected an index, found 2.5 (a.b[2])");
  EXPECT_EQ(error_of([&] { b[3].index(); }), "f: index -1 out of range (a.b[3])");
  EXPECT_EQ(error_of([&] { b[0].index(1, "vertices"); }), "f: index 1 out of range (1 vertices) (a.b[0])");
  EXPECT_EQ(error_of([&] { b[4].string(); }), "f: expected a string, found boolean (a.b[4])");
  EXPECT_EQ(error_of([&] { b[0].integer(2, 5); }), "f: expected an integer from 2 to 5, found 1 (a.b[0])");
  EXPECT_EQ(error_of([&] { j.elements(); }), "f: expected an array, found object (top level)");
  EXPECT_EQ(error_of([&] { b.numbers(3); }), "f: expected an array of 3 numbers (a.b)");
  EXPECT_TRUE(b[4].boolean());
}

TEST(Json, MissingAndUnknownKeys) {
  const JsonValue j = parse_json(R"({"x": 1, "y": {"z": 2}})", "f");
  EXPECT_EQ(error_of([&] { j.at("w"); }), "f: missing key 'w' (top level)");
  EXPECT_EQ(error_of([&] { j.at("y").at("w"); }), "f: missing key 'w' (y)");
  EXPECT_EQ(error_of([&] { j.allow_keys({"x"}); }), "f: unknown key 'y' (y)");
  EXPECT_EQ(error_of([&] { j.at("y").allow_keys({"x"}); }), "f: unknown key 'z' (y.z)");
  EXPECT_EQ(error_of([&] { j.allow_keys({"x", "y"}); }), "");

  JsonObject o(j);
  EXPECT_EQ(o.get("x")->number(), 1);
  EXPECT_FALSE(o.get("nope"));
  EXPECT_EQ(error_of([&] { o.finish(); }), "f: unknown key 'y' (y)");
  o.required("y");
  EXPECT_EQ(error_of([&] { o.finish(); }), "");
  EXPECT_EQ(error_of([&] { JsonObject(j.at("x")); }), "f: expected an object, found number (x)");
}

TEST(Json, ValuesOutliveTheirParent) {
  JsonValue inner = parse_json(R"({"a": [[7]]})", "f").at("a")[0][0];
  EXPECT_EQ(inner.number(), 7);
  EXPECT_EQ(inner.where(), "a[0][0]");
  EXPECT_EQ(inner.file(), "f");
}

TEST(Json, QuotingHasOneRule) {
  EXPECT_EQ(json_quoted("a\"b\\c"), R"("a\"b\\c")");
  EXPECT_EQ(json_quoted("\n\t\r\b\f"), R"("\n\t\r\b\f")");
  EXPECT_EQ(json_quoted(std::string("\x01\x1f", 2)), R"("\u0001\u001f")");
  EXPECT_EQ(json_quoted("π"), "\"π\"");
  // What the writer quotes, the reader reads back.
  const std::string nasty = "line\nquote\"back\\slash\x02";
  JsonWriter w;
  w.begin_object().key(nasty).string(nasty).end_object();
  const JsonValue back = parse_json(w.text(), "w");
  EXPECT_EQ(back.keys().at(0), nasty);
  EXPECT_EQ(back.at(nasty).string(), nasty);
}

TEST(Json, WriterLayouts) {
  JsonWriter w;
  w.begin_object();
  w.key("n").number(0.1);
  w.key("z").number(-0.0);
  w.key("nan").number(std::nan(""));
  w.key("big").number(1e300);
  w.key("i").integer(-3);
  w.key("rows").begin_array();
  w.begin_array(JsonWriter::Layout::kInline).number(1).number(2).end_array();
  w.begin_array(JsonWriter::Layout::kInline).end_array();
  w.end_array();
  w.key("one").begin_object(JsonWriter::Layout::kInline);
  w.key("a").boolean(true).key("b").null().key("c").begin_array().integer(1).end_array();
  w.end_object();
  w.key("empty").begin_object().end_object();
  w.key("raw").raw("[1,2]");
  w.end_object();
  EXPECT_EQ(w.text(),
            "{\n"
            "  \"n\": 0.1,\n"
            "  \"z\": 0,\n"
            "  \"nan\": null,\n"
            "  \"big\": 1e+300,\n"
            "  \"i\": -3,\n"
            "  \"rows\": [\n"
            "    [1,2],\n"
            "    []\n"
            "  ],\n"
            "  \"one\": {\"a\": true, \"b\": null, \"c\": [1]},\n"
            "  \"empty\": {},\n"
            "  \"raw\": [1,2]\n"
            "}\n");
}

TEST(Json, DumpIsCanonical) {
  // Key order, spacing and 1 vs 1.0 do not change the dump; values do.
  const std::string a = parse_json(R"({"b": [1, 2.0], "a": {"x": "s"}})", "a").dump();
  const std::string b = parse_json(R"({"a":{"x":"s"},"b":[1.0,2]})", "b").dump();
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, R"({"a": {"x": "s"}, "b": [1,2]})");
  EXPECT_NE(a, parse_json(R"({"a": {"x": "t"}, "b": [1, 2]})", "c").dump());
  const double max = std::numeric_limits<double>::max();
  JsonWriter w;
  w.begin_array(JsonWriter::Layout::kInline).number(max).number(0.1 + 0.2).end_array();
  const JsonValue back = parse_json(w.text(), "w");
  EXPECT_EQ(back[0].number(), max);
  EXPECT_EQ(back[1].number(), 0.1 + 0.2);
  EXPECT_EQ(back.dump(), w.value_text());
}

TEST(Json, PathsJoin) {
  EXPECT_EQ(json_path("", "a"), "a");
  EXPECT_EQ(json_path("a", "b"), "a.b");
  EXPECT_EQ(json_path("a.b", 3), "a.b[3]");
}

}  // namespace
}  // namespace cf::io
