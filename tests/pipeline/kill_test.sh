#!/usr/bin/env bash
# SIGKILL the driver (its whole process group, as a preempted job loses every
# process) in the middle of a run; a rerun finishes with outputs identical to
# an uninterrupted run's.
source "$(dirname "$0")/test_lib.sh"
tiny_job "$work/job"
# A finer fold (more steps, slower) so the kill lands inside it or the frames.
sed -i 's/"step": 45/"step": 10/; s/"steps": \[0, 1, 2\]/"steps": [0, 3, 6, 9]/' "$work/job/job.json"

"$make_job" "$work/job/job.json" -o "$work/whole" >"$work/whole.txt" 2>&1 || fail "uninterrupted run: $(cat "$work/whole.txt")"

# Kill when the fold has written a step but before the job is done, so
# something is half made.
setsid "$make_job" "$work/job/job.json" -o "$work/killed" >"$work/killed.txt" 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  if compgen -G "$work/killed/steps.tmp/step_00[2-9].obj" >/dev/null || compgen -G "$work/killed/frames/*" >/dev/null; then break; fi
  sleep 0.05
done
kill -KILL -- -"$pid" 2>/dev/null || fail "the run ended before it could be killed: $(cat "$work/killed.txt")"
wait "$pid" 2>/dev/null || true
[ ! -e "$work/killed/sheet.png" ] || fail "killed too late: the sheet was already written"

"$make_job" "$work/job/job.json" -o "$work/killed" >"$work/rerun.txt" 2>&1 || fail "rerun: $(cat "$work/rerun.txt")"

# Bytes equal, except the fold report's wall-clock seconds (compared by figures).
for f in mesh.fold steps/folded.fold steps/step_000.obj steps/step_009.obj frames/frame_000.exr frames/frame_009.exr \
  frames/frame_003.png sheet.png; do
  cmp -s "$work/whole/$f" "$work/killed/$f" || fail "$f differs after the kill and rerun"
done
[ ! -e "$work/whole/sequence.mp4" ] || cmp -s "$work/whole/sequence.mp4" "$work/killed/sequence.mp4" ||
  fail "sequence.mp4 differs after the kill and rerun"
"$diff_tool" "$work/whole/steps" "$work/killed/steps" --tolerance 0 --report-tolerance 0 --report-abs-tolerance 0 \
  >"$work/diff.txt" || fail "the fold differs after the kill and rerun: $(cat "$work/diff.txt")"
echo "kill test passed ($(grep -c '^render\|^fold\|^mesh' "$work/rerun.txt") steps rerun)"
