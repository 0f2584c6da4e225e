#include "pattern/svg_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numbers>
#include <optional>
#include <pugixml.hpp>
#include <sstream>

#include "pattern/curve_flattening.h"
#include "pattern/svg_classification.h"
#include "pattern/svg_color.h"
#include "pattern/svg_illustrator_size.h"
#include "pattern/svg_number.h"
#include "pattern/svg_path.h"
#include "pattern/svg_style.h"
#include "pattern/svg_transform.h"
#include "util/error.h"
#include "util/number_format.h"
#include "util/resource_limit.h"
#include "util/text.h"

namespace cf::pattern {
namespace {

using Eigen::Affine2d;
using Eigen::Vector2d;

constexpr double kMmPerPx = 25.4 / 96.0;
// Past this a coordinate is a mistake (a unit slip, a runaway transform), not paper.
constexpr double kAbsurdMm = 1e7;
// Points one reading may flatten its curves into: some hundred times what a
// curved pattern needs, far less than a few curves at an absurd precision
// make (10^7 points took 20 s to read in the fuzz build, and longer to mesh).
constexpr ResourceLimit kMaxCurvePoints{"CF_MAX_CURVE_POINTS", 1e6};
// Deeper element nesting than this is refused before the (recursive) walk: no
// drawing program nests groups anywhere near it, and 10^5 levels would
// overflow the stack.
constexpr int kMaxDepth = 1000;

// Offset of the first byte that is not part of well-formed UTF-8, or npos.
// Runs of ASCII are skipped eight bytes at a time (a file is mostly ASCII, and
// the fuzz build pays for every comparison).
size_t first_invalid_utf8(const std::string& t) {
  for (size_t i = 0; i < t.size();) {
    std::uint64_t word;
    if (i + sizeof word <= t.size()) {
      std::memcpy(&word, t.data() + i, sizeof word);
      if ((word & 0x8080808080808080ULL) == 0) {
        i += sizeof word;
        continue;
      }
    }
    const auto c = static_cast<unsigned char>(t[i]);
    const size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || (n == 2 && c < 0xC2) || i + n > t.size()) return i;
    for (size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(t[i + k]) >> 6) != 0x2) return i;
    i += n;
  }
  return std::string::npos;
}

// The deepest element nesting below `root` (iteratively, whatever the depth).
int nesting_depth(const pugi::xml_node& root) {
  int depth = 0, deepest = 0;
  for (pugi::xml_node n = root.first_child(); n && n != root;) {
    if (n.type() == pugi::node_element) deepest = std::max(deepest, depth + 1);
    if (n.first_child()) {
      n = n.first_child();
      ++depth;
      continue;
    }
    while (n != root && !n.next_sibling()) {
      n = n.parent();
      --depth;
    }
    if (n != root) n = n.next_sibling();
  }
  return deepest;
}

// Inherited properties while walking the tree.
struct Inherited {
  std::string stroke = "none";
  std::string stroke_opacity = "1";
  std::string color = "black";
  bool visible = true;
};

std::string local_name(const char* name) {
  std::string n(name);
  if (n.starts_with("svg:")) n = n.substr(4);
  return n;
}

class SvgReader {
 public:
  SvgReader(const std::string& text, const std::string& name, const PatternOptions& options)
      : m_text(text), m_name(name), m_options(options) {}

  CreasePattern read();

 private:
  const std::string& m_text;
  std::string m_name;
  PatternOptions m_options;
  StyleSheet m_sheet;
  std::map<std::string, int> m_tag_count;
  std::map<const void*, std::string> m_sources;  // node -> "<path> #7"
  std::vector<Drawn> m_drawn;
  std::vector<std::string> m_no_stroke_ids;
  std::vector<std::string> m_unsupported;
  std::map<std::string, pugi::xml_node> m_ids;  // for <use href="#id">
  std::vector<const void*> m_active_uses;       // to refuse reference cycles
  std::string m_use_prefix;                     // "use3 > " while drawing a <use>
  std::vector<std::string> m_empty_ids;         // shapes that draw nothing  // <use>, <text>, ... ids

  mutable double m_curve_points = 0;  // flattened so far, bounded by kMaxCurvePoints

  [[noreturn]] void fail(const std::string& what, const std::string& where) const {
    throw Error(m_name, what, where);
  }

  // flattened(), refused before the work when this reading's points would
  // pass kMaxCurvePoints (for the coarse flattenings that measure boxes).
  std::vector<Vector2d> flat(const Subpath& sp, double tolerance) const {
    m_curve_points += flattened_size_bound(sp, tolerance);
    check_resource(kMaxCurvePoints, m_curve_points, "points", "flattening the curves", m_name);
    return flattened(sp, tolerance);
  }

  // The element's id, or "<path> #7"; inside a <use>, prefixed with the
  // use's own name, since one element may then be drawn several times.
  std::string source_of(const pugi::xml_node& n) const {
    const char* id = n.attribute("id").value();
    std::string own;
    if (*id) {
      own = id;
    } else {
      auto it = m_sources.find(n.internal_object());
      own = it != m_sources.end() ? it->second : "<" + local_name(n.name()) + ">";
    }
    return m_use_prefix + own;
  }

  void number_elements(const pugi::xml_node& root) {
    for (pugi::xml_node n = root; n;) {
      if (n.type() == pugi::node_element) {
        std::string tag = local_name(n.name());
        m_sources[n.internal_object()] = "<" + tag + "> #" + std::to_string(++m_tag_count[tag]);
      }
      if (n.first_child()) {
        n = n.first_child();
      } else {
        while (n && !n.next_sibling() && n != root) n = n.parent();
        if (!n || n == root) break;
        n = n.next_sibling();
      }
    }
  }

  void collect_styles(const pugi::xml_node& root) {
    for (pugi::xpath_node x : root.select_nodes("//*[local-name()='style']")) {
      std::string css;
      for (pugi::xml_node c : x.node().children())
        if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) css += c.value();
      m_sheet.add(css);
    }
  }

  // Cascade: presentation attribute < <style> rules < inline style.
  Declarations declarations_of(const pugi::xml_node& n) const {
    static const char* kProps[] = {"stroke", "stroke-opacity", "opacity", "display", "visibility", "color"};
    Declarations d;
    for (const char* p : kProps)
      if (auto a = n.attribute(p)) d[p] = std::string(trim(a.value()));
    std::vector<std::string> classes;
    std::istringstream cls(n.attribute("class").value());
    for (std::string c; cls >> c;) classes.push_back(c);
    for (auto& [k, v] : m_sheet.matching(local_name(n.name()), n.attribute("id").value(), classes)) d[k] = v;
    for (auto& [k, v] : parse_declarations(n.attribute("style").value())) d[k] = v;
    return d;
  }

  double opacity_value(const std::string& v, const pugi::xml_node& n, const char* prop) const {
    std::string s(trim(v));
    bool pct = !s.empty() && s.back() == '%';
    if (pct) s.pop_back();
    double x;
    if (!svg_number(s, x)) fail(std::string("bad ") + prop + " \"" + v + "\"", source_of(n));
    if (pct) x /= 100;
    return std::clamp(x, 0.0, 1.0);
  }

  // A length in user units: a number with an optional absolute unit.
  double user_length(const pugi::xml_node& n, const char* attr, double fallback) const {
    pugi::xml_attribute a = n.attribute(attr);
    if (!a || trim(a.value()) == "auto") return fallback;  // SVG 2's rx/ry="auto"
    std::string s(trim(a.value()));
    size_t p = 0;
    double x;
    if (!read_svg_number(s, p, x)) fail(std::string("bad ") + attr + "=\"" + a.value() + "\"", source_of(n));
    const std::string unit = s.substr(p);
    const std::optional<double> px = px_per_length_unit(unit);
    if (!px)
      fail(std::string("unsupported unit \"") + unit + "\" in " + attr + "=\"" + a.value() + "\"", source_of(n));
    return x * *px;
  }

  // width/height of an <svg> in mm; nullopt when absent or a percentage.
  std::optional<double> viewport_mm(const pugi::xml_node& n, const char* attr) const {
    pugi::xml_attribute a = n.attribute(attr);
    if (!a) return std::nullopt;
    std::string s(trim(a.value()));
    if (s.empty() || s == "auto" || s.back() == '%') return std::nullopt;
    size_t p = 0;
    double x;
    if (!read_svg_number(s, p, x)) fail(std::string("bad ") + attr + "=\"" + a.value() + "\"", source_of(n));
    std::string unit = s.substr(p);
    static const std::map<std::string, double> kMm = {{"", kMmPerPx},   {"px", kMmPerPx}, {"mm", 1},
                                                      {"cm", 10},       {"in", 25.4},     {"pt", 25.4 / 72},
                                                      {"pc", 25.4 / 6}, {"m", 1000}};
    auto it = kMm.find(unit);
    if (it == kMm.end())
      fail(std::string("unknown unit \"") + unit + "\" in " + attr + "=\"" + a.value() + "\"", source_of(n));
    if (!(x > 0)) fail(std::string(attr) + "=\"" + a.value() + "\" is not positive", source_of(n));
    return x * it->second;
  }

  std::optional<Eigen::Vector4d> view_box(const pugi::xml_node& n) const {
    pugi::xml_attribute a = n.attribute("viewBox");
    if (!a) return std::nullopt;
    std::string s = a.value();
    std::vector<double> v;
    size_t p = 0;
    if (!read_svg_number_list(s, v, p)) fail("bad viewBox=\"" + s + "\"", source_of(n));
    if (v.size() != 4) fail("viewBox=\"" + s + "\" needs four numbers", source_of(n));
    if (!(v[2] > 0 && v[3] > 0)) fail("viewBox=\"" + s + "\" has no area", source_of(n));
    return Eigen::Vector4d(v[0], v[1], v[2], v[3]);
  }

  // The viewBox onto a w × h viewport as preserveAspectRatio says.
  Affine2d view_box_map(const pugi::xml_node& n, const Eigen::Vector4d& vb, double w, double h) const {
    std::istringstream par(n.attribute("preserveAspectRatio").value());
    std::string align = "xMidYMid", mode = "meet";
    par >> align;
    if (align == "defer") par >> align;
    par >> mode;
    double sx = w / vb[2], sy = h / vb[3];
    double tx = 0, ty = 0;
    if (align != "none") {
      sx = sy = mode == "slice" ? std::max(sx, sy) : std::min(sx, sy);
      const double ex = w - vb[2] * sx, ey = h - vb[3] * sy;  // leftover room
      if (align.find("xMid") != std::string::npos) tx = ex / 2;
      if (align.find("xMax") != std::string::npos) tx = ex;
      if (align.find("YMid") != std::string::npos) ty = ey / 2;
      if (align.find("YMax") != std::string::npos) ty = ey;
    }
    Affine2d m = Affine2d::Identity();
    m.matrix() << sx, 0, tx - vb[0] * sx, 0, sy, ty - vb[1] * sy, 0, 0, 1;
    return m;
  }

  // The transform property from <style> rules or an inline style (CSS beats
  // the attribute, as SVG 2 says), else the transform attribute.
  Affine2d element_transform(const pugi::xml_node& n, const Declarations& d) const {
    std::string text = n.attribute("transform").value();
    if (auto it = d.find("transform"); it != d.end()) text = it->second;
    if (trim(text).empty()) return Affine2d::Identity();
    try {
      return parse_transform(text);
    } catch (const TransformError& e) {
      fail(e.what(), source_of(n));
    }
  }

  pugi::xml_node parsed_root(pugi::xml_document& doc) const;
  Affine2d root_to_mm(const pugi::xml_node& root) const;
  std::optional<std::string> relative_size_note(const pugi::xml_node& root) const;
  void add_reader_warnings(CreasePattern& cp) const;
  struct Extent {
    double scale;     // to the requested width (1 without one)
    double diagonal;  // of the scaled drawing's box, mm
    Vector2d size;    // of the unscaled drawing's box, mm
  };
  Extent scale_and_diagonal(const std::vector<KeptElement>& kept) const;
  bool sized_in_px(const pugi::xml_node& root) const;
  void add_lines(const std::vector<KeptElement>& kept, double scale, double diagonal, CreasePattern& cp) const;

  std::vector<Subpath> shape_subpaths(const pugi::xml_node& n, const std::string& tag) const;
  void walk(const pugi::xml_node& n, const Affine2d& ctm, const Inherited& inh, double opacity);
  void add_drawn(const pugi::xml_node& n, const std::string& tag, const Affine2d& ctm, const Inherited& style,
                 double opacity);
  void draw_use(const pugi::xml_node& n, const Affine2d& ctm, const Inherited& style, double opacity);
};

// <use>: the referenced element drawn as a child of the use, shifted by x, y
// (SVG 1.1 section 5.6). A <symbol> draws its children.
void SvgReader::draw_use(const pugi::xml_node& n, const Affine2d& ctm, const Inherited& style, double opacity) {
  std::string href = n.attribute("href").value();
  if (href.empty()) href = n.attribute("xlink:href").value();
  if (!href.starts_with("#")) {
    m_unsupported.push_back(source_of(n));
    return;
  }
  auto it = m_ids.find(href.substr(1));
  if (it == m_ids.end()) fail("<use> refers to " + href + ", which is not in the file", source_of(n));
  const pugi::xml_node target = it->second;
  if (std::find(m_active_uses.begin(), m_active_uses.end(), n.internal_object()) != m_active_uses.end() ||
      m_active_uses.size() > 32)
    fail("<use> refers to itself through " + href, source_of(n));
  const Affine2d shifted = ctm * Eigen::Translation2d(user_length(n, "x", 0), user_length(n, "y", 0));
  const std::string saved = m_use_prefix;
  m_use_prefix = source_of(n) + " > ";
  m_active_uses.push_back(n.internal_object());
  if (local_name(target.name()) == "symbol") {
    for (pugi::xml_node c : target.children())
      if (c.type() == pugi::node_element) walk(c, shifted, style, opacity);
  } else {
    walk(target, shifted, style, opacity);
  }
  m_active_uses.pop_back();
  m_use_prefix = saved;
}

std::vector<Subpath> SvgReader::shape_subpaths(const pugi::xml_node& n, const std::string& tag) const {
  auto len = [&](const char* a, double fallback = 0) { return user_length(n, a, fallback); };
  auto line = [](const Vector2d& to) {
    PathSegment s;
    s.kind = PathSegment::Kind::Line;
    s.end = to;
    return s;
  };
  auto ellipse = [](const Vector2d& c, double rx, double ry) {
    PathSegment s;
    s.kind = PathSegment::Kind::Arc;
    s.centre = c;
    s.a = Vector2d(rx, 0);
    s.b = Vector2d(0, ry);
    s.t0 = 0;
    s.dt = 2 * std::numbers::pi;
    s.end = c + s.a;
    return Subpath{s.end, {s}, true};
  };
  if (tag == "path") {
    try {
      return parse_path_data(n.attribute("d").value());
    } catch (const PathDataError& e) {
      fail(std::string("bad path data: ") + e.what(), source_of(n));
    }
  }
  if (tag == "line") {
    Subpath p{Vector2d(len("x1"), len("y1")), {line(Vector2d(len("x2"), len("y2")))}, false};
    return {p};
  }
  if (tag == "polyline" || tag == "polygon") {
    std::string s = n.attribute("points").value();
    std::vector<double> v;
    size_t p = 0;
    if (!read_svg_number_list(s, v, p))
      fail("bad points: expected a number at \"" + s.substr(p, 12) + "\" (offset " + std::to_string(p) + ")",
           source_of(n));
    if (v.size() % 2) fail("odd number of coordinates in points", source_of(n));
    if (v.size() < 4) return {};
    Subpath sp{Vector2d(v[0], v[1]), {}, tag == "polygon"};
    for (size_t i = 2; i < v.size(); i += 2) sp.segments.push_back(line(Vector2d(v[i], v[i + 1])));
    return {sp};
  }
  if (tag == "rect") {
    const double x = len("x"), y = len("y"), w = len("width"), h = len("height");
    if (!(w > 0 && h > 0)) return {};  // not rendered, as SVG says
    auto given = [&](const char* attr) {
      pugi::xml_attribute a = n.attribute(attr);
      return a && trim(a.value()) != "auto";
    };
    const bool has_rx = given("rx"), has_ry = given("ry");
    double rx = len("rx"), ry = len("ry");
    if (!has_rx) rx = ry;
    if (!has_ry) ry = rx;
    rx = std::clamp(rx, 0.0, w / 2);
    ry = std::clamp(ry, 0.0, h / 2);
    if (rx <= 0 || ry <= 0) {
      Subpath sp{Vector2d(x, y),
                 {line(Vector2d(x + w, y)), line(Vector2d(x + w, y + h)), line(Vector2d(x, y + h))},
                 true};
      return {sp};
    }
    Subpath sp{Vector2d(x + rx, y), {}, true};
    auto arc_to = [&](const Vector2d& from, const Vector2d& to) {
      PathSegment s;
      if (arc_segment(from, rx, ry, 0, false, true, to, s)) sp.segments.push_back(s);
    };
    auto add_line = [&](const Vector2d& to) {
      Vector2d from = sp.segments.empty() ? sp.start : sp.segments.back().end;
      if (from != to) sp.segments.push_back(line(to));
    };
    add_line(Vector2d(x + w - rx, y));
    arc_to(Vector2d(x + w - rx, y), Vector2d(x + w, y + ry));
    add_line(Vector2d(x + w, y + h - ry));
    arc_to(Vector2d(x + w, y + h - ry), Vector2d(x + w - rx, y + h));
    add_line(Vector2d(x + rx, y + h));
    arc_to(Vector2d(x + rx, y + h), Vector2d(x, y + h - ry));
    add_line(Vector2d(x, y + ry));
    arc_to(Vector2d(x, y + ry), Vector2d(x + rx, y));
    return {sp};
  }
  if (tag == "circle") {
    const double r = len("r");
    if (!(r > 0)) return {};
    return {ellipse(Vector2d(len("cx"), len("cy")), r, r)};
  }
  if (tag == "ellipse") {
    const double rx = len("rx"), ry = len("ry");
    if (!(rx > 0 && ry > 0)) return {};
    return {ellipse(Vector2d(len("cx"), len("cy")), rx, ry)};
  }
  return {};
}

void SvgReader::add_drawn(const pugi::xml_node& n, const std::string& tag, const Affine2d& ctm,
                          const Inherited& style, double opacity) {
  std::vector<Subpath> subpaths = shape_subpaths(n, tag);
  if (subpaths.empty()) {
    m_empty_ids.push_back(source_of(n));
    return;
  }
  Drawn d;
  d.source = source_of(n);
  d.paint_text = style.stroke;
  d.paint = parse_paint(style.stroke);
  d.assignment = trim(n.attribute("data-assignment").value());
  if (pugi::xml_attribute a = n.attribute("data-foldAngle")) {
    double x;
    if (!svg_number(trim(a.value()), x) || !(std::abs(x) <= 180))
      fail(std::string("bad data-foldAngle=\"") + a.value() + "\" (expected degrees in [-180, 180])", d.source);
    d.fold_angle = x;
  }
  if (d.paint && d.paint->kind == Paint::Kind::None && d.assignment.empty()) {
    m_no_stroke_ids.push_back(d.source);
    return;
  }
  if (d.paint && d.paint->kind == Paint::Kind::CurrentColor) {
    d.paint = parse_paint(style.color);
    d.paint_text = style.color;
    if (d.paint && d.paint->kind != Paint::Kind::Color) d.paint.reset();
  }
  d.opacity = opacity * opacity_value(style.stroke_opacity, n, "stroke-opacity") * (d.paint ? d.paint->alpha : 1);
  for (Subpath& sp : subpaths) {
    Subpath t = transformed(sp, ctm);
    auto check = [&](const Vector2d& p) {
      if (!(p.allFinite() && p.cwiseAbs().maxCoeff() <= kAbsurdMm)) {
        const double bad = !p.allFinite() ? p.x() + p.y() : p.cwiseAbs().maxCoeff();
        fail("coordinate " + format_number(bad) + " mm is out of range (|x| > 1e7 mm)", d.source);
      }
    };
    check(t.start);
    for (const auto& s : t.segments) {
      check(s.end);
      if (s.kind == PathSegment::Kind::Cubic) check(s.c1), check(s.c2);
      if (s.kind == PathSegment::Kind::Arc) check(s.centre), check(s.centre + s.a), check(s.centre + s.b);
    }
    d.subpaths.push_back(std::move(t));
  }
  m_drawn.push_back(std::move(d));
}

void SvgReader::walk(const pugi::xml_node& n, const Affine2d& parent_ctm, const Inherited& parent,
                     double parent_opacity) {
  const std::string tag = local_name(n.name());
  static const char* kSkipped[] = {"defs",    "clipPath",       "mask",           "symbol",   "marker",
                                   "pattern", "style",          "script",         "metadata", "title",
                                   "desc",    "linearGradient", "radialGradient", "filter",   "foreignObject"};
  for (const char* s : kSkipped)
    if (tag == s) return;
  if (std::string(n.name()).find(':') != std::string::npos && !std::string(n.name()).starts_with("svg:"))
    return;  // sodipodi:namedview and other editors' data

  Declarations d = declarations_of(n);
  if (d["display"] == "none") return;
  Inherited style = parent;
  auto inherit = [&](const char* prop, std::string& slot) {
    auto it = d.find(prop);
    if (it != d.end() && it->second != "inherit" && !it->second.empty()) slot = it->second;
  };
  inherit("stroke", style.stroke);
  inherit("stroke-opacity", style.stroke_opacity);
  inherit("color", style.color);
  if (auto it = d.find("visibility"); it != d.end() && it->second != "inherit")
    style.visible = !(it->second == "hidden" || it->second == "collapse");
  double opacity = parent_opacity;
  if (auto it = d.find("opacity"); it != d.end() && it->second != "inherit")
    opacity *= opacity_value(it->second, n, "opacity");

  Affine2d ctm = parent_ctm * element_transform(n, d);
  if (tag == "svg" && n.parent() != n.root()) {
    // A nested viewport: x, y, then its viewBox onto width × height.
    ctm = ctm * Eigen::Translation2d(user_length(n, "x", 0), user_length(n, "y", 0));
    if (auto vb = view_box(n)) {
      const double w = user_length(n, "width", (*vb)[2]), h = user_length(n, "height", (*vb)[3]);
      if (w <= 0 || h <= 0) return;
      ctm = ctm * view_box_map(n, *vb, w, h);
    }
  }

  if (tag == "svg" || tag == "g" || tag == "a" || tag == "switch") {
    for (pugi::xml_node c : n.children())
      if (c.type() == pugi::node_element) walk(c, ctm, style, opacity);
    return;
  }
  static const char* kShapes[] = {"line", "polyline", "polygon", "rect", "circle", "ellipse", "path"};
  for (const char* s : kShapes) {
    if (tag == s) {
      if (style.visible) add_drawn(n, tag, ctm, style, opacity);
      return;
    }
  }
  if (tag == "use") {
    draw_use(n, ctm, style, opacity);
    return;
  }
  if (tag == "text" || tag == "image") m_unsupported.push_back(source_of(n));
}

// Reading: parse, index ids and styles, walk the tree into m_drawn; then
// classify by colour, choose what becomes lines, scale and flatten them.
CreasePattern SvgReader::read() {
  pugi::xml_document doc;
  const pugi::xml_node root = parsed_root(doc);
  number_elements(root);
  for (pugi::xpath_node x : root.select_nodes("//*[@id]"))
    m_ids.emplace(x.node().attribute("id").value(), x.node());
  collect_styles(root);
  walk(root, root_to_mm(root), Inherited{}, 1.0);

  CreasePattern cp;
  cp.file = m_name;
  add_reader_warnings(cp);
  if (m_options.width_mm <= 0)
    if (auto note = relative_size_note(root)) cp.warnings.push_back(*note);
  const Classification classification = classified(m_drawn, m_options, m_name, cp);
  const Flattener budgeted = [this](const Subpath& sp, double tolerance) { return flat(sp, tolerance); };
  const std::vector<KeptElement> kept = kept_elements(classification, m_options, m_name, budgeted, cp);
  const Extent extent = scale_and_diagonal(kept);
  if (m_options.width_mm <= 0 && sized_in_px(root) && written_by_illustrator(m_text) && extent.size.x() > 0)
    cp.warnings.push_back(illustrator_px_warning(extent.size.x(), extent.size.y()));
  add_lines(kept, extent.scale, extent.diagonal, cp);
  return cp;
}

// The <svg> element of the text; throws for empty or malformed XML and
// for any other root.
pugi::xml_node SvgReader::parsed_root(pugi::xml_document& doc) const {
  if (is_blank(m_text)) throw Error(m_name, "empty file");
  // UTF-16 and UTF-32 files (with a byte-order mark) are converted by pugixml;
  // anything else must be UTF-8, the encoding SVG files declare.
  const bool wide = m_text.size() >= 2 &&
                    (static_cast<unsigned char>(m_text[0]) >= 0xFE || m_text[0] == '\0' || m_text[1] == '\0');
  if (const size_t bad = wide ? std::string::npos : first_invalid_utf8(m_text); bad != std::string::npos)
    fail("not valid UTF-8", "line " + std::to_string(line_at(m_text, bad)));
  pugi::xml_parse_result r =
      doc.load_buffer(m_text.data(), m_text.size(), pugi::parse_default | pugi::parse_declaration);
  if (!r) {
    const auto offset = static_cast<size_t>(std::max<std::ptrdiff_t>(0, r.offset));
    fail(std::string("malformed XML: ") + r.description(), "line " + std::to_string(line_at(m_text, offset)));
  }
  pugi::xml_node root = doc.document_element();
  if (!root) throw Error(m_name, "no XML element");
  if (local_name(root.name()) != "svg") fail(std::string("root element is <") + root.name() + ">, not <svg>", "");
  if (nesting_depth(root) > kMaxDepth)
    fail("elements nested deeper than " + std::to_string(kMaxDepth) + " levels", "<svg>");

  return root;
}

// The root viewport onto mm with y up; user units are px when there is no viewBox.
Affine2d SvgReader::root_to_mm(const pugi::xml_node& root) const {
  std::optional<double> w = viewport_mm(root, "width"), h = viewport_mm(root, "height");
  std::optional<Eigen::Vector4d> vb = view_box(root);
  Affine2d to_mm = Affine2d::Identity();
  if (vb) {
    const double aspect = (*vb)[3] / (*vb)[2];
    if (!w && !h) w = (*vb)[2] * kMmPerPx, h = (*vb)[3] * kMmPerPx;
    if (!w) w = *h / aspect;
    if (!h) h = *w * aspect;
    to_mm = view_box_map(root, *vb, *w, *h);
  } else {
    to_mm = Eigen::Scaling(kMmPerPx, kMmPerPx);
  }
  // y up: SVG's y runs down the page; flip about the page's bottom edge.
  Affine2d flip = Affine2d::Identity();
  flip.matrix() << 1, 0, 0, 0, -1, h.value_or(0), 0, 0, 1;
  return flip * to_mm;
}

// A root sized only in percent or "auto" has no physical size: its user
// units are read as px, as when no size is given; unlike an absent size, a
// designer who wrote one may expect it to count, so the summary says so.
std::optional<std::string> SvgReader::relative_size_note(const pugi::xml_node& root) const {
  if (viewport_mm(root, "width") || viewport_mm(root, "height")) return std::nullopt;
  for (const char* attr : {"width", "height"}) {
    const std::string value(trim(root.attribute(attr).value()));
    if (!value.empty())
      return std::string(attr) + "=\"" + value +
             "\" gives no physical size: user units read as px (96 to the inch); --width-mm gives the sheet its "
             "size";
  }
  return std::nullopt;
}

// What the walk skipped: unsupported CSS, elements not read or drawing nothing.
void SvgReader::add_reader_warnings(CreasePattern& cp) const {
  for (const auto& s : m_sheet.skipped)
    cp.warnings.push_back("CSS selector \"" + s + "\" not supported; rule ignored");
  if (!m_unsupported.empty())
    cp.warnings.push_back("elements not read (text, image, external use): " + short_list(m_unsupported));
  if (!m_empty_ids.empty())
    cp.warnings.push_back("elements that draw nothing (a bare moveto, zero size) ignored: " +
                          short_list(m_empty_ids));
  if (!m_no_stroke_ids.empty())
    cp.warnings.push_back("elements with no stroke ignored: " + short_list(m_no_stroke_ids));
}

// Whether the root's width and height are in px or not given (a percentage
// is neither): its user units are then read at 96 px per inch.
bool SvgReader::sized_in_px(const pugi::xml_node& root) const {
  for (const char* attr : {"width", "height"}) {
    const std::string s(trim(root.attribute(attr).value()));
    size_t p = 0;
    double x;
    if (s.empty() || s == "auto") continue;
    if (!read_svg_number(s, p, x)) return false;
    if (const std::string unit = s.substr(p); !unit.empty() && unit != "px") return false;
  }
  return true;
}

// The factor to the requested width (1 without one), the scaled drawing's
// diagonal and the unscaled one's size, measured on the boundary's box if
// there is one, else everything's.
SvgReader::Extent SvgReader::scale_and_diagonal(const std::vector<KeptElement>& kept) const {
  bool has_b = std::any_of(kept.begin(), kept.end(), [](const auto& k) { return k.second == LineKind::Boundary; });
  Eigen::AlignedBox2d box;
  for (const auto& [c, kind] : kept) {
    if (has_b && kind != LineKind::Boundary) continue;
    for (const auto& sp : c.drawn->subpaths) {
      // A coarse flattening is enough for a box (curves bulge less than 1%),
      // its tolerance from a box that holds the whole curve: control points
      // and arcs' ellipses too, so a loop back to its start (whose end points
      // span nothing) is not flattened at 1e-9.
      Eigen::AlignedBox2d cb;
      cb.extend(sp.start);
      for (const auto& s : sp.segments) {
        cb.extend(s.end);
        if (s.kind == PathSegment::Kind::Cubic) {
          cb.extend(s.c1);
          cb.extend(s.c2);
        } else if (s.kind == PathSegment::Kind::Arc) {
          const Vector2d r = s.a.cwiseAbs() + s.b.cwiseAbs();
          cb.extend(s.centre - r);
          cb.extend(s.centre + r);
        }
      }
      for (const auto& p : flat(sp, std::max(1e-3 * cb.diagonal().norm(), 1e-9))) box.extend(p);
    }
  }
  double scale = 1;
  if (m_options.width_mm > 0) {
    const double bw = box.sizes().x();
    if (!(bw > 0)) fail("cannot scale to a width: the drawing has no width", "");
    scale = m_options.width_mm / bw;
  }
  const double diagonal = box.isEmpty() ? 0 : scale * box.diagonal().norm();
  return {scale, diagonal, box.isEmpty() ? Vector2d::Zero() : Vector2d(box.sizes())};
}

// Flattens the kept elements into cp.lines at the curve tolerance.
void SvgReader::add_lines(const std::vector<KeptElement>& kept, double scale, double diagonal,
                          CreasePattern& cp) const {
  const double tol =
      m_options.curve_tolerance_mm > 0 ? m_options.curve_tolerance_mm : default_curve_tolerance(diagonal);
  // All the points first, so that a file over the bound is refused before
  // any is made (the scaled drawing at tol as the unscaled one at tol / scale).
  for (const auto& [c, kind] : kept)
    for (const Subpath& sp0 : c.drawn->subpaths) m_curve_points += flattened_size_bound(sp0, tol / scale);
  check_resource(kMaxCurvePoints, m_curve_points, "points", "flattening the curves", m_name);
  std::vector<std::string> degenerate;
  for (const auto& [c, kind] : kept) {
    for (const Subpath& sp0 : c.drawn->subpaths) {
      Subpath sp = scale == 1 ? sp0 : transformed(sp0, Affine2d(Eigen::Scaling(scale, scale)));
      std::vector<char> made_raw;
      std::vector<Vector2d> pts = flattened(sp, tol, made_raw);
      // Repeated points (zero-length segments such as "l0,0") carry nothing;
      // of a run of them one stays, drawn if any of them was.
      const double eps = 1e-12 * std::max(1.0, diagonal);
      std::vector<Vector2d> clean;
      std::vector<char> made;
      for (size_t i = 0; i < pts.size(); ++i) {
        if (clean.empty() || (pts[i] - clean.back()).norm() > eps)
          clean.push_back(pts[i]), made.push_back(made_raw[i]);
        else
          made.back() = made.back() && made_raw[i];
      }
      bool closed = sp.closed;
      if (closed && clean.size() > 1 && (clean.front() - clean.back()).norm() <= eps) {
        made.front() = made.front() && made.back();
        clean.pop_back(), made.pop_back();
      }
      if (clean.size() < 2) {
        degenerate.push_back(c.drawn->source);
        continue;
      }
      if (clean.size() == 2) closed = false;  // "M a L b Z" is the segment a b
      Line l;
      l.points = std::move(clean);
      if (std::find(made.begin(), made.end(), 1) != made.end()) l.made = std::move(made);
      l.closed = closed;
      l.kind = kind;
      l.source = c.drawn->source;
      if (is_driven(kind)) {
        const double sign = kind == LineKind::Valley ? 1 : -1;
        l.fold_angle_deg =
            c.drawn->fold_angle ? sign * std::abs(*c.drawn->fold_angle) : sign * 180.0 * c.drawn->opacity;
      }
      cp.lines.push_back(std::move(l));
    }
  }
  if (!degenerate.empty()) cp.warnings.push_back("zero-length lines ignored: " + short_list(degenerate));
  std::vector<std::string> flat;
  for (const auto& l : cp.lines)
    if (is_driven(l.kind) && l.fold_angle_deg == 0 && (flat.empty() || flat.back() != l.source))
      flat.push_back(l.source);
  if (!flat.empty())
    cp.warnings.push_back("creases with a 0° target (opacity 0) will not fold: " + short_list(flat));
}

}  // namespace

double default_curve_tolerance(double bbox_diagonal_mm) {
  return std::clamp(2.5e-4 * bbox_diagonal_mm, 0.005, 0.25);
}

CreasePattern read_svg(const std::string& text, const std::string& name, const PatternOptions& options) {
  return SvgReader(text, name, options).read();
}

}  // namespace cf::pattern
