#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::app {
namespace {

namespace fs = std::filesystem;

std::string bound(double x) {
  if (x == std::numeric_limits<double>::infinity()) return "inf";
  return format_number(x);
}

std::string got(const std::string& value) { return ", got \"" + value + "\""; }

bool parse_double(const std::string& s, double& x) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(x);
}

CLI::Validator number_check(const std::string& what, double lo, double hi, bool open_lo) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        double x = 0;
        if (!parse_double(value, x) || x < lo || x > hi || (open_lo && x == lo))
          return "must be " + what + got(value);
        return "";
      },
      "");
}

std::string with_unit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " " + unit;
}

}  // namespace

CLI::Validator number_in(double lo, double hi, const std::string& unit) {
  return number_check(with_unit("a number in [" + bound(lo) + ", " + bound(hi) + "]", unit), lo, hi, false);
}

CLI::Validator number_in_open_closed(double lo, double hi, const std::string& unit) {
  return number_check(with_unit("a number in (" + bound(lo) + ", " + bound(hi) + "]", unit), lo, hi, true);
}

CLI::Validator positive(const std::string& unit) {
  return number_check(with_unit("a positive number", unit), 0, std::numeric_limits<double>::max(), true);
}

CLI::Validator non_negative(const std::string& unit) {
  return number_check(with_unit("a number >= 0", unit), 0, std::numeric_limits<double>::max(), false);
}

CLI::Validator integer_in(long long lo, long long hi) {
  return CLI::Validator(
      [=](std::string& value) -> std::string {
        long long x = 0;
        const auto r = std::from_chars(value.data(), value.data() + value.size(), x);
        if (r.ec != std::errc() || r.ptr != value.data() + value.size() || x < lo || x > hi)
          return "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + got(value);
        return "";
      },
      "");
}

CLI::Validator existing_file() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::error_code ec;
        const auto st = fs::status(value, ec);
        if (!fs::exists(st)) throw Error(value, "cannot read: no such file");
        if (fs::is_directory(st)) throw Error(value, "cannot read: is a directory");
        return "";
      },
      "");
}

CLI::Validator writable_file() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        check_writable(value);
        return "";
      },
      "");
}

CLI::Validator output_folder() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::error_code ec;
        fs::path p = value;
        if (fs::is_directory(p, ec)) return "";
        if (fs::exists(p, ec)) throw Error(value, "cannot write: is not a folder");
        // The nearest existing ancestor must be a folder (the rest is created).
        for (p = fs::absolute(p, ec).parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
        }
        if (!p.empty() && !fs::is_directory(p, ec))
          throw Error(value, "cannot write: " + p.string() + " is not a folder");
        return "";
      },
      "");
}

}  // namespace cf::app
