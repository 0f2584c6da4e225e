#!/usr/bin/env python3
"""Independent check of curvefold-mesh's crease lengths.

Measures the red (mountain) and blue (valley) strokes of each SVG with
svgelements, a separate SVG implementation (its own path, arc, transform and
unit handling), meshes the same file with curvefold-mesh, and compares them
with the lengths of the mesh edges drawn from mountain and valley lines
(curvefold:edges_source / curvefold:sources_assignment). Fails when any differ
by more than --tolerance (0.5% by default; the corpus's worst today is comet's
mountains, -0.23%: a stretch two creases share counts for one of them, and
chords of a curve are shorter than it).

usage: svg_lengths.py --mesh PATH/curvefold-mesh [--workdir DIR] [--tolerance F] SVG_OR_FOLDER...
Exit 0 when all agree, 1 when one does not, 77 (skipped) when svgelements or
the inputs are missing.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

SKIP = 77
MM_PER_PX = 25.4 / 96

try:
    import svgelements as se
except ImportError:
    print("svg_lengths: svgelements not installed (scripts/deps installs it); skipped")
    sys.exit(SKIP)


def svg_lengths(path):
    """Red and blue stroke lengths in mm, measured by svgelements."""
    svg = se.SVG.parse(path, reify=True, ppi=96.0)
    totals = {"M": 0.0, "V": 0.0}
    for element in svg.elements():
        if not isinstance(element, se.Shape) or isinstance(element, se.Group):
            continue
        if element.values.get("visibility") == "hidden" or element.values.get("display") == "none":
            continue
        stroke = element.stroke
        if stroke is None or stroke.value is None:
            continue
        rgb = (stroke.red, stroke.green, stroke.blue)
        kind = {(255, 0, 0): "M", (0, 0, 255): "V"}.get(rgb)
        if kind is None:
            continue
        shape = se.Path(element) if not isinstance(element, se.Path) else element
        totals[kind] += shape.length(error=1e-4) * MM_PER_PX
    return totals


def mesh_lengths(mesh_tool, path, workdir):
    """Mountain and valley lengths of mesh.fold, by the kind each edge was drawn as."""
    out = os.path.join(workdir, "mesh.fold")
    run = subprocess.run([mesh_tool, path, "-o", out], capture_output=True, text=True)
    if run.returncode != 0:
        return None, run.stderr.strip()
    with open(out) as f:
        doc = json.load(f)
    xy = doc["vertices_coords"]
    drawn = doc["curvefold:sources_assignment"]
    totals = {"M": 0.0, "V": 0.0}
    for (a, b), s in zip(doc["edges_vertices"], doc["curvefold:edges_source"]):
        if s >= 0 and drawn[s] in totals:
            totals[drawn[s]] += math.dist(xy[a], xy[b])
    return totals, ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", required=True, help="the curvefold-mesh executable")
    ap.add_argument("--workdir", help="folder for the meshes written (default: a temporary one)")
    ap.add_argument("--tolerance", type=float, default=0.005, help="largest relative difference (0.005)")
    ap.add_argument("inputs", nargs="+", help="SVG files or folders searched for them")
    args = ap.parse_args()
    files = []
    for p in args.inputs:
        if not os.path.exists(p):
            print(f"svg_lengths: {p} not found; skipped")
        elif os.path.isdir(p):
            for root, _, names in os.walk(p):
                files += [os.path.join(root, n) for n in names if n.lower().endswith(".svg")]
        elif os.path.isfile(p):
            files.append(p)
    files.sort()
    if not files:
        print("svg_lengths: no SVG files in", " ".join(args.inputs), "; skipped")
        return SKIP
    failed = 0
    if args.workdir:
        os.makedirs(args.workdir, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=args.workdir) as work:
        for path in files:
            want = svg_lengths(path)
            got, err = mesh_lengths(args.mesh, path, work)
            name = os.path.relpath(path)
            if got is None:
                print(f"FAIL {name}: curvefold-mesh refused it: {err}")
                failed += 1
                continue
            for kind in ("M", "V"):
                w, g = want[kind], got[kind]
                ok = abs(g - w) <= args.tolerance * w + 1e-6
                failed += not ok
                rel = (g - w) / w * 100 if w > 0 else 0.0
                print(f"{'ok  ' if ok else 'FAIL'} {name} {kind}: svgelements {w:.3f} mm, mesh {g:.3f} mm ({rel:+.3f}%)")
    print(f"svg_lengths: {len(files)} files, {failed} disagreements")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
