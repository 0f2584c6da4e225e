#pragma once
// Internal to lib/pattern: an SVG drawing's elements classified into line
// kinds by Rabbit Ear's data-assignment or Origami Simulator's stroke
// colours, and the choice of which become lines (svg_reader.cpp walks the
// tree into Drawn; svg_classification.cpp classifies). Not a public header.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pattern/crease_pattern.h"
#include "pattern/read_pattern.h"
#include "pattern/svg_color.h"
#include "pattern/svg_path.h"

namespace cf::pattern {

// What a drawn element became before classification and flattening.
struct Drawn {
  std::vector<Subpath> subpaths;  // in mm, y up
  std::string source;
  std::optional<Paint> paint;  // nullopt: stroke value not understood
  std::string paint_text;      // as written, for messages
  double opacity = 1;          // opacity product × stroke-opacity × alpha
  // Rabbit Ear's data-assignment / data-foldAngle attributes, which take
  // precedence over the stroke: the letter as written, the angle in degrees.
  std::string assignment;
  std::optional<double> fold_angle;
};

// A drawn element with the assignment its stroke colour gives.
struct Classified {
  const Drawn* drawn;
  std::optional<LineKind> kind;  // nullopt: off-palette
  std::string colour;            // "#rrggbb" or the text as written
};

// Every drawn element classified, and per colour the kind and element count.
struct Classification {
  std::vector<Classified> items;
  std::map<std::string, std::pair<std::optional<LineKind>, size_t>> seen;
  std::map<std::string, std::vector<std::string>> off_palette;  // colour -> element ids
};

// An element that becomes lines, with the kind it is read as.
using KeptElement = std::pair<Classified, LineKind>;

/// A subpath flattened at a tolerance (mm), within the reading's point budget.
using Flattener = std::function<std::vector<Eigen::Vector2d>(const Subpath&, double)>;

/// Every drawn element classified by data-assignment, else by stroke colour
/// (snapped to the palette when options.snap_colors); warns in cp for
/// approximate colours. Throws cf::Error naming `file` for an unknown
/// data-assignment.
Classification classified(const std::vector<Drawn>& drawn, const PatternOptions& options, const std::string& file,
                          CreasePattern& cp);

/// The elements that become lines, with the kind each is read as; warns in
/// cp for off-palette strokes. Without creases, throws cf::Error naming
/// `file`, or (options.unassigned_when_no_creases) reads black and
/// off-palette strokes as unassigned, outlines measured through `flat`.
std::vector<KeptElement> kept_elements(const Classification& cls, const PatternOptions& options,
                                       const std::string& file, const Flattener& flat, CreasePattern& cp);

}  // namespace cf::pattern
