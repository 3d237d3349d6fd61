#!/usr/bin/python3
"""Memory per particle of a whole run, 2D and 3D, for each neighbour-list pair storage and skin.

    /usr/bin/python3 benchmarks/memory_per_particle.py [--build build] [--threads 2]
                                                       [--out reports/results/speed/memory_f64]

The process: `sphst run` for a few steps of each configuration, its peak resident set (maximum
RSS, read with getrusage in a Python process of its own that does nothing else, so the figure is
that run's alone), divided by the particles. The configurations are the speed issue's:
  3D: the static sphere (verification/cases/sphere_3d/static_sphere.toml, Wendland C2, hdx 1.5, CSF) at 60
      particles across (216 000 particles);
  2D: the static flat interface with CSF, cubic spline, hdx 1.5 (the reference scene of
      bench_static_interface) at about 1e6 particles;
each with pair_storage "full" and "compact" and skin 0 and the default 0.1.
The list alone: the bench_sphere_3d and bench_static_interface counters list_bytes_per_particle,
list_bytes_per_pair and pairs_per_particle (NeighbourList::bytes, see
benchmarks/step_benchmark.hpp) at 30 across in 3D and 1e4 particles in 2D.
Writes OUT.json (every number, with the commit, date and machine) and OUT.md (the table).
"""
import argparse
import datetime
import json
import os
import pathlib
import platform
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SPHERE = ROOT / "verification/cases/sphere_3d/static_sphere.toml"
FLAT = ROOT / "verification/cases/static_interface/static_flat_interface.toml"
NX_2D = 708  # particles across 0.5: 2 x 708^2 = 1.0e6 particles (BM_Scaling's 1e6 instance)
CONFIGURATIONS = {
    "3D static sphere, 60 across": (SPHERE, ["discretization.dx=0.016666666666666666", "time.t_end=0.0015"]),
    "2D static flat interface, 1e6": (FLAT, [f"discretization.dx={0.5 / NX_2D!r}", 'discretization.kernel="cubic"',
                                             'physics.surface_tension={model="csf", sigma=1.0}',
                                             'interface.normal="difference"', 'interface.curvature="morris_corrected"',
                                             "time.t_end=1e-5"]),
}
STORAGES = ["full", "compact"]
SKINS = [0.0, 0.1]
LIST_BENCHMARKS = {  # the list counters: (executable, filter) per dimension and storage
    ("3D", "full"): ("bench_sphere_3d", "^BM_StaticSphere/0/1/1/0/"),
    ("3D", "compact"): ("bench_sphere_3d", "^BM_StaticSphere/0/1/1/1/"),
    ("2D", "full"): ("bench_static_interface", "^BM_Scaling/10000/1/0/"),
    ("2D", "compact"): ("bench_static_interface", "^BM_Scaling/10000/1/1/"),
}

# Runs argv in a child and prints the child's peak RSS in KiB (Linux ru_maxrss).
PEAK_RSS = ("import resource, subprocess, sys\n"
            "done = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)\n"
            "if done.returncode: sys.exit(done.stderr)\n"
            "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n")


def peak_rss_kib(argv):
    done = subprocess.run([sys.executable, "-c", PEAK_RSS, *argv], capture_output=True, text=True)
    if done.returncode:
        sys.exit(f"memory_per_particle: {' '.join(argv)} failed: {done.stderr.strip()}")
    return int(done.stdout.strip())


def run_configuration(build, threads, scene, overrides, storage, skin):
    with tempfile.TemporaryDirectory() as out:
        settings = overrides + [f'discretization.pair_storage="{storage}"', f"discretization.skin={skin}",
                                "output.every=1000000"]
        kib = peak_rss_kib([str(build / "solver/sphst"), "run", str(scene), "--out", out, "--overwrite",
                            "--threads", str(threads), "--set", *settings])
        summary = json.loads((pathlib.Path(out) / "summary.json").read_text())
    return {"storage": storage, "skin": skin, "particles": summary["particles"], "steps": summary["steps"],
            "max_rss_bytes": kib * 1024, "bytes_per_particle": kib * 1024 / summary["particles"],
            "commit": summary["provenance"]["git_commit"]}


def list_counters(build, executable, pattern):
    done = subprocess.run([str(build / "benchmarks" / executable), f"--benchmark_filter={pattern}",
                           "--benchmark_min_time=0.2", "--benchmark_format=json"], capture_output=True, text=True,
                          check=True)
    bench = json.loads(done.stdout)["benchmarks"][0]
    return {key: bench[key] for key in ("pairs_per_particle", "candidates_per_particle", "list_bytes_per_particle",
                                        "list_bytes_per_pair")}


def markdown(result):
    lines = [f"# Memory per particle (commit {result['commit']}, {result['date']}, {result['machine']})", "",
             "Peak resident set of a whole `sphst run` (a few steps, output off) over its particles;",
             "`benchmarks/memory_per_particle.py` made this file and its JSON.", "",
             "| configuration | particles | pair storage | skin | bytes per particle |", "|---|---:|---|---:|---:|"]
    for name, runs in result["runs"].items():
        for r in runs:
            lines.append(f"| {name} | {r['particles']} | {r['storage']} | {r['skin']} | {r['bytes_per_particle']:.0f} |")
    lines += ["", "The neighbour list alone (the default skin; NeighbourList::bytes, its buffers' sizes):", "",
              "| dimension | pair storage | pairs per particle | candidates per particle | list bytes per particle | "
              "list bytes per pair |", "|---|---|---:|---:|---:|---:|"]
    for key, c in result["lists"].items():
        dim, storage = key.split(" ")
        lines.append(f"| {dim} | {storage} | {c['pairs_per_particle']:.1f} | {c['candidates_per_particle']:.1f} | "
                     f"{c['list_bytes_per_particle']:.0f} | {c['list_bytes_per_pair']:.1f} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=pathlib.Path, default=ROOT / "build")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "reports/results/speed/memory_f64")
    args = parser.parse_args()
    runs = {}
    for name, (scene, overrides) in CONFIGURATIONS.items():
        runs[name] = []
        for storage in STORAGES:
            for skin in SKINS:
                r = run_configuration(args.build, args.threads, scene, overrides, storage, skin)
                print(f"{name}: {storage}, skin {skin}: {r['bytes_per_particle']:.0f} bytes per particle", flush=True)
                runs[name].append(r)
    lists = {f"{dim} {storage}": list_counters(args.build, *LIST_BENCHMARKS[(dim, storage)])
             for dim, storage in LIST_BENCHMARKS}
    commits = {r["commit"] for rs in runs.values() for r in rs}
    result = {"commit": " ".join(sorted(commits)), "date": datetime.datetime.now().isoformat(timespec="seconds"),
              "machine": f"{platform.node()} {platform.processor() or platform.machine()}, {os.cpu_count()} cores",
              "threads": args.threads, "runs": runs, "lists": lists}
    args.out.with_suffix(".json").write_text(json.dumps(result, indent=2) + "\n")
    args.out.with_suffix(".md").write_text(markdown(result))
    print(f"wrote {args.out.with_suffix('.json')} and {args.out.with_suffix('.md')}")


if __name__ == "__main__":
    main()
