#!/usr/bin/env bash
# The benches' command lines (scripts/bench NAME ARGS...), without running a
# benchmark: --help lists every option scripts/bench and the READMEs pass and
# exits 0; an unknown option, a missing value or a bad value ends in exit 2
# and one line "curvefold-bench-NAME: ..." on stderr before any work (nothing
# on stdout). Each call is cut off after 60 s, so a bench that ran anyway
# fails the test instead of holding it for minutes.
source "$CF_SOURCE_DIR/tests/pipeline/test_lib.sh"

# bench NAME ARGS...: runs curvefold-bench-NAME; sets status, stdout in $work/out, stderr in $work/err.
bench() {
  local name=$1
  shift
  status=0
  timeout 60 "$CF_BIN_DIR/curvefold-bench-$name" "$@" >"$work/out" 2>"$work/err" || status=$?
}

# help_lists NAME OPTION...: --help exits 0 at once, prints the usage and names every OPTION.
help_lists() {
  local name=$1 opt
  shift
  bench "$name" --help
  [ "$status" -eq 0 ] || fail "$name --help: exit $status, stderr: $(cat "$work/err")"
  grep -q '^Usage:' "$work/out" || fail "$name --help prints no usage: $(cat "$work/out")"
  ! grep -q '"bench"' "$work/out" || fail "$name --help ran the benchmark: $(cat "$work/out")"
  for opt in "$@"; do
    grep -q -- "$opt" "$work/out" || fail "$name --help does not list $opt: $(cat "$work/out")"
  done
}

# refused NAME WORDS ARGS...: exit 2, nothing on stdout, one stderr line
# "curvefold-bench-NAME: ..." holding WORDS.
refused() {
  local name=$1 words=$2
  shift 2
  bench "$name" "$@"
  local what="$name $*"
  [ "$status" -eq 2 ] || fail "$what: exit $status, not 2; stderr: $(cat "$work/err")"
  [ ! -s "$work/out" ] || fail "$what: ran before refusing: $(cat "$work/out")"
  [ "$(wc -l <"$work/err")" -eq 1 ] || fail "$what: not one line on stderr: $(cat "$work/err")"
  grep -qF -- "curvefold-bench-$name: " "$work/err" || fail "$what: stderr not headed by the bench: $(cat "$work/err")"
  grep -qF -- "$words" "$work/err" || fail "$what: stderr does not say \"$words\": $(cat "$work/err")"
}

help_lists mesh --max-edge --rings --fold-levels --fold-first-level --fold-only --fold-creases --fold-tolerance \
  --fold-iterations --fold-step --fold-stretch
help_lists deform --task --max-faces --trace
help_lists fold --steps --big-steps --only-faces --trace
help_lists render WIDTH SPP

for name in mesh deform fold render; do
  refused "$name" "--no-such-option" --no-such-option
done

refused mesh '--rings: must be a whole number in [1, ' --rings 0
refused mesh '--rings: must be a whole number in [1, ' --rings abc
refused mesh '--max-edge: must be a number >= 0 mm, got "nan"' --max-edge nan
refused mesh '--fold-creases' --fold-creases soft
refused mesh '--fold-step: must be a number in (0, 90] degrees, got "0"' --fold-step 0
refused mesh '--fold-tolerance: must be a positive number, got "abc"' --fold-tolerance abc
refused mesh '--fold-iterations: must be a whole number in [1, ' --fold-iterations 2.5
refused mesh '--fold-first-level: must be at most --fold-levels (2), got "3"' --fold-first-level 3 --fold-levels 2
refused mesh '--fold-levels' --fold-levels

refused deform '--task' --task bend2
refused deform '--max-faces: must be a whole number in [1, ' --max-faces 0
refused deform '--max-faces' --max-faces

refused fold '--steps: must be a whole number in [1, 90], got "abc"' --steps abc
refused fold '--steps: must be a whole number in [1, 90], got "0"' --steps 0
refused fold '--big-steps: must be a whole number in [1, 90], got "1.5"' --big-steps 1.5
refused fold '--only-faces: must be a whole number in [100, ' --only-faces 0
refused fold '--steps' --steps

refused render 'WIDTH: must be a whole number in [2, 8192], got "abc"' abc
refused render 'SPP: must be a whole number in [1, ' 320 0
refused render 'not expected' 320 8 9
echo "bench.args_test: every bench's --help, unknown option and bad values as expected"
