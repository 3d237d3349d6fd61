#!/usr/bin/python3
"""The README's headline table: the three models' pressure jump on the equilibrium rod (Morris 2000; quintic,
hdx 1.5) at 25, 50 and 100 particles across, its error against sigma/R, and the parasitic capillary number from the
mean of the largest speed, each with the standard error of its time mean (reports/estimators.py over the second half
of each run), from the stored
study reports/results/morris/morris_equilibrium_rod (one commit, named under the table).

    headline_table.py [--check README.md]

Prints the table; --check: exit 1 unless README.md holds it verbatim between its markers.
"""
import argparse
import pathlib
import sys

from estimators import batch_mean
from study_io import read_record, read_rows
from report_layout import table_head

ROOT = pathlib.Path(__file__).resolve().parents[1]
STUDY = ROOT / "reports" / "results" / "morris" / "morris_equilibrium_rod"
BEGIN, END = "<!-- headline table: reports/headline_table.py -->", "<!-- end of headline table -->"
NAMES = {"csf": "CSF", "stress": "stress tensor", "singularity_free": "singularity-free"}


def table():
    series = {}
    for row in read_rows(STUDY / "equilibrium_rod_series.csv"):
        series.setdefault(row["label"], []).append((float(row["t"]), float(row["pressure_jump"]), float(row["max_speed"])))
    runs = [r for r in read_rows(STUDY / "equilibrium_rod_summary.csv") if r["kernel"] == "quintic" and r["hdx"] == "1.5"]
    lines = table_head("| model | across | Δp (± standard error) | error vs σ/R = 4 | capillary number μ v / σ (± standard error) |")
    for model in NAMES:
        for run in sorted((r for r in runs if r["model"] == model), key=lambda r: int(r["particles_across"])):
            t_end = float(run["t_final"])
            late = [s for s in series[run["label"]] if s[0] >= 0.5 * t_end]
            jump, jump_error = batch_mean(p for _, p, _ in late)
            speed, speed_error = batch_mean(v for _, _, v in late)
            expected, ca = float(run["pressure_jump_expected"]), float(run["mu"]) / float(run["sigma"])
            lines.append(f"| {NAMES[model]} | {run['particles_across']} | {jump:.4f}{spread(jump_error, '.4f')} | "
                         f"{100 * (jump / expected - 1):+.2f}{spread(jump_error and 100 * jump_error / expected, '.2f')} % | "
                         f"{ca * speed:.2e}{spread(speed_error and ca * speed_error, '.1e')} |")
    record = read_record(STUDY)
    commit = record["provenance"]["git_commit"][:10]
    fingerprint = record["provenance"].get("physics_fingerprint")
    state = (f"physics fingerprint {fingerprint}" if fingerprint else
             "a result stored before physics fingerprints, so stale until it is regenerated")
    return "\n".join([BEGIN] + lines + ["", f"*`reports/results/morris/morris_equilibrium_rod`, made at commit {commit}, t = 0 to "
                                        f"{t_end:g}; Δp and the largest speed v are means over t ≥ {0.5 * t_end:g}, each "
                                        f"with the standard error of its batch means; {state} "
                                        "(`reports/results/PROVENANCE.md`).*", END])


def spread(error, spec):
    return f" ± {error:{spec}}" if error is not None else ""


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", type=pathlib.Path, help="the README that must hold the table")
    args = parser.parse_args()
    text = table()
    if not args.check:
        print(text)
        return 0
    if text not in args.check.read_text():
        print(f"{args.check} does not hold the headline table as the stored results give it; it should read:\n{text}")
        return 1
    print(f"{args.check} holds the headline table of the stored results")
    return 0


if __name__ == "__main__":
    sys.exit(main())
