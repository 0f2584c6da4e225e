#include "fold/crease_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include "io/json.h"
#include "util/disjoint_sets.h"
#include "util/error.h"
#include "util/text.h"

namespace cf::fold {
namespace {

double edge_length(const FoldMesh& mesh, int e) {
  return (mesh.V.row(mesh.E(e, 1)) - mesh.V.row(mesh.E(e, 0))).norm();
}

// Lines from curvefold-mesh's extras; empty when the document has none.
std::vector<CreaseLine> source_lines(const FoldMesh& mesh) {
  const auto es = mesh.source.extra.find("curvefold:edges_source");
  const auto ns = mesh.source.extra.find("curvefold:sources");
  if (es == mesh.source.extra.end() || ns == mesh.source.extra.end()) return {};
  std::vector<int> edge_source;
  std::vector<std::string> names;
  for (const io::JsonValue& v : io::parse_json(es->second, mesh.name).elements())
    edge_source.push_back(static_cast<int>(v.integer(-1, 2147483647)));
  for (const io::JsonValue& v : io::parse_json(ns->second, mesh.name).elements()) names.push_back(v.string());
  if (static_cast<Eigen::Index>(edge_source.size()) != mesh.E.rows())
    throw Error(mesh.name,
                "curvefold:edges_source has " + std::to_string(edge_source.size()) + " entries for " +
                    std::to_string(mesh.E.rows()) + " edges",
                "curvefold:edges_source");
  std::vector<int> line_of(names.size(), -1);
  std::vector<CreaseLine> lines;
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    if (mesh.role[static_cast<size_t>(e)] != EdgeRole::kDriven) continue;
    const int s = edge_source[static_cast<size_t>(e)];
    if (s < 0) continue;
    if (s >= static_cast<int>(names.size()))
      throw Error(mesh.name, "source index " + std::to_string(s) + " out of range",
                  "curvefold:edges_source[" + std::to_string(e) + "]");
    if (line_of[static_cast<size_t>(s)] < 0) line_of[static_cast<size_t>(s)] = 0;
  }
  // Source order, then the edges.
  for (size_t s = 0; s < names.size(); ++s)
    if (line_of[s] == 0) {
      line_of[s] = static_cast<int>(lines.size());
      lines.push_back(CreaseLine{names[s], names[s], {}, 0, 0});
    }
  // One element drawn as several subpaths (a compound path) gives one source
  // per subpath, all of its name: each part named so that it can be told apart.
  std::map<std::string, int> parts, part;
  for (const CreaseLine& l : lines) ++parts[l.id];
  for (CreaseLine& l : lines)
    if (const int n = parts[l.id]; n > 1)
      l.id += " (part " + std::to_string(++part[l.element]) + " of " + std::to_string(n) + ")";
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    if (mesh.role[static_cast<size_t>(e)] != EdgeRole::kDriven) continue;
    const int s = edge_source[static_cast<size_t>(e)];
    if (s >= 0) lines[static_cast<size_t>(line_of[static_cast<size_t>(s)])].edges.push_back(static_cast<int>(e));
  }
  // A driven edge without a source (not written by curvefold-mesh) gets its own line.
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e)
    if (mesh.role[static_cast<size_t>(e)] == EdgeRole::kDriven && edge_source[static_cast<size_t>(e)] < 0) {
      const std::string name = "edges_vertices[" + std::to_string(e) + "]";
      lines.push_back(CreaseLine{name, name, {static_cast<int>(e)}, 0, 0});
    }
  return lines;
}

// Chains of driven edges joined at vertices where exactly two of them meet.
std::vector<CreaseLine> chain_lines(const FoldMesh& mesh) {
  const Eigen::Index ne = mesh.E.rows();
  std::vector<int> degree(static_cast<size_t>(mesh.V.rows()), 0);
  std::vector<int> first_at(static_cast<size_t>(mesh.V.rows()), -1);
  DisjointSets chains(static_cast<size_t>(ne));
  for (Eigen::Index e = 0; e < ne; ++e)
    if (mesh.role[static_cast<size_t>(e)] == EdgeRole::kDriven)
      for (int k = 0; k < 2; ++k) ++degree[static_cast<size_t>(mesh.E(e, k))];
  for (Eigen::Index e = 0; e < ne; ++e) {
    if (mesh.role[static_cast<size_t>(e)] != EdgeRole::kDriven) continue;
    for (int k = 0; k < 2; ++k) {
      const size_t v = static_cast<size_t>(mesh.E(e, k));
      if (degree[v] != 2) continue;
      if (first_at[v] < 0) {
        first_at[v] = static_cast<int>(e);
      } else {
        chains.unite(first_at[v], static_cast<int>(e));
      }
    }
  }
  std::map<int, size_t> line_of_root;
  std::vector<CreaseLine> lines;
  for (Eigen::Index e = 0; e < ne; ++e) {
    if (mesh.role[static_cast<size_t>(e)] != EdgeRole::kDriven) continue;
    const int r = chains.find(static_cast<int>(e));
    auto it = line_of_root.find(r);
    if (it == line_of_root.end()) {
      it = line_of_root.emplace(r, lines.size()).first;
      const std::string chain = "chain " + std::to_string(lines.size());
      lines.push_back(CreaseLine{chain, chain, {}, 0, 0});
    }
    lines[it->second].edges.push_back(static_cast<int>(e));
  }
  return lines;
}

// A line's length, target (its longest edge's) and whether it is curved.
void measure(const FoldMesh& mesh, CreaseLine& l) {
  l.length_mm = 0, l.curved = false;
  double longest = -1;
  // Per vertex of the line, the unit directions of its edges away from it.
  std::map<int, std::vector<Eigen::Vector2d>> away;
  for (int e : l.edges) {
    const double len = edge_length(mesh, e);
    l.length_mm += len;
    if (len > longest) {
      longest = len;
      l.target_deg = mesh.target_deg(e);
    }
    const int p = mesh.E(e, 0), q = mesh.E(e, 1);
    const Eigen::Vector2d d = (mesh.flat.row(q) - mesh.flat.row(p)).transpose().normalized();
    away[p].push_back(d);
    away[q].push_back(-d);
  }
  for (const auto& [v, dirs] : away) {
    if (dirs.size() != 2) continue;
    const double turn = 180 - std::acos(std::clamp(dirs[0].dot(dirs[1]), -1.0, 1.0)) * 180 / std::numbers::pi;
    if (turn > kCurvedTurnMinDeg && turn < kCurvedTurnMaxDeg) l.curved = true;
  }
}

// "<line> #12" → ("<line> #", 12); any other id → none.
std::optional<std::pair<std::string, int>> numbered(const std::string& id) {
  const size_t hash = id.find("> #");
  if (id.empty() || id.front() != '<' || hash == std::string::npos) return std::nullopt;
  const std::string digits = id.substr(hash + 3);
  if (digits.empty() || digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::pair{id.substr(0, hash + 3), std::stoi(digits)};
}

// The name of lines joined end to end: "<line> #201-300" when all are
// unnamed elements of one tag, else "first to last (k joined)".
std::string joined_name(const std::vector<const CreaseLine*>& parts) {
  std::optional<std::string> tag;
  std::vector<int> numbers;
  for (const CreaseLine* l : parts) {
    const auto n = numbered(l->id);
    if (!n || (tag && *tag != n->first)) break;
    tag = n->first, numbers.push_back(n->second);
  }
  if (numbers.size() == parts.size()) return *tag + index_ranges(numbers, ",");
  // Subpaths of one element (a compound path): "<path> #3 (parts 1,10,19 of 238)".
  const std::string& element = parts.front()->element;
  const std::string prefix = element + " (part ";
  std::vector<int> part_numbers;
  std::string of;
  for (const CreaseLine* l : parts) {
    const size_t at_of = l->id.find(" of ", prefix.size());
    if (l->element != element || l->id.rfind(prefix, 0) != 0 || at_of == std::string::npos ||
        (!of.empty() && l->id.substr(at_of) != of))
      break;
    of = l->id.substr(at_of);
    part_numbers.push_back(std::atoi(l->id.c_str() + prefix.size()));
  }
  if (part_numbers.size() == parts.size()) return element + " (parts " + index_ranges(part_numbers, ",") + of;
  return parts.front()->id + " to " + parts.back()->id + " (" + std::to_string(parts.size()) + " joined)";
}

// Lines drawn in pieces end to end (drawing programs export a polyline as
// one <line> per segment: Illustrator's CircularPleat rings, 100 each) are
// one line: where exactly two crease edges (M, V or U) meet at a vertex,
// from two straight lines of the same target, turning there by less than
// kCurvedTurnMaxDeg (continuing one curve; a sharper turn is a corner).
// Read piece by piece each curve was many short straight lines, of which
// --drive auto drove the longest alone. Lines already curved keep their own
// means: joined, scale's chains of drawn arcs (its <path>s end to end) held
// one mean each and passed 1% at 50° instead of 80° (3× edge, 5° steps).
// The mesh is as drawn.
std::vector<CreaseLine> joined_pieces(const FoldMesh& mesh, std::vector<CreaseLine> lines) {
  const std::vector<int> line_of_edge = line_of_edges(mesh, lines);
  std::vector<std::vector<int>> at(static_cast<size_t>(mesh.V.rows()));
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const EdgeRole r = mesh.role[static_cast<size_t>(e)];
    if (r != EdgeRole::kDriven && r != EdgeRole::kFreeHinge) continue;
    for (int k = 0; k < 2; ++k) at[static_cast<size_t>(mesh.E(e, k))].push_back(static_cast<int>(e));
  }
  DisjointSets joins(lines.size());
  bool any = false;
  for (size_t v = 0; v < at.size(); ++v) {
    if (at[v].size() != 2) continue;
    const int e0 = at[v][0], e1 = at[v][1];
    const int l0 = line_of_edge[static_cast<size_t>(e0)], l1 = line_of_edge[static_cast<size_t>(e1)];
    if (l0 < 0 || l1 < 0 || l0 == l1 || mesh.target_deg(e0) != mesh.target_deg(e1)) continue;
    if (lines[static_cast<size_t>(l0)].curved || lines[static_cast<size_t>(l1)].curved) continue;
    auto away = [&](int e) {
      const int o = mesh.E(e, 0) == static_cast<int>(v) ? mesh.E(e, 1) : mesh.E(e, 0);
      return Eigen::Vector2d((mesh.flat.row(o) - mesh.flat.row(static_cast<Eigen::Index>(v))).transpose())
          .normalized();
    };
    if (away(e0).dot(away(e1)) > -std::cos(kCurvedTurnMaxDeg * std::numbers::pi / 180)) continue;
    any = joins.unite(l0, l1) || any;
  }
  if (!any) return lines;
  std::map<int, std::vector<const CreaseLine*>> parts;
  for (size_t l = 0; l < lines.size(); ++l) parts[joins.find(static_cast<int>(l))].push_back(&lines[l]);
  std::vector<CreaseLine> out;
  for (size_t l = 0; l < lines.size(); ++l) {
    if (joins.find(static_cast<int>(l)) != static_cast<int>(l)) continue;  // a set is its smallest line
    const std::vector<const CreaseLine*>& group = parts[static_cast<int>(l)];
    if (group.size() == 1) {
      out.push_back(lines[l]);
      continue;
    }
    CreaseLine joined;
    joined.id = joined_name(group);
    // One element's parts joined keep its id for --drive; pieces of several are named by the join.
    const bool one_element = std::all_of(
        group.begin(), group.end(), [&](const CreaseLine* p) { return p->element == group.front()->element; });
    joined.element = one_element ? group.front()->element : joined.id;
    for (const CreaseLine* p : group) {
      joined.edges.insert(joined.edges.end(), p->edges.begin(), p->edges.end());
      for (const std::string* name : {&p->id, &p->element})
        if (std::find(joined.pieces.begin(), joined.pieces.end(), *name) == joined.pieces.end())
          joined.pieces.push_back(*name);
    }
    std::sort(joined.edges.begin(), joined.edges.end());
    measure(mesh, joined);
    out.push_back(std::move(joined));
  }
  return out;
}

}  // namespace

std::vector<CreaseLine> crease_lines(const FoldMesh& mesh) {
  std::vector<CreaseLine> lines = source_lines(mesh);
  const bool drawn = !lines.empty();
  if (!drawn) lines = chain_lines(mesh);
  for (CreaseLine& l : lines) measure(mesh, l);
  return drawn ? joined_pieces(mesh, std::move(lines)) : lines;
}

std::vector<int> line_of_edges(const FoldMesh& mesh, const std::vector<CreaseLine>& lines) {
  std::vector<int> l(static_cast<size_t>(mesh.E.rows()), -1);
  for (size_t i = 0; i < lines.size(); ++i)
    for (int e : lines[i].edges) l[static_cast<size_t>(e)] = static_cast<int>(i);
  return l;
}

}  // namespace cf::fold
