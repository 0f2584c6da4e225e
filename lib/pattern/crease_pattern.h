#pragma once
// A crease pattern as read from a file, before meshing: polylines in
// millimetres, each with its assignment and target angle. The SVG and FOLD
// readers produce it; curvefold-mesh's triangulation consumes it.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cf::pattern {

/// Assignment letters as FOLD spells them.
enum class LineKind : char {
  Boundary = 'B',    ///< sheet outline (black in Origami Simulator's colours)
  Mountain = 'M',    ///< red, fold angle < 0
  Valley = 'V',      ///< blue, fold angle > 0
  Cut = 'C',         ///< green: the sheet is split along it
  Facet = 'F',       ///< yellow: a flat line the mesh must contain
  Unassigned = 'U',  ///< magenta: an undriven crease, a free hinge
};

/// Every LineKind's letter, in declaration order.
inline constexpr std::string_view kLineKindLetters = "BMVCFU";

/// The kind an upper-case FOLD assignment letter names; none for any other
/// character (J included: it names no line).
inline std::optional<LineKind> line_kind_of(char letter) {
  if (kLineKindLetters.find(letter) == std::string_view::npos) return std::nullopt;
  return static_cast<LineKind>(letter);
}

/// True for M and V, the creases a fold sequence drives.
inline bool is_driven(LineKind k) { return k == LineKind::Mountain || k == LineKind::Valley; }
/// A crease of any kind: mountain, valley or unassigned (not B, C, F).
inline bool is_crease(LineKind k) { return is_driven(k) || k == LineKind::Unassigned; }

/// One drawn line (an SVG element or subpath, or one FOLD edge), flattened.
struct Line {
  std::vector<Eigen::Vector2d> points;  ///< >= 2 points, mm, y up (SVG y is flipped on reading)
  bool closed = false;                  ///< last point joins the first (not repeated)
  /// Per point, 1 where the curve flattening made it (inside a Bézier or
  /// arc, not a drawn vertex), so cleaning may slide it along the curve;
  /// empty: every point drawn (FOLD edges, polylines).
  std::vector<char> made;
  LineKind kind = LineKind::Boundary;
  /// Target fold angle in degrees with FOLD's signs: valley +, mountain −.
  /// 0 for B, C, F; for U the angle is not driven and is 0.
  double fold_angle_deg = 0;
  /// Where it came from, for messages and curvefold:edges_source: an SVG element
  /// id ("path12", or "<path> #7" when it has none) or a FOLD path ("edges_vertices[3]").
  std::string source;
};

struct CreasePattern {
  std::string file;         ///< the input, for messages
  std::vector<Line> lines;  ///< in document order
  /// Things the user should hear about that did not stop the reading (an
  /// off-palette colour ignored, say), one line each, without the file name.
  std::vector<std::string> warnings;
  /// Whether any Boundary line was drawn. Without one, the sheet is the union
  /// of the bounded faces of all lines (Origami Simulator's reading).
  bool has_boundary() const;
  /// Total flattened length (mm) of the lines of one kind.
  double length(LineKind kind) const;
};

}  // namespace cf::pattern
