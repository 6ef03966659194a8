#!/usr/bin/python3
"""`coalesce analyze` against LAMMPS rerun (criteria 1+2) and the Python Hill reference, in one run.

    /usr/bin/python3 bench/bench_analyze.py [--coalesce build/app/coalesce]
        [--outdir peers-out/analyze] [--runs 3]

Makes peers-out/analyze/traj.dump when it is missing: a 19,683-atom x 150-frame LJ nucleation run
with LAMMPS (/work/shared/tools/lammps/in.nucleation_lj, data set A's state point: rho 0.04,
quench to T 0.75 with Langevin; frames every 3 tau for 447 tau, frame 0 included; the exact
command is GENERATION below). LAMMPS runs serially, 4 to 9 minutes on this 2-core machine
depending on its load, and writes the same bytes every time; the command and wall time go to
generation.json. Then it reads the file once to warm the page cache and times whole processes
(wall clock; peak RSS and CPU time from /usr/bin/time -v), back to back:
  - LAMMPS `rerun` with in.rerun_refs: distance and ten Wolde-Frenkel criteria at 1.5 sigma;
  - hill_reference.py --criterion hill (eps 1, sigma 1, mass 1, rc 2.5); it prints its own
    read / compute / write split, which is reported too;
  - coalesce analyze, full analysis (criteria + cluster geometry + tracking + flow groups +
    observables, every table), with all three criteria, with distance + geometric and with
    each criterion alone;
  - coalesce analyze --tables labels (the peers' work: criteria and one label per atom and
    frame, nothing else computed) with all three, with distance + geometric (what LAMMPS
    computes) and with hill (what the Python reference computes);
    --runs runs each, median reported. Every Coalesce run starts with an empty cache directory
    (XDG_CACHE_HOME), so its time includes the frame-index scan a first opening does.
Targets (from the issue): all three criteria, full analysis, <= 5 s; >= 10x LAMMPS and >= 10x
the Python reference, like for like (the labels-only runs); the full analysis' ratios are
printed too. Ratios are whole process against whole process.
Correctness, same run: compare_partitions.py between labels.csv of the all-three runs (full and
labels only) and LAMMPS's c_clu_dist / c_clu_tw and the Python CSV; each must end
'frames identical: 150/150'.
load1 (1-minute load average when a run started) is printed beside each figure: the machine may
be shared, compare only rows of one run. Results also go to OUTDIR/results.json.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

PY = "/usr/bin/python3"
LAMMPS_TOOLS = "/work/shared/tools/lammps"
NFRAMES = 150
NATOMS = 27 ** 3
# Data set A's state point (in.nucleation_lj's example) on a 27^3 lattice; 149 dump intervals
# because LAMMPS also dumps timestep 0. Every 600 steps = 3 tau: the 447 tau run covers
# nucleation (geometric clusters of >= 10 from frame 3 on) and growth to ~200 molecules.
GENERATION = {"rho": "0.04", "ncell": "27", "T": "0.75", "thermo": "langevin", "seed": "1234",
              "nrun": str(149 * 600), "every": "600", "centered": "0"}
COALESCE_CRITERIA = {
    "distance": "distance:cutoff=1.5",
    "geometric": "geometric:cutoff=1.5,neighbours=4",
    "hill": "hill:epsilon=1,sigma=1,mass=1,rc=2.5",
}
# Coalesce configurations timed: name -> criteria kinds.
# (name, criteria, --tables): the full analysis (criteria, cluster geometry, tracking, flow
# groups, observables) writes every table; the "labels only" rows do what the peers do:
# compute the criteria and write one label per atom and frame (--tables labels streams them,
# computing nothing else). The ratio targets compare like with like, the labels-only rows.
CONFIGS = [
    ("all three", ["distance", "geometric", "hill"], None),
    ("distance + geometric", ["distance", "geometric"], None),
    ("distance", ["distance"], None),
    ("geometric", ["geometric"], None),
    ("hill", ["hill"], None),
    ("all three, labels only", ["distance", "geometric", "hill"], "labels"),
    ("distance + geometric, labels only", ["distance", "geometric"], "labels"),
    ("hill, labels only", ["hill"], "labels"),
]
TARGET_ALL_S = 5.0
TARGET_RATIO = 10.0


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


PROGRESS = re.compile(r"^(\S[^:]*): (\d+ %|done)$")


def timed(cmd, log_path, env=None):
    """Run cmd under /usr/bin/time -v. Returns ({wall, cpu, rss_mb, load1, phases}, stdout);
    phases: seconds from the start at which each progress phase ('NAME: 12 %' on stderr,
    as the coalesce CLI reports) first appeared, to split a run into reading / clustering /
    writing without instrumenting it."""
    load = loadavg()
    phases = {}
    with tempfile.TemporaryFile("w+") as out:
        t0 = time.perf_counter()
        p = subprocess.Popen(["/usr/bin/time", "-v", *cmd], stdout=out, stderr=subprocess.PIPE,
                             text=True, env=None if env is None else {**os.environ, **env})
        err = []
        for line in p.stderr:
            m = PROGRESS.match(line.rstrip("\n"))
            if m and m.group(1) not in phases:
                phases[m.group(1)] = time.perf_counter() - t0
            err.append(line)
        p.wait()
        wall = time.perf_counter() - t0
        out.seek(0)
        stdout = out.read()
    stderr = "".join(err)
    with open(log_path, "w") as f:
        f.write(" ".join(cmd) + "\n--- stdout\n" + stdout + "\n--- stderr\n" + stderr)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed (rc {p.returncode}), see {log_path}:\n"
                           f"{stderr[-3000:]}")

    def field(name):
        m = re.search(re.escape(name) + r":\s*([0-9.]+)", stderr)
        if m is None:
            raise RuntimeError(f"/usr/bin/time printed no '{name}' for {cmd[0]}")
        return float(m.group(1))

    cpu = field("User time (seconds)") + field("System time (seconds)")
    rss_mb = field("Maximum resident set size (kbytes)") / 1024.0
    return {"wall": wall, "cpu": cpu, "rss_mb": rss_mb, "load1": load, "phases": phases}, stdout


def generate(traj, outdir):
    """Run the LAMMPS nucleation input into a temporary prefix, then rename: a killed run
    leaves no traj.dump that looks complete."""
    prefix = os.path.join(outdir, "traj.partial")
    cmd = ["nice", "lmp", "-in", os.path.join(LAMMPS_TOOLS, "in.nucleation_lj"),
           "-log", os.path.join(outdir, "log.lammps"), "-screen", "none"]
    for key, value in GENERATION.items():
        cmd += ["-var", key, value]
    cmd += ["-var", "out", prefix]
    print(f"# making {traj} with LAMMPS (4 to 9 minutes):\n#   {' '.join(cmd)}", file=sys.stderr,
          flush=True)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True)
    wall = time.perf_counter() - t0
    os.replace(prefix + ".dump", traj)
    os.replace(prefix + ".final.data", os.path.join(outdir, "traj.final.data"))
    with open(os.path.join(outdir, "generation.json"), "w") as f:
        json.dump({"command": cmd, "wall_s": wall}, f, indent=1)


def scan(traj):
    """Read the file once (warms the page cache) and return its timesteps."""
    steps = []
    with open(traj, "rb") as f:
        expect_step = False
        for line in f:
            if expect_step:
                steps.append(int(line))
                expect_step = False
            elif line.startswith(b"ITEM: TIMESTEP"):
                expect_step = True
    return steps


def run_lammps(traj, work):
    out = os.path.join(work, "ref_lammps.dump")
    log = os.path.join(work, "rerun.log")
    cmd = ["lmp", "-in", os.path.join(LAMMPS_TOOLS, "in.rerun_refs"), "-log", log,
           "-var", "dump", os.path.abspath(traj), "-var", "first", "0", "-var", "ntypes", "1",
           "-var", "out", out]
    stats, _ = timed(cmd, os.path.join(work, "lammps.out"))
    with open(log) as f:
        m = re.search(r"Loop time of ([0-9.eE+-]+)", f.read())
    stats["loop"] = float(m.group(1)) if m else None
    return stats, out


def run_python(traj, work):
    out = os.path.join(work, "hill_reference.csv")
    cmd = [PY, os.path.join(LAMMPS_TOOLS, "hill_reference.py"), traj, "--criterion", "hill",
           "--eps", "1", "--sigma", "1", "--rc", "2.5", "--mass", "1", "1", "--quiet",
           "--csv", out]
    stats, stdout = timed(cmd, os.path.join(work, "hill_reference.out"))
    m = re.search(r"time read ([0-9.]+) s, compute ([0-9.]+) s, write ([0-9.]+) s", stdout)
    if m is None:
        raise RuntimeError("hill_reference.py printed no timing line:\n" + stdout[-2000:])
    stats["read"], stats["compute"], stats["write"] = (float(g) for g in m.groups())
    return stats, out


def run_coalesce(exe, traj, work, name, kinds, tables):
    folder = os.path.join(work, "coalesce",
                          name.replace(" + ", "+").replace(", ", "_").replace(" ", "-"))
    cache = folder + ".cache"
    for path in (folder, cache):
        shutil.rmtree(path, ignore_errors=True)
    os.makedirs(cache)
    cmd = [exe, "analyze", traj]
    for kind in kinds:
        cmd += ["--criterion", COALESCE_CRITERIA[kind]]
    cmd += ["--out", folder]
    if tables:
        cmd += ["--tables", tables]
    stats, _ = timed(cmd, folder + ".out", env={"XDG_CACHE_HOME": cache})
    for kind in kinds:
        labels = os.path.join(folder, kind, "labels.csv")
        if not os.path.isfile(labels):
            raise RuntimeError(f"{' '.join(cmd)} wrote no {labels}")
    return stats, folder


def phase_split(stats):
    """'start 0.01, indexing 0.15, clustering 3.20, writing distance 0.90, ...': each phase
    lasts until the next one starts, the last one until the process exits."""
    marks = sorted(stats["phases"].items(), key=lambda kv: kv[1])
    if not marks:
        return "no progress lines"
    ends = [t for _, t in marks[1:]] + [stats["wall"]]
    parts = [f"start {marks[0][1]:.2f}"]
    for (name, start), end in zip(marks, ends):
        word, _, rest = name.partition(" ")
        label = f"{word} {os.path.basename(rest)}" if word == "writing" else word
        parts.append(f"{label} {end - start:.2f}")
    return ", ".join(parts)


def compare(a, b, col_b=None):
    cmd = [PY, os.path.join(LAMMPS_TOOLS, "compare_partitions.py"), a, b, "--quiet"]
    if col_b:
        cmd += ["--col-b", col_b]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{p.stderr[-3000:]}")
    lines = p.stdout.strip().splitlines()
    m = re.fullmatch(r"frames identical: (\d+)/(\d+)", lines[-1]) if lines else None
    identical = bool(m) and m.group(1) == m.group(2) == str(NFRAMES)
    return lines, identical


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--coalesce", default="build/app/coalesce", help="the coalesce executable")
    ap.add_argument("--outdir", default="peers-out/analyze")
    ap.add_argument("--runs", type=int, default=3, help="timed runs per Coalesce configuration")
    a = ap.parse_args()
    exe = os.path.abspath(a.coalesce)
    if not os.access(exe, os.X_OK):
        sys.exit(f"{exe} is not an executable; build it or pass --coalesce")

    os.makedirs(a.outdir, exist_ok=True)
    traj = os.path.join(a.outdir, "traj.dump")
    if not os.path.exists(traj):
        generate(traj, a.outdir)
    steps = scan(traj)
    if len(steps) != NFRAMES or steps[0] != 0:
        sys.exit(f"{traj} has {len(steps)} frames starting at step {steps[:1]}; expected "
                 f"{NFRAMES} from step 0 (delete it to regenerate)")
    size_mb = os.path.getsize(traj) / 1e6
    work = os.path.join(a.outdir, "run")
    os.makedirs(work, exist_ok=True)

    print("# LAMMPS rerun ...", file=sys.stderr, flush=True)
    lammps, lammps_out = run_lammps(traj, work)
    print(f"#   {lammps['wall']:.2f} s load1={lammps['load1']:.2f}", file=sys.stderr, flush=True)
    print("# hill_reference.py ...", file=sys.stderr, flush=True)
    python, python_out = run_python(traj, work)
    print(f"#   {python['wall']:.2f} s (compute {python['compute']:.2f} s) "
          f"load1={python['load1']:.2f}", file=sys.stderr, flush=True)

    rows = []  # (name, kinds, runs, output folder of the last run)
    for name, kinds, tables in CONFIGS:
        runs, folder = [], None
        for r in range(a.runs):
            stats, folder = run_coalesce(exe, traj, work, name, kinds, tables)
            runs.append(stats)
            print(f"#   Coalesce {name} run {r}: {stats['wall']:.3f} s, cpu {stats['cpu']:.2f} s, "
                  f"load1={stats['load1']:.2f}", file=sys.stderr, flush=True)
        rows.append((name, kinds, runs, folder))

    def median(runs, key):
        return statistics.median(r[key] for r in runs)

    print(f"\nFile {traj}: {size_mb:.0f} MB, {len(steps)} frames x {NATOMS} atoms "
          f"(timesteps {steps[0]}..{steps[-1]})\n")
    print("| process | wall s | ms/frame | CPU s | peak RSS MB | x LAMMPS | x Python | load1 |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    print(f"| LAMMPS rerun, distance + ten Wolde (serial) | {lammps['wall']:.2f} | "
          f"{1000 * lammps['wall'] / NFRAMES:.1f} | {lammps['cpu']:.2f} | {lammps['rss_mb']:.0f} | "
          f"| | {lammps['load1']:.1f} |")
    print(f"| hill_reference.py, hill | {python['wall']:.2f} | "
          f"{1000 * python['wall'] / NFRAMES:.1f} | {python['cpu']:.2f} | {python['rss_mb']:.0f} | "
          f"| | {python['load1']:.1f} |")
    medians = {}
    for name, kinds, runs, _ in rows:
        t = median(runs, "wall")
        medians[name] = t
        print(f"| Coalesce analyze, {name} (median of {len(runs)}) | {t:.3f} | "
              f"{1000 * t / NFRAMES:.1f} | {median(runs, 'cpu'):.2f} | "
              f"{median(runs, 'rss_mb'):.0f} | {lammps['wall'] / t:.1f} | "
              f"{python['wall'] / t:.1f} | {median(runs, 'load1'):.1f} |")
    print(f"\nLAMMPS rerun loop time (its log): {lammps['loop']:.2f} s "
          f"({1000 * lammps['loop'] / NFRAMES:.1f} ms/frame)")
    print(f"hill_reference.py: read {python['read']:.2f} s, compute {python['compute']:.2f} s "
          f"({1000 * python['compute'] / NFRAMES:.1f} ms/frame), write {python['write']:.2f} s; "
          f"compute alone / Coalesce hill run: {python['compute'] / medians['hill']:.1f}x")
    print("\nCoalesce phases (from its progress lines; the run of median wall time), s:")
    for name, _, runs, _ in rows:
        print(f"  {name}: {phase_split(sorted(runs, key=lambda r: r['wall'])[len(runs) // 2])}")

    x_lammps = lammps["wall"] / medians["distance + geometric, labels only"]
    x_python = python["wall"] / medians["hill, labels only"]
    checks = [
        ("all three criteria, full analysis <= 5 s", medians["all three"],
         medians["all three"] <= TARGET_ALL_S),
        (">= 10x LAMMPS rerun (distance + geometric, labels only)", x_lammps,
         x_lammps >= TARGET_RATIO),
        (">= 10x hill_reference.py (hill, labels only)", x_python, x_python >= TARGET_RATIO),
    ]
    print(f"\nFull analysis against the peers (far more work than theirs): x LAMMPS "
          f"{lammps['wall'] / medians['distance + geometric']:.1f}, x Python "
          f"{python['wall'] / medians['hill']:.1f}")
    # Both the full analysis and the labels-only pass the targets are judged on must agree
    # with the peers frame by frame.
    all_folder = rows[0][3]
    labels_folder = next(folder for name, _, _, folder in rows if name == "all three, labels only")
    comparisons = []
    for run_name, folder in (("all three", all_folder), ("all three, labels only", labels_folder)):
        comparisons += [
            (f"{run_name}: distance vs LAMMPS c_clu_dist",
             os.path.join(folder, "distance", "labels.csv"), lammps_out, "c_clu_dist"),
            (f"{run_name}: geometric vs LAMMPS c_clu_tw",
             os.path.join(folder, "geometric", "labels.csv"), lammps_out, "c_clu_tw"),
            (f"{run_name}: hill vs hill_reference.py", os.path.join(folder, "hill", "labels.csv"),
             python_out, None),
        ]
    print("\nCorrectness (compare_partitions.py, clusters >= 2):")
    results = []
    for what, ours, theirs, col in comparisons:
        lines, identical = compare(ours, theirs, col)
        for line in lines[-12:]:
            print(f"  {what}: {line}")
        checks.append((f"{what}: {NFRAMES}/{NFRAMES} frames identical", lines[-1], identical))
        results.append({"comparison": what, "output": lines, "identical": identical})

    print("\n| target | measured | result |")
    print("|---|---:|---|")
    for what, value, ok in checks:
        shown = f"{value:.2f}" if isinstance(value, float) else value
        print(f"| {what} | {shown} | {'PASS' if ok else 'FAIL'} |")

    with open(os.path.join(a.outdir, "results.json"), "w") as f:
        json.dump({"file": traj, "size_MB": size_mb, "frames": len(steps), "atoms": NATOMS,
                   "lammps": lammps, "python": python,
                   "coalesce": [{"name": n, "criteria": [COALESCE_CRITERIA[k] for k in ks],
                                 "runs": rs} for n, ks, rs, _ in rows],
                   "comparisons": results,
                   "checks": [{"target": w, "value": v, "pass": ok} for w, v, ok in checks]},
                  f, indent=1)
    sys.exit(0 if all(ok for _, _, ok in checks) else 1)


if __name__ == "__main__":
    main()
