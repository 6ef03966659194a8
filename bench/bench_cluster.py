#!/usr/bin/python3
"""Cluster labelling of 10^6 molecules: Coalesce (1 and 2 threads) against scipy and LAMMPS, in one run.

    /usr/bin/python3 bench/bench_cluster.py [--exe build/bench/coalesce_bench_cluster]
        [--n 1000000] [--repeats 5] [--runs 3] [--no-peers]

Makes peers-out/cluster/ with /work/shared/tools/peers/make_cluster_data.py when it is missing
(10^6 points at number density 0.03 in a periodic cube, 5 dense blobs of 10^4), then times
  - coalesce_bench_cluster --threads 1 and --threads 2 on cluster_<n>.dump (the first frame;
    reading excluded): the distance criterion (rc = 1.5, every component counted, singletons
    included) and the geometric ten Wolde-Frenkel criterion (rc = 1.5, >= 4 neighbours);
    medians of --repeats labellings after one untimed,
  - scipy cKDTree + connected_components (cluster_py.py: tree + pairs + components, medians of 3),
  - LAMMPS compute cluster/atom (in.cluster: "Loop time" of `run N` / N, atoms static, 1 rank),
and checks that every tool finds the same number of distance clusters (768,648 for the default
data). Coalesce's geometric count is its own: neither peer has that criterion.
The machine may be shared: load1 (the 1-minute load average when each run started) is printed
beside each figure and cpu_ms (process CPU time) beside Coalesce's; compare only rows of one run.
Target (from the issue): geometric <= 200 ms per frame on 2 cores. Results also go to
peers-out/results/cluster_coalesce.json.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

PY = "/usr/bin/python3"
TOOLS = "/work/shared/tools/peers"
TARGET_MS = 200.0


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def run(cmd, cwd=None):
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed (rc {p.returncode}):\n{p.stderr[-3000:]}")
    return p.stdout


def json_lines(stdout):
    return [json.loads(line) for line in stdout.splitlines() if line.strip().startswith("{")]


def coalesce(exe, dump, threads, repeats, runs):
    """Per criterion: the median over `runs` processes of each process's median."""
    rows = {}
    for _ in range(runs):
        load = loadavg()
        for r in json_lines(run([exe, dump, "--threads", str(threads), "--repeats", str(repeats),
                                 "--criteria", "distance,geometric"])):
            r["load1"] = load
            rows.setdefault(r["criterion"], []).append(r)
    out = {}
    for kind, rs in rows.items():
        counts = {(r["clusters"], r["largest"]) for r in rs}
        if len(counts) != 1:
            raise RuntimeError(f"{kind}: cluster counts differ between runs: {counts}")
        out[kind] = dict(rs[0], ms=statistics.median(r["ms_median"] for r in rs),
                         cpu_ms=statistics.median(r["cpu_ms_median"] for r in rs),
                         load1=max(r["load1"] for r in rs), runs=len(rs))
    return out


def scipy_peer(n, d):
    load = loadavg()
    r = json.loads(run([PY, os.path.join(TOOLS, "cluster_py.py"), "--n", str(n), "--dir", d])
                   .strip().splitlines()[-1])
    r["load1"] = load
    return r


def lammps_peer(n, d, runs, nrun=3):
    cmd = ["lmp", "-in", os.path.join(TOOLS, "in.cluster"), "-log", "none",
           "-var", "data", f"cluster_{n}.data", "-var", "dump", f"cluster_{n}.dump",
           "-var", "rc", "1.5", "-var", "nrun", str(nrun)]
    per_step, clusters, loads = [], None, []
    for _ in range(runs):
        loads.append(loadavg())
        so = run(cmd, cwd=d)
        loops = [float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+) on", so)]
        per_step.append(loops[1] / nrun)
        m = re.search(r"PHASE validate.*?Step Atoms c_cmax c_cc\s*\n\s*\d+\s+\d+\s+\S+\s+(\d+)",
                      so, re.S)
        clusters = int(m.group(1)) if m else None
    return dict(s=statistics.median(per_step), all=per_step, nclusters=clusters, load1=max(loads))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", default="build/bench/coalesce_bench_cluster")
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--dir", default="peers-out/cluster")
    ap.add_argument("--no-peers", action="store_true")
    a = ap.parse_args()
    dump = f"{a.dir}/cluster_{a.n}.dump"
    if not os.path.exists(dump):
        print(f"# making {a.dir} (make_cluster_data.py)", file=sys.stderr, flush=True)
        subprocess.run([PY, os.path.join(TOOLS, "make_cluster_data.py"), "--n", str(a.n),
                        "--outdir", a.dir], check=True)

    res = {"n": a.n, "coalesce": {}}
    for threads in (1, 2):
        res["coalesce"][threads] = coalesce(a.exe, dump, threads, a.repeats, a.runs)
        for kind, r in res["coalesce"][threads].items():
            print(f"# coalesce {kind} threads={threads}: {r['ms']:.1f} ms (cpu {r['cpu_ms']:.1f}), "
                  f"{r['clusters']} clusters, largest {r['largest']}, load1 {r['load1']:.1f}",
                  file=sys.stderr, flush=True)
    if not a.no_peers:
        res["scipy"] = scipy_peer(a.n, a.dir)
        print(f"# scipy: {res['scipy']['t_total']:.3f} s, {res['scipy']['nclusters']} clusters",
              file=sys.stderr, flush=True)
        res["lammps"] = lammps_peer(a.n, a.dir, a.runs)
        print(f"# lammps: {res['lammps']['s']:.3f} s/step, {res['lammps']['nclusters']} clusters",
              file=sys.stderr, flush=True)
    os.makedirs("peers-out/results", exist_ok=True)
    with open("peers-out/results/cluster_coalesce.json", "w") as f:
        json.dump(res, f, indent=1)

    peers = []
    if "scipy" in res:
        peers.append(("scipy cKDTree+cc", res["scipy"]["t_total"] * 1e3, res["scipy"]["nclusters"],
                      res["scipy"]["load1"]))
    if "lammps" in res:
        peers.append(("LAMMPS cluster/atom", res["lammps"]["s"] * 1e3, res["lammps"]["nclusters"],
                      res["lammps"]["load1"]))
    head = "| tool | criterion | threads | ms/frame | cpu ms | clusters | largest | load1 |"
    for name, *_ in peers:
        head += f" x vs {name} |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    reference = peers[0][2] if peers else None
    for threads, kinds in res["coalesce"].items():
        for kind, r in kinds.items():
            line = (f"| Coalesce | {kind} | {threads} | {r['ms']:.1f} | {r['cpu_ms']:.1f} | "
                    f"{r['clusters']} | {r['largest']} | {r['load1']:.1f} |")
            for _, ms, _, _ in peers:
                line += f" {ms / r['ms']:.2f} |"
            print(line)
    for name, ms, clusters, load in peers:
        print(f"| {name} | distance | 1 | {ms:.1f} | | {clusters} | | {load:.1f} |" +
              " |" * len(peers))
    distance = {r["distance"]["clusters"] for r in res["coalesce"].values()}
    counts = distance | {p[2] for p in peers}
    agree = len(counts) == 1
    print(f"\ndistance cluster counts agree: {'yes' if agree else 'NO'} ({sorted(counts)})")
    geometric = res["coalesce"][2]["geometric"]["ms"]
    print(f"geometric, 2 threads: {geometric:.1f} ms/frame, target <= {TARGET_MS:.0f}: "
          f"{'met' if geometric <= TARGET_MS else 'NOT met'}")
    if reference is not None and not agree:
        sys.exit(1)


if __name__ == "__main__":
    main()
