#pragma once
// Numbers in text outputs (OBJ, FOLD, JSON reports): shortest text that reads
// back to the same double, independent of locale, so equal results give equal
// bytes and round trips are exact; and figures in messages, rounded to a
// number of significant digits.

#include <string>

namespace cf {

/// Shortest round-trip decimal form of x ("0.1", "1e-09", "-0"→"0").
std::string format_number(double x);
/// Appends format_number(x) to out (no allocation per call in hot writers).
void append_number(std::string& out, double x);
/// x to `digits` significant digits for messages and summaries ("0.0153",
/// "1.32", "90", "1e-05"): a figure to read, not to read back.
std::string format_significant(double x, int digits);

}  // namespace cf
