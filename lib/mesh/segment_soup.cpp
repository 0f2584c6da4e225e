#include "mesh/segment_soup.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/soup_cleaning.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::mesh {
namespace {

constexpr double kAbsurdCoordinate = 1e9;

}  // namespace

SegmentSoup segment_soup(const pattern::CreasePattern& pattern) {
  SegmentSoup soup;
  for (size_t l = 0; l < pattern.lines.size(); ++l) {
    const auto& line = pattern.lines[l];
    const int first = static_cast<int>(soup.points.size());
    for (const auto& p : line.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw Error(pattern.file, "coordinate is not finite", line.source);
      if (std::abs(p.x()) > kAbsurdCoordinate || std::abs(p.y()) > kAbsurdCoordinate)
        throw Error(pattern.file,
                    "absurd coordinate " + format_number(std::max(std::abs(p.x()), std::abs(p.y()))) + " mm",
                    line.source);
      soup.points.push_back(p);
    }
    if (!line.made.empty()) {
      soup.made.resize(first, 0);
      soup.made.insert(soup.made.end(), line.made.begin(), line.made.end());
    }
    const int n = static_cast<int>(line.points.size());
    for (int i = 0; i + 1 < n; ++i) soup.segments.push_back({first + i, first + i + 1});
    if (line.closed && n > 2) soup.segments.push_back({first + n - 1, first});
    soup.segment_line.resize(soup.segments.size(), static_cast<int>(l));
  }
  if (!soup.made.empty()) soup.made.resize(soup.points.size(), 0);
  return soup;
}

namespace {

using cleaning::Seg;

// The soup of `segs` split at their split points, points renumbered in order
// of first use.
SegmentSoup split_soup(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos,
                       std::vector<std::vector<std::pair<double, int>>>& splits) {
  SegmentSoup soup;
  std::vector<int> index(pos.size(), -1);
  auto point = [&](int i) {
    if (index[i] < 0) {
      index[i] = static_cast<int>(soup.points.size());
      soup.points.push_back(pos[i]);
    }
    return index[i];
  };
  for (size_t s = 0; s < segs.size(); ++s) {
    auto& sp = splits[s];
    std::sort(sp.begin(), sp.end());
    int prev = point(segs[s].a);
    for (const auto& [t, v] : sp) {
      int next = point(v);
      if (next != prev) soup.segments.push_back({prev, next}), soup.segment_line.push_back(segs[s].line);
      prev = next;
    }
    int last = point(segs[s].b);
    if (last != prev) soup.segments.push_back({prev, last}), soup.segment_line.push_back(segs[s].line);
  }
  return soup;
}

}  // namespace

SegmentSoup cleaned_soup(const SegmentSoup& in, double tolerance, double snap, double hub_reach,
                         const std::vector<char>& boundary_line, const std::vector<char>& crease_line,
                         double gather, double open_deg, double curl_deg) {
  std::vector<Eigen::Vector2d> raw = in.points;
  const std::vector<Cleaning> gathered =
      gather > 0 ? cleaning::gathered_ends(raw, in, gather, tolerance) : std::vector<Cleaning>{};
  bool changed = !gathered.empty();
  std::vector<int> merged;
  const std::vector<int> rep = cleaning::merged_points(raw, tolerance, changed, merged);
  std::vector<Eigen::Vector2d> pos(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) pos[i] = raw[rep[i]];

  // Segments between representatives; degenerate ones vanish.
  std::vector<Seg> segs;
  for (size_t s = 0; s < in.segments.size(); ++s) {
    int a = rep[in.segments[s][0]], b = rep[in.segments[s][1]];
    if (a != b) segs.push_back({a, b, in.segment_line[s]});
  }

  std::vector<Cleaning> joined = cleaning::joined_junctions(segs, pos, 2 * tolerance);
  changed |= !joined.empty();
  const std::vector<Cleaning> curls =
      curl_deg > 0
          ? cleaning::cleaned_curls(segs, pos, tolerance, snap, curl_deg * std::numbers::pi / 180, boundary_line)
          : std::vector<Cleaning>{};
  changed |= !curls.empty();
  // A point made by merging is made by the flattener only if all its points were.
  std::vector<char> made;
  if (!in.made.empty()) {
    made.assign(pos.size(), 1);
    for (size_t i = 0; i < raw.size(); ++i) made[rep[i]] = made[rep[i]] && in.made[i];
  }
  const std::vector<Cleaning> curve_points =
      made.empty() ? std::vector<Cleaning>{}
                   : cleaning::curve_points_onto_ends(segs, pos, made, tolerance, snap, boundary_line);
  changed |= !curve_points.empty();
  std::vector<char> placed(pos.size(), 0), kept(pos.size(), 0);
  const std::vector<Cleaning> cusps =
      open_deg > 0
          ? cleaning::opened_cusps(segs, pos, tolerance, snap, std::sin(open_deg * std::numbers::pi / 180),
                                   boundary_line, placed, kept)
          : std::vector<Cleaning>{};
  changed |= !cusps.empty();

  cleaning::Snaps sn =
      cleaning::snaps(segs, raw, pos, tolerance, snap, hub_reach, boundary_line, crease_line, kept, changed);
  // Applied after all decisions, so they do not depend on the order; a point
  // landing on another that moved too is caught by the caller's next round.
  // An end the cusp rule already put onto a line stays (the snap would
  // recompute the same foot, to a rounding error).
  for (size_t v = 0; v < raw.size(); ++v)
    if (sn.moves[v] && pos[v] != sn.moved[v] && !placed[v]) {
      if (const double d = (sn.moved[v] - pos[v]).norm(); d > cleaning::kRoundingMiss * tolerance) {
        sn.cleanings.push_back(sn.move_notes[v]);
        sn.cleanings.back().moved_mm = d;
      }
      pos[v] = sn.moved[v], changed = true;
    }

  SegmentSoup soup = split_soup(segs, pos, sn.splits);
  soup.changed = changed;
  if (!merged.empty()) {
    std::vector<int> line_of(raw.size(), -1);
    for (size_t s = 0; s < in.segments.size(); ++s)
      line_of[in.segments[s][0]] = line_of[in.segments[s][1]] = in.segment_line[s];
    for (int i : merged) soup.cleanings.push_back({Cleaning::Kind::Merged, line_of[i], line_of[rep[i]]});
  }
  soup.cleanings.insert(soup.cleanings.end(), gathered.begin(), gathered.end());
  soup.cleanings.insert(soup.cleanings.end(), joined.begin(), joined.end());
  soup.cleanings.insert(soup.cleanings.end(), curls.begin(), curls.end());
  soup.cleanings.insert(soup.cleanings.end(), curve_points.begin(), curve_points.end());
  soup.cleanings.insert(soup.cleanings.end(), cusps.begin(), cusps.end());
  soup.cleanings.insert(soup.cleanings.end(), sn.cleanings.begin(), sn.cleanings.end());
  return soup;
}

}  // namespace cf::mesh
