#pragma once
// A crease pattern's polylines as straight segments between shared points,
// cleaned the way drawn files need: endpoints closer than the merge tolerance
// become one point, and a line that ends within the tolerance of another line
// (a stroke stopping just short of the boundary) is snapped onto it.

#include "mesh/sheet_triangulation.h"
#include "pattern/crease_pattern.h"

namespace cf::mesh {

/// The segments of every line of `pattern`, as drawn. Throws cf::Error for
/// non-finite or absurd coordinates.
SegmentSoup segment_soup(const pattern::CreasePattern& pattern);

/// `soup` with points within `tolerance` (mm, > 0) merged, segments split at
/// points within the tolerance of them, and dangling ends within `snap` (mm,
/// >= tolerance) of a point or segment moved onto it; a segment passing
/// within `hub_reach` of a point where three or more segments end is split
/// there too (routed through the hub). `changed` says whether anything
/// moved. boundary_line[line]: the line bounds the sheet; its dangling ends
/// snap to other such lines first. crease_line[line]: a mountain, valley or
/// unassigned crease, whose length a stretch shared with another crease
/// would take (so near-tangent curves move onto a chord instead). Before
/// all that, the ends of three or more lines lying within `gather` of each
/// other (0: none) become one point, where most of them already meet, else
/// their mean: a vertex drawn as scattered ends (coordinates rounded coarser
/// than the merge tolerance). Two lines leaving a point less than 4° apart
/// (`open_deg` if smaller, at least 3°: a near-tangent meeting, a wedge
/// narrowing to nothing) are opened
/// to `open_deg` (0: not): the points of one, up to where the two lie that
/// angle apart as seen from the point, move onto the chord to there; so is
/// a line ending on another (or snapped onto it), from where its end lands.
/// Before that (after junctions a hair apart are joined), a curve ending on
/// a junction that turns by more than `curl_deg` (degrees; 0: none) within
/// `snap` of it has its points there replaced by one chord.
SegmentSoup cleaned_soup(const SegmentSoup& soup, double tolerance, double snap, double hub_reach,
                         const std::vector<char>& boundary_line, const std::vector<char>& crease_line,
                         double gather = 0, double open_deg = 0, double curl_deg = 0);

}  // namespace cf::mesh
