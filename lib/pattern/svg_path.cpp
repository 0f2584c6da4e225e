#include "pattern/svg_path.h"

#include "pattern/svg_number.h"

#include <cctype>
#include <cmath>
#include <numbers>

namespace cf::pattern {
namespace {

using Eigen::Vector2d;

class Scanner {
 public:
  explicit Scanner(std::string_view s) : m_s(s) {}

  bool at_end() {
    skip_space();
    return m_pos >= m_s.size();
  }
  char peek() const { return m_pos < m_s.size() ? m_s[m_pos] : '\0'; }
  void advance() { ++m_pos; }
  size_t pos() const { return m_pos; }

  void skip_space() {
    while (m_pos < m_s.size() && is_space(m_s[m_pos])) ++m_pos;
  }
  // Whitespace with at most one comma: the separator SVG allows between numbers.
  void skip_separator() {
    skip_space();
    if (peek() == ',') {
      ++m_pos;
      skip_space();
    }
  }
  bool next_is_number() {
    skip_space();
    char c = peek();
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
  }

  double number() {
    skip_space();
    double x = 0;
    size_t p = m_pos;
    if (!read_svg_number(m_s, p, x)) {
      // Tell a missing number from one that overflows double.
      size_t q = m_pos;
      if (q < m_s.size() && (m_s[q] == '-' || m_s[q] == '+')) ++q;
      if (q < m_s.size() && (std::isdigit(static_cast<unsigned char>(m_s[q])) || m_s[q] == '.'))
        fail("number out of range");
      fail("expected a number");
    }
    m_pos = p;
    skip_separator();
    return x;
  }

  // Arc flags are single characters and need no separator ("a1 1 0 01 5 5").
  bool flag() {
    skip_space();
    char c = peek();
    if (c != '0' && c != '1') fail("expected an arc flag (0 or 1)");
    ++m_pos;
    skip_separator();
    return c == '1';
  }

  Vector2d pair() {
    double x = number();
    double y = number();
    return {x, y};
  }

  [[noreturn]] void fail(const std::string& what) const {
    size_t end = std::min(m_s.size(), m_pos + 12);
    std::string token(m_s.substr(m_pos, end - m_pos));
    if (m_pos >= m_s.size())
      token = "end of data";
    else
      token = "\"" + token + (end < m_s.size() ? "…" : "") + "\"";
    throw PathDataError(what + " at " + token + " (offset " + std::to_string(m_pos) + ")");
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

 private:
  std::string_view m_s;
  size_t m_pos = 0;
};

double vector_angle(const Vector2d& u, const Vector2d& v) {
  return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
}

}  // namespace

bool arc_segment(const Vector2d& from, double rx, double ry, double rotation_deg, bool large_arc, bool sweep,
                 const Vector2d& to, PathSegment& out) {
  if (from == to) return false;  // F.6.2: the arc is omitted
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx == 0 || ry == 0) {  // F.6.2: a straight line
    out = PathSegment{};
    out.kind = PathSegment::Kind::Line;
    out.end = to;
    return true;
  }
  const double phi = rotation_deg * std::numbers::pi / 180.0;
  const double c = std::cos(phi), s = std::sin(phi);
  const Vector2d h = (from - to) / 2;
  const Vector2d p(c * h.x() + s * h.y(), -s * h.x() + c * h.y());  // F.6.5.1
  // F.6.6.2: radii too small to reach are scaled up until they just do.
  const double lambda = p.x() * p.x() / (rx * rx) + p.y() * p.y() / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double rx2 = rx * rx, ry2 = ry * ry;
  const double num = rx2 * ry2 - rx2 * p.y() * p.y() - ry2 * p.x() * p.x();
  const double den = rx2 * p.y() * p.y() + ry2 * p.x() * p.x();
  double coef = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
  if (large_arc == sweep) coef = -coef;
  const Vector2d cp(coef * rx * p.y() / ry, -coef * ry * p.x() / rx);  // F.6.5.2
  const Vector2d mid = (from + to) / 2;
  const Vector2d centre(c * cp.x() - s * cp.y() + mid.x(), s * cp.x() + c * cp.y() + mid.y());
  const Vector2d u((p.x() - cp.x()) / rx, (p.y() - cp.y()) / ry);
  const Vector2d v((-p.x() - cp.x()) / rx, (-p.y() - cp.y()) / ry);
  const double t0 = vector_angle(Vector2d(1, 0), u);
  double dt = vector_angle(u, v);
  const double two_pi = 2 * std::numbers::pi;
  if (!sweep && dt > 0) dt -= two_pi;
  if (sweep && dt < 0) dt += two_pi;
  out = PathSegment{};
  out.kind = PathSegment::Kind::Arc;
  out.end = to;
  out.centre = centre;
  out.a = Vector2d(c * rx, s * rx);
  out.b = Vector2d(-s * ry, c * ry);
  out.t0 = t0;
  out.dt = dt;
  return true;
}

Vector2d segment_point(const Vector2d& start, const PathSegment& s, double u) {
  switch (s.kind) {
    case PathSegment::Kind::Line:
      return start + u * (s.end - start);
    case PathSegment::Kind::Cubic: {
      const double w = 1 - u;
      return w * w * w * start + 3 * w * w * u * s.c1 + 3 * w * u * u * s.c2 + u * u * u * s.end;
    }
    case PathSegment::Kind::Arc: {
      if (u == 1) return s.end;
      const double t = s.t0 + u * s.dt;
      return s.centre + s.a * std::cos(t) + s.b * std::sin(t);
    }
  }
  return s.end;
}

Subpath transformed(const Subpath& p, const Eigen::Affine2d& m) {
  // Only the points each kind uses, as linear part plus translation (the
  // same sums as Eigen's homogeneous product, without its 3 x 3 work).
  const Eigen::Matrix2d l = m.linear();
  const Vector2d t = m.translation();
  const auto point = [&](const Vector2d& q) {
    return Vector2d(l(0, 0) * q.x() + l(0, 1) * q.y() + t.x(), l(1, 0) * q.x() + l(1, 1) * q.y() + t.y());
  };
  const auto vector = [&](const Vector2d& v) {
    return Vector2d(l(0, 0) * v.x() + l(0, 1) * v.y(), l(1, 0) * v.x() + l(1, 1) * v.y());
  };
  Subpath out = p;
  out.start = point(p.start);
  for (auto& s : out.segments) {
    s.end = point(s.end);
    if (s.kind == PathSegment::Kind::Cubic) {
      s.c1 = point(s.c1);
      s.c2 = point(s.c2);
    } else if (s.kind == PathSegment::Kind::Arc) {
      s.centre = point(s.centre);
      s.a = vector(s.a);
      s.b = vector(s.b);
    }
  }
  return out;
}

std::vector<Subpath> parse_path_data(std::string_view d) {
  Scanner sc(d);
  std::vector<Subpath> out;
  Vector2d cur(0, 0), subpath_start(0, 0);
  Vector2d last_c2(0, 0), last_q(0, 0);  // for S and T reflections
  char prev = 0;                         // previous command, upper case
  char cmd = 0;
  bool open = false;  // out.back() accepts segments

  auto begin_subpath = [&](const Vector2d& at) {
    out.push_back(Subpath{at, {}, false});
    subpath_start = at;
    open = true;
  };
  auto ensure_open = [&] {
    if (!open) begin_subpath(cur);
  };
  auto add = [&](const PathSegment& s) {
    ensure_open();
    out.back().segments.push_back(s);
    cur = s.end;
  };
  auto line_to = [&](const Vector2d& p) {
    PathSegment s;
    s.kind = PathSegment::Kind::Line;
    s.end = p;
    add(s);
  };
  auto cubic_to = [&](const Vector2d& c1, const Vector2d& c2, const Vector2d& p) {
    PathSegment s;
    s.kind = PathSegment::Kind::Cubic;
    s.c1 = c1;
    s.c2 = c2;
    s.end = p;
    add(s);
  };

  while (!sc.at_end()) {
    char c = sc.peek();
    if (std::isalpha(static_cast<unsigned char>(c))) {
      if (std::string_view("MmLlHhVvCcSsQqTtAaZz").find(c) == std::string_view::npos)
        sc.fail("unknown path command");
      if (cmd == 0 && c != 'M' && c != 'm') sc.fail("path data must begin with a moveto");
      cmd = c;
      sc.advance();
      sc.skip_space();
    } else if (cmd == 0) {
      sc.fail("path data must begin with a moveto");
    } else if (cmd == 'Z' || cmd == 'z') {
      sc.fail("expected a command after Z");
    } else if (!sc.next_is_number()) {
      sc.fail("unexpected character");
    }
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vector2d base = rel ? cur : Vector2d(0, 0);
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
    switch (up) {
      case 'M': {
        Vector2d p = base + sc.pair();
        cur = p;
        begin_subpath(p);
        cmd = rel ? 'l' : 'L';  // further pairs are implicit linetos
        break;
      }
      case 'L':
        line_to(base + sc.pair());
        break;
      case 'H': {
        double x = sc.number();
        line_to(Vector2d(rel ? cur.x() + x : x, cur.y()));
        break;
      }
      case 'V': {
        double y = sc.number();
        line_to(Vector2d(cur.x(), rel ? cur.y() + y : y));
        break;
      }
      case 'C': {
        Vector2d c1 = base + sc.pair();
        Vector2d c2 = base + sc.pair();
        Vector2d p = base + sc.pair();
        cubic_to(c1, c2, p);
        last_c2 = c2;
        break;
      }
      case 'S': {
        Vector2d c1 = (prev == 'C' || prev == 'S') ? Vector2d(2 * cur - last_c2) : cur;
        Vector2d c2 = base + sc.pair();
        Vector2d p = base + sc.pair();
        cubic_to(c1, c2, p);
        last_c2 = c2;
        break;
      }
      case 'Q':
      case 'T': {
        Vector2d q = up == 'Q' ? Vector2d(base + sc.pair())
                               : ((prev == 'Q' || prev == 'T') ? Vector2d(2 * cur - last_q) : cur);
        Vector2d p = base + sc.pair();
        // A quadratic is the cubic with control points 2/3 of the way to q.
        Vector2d p0 = cur;
        cubic_to(p0 + 2.0 / 3.0 * (q - p0), p + 2.0 / 3.0 * (q - p), p);
        last_q = q;
        break;
      }
      case 'A': {
        double rx = sc.number();
        double ry = sc.number();
        double rot = sc.number();
        bool large = sc.flag();
        bool sweep = sc.flag();
        Vector2d p = base + sc.pair();
        PathSegment s;
        if (arc_segment(cur, rx, ry, rot, large, sweep, p, s)) add(s);
        break;
      }
      case 'Z':
        if (open) {
          out.back().closed = true;
          open = false;
        }
        cur = subpath_start;
        break;
    }
    prev = up;
  }
  std::erase_if(out, [](const Subpath& p) { return p.segments.empty(); });
  return out;
}

}  // namespace cf::pattern
