#!/usr/bin/python3
"""The drop-case gates' baselines: runs each gate's configuration with morris_study, measures what the gate measures
with its uncertainty (reports/estimators.py), and writes the bounds the gates read (verification/cases/CASE/gates.csv).

    gate_baselines.py --build BUILD [--out DIR] [--write [--loosen REASON]]

Each row of a gates.csv names a gate, its case, model, resolution (particles across), end time, viscosity (blank:
the plan's) and measure: `jump` (the pressure jump's time mean over the second half against Young-Laplace),
`period_viscous` or `period_inviscid` (the period of the deformation moment from crossings of its mean, against the
exact viscous mode-2 period of a 2D rod, reference/viscous_rod.py, or the inviscid linear one), both on a
morris_study run; `angles` (the three-phase lens: the largest relative error of its six triple-point angles against
the Neumann triangle's, on a three_phase_study run with the equal coefficients); `rms_amplitude` (the capillary
wave: the rms of (a - a_Prosperetti) / a0 over the samples, on a capillary_wave_study run; an error already, its
reference 0). The tool reruns that configuration
(the gate's own: same sampling, so a gate at the same commit measures the same number) and records

    error        the gate's measure / reference - 1
    uncertainty  its standard uncertainty: the standard error of the time mean (jump); the standard error of the
                 crossings' period (from its whole periods) and, as systematic, their period's difference from the damped fit's (period);
                 the angle measurement's resolution 2 dx / R_min over sqrt 3, a uniform error's standard deviation (angles);
                 the sampling's and, as systematic, the table's interpolation, the amplitude measure's error at t = 0 and
                 the periodic box's own departure from Prosperetti (rms_amplitude: the capillary-wave section's estimate)
    lower, upper the bounds: error within |error| + K x uncertainty of 0 on both sides (K = 3), except the lower bound
                 0 of the angles (the largest of absolute errors), of an rms and of a period: viscosity and a finite amplitude only lengthen the linear period, so a shorter period is
                 wrong whatever the resolution (this is what catches a doubled surface tension, 0.71 x the period)

An improvement (a smaller |error|) always passes and, rewritten, tightens the bounds. Without --write the tool prints the
new bounds beside the stored ones. --write stores them (every file or none), refusing a looser bound (lower below or upper above the stored
one) unless --loosen gives the reason, which goes into the file (and belongs in the commit message), and refusing a
build from an uncommitted tree.
"""
import argparse
import csv
import io
import math
import os
import pathlib
import subprocess
import sys

from cases import CASES_DIR, load_section
from estimators import Estimate, period_from_crossings
from morris_numbers import damped_fit, expected_jump, inviscid_period, jump_error_estimate, viscous_reference
from morris_runs import read_runs
from study_io import read_record, read_rows

K = 3.0
COLUMNS = ["gate", "case", "model", "across", "t_end", "mu", "measure", "reference", "error", "uncertainty", "k", "lower",
           "upper", "commit", "fingerprint"]
DEFINITION = COLUMNS[:7]  # what a row defines (mu: blank for the plan's); the tool writes the rest


def read_gates(path):
    """(comment lines, rows as dicts) of a gates.csv."""
    lines = path.read_text().splitlines()
    comments = [line for line in lines if line.startswith("#")]
    rows = list(csv.DictReader(line for line in lines if line and not line.startswith("#")))
    return comments, rows


def measure(run, kind):
    """(reference, the relative error as an Estimate) of the gate's measure on one run: the value the study's summary
    holds (what the C++ gate computes: the jump's time mean, the crossings' period), its uncertainty from the series."""
    if kind == "jump":
        reference = expected_jump(run)
        return reference, Estimate(run.num("pressure_jump") / reference - 1, jump_error_estimate(run).error)
    reference = viscous_reference(run)[0] if kind == "period_viscous" else inviscid_period(run)
    period = run.num("period_deformation")
    crossing = period_from_crossings(run.series["t"], run.series["deformation"])  # for its standard error
    fit = damped_fit(run)
    spread = abs(fit.period - period) if fit else math.nan
    return reference, Estimate(period / reference - 1, None if crossing.error is None else crossing.error / reference,
                               spread / reference)


def lens_measure(row):
    """(reference, the largest relative angle error as an Estimate) of a three_phase_study summary row: the study's
    largest_angle_error (the C++ gate's measure), its uncertainty the measurement's resolution 2 dx / R_min over
    sqrt 3 relative to the smallest Neumann angle."""
    resolution = 2 * float(row["dx"]) / min(float(row["r_02"]), float(row["r_12"]))  # radians
    smallest = min(float(row[f"neumann_{k}_deg"]) for k in range(3))
    return float(row["neumann_0_deg"]), Estimate(float(row["largest_angle_error"]), resolution / math.sqrt(3) / math.radians(smallest))


def bounds(kind, error):
    half = abs(error.value) + K * error.uncertainty
    return (0.0 if kind.startswith("period") or kind in ("angles", "rms_amplitude") else -half), half


def run_gate(build, out, row):
    """(reference, error Estimate, provenance) of one gate's configuration, run anew."""
    folder = out / f"{row['gate']}_{row['model']}"
    if row["case"] == "three_phase":
        command = [str(build / "verification" / "three_phase_study"), str(folder), "--model", row["model"], "--resolution",
                   row["across"], "--sigmas", "equal", "--t-end", row["t_end"]]
    elif row["case"] == "capillary_wave":
        command = [str(build / "verification" / "capillary_wave_study"), str(folder), "--model", row["model"],
                   "--resolution", row["across"], "--t-end", row["t_end"]]
    else:
        command = [str(build / "verification" / "morris_study"), row["case"], str(folder), "--model", row["model"],
                   "--resolution", row["across"], "--t-end", row["t_end"], "--study", "gate_baseline"] + \
            (["--mu", row["mu"]] if row["mu"] else [])
    done = subprocess.run(command, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    if done.returncode != 0:
        sys.exit(f"gate_baselines: {' '.join(command)} failed:\n{done.stdout}{done.stderr}")
    provenance = read_record(folder)["provenance"]
    if row["case"] == "three_phase":
        (summary,) = read_rows(folder / "neumann_lens_summary.csv")
        return (*lens_measure(summary), provenance)
    if row["case"] == "capillary_wave":
        capillary_wave = load_section("capillary_wave")
        ((summary, series),) = capillary_wave.read_runs([folder]).values()
        return 0.0, capillary_wave.rms_error_estimate(summary, series), provenance
    runs, _ = read_runs([folder], (row["case"],))
    (run,) = runs.values()
    return (*measure(run, row["measure"]), provenance)


def number(value):
    return f"{value:.6g}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("--out", type=pathlib.Path, help="where the runs go (default BUILD/gate_baselines)")
    parser.add_argument("--write", action="store_true", help="store the new bounds in the gates.csv files")
    parser.add_argument("--loosen", help="with --write: why a looser bound is right (recorded in the file)")
    args = parser.parse_args()
    build = args.build.resolve()
    out = (args.out or build / "gate_baselines").resolve()
    refused, written = [], {}
    for path in sorted(CASES_DIR.glob("*/gates.csv")):
        comments, rows = read_gates(path)
        new_rows = []
        for row in rows:
            reference, error, provenance = run_gate(build, out, row)
            lower, upper = (float(number(b)) for b in bounds(row["measure"], error))  # as stored: 6 digits
            old = (float(row["lower"]), float(row["upper"])) if row.get("lower") else None
            looser = old is not None and (lower < old[0] or upper > old[1])
            print(f"{path.parent.name}/{row['gate']} {row['model']}: error {error.text('+.4g', 100, ' %')}, bounds "
                  f"[{100 * lower:+.3g}, {100 * upper:+.3g}] %" + (f" (stored [{100 * old[0]:+.3g}, {100 * old[1]:+.3g}] %)" if old else "")
                  + (" LOOSER" if looser else ""), flush=True)
            if looser:
                refused.append(f"{path.parent.name}/{row['gate']} {row['model']}")
            new_rows.append({**{c: row[c] for c in DEFINITION}, "reference": number(reference), "error": number(error.value),
                             "uncertainty": number(error.uncertainty), "k": f"{K:g}", "lower": number(lower),
                             "upper": number(upper), "commit": provenance["git_commit"],
                             "fingerprint": provenance.get("physics_fingerprint", "")})
        loosened = args.loosen and any(r.startswith(f"{path.parent.name}/") for r in refused)
        kept = [c for c in comments if not c.startswith("# loosened:")] + ([f"# loosened: {args.loosen}"] if loosened else [])
        text = io.StringIO()
        writer = csv.DictWriter(text, COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(new_rows)
        written[path] = "\n".join(kept) + "\n" + text.getvalue()
    if not args.write:
        return
    # every file or none: a refusal anywhere leaves all of them as they were
    if refused and not args.loosen:
        sys.exit("gate_baselines: nothing written: looser bounds for " + ", ".join(refused) + " (give --loosen REASON)")
    dirty = [line for text in written.values() for line in text.splitlines() if "-dirty," in line]
    if dirty:
        sys.exit(f"gate_baselines: nothing written: built from an uncommitted tree ({dirty[0]}): commit, rebuild, rerun")
    for path, text in written.items():
        path.write_text(text)
        print(f"gate_baselines: wrote {path}", flush=True)

if __name__ == "__main__":
    main()
