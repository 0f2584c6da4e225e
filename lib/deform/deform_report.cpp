#include "deform/deform_report.h"

#include "io/json.h"

namespace cf::deform {

std::string deform_report_json(const DeformResult& r, const DeformReportInfo& info) {
  using Layout = io::JsonWriter::Layout;
  io::JsonWriter w;
  w.begin_object();
  w.key("mesh").string(info.mesh);
  w.key("vertices").integer(info.vertices);
  w.key("faces").integer(info.faces);
  w.key("fixed_faces").integer(r.roles.fixed_faces);
  w.key("handle_faces").integer(r.roles.handle_faces);
  w.key("prism_half_height").number(r.prism_half_height);
  w.key("bbox_diagonal").number(r.bbox_diagonal);
  w.key("setup_s").number(r.setup_s);
  w.key("total_s").number(info.total_s);
  w.key("solves").begin_array();
  for (const auto& solve : r.solves) {
    const auto& st = solve.stats;
    w.begin_object();
    w.key("fraction").number(solve.fraction);
    w.key("energy_start").number(st.energy_start);
    w.key("energy_end").number(st.energy_end);
    w.key("converged").boolean(st.converged);
    w.key("factorizations").integer(st.factorizations);
    w.key("iterations").begin_array();
    for (const auto& it : st.iterations) {
      // One line per iteration keeps the file short and greppable.
      w.begin_object(Layout::kInline);
      w.key("iteration").integer(it.iteration);
      if (it.restart) w.key("restart").boolean(true);
      w.key("energy").number(it.energy);
      w.key("lambda").number(it.lambda);
      w.key("halvings").integer(it.halvings);
      w.key("refactored").boolean(it.refactored);
      w.key("assembly_s").number(it.assembly_s);
      w.key("factorization_s").number(it.factorization_s);
      w.key("solve_s").number(it.solve_s);
      w.key("projection_s").number(it.projection_s);
      w.end_object();
    }
    w.end_array();
    w.end_object();
  }
  w.end_array();
  if (info.scramble_seed) {
    w.key("scramble").begin_object();
    w.key("seed").raw(std::to_string(*info.scramble_seed));  // all 64 bits
    w.key("max_deviation_aligned").number(r.max_deviation_aligned);
    w.key("max_deviation").number(r.max_deviation);
    w.key("max_deviation_aligned_relative")
        .number(r.bbox_diagonal > 0 ? r.max_deviation_aligned / r.bbox_diagonal : 0);
    w.end_object();
  }
  w.end_object();
  return w.text();
}

}  // namespace cf::deform
