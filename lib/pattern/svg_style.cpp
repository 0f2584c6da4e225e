#include "pattern/svg_style.h"

#include <algorithm>
#include <cctype>

#include "util/text.h"

namespace cf::pattern {
namespace {

std::string without_comments(std::string_view css) {
  std::string out;
  for (size_t i = 0; i < css.size();) {
    if (css.compare(i, 2, "/*") == 0) {
      size_t e = css.find("*/", i + 2);
      i = e == std::string_view::npos ? css.size() : e + 2;
    } else if (css.compare(i, 4, "<!--") == 0) {
      i += 4;
    } else if (css.compare(i, 3, "-->") == 0) {
      i += 3;
    } else {
      out += css[i++];
    }
  }
  return out;
}

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
         static_cast<unsigned char>(c) >= 0x80;
}

// A compound selector "path.st0.st1#x"; false when it has anything else.
bool parse_selector(const std::string& sel, StyleRule& rule) {
  if (sel.empty()) return false;
  size_t p = 0;
  auto name = [&] {
    size_t b = p;
    while (p < sel.size() && name_char(sel[p])) ++p;
    return sel.substr(b, p - b);
  };
  if (sel[0] == '*') {
    ++p;
  } else if (name_char(sel[0])) {
    rule.type = name();
  }
  int ids = 0;
  while (p < sel.size()) {
    char c = sel[p++];
    std::string n = name();
    if (n.empty()) return false;
    if (c == '.')
      rule.classes.push_back(n);
    else if (c == '#')
      rule.id = n, ++ids;
    else
      return false;
  }
  rule.specificity = ids * 10000 + static_cast<int>(rule.classes.size()) * 100 + (rule.type.empty() ? 0 : 1);
  return true;
}

}  // namespace

Declarations parse_declarations(std::string_view text) {
  Declarations out;
  size_t p = 0;
  while (p < text.size()) {
    size_t e = text.find(';', p);
    if (e == std::string_view::npos) e = text.size();
    std::string_view decl = text.substr(p, e - p);
    size_t colon = decl.find(':');
    if (colon != std::string_view::npos) {
      std::string prop = lowercase(trim(decl.substr(0, colon)));
      std::string value(trim(decl.substr(colon + 1)));
      // Priority is not modelled; "!important" only must not spoil the value.
      if (auto bang = value.find("!important"); bang != std::string::npos)
        value = std::string(trim(std::string_view(value).substr(0, bang)));
      if (!prop.empty()) out[prop] = value;
    }
    p = e + 1;
  }
  return out;
}

void StyleSheet::add(std::string_view text) {
  const std::string css = without_comments(text);
  size_t p = 0;
  while (p < css.size()) {
    size_t open = css.find('{', p);
    size_t semi = css.find(';', p);
    if (open == std::string::npos) break;
    std::string prelude(trim(std::string_view(css).substr(p, open - p)));
    if (prelude.starts_with('@') && semi < open) {  // @import ...; @charset ...;
      p = semi + 1;
      continue;
    }
    // Find the matching brace (at-rule blocks nest).
    int depth = 0;
    size_t close = open;
    for (; close < css.size(); ++close) {
      if (css[close] == '{') ++depth;
      if (css[close] == '}' && --depth == 0) break;
    }
    std::string body = css.substr(open + 1, std::min(close, css.size()) - open - 1);
    p = close + 1;
    if (prelude.starts_with('@')) {
      skipped.push_back(prelude);
      continue;
    }
    Declarations decls = parse_declarations(body);
    size_t b = 0;
    while (b <= prelude.size()) {
      size_t e = prelude.find(',', b);
      if (e == std::string::npos) e = prelude.size();
      std::string sel(trim(std::string_view(prelude).substr(b, e - b)));
      StyleRule rule;
      if (parse_selector(sel, rule)) {
        rule.order = static_cast<int>(rules.size());
        rule.declarations = decls;
        rules.push_back(std::move(rule));
      } else if (!sel.empty()) {
        skipped.push_back(sel);
      }
      b = e + 1;
    }
  }
}

Declarations StyleSheet::matching(std::string_view type, std::string_view id,
                                  const std::vector<std::string>& classes) const {
  std::vector<const StyleRule*> hits;
  for (const auto& r : rules) {
    if (!r.type.empty() && r.type != type) continue;
    if (!r.id.empty() && r.id != id) continue;
    bool all = std::all_of(r.classes.begin(), r.classes.end(), [&](const std::string& c) {
      return std::find(classes.begin(), classes.end(), c) != classes.end();
    });
    if (all) hits.push_back(&r);
  }
  std::stable_sort(hits.begin(), hits.end(), [](const StyleRule* a, const StyleRule* b) {
    return a->specificity != b->specificity ? a->specificity < b->specificity : a->order < b->order;
  });
  Declarations out;
  for (const StyleRule* r : hits)
    for (const auto& [k, v] : r->declarations) out[k] = v;
  return out;
}

}  // namespace cf::pattern
