#!/usr/bin/env bash
# Make semantics of a job: an edited scene or render option reruns only the
# frames (and what follows them); a rebuilt fold tool reruns the fold and the
# frames; an edited pattern reruns everything; -k renders the other frames
# when one fails.
source "$(dirname "$0")/test_lib.sh"
tiny_job "$work/job"
out=$work/out
# The tools as links, except a copy of curvefold-fold that can be "rebuilt" (touched).
mkdir -p "$work/bin"
for t in "$CF_BIN_DIR"/curvefold-*; do ln -s "$t" "$work/bin/"; done
rm "$work/bin/curvefold-fold" && cp "$CF_BIN_DIR/curvefold-fold" "$work/bin/"
export CF_BIN_DIR=$work/bin
run() { "$make_job" "$work/job/job.json" -o "$out" -j 2 >"$work/log.txt" 2>&1 || fail "run failed: $(cat "$work/log.txt")"; }
snapshot() { for f in mesh.fold steps/report.json frames/frame_000.exr frames/frame_002.png sheet.png; do mtime_of "$out/$f"; done; }
# expect WHAT mesh fold frames: "same" or "new" for each stage since the last snapshot.
expect() {
  local what=$1 now
  mapfile -t now < <(snapshot)
  local names=(mesh fold frame_000.exr frame_002.png sheet) want=("$2" "$3" "$4" "$4" "$4")
  for i in 0 1 2 3 4; do
    local got=same
    [ "${now[$i]}" = "${before[$i]}" ] || got=new
    [ "$got" = "${want[$i]}" ] || fail "$what: ${names[$i]} is $got, expected ${want[$i]}; log: $(cat "$work/log.txt")"
  done
  before=("${now[@]}")
}

run
mapfile -t before < <(snapshot)

touch "$work/job/scene.json"
run
expect "touched scene" same same new
grep -q "^mesh \|^fold " "$work/log.txt" && fail "touched scene: mesh or fold ran: $(cat "$work/log.txt")"

sed -i 's/"spp": 2/"spp": 3/' "$work/job/job.json"
run
expect "changed spp" same same new

touch "$work/bin/curvefold-fold"
run
expect "rebuilt curvefold-fold" same new new

touch "$work/job/pattern.svg"
run
expect "touched pattern" new new new
[ "$(grep -c '^render ' "$work/log.txt")" -eq 3 ] || fail "touched pattern: expected 3 renders: $(cat "$work/log.txt")"

# -k: with step 1's OBJ gone (the fold itself up to date), that frame fails
# and the other two are still rendered.
touch "$work/job/scene.json"
rm "$out/steps/step_001.obj"
set +e
"$make_job" "$work/job/job.json" -o "$out" -k >"$work/log.txt" 2>&1
rc=$?
set -e
[ $rc -ne 0 ] || fail "-k with a failing frame exits non-zero"
[ "$(grep -c '^render ' "$work/log.txt")" -eq 3 ] || fail "-k tries every frame: $(cat "$work/log.txt")"
[ "$(mtime_of "$out/frames/frame_002.png")" != "${before[3]}" ] || fail "-k: frame 2 was not rerendered"
echo "incremental test passed"
