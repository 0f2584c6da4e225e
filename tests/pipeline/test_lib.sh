# Shared by the pipeline tests (bash, sourced). Each test works in its own
# fresh folder, TMP/curvefold-tests/FOLDER.NAME-PID (FOLDER: pipeline, goldens), removed when it passes
# and kept (its path printed) when it fails. ctest sets CF_SOURCE_DIR and
# CF_BIN_DIR.
set -euo pipefail
: "${CF_SOURCE_DIR:?set by ctest}" "${CF_BIN_DIR:?set by ctest}"
export CF_BIN_DIR
test_name=$(basename "$0" .sh)
work=${TMPDIR:-/tmp}/curvefold-tests/pipeline.$test_name-$$
rm -rf "$work" && mkdir -p "$work"
make_job=$CF_SOURCE_DIR/scripts/curvefold-make
diff_tool=$CF_BIN_DIR/curvefold-diff

finish() {
  local rc=$?
  if [ $rc -eq 0 ]; then rm -rf "$work"; else echo "FAILED ($test_name); its folder is kept: $work" >&2; fi
}
trap finish EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# tiny_job DIR [TILES]: copies the straight crease and the studio scene into
# DIR and writes DIR/job.json: a coarse mesh, 3 steps of 45°, three 48×32
# frames at 2 spp. Runs in seconds.
tiny_job() {
  local dir=$1 tiles=${2:-1}
  mkdir -p "$dir"
  cp "$CF_SOURCE_DIR/patterns/single-crease.svg" "$dir/pattern.svg"
  cp "$CF_SOURCE_DIR/scenes/studio.json" "$dir/scene.json"
  cat >"$dir/job.json" <<JOB
{"pattern": "pattern.svg", "mesh": {"max-edge": 25}, "fold": {"step": 45, "max-angle": 90},
 "scene": "scene.json", "frames": {"steps": [0, 1, 2]},
 "render": {"spp": 2, "size": "48x32", "threads": 1}, "tiles": $tiles, "video": {"fps": 2}}
JOB
}

# mtime_of FILE: modification time in nanoseconds.
mtime_of() { stat -c %.9Y "$1"; }
