#pragma once
// The entry point of the mesh module: a crease pattern (polylines in mm) turned
// into a quality constrained-Delaunay triangle mesh of the sheet in which every
// boundary, crease, cut and facet line is a chain of mesh edges. mesh.fold, the
// file every later stage reads, is this mesh written as FOLD.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "io/fold_document.h"
#include "io/obj_file.h"
#include "pattern/crease_pattern.h"

namespace cf::mesh {

/// The largest smallest-angle bound (degrees) refinement accepts. Delaunay
/// refinement is proven to end up to about 20.7° and ends in practice up to
/// about 34° (Shewchuk's Triangle documents 33.8°); beyond, it runs until
/// the vertex cap on every input.
inline constexpr double kMaxMinAngleDeg = 34;

struct MeshOptions {
  /// Largest triangle edge (mm). <= 0: the sheet's bounding-box diagonal / 40.
  /// Curves need no extra bound: their flattened vertices are mesh vertices and
  /// the angle bound grades triangles from those short segments outwards.
  double max_edge_mm = 0;
  /// Multiplies the largest edge, given or default (scripts/corpus-fidelity's
  /// MESH_SCALE: the default size scaled exactly, with no probe run).
  double max_edge_scale = 1;
  /// Triangle size next to a curved crease: the chord strain a triangle of
  /// size h across a bend of radius R (the crease's radius of curvature)
  /// would have, (h / R)² / 24, so h = sqrt(24 × this) · R (0.155 R at the
  /// default), growing away from the crease by 0.3 mm per mm up to
  /// max_edge_mm, and never below max_edge_mm / 8. <= 0: no curvature grading.
  double curvature_strain = 1e-3;
  /// Triangle size at a crease's end inside the sheet and where creases
  /// cross or turn sharply (> 30°), as a fraction of max_edge_mm, graded
  /// the same way. <= 0: none.
  double end_size_ratio = 0.5;
  /// Smallest triangle angle (degrees) refinement aims for. CGAL guarantees
  /// termination up to about 20.7°; 25° ends in practice, and refinement is
  /// capped anyway (a warning says so). Not met next to input angles smaller
  /// than it (two lines meeting at a sharp angle), where no mesher can.
  /// At most kMaxMinAngleDeg.
  double min_angle_deg = 25;
  /// Points closer than this (mm) are one vertex, and a line passing this
  /// close to a vertex goes through it. A line's dangling end reaches ten
  /// times as far: to the nearest point or line within 10 × this, since drawn
  /// files leave gaps of a few tenths of a mm between strokes meant to meet,
  /// while genuine features can be that small. <= 0: 1e-4 of the diagonal.
  double merge_tolerance_mm = 0;
  /// The ends of three or more lines lying within this × merge_tolerance_mm
  /// of each other are one vertex drawn as scattered ends (a drawing whose
  /// coordinates were rounded coarser than the merge tolerance) and move to
  /// one point: where most of them already meet, else their mean. Only a
  /// group no wider than 1.5 times that, of distinct lines each at least 4
  /// times that long, is gathered. <= 0: none. The default, 10 (a reach of 1e-3 of the
  /// diagonal at the default merge tolerance), gathers vertices scattered by
  /// coordinates rounded to a few hundredths of a mm on a sheet of 200 mm
  /// (Sweet_Dreams: 0.026 mm) while a vertex that is drawn as one point is
  /// left alone. A line's length changes by at most the distance its ends
  /// moved (MeshSummary::gathered_moved_mm): Sweet_Dreams's valleys lose 0.2%
  /// of their drawn length so, the overshoot of lines drawn past the vertex.
  double gather_ends = 10;
  /// Two lines leaving a point less than 4° apart (this angle if smaller,
  /// but at least 3°: a curve drawn to end tangent to a line, two curves
  /// drawn from one point in almost the same direction, or two curves
  /// crossing at a tiny angle just past ends that gathering made one)
  /// enclose a wedge narrowing to nothing, which meshes as a cluster of
  /// slivers. The later drawn one is opened to this angle (degrees): its
  /// points up to the first that lies this far off the other line, seen
  /// from the point, move onto the chord to it, where that
  /// shortens the line by at most the merge tolerance (else to the first
  /// point 4° off, if that does). Twice the 3° of lines alongside each
  /// other, and never under 4°, so the chord is not moved back onto the
  /// other line. A line ending on another (drawn there or short of it
  /// within the snap distance) and arriving that close to its direction is
  /// the same wedge: it is opened from where its end lands.
  /// <= 0: off.
  double open_cusps_deg = 6;
  /// A curve ending on a junction (a point where three or more segments
  /// end) that turns by more than this (degrees) within the snap distance
  /// of it (HexSpiralTess's spirals leave their hubs with 0.5 mm hooks,
  /// about 55° in the first 0.5 mm) has its points there replaced by one
  /// chord from the junction to where it leaves that distance, wherever the
  /// chord stays clear of the other lines (MeshSummary::curl_taken_mm: the
  /// length it takes). <= 0: off.
  double clean_curls_deg = 20;
  /// Split each triangle that has an edge on one crease and its third vertex
  /// on another (a triangle spanning the strip between nearby creases), so
  /// that such strips have triangles on no crease: the folder moves the two
  /// triangles of each crease edge as one rigid unit, and a strip made only of
  /// spanning triangles would not bend.
  bool free_strips = true;
  /// false: no Delaunay refinement, only the constrained Delaunay
  /// triangulation of the lines (thin triangles and all; a baseline for
  /// benchmarks, not a mesh to fold).
  bool refine = true;
  /// Upper bound on refinement vertices, a guard against runaway refinement;
  /// <= 0: derived from the area and max_edge_mm.
  long max_vertices = 0;
};

/// Edges of one kind in the mesh.
struct KindTotals {
  int edges = 0;         ///< mesh edges (a cut counts both of its sides)
  double length_mm = 0;  ///< their total length
};

/// What curvefold-mesh reports.
struct MeshSummary {
  int vertices = 0;
  int triangles = 0;
  double smallest_angle_deg = 0;
  double max_edge_mm = 0;  ///< the bounds actually used
  double min_angle_deg = 0;
  double merge_tolerance_mm = 0;
  double snap_tolerance_mm = 0;  ///< how far dangling ends reach (10 × merge)
  double curvature_strain = 0;   ///< the curvature grading used (MeshOptions)
  /// Smallest size the size field asks for (mm): max_edge_mm when no crease
  /// is curved, ends or crosses inside the sheet.
  double smallest_size_mm = 0;
  int size_sources = 0;  ///< crease points that ask for triangles smaller than max_edge_mm
  double sheet_area_mm2 = 0;
  /// Triangles that had two or more crease edges (M, V, U) and were split
  /// (one vertex each, which may split a neighbour too).
  int crease_pair_splits = 0;
  /// Triangles on two creases kept whole: they fill the wedge between two
  /// creases that meet at less than twice min_angle_deg, where any split
  /// would cut the drawing's angle.
  int sharp_wedges = 0;
  /// Triangles spanning from one crease to another that were split (free_strips).
  int strip_splits = 0;
  /// Indexed by the letter's position in pattern::kLineKindLetters ("BMVCFU").
  KindTotals kinds[6];
  /// What cleaning changed in the drawing, one line per kind of repair, with
  /// the elements involved ("3 dangling end(s) snapped: path7 onto sheet, …").
  std::vector<std::string> cleaned;
  /// Per line kind (indexed as kinds), how far gathering (gather_ends) moved
  /// the ends of its lines, in all (mm). Moving a line's end by d changes
  /// its length by at most d, so a kind's length may differ from the
  /// drawing's by this much more than cleaning otherwise allows.
  double gathered_moved_mm[6] = {};
  /// Per line kind (indexed as kinds), the length the chords replacing
  /// curls (clean_curls_deg) took off its lines, in all (mm).
  double curl_taken_mm[6] = {};
  /// Per line kind (indexed as kinds), how far the ends of other lines on
  /// those curls' points moved onto the junction with the chord, in all
  /// (mm): a bound on the length change, as for gathered_moved_mm.
  double curl_ends_moved_mm[6] = {};
  /// Problems that did not stop meshing (lines outside the sheet, a capped refinement).
  std::vector<std::string> warnings;
  const KindTotals& of(pattern::LineKind k) const;
};

/// The triangulated sheet, 2-D, in mm.
struct CreaseMesh {
  Eigen::MatrixX2d V;                ///< #V by 2 vertex positions (mm); cut sides have separate vertices
  Eigen::MatrixX3i F;                ///< #F by 3 counter-clockwise triangles
  Eigen::MatrixX2i E;                ///< #E by 2 every edge of F once, (low, high) index, sorted
  std::string assignment;            ///< #E letters B M V C F U
  Eigen::VectorXd fold_angle;        ///< #E degrees, FOLD signs (valley +), 0 unless M, V or U
  std::vector<int> edge_source;      ///< #E index into sources, -1 for triangulation edges
  std::vector<std::string> sources;  ///< the pattern's lines' sources, in document order
  /// Per source, its assignment as drawn (a crease on the sheet's outline is
  /// drawn M but its edges are B).
  std::string source_assignment;
  /// Vertices inserted to split triangles lying on two creases (except in
  /// sharp wedges, MeshSummary::sharp_wedges) or spanning from one crease to
  /// another (ascending): each inside the triangle or on one of its
  /// triangulation sides, whichever leaves the largest smallest angle.
  /// Refinement does not run after them, so the triangles around them may
  /// have down to half the angles of the triangles they split.
  std::vector<int> crease_split_vertices;
  MeshSummary summary;
};

/// Meshes `pattern`. Throws cf::Error "FILE: what (where)" when the lines
/// enclose no area, the pattern has zero area or has non-finite coordinates.
/// Same input, same output, bit for bit.
CreaseMesh crease_mesh(const pattern::CreasePattern& pattern, const MeshOptions& options = {});

/// mesh.fold: FOLD 1.2, frame_classes ["creasePattern"], mm, with the
/// extras "curvefold:edges_source", "curvefold:sources" and
/// "curvefold:sources_assignment".
/// creator: e.g. "curvefold-mesh 0.1.0".
io::FoldDocument mesh_fold_document(const CreaseMesh& mesh, const std::string& creator);

/// The flat mesh as OBJ (z = 0, vt = the flat position).
io::ObjMesh mesh_obj(const CreaseMesh& mesh);

}  // namespace cf::mesh
