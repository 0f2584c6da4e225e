#!/usr/bin/env python3
"""curvefold-render against Mitsuba 3 on one generated scene.

The scene (a ~20k-triangle folded sheet, Lambertian 0.7, flat shading, one
quad light and a constant environment, 320x240, 64 spp, 8 scattering events,
Russian roulette from the third) is written here for both renderers. Each
renders it twice with different seeds; the images must agree in mean (within
2%) and per pixel up to noise: the mean squared difference between the two
renderers is compared with what their own seed-to-seed differences predict.
Throughput is pixel samples per second of the render itself (scene loading
excluded; Mitsuba's LLVM variant timed after a first, compiling run), the
best of interleaved rounds, per wall second and per CPU-second of the
process's threads (curvefold-render reports its own; Mitsuba renders in this
process, measured by getrusage): on cores shared with other work the CPU
figures are the steadier ones. The last line is JSON.

Most of this view's pixels see only the background: curvefold answers their
camera rays without Embree (camera_rays_untraced_share), Mitsuba traces them.
So curvefold also renders every round with --trace-all-camera-rays (the same
image, bit for bit, checked), and over_mitsuba_*_all_traced compares that
with Mitsuba: both renderers doing the same work. A ratio restricted to the
pixels where the sheet is cannot be had from these runs: Mitsuba's time is
one figure for the whole film, not split by pixel, and guessing its share
for background pixels would be inventing it.

usage: render_vs_mitsuba.py BIN_DIR MITSUBA_DIR [--threads N] [--spp N] [--rounds N] [--keep DIR]
"""

import argparse
import json
import math
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

WIDTH, HEIGHT = 320, 240
ALBEDO = 0.7
DEPTH = 8  # scattering events per path (curvefold's max_depth)
RR_FROM = 3  # Russian roulette decides after the third scattering event
ENV = [0.16, 0.18, 0.21]
# The quad light in world coordinates (corner, u, v): emits towards u x v.
QUAD = {"corner": [-186.0, -141.0, 223.0], "u": [0.0, 115.0, 86.0], "v": [154.0, 0.0, 0.0]}
RADIANCE = [9.0, 8.6, 8.0]
EYE, TARGET, UP, FOV = [190.0, -159.0, 184.0], [64.0, 70.0, 12.0], [0.0, 0.0, 1.0], 32.0


def folded_sheet(path, nx=100, ny=100, folds=6, angle_deg=50, width=200, depth=140):
    """The benchmark's zig-zag sheet (tests/render/test_meshes.h), no vn."""
    a = math.radians(angle_deg)
    panel = width / folds
    lines = []
    for j in range(ny + 1):
        for i in range(nx + 1):
            x, y = width * i / nx, depth * j / ny
            s = x / panel
            k = math.floor(s)
            f = s - k
            tri = f if int(k) % 2 == 0 else 1 - f
            z = panel * math.sin(a) * tri + 0.0008 * (y - depth / 2) ** 2
            lines.append("v %.17g %.17g %.17g" % (x * math.cos(a), y, z))
    for j in range(ny):
        for i in range(nx):
            v00 = j * (nx + 1) + i + 1
            v10, v01 = v00 + 1, v00 + nx + 1
            v11 = v01 + 1
            lines.append("f %d %d %d" % (v00, v10, v11))
            lines.append("f %d %d %d" % (v00, v11, v01))
    with open(path, "w") as out:
        out.write("\n".join(lines) + "\n")
    return 2 * nx * ny


def curvefold_scene(path, mesh, spp, seed):
    scene = {
        "camera": {"eye": EYE, "target": TARGET, "up": UP, "fov_deg": FOV},
        "film": {"width": WIDTH, "height": HEIGHT, "spp": spp, "seed": seed, "max_depth": DEPTH},
        "environment": {"constant": ENV},
        "lights": [dict(type="quad", radiance=RADIANCE, **QUAD)],
        "materials": {"white": {"type": "diffuse", "albedo": ALBEDO}},
        "objects": [{"mesh": mesh, "material": "white", "smooth": False}],
    }
    with open(path, "w") as out:
        json.dump(scene, out)


def run_curvefold(bin_dir, scene, exr, threads, trace_all=False):
    """Renders; returns the samples per second and per CPU-second the tool
    reports for the render alone, and the share of camera rays it answered
    without Embree."""
    cmd = [os.path.join(bin_dir, "curvefold-render"), scene, "-o", exr, "--threads", str(threads)]
    if trace_all:
        cmd.append("--trace-all-camera-rays")
    proc = subprocess.run(cmd, capture_output=True, text=True, check=True)
    m = re.search(r"([0-9.e+]+) samples/s", proc.stderr)
    if not m:
        sys.exit("render_vs_mitsuba: curvefold-render reported no samples/s: " + proc.stderr[-300:])
    c = re.search(r"([0-9.e+]+) samples/CPU-s", proc.stderr)  # absent from older builds
    u = re.search(r"([0-9.e+]+) of camera rays untraced", proc.stderr)
    if not u:
        sys.exit("render_vs_mitsuba: curvefold-render reported no untraced share: " + proc.stderr[-300:])
    return float(m.group(1)), float(c.group(1)) if c else float("nan"), float(u.group(1))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def mitsuba_scene(mi, mesh, spp, seed):
    c, u, v = QUAD["corner"], QUAD["u"], QUAD["v"]
    n = cross(u, v)
    ln = math.sqrt(sum(x * x for x in n))
    n = [x / ln for x in n]
    centre = [c[i] + 0.5 * u[i] + 0.5 * v[i] for i in range(3)]
    # Mitsuba's rectangle is [-1, 1]^2 in z = 0, emitting towards +z.
    m = [[0.5 * u[i], 0.5 * v[i], n[i], centre[i]] for i in range(3)] + [[0, 0, 0, 1]]
    return mi.load_dict({
        "type": "scene",
        "integrator": {"type": "path", "max_depth": DEPTH + 1, "rr_depth": RR_FROM, "hide_emitters": False},
        "sensor": {
            "type": "perspective", "fov": FOV, "fov_axis": "y",
            "to_world": mi.ScalarTransform4f().look_at(origin=EYE, target=TARGET, up=UP),
            "sampler": {"type": "independent", "sample_count": spp, "seed": seed},
            "film": {"type": "hdrfilm", "width": WIDTH, "height": HEIGHT, "rfilter": {"type": "box"},
                     "pixel_format": "rgb"},
        },
        "env": {"type": "constant", "radiance": {"type": "rgb", "value": ENV}},
        "light": {"type": "rectangle", "to_world": mi.ScalarTransform4f(m),
                  "emitter": {"type": "area", "radiance": {"type": "rgb", "value": RADIANCE}}},
        "sheet": {"type": "obj", "filename": mesh, "face_normals": True,
                  "bsdf": {"type": "twosided", "material": {"type": "diffuse",
                                                             "reflectance": {"type": "rgb", "value": ALBEDO}}}},
    })


def exr_rgb(mi, path):
    """The beauty's R, G, B of a curvefold EXR (which also holds A and AOVs)."""
    bmp = mi.Bitmap(path)
    names = [bmp.struct_()[i].name for i in range(bmp.channel_count())]
    t = mi.TensorXf(bmp)
    flat, ch = list(t.array), bmp.channel_count()
    idx = [names.index(c) for c in "RGB"]
    return [flat[i * ch + c] for i in range(len(flat) // ch) for c in idx]


def find_libllvm():
    """A libLLVM of version 16 or newer (Dr.Jit's LLVM backend emits intrinsics
    LLVM 15 cannot lower), or None."""
    import glob
    best = None
    for path in glob.glob("/usr/lib/*/libLLVM*.so*") + glob.glob("/usr/lib/llvm-*/lib/libLLVM*.so*"):
        m = re.search(r"libLLVM(?:-|\.so\.)(\d+)", os.path.basename(path))
        if m and int(m.group(1)) >= 16 and (best is None or int(m.group(1)) > best[0]):
            best = (int(m.group(1)), path)
    return best[1] if best else None


def cpu_seconds():
    """User + system CPU seconds of this process, all its threads."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def mean(x):
    return sum(x) / len(x)


def mse(a, b):
    return sum((p - q) ** 2 for p, q in zip(a, b)) / len(a)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bin_dir")
    ap.add_argument("mitsuba_dir")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--rounds", type=int, default=2, help="interleaved rounds of both seeds (best rate counts)")
    ap.add_argument("--keep", help="folder to write both renderers' first images to (PNG)")
    args = ap.parse_args()
    sys.path.insert(0, args.mitsuba_dir)
    libllvm = os.environ.get("DRJIT_LIBLLVM_PATH") or find_libllvm()
    if libllvm:
        os.environ["DRJIT_LIBLLVM_PATH"] = libllvm
    import drjit as dr
    import mitsuba as mi

    load = round(os.getloadavg()[0], 2)

    with tempfile.TemporaryDirectory(prefix="curvefold-vs-mitsuba-") as tmp:
        mesh = os.path.join(tmp, "sheet.obj")
        triangles = folded_sheet(mesh)

        def curvefold_run(seed, trace_all=False):
            scene = os.path.join(tmp, "scene%d.json" % seed)
            curvefold_scene(scene, mesh, args.spp, seed)
            exr = os.path.join(tmp, "cf%d%s.exr" % (seed, "all" if trace_all else ""))
            rates = run_curvefold(args.bin_dir, scene, exr, args.threads, trace_all)
            mi.set_variant("scalar_rgb")
            return rates, exr_rgb(mi, exr)

        def mitsuba_run(variant, seed):
            mi.set_variant(variant)
            dr.set_thread_count(args.threads)
            sc = mitsuba_scene(mi, mesh, args.spp, seed)
            t, cpu = time.perf_counter(), cpu_seconds()
            img = mi.render(sc, spp=args.spp, seed=seed)
            dr.eval(img)
            dr.sync_thread()
            samples = WIDTH * HEIGHT * args.spp
            return (samples / (time.perf_counter() - t), samples / max(cpu_seconds() - cpu, 1e-9)), img

        variants = ["scalar_rgb"]
        if not libllvm:
            print("llvm_ad_rgb skipped: no libLLVM 16 or newer (apt-get install libllvm19)")
        elif "llvm_ad_rgb" in mi.variants():
            try:
                mitsuba_run("llvm_ad_rgb", 0)  # the first run compiles its kernels: not timed
                variants.append("llvm_ad_rgb")
            except Exception as e:  # no usable libLLVM on this machine
                print("llvm_ad_rgb unavailable: %s" % e)

        # Rounds interleave the renderers, so a change in the machine's load
        # hits all of them alike; each throughput is the best of its runs.
        cf_img, cf_rate, cf_cpu, shares = [], [], [], []
        all_rate, all_cpu, all_same = [], [], True
        results = {v: ([], [], []) for v in variants}
        for r in range(args.rounds):
            for seed in (0, 1):
                (rate, cpu, share), img = curvefold_run(seed)
                cf_rate.append(rate)
                cf_cpu.append(cpu)
                shares.append(share)
                (rate, cpu, share), all_img = curvefold_run(seed, trace_all=True)
                all_rate.append(rate)
                all_cpu.append(cpu)
                all_same = all_same and share == 0 and all_img == img
                if r == 0:
                    cf_img.append(img)
                for variant in variants:
                    (rate, cpu), img = mitsuba_run(variant, seed)
                    results[variant][1].append(rate)
                    results[variant][2].append(cpu)
                    if r == 0:
                        results[variant][0].append(list(mi.TensorXf(img).array))
                        if args.keep and seed == 0:
                            os.makedirs(args.keep, exist_ok=True)
                            mi.util.write_bitmap(os.path.join(args.keep, variant + ".png"), img)
        if args.keep:
            mi.set_variant("scalar_rgb")
            mi.util.write_bitmap(os.path.join(args.keep, "curvefold.png"),
                                 mi.TensorXf(cf_img[0], shape=(HEIGHT, WIDTH, 3)))

    cf_mean = mean(cf_img[0] + cf_img[1])
    noise_cf = mse(cf_img[0], cf_img[1]) / 2
    out = {"bench": "render_vs_mitsuba", "threads": args.threads, "rounds": args.rounds, "width": WIDTH, "height": HEIGHT, "spp": args.spp,
           "triangles": triangles, "load_1min": load, "curvefold_samples_per_s": round(max(cf_rate), 1)}
    cf_cpu_best = max(cf_cpu) if all(c == c for c in cf_cpu) else None  # NaN: not reported
    if cf_cpu_best:
        out["curvefold_samples_per_cpu_s"] = round(cf_cpu_best, 1)
    out["camera_rays_untraced_share"] = round(max(shares), 4)
    out["curvefold_all_traced_samples_per_s"] = round(max(all_rate), 1)
    all_cpu_best = max(all_cpu) if all(c == c for c in all_cpu) else None
    if all_cpu_best:
        out["curvefold_all_traced_samples_per_cpu_s"] = round(all_cpu_best, 1)
    print("curvefold answers %.1f%% of camera rays without Embree; tracing them all (same image%s): %.4g samples/s"
          % (100 * max(shares), "" if all_same else " NOT", max(all_rate)))
    print("no ratio restricted to the sheet's pixels: Mitsuba's render time is not split by pixel")
    ok = True
    for variant, (imgs, rates, cpus) in results.items():
        m_mean = mean(imgs[0] + imgs[1])
        noise_m = mse(imgs[0], imgs[1]) / 2
        # Independent noise: E|a - b|^2 = var_a + var_b, each var from seed pairs.
        cross_err = (mse(cf_img[0], imgs[0]) + mse(cf_img[1], imgs[1])) / 2
        noise_ratio = cross_err / (noise_cf + noise_m)
        mean_ratio = cf_mean / m_mean
        short = variant.replace("_ad", "").replace("_rgb", "")
        cpu_note = ("curvefold %.4g (%.2fx)" % (cf_cpu_best, cf_cpu_best / max(cpus)) if cf_cpu_best
                    else "curvefold not reported")
        print("%s: %.4g samples/s; curvefold %.4g samples/s (%.2fx); per CPU-second %.4g, %s; "
              "mean curvefold/mitsuba %.4f; cross error / noise %.3f"
              % (variant, max(rates), max(cf_rate), max(cf_rate) / max(rates), max(cpus), cpu_note, mean_ratio,
                 noise_ratio))
        out["mitsuba_%s_samples_per_s" % short] = round(max(rates), 1)
        out["over_mitsuba_%s" % short] = round(max(cf_rate) / max(rates), 3)
        out["mitsuba_%s_samples_per_cpu_s" % short] = round(max(cpus), 1)
        if cf_cpu_best:
            out["over_mitsuba_%s_cpu" % short] = round(cf_cpu_best / max(cpus), 3)
        out["over_mitsuba_%s_all_traced" % short] = round(max(all_rate) / max(rates), 3)
        if all_cpu_best:
            out["over_mitsuba_%s_all_traced_cpu" % short] = round(all_cpu_best / max(cpus), 3)
        out["mean_ratio_%s" % short] = round(mean_ratio, 4)
        out["error_over_noise_%s" % short] = round(noise_ratio, 3)
        ok = ok and abs(mean_ratio - 1) <= 0.02 and noise_ratio <= 1.15
    out["all_traced_same_image"] = all_same
    out["images_agree"] = ok
    print(json.dumps(out, separators=(",", ":")))
    return 0 if ok and all_same else 1


if __name__ == "__main__":
    sys.exit(main())
