#!/usr/bin/env bash
# The goldens catch a perturbed fold: folded with one option changed
# (--stretch-weight 900 instead of 1000), and the golden with one vertex moved
# by 1e-4 mm (10x the tolerance), curvefold-diff exits 1 naming the
# difference; the unperturbed fold passes (golden_test.sh).
source "$CF_SOURCE_DIR/tests/pipeline/test_lib.sh"
source "$CF_SOURCE_DIR/tests/goldens/goldens.sh"
name=${golden_patterns[0]}
golden=$CF_SOURCE_DIR/tests/goldens/$name
[ -f "$golden/report.json" ] || fail "no golden for $name"

golden_fold_args+=(--stretch-weight 900)
golden_fold "$name" "$work/new" "$CF_BIN_DIR" || fail "the perturbed fold failed"
collect "$work/new" "$work/cmp"
set +e
"$diff_tool" "$golden" "$work/cmp" "${golden_diff_args[@]}" >"$work/diff.txt"
rc=$?
set -e
[ $rc -eq 1 ] || fail "a fold with another stretch weight exits 1, got $rc: $(cat "$work/diff.txt")"
grep -q "step_003.obj: positions: vertex [0-9]* differs by" "$work/diff.txt" ||
  fail "the perturbed fold's positions are not reported: $(cat "$work/diff.txt")"
grep -q "report.json: steps\[3\]\.strain" "$work/diff.txt" ||
  fail "the perturbed fold's strain figures are not reported: $(cat "$work/diff.txt")"
tail -n 1 "$work/diff.txt" | grep -q "^different: max vertex difference" || fail "summary: $(tail -n 1 "$work/diff.txt")"

# One vertex of the last step moved by 1e-4 mm in x.
mkdir -p "$work/moved"
cp "$golden"/* "$work/moved/"
awk 'BEGIN { n = 0 } /^v / { n++; if (n == 8) { $2 = sprintf("%.17g", $2 + 1e-4) } } { print }' \
  "$golden/step_003.obj" >"$work/moved/step_003.obj"
set +e
"$diff_tool" "$golden" "$work/moved" "${golden_diff_args[@]}" >"$work/diff.txt"
rc=$?
set -e
[ $rc -eq 1 ] || fail "a moved vertex exits 1, got $rc: $(cat "$work/diff.txt")"
grep -Eq "^step_003.obj: positions: vertex 7 differs by (0.0001|9.9999)" "$work/diff.txt" ||
  fail "the moved vertex is not named: $(cat "$work/diff.txt")"
echo "perturbed test passed"
