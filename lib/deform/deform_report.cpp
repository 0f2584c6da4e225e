#include "deform/deform_report.h"

#include "util/number_format.h"

namespace cf::deform {
namespace {

// Written by hand rather than through a JSON library so that numbers go
// through format_number (shortest round trip) and keys keep this order.
class Object {
 public:
  explicit Object(std::string& out, const std::string& indent) : m_out(out), m_indent(indent) { m_out += "{"; }
  std::string& key(const std::string& k) {
    m_out += m_first ? "\n" : ",\n";
    m_first = false;
    m_out += m_indent + "  \"" + k + "\": ";
    return m_out;
  }
  void number(const std::string& k, double x) { append_number(key(k), x); }
  void integer(const std::string& k, long long x) { key(k) += std::to_string(x); }
  void boolean(const std::string& k, bool b) { key(k) += b ? "true" : "false"; }
  void string(const std::string& k, const std::string& s) {
    std::string& o = key(k);
    o += '"';
    for (char c : s) {
      if (c == '"' || c == '\\') o += '\\', o += c;
      else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
      else o += c;
    }
    o += '"';
  }
  void close() { m_out += "\n" + m_indent + "}"; }

 private:
  std::string& m_out;
  std::string m_indent;
  bool m_first = true;
};

}  // namespace

std::string deform_report_json(const DeformResult& r, const DeformReportInfo& info) {
  std::string o;
  Object top(o, "");
  top.string("mesh", info.mesh);
  top.integer("vertices", info.vertices);
  top.integer("faces", info.faces);
  top.integer("fixed_faces", r.roles.fixed_faces);
  top.integer("handle_faces", r.roles.handle_faces);
  top.number("prism_half_height", r.prism_half_height);
  top.number("bbox_diagonal", r.bbox_diagonal);
  top.number("setup_s", r.setup_s);
  top.number("total_s", info.total_s);
  top.key("solves") += "[";
  for (size_t s = 0; s < r.solves.size(); ++s) {
    const auto& st = r.solves[s].stats;
    o += s ? ",\n    " : "\n    ";
    Object so(o, "    ");
    so.number("fraction", r.solves[s].fraction);
    so.number("energy_start", st.energy_start);
    so.number("energy_end", st.energy_end);
    so.boolean("converged", st.converged);
    so.integer("factorizations", st.factorizations);
    so.key("iterations") += "[";
    for (size_t i = 0; i < st.iterations.size(); ++i) {
      const auto& it = st.iterations[i];
      o += i ? ",\n        " : "\n        ";
      // One line per iteration keeps the file short and greppable.
      o += "{\"iteration\": " + std::to_string(it.iteration) + ", \"energy\": " + format_number(it.energy) +
           ", \"lambda\": " + format_number(it.lambda) + ", \"halvings\": " + std::to_string(it.halvings) +
           ", \"refactored\": " + (it.refactored ? "true" : "false") +
           ", \"assembly_s\": " + format_number(it.assembly_s) +
           ", \"factorization_s\": " + format_number(it.factorization_s) +
           ", \"solve_s\": " + format_number(it.solve_s) + ", \"projection_s\": " + format_number(it.projection_s) +
           "}";
    }
    o += st.iterations.empty() ? "]" : "\n      ]";
    so.close();
  }
  o += r.solves.empty() ? "]" : "\n  ]";
  if (info.scramble_seed) {
    Object sc(top.key("scramble"), "  ");
    sc.key("seed") += std::to_string(*info.scramble_seed);
    sc.number("max_deviation_aligned", r.max_deviation_aligned);
    sc.number("max_deviation", r.max_deviation);
    sc.number("max_deviation_aligned_relative",
              r.bbox_diagonal > 0 ? r.max_deviation_aligned / r.bbox_diagonal : 0);
    sc.close();
  }
  top.close();
  o += "\n";
  return o;
}

}  // namespace cf::deform
