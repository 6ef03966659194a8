#!/usr/bin/python3
"""`coalesce bench render` against ParaView's Point Gaussian sphere impostors, in one run.

    /usr/bin/python3 bench/bench_render.py [--coalesce build/app/coalesce]
        [--ns 1000000,4000000] [--frames 20] [--size 1280x720]

For each N: ParaView 5.11 (`pvbatch --force-offscreen-rendering pv_render.py --rep gaussian`,
from /work/shared/tools/peers; `apt-get install paraview python3-paraview xvfb`) and
`coalesce bench render --spheres N --scene random` with occlusion culling on and off, each in
a fresh `xvfb-run` process, back to back; then the crystal block (--crystal sites, seen
face-on) with culling on and off, the issue's culling benchmark. Both render N random spheres in the unit cube with radius 0.5 N^(-1/3) at the same
size, one warm-up frame, then FRAMES frames each after a 1 degree orbit, each finished with
glFinish; both report the median frame time. GL is whatever xvfb-run provides (Mesa
llvmpipe on the development machines). Prints a table with the ratio
(ParaView ms / Coalesce ms: above 1 means Coalesce is faster) and load1 beside each row;
the issue's targets: a ratio >= 2 at 10^6 and at 4*10^6; culling on >= 3x faster than off on
the 4*10^6 crystal block. Also, per N: ambient occlusion's extra frame time (culling on, --ao;
target <= 40 % at 10^6) and the frame times while the view moves (--budget 50, the view's
default frame budget: the level of detail the renderer settles at). --big N renders N random
spheres once more with culling on and reports the peak RSS (target: 10^7 within 24 GiB).
Coalesce draws with --anti-aliasing none throughout (its default is the view's 4x
multisampling): ParaView renders one sample per pixel, and so the ratios compare the same work.
"""
import argparse
import json
import os
import random
import subprocess
import sys

PEER = "/work/shared/tools/peers/pv_render.py"


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def json_line(cmd):
    # xvfb-run -a races with other jobs starting an X server: a random display number and
    # a retry, as the peer's own driver does.
    for _ in range(3):
        p = subprocess.run(["xvfb-run", "-a", "-n", str(random.randint(200, 900)), "-s",
                            "-screen 0 1920x1080x24"] + cmd, capture_output=True, text=True)
        for line in reversed(p.stdout.splitlines()):
            if line.startswith("{"):
                return json.loads(line)
    sys.exit(f"no result from {' '.join(cmd)}:\n{p.stdout}\n{p.stderr}")


def coalesce(a, n, scene, culling, *extra):
    load = loadavg()
    result = json_line([a.coalesce, "bench", "render", "--spheres", str(n), "--frames",
                        str(a.frames), "--size", a.size, "--scene", scene, "--culling", culling,
                        "--anti-aliasing", "none", *extra])
    print(f"# Coalesce n={n} {scene} culling {culling} {' '.join(extra)}: "
          f"{result['ms_median']:.1f} ms (load1 {load:.2f})", file=sys.stderr)
    return result, load


def peak_rss_gib(a, n):
    """Median frame time and peak resident memory of one culled run at N spheres."""
    p = subprocess.run(["xvfb-run", "-a", "-n", str(random.randint(200, 900)), "-s",
                        "-screen 0 1920x1080x24", "/usr/bin/time", "-f", "RSS_KB %M", a.coalesce,
                        "bench", "render", "--spheres", str(n), "--frames", "3", "--size", a.size,
                        "--culling", "on", "--anti-aliasing", "none"], capture_output=True,
                       text=True)
    line = next(l for l in reversed(p.stdout.splitlines()) if l.startswith("{"))
    rss = next(l for l in p.stderr.splitlines() if l.startswith("RSS_KB"))
    return json.loads(line), int(rss.split()[1]) / 2**20


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--coalesce", default="build/app/coalesce")
    ap.add_argument("--ns", default="1000000,4000000")
    ap.add_argument("--crystal", type=int, default=4000000,
                    help="sites of the crystal block for the culling on/off comparison")
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--big", type=int, default=0, help="also render this many spheres once")
    a = ap.parse_args()
    width, height = a.size.split("x")
    rows = []
    for n in [int(float(x)) for x in a.ns.split(",")]:
        load = loadavg()
        peer = json_line(["pvbatch", "--force-offscreen-rendering", PEER, "--n", str(n),
                          "--rep", "gaussian", "--frames", str(a.frames), "--width", width,
                          "--height", height])
        print(f"# ParaView n={n}: {peer['ms_median']:.1f} ms (load1 {load:.2f})", file=sys.stderr)
        on, on_load = coalesce(a, n, "random", "on")
        off, off_load = coalesce(a, n, "random", "off")
        ao, _ = coalesce(a, n, "random", "on", "--ao")
        moving, _ = coalesce(a, n, "random", "on", "--budget", "50")
        rows.append((n, peer, load, on, on_load, off, off_load, ao, moving))
    crystal_on, _ = coalesce(a, a.crystal, "crystal", "on")
    crystal_off, _ = coalesce(a, a.crystal, "crystal", "off")

    print(f"\nRandom spheres in the unit cube, {a.size}, median of {a.frames} frames, "
          f"GL: {rows[0][3]['gl_renderer']}\n")
    print("| N | ParaView ms | Coalesce culling on ms | cells drawn | spheres drawn | "
          "Coalesce culling off ms | ratio ParaView / Coalesce on | ratio / off | load1 |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for n, peer, load, on, on_load, off, off_load, _, _ in rows:
        print(f"| {n:,} | {peer['ms_median']:.1f} | {on['ms_median']:.1f} | "
              f"{on['cells_drawn']}/{on['cells']} | {on['spheres_drawn']:,} | "
              f"{off['ms_median']:.1f} | {peer['ms_median'] / on['ms_median']:.2f} | "
              f"{peer['ms_median'] / off['ms_median']:.2f} | "
              f"{load:.1f} / {on_load:.1f} / {off_load:.1f} |")
    print("\n| N | culling on ms | with ambient occlusion ms | AO extra | moving (budget 50 ms): "
          "median ms | max ms | pixel scale | sphere fraction |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n, _, _, on, _, _, _, ao, moving in rows:
        print(f"| {n:,} | {on['ms_median']:.1f} | {ao['ms_median']:.1f} | "
              f"{100 * (ao['ms_median'] / on['ms_median'] - 1):+.0f} % | "
              f"{moving['ms_median']:.1f} | {moving['ms_max']:.1f} | {moving['pixel_scale']:.2f} | "
              f"{moving['sphere_fraction']:.3f} |")
    if a.big:
        big, gib = peak_rss_gib(a, a.big)
        print(f"\n{a.big:,} random spheres, culling on: {big['ms_median']:.0f} ms per frame, "
              f"peak RSS {gib:.2f} GiB")
    print(f"\nCrystal block of {a.crystal:,} sites seen face-on: culling on "
          f"{crystal_on['ms_median']:.1f} ms ({crystal_on['cells_drawn']}/{crystal_on['cells']} "
          f"cells, {crystal_on['spheres_drawn']:,} spheres), off {crystal_off['ms_median']:.1f} ms: "
          f"{crystal_off['ms_median'] / crystal_on['ms_median']:.2f}x faster with culling")


if __name__ == "__main__":
    main()
