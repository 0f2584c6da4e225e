#pragma once
// A small curved crease pattern saved as FOLD, for the end-to-end fold
// tests: a 60 mm square whose quarter circle valley (R 40 mm about the
// corner (0, 0), `n` straight edges, 150°) runs from the bottom edge to the
// left edge.

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>

namespace cf::test {

inline std::string quarter_circle_fold(int n) {
  std::ostringstream v;
  v << std::setprecision(17) << "[0,0],[40,0],[60,0],[60,60],[0,60],[0,40]";
  for (int k = 1; k < n; ++k) {
    const double t = std::numbers::pi / 2 * k / n;
    v << ",[" << 40 * std::cos(t) << "," << 40 * std::sin(t) << "]";
  }
  std::string e = "[0,1],[1,2],[2,3],[3,4],[4,5],[5,0]", a = "\"B\",\"B\",\"B\",\"B\",\"B\",\"B\"",
              f = "0,0,0,0,0,0";
  for (int k = 0; k < n; ++k) {
    const int p = k == 0 ? 1 : 5 + k, q = k == n - 1 ? 5 : 6 + k;
    e += ",[" + std::to_string(p) + "," + std::to_string(q) + "]";
    a += ",\"V\"";
    f += ",150";
  }
  return "{\"file_spec\":1.1,\"frame_classes\":[\"creasePattern\"],\"frame_unit\":\"mm\",\"vertices_coords\":[" +
         v.str() + "],\"edges_vertices\":[" + e + "],\"edges_assignment\":[" + a + "],\"edges_foldAngle\":[" + f +
         "]}";
}

}  // namespace cf::test
