#include "fold/fold_schedule.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fold/free_drive.h"
#include "fold/line_sets.h"
#include "util/error.h"
#include "util/number_format.h"
#include "util/resource_limit.h"

namespace cf::fold {
namespace {

// Relative length difference within which crease lines count as equally long.
constexpr double kLongestTie = 1e-3;
// Steps one fold may take: each is a solve and a rewrite of folded.fold, so
// ten thousand is hours on a real pattern; more is a mistyped step.
constexpr ResourceLimit kMaxSteps{"CF_MAX_FOLD_STEPS", 1e4};

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// One of the longest lines, given the longest length: within kLongestTie of
// it, and never a line with a 0° target.
bool ties_longest(const CreaseLine& l, double longest) {
  return l.target_deg != 0 && l.length_mm >= longest * (1 - kLongestTie);
}

// drive "longest", or with by_curve "auto": every curved line, and the
// longest straight one. Straight creases meeting at vertices fold as a
// mechanism, so one driver sets them all; a curved crease's angle is not tied
// to its neighbours' (the panels beside it bend), and a spring far weaker
// than bending does not fold it. Lines as long as the longest to within
// kLongestTie drive together (a Miura patch's zigzags). A line with a 0°
// target (drawn at opacity 0) is never the longest: its schedule is 0 at
// every step, so it cannot lead the fold (the proportional schedule divides
// by the driving lines' largest target).
std::vector<bool> longest_lines(const std::vector<CreaseLine>& lines, bool by_curve) {
  double longest = 0;
  for (const CreaseLine& l : lines)
    if (!(by_curve && l.curved) && l.target_deg != 0) longest = std::max(longest, l.length_mm);
  std::vector<bool> d(lines.size(), false);
  for (size_t i = 0; i < lines.size(); ++i)
    d[i] = (by_curve && lines[i].curved) || ties_longest(lines[i], longest);
  return d;
}

// drive "auto": every curved line, the longest straight one, and in every
// linked set of lines (line_sets.h) that has none of those the longest line
// of the set (ties within kLongestTie drive together, 0° targets never): a
// driver folds only the lines its rigid fold reaches, so a ring or pleat
// linked to no driver would otherwise be left to its spring, which bending
// far outweighs (two disjoint rings: the undriven one stayed near flat).
// With why, the reason per line.
std::vector<bool> auto_lines(const std::vector<CreaseLine>& lines, const std::vector<int>& set_of,
                             std::vector<std::string>* why) {
  std::vector<bool> d = longest_lines(lines, true);
  const int num_sets = lines.empty() ? 0 : *std::max_element(set_of.begin(), set_of.end()) + 1;
  std::vector<int> driver(static_cast<size_t>(num_sets), -1);  // per set: a driving line
  std::vector<int> size(static_cast<size_t>(num_sets), 0);
  std::vector<double> longest(static_cast<size_t>(num_sets), 0);
  for (size_t i = 0; i < lines.size(); ++i) {
    const size_t s = static_cast<size_t>(set_of[i]);
    ++size[s];
    if (d[i] && driver[s] < 0) driver[s] = static_cast<int>(i);
    if (lines[i].target_deg != 0) longest[s] = std::max(longest[s], lines[i].length_mm);
  }
  std::vector<bool> by_set(lines.size(), false);
  for (size_t i = 0; i < lines.size(); ++i) {
    const size_t s = static_cast<size_t>(set_of[i]);
    by_set[i] = driver[s] < 0 && longest[s] > 0 && ties_longest(lines[i], longest[s]);
  }
  for (size_t i = 0; i < lines.size(); ++i)
    if (by_set[i]) {
      d[i] = true;
      const size_t s = static_cast<size_t>(set_of[i]);
      if (driver[s] < 0) driver[s] = static_cast<int>(i);
    }
  if (!why) return d;
  why->assign(lines.size(), "");
  for (size_t i = 0; i < lines.size(); ++i) {
    const size_t s = static_cast<size_t>(set_of[i]);
    const std::string set =
        size[s] == 1 ? "it is linked to no other line" : "its linked set of " + std::to_string(size[s]) + " lines";
    if (lines[i].curved)
      (*why)[i] = "driving: curved (its angle is not tied to its neighbours')";
    else if (by_set[i])
      (*why)[i] = size[s] == 1 ? "driving: it is linked to no other line through a vertex inside the sheet"
                               : "driving: the longest line of " + set + ", which no other driving line reaches";
    else if (d[i])
      (*why)[i] = "driving: the longest straight line";
    else if (driver[s] >= 0)
      (*why)[i] = "spring: straight, in " + set + " with the driving line " +
                  lines[static_cast<size_t>(driver[s])].id + " (linked lines fold as one mechanism)";
    else
      (*why)[i] = "spring: every line of " + set + " has a 0° target";
  }
  return d;
}

// Refuses a choice of driving lines that all have a 0° target: nothing
// would fold, and the proportional schedule would divide by 0.
void check_drive_targets(const FoldMesh& mesh, const std::vector<CreaseLine>& lines, const std::vector<bool>& d) {
  std::string zero;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!d[i]) continue;
    if (lines[i].target_deg != 0) return;
    zero += (zero.empty() ? "" : ", ") + lines[i].id;
  }
  throw Error(mesh.name, "--drive: every line it drives has a 0° target, so nothing would fold: " + zero);
}

}  // namespace

std::vector<bool> driving_lines(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                                const std::string& drive, std::vector<std::string>* why) {
  std::vector<bool> d(lines.size(), false);
  if (why) why->clear();
  if (drive == "free" || drive == "auto") {
    const std::vector<int> set_of = linked_line_sets(mesh, lines);
    d = auto_lines(lines, set_of, drive == "auto" ? why : nullptr);
    if (drive == "free") {
      DriveChoice c = free_drive(mesh, lines, d, set_of);
      if (why) *why = std::move(c.why);
      d = std::move(c.driving);
    }
  } else if (drive == "all") {
    d.assign(lines.size(), true);
  } else if (drive == "longest") {
    d = longest_lines(lines, false);
  } else {
    size_t start = 0;
    while (start <= drive.size()) {
      const size_t end = std::min(drive.find(',', start), drive.size());
      const std::string id = trimmed(drive.substr(start, end - start));
      start = end + 1;
      if (id.empty()) continue;
      bool found = false;
      for (size_t i = 0; i < lines.size(); ++i) {
        const std::vector<std::string>& pieces = lines[i].pieces;
        if (lines[i].id == id || lines[i].element == id ||
            std::find(pieces.begin(), pieces.end(), id) != pieces.end())
          d[i] = found = true;
      }
      if (!found) {
        std::string known;
        for (size_t i = 0; i < lines.size() && i < 8; ++i) known += (i ? ", " : "") + lines[i].id;
        if (lines.size() > 8) known += ", ...";
        throw Error(mesh.name, "--drive: no crease line \"" + id + "\" (lines: " + known + ")");
      }
    }
    bool any = false;
    for (bool b : d) any = any || b;
    if (!any) throw Error(mesh.name, "--drive: names no crease line");
  }
  check_drive_targets(mesh, lines, d);
  return d;
}

std::vector<bool> driving_edges(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                                const std::vector<bool>& line_driving, CreaseModel model) {
  std::vector<bool> d(static_cast<size_t>(mesh.E.rows()), model == CreaseModel::kRigid);
  for (size_t i = 0; i < lines.size(); ++i)
    if (line_driving[i])
      for (int e : lines[i].edges) d[static_cast<size_t>(e)] = true;
  return d;
}

FoldSchedule::FoldSchedule(const CreaseUnits& units, const std::vector<bool>& line_driving,
                           const FoldOptions& options)
    : m_schedule(options.schedule), m_step_deg(options.step_deg), m_max_angle_deg(options.max_angle_deg) {
  m_targets_deg.reserve(units.creases.size());
  for (const DrivenCrease& c : units.creases) {
    m_targets_deg.push_back(c.target_deg);
    if (c.line < 0 || line_driving[static_cast<size_t>(c.line)])
      m_drive_target = std::max(m_drive_target, std::abs(c.target_deg));
  }
  m_final_angle = std::min(m_drive_target, options.max_angle_deg);
  const double sub = splits_steps(options) ? options.sub_step_deg : options.step_deg;
  check_resource(kMaxSteps, m_final_angle / sub, "steps",
                 "folding to " + format_number(m_final_angle) + "° by " + format_number(sub) + "° a " +
                     (splits_steps(options) ? "sub-step" : "step"));
  // The smallest k with k · step >= final angle; the tiny slack keeps
  // 90 / 0.1 from becoming 901 steps through rounding.
  m_last_step = static_cast<int>(std::ceil(m_final_angle / options.step_deg - 1e-9));
  if (m_last_step < 0) m_last_step = 0;
  // Sub-steps: the multiples j · sub strictly between two steps' angles (by
  // more than the slack), then the step's own angle, which a multiple
  // within the slack of it gives way to.
  m_sub_angles = {0.0};
  m_step_ends = {0};
  for (int k = 1; k <= m_last_step; ++k) {
    const double from = angle(k - 1), to = angle(k);
    if (splits_steps(options))
      for (auto j = static_cast<long long>(std::floor(from / sub + 1e-9)) + 1;
           static_cast<double>(j) * sub < to - 1e-9 * sub; ++j)
        m_sub_angles.push_back(static_cast<double>(j) * sub);
    m_sub_angles.push_back(to);
    m_step_ends.push_back(static_cast<int>(m_sub_angles.size()) - 1);
  }
}

double FoldSchedule::angle(int step) const { return std::min(step * m_step_deg, m_final_angle); }

std::vector<double> FoldSchedule::crease_angles(int step) const { return crease_angles_at(angle(step)); }

std::vector<double> FoldSchedule::sub_crease_angles(int sub_step) const {
  return crease_angles_at(sub_angle(sub_step));
}

std::vector<double> FoldSchedule::crease_angles_at(double drive) const {
  std::vector<double> a;
  a.reserve(m_targets_deg.size());
  for (const double target : m_targets_deg) {
    const double mag = m_schedule == Schedule::kSame
                           ? std::min({drive, std::abs(target), m_max_angle_deg})
                           : std::min(std::abs(target) * drive / m_drive_target, m_max_angle_deg);
    a.push_back(target < 0 ? -mag : mag);
  }
  return a;
}

}  // namespace cf::fold
