#pragma once
// Crease patterns given as FOLD (spec 1.1/1.2): one Line per edge. Flat
// states in 3-D (Origami Simulator writes x,0,z) are projected onto their
// plane; folded forms are refused.

#include <string>

#include "pattern/crease_pattern.h"
#include "pattern/read_pattern.h"

namespace cf::pattern {

/// Reads FOLD text; `name` is the file named in errors. Throws cf::Error
/// "name: what (JSON path)" for malformed files and for folded states.
CreasePattern read_fold_pattern(const std::string& text, const std::string& name, const PatternOptions& options);

}  // namespace cf::pattern
