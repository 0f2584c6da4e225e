#pragma once
// The little CSS an SVG crease pattern needs: declaration lists (inline
// style="" and rule bodies) and <style> sheets of simple selectors — type,
// .class, #id, *, compounds of these and comma lists, as Illustrator and
// Inkscape write them. Rules with combinators or pseudo-classes are skipped
// (and reported) rather than guessed at.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace cf::pattern {

/// property (lower case) -> value (trimmed), later declarations winning.
using Declarations = std::map<std::string, std::string>;

/// Parses "a: b; c: d".
Declarations parse_declarations(std::string_view text);

/// One selector of a rule with its specificity and position, for the cascade.
struct StyleRule {
  std::string type;                  ///< element name, empty for any
  std::string id;                    ///< empty for any
  std::vector<std::string> classes;  ///< all must be present
  int specificity = 0;               ///< ids * 10000 + classes * 100 + type
  int order = 0;                     ///< source order across all sheets
  Declarations declarations;
};

struct StyleSheet {
  std::vector<StyleRule> rules;
  /// Selectors that were not understood, for a warning.
  std::vector<std::string> skipped;

  /// Adds the rules of one <style> element's text.
  void add(std::string_view css);
  /// The declarations of matching rules, lowest priority first applied, so
  /// the result holds the winner for each property.
  Declarations matching(std::string_view type, std::string_view id, const std::vector<std::string>& classes) const;
};

}  // namespace cf::pattern
