#!/usr/bin/env bash
# The job driver end to end on a tiny job: every output, a no-op second run,
# a dry run that lists without running, and bad job files refused.
source "$(dirname "$0")/test_lib.sh"
tiny_job "$work/job"
out=$work/out

"$make_job" "$work/job/job.json" -o "$out" -n >"$work/dry.txt" 2>&1 || fail "dry run failed: $(cat "$work/dry.txt")"
grep -q curvefold-mesh "$work/dry.txt" || fail "a dry run lists the commands: $(cat "$work/dry.txt")"
[ ! -e "$out/mesh.fold" ] || fail "a dry run wrote mesh.fold"

"$make_job" "$work/job/job.json" -o "$out" -j 2 >"$work/run1.txt" 2>&1 || fail "first run failed: $(cat "$work/run1.txt")"
for f in mesh.fold steps/report.json steps/step_002.obj frames/frame_000.exr frames/frame_001.png \
  frames/frame_002.exr frames/frame_002.png sheet.png; do
  [ -s "$out/$f" ] || fail "missing $f"
done
if command -v ffmpeg >/dev/null; then
  [ -s "$out/sequence.mp4" ] || fail "ffmpeg is installed but there is no sequence.mp4"
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$out/sequence.mp4")
  [ "$frames" = 3 ] || fail "the video has $frames frames, expected 3"
fi
# The sheet is a grid of the three 48×32 frames with labels below them.
size=$(identify -format '%w %h' "$out/sheet.png")
read -r w h <<<"$size"
[ "$w" -ge $((3 * 48)) ] && [ "$h" -gt 32 ] || fail "sheet.png is ${w}x$h"
grep -q '"status": *"complete"' "$out/steps/report.json" || fail "the fold is not complete"

"$make_job" "$work/job/job.json" -o "$out" >"$work/run2.txt" 2>&1 || fail "second run failed"
[ "$(wc -l <"$work/run2.txt")" -eq 1 ] && grep -q "up to date, nothing to do" "$work/run2.txt" ||
  fail "a second run says in one line that there is nothing to do, got: $(cat "$work/run2.txt")"

# Frames every 90° of a fold in 45° steps are steps 0 and 2; every second step
# of a fold to 70° in 30° steps (steps 0-3) also takes the last, step 3 (70°).
sed 's/"steps": \[0, 1, 2\]/"every_deg": 90/' "$work/job/job.json" >"$work/job/every.json"
"$make_job" "$work/job/every.json" -o "$work/every" --generate-only >/dev/null
grep -qx "FRAMES := 000 002" "$work/every/Makefile" || fail "every_deg 90: $(grep FRAMES "$work/every/Makefile")"
sed 's/"steps": \[0, 1, 2\]/"every_step": 2/; s/"step": 45, "max-angle": 90/"step": 30, "max-angle": 70/' \
  "$work/job/job.json" >"$work/job/every.json"
"$make_job" "$work/job/every.json" -o "$work/every" --generate-only >/dev/null
grep -qx "FRAMES := 000 002 003" "$work/every/Makefile" || fail "every_step 2: $(grep FRAMES "$work/every/Makefile")"

# Bad job files: one line naming the file, exit 2, nothing written.
echo '{"pattern": "pattern.svg", "scene": "scene.json", "colour": 1}' >"$work/job/bad.json"
set +e
"$make_job" "$work/job/bad.json" -o "$work/bad-out" 2>"$work/bad.txt"
rc=$?
set -e
[ $rc -eq 2 ] || fail "an unknown key exits 2, got $rc"
[ "$(wc -l <"$work/bad.txt")" -eq 1 ] && grep -q "^curvefold-make: $work/job/bad.json: unknown key \"colour\"" "$work/bad.txt" ||
  fail "bad job message: $(cat "$work/bad.txt")"
[ ! -e "$work/bad-out" ] || fail "a bad job wrote its output folder"
echo '{"pattern": ' >"$work/job/broken.json"
set +e
"$make_job" "$work/job/broken.json" -o "$work/bad-out" 2>"$work/bad.txt"
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "malformed JSON" "$work/bad.txt" || fail "malformed JSON: rc $rc, $(cat "$work/bad.txt")"
echo "driver test passed"
