#include "util/number_format.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace cf {

void append_number(std::string& out, double x) {
  if (x == 0.0) x = 0.0;  // folds -0 into 0 so mirrored runs give equal bytes
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

std::string format_number(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

std::string format_significant(double x, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

}  // namespace cf
