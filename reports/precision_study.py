#!/usr/bin/python3
"""Precision as a trade (issue 7): what single precision costs in accuracy and gains in speed.

    precision_study.py --build BUILD --out DIR [--kernels cubic,quintic] [--resolution 50] [--no-speed]
    precision_study.py --section OUT DIR     (OUT/precision.md from a study's DIR/precision.json)

Runs the same cases with the double build (sphst, morris_study) and the float build (sphst_f32,
morris_study_f32; CMake option SPHST_FLOAT), one thread each, and writes DIR/precision.md and
DIR/precision.json:
- curvature: `sphst geometry` on the equilibrium rod's initial particles (disc R = 0.25, Morris
  corrected curvature, difference normal): the RMS of kappa - 1/R over the reliable particles
  within h of the circle, relative to 1/R, and the largest |kappa_float - kappa_double| R;
- pressure jump: `morris_study equilibrium_rod` (CSF, hdx 1.5, t = 2, mu = 0.05): the error of
  the mean jump over t >= 1 against sigma / R;
- kinetic energy: the same runs' KE at the end and its largest relative difference between the
  precisions over the run;
- speed (unless --no-speed): bench_static_interface and bench_static_interface_f32, BM_TargetStep
  (the 5000-particle static interface, CSF, fixed dt 1.649e-4), 1 and 2 threads, the median of five
  repetitions, run one after the other in this process, in particle-steps per second.
A float run differs from the double run by round-off (about 6e-8 relative per operation) grown by
the dynamics: what matters is whether that difference is small against the discretisation error,
which the table puts side by side.
"""
import argparse
import json
import math
import os
import pathlib
import subprocess

import numpy as np

from study_io import read_record, read_rows
from report_layout import table_head

SOURCE = pathlib.Path(__file__).resolve().parents[1]
ROD = SOURCE / "verification/cases/morris/equilibrium_rod.toml"
ROD_CENTER, ROD_RADIUS = np.array([0.5, 0.5]), 0.25  # verification/cases/morris/equilibrium_rod.toml
PRECISIONS = {"double": "", "float": "_f32"}  # the suffix of each precision's programs
ENV = dict(os.environ, OMP_NUM_THREADS="1")


def run(command, log):
    with open(log, "w") as f:
        subprocess.run([str(c) for c in command], check=True, stdout=f, stderr=subprocess.STDOUT, env=ENV)


def geometry(build, suffix, kernel, n, out):
    """kappa, reliable and the distance to the circle of every particle (sphst geometry)."""
    folder = out / f"geometry_{kernel}_n{n}{suffix or '_f64'}"
    run([build / f"solver/sphst{suffix}", "geometry", ROD, "--out", folder, "--overwrite", "--threads", "1",
         "--set", f'discretization.kernel="{kernel}"', "--set", f"discretization.dx={1 / n!r}"], out / f"{folder.name}.log")
    rows = read_rows(folder / "geometry.csv")
    ids = np.array([int(r["id"]) for r in rows])
    order = np.argsort(ids)
    xy = np.array([[float(r["x"]), float(r["y"])] for r in rows])[order]
    return {"kappa": np.array([float(r["kappa"]) for r in rows])[order],
            "reliable": np.array([r["reliable"] == "1" for r in rows])[order],
            "distance": np.abs(np.linalg.norm(xy - ROD_CENTER, axis=1) - ROD_RADIUS)}


def rod(build, suffix, kernel, n, out):
    """The morris_study summary row and KE series of the equilibrium rod."""
    folder = out / f"rod_{kernel}_n{n}{suffix or '_f64'}"
    run([build / f"verification/morris_study{suffix}", "equilibrium_rod", folder, "--model", "csf", "--kernel", kernel,
         "--hdx", "1.5", "--resolution", n, "--study", f"precision{suffix or '_f64'}"], out / f"{folder.name}.log")
    row = next(r for r in read_rows(folder / "equilibrium_rod_summary.csv"))
    series = read_rows(folder / "equilibrium_rod_series.csv")
    return row, np.array([float(s["t"]) for s in series]), np.array([float(s["kinetic_energy"]) for s in series]), \
        read_record(folder)


def speed(build):
    """{(precision, kernel, threads): particle-steps per second} of BM_TargetStep."""
    out = {}
    for precision, suffix in PRECISIONS.items():
        result = subprocess.run([build / f"benchmarks/bench_static_interface{suffix}", "--benchmark_filter=BM_TargetStep",
                                 "--benchmark_format=json", "--benchmark_min_time=1", "--benchmark_repetitions=5",
                                 "--benchmark_report_aggregates_only=true"], check=True, capture_output=True, text=True)
        for b in (b for b in json.loads(result.stdout)["benchmarks"] if b["aggregate_name"] == "median"):
            kernel, threads = b["label"].split()[0], int(b["name"].split("/")[2])
            out[(precision, kernel, threads)] = b["items_per_second"]
    return out


def curvature_error(g, h):
    near = g["reliable"] & (g["distance"] < h)
    return math.sqrt(np.mean((g["kappa"][near] * ROD_RADIUS - 1) ** 2)), near


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--section", nargs=2, type=pathlib.Path, metavar=("OUT", "STUDY_DIR"),
                        help="only write OUT/precision.md from STUDY_DIR/precision.json")
    parser.add_argument("--kernels", default="cubic,quintic")
    parser.add_argument("--resolution", type=int, default=50)
    parser.add_argument("--no-speed", action="store_true")
    args = parser.parse_args()
    if args.section:
        (args.section[0] / "precision.md").write_text("\n".join(stored_section(args.section[1])) + "\n")
        return
    if not (args.build and args.out):
        parser.error("--build and --out are needed (or --section)")
    build, out, n = args.build.resolve(), args.out.resolve(), args.resolution
    out.mkdir(parents=True, exist_ok=True)
    h = 1.5 / n
    results, commits = [], set()
    for kernel in args.kernels.split(","):
        g = {p: geometry(build, s, kernel, n, out) for p, s in PRECISIONS.items()}
        r = {p: rod(build, s, kernel, n, out) for p, s in PRECISIONS.items()}
        commits |= {rec["provenance"]["git_commit"] for _, _, _, rec in r.values()}
        entry = {"kernel": kernel, "particles_across": n}
        for p in PRECISIONS:
            row, t, ke, _ = r[p]
            entry[p] = {"curvature_rms": curvature_error(g[p], h)[0],
                        "pressure_jump_error": float(row["pressure_jump"]) / float(row["pressure_jump_expected"]) - 1,
                        "ke_final": float(ke[-1]), "wall_seconds": float(row["wall_seconds"]), "steps": int(row["steps"]),
                        "status": row["status"]}
        _, near = curvature_error(g["double"], h)
        entry["kappa_difference_max"] = float(np.max(np.abs(g["float"]["kappa"] - g["double"]["kappa"])[near]) * ROD_RADIUS)
        (_, t_d, ke_d, _), (_, t_f, ke_f, _) = r["double"], r["float"]
        common = min(len(t_d), len(t_f))
        entry["ke_difference_max"] = float(np.max(np.abs(ke_f[:common] - ke_d[:common])) / np.max(ke_d[:common]))
        entry["steps_equal"] = entry["double"]["steps"] == entry["float"]["steps"]
        results.append(entry)
    speeds = {} if args.no_speed else speed(build)
    (out / "precision.json").write_text(json.dumps({"results": results, "git_commits": sorted(commits),
                                                    "speed": {f"{p} {k} {t}": v for (p, k, t), v in speeds.items()}},
                                                   indent=1) + "\n")
    (out / "precision.md").write_text("\n".join(section(results, speeds, n)) + "\n")


def stored_section(folder):
    """The section's markdown lines from a stored study (FOLDER/precision.json)."""
    stored = json.loads((pathlib.Path(folder) / "precision.json").read_text())
    speeds = {tuple(k.split()[:2]) + (int(k.split()[2]),): v for k, v in stored["speed"].items()}
    return section(stored["results"], speeds, stored["results"][0]["particles_across"])


def jump_difference(d, f):
    """|error_float - error_double|, or that they agree to the 6 significant digits morris_study writes."""
    difference = abs(f["pressure_jump_error"] - d["pressure_jump_error"])
    return f"{difference:.1e}" if difference > 0 else "equal to 6 digits"


def section(results, speeds, n):
    lines = ["## Precision: float against double", "",
             f"The same runs in double and in single precision (the `_f32` programs), {n} particles across, hdx 1.5, CSF, "
             "one thread (`reports/precision_study.py`). Curvature: RMS of κR − 1 over the reliable particles within h "
             "of the equilibrium rod's circle at t = 0, and the largest |κ_float − κ_double| R there. Pressure jump: "
             "the error of the mean jump over 1 ≤ t ≤ 2 against σ/R, and the difference of the two errors. KE: the largest "
             "difference of the kinetic-energy histories over the run, relative to the largest KE. Wall seconds of the "
             "whole morris_study run (one thread, the runs one after the other on a shared machine).", "",
             *table_head("| kernel | curvature RMS double | float | max κ difference | Δp error double | float | Δp difference | "
                         "KE at t = 2 double | float | max KE difference | steps equal | wall s double | float |")]
    for e in results:
        d, f = e["double"], e["float"]
        lines.append(f"| {e['kernel']} | {d['curvature_rms']:.3e} | {f['curvature_rms']:.3e} | {e['kappa_difference_max']:.2e} | "
                     f"{d['pressure_jump_error']:+.3%} | {f['pressure_jump_error']:+.3%} | {jump_difference(d, f)} | "
                     f"{d['ke_final']:.4e} | {f['ke_final']:.4e} | {e['ke_difference_max']:.2e} | "
                     f"{'yes' if e['steps_equal'] else 'no'} | {d['wall_seconds']:.1f} | {f['wall_seconds']:.1f} |")
    if speeds:
        lines += ["", "Speed of the 5000-particle static interface step (BM_TargetStep, CSF, fixed dt 1.649e-4), "
                  "particle-steps per second (median of five repetitions), measured one after the other in one run:", "",
                  *table_head("| kernel | threads | double | float | float / double |")]
        for kernel in sorted({k for _, k, _ in speeds}):
            for threads in sorted({t for _, _, t in speeds}):
                d, f = speeds[("double", kernel, threads)], speeds[("float", kernel, threads)]
                lines.append(f"| {kernel} | {threads} | {d / 1e6:.3f} M | {f / 1e6:.3f} M | {f / d:.2f} |")
    return lines


if __name__ == "__main__":
    main()
