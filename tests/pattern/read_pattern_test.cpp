#include "pattern/read_pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "error_of.h"
#include "pattern/svg_reader.h"
#include "test_dir.h"
#include "util/error.h"

namespace cf::pattern {
namespace {

namespace fs = std::filesystem;

const char* kSvg =
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm" viewBox="0 0 10 10">
  <rect x="0" y="0" width="10" height="10" stroke="#000"/><line x1="0" y1="0" x2="10" y2="10" stroke="#00f"/></svg>)svg";
const char* kFold = R"json({"vertices_coords": [[0,0],[10,0],[10,10],[0,10]],
  "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"]})json";

class TempDir {
 public:
  TempDir() : m_path(cf::test::test_dir()) {}
  fs::path write(const std::string& name, const std::string& text) const {
    fs::path p = m_path / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  fs::path m_path;
};

std::string error_of(const fs::path& p, PatternOptions o = {}) {
  return test::error_message([&] { read_pattern(p, o); });
}

TEST(ReadPattern, FormatFromExtensionOrContent) {
  TempDir dir;
  for (const char* name : {"a.svg", "a.SVG", "svg-without-extension", "a.xml"}) {
    auto cp = read_pattern(dir.write(name, kSvg));
    EXPECT_NEAR(cp.length(LineKind::Valley), std::sqrt(200.0), 1e-12) << name;
  }
  for (const char* name : {"a.fold", "fold-without-extension", "a.json"}) {
    auto cp = read_pattern(dir.write(name, std::string("\n  ") + kFold));
    EXPECT_NEAR(cp.length(LineKind::Valley), std::sqrt(200.0), 1e-12) << name;
  }
  const fs::path text = dir.write("notes.txt", "hello");
  EXPECT_EQ(error_of(text), text.string() +
                                ": neither SVG nor FOLD (expected a .svg or .fold file, or content "
                                "starting with '<' or '{')");
  const fs::path empty = dir.write("empty", "  \n");
  EXPECT_EQ(error_of(empty), empty.string() + ": empty file");
  // The extension wins over the content: FOLD text named .svg is malformed XML.
  const fs::path wrong = dir.write("wrong.svg", kFold);
  EXPECT_NE(error_of(wrong).find(wrong.string() + ": malformed XML"), std::string::npos) << error_of(wrong);
  const fs::path missing = dir.write("x", "").parent_path() / "missing.svg";
  EXPECT_NE(error_of(missing).find("missing.svg"), std::string::npos);
}

TEST(ReadPattern, FileNameInResultAndErrors) {
  TempDir dir;
  const fs::path p = dir.write("p.svg", kSvg);
  EXPECT_EQ(read_pattern(p).file, p.string());
  const fs::path bad = dir.write("bad.svg", "<svg><path d='M 0 0 L x' stroke='red'/></svg>");
  EXPECT_EQ(error_of(bad), bad.string() + ": bad path data: expected a number at \"x\" (offset 8) (<path> #1)");
}

TEST(ReadPattern, DefaultCurveTolerance) {
  EXPECT_DOUBLE_EQ(default_curve_tolerance(200), 0.05);
  EXPECT_DOUBLE_EQ(default_curve_tolerance(1), 0.005);   // clamped below
  EXPECT_DOUBLE_EQ(default_curve_tolerance(1e6), 0.25);  // clamped above
  // Used when the options give none: a 100 mm circle gets 0.025 mm chords.
  TempDir dir;
  const fs::path p = dir.write("c.svg", R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm"
    viewBox="0 0 100 100"><circle cx="50" cy="50" r="50" stroke="red"/></svg>)svg");
  const CreasePattern cp = read_pattern(p);
  const auto& pts = cp.lines.at(0).points;
  const double tol = default_curve_tolerance(std::sqrt(2.0) * 100);
  double worst = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d m = (pts[i] + pts[(i + 1) % pts.size()]) / 2;
    worst = std::max(worst, 50 - (m - Eigen::Vector2d(50, 50)).norm());
  }
  EXPECT_LE(worst, tol);
  EXPECT_GT(worst, tol / 2);
}

// ---- The shared corpus of published patterns -------------------------------

std::vector<fs::path> corpus_files(const std::string& ext) {
  std::vector<fs::path> out;
  const fs::path dir(CF_CORPUS_DIR);
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// What every pattern read must satisfy, whatever its source.
void expect_well_formed(const CreasePattern& cp, const std::string& name) {
  size_t creases = 0;
  for (const auto& l : cp.lines) {
    ASSERT_GE(l.points.size(), 2u) << name << " " << l.source;
    for (const auto& p : l.points) ASSERT_TRUE(p.allFinite() && p.cwiseAbs().maxCoeff() <= 1e7) << name;
    for (size_t i = 1; i < l.points.size(); ++i)
      EXPECT_GT((l.points[i] - l.points[i - 1]).norm(), 0) << name << " " << l.source;
    EXPECT_FALSE(l.source.empty()) << name;
    switch (l.kind) {
      case LineKind::Mountain:
        EXPECT_TRUE(l.fold_angle_deg <= 0 && l.fold_angle_deg >= -180) << name << " " << l.source;
        ++creases;
        break;
      case LineKind::Valley:
        EXPECT_TRUE(l.fold_angle_deg >= 0 && l.fold_angle_deg <= 180) << name << " " << l.source;
        ++creases;
        break;
      case LineKind::Unassigned:
        ++creases;
        [[fallthrough]];
      default:
        EXPECT_EQ(l.fold_angle_deg, 0) << name << " " << l.source;
    }
  }
  EXPECT_GT(creases, 0u) << name;
}

TEST(ReadPatternCorpus, EverySvgReads) {
  auto files = corpus_files(".svg");
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << CF_CORPUS_DIR;
  for (const auto& f : files) {
    SCOPED_TRACE(f.filename().string());
    CreasePattern cp;
    try {
      cp = read_pattern(f);
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    expect_well_formed(cp, f.filename().string());
    // Origami Simulator's files use only palette colours.
    for (const auto& w : cp.warnings) EXPECT_EQ(w.find("not one of"), std::string::npos) << w;
  }
}

TEST(ReadPatternCorpus, FoldFilesReadOrAreRefusedAsFolded) {
  auto files = corpus_files(".fold");
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << CF_CORPUS_DIR;
  const std::map<std::string, bool> crease_pattern = {
      {"diagonal-cp.fold", true}, {"BoxPleatPyramid.fold", true}, {"box.fold", false},
      {"simple.fold", false},     {"squaretwist.fold", false},    {"diagonal-folded.fold", false}};
  size_t seen = 0;
  for (const auto& f : files) {
    const std::string name = f.filename().string();
    auto it = crease_pattern.find(name);
    if (it == crease_pattern.end()) continue;
    ++seen;
    if (it->second) {
      auto cp = read_pattern(f);
      expect_well_formed(cp, name);
    } else {
      const std::string e = error_of(f);
      EXPECT_EQ(e.rfind(f.string() + ": is a folded state, not a crease pattern: ", 0), 0u) << name << ": " << e;
    }
  }
  EXPECT_EQ(seen, crease_pattern.size());
}

TEST(ReadPatternCorpus, BoxPleatPyramidKeepsEveryEdge) {
  const fs::path f = fs::path(CF_CORPUS_DIR) / "origami-simulator/pleating/BoxPleatPyramid.fold";
  if (!fs::exists(f)) GTEST_SKIP() << "corpus not found at " << CF_CORPUS_DIR;
  auto cp = read_pattern(f);
  std::map<LineKind, size_t> n;
  for (const auto& l : cp.lines) ++n[l.kind];
  EXPECT_EQ(cp.lines.size(), 5304u);
  EXPECT_EQ(n[LineKind::Mountain], 1632u);
  EXPECT_EQ(n[LineKind::Valley], 1632u);
  EXPECT_EQ(n[LineKind::Facet], 1836u);
  EXPECT_EQ(n[LineKind::Boundary], 204u);
  // Flat in x,0,z: a square sheet of side sqrt(2) (in its "unit", read as mm).
  EXPECT_NEAR(cp.length(LineKind::Boundary), 4 * std::sqrt(2.0), 1e-6);
}

TEST(ReadPatternCorpus, CurvedLengthsConvergeAsTheToleranceShrinks) {
  const std::vector<std::string> names = {"curved/wavy_pleats.svg", "curved/Treble_Clef.svg",
                                          "curved/HexSpiralTess.svg", "curved/Improvisation-62.svg",
                                          "curved/CircularPleat-antiFacet.svg"};
  const fs::path dir = fs::path(CF_CORPUS_DIR) / "origami-simulator";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "corpus not found at " << CF_CORPUS_DIR;
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    std::vector<double> lengths;
    for (double tol : {0.5, 0.1, 0.02, 0.004}) {
      PatternOptions o;
      o.curve_tolerance_mm = tol;
      auto cp = read_pattern(dir / name, o);
      lengths.push_back(cp.length(LineKind::Mountain) + cp.length(LineKind::Valley));
    }
    // Inscribed polylines lengthen as they refine and settle well within
    // 0.1%. The flattening's length rule (chords within 2.5e-4 of their
    // piece, down to a sagitta of 1/16 of the tolerance) keeps every
    // tolerance within 2.5e-4 of the finest once the floor is below the
    // curves' own scale (0.1 mm and finer here), so the error no longer
    // falls like the tolerance.
    for (size_t i = 1; i < lengths.size(); ++i) EXPECT_GE(lengths[i], lengths[i - 1] * (1 - 1e-9));
    for (size_t i = 1; i < lengths.size(); ++i)
      EXPECT_LT((lengths[3] - lengths[i]) / lengths[3], 2.5e-4) << "tolerance " << i;
    EXPECT_LT((lengths[3] - lengths[0]) / lengths[3], 1e-3);
  }
}

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

// ---- The project's own patterns --------------------------------------------

// Arc length of a curve by 64-point composite Gauss-Legendre (5 points per
// piece): independent of the flattening.
template <typename F>
double arc_length(F derivative) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  double sum = 0;
  const int pieces = 64;
  for (int p = 0; p < pieces; ++p)
    for (int k = 0; k < 5; ++k) {
      const double u = (p + (x[k] + 1) / 2) / pieces;
      sum += w[k] / 2 / pieces * derivative(u).norm();
    }
  return sum;
}

double cubic_length(Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d p2, Eigen::Vector2d p3) {
  return arc_length([&](double u) -> Eigen::Vector2d {
    return 3 * (1 - u) * (1 - u) * (p1 - p0) + 6 * (1 - u) * u * (p2 - p1) + 3 * u * u * (p3 - p2);
  });
}

double quadratic_length(Eigen::Vector2d p0, Eigen::Vector2d q, Eigen::Vector2d p1) {
  return arc_length([&](double u) -> Eigen::Vector2d { return 2 * (1 - u) * (q - p0) + 2 * u * (p1 - q); });
}

double distance_to_boundary(const CreasePattern& cp, const Eigen::Vector2d& p) {
  double best = 1e300;
  for (const auto& l : cp.lines) {
    if (l.kind != LineKind::Boundary) continue;
    const size_t n = l.points.size();
    for (size_t i = 0; i + (l.closed ? 0 : 1) < n; ++i) {
      const Eigen::Vector2d a = l.points[i], b = l.points[(i + 1) % n];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - (a + t * (b - a))).norm());
    }
  }
  return best;
}

struct ProjectPattern {
  const char* file;
  double mountain_mm, valley_mm;  // exact lengths of the drawn curves
  std::map<double, int> angles;   // target angle -> number of creases
};

TEST(ProjectPatterns, LengthsAnglesAndEndsOnTheBoundary) {
  using V = Eigen::Vector2d;
  const double pi = std::acos(-1.0);
  const double pleat = cubic_length(V(90, 0), V(130, 30), V(130, 40), V(90, 70)) +
                       cubic_length(V(90, 70), V(50, 100), V(50, 110), V(90, 140));
  const double bow = quadratic_length(V(60, 0), V(40, 45), V(60, 90)) * 2;
  const std::vector<ProjectPattern> patterns = {
      {"single-crease.svg", 0, 150, {{90, 1}}},
      {"curved-crease.svg", 0, 200 * std::asin(0.6), {{90, 1}}},
      {"concentric-arcs.svg", 120 * pi, 80 * pi, {{90, 2}, {-90, 2}}},
      {"curved-pleat.svg", pleat, pleat, {{90, 1}, {-90, 1}}},
      {"mixed-creases.svg", 180, 2 * bow + 2 * 30 * std::sqrt(2.0), {{-90, 1}, {90, 2}, {60, 2}}},
  };
  const double tol = 0.01;
  for (const auto& p : patterns) {
    SCOPED_TRACE(p.file);
    PatternOptions o;
    o.curve_tolerance_mm = tol;
    const CreasePattern cp = read_pattern(fs::path(CF_SOURCE_DIR) / "patterns" / p.file, o);
    EXPECT_TRUE(cp.warnings.empty()) << cp.warnings.front();
    expect_well_formed(cp, p.file);
    // Inscribed chords are shorter than the curve, by less than 0.1% at this tolerance.
    EXPECT_LE(cp.length(LineKind::Mountain), p.mountain_mm * (1 + 1e-12));
    EXPECT_GE(cp.length(LineKind::Mountain), p.mountain_mm * (1 - 1e-3));
    EXPECT_LE(cp.length(LineKind::Valley), p.valley_mm * (1 + 1e-12));
    EXPECT_GE(cp.length(LineKind::Valley), p.valley_mm * (1 - 1e-3));
    std::map<double, int> angles;
    for (const auto& l : cp.lines) {
      if (!is_driven(l.kind)) continue;
      ++angles[std::round(l.fold_angle_deg * 1e6) / 1e6];
      // Creases end on the boundary (or close on themselves).
      if (!l.closed) {
        EXPECT_LT(distance_to_boundary(cp, l.points.front()), 1e-9) << l.source;
        EXPECT_LT(distance_to_boundary(cp, l.points.back()), 1e-9) << l.source;
      }
    }
    EXPECT_EQ(angles, p.angles);
  }
}

}  // namespace
}  // namespace cf::pattern
