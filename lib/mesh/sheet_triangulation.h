#pragma once
// The two CGAL steps of meshing, behind plain types so that CGAL is compiled
// in one translation unit (sheet_triangulation.cpp):
//  1. sheet_pieces: the planar arrangement of all segments (crossings split at
//     exact intersection points) and which side of each piece is sheet;
//  2. refined_triangulation: a constrained Delaunay mesh of the kept pieces,
//     refined to the quality bounds, with no triangle on two creases.

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace cf::mesh {

/// One repair cleaning made to the drawing: `line` moved onto `onto` (a
/// pattern line index, -1 when none).
struct Cleaning {
  enum class Kind : char {
    Merged,     ///< a point merged with a near-coincident one
    Routed,     ///< a line routed through a point it missed by a hair
    Snapped,    ///< a dangling end moved onto the point or line it stopped short of
    Overshot,   ///< a dangling end run a hair past a line it crosses, moved back onto it
    Alongside,  ///< a line running within the snap tolerance of another, nearly parallel
                ///< (near-tangent curve ends too), moved onto it
    Joined,     ///< two junctions joined by a segment under twice the merge tolerance made one
    Touching,   ///< points of a curve touching a line tangentially moved onto the chord to where it touches
    Stub,       ///< a line's last segment, under twice the merge tolerance from a junction, folded onto it
    Gathered,   ///< the ends of three or more lines within --gather-ends merge tolerances, made one point
    Cusp,       ///< points of a line leaving a vertex less than 4° from another line there, moved onto the
                ///< chord to where the two are --open-cusps apart
    CuspEnd,    ///< the same for a line ending on another line (drawn there or snapped onto it)
    Curl,       ///< a curve's points within the snap distance of the junction it ends on, where it turns by
                ///< more than --clean-curls, replaced by one chord
    CurlEnd,    ///< another line's end on such a curl's point, moved onto the junction with the chord
    Flattened,  ///< a point the curve flattening made, beside where a line's end lands on the curve,
                ///< moved along its chord onto the end's landing point
  };
  Kind kind;
  int line = -1;
  int onto = -1;
  /// How far the point moved (mm), for Gathered: moving a line's end by d
  /// changes its length by at most d, which bounds what gathering can take.
  /// For Curl, the length the chord took off the curve (mm); for CurlEnd,
  /// how far the end moved, as for Gathered. For the other moves and for
  /// Routed, how far the point moved or the line missed it (the summary's
  /// "at most"; Snapped and Routed).
  double moved_mm = 0;
};

/// Straight segments between shared points, each from one pattern line.
struct SegmentSoup {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::array<int, 2>> segments;  ///< indices into points
  std::vector<int> segment_line;             ///< per segment, index of its pattern line
  bool changed = false;                      ///< cleaning merged or split something
  std::vector<Cleaning> cleanings;           ///< what cleaning changed
  /// Per point, 1 where the curve flattening made it (pattern::Line::made);
  /// empty: none (the arrangement's own rounds).
  std::vector<char> made;
};

/// Where a piece lies relative to the sheet.
enum class PieceSide : char { Outside = 0, Outline = 1, Interior = 2 };

/// Non-crossing pieces, in a canonical order (sorted by coordinates).
struct SheetPieces {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::array<int, 2>> pieces;  ///< indices into points
  std::vector<std::vector<int>> lines;     ///< pattern lines along each piece, ascending
  std::vector<PieceSide> side;
  double area = 0;    ///< of the sheet (mm²)
  int dimension = 2;  ///< < 2 when all points are collinear
};

/// toggles_sheet[line]: crossing this line enters or leaves the sheet (the
/// boundary lines; every line when no boundary is drawn, with nesting then
/// ignored: every bounded face is sheet).
SheetPieces sheet_pieces(const SegmentSoup& soup, const std::vector<char>& toggles_sheet, bool nesting_parity);

class SizeField;

struct RefineOptions {
  double max_edge = 0;  ///< mm
  double min_angle_deg = 25;
  long max_vertices = 0;    ///< refinement stops there
  bool refine = true;       ///< false: the plain constrained Delaunay triangulation
  bool free_strips = true;  ///< split triangles spanning from one crease to another
  /// Local size bound (mm) replacing max_edge where it is smaller; null: max_edge everywhere.
  const SizeField* size = nullptr;
};

/// Thrown when CGAL's refinement fails on near-degenerate input (a check of
/// its own, kept on in release builds); what() names the check.
class RefinementFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The refined mesh of the sheet before cuts are opened.
struct Triangulation {
  std::vector<Eigen::Vector2d> V;
  std::vector<std::array<int, 3>> F;      ///< CCW, sheet only
  std::vector<std::array<int, 2>> edges;  ///< constrained edges
  std::vector<int> edge_piece;            ///< per constrained edge, index into the pieces
  int crease_pair_splits = 0;
  /// Triangles on two creases left whole: they fill the wedge between two
  /// creases meeting at less than twice the angle bound.
  int sharp_wedges = 0;
  int strip_splits = 0;             ///< triangles from one crease to another, split
  std::vector<int> split_vertices;  ///< the vertices all those splits inserted
  bool capped = false;              ///< refinement hit max_vertices
};

/// Meshes the kept pieces (side != Outside). is_crease[piece]: M, V or U, for
/// the rule that no triangle has two crease edges.
Triangulation refined_triangulation(const SheetPieces& pieces, const std::vector<char>& is_crease,
                                    const RefineOptions& options);

}  // namespace cf::mesh
