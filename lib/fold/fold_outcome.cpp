#include "fold/fold_outcome.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/number_format.h"
#include "util/text.h"

namespace cf::fold {
namespace {

// A hold offset this large nears its 90° reach (kAimReach, mean_hold.cpp).
constexpr double kSaturatedOffsetDeg = 60;

std::string sig(double x, int digits = 3) { return format_significant(x, digits); }

// Degrees to 0.1.
std::string deg(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", std::abs(x) < 0.05 ? 0.0 : x);
  return std::string(buf) + "°";
}

std::string percent(double fraction) { return sig(100 * fraction) + "%"; }

// How far a line's mean is short of its schedule along the schedule's sign
// (negative: past it).
double behind_deg(const LineFigures& f) {
  return f.scheduled_deg >= 0 ? f.scheduled_deg - f.mean_deg : f.mean_deg - f.scheduled_deg;
}

// Why a driving line is behind, from what its hold did on the last step.
std::string lag_reason(const LineFigures& f, bool converged) {
  if (f.hold_backed_off) return ": held back, holding it would stretch the paper";
  if (std::abs(f.hold_offset_deg) >= kSaturatedOffsetDeg)
    return ": its hinges aim " + deg(std::abs(f.hold_offset_deg)) + " past it (at most 90°) and the sheet resists";
  if (!converged) return ": the step ended unconverged";
  return "";
}

std::string strain_line(const FoldReport& report, const OutcomeBars& bars) {
  const StepRecord& last = report.steps.back();
  std::string s = "step " + std::to_string(last.step) + " (" + sig(last.angle_deg, 4) + "°): strain max " +
                  percent(last.strain_max) + ", mean " + percent(last.strain_mean) + " (paper: under " +
                  percent(bars.strain_max) + " and " + percent(bars.strain_mean) + "), average vertex error " +
                  sig(last.vertex_error_percent) + "%";
  const auto over = [&](const StepRecord& r) {
    return r.strain_max > bars.strain_max || r.strain_mean > bars.strain_mean;
  };
  if (over(last)) {
    const auto first = std::find_if(report.steps.begin(), report.steps.end(), over);
    s += "; over the bar since step " + std::to_string(first->step) + " (" + sig(first->angle_deg, 4) +
         "°): the paper stretches";
  }
  return s;
}

// The driving lines' median lag, the most behind, and those past the bar.
std::string driving_line(const StepRecord& last, const std::vector<CreaseLine>& lines,
                         const std::vector<bool>& driving, const OutcomeBars& bars) {
  std::vector<double> behind;
  std::vector<std::string> lagging;
  size_t worst = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!driving[i]) continue;
    const double b = behind_deg(last.lines[i]);
    behind.push_back(b);
    if (worst == lines.size() || b > behind_deg(last.lines[worst])) worst = i;
    if (b > bars.behind_deg)
      lagging.push_back(lines[i].id + " (" + deg(last.lines[i].mean_deg) + " of " +
                        deg(last.lines[i].scheduled_deg) + lag_reason(last.lines[i], last.converged) + ")");
  }
  if (behind.empty()) return "no driving line";
  std::vector<double> sorted = behind;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  std::string s = std::to_string(n) + " driving line(s): median " + deg(median) + " behind their schedule";
  if (lagging.empty()) return s + ", most " + lines[worst].id + " " + deg(behind_deg(last.lines[worst]));
  return s + "; " + std::to_string(lagging.size()) + " more than " + deg(bars.behind_deg) +
         " behind (mean of scheduled): " + short_list(lagging, bars.named);
}

}  // namespace

std::vector<std::string> fold_outcome_lines(const FoldReport& report, const std::vector<CreaseLine>& lines,
                                            const std::vector<bool>& driving, const OutcomeBars& bars) {
  if (report.steps.empty()) return {};
  const StepRecord& last = report.steps.back();
  std::vector<std::string> out = {strain_line(report, bars), driving_line(last, lines, driving, bars)};

  std::vector<std::string> off, wrong;
  size_t springs = 0;
  for (size_t i = 0; i < lines.size() && i < last.lines.size(); ++i) {
    const LineFigures& f = last.lines[i];
    const std::string fig = lines[i].id + " (" + deg(f.mean_deg) + " of " + deg(f.scheduled_deg) + ")";
    if (f.scheduled_deg != 0 && f.mean_deg * f.scheduled_deg < 0 && std::abs(f.mean_deg) > bars.wrong_way_deg)
      wrong.push_back(fig);
    else if (!driving[i] && std::abs(f.scheduled_deg - f.mean_deg) > bars.behind_deg)
      off.push_back(fig);
    springs += driving[i] ? 0 : 1;
  }
  if (!off.empty())
    out.push_back(std::to_string(off.size()) + " of " + std::to_string(springs) +
                  " other crease line(s) more than " + deg(bars.behind_deg) +
                  " off their schedule (mean of scheduled): " + short_list(off, bars.named));
  out.push_back(wrong.empty() ? "no crease line folded the wrong way"
                              : std::to_string(wrong.size()) +
                                    " crease line(s) folded the wrong way (mountain as valley or valley as "
                                    "mountain, mean of scheduled): " +
                                    short_list(wrong, bars.named));
  if (bars.max_angle_deg > 0) {
    std::vector<std::string> capped;
    double largest = 0;
    for (const auto& l : lines)
      if (std::abs(l.target_deg) > bars.max_angle_deg + 1e-9) {
        capped.push_back(l.id);
        largest = std::max(largest, std::abs(l.target_deg));
      }
    const std::string beyond = "target(s) up to " + sig(largest, 4) + "° pass --max-angle " +
                               sig(bars.max_angle_deg, 4) + "°, where the fold ends (a larger one folds further)";
    if (capped.size() == lines.size())
      out.push_back("every crease line's " + beyond);
    else if (!capped.empty())
      out.push_back(std::to_string(capped.size()) + " crease line(s)' " + beyond + ": " +
                    short_list(capped, bars.named));
  }
  // Of the steps solved: step 0 is the flat sheet.
  std::vector<int> unconverged;
  size_t solved = 0;
  for (const auto& r : report.steps) {
    if (r.step == 0) continue;
    ++solved;
    if (!r.converged) unconverged.push_back(r.step);
  }
  out.push_back(unconverged.empty()
                    ? "every step converged"
                    : std::to_string(unconverged.size()) + " of " + std::to_string(solved) +
                          " steps stopped at the iteration cap unconverged (" + index_ranges(unconverged) +
                          "): their figures are where the solve stopped");
  return out;
}

}  // namespace cf::fold
