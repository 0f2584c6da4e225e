#include <cmath>
#include <cstring>
#include <string>

#include "io/exr_image.h"
#include "io/output_diff_kinds.h"
#include "util/number_format.h"

namespace cf::io::detail {
namespace {

std::string window_text(const ExrWindow& w) {
  return "[" + std::to_string(w.x0) + "," + std::to_string(w.y0) + "]-[" + std::to_string(w.x1) + "," +
         std::to_string(w.y1) + ")";
}

}  // namespace

void diff_exr(const std::filesystem::path& a, const std::filesystem::path& b, const DiffOptions& o,
              const std::string& name, DiffResult& r) {
  const ExrImage A = read_exr(a), B = read_exr(b);
  auto differ = [&](const std::string& what) {
    r.equal = false;
    r.findings.push_back(name + ": " + what);
  };
  if (!(A.display_window == B.display_window))
    differ("display window " + window_text(A.display_window) + " vs " + window_text(B.display_window));
  if (!(A.data_window == B.data_window))
    return differ("data window " + window_text(A.data_window) + " vs " + window_text(B.data_window));
  const int w = A.data_window.width();
  for (const ExrChannel& ca : A.channels) {
    const ExrChannel* cb = B.channel(ca.name);
    if (!cb) {
      differ("channel " + ca.name + " only in the first");
      continue;
    }
    if (ca.half != cb->half)
      differ("channel " + ca.name + " is " + (ca.half ? "half" : "float") + " vs " +
             (cb->half ? "half" : "float"));
    if (std::memcmp(ca.values.data(), cb->values.data(), ca.values.size() * sizeof(float)) == 0) {
      r.pixel.offer(0, name + " " + ca.name);
      continue;
    }
    double max = 0, sum2 = 0;
    size_t worst = 0;
    for (size_t i = 0; i < ca.values.size(); ++i) {
      const double d = std::abs(static_cast<double>(ca.values[i]) - cb->values[i]);
      // NaN on one side only is the largest difference; NaN on both is equal.
      const bool both_nan = std::isnan(ca.values[i]) && std::isnan(cb->values[i]);
      const double e = both_nan ? 0 : (std::isnan(d) ? INFINITY : d);
      sum2 += e * e;
      if (e > max) {
        max = e;
        worst = i;
      }
    }
    const double rmse = std::sqrt(sum2 / static_cast<double>(ca.values.size()));
    const int x = A.data_window.x0 + static_cast<int>(worst % w),
              y = A.data_window.y0 + static_cast<int>(worst / w);
    const std::string at = "channel " + ca.name + " pixel " + std::to_string(x) + "," + std::to_string(y);
    r.pixel.offer(max, name + " " + at);
    if (!(max <= o.pixel_tolerance) || !(rmse <= o.pixel_rmse_tolerance))
      differ(at + " differs by " + format_number(max) + ", RMSE " + format_number(rmse) + " (tolerances " +
             format_number(o.pixel_tolerance) + ", RMSE " + format_number(o.pixel_rmse_tolerance) + ")");
  }
  for (const ExrChannel& cb : B.channels)
    if (!A.channel(cb.name)) differ("channel " + cb.name + " only in the second");
}

}  // namespace cf::io::detail
