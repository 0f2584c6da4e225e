#include "fold/fold_report.h"

#include "io/json.h"
#include "util/error.h"

namespace cf::fold {
namespace {

using io::JsonWriter;
constexpr JsonWriter::Layout kInline = JsonWriter::Layout::kInline;

// A one-line JSON object written key by key through the JSON layer.
class Object {
 public:
  Object() { m_w.begin_object(kInline); }
  Object& num(const char* key, double x) {
    m_w.key(key).number(x);
    return *this;
  }
  Object& integer(const char* key, long long x) {
    m_w.key(key).integer(x);
    return *this;
  }
  Object& boolean(const char* key, bool b) {
    m_w.key(key).boolean(b);
    return *this;
  }
  Object& str(const char* key, const std::string& s) {
    m_w.key(key).string(s);
    return *this;
  }
  Object& raw(const char* key, const std::string& json) {
    m_w.key(key).raw(json);
    return *this;
  }
  std::string text() {
    m_w.end_object();
    return m_w.value_text();
  }

 private:
  JsonWriter m_w;
};

// An inline array of already written JSON values.
std::string array_of(const std::vector<std::string>& values) {
  JsonWriter w;
  w.begin_array(kInline);
  for (const std::string& v : values) w.raw(v);
  w.end_array();
  return w.value_text();
}

std::string min_max(double max, double mean) { return Object().num("max", max).num("mean", mean).text(); }

std::string lines_json(const StepRecord& s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.lines.size(); ++i) {
    const LineFigures& l = s.lines[i];
    out.push_back(Object()
                      .str("id", i < s.line_ids.size() ? s.line_ids[i] : std::string())
                      .num("scheduled_deg", l.scheduled_deg)
                      .num("mean_deg", l.mean_deg)
                      .num("min_deg", l.min_deg)
                      .num("max_deg", l.max_deg)
                      .num("within_1deg", l.within_1deg)
                      .num("hold_offset_deg", l.hold_offset_deg)
                      .boolean("hold_backed_off", l.hold_backed_off)
                      .text());
  }
  return array_of(out);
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
  s.sub_steps = r.sub_steps;
  s.iterations = r.iterations;
  s.factorizations = r.factorizations;
  s.converged = r.converged;
  s.seconds = r.seconds;
  return s;
}

namespace {

const char* crease_model_name(CreaseModel m) { return m == CreaseModel::kRigid ? "rigid" : "hinged"; }
const char* schedule_name(Schedule s) { return s == Schedule::kSame ? "same" : "proportional"; }

}  // namespace

std::string options_json(const FoldOptions& o) {
  Object j;
  j.str("creases", crease_model_name(o.creases))
      .str("drive", o.drive)
      .str("schedule", schedule_name(o.schedule))
      .num("crease_weight", o.crease_weight)
      .num("drive_weight", o.drive_weight)
      .str("drive_hold", o.drive_mean ? "mean" : "edge")
      .num("hold_strain", o.hold_strain)
      .boolean("hold_lag", o.hold_lag)
      .num("strain_bar", o.strain_bar)
      .num("step_deg", o.step_deg);
  // Only a sub-step that splits steps: any other solves each step whole, as before sub-steps existed.
  if (splits_steps(o)) j.num("sub_step_deg", o.sub_step_deg);
  return j.num("max_angle_deg", o.max_angle_deg)
      .num("edge_limit_deg", o.edge_limit_deg)
      .num("prism_half_height", o.prism_half_height)
      .num("stretch_weight", o.stretch_weight)
      .num("continuation_stretch", o.creases == CreaseModel::kHinged ? o.continuation_stretch : 0)
      .num("face_weight", 1)
      .integer("iterations", o.max_iterations)
      .num("tolerance", o.tolerance)
      .num("max_strain", o.max_strain)
      .text();
}

// The model text of FoldOptions::strain_bar's lag (FoldOptions::hold_lag).
constexpr const char* kBarLagText =
    "; hold_lag: it aims no further than the mean it reached in the last step plus this step's advance, "
    "lowered by half the advance after each round its projection stays beyond 3/4 of the bar; a line so "
    "strained when a step starts, or more than a step behind its schedule with its "
    "projection beyond 1/2 of the bar (judged by the bar alone), starts the step backed off so, and a line "
    "more than a step behind "
    "below that catches up, its offset rising by at most the step's advance a step)";

namespace {

// The model text of the driving hinges' hold (FoldOptions::drive_mean, and
// its back-off: strain_bar, hold_strain, hold_lag), in parentheses.
std::string hold_text(const FoldOptions& o) {
  if (!o.drive_mean) return " (drive_hold edge: every hinge aims at the schedule)";
  const std::string mean =
      " (drive_hold mean: a driving line's hinges aim beyond the schedule by "
      "an offset, raised within each step by what the line's length-weighted "
      "mean angle falls short of the schedule, so its mean follows the "
      "schedule while the angle varies along the line; the aim |schedule| + "
      "offset stays within 0 and 90 degrees past the line's measured mean, "
      "at most 180 (a hinge pulls hardest 90 degrees ahead; edges past edge_limit "
      "are capped as before)";
  if (o.strain_bar > 0)
    return mean +
           "; a line whose raise left more stretch (sum of L0 strain^2 over the "
           "edges of the faces beside its hinges) than before the raise, with the "
           "peak strain there, projected to the schedule's end at the rate it grew "
           "since the step before last, beyond 3/4 of strain_bar" +
           std::string(o.hold_strain > 0 ? " (or, for a line within a step of its schedule, with an edge "
                                           "there strained beyond hold_strain)"
                                         : "") +
           ", goes back to the "
           "offset it held at the end of the last step and gets no more raises that "
           "step (hold_backed_off)" +
           (o.hold_lag ? kBarLagText : ")");
  if (o.hold_strain > 0)
    return mean +
           "; a line whose raise left more stretch (sum of L0 strain^2 over the "
           "edges of the faces beside its hinges) than before the raise, with an "
           "edge there strained beyond hold_strain, goes back to the offset it "
           "held at the end of the last step and gets no more raises that step "
           "(hold_backed_off), so it lags where the sheet would stretch and still "
           "follows where it only bends" +
           (o.hold_lag ? "; hold_lag: it aims no further than the mean it "
                         "reached in the last step plus this step's advance, "
                         "lowered by half the advance after each round its "
                         "neighbourhood is still strained beyond hold_strain, "
                         "and a line strained beyond it when a step starts "
                         "starts the step backed off so)"
                       : ")");
  return mean + "; hold_strain 0: raised whatever the stretch)";
}

}  // namespace

std::string model_json(const FoldMesh& mesh, const FoldSequence& seq, const FoldOptions& o) {
  const CreaseUnits& u = seq.units();
  std::vector<std::string> anchor_list;
  for (const int f : u.anchor_faces) anchor_list.push_back(std::to_string(f));
  const std::string anchors = array_of(anchor_list);
  const std::string constraint = Object()
                                     .integer("rigid_pairs", u.rigid_pairs)
                                     .integer("soft_hinges", u.soft_hinges)
                                     .num("soft_hinge_weight", o.stretch_weight)
                                     .integer("springs", u.springs)
                                     .num("spring_weight", o.crease_weight)
                                     .text();
  std::vector<std::string> line_list;
  for (size_t i = 0; i < seq.lines().size(); ++i) {
    const CreaseLine& l = seq.lines()[i];
    Object line;
    line.str("id", l.id)
        .integer("edges", static_cast<long long>(l.edges.size()))
        .num("length_mm", l.length_mm)
        .num("target_deg", l.target_deg)
        .boolean("driving", seq.line_driving()[i]);
    if (i < seq.line_drive_reasons().size()) line.str("drive_reason", seq.line_drive_reasons()[i]);
    line_list.push_back(line.text());
  }
  const std::string lines = array_of(line_list);
  const bool hinged = o.creases == CreaseModel::kHinged;
  const bool drive_hinges = hinged && o.drive_weight > 0;
  const std::string weights = Object()
                                  .num("stretch", o.stretch_weight)
                                  .num("bend", 1)
                                  .num("drive_hinge", drive_hinges ? o.drive_weight : 0)
                                  .num("spring_crease", hinged ? o.crease_weight : 0)
                                  .num("branch_barrier", hinged ? kBranchBarrierWeight : 0)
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
        (drive_hinges ? "a hinge between its two faces, the face term across it with its rest dihedral at the "
                        "scheduled angle and weight drive_hinge" +
                            hold_text(o)
                      : "held at its scheduled angle (its two faces one rigid unit)") +
        "; every other M/V crease is a spring, the face term across it with its rest dihedral at the crease's "
        "scheduled angle and weight spring_crease, far weaker than bending (1), so its angle settles where the "
        "sheet lets it; step 1 is solved first with the springs as stiff as the driving creases, on up to 3 times "
        "the iteration budget so that it ends at rest, which puts every crease on its drawn mountain/valley "
        "branch; "
        "a spring edge more than 0.01 degrees past flat against its assignment (at the start of a step or after a "
        "solve, re-solved in the same rounds as the caps) is held toward flat by a hinge of weight branch_barrier "
        "instead of its spring, so where the sheet cannot keep it on its branch it lags near flat instead of "
        "folding the other way, and it returns to its spring once the sheet turns it back";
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
               "each solve first predicts every unit's motion, the lower-energy of two predictions: the motion it "
               "made over the last step repeated, or a rigid fit to its vertices' positions extrapolated linearly "
               "(the driving lines' offsets extrapolated for both and for the unpredicted start); the prediction "
               "is kept if its first corrector round (up to 3 while each lowers its energy tenfold) ends below "
               "the unpredicted start's energy; then takes exact Newton steps (the exact Hessian along rigid "
               "motions, a fresh numeric factorisation each iteration), in rounds of 2 iterations "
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
  JsonWriter w;
  w.begin_object();
  w.key("input").string(r.input);
  w.key("options").raw(r.options_json);
  w.key("model").raw(r.model_json);
  w.key("status").string(r.status);
  if (r.steps.empty())
    w.key("last_complete_step").null();
  else
    w.key("last_complete_step").integer(r.steps.back().step);
  if (r.stopped_at >= 0)
    w.key("stopped_at").integer(r.stopped_at);
  else
    w.key("stopped_at").null();
  if (!r.message.empty()) w.key("message").string(r.message);
  w.key("steps").begin_array();
  for (const StepRecord& s : r.steps) {
    Object step;
    step.integer("step", s.step)
        .num("angle_deg", s.angle_deg)
        .raw("crease_angle_error_deg", min_max(s.crease_error_max_deg, s.crease_error_mean_deg))
        .raw("strain", min_max(s.strain_max, s.strain_mean))
        .num("gap_max", s.gap_max)
        .num("average_vertex_error_percent", s.vertex_error_percent)
        .raw("lines", lines_json(s))
        .raw("energy", Object().num("edge", s.energy_edge).num("face", s.energy_face).text());
    // Solved as sub-steps: how many (iterations, factorizations and converged are over all of them).
    if (s.sub_steps > 1) step.integer("sub_steps", s.sub_steps);
    w.raw(step.integer("iterations", s.iterations)
              .integer("factorizations", s.factorizations)
              .boolean("converged", s.converged)
              .num("seconds", s.seconds)
              .text());
  }
  w.end_array();
  w.key("run").raw(Object().integer("threads", r.threads).num("seconds_total", r.seconds_total).text());
  w.end_object();
  return w.text();
}

// Reads only what --resume needs; every complaint names the file and the JSON path.
FoldReport parse_report(const std::string& text, const std::string& name) {
  const io::JsonValue j = io::parse_json(text, name);
  constexpr int kMaxCount = 1 << 30;
  FoldReport r;
  r.input = j.at("input").string();
  r.status = j.at("status").string();
  for (const io::JsonValue& s : j.at("steps").elements()) {
    StepRecord t;
    t.step = static_cast<int>(s.at("step").integer(0, kMaxCount));
    t.angle_deg = s.at("angle_deg").number();
    t.crease_error_max_deg = s.at("crease_angle_error_deg").at("max").number();
    t.crease_error_mean_deg = s.at("crease_angle_error_deg").at("mean").number();
    t.strain_max = s.at("strain").at("max").number();
    t.strain_mean = s.at("strain").at("mean").number();
    t.gap_max = s.at("gap_max").number();
    t.vertex_error_percent = s.at("average_vertex_error_percent").number();
    for (const io::JsonValue& l : s.at("lines").elements()) {
      LineFigures f;
      f.scheduled_deg = l.at("scheduled_deg").number();
      f.mean_deg = l.at("mean_deg").number();
      f.min_deg = l.at("min_deg").number();
      f.max_deg = l.at("max_deg").number();
      f.within_1deg = l.at("within_1deg").number();
      if (const auto x = l.find("hold_offset_deg")) f.hold_offset_deg = x->number();
      if (const auto x = l.find("hold_backed_off")) f.hold_backed_off = x->boolean();
      t.lines.push_back(f);
      t.line_ids.push_back(l.at("id").string());
    }
    t.energy_edge = s.at("energy").at("edge").number();
    t.energy_face = s.at("energy").at("face").number();
    if (const auto x = s.find("sub_steps")) t.sub_steps = static_cast<int>(x->integer(1, kMaxCount));
    t.iterations = static_cast<int>(s.at("iterations").integer(0, kMaxCount));
    t.factorizations = static_cast<int>(s.at("factorizations").integer(0, kMaxCount));
    t.converged = s.at("converged").boolean();
    t.seconds = s.at("seconds").number();
    r.steps.push_back(t);
  }
  r.seconds_total = j.at("run").at("seconds_total").number();
  return r;
}

}  // namespace cf::fold
