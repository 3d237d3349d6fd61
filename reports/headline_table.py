#!/usr/bin/python3
"""The README's headline table: the three models' pressure jump on the equilibrium rod (Morris 2000; quintic,
hdx 1.5) at 25, 50 and 100 particles across, its error against sigma/R with the standard error of the time mean
(reports/estimators.py over the second half of each run), and the parasitic capillary number, from the stored
study reports/results/morris/equilibrium_rod (one commit, named under the table).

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
STUDY = ROOT / "reports" / "results" / "morris" / "equilibrium_rod"
BEGIN, END = "<!-- headline table: reports/headline_table.py -->", "<!-- end of headline table -->"
NAMES = {"csf": "CSF", "stress": "stress tensor", "singularity_free": "singularity-free"}


def table():
    series = {}
    for row in read_rows(STUDY / "equilibrium_rod_series.csv"):
        series.setdefault(row["label"], []).append((float(row["t"]), float(row["pressure_jump"])))
    runs = [r for r in read_rows(STUDY / "equilibrium_rod_summary.csv") if r["kernel"] == "quintic" and r["hdx"] == "1.5"]
    lines = table_head("| model | across | Δp | error vs σ/R = 4 (± standard error) | capillary number |")
    for model in NAMES:
        for run in sorted((r for r in runs if r["model"] == model), key=lambda r: int(r["particles_across"])):
            t_end = float(run["t_final"])
            mean, error = batch_mean([p for t, p in series[run["label"]] if t >= 0.5 * t_end])
            expected = float(run["pressure_jump_expected"])
            spread = f" ± {100 * error / expected:.2f}" if error is not None else ""
            lines.append(f"| {NAMES[model]} | {run['particles_across']} | {mean:.4f} | {100 * (mean / expected - 1):+.2f}{spread} % "
                         f"| {float(run['capillary_number']):.2e} |")
    record = read_record(STUDY)
    commit = record["provenance"]["git_commit"][:10]
    return "\n".join([BEGIN] + lines + ["", f"*`reports/results/morris/equilibrium_rod`, made at commit {commit}, t = 0 to "
                                        f"{t_end:g}, the mean over t ≥ {0.5 * t_end:g}; a result stored before physics "
                                        "fingerprints, so stale until it is regenerated (`reports/results/PROVENANCE.md`).*",
                                        END])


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
