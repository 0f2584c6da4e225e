#!/usr/bin/env bash
# golden_test.sh NAME: meshes and folds patterns/NAME.svg as the golden was
# made (goldens.sh) and compares with tests/goldens/NAME using curvefold-diff
# and the stated tolerances.
source "$CF_SOURCE_DIR/tests/pipeline/test_lib.sh"
source "$CF_SOURCE_DIR/tests/goldens/goldens.sh"
name=$1
golden=$CF_SOURCE_DIR/tests/goldens/$name
[ -f "$golden/report.json" ] || fail "no golden for $name (scripts/update-goldens writes it)"
golden_fold "$name" "$work/new" "$CF_BIN_DIR" || fail "mesh or fold of $name failed"
bad=$(unconverged_steps "$work/new/steps/report.json")
[ -z "$bad" ] || fail "$name: steps $bad did not converge, so the comparison would measure rounding, not the fold"
collect "$work/new" "$work/cmp"
"$diff_tool" "$golden" "$work/cmp" "${golden_diff_args[@]}" >"$work/diff.txt" ||
  fail "$name differs from its golden: $(cat "$work/diff.txt")"
tail -n 1 "$work/diff.txt"
