#include "util/resource_limit.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "util/error.h"
#include "util/number_format.h"

namespace cf {
namespace {

std::string count(double x) {
  if (!std::isfinite(x)) return "infinitely many";
  char buf[32];
  std::snprintf(buf, sizeof buf, x < 1e6 ? "%.0f" : "%.3g", x);
  return buf;
}

}  // namespace

double ResourceLimit::value() const {
  if (const char* text = std::getenv(env)) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end != text && *end == '\0' && std::isfinite(v) && v > 0) return v;
  }
  return fallback;
}

void check_resource(const ResourceLimit& limit, double need, const std::string& unit, const std::string& request,
                    const std::string& file) {
  const double bound = limit.value();
  if (need <= bound) return;  // false for NaN
  const std::string what = request + " needs about " + count(need) + " " + unit + ", more than the limit of " +
                           count(bound) + " (raise it with " + limit.env + "=N)";
  if (file.empty()) throw Error(what);
  throw Error(file, what);
}

}  // namespace cf
