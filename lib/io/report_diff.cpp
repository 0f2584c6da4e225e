#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io/output_diff_kinds.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::io::detail {
namespace {

using nlohmann::json;

json parse(const std::filesystem::path& p) {
  try {
    return json::parse(read_file(p));
  } catch (const json::exception& e) {
    throw Error(p.string(), std::string("malformed JSON: ") + e.what());
  }
}

// What changes between identical runs (wall-clock times) or between machines
// (where the input lay) is not a regression.
bool skipped(const std::string& key) { return key == "seconds" || key == "run" || key == "input"; }

struct Walk {
  const DiffOptions& o;
  const std::string& name;
  DiffResult& r;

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

  void operator()(const std::string& path, const json& a, const json& b) {
    if (a.is_number() && b.is_number()) return number(path, a.get<double>(), b.get<double>());
    if (a.type() != b.type())
      return differ(path, std::string(a.type_name()) + " vs " + b.type_name());
    if (a.is_object()) {
      auto at = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
      for (const auto& [k, v] : a.items())
        if (!skipped(k) && !b.contains(k)) differ(at(k), "only in the first");
      for (const auto& [k, v] : b.items())
        if (!skipped(k) && !a.contains(k)) differ(at(k), "only in the second");
      for (const auto& [k, v] : a.items())
        if (!skipped(k) && b.contains(k)) (*this)(at(k), v, b[k]);
      return;
    }
    if (a.is_array()) {
      if (a.size() != b.size())
        return differ(path,
                      std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " entries");
      for (size_t i = 0; i < a.size(); ++i)
        (*this)(path + "[" + std::to_string(i) + "]", a[i], b[i]);
      return;
    }
    if (a != b) differ(path, a.dump() + " vs " + b.dump());
  }
};

}  // namespace

void diff_report(const std::filesystem::path& a, const std::filesystem::path& b,
                 const DiffOptions& o, const std::string& name, DiffResult& r) {
  const json A = parse(a), B = parse(b);
  Walk{o, name, r}("", A, B);
}

}  // namespace cf::io::detail
