#pragma once
// Bounds on what one request may cost (triangles, pixels, samples, steps),
// checked before the work starts so an absurd request ends in one line
// instead of hours of work or an out-of-memory kill. Each bound has a default
// and an environment variable that raises (or lowers) it.

#include <string>

namespace cf {

/// A named bound: the value of environment variable `env` when it holds a
/// positive number, else `fallback`.
struct ResourceLimit {
  const char* env;  ///< e.g. "CF_MAX_TRIANGLES"
  double fallback;  ///< the default bound
  /// The bound in force.
  double value() const;
};

/// Throws cf::Error "file: REQUEST needs about NEED UNIT, more than the limit
/// of LIMIT (raise it with ENV=N)" when `need` exceeds the limit (or is not
/// finite). `file` may be empty when no file is at fault.
void check_resource(const ResourceLimit& limit, double need, const std::string& unit, const std::string& request,
                    const std::string& file = "");

}  // namespace cf
