#!/usr/bin/python3
"""A surface-tension model's scorecard: every Morris case and the KE test, beside the built-in models.

    scorecard.py MODEL [MODEL ...] --build BUILD [--out DIR] [--results DIR] [--quick] [--jobs N]

Runs each named model (its registered name: solver/surface_tension/surface_tension.cpp, see
docs/adding_a_surface_tension_model.md) through
  equilibrium rod at 25 and 50 across (t = 2): pressure-jump error against sigma/R, its observed
      order, the late parasitic capillary number;
  square droplet at 40 across (t = 3): jump error against the equal-area circle, equivalent radius;
  oscillating rod at 50 across, mu = 0.005 (t = 1): period of the deformation moment against the
      viscous mode-2 period (reference/viscous_rod.py);
  static flat interface, quintic hdx 1.5, mu = 0.01, seed 1 (t = 0.5): log10 KE(end) / KE(0);
  cost: particle-steps per second over the Morris runs (one OpenMP thread each);
and prints a table with the built-in models' scores taken from the stored full results
(--results, default reports/results: the same configurations) beside it. A built-in model named
on the command line is run as well: its column and the stored one should agree (a check that
the stored results still describe the code). The runs go to DIR/MODEL/ (default
build/scorecard) and are reused when complete and newer than the programs, as `make report` does.
--quick: the short versions (rod and square at t = 0.4 / 0.6 at 25 / 40 across, oscillating rod
at 25 across, KE test to t = 0.2) of the named models only, with no stored columns.
Writes DIR/scorecard.md and DIR/scorecard.csv.
"""
import argparse
import concurrent.futures
import csv
import math
import pathlib
import sys
import threading

import cases
import make_report
from compare import as_number as number
from convergence import observed_order
from morris_runs import summary_rows
from study_io import read_rows, table_path

sys.path.insert(0, str(make_report.SOURCE / "reference"))
import viscous_rod  # noqa: E402
from report_layout import table_head  # noqa: E402

CASES = cases.CASES_DIR
BUILT_IN = ("csf", "stress", "singularity_free")
OSCILLATION_MU = 0.005
T_VISCOUS = 2 * math.pi / viscous_rod.viscous_rod_mode(2, 1.0, 1.0, OSCILLATION_MU, 0.2)[0]  # §6.5: R 0.2, rho = sigma = 1


def studies(model, quick):
    """The runs of one model's scorecard, as Study entries (reports/cases.py) (quick: their short versions)."""
    morris = lambda case, n, extra=(): cases.Study(
        f"{case}_n{n}", f"morris_{case}", "morris_study", (case, "{dir}", "--model", model, "--resolution", str(n), *extra),
        (case, "{dir}", "--model", model, "--quick", "--resolution", str(n), *extra), inputs=(str(CASES / f"morris/{case}.toml"),))
    rod_resolutions = (25,) if quick else (25, 50)
    return [morris("equilibrium_rod", n) for n in rod_resolutions] + [
        morris("square_droplet", 40),
        morris("oscillating_rod", 25 if quick else 50, ("--mu", str(OSCILLATION_MU))),
        cases.Study("static_interface", "static_interface", "static_interface_study",
                    ("{dir}", "--model", model, "--kernel", "quintic", "--base-h", "--mu", "0.01", "--seed", "1"),
                    ("{dir}", "--model", model, "--kernel", "quintic", "--stages", "1.5/1.5/1.5", "--quick",
                     "--mu", "0.01", "--seed", "1"), inputs=(str(CASES / "static_interface/static_flat_interface.toml"),))]


def static_rows(dirs):
    rows = []
    for d in dirs:
        path = pathlib.Path(d) / "static_interface_summary.csv"
        if table_path(path):
            rows += read_rows(path)
    return rows


def pick(rows, **wanted):
    """The one row whose columns match (numbers compared as numbers), or None; two matches are an error."""
    found = [row for row in rows
             if all(number(row.get(k)) == v if isinstance(v, float) else row.get(k) == v for k, v in wanted.items())]
    if len(found) > 1:
        sys.exit(f"scorecard: {len(found)} results match {wanted}: {', '.join(r['label'] for r in found)}")
    return found[0] if found else None


def scores(model, morris, static, quick):
    """{metric: value} of one model from its Morris summary rows and static-interface rows (None: not run)."""
    f = lambda row, column: number(row[column]) if row else None
    scheme = dict(model=model, kernel="quintic", hdx=1.5)  # the Morris cases' scheme (docs/formulation.md §6.3-6.5)
    rods = [pick(morris, case="equilibrium_rod", particles_across=float(n), mu=0.05, **scheme)
            for n in ((25,) if quick else (25, 50))]
    errors = [f(r, "pressure_jump") / f(r, "pressure_jump_expected") - 1 if r else None for r in rods]
    square = pick(morris, case="square_droplet", particles_across=40.0, mu=0.05, **scheme)
    oscillation = pick(morris, case="oscillating_rod", particles_across=25.0 if quick else 50.0, mu=OSCILLATION_MU,
                       **scheme)
    ke = pick(static, model=model, kernel="quintic", hdx=1.5, hdx_normal=1.5, hdx_curvature=1.5, seed=1.0, mu=0.01,
              shifting=0.0)
    runs = [r for r in rods + [square, oscillation] if r]
    wall = sum(f(r, "wall_seconds") for r in runs)
    period = f(oscillation, "period_deformation") if oscillation and oscillation["period_deformation"] else None
    square_radius = 0.3 / math.sqrt(math.pi)
    return {
        "rod jump error, coarse": errors[0],
        "rod jump error, 50 across": errors[1] if len(errors) > 1 else None,
        "rod observed order": (observed_order(errors[0], errors[1], 25, 50).value
                               if len(errors) > 1 and None not in errors else None),
        "rod capillary number (finest)": f(rods[-1], "capillary_number"),
        "square jump error, 40 across": (f(square, "pressure_jump") / f(square, "pressure_jump_expected") - 1) if square else None,
        "square equivalent radius error": (f(square, "equivalent_radius") / square_radius - 1) if square else None,
        "oscillation period error vs viscous": period / T_VISCOUS - 1 if period else None,
        "static interface dlog10 KE (mu 0.01)": f(ke, "log10_ke_growth"),
        "runs blown up": sum(r["status"] == "blown_up" for r in runs + ([ke] if ke else [])) if runs else None,
        "particle-steps per second (1 thread)": (sum(f(r, "steps") * f(r, "particles") for r in runs) / wall) if wall else None,
    }


def formatted(metric, value):
    if value is None:
        return "–"
    if "error" in metric:
        return f"{value:+.2%}"
    if "per second" in metric:
        return f"{value:.3g}"
    if "blown up" in metric:
        return f"{value:.0f}"
    return f"{value:.3g}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("models", nargs="+")
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("--out", type=pathlib.Path, default=None)
    parser.add_argument("--results", type=pathlib.Path, default=make_report.SOURCE / "reports" / "results")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    build = args.build.resolve()
    out = (args.out or build / "scorecard").resolve()
    lock = threading.Lock()
    mode = make_report.PLANS["quick" if args.quick else "full"]  # the studies' short or whole versions
    plan = [(model, s, out / model / s.name) for model in args.models for s in studies(model, args.quick)]
    pending = [(m, s, d) for m, s, d in plan if not make_report.reusable(s, build, d, mode)]
    print(f"scorecard: {len(plan)} runs, {len(pending)} to run into {out}", flush=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        statuses = list(pool.map(lambda p: make_report.run_study(p[1], build, p[2], mode, lock), pending))
    if any(statuses):
        sys.exit(f"scorecard: a run failed (logs in {out}/MODEL/NAME.log)")

    columns = []
    for model in args.models:
        dirs = [d for m, _, d in plan if m == model]
        columns.append((f"{model} (this run)", scores(model, summary_rows(dirs), static_rows(dirs), args.quick)))
    if not args.quick:
        stored = make_report.stored_results(args.results)
        morris = summary_rows([d for name, ds in stored.items() if name.startswith("morris_") for d in ds])
        static = static_rows(stored.get("static_interface", []))
        columns += [(f"{model} (stored)", scores(model, morris, static, False)) for model in BUILT_IN]
    metrics = list(columns[0][1])
    lines = table_head(["metric"] + [name for name, _ in columns])
    lines += [f"| {m} | " + " | ".join(formatted(m, c[m]) for _, c in columns) + " |" for m in metrics]
    note = (f"Errors are (ours - reference) / reference; the oscillation reference is the viscous mode-2 period "
            f"{T_VISCOUS:.4f} (mu = {OSCILLATION_MU}). Costs are from one OpenMP thread per run on the machine "
            f"that made each column, so they compare only within one column set.")
    text = "\n".join(["# Surface-tension model scorecard" + (" (quick)" if args.quick else ""), "", note, ""] + lines) + "\n"
    out.mkdir(parents=True, exist_ok=True)
    (out / "scorecard.md").write_text(text)
    with open(out / "scorecard.csv", "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["metric"] + [name for name, _ in columns])
        writer.writerows([m] + ["" if c[m] is None else f"{c[m]:.6g}" for _, c in columns] for m in metrics)
    print(text)


if __name__ == "__main__":
    main()
