#include "io/fold_document.h"

#include <cmath>

#include "io/json.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::io {
namespace {

constexpr double kAbsurdCoordinate = 1e9;

Eigen::MatrixXd coords(const JsonValue& v) {
  const std::vector<JsonValue> rows = v.elements();
  if (rows.empty()) return Eigen::MatrixXd(0, 2);
  const size_t dim = rows[0].size();
  if (dim != 2 && dim != 3) rows[0].fail("expected 2 or 3 coordinates, found " + std::to_string(dim));
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(dim));
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::vector<JsonValue> row = rows[i].elements();
    if (row.size() != dim)
      rows[i].fail("expected " + std::to_string(dim) + " coordinates like vertex 0, found " +
                   std::to_string(row.size()));
    for (size_t k = 0; k < dim; ++k) {
      const double x = row[k].number();
      if (std::abs(x) > kAbsurdCoordinate) row[k].fail("coordinate " + format_number(x) + " is absurdly large");
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = x;
    }
  }
  return m;
}

std::vector<std::string> strings(const JsonValue& v) {
  if (v.is_string()) return {v.string()};  // lenient: a lone class name
  std::vector<std::string> out;
  for (const JsonValue& s : v.elements()) out.push_back(s.string());
  return out;
}

FoldFrame read_frame(const JsonValue& f) {
  FoldFrame frame;
  for (const std::string& key : f.keys()) {
    const JsonValue value = f.at(key);
    if (key == "frame_title")
      frame.title = value.string();
    else if (key == "frame_classes")
      frame.frame_classes = strings(value);
    else if (key == "frame_parent")
      frame.parent = static_cast<int>(value.number());
    else if (key == "frame_inherit")
      frame.inherit = value.boolean();
    else if (key == "vertices_coords")
      frame.vertices_coords = coords(value);
    else
      frame.extra[key] = value.dump();
  }
  return frame;
}

// A per-edge array, one entry per edge.
std::vector<JsonValue> per_edge(const JsonValue& v, size_t ne) {
  std::vector<JsonValue> out = v.elements();
  if (out.size() != ne)
    v.fail("has " + std::to_string(out.size()) + " entries for " + std::to_string(ne) + " edges");
  return out;
}

}  // namespace

FoldDocument parse_fold(const std::string& text, const std::string& name) {
  const JsonValue j = parse_json(text, name);
  if (!j.is_object()) j.fail("expected an object, found " + j.type_name());

  FoldDocument doc;
  doc.file_spec = 0;
  // Vertices first: the index checks of edges and faces need their count.
  const std::optional<JsonValue> vc = j.find("vertices_coords");
  doc.vertices_coords = vc ? coords(*vc) : Eigen::MatrixXd(0, 2);
  const size_t nv = static_cast<size_t>(doc.vertices_coords.rows());
  // Without coordinates every index below would be "out of range (0
  // vertices)"; say what is missing instead.
  if (!vc)
    for (const char* key : {"edges_vertices", "faces_vertices"})
      if (j.find(key))
        throw Error(name, std::string("no vertices_coords, yet ") + key + " refers to vertices", key);

  doc.edges_vertices.resize(0, 2);
  if (const std::optional<JsonValue> ev = j.find("edges_vertices")) {
    const std::vector<JsonValue> edges = ev->elements();
    doc.edges_vertices.resize(static_cast<Eigen::Index>(edges.size()), 2);
    for (size_t e = 0; e < edges.size(); ++e) {
      const std::vector<JsonValue> pair = edges[e].elements();
      if (pair.size() != 2) edges[e].fail("expected 2 vertex indices, found " + std::to_string(pair.size()));
      const auto row = static_cast<Eigen::Index>(e);
      for (int k = 0; k < 2; ++k) doc.edges_vertices(row, k) = pair[static_cast<size_t>(k)].index(nv, "vertices");
      if (doc.edges_vertices(row, 0) == doc.edges_vertices(row, 1)) edges[e].fail("edge joins a vertex to itself");
    }
  }
  const size_t ne = static_cast<size_t>(doc.edges_vertices.rows());

  for (const std::string& key : j.keys()) {
    if (key == "vertices_coords" || key == "edges_vertices") continue;
    const JsonValue value = j.at(key);
    if (key == "file_spec")
      doc.file_spec = value.number();
    else if (key == "file_creator")
      doc.file_creator = value.string();
    else if (key == "file_title")
      doc.file_title = value.string();
    else if (key == "file_classes")
      doc.file_classes = strings(value);
    else if (key == "frame_classes")
      doc.frame_classes = strings(value);
    else if (key == "frame_unit")
      doc.frame_unit = value.string();
    else if (key == "edges_assignment") {
      for (const JsonValue& entry : per_edge(value, ne)) {
        const std::string a = entry.string();
        const std::string known = "BMVFUCJ";
        if (a.size() != 1 || known.find(static_cast<char>(std::toupper(a[0]))) == std::string::npos)
          entry.fail("unknown assignment \"" + a + "\" (expected one of B M V F U C J)");
        doc.edges_assignment.push_back(static_cast<char>(std::toupper(a[0])));
      }
    } else if (key == "edges_foldAngle") {
      const std::vector<JsonValue> angles = per_edge(value, ne);
      doc.edges_foldAngle.resize(static_cast<Eigen::Index>(ne));
      for (size_t e = 0; e < ne; ++e) {
        // null is how some writers say "not set"; keep it as NaN for the caller.
        const double angle = angles[e].is_null() ? std::nan("") : angles[e].number();
        if (std::abs(angle) > 180.0) angles[e].fail("fold angle beyond ±180 degrees");
        doc.edges_foldAngle(static_cast<Eigen::Index>(e)) = angle;
      }
    } else if (key == "faces_vertices") {
      for (const JsonValue& poly : value.elements()) {
        const std::vector<JsonValue> corners = poly.elements();
        if (corners.size() < 3)
          poly.fail("a face needs at least 3 vertices, found " + std::to_string(corners.size()));
        std::vector<int> face;
        for (const JsonValue& c : corners) face.push_back(c.index(nv, "vertices"));
        doc.faces_vertices.push_back(std::move(face));
      }
    } else if (key == "file_frames") {
      for (const JsonValue& f : value.elements()) {
        if (!f.is_object()) f.fail("expected an object, found " + f.type_name());
        doc.frames.push_back(read_frame(f));
      }
    } else {
      doc.extra[key] = value.dump();
    }
  }
  return doc;
}

FoldDocument read_fold(const std::filesystem::path& path) { return parse_fold(read_file(path), path.string()); }

namespace {

using Layout = JsonWriter::Layout;

// One row per line, each row inline: [[x,y],[x,y]] as FOLD tools print it.
void write_rows(JsonWriter& w, const Eigen::MatrixXd& m) {
  w.begin_array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    w.begin_array(Layout::kInline);
    for (Eigen::Index k = 0; k < m.cols(); ++k) w.number(m(i, k));
    w.end_array();
  }
  w.end_array();
}

void write_strings(JsonWriter& w, const std::vector<std::string>& v) {
  w.begin_array(Layout::kInline);
  for (const std::string& s : v) w.string(s);
  w.end_array();
}

}  // namespace

std::string fold_text(const FoldDocument& doc) {
  JsonWriter w;
  w.begin_object();
  w.key("file_spec").number(doc.file_spec);
  if (!doc.file_creator.empty()) w.key("file_creator").string(doc.file_creator);
  if (!doc.file_title.empty()) w.key("file_title").string(doc.file_title);
  if (!doc.file_classes.empty()) write_strings(w.key("file_classes"), doc.file_classes);
  if (!doc.frame_classes.empty()) write_strings(w.key("frame_classes"), doc.frame_classes);
  if (!doc.frame_unit.empty()) w.key("frame_unit").string(doc.frame_unit);
  write_rows(w.key("vertices_coords"), doc.vertices_coords);
  write_rows(w.key("edges_vertices"), doc.edges_vertices.cast<double>());
  if (!doc.edges_assignment.empty()) {
    w.key("edges_assignment").begin_array(Layout::kInline);
    for (const char a : doc.edges_assignment) w.string(std::string(1, a));
    w.end_array();
  }
  if (doc.edges_foldAngle.size()) {
    w.key("edges_foldAngle").begin_array(Layout::kInline);
    for (Eigen::Index e = 0; e < doc.edges_foldAngle.size(); ++e) w.number(doc.edges_foldAngle(e));
    w.end_array();
  }
  if (!doc.faces_vertices.empty()) {
    w.key("faces_vertices").begin_array();
    for (const std::vector<int>& face : doc.faces_vertices) {
      w.begin_array(Layout::kInline);
      for (const int v : face) w.integer(v);
      w.end_array();
    }
    w.end_array();
  }
  for (const auto& [key, json] : doc.extra) w.key(key).raw(json);
  if (!doc.frames.empty()) {
    w.key("file_frames").begin_array();
    for (const FoldFrame& fr : doc.frames) {
      w.begin_object();
      if (!fr.title.empty()) w.key("frame_title").string(fr.title);
      if (!fr.frame_classes.empty()) write_strings(w.key("frame_classes"), fr.frame_classes);
      if (fr.parent >= 0) w.key("frame_parent").integer(fr.parent);
      if (fr.inherit) w.key("frame_inherit").boolean(true);
      if (fr.vertices_coords.rows()) write_rows(w.key("vertices_coords"), fr.vertices_coords);
      for (const auto& [key, json] : fr.extra) w.key(key).raw(json);
      w.end_object();
    }
    w.end_array();
  }
  w.end_object();
  return w.text();
}

void write_fold(const std::filesystem::path& path, const FoldDocument& doc) {
  write_file_atomic(path, fold_text(doc));
}

}  // namespace cf::io
