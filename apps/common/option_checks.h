#pragma once
// CLI11 checks shared by the tools, so every option is refused in the same
// words: "--OPTION: must be WHAT, got "VALUE"", or "FILE: cannot read: why"
// and "FILE: cannot write: why" for files (thrown as cf::Error, which the
// app frame prints as is).
// Numbers must be finite: "nan" and "inf" are refused everywhere.

#include <CLI/CLI.hpp>
#include <string>

namespace cf::app {

/// A finite number in [lo, hi] (`unit` appended to the message, e.g. "mm").
CLI::Validator number_in(double lo, double hi, const std::string& unit = "");
/// A finite number in (lo, hi].
CLI::Validator number_in_open_closed(double lo, double hi, const std::string& unit = "");
/// A finite number > 0.
CLI::Validator positive(const std::string& unit = "");
/// A finite number >= 0.
CLI::Validator non_negative(const std::string& unit = "");
/// A whole number in [lo, hi].
CLI::Validator integer_in(long long lo, long long hi);
/// An existing regular file (not a folder).
CLI::Validator existing_file();
/// A file that can be written: its folder exists and takes new files.
CLI::Validator writable_file();
/// A folder that exists or can be created (its nearest existing parent is a folder).
CLI::Validator output_folder();

}  // namespace cf::app
