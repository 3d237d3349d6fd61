#!/usr/bin/python3
"""Writes the static-interface KE gate baseline from full-study results.

    make_static_interface_gate.py OUT.csv STUDY_DIR [STUDY_DIR ...]

Each STUDY_DIR holds static_interface_summary.csv and provenance.json (reports/SCHEMA.md) written by
`static_interface_study`. A configuration (kernel, per-stage hdx, model, mu, shifting) enters the
gate set when the study found it stable for every seed: not blown up by t_end, final KE at or
below its start, no particle across the interface at any record. Its bound on
log10 KE(t_gate) - log10 KE(0) is the worst seed's value plus a margin of
max(0.1, 2 x (max - min over seeds)) decades: the gate reruns seed 1 with the study's code path,
so an unchanged code reproduces its number exactly; the seed spread measures how far an O(1)
change of the initial noise moves it, and the 0.1-decade floor (KE +26 %) keeps round-off-level
changes (compiler, summation order) from failing a run whose seeds happen to agree closely.
"""
import datetime
import pathlib
import sys
from collections import defaultdict

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "reports"))
from study_io import read_record, read_rows  # noqa: E402

KEY = ("kernel", "hdx", "hdx_normal", "hdx_curvature", "model", "mu", "shifting")


def read_study(directory):
    rows = read_rows(directory / "static_interface_summary.csv")
    record = read_record(directory)
    build = record["provenance"]
    provenance = [f"git_commit {build['git_commit']}", f"compiler {build['compiler']}",
                  f"cxx_flags {build['cxx_flags']}", f"command {record['command']}"]
    return rows, provenance


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    groups = defaultdict(list)
    provenance_lines = []
    for name in sys.argv[2:]:
        directory = pathlib.Path(name)
        rows, provenance = read_study(directory)
        provenance_lines.append(f"# study {directory.name}: " + "; ".join(provenance))
        for row in rows:
            groups[tuple(row[k] for k in KEY)].append(row)
    gate = []
    for key, rows in sorted(groups.items()):
        stable = all(r["status"] == "ok" and float(r["log10_ke_growth"]) <= 0 and int(r["max_crossed"]) == 0 for r in rows)
        if not stable:
            continue
        at_gate = [float(r["log10_ke_growth_at_gate"]) for r in rows]
        bound = max(at_gate) + max(0.1, 2 * (max(at_gate) - min(at_gate)))
        t_gate = 0.05
        gate.append(list(key) + ["1", f"{t_gate:g}", f"{bound:.4f}"])
    with open(out, "w") as f:
        f.write("# Static-interface KE regression gate (verification/test_static_interface_gate.cpp).\n")
        f.write(f"# Made by verification/cases/static_interface/make_static_interface_gate.py on {datetime.date.today()} from:\n")
        for line in provenance_lines:
            f.write(line + "\n")
        f.write("# Gate set: the configurations stable for every seed of the study (not blown up, final KE <= start,\n")
        f.write("# no interface crossing). bound = worst seed's log10 KE(t_gate) - log10 KE(0) + max(0.1, 2 x seed range).\n")
        f.write("# The gate runs seed 1 to t_gate.\n")
        f.write("kernel,hdx,hdx_normal,hdx_curvature,model,mu,shifting,seed,t_gate,bound\n")
        for row in gate:
            f.write(",".join(row) + "\n")
    print(f"{out}: {len(gate)} of {len(groups)} configurations in the gate set")


if __name__ == "__main__":
    main()
