#include "io/obj_file.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::io {
namespace {

struct LineReader {
  std::string file;
  int line = 0;
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(file, what, "line " + std::to_string(line));
  }
};

double parse_double(const LineReader& r, std::string_view tok) {
  double x = 0;
  const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), x);
  if (res.ec != std::errc() || res.ptr != tok.data() + tok.size())
    r.fail("malformed number \"" + std::string(tok) + "\"");
  if (!std::isfinite(x)) r.fail("number is not finite");
  return x;
}

// Resolves a 1-based (or negative, relative) OBJ index against `count`.
int resolve(const LineReader& r, std::string_view tok, Eigen::Index count, const char* what) {
  long v = 0;
  const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (res.ec != std::errc() || res.ptr != tok.data() + tok.size() || v == 0)
    r.fail(std::string("malformed ") + what + " index \"" + std::string(tok) + "\"");
  const long idx = v > 0 ? v - 1 : static_cast<long>(count) + v;
  if (idx < 0 || idx >= static_cast<long>(count))
    r.fail(std::string(what) + " index " + std::to_string(v) + " out of range (" + std::to_string(count) + ")");
  return static_cast<int>(idx);
}

// The blank-separated tokens of `s` into `out` (cleared first; reused from
// line to line so that reading allocates once, not per line).
void split(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
}

}  // namespace

ObjMesh read_obj(const std::filesystem::path& path) { return parse_obj(read_file(path), path.string()); }

ObjMesh parse_obj(const std::string& text, const std::string& name) {
  LineReader r{name, 0};
  std::vector<Eigen::Vector3d> v, n;
  std::vector<Eigen::Vector2d> t;
  std::vector<Eigen::Vector3i> f, ft, fn;
  bool any_ft = true, any_fn = true;
  std::vector<std::string_view> tok;
  std::vector<int> cv, ct, cn;  // one face's corners, reused from face to face
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++r.line;
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    split(line, tok);
    if (tok.empty()) continue;
    if (tok[0] == "v") {
      if (tok.size() < 4) r.fail("vertex needs 3 coordinates");
      v.emplace_back(parse_double(r, tok[1]), parse_double(r, tok[2]), parse_double(r, tok[3]));
    } else if (tok[0] == "vt") {
      if (tok.size() < 3) r.fail("texture coordinate needs 2 numbers");
      t.emplace_back(parse_double(r, tok[1]), parse_double(r, tok[2]));
    } else if (tok[0] == "vn") {
      if (tok.size() < 4) r.fail("normal needs 3 numbers");
      n.emplace_back(parse_double(r, tok[1]), parse_double(r, tok[2]), parse_double(r, tok[3]));
    } else if (tok[0] == "f") {
      if (tok.size() < 4) r.fail("face needs at least 3 vertices");
      cv.clear();
      ct.clear();
      cn.clear();
      for (size_t k = 1; k < tok.size(); ++k) {
        std::string_view c = tok[k];
        const auto s1 = c.find('/');
        cv.push_back(resolve(r, c.substr(0, s1), static_cast<Eigen::Index>(v.size()), "vertex"));
        if (s1 == std::string_view::npos) {
          any_ft = any_fn = false;
          continue;
        }
        std::string_view rest = c.substr(s1 + 1);
        const auto s2 = rest.find('/');
        const std::string_view ts = rest.substr(0, s2);
        if (ts.empty())
          any_ft = false;
        else
          ct.push_back(resolve(r, ts, static_cast<Eigen::Index>(t.size()), "texture"));
        if (s2 == std::string_view::npos)
          any_fn = false;
        else
          cn.push_back(resolve(r, rest.substr(s2 + 1), static_cast<Eigen::Index>(n.size()), "normal"));
      }
      for (size_t k = 1; k + 1 < cv.size(); ++k) {
        f.emplace_back(cv[0], cv[k], cv[k + 1]);
        if (ct.size() == cv.size()) ft.emplace_back(ct[0], ct[k], ct[k + 1]);
        if (cn.size() == cv.size()) fn.emplace_back(cn[0], cn[k], cn[k + 1]);
      }
      if (ct.size() != cv.size()) any_ft = false;
      if (cn.size() != cv.size()) any_fn = false;
    }
    // Other statements (o, g, s, usemtl, mtllib, l) carry nothing we use.
  }
  if (f.empty()) throw Error(name, "no faces in OBJ file");
  ObjMesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = v[i];
  m.UV.resize(static_cast<Eigen::Index>(t.size()), 2);
  for (size_t i = 0; i < t.size(); ++i) m.UV.row(static_cast<Eigen::Index>(i)) = t[i];
  m.N.resize(static_cast<Eigen::Index>(n.size()), 3);
  for (size_t i = 0; i < n.size(); ++i) m.N.row(static_cast<Eigen::Index>(i)) = n[i];
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) m.F.row(static_cast<Eigen::Index>(i)) = f[i];
  if (any_ft && ft.size() == f.size()) {
    m.FT.resize(static_cast<Eigen::Index>(f.size()), 3);
    for (size_t i = 0; i < f.size(); ++i) m.FT.row(static_cast<Eigen::Index>(i)) = ft[i];
  }
  if (any_fn && fn.size() == f.size()) {
    m.FN.resize(static_cast<Eigen::Index>(f.size()), 3);
    for (size_t i = 0; i < f.size(); ++i) m.FN.row(static_cast<Eigen::Index>(i)) = fn[i];
  }
  return m;
}

std::string obj_text(const ObjMesh& m) {
  std::string o;
  o.reserve(static_cast<size_t>(m.V.rows()) * 100);
  for (const auto& c : m.comments) o += "# " + c + "\n";
  auto rows = [&o](const char* tag, const auto& M) {
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      o += tag;
      for (Eigen::Index k = 0; k < M.cols(); ++k) {
        o += ' ';
        append_number(o, M(i, k));
      }
      o += '\n';
    }
  };
  rows("v", m.V);
  rows("vt", m.UV);
  rows("vn", m.N);
  const bool has_t = m.FT.rows() == m.F.rows() && m.F.rows() > 0;
  const bool has_n = m.FN.rows() == m.F.rows() && m.F.rows() > 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    o += 'f';
    for (int k = 0; k < 3; ++k) {
      o += ' ';
      o += std::to_string(m.F(f, k) + 1);
      if (has_t || has_n) {
        o += '/';
        if (has_t) o += std::to_string(m.FT(f, k) + 1);
        if (has_n) {
          o += '/';
          o += std::to_string(m.FN(f, k) + 1);
        }
      }
    }
    o += '\n';
  }
  return o;
}

void write_obj(const std::filesystem::path& path, const ObjMesh& mesh) { write_file_atomic(path, obj_text(mesh)); }

}  // namespace cf::io
