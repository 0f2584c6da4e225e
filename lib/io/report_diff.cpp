#include <algorithm>
#include <cmath>

#include "io/json.h"
#include "io/output_diff_kinds.h"
#include "util/number_format.h"

namespace cf::io::detail {
namespace {

// What changes between identical runs (wall-clock times) or between machines
// (where the input lay) is not a regression.
bool never_compared(const std::string& key) { return key == "seconds" || key == "run" || key == "input"; }

struct Walk {
  const DiffOptions& o;
  const std::string& name;
  DiffResult& r;

  bool skipped(const std::string& key) const {
    return never_compared(key) ||
           std::find(o.ignored_keys.begin(), o.ignored_keys.end(), key) != o.ignored_keys.end();
  }

  void differ(const std::string& path, const std::string& what) {
    r.equal = false;
    r.findings.push_back(name + ": " + path + " " + what);
  }

  void number(const std::string& path, double a, double b) {
    const double d = std::abs(a - b);
    const double scale = std::max(std::abs(a), std::abs(b));
    r.figure.offer(scale > 0 ? d / scale : d, name + " " + path);
    if (!(d <= std::max(o.report_rel_tolerance * scale, o.report_abs_tolerance)))
      differ(path, format_number(a) + " vs " + format_number(b));
  }

  void operator()(const JsonValue& a, const JsonValue& b) {
    const std::string& path = a.path();
    if (a.is_number() && b.is_number()) return number(path, a.number(), b.number());
    if (a.type_name() != b.type_name()) return differ(path, a.type_name() + " vs " + b.type_name());
    if (a.is_object()) {
      for (const std::string& k : a.keys())
        if (!skipped(k) && !b.find(k)) differ(json_path(path, k), "only in the first");
      for (const std::string& k : b.keys())
        if (!skipped(k) && !a.find(k)) differ(json_path(path, k), "only in the second");
      for (const std::string& k : a.keys())
        if (!skipped(k))
          if (const auto bk = b.find(k)) (*this)(a.at(k), *bk);
      return;
    }
    if (a.is_array()) {
      if (a.size() != b.size())
        return differ(path, std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " entries");
      for (size_t i = 0; i < a.size(); ++i) (*this)(a[i], b[i]);
      return;
    }
    if (a.dump() != b.dump()) differ(path, a.dump() + " vs " + b.dump());
  }
};

}  // namespace

void diff_report(const std::filesystem::path& a, const std::filesystem::path& b, const DiffOptions& o,
                 const std::string& name, DiffResult& r) {
  Walk{o, name, r}(read_json(a), read_json(b));
}

}  // namespace cf::io::detail
