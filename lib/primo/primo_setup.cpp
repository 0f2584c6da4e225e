// Building a solver: units, couplings, the fixed sparsity pattern and its
// symbolic analysis.

#include "primo/primo_solver_impl.h"

#include <algorithm>
#include <numeric>
#include <string>
#include "util/check.h"
#include "util/disjoint_sets.h"
#include "util/error.h"

// OpenBLAS runs CHOLMOD's supernodal kernels; its own threads would make the
// factor depend on the thread count (and fight TBB for the cores).
extern "C" void openblas_set_num_threads(int num_threads);

namespace cf::primo {

void PrimoSolver::Impl::build_pattern() {
  const int nu = num_units();
  std::vector<std::array<int, 3>> pairs;  // (p, q, coupling), p < q
  for (int ci = 0; ci < int(couplings.size()); ++ci) {
    const Coupling& c = couplings[size_t(ci)];
    pairs.push_back({std::min(c.ua, c.ub), std::max(c.ua, c.ub), ci});
  }
  std::sort(pairs.begin(), pairs.end());
  for (size_t i = 0; i < pairs.size();) {
    PairBlock b;
    b.p = pairs[i][0];
    b.q = pairs[i][1];
    for (; i < pairs.size() && pairs[i][0] == b.p && pairs[i][1] == b.q; ++i) b.couplings.push_back(pairs[i][2]);
    blocks.push_back(std::move(b));
  }
  // Greedy colouring in unit order (deterministic).
  {
    std::vector<std::vector<int>> neighbours(static_cast<size_t>(nu));
    for (const PairBlock& b : blocks) {
      neighbours[size_t(b.p)].push_back(b.q);
      neighbours[size_t(b.q)].push_back(b.p);
    }
    std::vector<int> colour(static_cast<size_t>(nu), -1);
    for (int u = 0; u < nu; ++u) {
      std::vector<char> used(neighbours[size_t(u)].size() + 1, 0);
      for (const int v : neighbours[size_t(u)])
        if (colour[size_t(v)] >= 0 && colour[size_t(v)] < int(used.size())) used[size_t(colour[size_t(v)])] = 1;
      int c = 0;
      while (used[size_t(c)]) ++c;
      colour[size_t(u)] = c;
      if (c >= int(colours.size())) colours.resize(size_t(c) + 1);
      colours[size_t(c)].push_back(u);
    }
  }
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(size_t(nu) * 21 + blocks.size() * 36);
  for (int u = 0; u < nu; ++u)
    for (int j = 0; j < 6; ++j)
      for (int i = j; i < 6; ++i) trip.emplace_back(6 * u + i, 6 * u + j, 1.0);
  for (const PairBlock& b : blocks)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) trip.emplace_back(6 * b.q + i, 6 * b.p + j, 0.0);
  A.resize(6 * nu, 6 * nu);
  A.setFromTriplets(trip.begin(), trip.end());
  A.makeCompressed();
  const auto offset_of = [&](int row, int col) {
    const int* inner = A.innerIndexPtr();
    const int* begin = inner + A.outerIndexPtr()[col];
    const int* end = inner + A.outerIndexPtr()[col + 1];
    const int* it = std::lower_bound(begin, end, row);
    CHECK(it != end && *it == row);
    return int(it - inner);
  };
  diag_offset.resize(size_t(nu));
  for (int u = 0; u < nu; ++u)
    for (int j = 0; j < 6; ++j) {
      diag_offset[size_t(u)][size_t(j)] = offset_of(6 * u + j, 6 * u + j);
      // Rows j..5 of the diagonal block must follow contiguously.
      CHECK_EQ(offset_of(6 * u + 5, 6 * u + j), diag_offset[size_t(u)][size_t(j)] + 5 - j);
    }
  for (PairBlock& b : blocks)
    for (int j = 0; j < 6; ++j) {
      b.offset[size_t(j)] = offset_of(6 * b.q, 6 * b.p + j);
      CHECK_EQ(offset_of(6 * b.q + 5, 6 * b.p + j), b.offset[size_t(j)] + 5);
    }
}

// Fill-reducing ordering, run before the first numeric factorisation (not
// when the solver is built: a solve the restart or the energy floor settles
// never needs it). Below kNestedDissectionUnits units AMD alone; from there
// on AMD and CHOLMOD's nested dissection (METIS on the graph, then
// constrained AMD), the one with the sparser factor kept. CHOLMOD's default
// tries nested dissection only when AMD's fill is extreme, which the prism
// systems never reach. Measured (CHOLMOD's flop count of the factorisation):
// the 10×1×1 bench bar at 2.1k faces AMD 1.23e8 against nested dissection
// 1.27e8 (CHOLMOD would keep nested dissection there for 0.1% fewer
// nonzeros, at 3× the analysis time: 0.031 s against 0.010 s), at 8.4k
// 1.52e9 against 1.17e9, at 33.6k 1.55e10 against 1.02e10; the curved pleat
// keeps AMD at 2.5k triangles (9.3e7), nested dissection takes 10k (1.15e9 →
// 7.8e8) and 40k (1.05e10 → 6.2e9, nnz(L) 2.29e7 → 1.89e7).
void PrimoSolver::Impl::analyse() {
  constexpr int kNestedDissectionUnits = 4000;
  cholmod_common& c = chol.cholmod();
  c.nmethods = num_units() < kNestedDissectionUnits ? 1 : 2;
  c.method[0].ordering = CHOLMOD_AMD;
  c.method[1].ordering = CHOLMOD_NESDIS;
  chol.analyzePattern(A);
  CHECK(chol.info() == Eigen::Success);
  analysed = true;
}

PrimoSolver::PrimoSolver(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const PrimoOptions& options,
                         const Eigen::VectorXi& face_unit)
    : m(std::make_unique<Impl>()) {
  openblas_set_num_threads(1);
  // A failed factorisation is handled here (an indefinite exact Hessian is
  // redone clamped, a singular one with more damping, and the solve throws
  // if that fails too), so CHOLMOD prints nothing on stderr.
  m->chol.cholmod().print = 0;
  Impl& s = *m;
  s.opt = options;
  s.problem_changed();  // the run state afresh, its step histories sized by the options
  if (options.threads < 1) throw Error("PrimoSolver: threads must be at least 1");
  if (!(options.face_weight >= 0) || !(options.edge_weight >= 0))
    throw Error("PrimoSolver: face_weight and edge_weight must be non-negative");
  if (!(options.face_weight + options.edge_weight > 0))
    throw Error("PrimoSolver: face_weight and edge_weight are both zero");
  if (!(options.damping >= 0) || !(options.tolerance >= 0) || options.max_halvings < 0 ||
      options.max_iterations < 0)
    throw Error("PrimoSolver: damping, tolerance, max_halvings and max_iterations must be non-negative");
  if (options.truncated_newton > 0 &&
      !(options.truncated_newton_forcing > 0 && options.truncated_newton_forcing < 1))
    throw Error("PrimoSolver: truncated_newton_forcing must lie in (0, 1)");
  s.V = V;
  s.F = F;
  s.topo = mesh_topology(V, F);
  const int nf = int(F.rows());
  s.h = options.prism_half_height > 0 ? options.prism_half_height : 0.5 * s.topo.mean_edge_length;
  s.arena = std::make_unique<tbb::task_arena>(options.threads);

  // Units.
  s.face_unit.resize(size_t(nf));
  int nu = nf;
  if (face_unit.size() == 0) {
    std::iota(s.face_unit.begin(), s.face_unit.end(), 0);
  } else {
    if (face_unit.size() != nf)
      throw Error("", "face_unit has " + std::to_string(face_unit.size()) + " entries for " + std::to_string(nf) +
                          " faces");
    nu = 0;
    for (int f = 0; f < nf; ++f) {
      if (face_unit(f) < 0 || face_unit(f) >= nf)
        throw Error("", "unit id " + std::to_string(face_unit(f)) + " out of range", "face " + std::to_string(f));
      s.face_unit[size_t(f)] = face_unit(f);
      nu = std::max(nu, face_unit(f) + 1);
    }
  }
  s.units.resize(size_t(nu));
  for (int f = 0; f < nf; ++f) s.units[size_t(s.face_unit[size_t(f)])].faces.push_back(f);
  for (int u = 0; u < nu; ++u)
    if (s.units[size_t(u)].faces.empty())
      throw Error("",
                  "unit " + std::to_string(u) + " has no faces (ids must be 0.." + std::to_string(nu - 1) + ")");
  // Units must be edge-connected: union-find over the edges inside units.
  {
    DisjointSets sets(static_cast<size_t>(nf));
    const auto root = [&](int x) { return sets.find(x); };
    for (const InteriorEdge& e : s.topo.interior_edges)
      if (s.face_unit[size_t(e.face_a)] == s.face_unit[size_t(e.face_b)]) sets.unite(e.face_a, e.face_b);
    for (int u = 0; u < nu; ++u) {
      const std::vector<int>& faces = s.units[size_t(u)].faces;
      const int r0 = root(faces[0]);
      for (const int f : faces)
        if (root(f) != r0)
          throw Error("", "unit " + std::to_string(u) + " is not edge-connected", "face " + std::to_string(f));
    }
  }

  s.face_pose.assign(size_t(nf), RigidMotion{});
  s.motion.assign(size_t(nu), RigidMotion{});
  s.edges_of_face.resize(size_t(nf));
  s.coupling_of_edge.assign(s.topo.interior_edges.size(), -1);
  s.unit_couplings.resize(size_t(nu));
  double weight_sum = 0;
  for (int ei = 0; ei < int(s.topo.interior_edges.size()); ++ei) {
    const InteriorEdge& e = s.topo.interior_edges[size_t(ei)];
    s.edges_of_face[size_t(e.face_a)].push_back(ei);
    s.edges_of_face[size_t(e.face_b)].push_back(ei);
    if (s.face_unit[size_t(e.face_a)] == s.face_unit[size_t(e.face_b)]) continue;  // inside a rigid unit
    Coupling c;
    c.ua = s.face_unit[size_t(e.face_a)];
    c.ub = s.face_unit[size_t(e.face_b)];
    c.edge = ei;
    const double len2 = (V.row(e.v1) - V.row(e.v0)).squaredNorm();
    c.w = len2 / (s.topo.face_areas(e.face_a) + s.topo.face_areas(e.face_b));
    s.build_coupling_points(c);
    weight_sum += c.w * (options.face_weight + options.edge_weight);
    const int ci = int(s.couplings.size());
    s.coupling_of_edge[size_t(ei)] = ci;
    s.unit_couplings[size_t(c.ua)].push_back({ci, 0});
    s.unit_couplings[size_t(c.ub)].push_back({ci, 1});
    s.couplings.push_back(c);
  }
  for (Unit& u : s.units) s.build_unit_moments(u);
  const double l = s.topo.mean_edge_length;
  // The energy of a corner mismatch of tolerance·ℓ/10 on every coupling
  // (term weights included): at rest to the tolerance asked for.
  s.energy_floor = 0.01 * options.tolerance * options.tolerance * l * l * weight_sum;

  const size_t nc = s.couplings.size();
  s.terms.resize(nc);
  s.e_face.resize(nc);
  s.e_edge.resize(nc);
  s.diag.resize(size_t(nu));
  if (options.negative_curvature || options.truncated_newton > 0) s.negative.assign(size_t(nu), Block6::Zero());
  s.centroid.resize(size_t(nu));
  s.g = Eigen::VectorXd::Zero(6 * nu);
  s.build_pattern();
}

}  // namespace cf::primo
