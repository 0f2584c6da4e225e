#!/usr/bin/env bash
# A job whose every path is awkward for make (blanks, a colon, '#', '$', a
# quote: the job's folder, its pattern and scene, the output folder and the
# tools' folder) runs end to end, and a frame depends on the texture its scene
# reads: touching the texture renders the frames again, and nothing else.
source "$(dirname "$0")/test_lib.sh"
job="$work/my job: v2 #1"
out="$work/out \$dir's"
tools="$work/my tools"
tiny_job "$job"
mv "$job/pattern.svg" "$job/single crease.svg"
sed -i 's/"pattern.svg"/"single crease.svg"/' "$job/job.json"
ln -s "$CF_BIN_DIR" "$tools"
export CF_BIN_DIR=$tools
# The scene's paper gets an image texture beside it.
convert -size 8x8 xc:gray70 "$job/grain tex.png"
python3 - "$job/scene.json" <<'PY'
import json, sys
path = sys.argv[1]
scene = json.load(open(path))
name = scene["objects"][0]["material"]
scene["materials"][name]["front_texture"] = "grain tex.png"
json.dump(scene, open(path, "w"), indent=1)
PY

run() { "$make_job" "$job/job.json" -o "$out" -j 2 >"$work/log.txt" 2>&1 || fail "run failed: $(cat "$work/log.txt")"; }
run
for f in mesh.fold steps/report.json frames/frame_000.exr frames/frame_002.png sheet.png; do
  [ -s "$out/$f" ] || fail "missing $f; log: $(cat "$work/log.txt")"
done
grep -q "grain\\\\ tex.png" "$out/.job/deps/frame_001.d" || fail "the frame's make rule names the texture: $(cat "$out/.job/deps/frame_001.d")"

run
grep -q "up to date, nothing to do" "$work/log.txt" || fail "a second run does nothing: $(cat "$work/log.txt")"

fold_before=$(mtime_of "$out/steps/report.json")
frame_before=$(mtime_of "$out/frames/frame_001.exr")
touch "$job/grain tex.png"
run
[ "$(grep -c '^render ' "$work/log.txt")" -eq 3 ] || fail "a touched texture renders the 3 frames: $(cat "$work/log.txt")"
[ "$(mtime_of "$out/steps/report.json")" = "$fold_before" ] || fail "a touched texture folded again"
[ "$(mtime_of "$out/frames/frame_001.exr")" != "$frame_before" ] || fail "frame 1 was not rendered again"

# A target named by its path works too.
rm "$out/frames/frame_002.png"
"$make_job" "$job/job.json" -o "$out" "$out/frames/frame_002.png" >"$work/log.txt" 2>&1 || fail "a file target: $(cat "$work/log.txt")"
[ -s "$out/frames/frame_002.png" ] || fail "the file target was not made: $(cat "$work/log.txt")"

# The scene no longer reads the texture, which is deleted: the frames are
# rendered again, not stopped by a rule naming a file that is gone.
python3 - "$job/scene.json" <<'PY'
import json, sys
path = sys.argv[1]
scene = json.load(open(path))
for m in scene["materials"].values():
    m.pop("front_texture", None)
json.dump(scene, open(path, "w"), indent=1)
PY
rm "$job/grain tex.png"
run
[ "$(grep -c '^render ' "$work/log.txt")" -eq 3 ] || fail "a scene without its texture renders again: $(cat "$work/log.txt")"
echo "paths test passed"
