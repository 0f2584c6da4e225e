#!/usr/bin/env python3
"""Independent check of curvefold-mesh's crease lengths.

Measures the red (mountain) and blue (valley) strokes of each SVG with
svgelements, a separate SVG implementation (its own path, arc, transform and
unit handling), meshes the same file with curvefold-mesh, and compares them
with the lengths of the mesh edges drawn from mountain and valley lines
(curvefold:edges_source / curvefold:sources_assignment). Fails when any differ
by more than --tolerance (0.1% by default).

Two flaws of drawn files change a crease's length in any sound mesh, and the
drawn length is corrected for them, each figure printed on its own:
- a stretch drawn twice (a crease stroked again on top of an earlier one,
  within the merge tolerance and 3 degrees of parallel for at least 50 merge
  tolerances, so not two curves touching tangentially) is one crease: it
  counts once, for the stroke drawn first. A run that drifts into or out of
  the tolerance still within 3 degrees of parallel (the piece before or after
  it beside the earlier stroke's inside) is a tangential touch however long it
  is: a gentle arc, R 100 mm on a 100 mm sheet, ending tangent on a line stays
  within the tolerance of it for 119 of them; a stroke drawn on another leaves
  it at an angle or past its end (comet.svg: 16.6 degrees);
- a gap under the merge tolerance between the end of one stroke and a point
  drawn earlier (a chain of strokes that do not quite meet) is closed: the
  stroke's end moves onto that point, which lengthens or shortens it.
The merge tolerance is curvefold-mesh's default, 1e-4 of the diagonal of the
drawing's bounding box.

A third is bounded rather than measured: where curvefold-mesh gathers a vertex
drawn as scattered line ends into one point (--gather-ends), its summary says
how far it moved the ends of each kind in all ("ends moved: M 0.0812 mm, ..."),
and moving a line's end by d changes its length by at most d (the triangle
inequality). So a kind's mesh length may differ from the corrected drawn one
by the tolerance plus that sum, and no more; the sum is printed beside it.

usage: svg_lengths.py --mesh PATH/curvefold-mesh [--workdir DIR] [--tolerance F]
                      [--file-tolerance NAME=F ...] SVG_OR_FOLDER...
Exit 0 when all agree, 1 when one does not, 77 (skipped) when svgelements or
the inputs are missing.
"""

import argparse
import json
import math
import os
import re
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


PARALLEL_SINE = math.sin(math.radians(3))
# A stretch counts as drawn twice when it runs on an earlier stroke for at
# least this many merge tolerances: two curves touching tangentially stay
# that close for a few tens of them only (scale.svg: 18).
MIN_TWICE_RUN = 50


def drawn_strokes(path):
    """Every stroked subpath in document order: (kind or None, length mm, sampled points mm)."""
    svg = se.SVG.parse(path, reify=True, ppi=96.0)
    out = []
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
        shape = se.Path(element) if not isinstance(element, se.Path) else element
        for sub in shape.as_subpaths():
            sub = se.Path(sub)
            pts = []
            for seg in sub:
                if isinstance(seg, se.Move) or seg.start is None or seg.end is None:
                    continue
                n = 1 if isinstance(seg, (se.Line, se.Close)) else max(2, int(seg.length(error=1e-3) * MM_PER_PX / 0.05))
                for i in range(0 if not pts else 1, n + 1):
                    q = seg.point(i / n)
                    pts.append((q.x * MM_PER_PX, q.y * MM_PER_PX))
            if len(pts) >= 2:
                out.append((kind, sub.length(error=1e-4) * MM_PER_PX if kind else 0.0, pts))
    return out


class Grid:
    """Items by cell, for queries within one cell of a point."""

    def __init__(self, cell):
        self.cell, self.cells = cell, {}

    def key(self, p):
        return (math.floor(p[0] / self.cell), math.floor(p[1] / self.cell))

    def add(self, p, item):
        self.cells.setdefault(self.key(p), []).append(item)

    def near(self, p):
        kx, ky = self.key(p)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                yield from self.cells.get((kx + dx, ky + dy), ())


def point_segment_distance(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L2))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def alongside(pieces, p, d, reach):
    """Whether an earlier piece within 3 degrees of direction d passes within reach of p."""
    return any(
        abs(d[0] * d2[1] - d[1] * d2[0]) < PARALLEL_SINE and point_segment_distance(p, a2, b2) <= reach
        for a2, b2, d2 in pieces.near(p)
    )


def drifting(pieces, at, a, b, tol):
    """Whether piece a-b, one end `at` at the edge of a run drawn twice, drifts
    off (or onto) an earlier piece passing by `at`: within 3 degrees of it, its
    middle beside that piece's inside, no further than the tolerance plus what
    3 degrees take over half the piece. A stroke drawn on another leaves it at
    an angle, or past the earlier stroke's end."""
    L = math.dist(a, b)
    d = ((b[0] - a[0]) / L, (b[1] - a[1]) / L)
    m = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
    for a2, b2, d2 in pieces.near(at):
        if abs(d[0] * d2[1] - d[1] * d2[0]) >= PARALLEL_SINE:
            continue
        dx, dy = b2[0] - a2[0], b2[1] - a2[1]
        t = ((m[0] - a2[0]) * dx + (m[1] - a2[1]) * dy) / (dx * dx + dy * dy)
        if 0 < t < 1 and point_segment_distance(m, a2, b2) <= tol + L / 2 * PARALLEL_SINE:
            return True
    return False


def svg_lengths(path):
    """Red and blue stroke lengths in mm measured by svgelements: as drawn, the
    stretches drawn twice, and the change closing the gaps makes."""
    strokes = drawn_strokes(path)
    xs = [p[0] for _, _, pts in strokes for p in pts]
    ys = [p[1] for _, _, pts in strokes for p in pts]
    tol = 1e-4 * math.hypot(max(xs) - min(xs), max(ys) - min(ys)) if xs else 0.0
    drawn = {"M": 0.0, "V": 0.0}
    twice = {"M": 0.0, "V": 0.0}
    gaps = {"M": 0.0, "V": 0.0}
    pieces = Grid(max(2 * tol, 1e-9))  # crease pieces drawn so far: (a, b, unit direction)
    ends = Grid(max(2 * tol, 1e-9))  # stroke ends drawn so far
    for kind, length, pts in strokes:
        if kind:
            drawn[kind] += length
            mine = []
            run = 0.0  # length of the current run of pieces drawn twice
            # Whether the run began with a tangential approach (drifting()).
            approached = False
            before = None
            for a, b in zip(pts, pts[1:]):
                L = math.dist(a, b)
                if L == 0:
                    continue
                d = ((b[0] - a[0]) / L, (b[1] - a[1]) / L)
                m = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)
                if alongside(pieces, m, d, tol):
                    if run == 0.0:
                        approached = before is not None and drifting(pieces, a, before[0], a, tol)
                    run += L
                else:
                    # ... or ends so, the next piece drifting off.
                    if run > 0 and not approached and not drifting(pieces, a, a, b, tol):
                        twice[kind] += run if run >= MIN_TWICE_RUN * tol else 0.0
                    run = 0.0
                before = (a, b)
                mine.append((a, b, d))
            if not approached:
                twice[kind] += run if run >= MIN_TWICE_RUN * tol else 0.0
            for end, inner in ((pts[0], pts[1]), (pts[-1], pts[-2])):
                best = None
                for q in ends.near(end):
                    dist = math.dist(q, end)
                    if 0 < dist <= tol and (best is None or dist < math.dist(best, end)):
                        best = q
                if best is not None:
                    gaps[kind] += math.dist(best, inner) - math.dist(end, inner)
            for a, b, d in mine:
                n = max(1, int(math.dist(a, b) / tol)) if tol > 0 else 1
                for i in range(n + 1):
                    pieces.add((a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n), (a, b, d))
        for end in (pts[0], pts[-1]):
            ends.cells.setdefault(ends.key(end), []).append(end)
    return drawn, twice, gaps


def summary_bounds(summary):
    """Per kind, how far curvefold-mesh's summary says gathering moved line ends (mm),
    plus the length it says the chords replacing curls took and how far the line ends
    on those curls moved with them (mm): all bound how far a kind's length may move
    beyond the tolerance."""
    moved = {"M": 0.0, "V": 0.0}
    for pattern in (
        r"gathered onto one \(ends moved: ([^)]*)\)",
        r"replaced by a chord \(length taken: ([^)]*)\)",
        r"onto its junction with the chord \(ends moved: ([^)]*)\)",
    ):
        m = re.search(pattern, summary)
        if m:
            for kind, mm in re.findall(r"([BMVCFU]) ([0-9.]+) mm", m.group(1)):
                if kind in moved:
                    moved[kind] += float(mm)
    return moved


def mesh_lengths(mesh_tool, path, workdir):
    """Mountain and valley lengths of mesh.fold, by the kind each edge was drawn as,
    and how far gathering moved the ends of each kind and curls' chords took off it."""
    out = os.path.join(workdir, "mesh.fold")
    run = subprocess.run([mesh_tool, path, "-o", out], capture_output=True, text=True)
    if run.returncode != 0:
        return None, run.stderr.strip(), None
    with open(out) as f:
        doc = json.load(f)
    xy = doc["vertices_coords"]
    drawn = doc["curvefold:sources_assignment"]
    totals = {"M": 0.0, "V": 0.0}
    for (a, b), s in zip(doc["edges_vertices"], doc["curvefold:edges_source"]):
        if s >= 0 and drawn[s] in totals:
            totals[drawn[s]] += math.dist(xy[a], xy[b])
    return totals, "", summary_bounds(run.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", required=True, help="the curvefold-mesh executable")
    ap.add_argument("--workdir", help="folder for the meshes written (default: a temporary one)")
    ap.add_argument("--tolerance", type=float, default=0.001, help="largest relative difference (0.001)")
    ap.add_argument(
        "--file-tolerance",
        action="append",
        default=[],
        metavar="NAME=F",
        help="a wider tolerance for the file of that name, for a known shortfall (repeatable)",
    )
    ap.add_argument("inputs", nargs="+", help="SVG files or folders searched for them")
    args = ap.parse_args()
    file_tolerance = {}
    for item in args.file_tolerance:
        name, _, value = item.partition("=")
        file_tolerance[name] = float(value)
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
            drawn, twice, gaps = svg_lengths(path)
            got, err, moved = mesh_lengths(args.mesh, path, work)
            name = os.path.relpath(path)
            if got is None:
                print(f"FAIL {name}: curvefold-mesh refused it: {err}")
                failed += 1
                continue
            tolerance = file_tolerance.get(os.path.basename(path), args.tolerance)
            for kind in ("M", "V"):
                w, g = drawn[kind] - twice[kind] + gaps[kind], got[kind]
                # The tolerance, plus the bound on what gathered ends, curls' chords and the ends they carry can change.
                ok = abs(g - w) <= tolerance * w + moved[kind] + 1e-6
                failed += not ok
                rel = (g - w) / w * 100 if w > 0 else 0.0
                raw = (g - drawn[kind]) / drawn[kind] * 100 if drawn[kind] > 0 else 0.0
                print(
                    f"{'ok  ' if ok else 'FAIL'} {name} {kind}: svgelements {drawn[kind]:.3f} mm drawn, "
                    f"{twice[kind]:.3f} drawn twice, {gaps[kind]:+.3f} closing gaps; mesh {g:.3f} mm "
                    f"({rel:+.3f}%; {raw:+.3f}% against the drawn length)"
                    + (
                        f"; gathering, curls' chords and the ends they carry moved or took {moved[kind]:.4f} mm, allowed "
                        f"{(tolerance * w + moved[kind]) / w * 100:.3f}%"
                        if moved[kind] > 0 and w > 0
                        else ""
                    )
                )
    print(f"svg_lengths: {len(files)} files, {failed} disagreements")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
