#!/usr/bin/env bash
# Tiles: the same job rendered whole and as 3 strips (curvefold-render --crop,
# assembled by curvefold-assemble) gives an EXR with the same pixels bit for
# bit, and the stacked preview PNG equals the whole one.
source "$(dirname "$0")/test_lib.sh"
tiny_job "$work/whole"
tiny_job "$work/tiled" 3
"$make_job" "$work/whole/job.json" -o "$work/whole/out" frames >"$work/log.txt" 2>&1 || fail "whole: $(cat "$work/log.txt")"
"$make_job" "$work/tiled/job.json" -o "$work/tiled/out" frames >"$work/log.txt" 2>&1 || fail "tiled: $(cat "$work/log.txt")"
[ -s "$work/tiled/out/tiles/frame_002-t2.exr" ] || fail "no tiles were rendered"
for s in 000 001 002; do
  a=$work/whole/out/frames/frame_$s.exr b=$work/tiled/out/frames/frame_$s.exr
  "$diff_tool" "$a" "$b" --pixel-tolerance 0 >"$work/diff.txt" || fail "frame $s: $(cat "$work/diff.txt")"
  # Same channels, windows, pixel types and values: the files are the same bytes.
  cmp -s "$a" "$b" || fail "frame $s: the assembled EXR's bytes differ from the whole render's"
  cmp -s "$work/whole/out/frames/frame_$s.png" "$work/tiled/out/frames/frame_$s.png" ||
    compare -metric AE "$work/whole/out/frames/frame_$s.png" "$work/tiled/out/frames/frame_$s.png" null: 2>"$work/ae.txt" ||
    fail "frame $s: the stacked PNG differs from the whole one in $(cat "$work/ae.txt") pixels"
done
# A tile that does not fit is refused: one line, exit 2, nothing written.
set +e
"$CF_BIN_DIR/curvefold-assemble" "$work/tiled/out/tiles/frame_000-t0.exr" "$work/tiled/out/tiles/frame_000-t0.exr" \
  -o "$work/bad.exr" 2>"$work/err.txt"
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "^curvefold-assemble: .*overlaps" "$work/err.txt" || fail "overlapping tiles: rc $rc, $(cat "$work/err.txt")"
[ ! -e "$work/bad.exr" ] || fail "overlapping tiles wrote an output"
echo "tiles test passed"
