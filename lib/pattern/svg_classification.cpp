#include "pattern/svg_classification.h"

#include <algorithm>
#include <cctype>

#include "util/error.h"
#include "util/text.h"

namespace cf::pattern {

// Classify by colour; warns for off-palette and approximate colours.
Classification classified(const std::vector<Drawn>& drawn, const PatternOptions& options, const std::string& file,
                          CreasePattern& cp) {
  Classification out;
  std::vector<Classified>& items = out.items;
  auto& seen = out.seen;                                        // colour -> kind, count
  std::map<std::string, std::vector<std::string>> off_palette;  // colour -> ids
  std::map<std::string, std::vector<std::string>> approximate;  // colour -> ids, guessed
  for (const Drawn& d : drawn) {
    Classified c{&d, std::nullopt, ""};
    if (!d.assignment.empty()) {
      c.colour = "data-assignment \"" + d.assignment + "\"";
      if (d.assignment.size() != 1 || std::string("BMVFUCJbmvfucj").find(d.assignment[0]) == std::string::npos)
        throw Error(file, "unknown data-assignment \"" + d.assignment + "\" (expected one of B M V F U C J)",
                    d.source);
      const char a = static_cast<char>(std::toupper(static_cast<unsigned char>(d.assignment[0])));
      if (a == 'J') continue;  // a join edge only splits faces for rendering
      c.kind = line_kind_of(a);
    } else if (d.paint && d.paint->kind == Paint::Kind::Color) {
      c.colour = hex_text(d.paint->rgb);
      c.kind = palette_kind(d.paint->rgb);
      if (!c.kind && options.snap_colors)
        c.kind = nearest_palette_kind(d.paint->rgb);
      else if (c.kind && !options.snap_colors && !is_clearly_pure(d.paint->rgb))
        approximate[c.colour].push_back(d.source);
    } else {
      c.colour = "\"" + d.paint_text + "\"";
    }
    if (!c.kind) off_palette[c.colour].push_back(d.source);
    auto& s = seen[c.colour];
    s.first = c.kind;
    ++s.second;
    items.push_back(c);
  }
  out.off_palette = std::move(off_palette);
  for (const auto& [colour, ids] : approximate)
    cp.warnings.push_back("stroke " + colour + " is not a pure palette colour; read as " +
                          std::string(1, static_cast<char>(*seen[colour].first)) +
                          " (the nearest pure colour): " + short_list(ids));
  return out;
}

// The elements that become lines. Without creases, either refuse or (when
// the options say so) read black and off-palette strokes as unassigned.
std::vector<KeptElement> kept_elements(const Classification& cls, const PatternOptions& options,
                                       const std::string& file, const Flattener& flat, CreasePattern& cp) {
  const std::vector<Classified>& items = cls.items;
  const auto& seen = cls.seen;
  bool any_crease = std::any_of(items.begin(), items.end(), [](const Classified& c) {
    return c.kind && (is_driven(*c.kind) || *c.kind == LineKind::Unassigned);
  });
  if (items.empty())
    throw Error(file, "nothing drawn: no line, polyline, polygon, rect, circle, ellipse or path with a stroke",
                "");

  std::vector<KeptElement> kept;
  const bool converting = !any_crease && options.unassigned_when_no_creases;
  for (const auto& [colour, ids] : cls.off_palette)
    cp.warnings.push_back("stroke " + colour + " is not one of Origami Simulator's colours; " +
                          (converting ? "read as unassigned (no creases drawn): " : "ignored: ") +
                          short_list(ids));
  if (!any_crease) {
    if (!options.unassigned_when_no_creases) {
      std::string what;
      if (seen.size() == 1 && seen.begin()->second.first == LineKind::Boundary)
        what = "no creases: every stroke is black (" + seen.begin()->first + ", boundary)";
      else {
        what = "no creases: the strokes are";
        size_t i = 0;
        for (const auto& [colour, s] : seen) {
          what += std::string(i++ ? "," : "") + " " + colour + " (";
          what += s.first ? std::string(1, static_cast<char>(*s.first)) : std::string("off-palette");
          what += ", " + std::to_string(s.second) + (s.second == 1 ? " element)" : " elements)");
        }
      }
      throw Error(file, what + "; --unassigned-when-no-creases reads them as unassigned creases", "");
    }
    // Read black and off-palette lines as unassigned creases, except black
    // closed lines whose box holds everything: those are the sheet's outline.
    Eigen::AlignedBox2d all;
    for (const auto& c : items)
      for (const auto& sp : c.drawn->subpaths)
        for (const auto& p : flat(sp, 1e-2)) all.extend(p);
    const double slack = 1e-6 * all.diagonal().norm();
    size_t converted = 0;
    for (const auto& c : items) {
      if (c.kind && *c.kind != LineKind::Boundary) {
        kept.emplace_back(c, *c.kind);
        continue;
      }
      bool outline = false;
      if (c.kind == LineKind::Boundary) {
        for (const auto& sp : c.drawn->subpaths) {
          Eigen::AlignedBox2d b;
          for (const auto& p : flat(sp, 1e-2)) b.extend(p);
          if (sp.closed && b.min().x() <= all.min().x() + slack && b.min().y() <= all.min().y() + slack &&
              b.max().x() >= all.max().x() - slack && b.max().y() >= all.max().y() - slack)
            outline = true;
        }
      }
      kept.emplace_back(c, outline ? LineKind::Boundary : LineKind::Unassigned);
      if (!outline) ++converted;
    }
    cp.warnings.push_back("no creases drawn: " + std::to_string(converted) +
                          " black or off-palette elements read as unassigned creases (U)");
  } else {
    for (const auto& c : items)
      if (c.kind) kept.emplace_back(c, *c.kind);
  }
  return kept;
}

}  // namespace cf::pattern
