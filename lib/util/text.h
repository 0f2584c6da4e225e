#pragma once
// Small text functions for the readers (SVG attributes, CSS values, file
// extensions). ASCII only: the "C" locale's notion of space and case, so a
// user's locale never changes how a file is read.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cf {

/// True for ' ', '\t', '\n', '\v', '\f', '\r'.
bool is_space(char c);
/// `s` without leading and trailing spaces (a view into `s`).
std::string_view trim(std::string_view s);
/// True when `s` is empty or only spaces.
bool is_blank(std::string_view s);
/// `s` with ASCII letters in lower case.
std::string lowercase(std::string_view s);
/// The first `shown` names, then how many more: "a, b, c and 4 more". For
/// warnings that would otherwise flood a terminal.
std::string short_list(const std::vector<std::string>& names, size_t shown = 5);
/// Integers as sorted runs, "3-5, 9" with separator ", " (duplicates
/// once), for messages naming many steps or edges.
std::string index_ranges(std::vector<int> indices, std::string_view separator = ", ");
/// The 1-based line of byte `offset` of `text` (offsets past the end: the
/// last line), for errors that name where a file went wrong.
long line_at(std::string_view text, size_t offset);

}  // namespace cf
