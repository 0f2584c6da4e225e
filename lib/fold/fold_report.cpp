#include "fold/fold_report.h"

#include <nlohmann/json.hpp>

#include "util/error.h"
#include "util/number_format.h"

namespace cf::fold {
namespace {

using Json = nlohmann::json;

std::string quoted(const std::string& s) { return Json(s).dump(); }

// A one-line JSON object written key by key, numbers in shortest round-trip form.
class Object {
 public:
  Object& num(const char* key, double x) {
    start(key);
    append_number(m_s, x);
    return *this;
  }
  Object& integer(const char* key, long long x) {
    start(key);
    m_s += std::to_string(x);
    return *this;
  }
  Object& boolean(const char* key, bool b) {
    start(key);
    m_s += b ? "true" : "false";
    return *this;
  }
  Object& str(const char* key, const std::string& s) {
    start(key);
    m_s += quoted(s);
    return *this;
  }
  Object& raw(const char* key, const std::string& json) {
    start(key);
    m_s += json;
    return *this;
  }
  std::string text() const { return m_s + "}"; }

 private:
  std::string m_s = "{";
  bool m_first = true;
  void start(const char* key) {
    if (!m_first) m_s += ", ";
    m_first = false;
    m_s += quoted(key);
    m_s += ": ";
  }
};

std::string min_max(double max, double mean) { return Object().num("max", max).num("mean", mean).text(); }

std::string lines_json(const StepRecord& s) {
  std::string out = "[";
  for (size_t i = 0; i < s.lines.size(); ++i) {
    const LineFigures& l = s.lines[i];
    out += (i ? ", " : "") + Object()
                                 .str("id", i < s.line_ids.size() ? s.line_ids[i] : std::string())
                                 .num("scheduled_deg", l.scheduled_deg)
                                 .num("mean_deg", l.mean_deg)
                                 .num("min_deg", l.min_deg)
                                 .num("max_deg", l.max_deg)
                                 .num("within_1deg", l.within_1deg)
                                 .text();
  }
  return out + "]";
}

}  // namespace

StepRecord step_record(const StepResult& r, const std::vector<CreaseLine>& lines) {
  StepRecord s;
  s.lines = r.lines;
  for (const CreaseLine& l : lines) s.line_ids.push_back(l.id);
  s.vertex_error_percent = 100 * r.figures.vertex_error_mean;
  s.step = r.step;
  s.angle_deg = r.angle_deg;
  s.crease_error_max_deg = r.figures.crease_error_max_deg;
  s.crease_error_mean_deg = r.figures.crease_error_mean_deg;
  s.strain_max = r.figures.strain_max;
  s.strain_mean = r.figures.strain_mean;
  s.gap_max = r.figures.gap_max;
  s.energy_edge = r.energy.edge;
  s.energy_face = r.energy.face;
  s.iterations = r.iterations;
  s.factorizations = r.factorizations;
  s.converged = r.converged;
  s.seconds = r.seconds;
  return s;
}

const char* crease_model_name(CreaseModel m) { return m == CreaseModel::kRigid ? "rigid" : "hinged"; }
const char* schedule_name(Schedule s) { return s == Schedule::kSame ? "same" : "proportional"; }

std::string options_json(const FoldOptions& o) {
  return Object()
      .str("creases", crease_model_name(o.creases))
      .str("drive", o.drive)
      .str("schedule", schedule_name(o.schedule))
      .num("crease_weight", o.crease_weight)
      .num("drive_weight", o.drive_weight)
      .str("drive_hold", o.drive_mean ? "mean" : "edge")
      .num("step_deg", o.step_deg)
      .num("max_angle_deg", o.max_angle_deg)
      .num("prism_half_height", o.prism_half_height)
      .num("stretch_weight", o.stretch_weight)
      .num("continuation_stretch", o.creases == CreaseModel::kHinged ? o.continuation_stretch : 0)
      .num("face_weight", 1)
      .integer("iterations", o.max_iterations)
      .num("tolerance", o.tolerance)
      .num("max_strain", o.max_strain)
      .text();
}

std::string model_json(const FoldMesh& mesh, const FoldSequence& seq, const FoldOptions& o) {
  const CreaseUnits& u = seq.units();
  std::string anchors = "[";
  for (size_t i = 0; i < u.anchor_faces.size(); ++i) anchors += (i ? "," : "") + std::to_string(u.anchor_faces[i]);
  anchors += "]";
  const std::string constraint = Object()
                                     .integer("rigid_pairs", u.rigid_pairs)
                                     .integer("soft_hinges", u.soft_hinges)
                                     .num("soft_hinge_weight", o.stretch_weight)
                                     .integer("springs", u.springs)
                                     .num("spring_weight", o.crease_weight)
                                     .text();
  std::string lines = "[";
  for (size_t i = 0; i < seq.lines().size(); ++i) {
    const CreaseLine& l = seq.lines()[i];
    lines += (i ? ", " : "") + Object()
                                   .str("id", l.id)
                                   .integer("edges", static_cast<long long>(l.edges.size()))
                                   .num("length_mm", l.length_mm)
                                   .num("target_deg", l.target_deg)
                                   .boolean("driving", seq.line_driving()[i])
                                   .text();
  }
  lines += "]";
  const bool hinged = o.creases == CreaseModel::kHinged;
  const bool drive_hinges = hinged && o.drive_weight > 0;
  const std::string weights = Object()
                                  .num("stretch", o.stretch_weight)
                                  .num("bend", 1)
                                  .num("drive_hinge", drive_hinges ? o.drive_weight : 0)
                                  .num("spring_crease", hinged ? o.crease_weight : 0)
                                  .num("stiff_hinge", o.stretch_weight)
                                  .text();
  std::string model_text;
  if (!hinged)
    model_text =
        "rigid: every M/V crease is held at its scheduled angle (each edge's two faces one rigid unit; a face "
        "already in a pair gets a stiff_hinge instead)";
  else
    model_text =
        std::string("hinged: each driving crease edge is ") +
        (drive_hinges
             ? "a hinge between its two faces, the face term across it with its rest dihedral at the "
               "scheduled angle and weight drive_hinge" +
                   std::string(o.drive_mean ? " (drive_hold mean: a driving line's hinges aim beyond the "
                                              "schedule by what the line's length-weighted mean angle fell "
                                              "short of it at the last step, so its mean follows the "
                                              "schedule while the angle varies along the line)"
                                            : " (drive_hold edge: every hinge aims at the schedule)")
             : "held at its scheduled angle (its two faces one rigid unit)") +
        "; every other M/V crease is a spring, the face term across it with its rest dihedral at the crease's "
        "scheduled angle and weight spring_crease, far weaker than bending (1), so its angle settles where the "
        "sheet lets it; step 1 is solved first with the springs as stiff as the driving creases, which puts every "
        "crease on its drawn mountain/valley branch";
  return Object()
      .str("crease_model", crease_model_name(o.creases))
      .str("crease_model_text", model_text)
      .str("schedule", o.schedule == Schedule::kSame
                           ? "same: every crease at sign * min(d, |target|, max_angle), d the driving angle"
                           : "proportional: every crease at target * d / (largest driving |target|), capped at "
                             "max_angle (Origami Simulator's fold percent), d the driving angle")
      .raw("weights", weights)
      .raw("lines", lines)
      .str("energy",
           "PriMo coupled prisms: face (bending) term of weight 1 as regularisation plus the "
           "mid-surface edge (stretch) term of weight stretch_weight")
      .str("creases",
           drive_hinges
               ? "every face is its own prism; each M/V crease edge couples its two faces by the edge term "
                 "and a face term with the crease's rest dihedral (drive_hinge or spring_crease), so no crease "
                 "is a hard constraint"
               : "each driven (M/V) crease edge's two faces form one rigid unit, posed at +theta/2 and -theta/2 "
                 "about the edge (valley toward the front normal +z); a unit is one edge's pair only, so the free "
                 "triangles between two nearby creases remain separate prisms coupled elastically and a strip "
                 "between creases bends instead of freezing; a face already in another pair gets a soft hinge "
                 "(face term with the rest dihedral at the target, weight soft_hinge_weight) instead")
      .str("undriven",
           "U creases are free hinges (no face term across them, edge term kept); cuts are "
           "boundaries; "
           "facet and other interior edges are ordinary flat edges")
      .str("step_solve",
           std::string(hinged && o.continuation_stretch > 0 && o.continuation_stretch < o.stretch_weight
                           ? "each step is first solved with the stretch weight continuation_stretch on at most "
                             "half the iteration budget, its result kept if it lowers the real energy, then "
                             "polished with stretch_weight; "
                           : "") +
               "each solve first moves every unit by the motion it made over the last step (a linear predictor, "
               "kept only if it lowers the energy), then iterates from one fresh numeric factorisation, reused "
               "while a lagged iteration earns a quarter of the gain of a fresh one, in rounds of 2 iterations "
               "until a round gains less than tolerance times the energy that posing the step's angles cost")
      .raw("constraint", constraint)
      .integer("free_hinges", static_cast<long long>(u.free_hinges.size()))
      .integer("units", u.num_units)
      .raw("anchor_faces", anchors)
      .num("prism_half_height", seq.prism_half_height())
      .integer("vertices", mesh.V.rows())
      .integer("faces", mesh.F.rows())
      .integer("edges", mesh.E.rows())
      .integer("last_step", seq.last_step())
      .text();
}

std::string report_text(const FoldReport& r) {
  std::string out = "{\n";
  out += "  \"input\": " + quoted(r.input) + ",\n";
  out += "  \"options\": " + r.options_json + ",\n";
  out += "  \"model\": " + r.model_json + ",\n";
  out += "  \"status\": " + quoted(r.status) + ",\n";
  out += "  \"last_complete_step\": " +
         (r.steps.empty() ? std::string("null") : std::to_string(r.steps.back().step)) + ",\n";
  out += "  \"stopped_at\": " + (r.stopped_at >= 0 ? std::to_string(r.stopped_at) : std::string("null")) + ",\n";
  if (!r.message.empty()) out += "  \"message\": " + quoted(r.message) + ",\n";
  out += "  \"steps\": [";
  for (size_t i = 0; i < r.steps.size(); ++i) {
    const StepRecord& s = r.steps[i];
    out += i ? ",\n    " : "\n    ";
    out += Object()
               .integer("step", s.step)
               .num("angle_deg", s.angle_deg)
               .raw("crease_angle_error_deg", min_max(s.crease_error_max_deg, s.crease_error_mean_deg))
               .raw("strain", min_max(s.strain_max, s.strain_mean))
               .num("gap_max", s.gap_max)
               .num("average_vertex_error_percent", s.vertex_error_percent)
               .raw("lines", lines_json(s))
               .raw("energy", Object().num("edge", s.energy_edge).num("face", s.energy_face).text())
               .integer("iterations", s.iterations)
               .integer("factorizations", s.factorizations)
               .boolean("converged", s.converged)
               .num("seconds", s.seconds)
               .text();
  }
  out += r.steps.empty() ? "],\n" : "\n  ],\n";
  out +=
      "  \"run\": " + Object().integer("threads", r.threads).num("seconds_total", r.seconds_total).text() + "\n";
  out += "}\n";
  return out;
}

FoldReport parse_report(const std::string& text, const std::string& name) {
  FoldReport r;
  try {
    const Json j = Json::parse(text);
    r.input = j.at("input").get<std::string>();
    r.status = j.at("status").get<std::string>();
    for (const Json& s : j.at("steps")) {
      StepRecord t;
      t.step = s.at("step").get<int>();
      t.angle_deg = s.at("angle_deg").get<double>();
      t.crease_error_max_deg = s.at("crease_angle_error_deg").at("max").get<double>();
      t.crease_error_mean_deg = s.at("crease_angle_error_deg").at("mean").get<double>();
      t.strain_max = s.at("strain").at("max").get<double>();
      t.strain_mean = s.at("strain").at("mean").get<double>();
      t.gap_max = s.at("gap_max").get<double>();
      t.vertex_error_percent = s.at("average_vertex_error_percent").get<double>();
      for (const Json& l : s.at("lines")) {
        LineFigures f;
        f.scheduled_deg = l.at("scheduled_deg").get<double>();
        f.mean_deg = l.at("mean_deg").get<double>();
        f.min_deg = l.at("min_deg").get<double>();
        f.max_deg = l.at("max_deg").get<double>();
        f.within_1deg = l.at("within_1deg").get<double>();
        t.lines.push_back(f);
        t.line_ids.push_back(l.at("id").get<std::string>());
      }
      t.energy_edge = s.at("energy").at("edge").get<double>();
      t.energy_face = s.at("energy").at("face").get<double>();
      t.iterations = s.at("iterations").get<int>();
      t.factorizations = s.at("factorizations").get<int>();
      t.converged = s.at("converged").get<bool>();
      t.seconds = s.at("seconds").get<double>();
      r.steps.push_back(t);
    }
    r.seconds_total = j.at("run").at("seconds_total").get<double>();
  } catch (const Json::exception& e) {
    throw Error(name, std::string("not a report.json of curvefold-fold: ") + e.what());
  }
  return r;
}

}  // namespace cf::fold
