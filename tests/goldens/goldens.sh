# What the fold goldens are, shared by scripts/update-goldens (which writes
# them) and the golden tests (which compare against them). Sourced by bash.
#
# Each golden is tests/goldens/NAME/: mesh.fold, step_000.obj … step_003.obj
# and report.json of patterns/NAME.svg meshed and folded with the options
# below (coarse, 20 mm triangles, three 2° steps, so a test takes seconds).
# Every step must converge (scripts/update-goldens refuses a golden whose
# steps do not, and the test fails on one): a converged step is a property of
# the fold model, an unconverged one a point on the solver's path, which any
# change of rounding moves. Measured: the same binary with another
# fill-reducing ordering of the factor moved unconverged 30° steps by up to
# 1.7 mm, and these converged ones by 3e-6 mm. The budget leaves room over
# the 45 iterations the pleat's first step takes. --sub-step 2 solves each
# step whole, as curvefold-fold did before it split steps into 1° sub-steps
# (its default): these goldens pin that whole-step path (report.json without
# sub_step_deg), and FoldSubStep checks the split path against 1° steps.
golden_patterns=(curved-crease curved-pleat)
golden_mesh_args=(--max-edge 20)
golden_fold_args=(--step 2 --sub-step 2 --max-angle 6 --iterations 200 --threads 1)

# unconverged_steps REPORT: the numbers of the steps of report.json that did
# not converge, one line; empty when every step did.
unconverged_steps() {
  python3 -c 'import json, sys; print(" ".join(str(s["step"]) for s in json.load(open(sys.argv[1]))["steps"] if not s["converged"]))' "$1"
}
# The tolerances the tests compare with (curvefold-diff options): vertex
# positions within 1e-5 mm (sheets are 120–200 mm, so 1e-7 of their size),
# report figures within 1e-4 relative or 1e-9 absolute; topology, crease
# labels, status, convergence and step count exactly. The solver is deterministic on one
# machine (any thread count gives the same bytes); these leave room for
# another CPU's floating-point kernels, not for a change of the fold model.
# The solver's effort per step (iterations, factorisations) is left out: with
# the same converged result, rounding can move where a step stops by a round
# (measured: 8 against 10 iterations under another ordering of the factor).
golden_diff_args=(--tolerance 1e-5 --report-tolerance 1e-4 --report-abs-tolerance 1e-9
  --ignore iterations --ignore factorizations)

# golden_fold NAME OUT BIN: meshes and folds pattern NAME into OUT (mesh.fold, steps/).
golden_fold() {
  local name=$1 out=$2 bin=$3 src
  src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
  mkdir -p "$out"
  "$bin/curvefold-mesh" "$src/patterns/$name.svg" -o "$out/mesh.fold" "${golden_mesh_args[@]}" 2>/dev/null
  # From inside OUT, so the step files name their source "mesh.fold" wherever OUT is.
  (cd "$out" && "$bin/curvefold-fold" mesh.fold -o steps "${golden_fold_args[@]}" 2>/dev/null)
}

# collect OUT DIR: the files of a golden, taken from golden_fold's OUT, in DIR.
collect() {
  local out=$1 dir=$2 f
  mkdir -p "$dir"
  cp "$out/mesh.fold" "$out"/steps/step_*.obj "$out/steps/report.json" "$dir/"
}
