#!/usr/bin/python3
"""Accuracy against cost for the cases with an exact answer (issue 7; docs/formulation.md §3, §6.3, §6.5).

    section.py --build BUILD --out DIR [--case CASE] [--jobs N] [--models csf,...]
               [--kernels cubic,...] [--hdx 1.0,1.5] [--resolutions 25,50] [--no-report]
    section(OUT, STUDY_DIRS)  (the report's section, reports/cases.py)

CASE (default equilibrium_rod):
- equilibrium_rod: `morris_study equilibrium_rod` (t = 2, mu = 0.05); error |dp / (sigma/R) - 1|, dp the
  pressure jump averaged over t >= 1. The error of one run also carries the time fluctuation of the
  jump (a standard error of about 0.5 % of sigma/R at t = 2): targets below 1 % are not resolved.
- oscillating_rod: `morris_study oscillating_rod --mu 0.05` (t = 1); error |T / T_visc - 1|, T the
  period of the damped-sinusoid fit to the deformation D(t) (morris_numbers.damped_fit) and T_visc the
  exact viscous mode-2 period of that mu (reference/viscous_rod.py, 0.4032).
- circle: `geometry_convergence --subset cost` (one geometry evaluation on the lattice disc of radius
  0.25, difference normal, timed by repetition); two errors, each its own table and figure: circle
  (the RMS of kappa - 1/R over the reliable particles within h of the interface, relative to 1/R) and
  circle_mean (the delta-weighted mean curvature's error over the reliable band, relative to 1/R).

The first form runs every model x kernel x hdx x resolution of a Morris case (one run per folder
DIR/runs/NAME, reused when complete and newer than the program, as `make report` does; circle: one
study in DIR/study) and writes DIR/accuracy_cost.md and DIR/accuracy_cost.png. The second
(the report's) gives the section of every case from the given study folders and writes OUT/accuracy_cost_CASE.png
and .csv. Both give
the error against the cost (wall seconds; and particle-steps, or for the circle neighbour pairs, which
do not depend on the machine), the Pareto front (no other configuration is both cheaper and more
accurate), and for a few target errors the cheapest configuration that reaches each, over every run
and over the converging configurations only. Wall seconds are measured with --jobs runs at a time:
compare them within one study only.
"""
import argparse
import collections
import csv
import concurrent.futures
import dataclasses
import itertools
import json
import math
import pathlib
import threading
from dataclasses import dataclass

from figures import display_name, finish, plt  # noqa: E402

import cases  # noqa: E402
import make_report  # noqa: E402
from convergence import RESOLVED_SIGMAS, observed_order  # noqa: E402
from morris_numbers import damped_fit, jump_error_estimate, run_flags, viscous_reference  # noqa: E402
from morris_runs import read_runs  # noqa: E402
from report_layout import demote, table_head  # noqa: E402
from study_io import read_record, read_rows  # noqa: E402

COST_TABLE = "geometry_cost.csv"  # the circle study's table (geometry_convergence --subset cost)
MODEL_MARKERS = {"csf": "o", "singularity_free": "s", "stress": "^"}
FORM_MARKERS = {"morris_corrected": "o", "adami2010": "s", "difference": "^", "simple": "v"}


@dataclass
class Case:
    name: str
    title: str       # "equilibrium rod"
    what: str        # the error and how it is measured, for the section's first sentence ({t_end}, {mu}: the runs')
    error_label: str
    work: str        # label of the machine-independent cost
    targets: tuple
    markers: dict    # marker per config[0] (model or curvature form)


CASES = {c.name: c for c in (
    Case("equilibrium_rod", "equilibrium rod", "Pressure-jump error |Δp / (σ/R) − 1| (Δp the mean over the second half of "
         "the run, t_end = {t_end}, μ = {mu})",
         "|Δp / (σ/R) − 1|", "particle-steps", (0.10, 0.05, 0.02, 0.01), MODEL_MARKERS),
    Case("oscillating_rod", "oscillating rod", "Period error |T / T_visc − 1| (T of the damped-sinusoid fit to the "
         "deformation D(t) over 0.02 < t ≤ {t_end}, T_visc the exact viscous mode-2 period at μ = {mu}, "
         "reference/viscous_rod.py)",
         "|T / T_visc − 1|", "particle-steps", (0.20, 0.10, 0.05, 0.02, 0.01), MODEL_MARKERS),
    Case("circle", "curvature on a circle", "Pointwise curvature error: RMS of κ − 1/R over the reliable particles "
         "within h of the interface, relative to 1/R (lattice disc R = 0.25, difference normal, one geometry evaluation)",
         "RMS(κ − 1/R) R, within h", "neighbour pairs", (1.0, 0.5, 0.2, 0.1), FORM_MARKERS),
    Case("circle_mean", "interface-averaged curvature on a circle", "Error of the interface-averaged curvature "
         "|Σ κ V|n| / Σ V|n| − 1/R| R over the reliable particles within two normal supports of the interface (lattice "
         "disc R = 0.25, difference normal, one geometry evaluation)",
         "|mean κ − 1/R| R", "neighbour pairs", (0.05, 0.02, 0.01, 0.005, 0.002), FORM_MARKERS),
)}
STUDY_OF = {"equilibrium_rod": "equilibrium_rod", "oscillating_rod": "oscillating_rod", "circle": "circle",
            "circle_mean": "circle"}  # the study each case's numbers come from


def usage(folder):
    """The wall and CPU seconds make_report.run_study saved beside a study (None when it was run otherwise)."""
    try:
        return json.loads((pathlib.Path(folder) / make_report.USAGE).read_text())
    except (OSError, ValueError):
        return None


def point(config, n, error, wall, work, status, cpu=None, note="", meta=None, u=None):
    """One configuration at one resolution: config (the scheme without the resolution), n, error and its standard
    uncertainty u (None: unknown; 0: a deterministic value), costs, status; meta: what the section's text quotes
    (t_end, mu; the runner's niceness and load average)."""
    return {"config": tuple(config), "n": n, "error": error, "u": u, "wall": wall, "work": work, "status": status,
            "cpu": cpu, "note": note, "meta": meta or {}}


def morris_points(case, dirs):
    """One point per morris_study run of the case in the folders (a later folder's run replacing an earlier one's)."""
    runs, _ = read_runs(dirs)
    per_folder = collections.Counter(r.folder for r in runs.values())
    out = []
    for r in (r for r in runs.values() if r.case == case):
        config = (r.row["model"], r.row["kernel"], float(r.row["hdx"]))
        work = r.num("steps") * r.num("particles")
        status, note, u = r.row["status"], "", None
        if case == "equilibrium_rod":
            error = abs(r.num("pressure_jump") / r.num("pressure_jump_expected") - 1)
            u = jump_error_estimate(r).uncertainty if r.series else None
        else:
            fit = damped_fit(r) if status == "ok" else None
            reference = viscous_reference(r)
            if fit is None or reference is None:
                error, status = math.nan, status if status != "ok" else ("no series" if not r.series else "fit failed")
            else:
                relative = fit.estimate.scaled(1 / reference[0], -1.0)
                error, u = abs(relative.value), relative.uncertainty
                note = f"T {fit.period:.4g}, fit residual {fit.rms_relative:.2g}"
        flagged = run_flags(r) or []  # a run flagged unstable or not oscillating has no error to rank (reports/run_flags.py)
        if status == "ok" and any(f.startswith(("unstable", "no oscillation")) for f in flagged):
            status = "flagged"
        note = "; ".join([note] * bool(note) + flagged)
        used = (usage(r.folder) or {}) if per_folder[r.folder] == 1 else {}
        meta = {"t_end": f"{r.num('t_final'):g}", "mu": f"{r.mu:g}", "niceness": used.get("niceness"),
                "load": max(used.get("load_average_start", 0), used.get("load_average_end", 0)) if used else None}
        out.append(point(config, r.n, error, r.num("wall_seconds"), work, status, used.get("cpu_seconds"), note, meta, u))
    return out


CIRCLE_SUBSET = {"circle": "near", "circle_mean": "reliable"}  # the geometry study's particle subset of each error


def circle_points(case, dirs):
    """One point per kernel x hdx x curvature form x resolution of the circle study's table: the pointwise error
    within h of the interface (subset "near"), the delta-weighted mean over the whole reliable band ("reliable")."""
    rows = {}
    for d in dirs:
        rows.update({(r["kernel"], r["hdx_normal"], r["curvature"], r["dx"]): r for r in read_rows(pathlib.Path(d) / COST_TABLE)
                     if r["shape"] == "circle" and r["arrangement"] == "lattice" and r["subset"] == CIRCLE_SUBSET[case]
                     and r["series"] == "fixed_hdx" and float(r["hdx_normal"]) == float(r["hdx_curvature"])})
    out = []
    for r in rows.values():
        scale = float(r["kappa_scale"])
        error = abs(float(r["kappa_l2"] if case == "circle" else r["kappa_mean_error"])) / scale
        out.append(point((r["curvature"], r["kernel"], float(r["hdx_normal"])), round(1 / float(r["dx"])), error,
                         float(r["wall_seconds"]), float(r["pairs_normal"]) + float(r["pairs_curvature"]), "ok",
                         float(r["cpu_seconds"]), u=0.0))  # one deterministic evaluation: exact up to round-off
    return out


def points(case, dirs):
    return (circle_points if STUDY_OF[case] == "circle" else morris_points)(case, dirs)


def pareto(runs, cost):
    """The runs not dominated: no other run is both cheaper (or as cheap) and more accurate."""
    front, best = [], float("inf")
    for p in sorted(runs, key=lambda p: (p[cost], p["error"])):
        if p["error"] < best:
            front.append(p)
            best = p["error"]
    return front


def reaches(p, target):
    """The run's error is below the target by more than RESOLVED_SIGMAS of its uncertainties (an unknown one taken as
    0): an error within its noise of the target is not known to reach it."""
    return p["error"] + RESOLVED_SIGMAS * (p["u"] or 0.0) <= target


def cheapest(runs, target, cost):
    """The cheapest run that reaches the target (None when none does)."""
    return min((p for p in runs if reaches(p, target)), key=lambda p: (p[cost], p["error"]), default=None)


def mark_convergence(runs):
    """p["converging"]: the error of its configuration falls at every refinement (and there is one) by more than
    RESOLVED_SIGMAS of the two errors' uncertainties (convergence.observed_order resolves an order there); a
    configuration with a run that blew up or has no error at some resolution does not converge."""
    for p in runs:
        chain = [q for q in sorted(runs, key=lambda q: q["n"]) if q["config"] == p["config"]]
        p["converging"] = len(chain) > 1 and all(
            a["status"] == "ok" and b["status"] == "ok"
            and observed_order(a["error"], b["error"], a["n"], b["n"], a["u"], b["u"]).value is not None
            for a, b in zip(chain, chain[1:]))


def describe_config(config, case):
    a, kernel, hdx = config
    return f"{kernel} hdx {hdx:g} {a}" if STUDY_OF[case] == "circle" else f"{a} {kernel} hdx {hdx:g}"


def describe(p, case):
    return describe_config(p["config"], case) + (f", 1/dx = {p['n']}" if STUDY_OF[case] == "circle" else f", {p['n']} across")


def convergence_summary(runs, case):
    """How many configurations converge (named when few) and in how many the error grows at every refinement."""
    configs = sorted({p["config"] for p in runs}, key=str)
    errors = {c: [p["error"] if p["status"] == "ok" else math.nan for p in sorted(runs, key=lambda p: p["n"])
                  if p["config"] == c] for c in configs}
    converging = [c for c in configs if any(p.get("converging") for p in runs if p["config"] == c)]
    growing = [c for c, e in errors.items() if len(e) > 1 and all(b > a for a, b in zip(e, e[1:]))]
    named = ": " + "; ".join(describe_config(c, case) for c in converging) if 0 < len(converging) <= 16 else ""
    return (f"{len(converging)} of {len(configs)} configurations converge{named}; in {len(growing)} the error grows at "
            "every refinement.")


def target_rows(ok, case, time):
    """For each target error, the cheapest configuration in seconds (ok's "wall" or "cpu") and in work."""
    rows = []
    for target in CASES[case].targets:
        by_time, by_work = cheapest(ok, target, time), cheapest(ok, target, "work")
        label = f"{target:.{1 if target < 0.01 else 0}%}"
        if by_time is None:
            rows.append(f"| {label} | none reaches it | | | | | |")
            continue
        rows.append(f"| {label} | {describe(by_time, case)} | {error_text(by_time)} | {seconds(by_time[time])} | "
                    f"{describe(by_work, case)} | {error_text(by_work)} | {by_work['work']:.3g} |")
    return rows


def time_key(runs):
    """The runs' time cost: "cpu" (the CPU seconds of a one-thread process: its wall time on an idle core) when
    every run has it, else "wall"."""
    return "cpu" if runs and all(p["cpu"] is not None for p in runs) else "wall"


TIME_LABELS = {"wall": "wall seconds", "cpu": "CPU seconds"}
TIME_SHORT = {"wall": "wall", "cpu": "CPU"}


def seconds(value):
    return f"{value:.1f}" if value >= 0.95 else f"{value:.3g}"


def finite(p):
    return p["error"] == p["error"]


def error_text(p):
    """The error in percent ± its uncertainty ('–' without an error; no ± for a deterministic or unknown one)."""
    if not finite(p):
        return "–"
    return f"{p['error']:.2%}" + (f" ± {100 * p['u']:.2g} %" if p["u"] else "")


def joined(runs, key):
    """The runs' values of a meta key, joined ("?" when none has it)."""
    values = sorted({p["meta"][key] for p in runs if p["meta"].get(key) is not None}, key=lambda v: float(v))
    return ", ".join(values) or "?"


def case_section(case, runs, stem, out):
    """The case's markdown (returned) and its figure OUT/STEM.png."""
    c = CASES[case]
    mark_convergence(runs)
    ok = [p for p in runs if p["status"] == "ok" and finite(p)]
    work, time = c.work, time_key(ok)
    header = [*table_head(f"| target error | cheapest in {TIME_LABELS[time]} | error | {TIME_SHORT[time]} s | cheapest in {work} | error | {work} |")]
    what = c.what.format(t_end=joined(runs, "t_end"), mu=joined(runs, "mu"))
    lines = [f"## Accuracy against cost: {c.title}", "", f"{what} against the cost of the "
             + ("run. " if STUDY_OF[case] != "circle" else "evaluation (the normal and curvature stages on one thread, "
                "each sweeping the cell grid, which is built beforehand and not timed; the median of five batches of "
                "repetitions). ")
             + f"{len(runs)} {'runs' if STUDY_OF[case] != 'circle' else 'evaluations'}, {len(runs) - len(ok)} "
             + ("blown up or without a jump. " if case == "equilibrium_rod" else "blown up or without a fit. "
                if case == "oscillating_rod" else "without a value. ")]
    if case == "equilibrium_rod":
        lines[-1] += ("A single run's error can be small by chance (the error changes sign between resolutions, or does not "
                      "fall with resolution at all, as at hdx 1.0 where the curvature does not converge): the second table "
                      "keeps only configurations whose error falls at every refinement.")
    else:
        lines[-1] += ("A configuration (everything but the resolution) converges when its error falls at every refinement; "
                      "the second table keeps only those (a single run's error can be small by chance).")
    if case == "oscillating_rod":
        lines[-1] += (" T_visc is the period of the linear (small-amplitude) viscous mode; the initial field is of large "
                      "amplitude, so part of an error at the 1 % level may be nonlinear rather than discretisation error.")
    if time == "cpu":
        ratio = max((p["wall"] / p["cpu"] for p in ok if p["cpu"] > 0), default=1.0)
        nice = sorted({p["meta"]["niceness"] for p in ok if p["meta"].get("niceness") is not None})
        load = max((p["meta"]["load"] for p in ok if p["meta"].get("load") is not None), default=None)
        lines[-1] += (" Time is the CPU seconds (user + system) of the one-thread process: its wall time on an idle core. "
                      "The wall seconds (listed too) include any wait for a core: up to "
                      f"{ratio:.2g} times the CPU seconds here"
                      + (f" (the runs had niceness {', '.join(map(str, nice))}, the machine's load average reached "
                         f"{load:.1f})" if nice and load is not None else "") + ".")
    else:
        lines[-1] += (" Time is the wall seconds of the one-thread run (its CPU seconds were not recorded): they include "
                      "any wait for a core, so compare them within this study only.")
    lines += ["", convergence_summary(runs, case), "", "Every run:", ""] + header + target_rows(ok, case, time) + \
        ["", "Converging configurations only:", ""] + header + target_rows([p for p in ok if p["converging"]], case, time)
    cpu = any(p["cpu"] is not None for p in runs)
    notes = any(p["note"] for p in runs)
    lines += [""] + table_head(["configuration", "error", "wall s", work] + (["CPU s"] if cpu else [])
                               + ["status", "error falls with resolution", f"on the {TIME_SHORT[time]}-time Pareto front"]
                               + (["notes"] if notes else []))
    front = {describe(p, case) for p in pareto(ok, time)}
    shown = sorted(runs, key=lambda p: (p["error"] if finite(p) else 9, p["wall"]))
    write_csv(shown, case, front, out / f"{stem}.csv")
    if len(shown) > MAX_ROWS:  # the front, the converging configurations' finest runs and the failures only
        kept = front | {describe(p, case) for p in pareto([p for p in ok if p["converging"]], time)}
        finest = {}
        for p in ok:
            if p["converging"] and p["n"] > finest.get(p["config"], 0):
                finest[p["config"]] = p["n"]
        shown = [p for p in shown if describe(p, case) in kept or finest.get(p["config"]) == p["n"] or not finite(p)
                 or p["status"] != "ok"]
        lines[-2:-2] = [f"Of the {len(runs)} {'runs' if STUDY_OF[case] != 'circle' else 'evaluations'}, the "
                        "table lists those on either Pareto front (every run, converging configurations only), the finest "
                        f"run of each converging configuration and any without an error; all are in `{stem}.csv`.", ""]
    for p in shown:
        cells = [describe(p, case), error_text(p), seconds(p["wall"]), f"{p['work']:.3g}"]
        cells += [seconds(p["cpu"]) if p["cpu"] is not None else "–"] if cpu else []
        cells += [p["status"], "yes" if p.get("converging") else "no", "yes" if describe(p, case) in front else ""]
        cells += [p["note"]] if notes else []
        lines.append("| " + " | ".join(cells) + " |")
    plot(case, ok, time, out / f"{stem}.png")
    return lines


MAX_ROWS = 60  # a longer table of runs is cut to its informative rows (all of them in the CSV)


def write_csv(runs, case, front, path):
    """Every point of the case: configuration, resolution, error and its uncertainty, costs, status, convergence, front."""
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["configuration", "n", "error", "uncertainty", "wall_seconds", "cpu_seconds", CASES[case].work.replace(" ", "_"),
                      "status", "converging", "on_front", "note"])
        for p in runs:
            out.writerow([describe_config(p["config"], case), p["n"], f"{p['error']:.6g}",
                          "" if p["u"] is None else f"{p['u']:.6g}", f"{p['wall']:.6g}",
                          "" if p["cpu"] is None else f"{p['cpu']:.6g}", f"{p['work']:.6g}", p["status"],
                          int(bool(p.get("converging"))), int(describe(p, case) in front), p["note"]])


def plot(case, ok, time, path):
    c = CASES[case]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    kernels = sorted({p["config"][1] for p in ok})
    for ax, cost, label in ((axes[0], time, f"{TIME_LABELS[time]} (one thread)"), (axes[1], "work", c.work)):
        for i, kernel in enumerate(kernels):
            for first, marker in c.markers.items():
                for converging in (True, False):
                    chosen = [p for p in ok if p["config"][:2] == (first, kernel) and p["converging"] == converging]
                    if chosen:
                        ax.scatter([p[cost] for p in chosen], [p["error"] for p in chosen], marker=marker, alpha=0.8,
                                   color=f"C{i}" if converging else "none", edgecolors=f"C{i}",
                                   label=f"{display_name(first)}, {display_name(kernel)}" + ("" if converging else " (not converging)"))
        front = pareto(ok, cost)
        ax.step([p[cost] for p in front], [p["error"] for p in front], "k-", where="post", lw=1, label="Pareto front")
        ax.scatter([p[cost] for p in front], [p["error"] for p in front], s=90, facecolors="none", edgecolors="k", lw=0.8)
        converging = pareto([p for p in ok if p["converging"]], cost)
        if converging:
            ax.step([p[cost] for p in converging], [p["error"] for p in converging], color="0.4", ls="--", where="post",
                    lw=1, label="Pareto front of the converging configurations")
        ax.set(xscale="log", yscale="log", xlabel=label)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel(c.error_label)
    axes[1].legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    fig.suptitle(f"{c.title[0].upper() + c.title[1:]}: error against cost (filled: the configuration's error falls at "
                 "every refinement; hollow: it does not; circled: the Pareto front of every run)", fontsize=9)
    finish(fig, path, dpi=120, bbox_inches="tight")


def write_section(case, dirs, out, stem):
    lines = case_section(case, points(case, dirs), stem, out)
    (out / f"{stem}.md").write_text("\n".join(lines) + "\n")


RECORDS = {"equilibrium_rod": "accuracy_cost_equilibrium_rod", "oscillating_rod": "accuracy_cost_oscillating_rod",
           "circle": "geometry_convergence_cost"}  # each study's record (a quick plan's: + _quick, _fast)
INTRODUCTION = [
    "## Accuracy against cost", "",
    "For each case with an exact answer, the error of every configuration (surface-tension model or curvature form, "
    "kernel, hdx, resolution) against its cost, the Pareto front (the configurations no other one beats in both), and "
    "for a few target errors the cheapest configuration that reaches it. Time is measured on one thread "
    "(OMP_NUM_THREADS=1); the CPU seconds of the run's process where they were recorded (make_report's runner saves them "
    "in usage.json; the circle's study measures them itself), else its wall seconds. The machine-independent cost is "
    "particle-steps (steps × particles to the same simulated time) for the drops, the neighbour pairs of the normal and "
    "curvature supports for the circle. Each error carries its standard uncertainty (the jump's batch-means standard "
    "error; the fitted period's standard error with its difference from the crossings' period; none for the circle's "
    "deterministic evaluations). A configuration converges when its error falls at every refinement by more than "
    f"{RESOLVED_SIGMAS:g} uncertainties (reports/convergence.py); the lucky coarse points of the others are drawn "
    f"hollow and tabulated apart. A run reaches a target error when its error is below it by {RESOLVED_SIGMAS:g} "
    "uncertainties.", ""]


def of_study(study, folders):
    """The folders whose record is the study's (full or quick)."""
    names = {RECORDS[study] + suffix for suffix in ("", "_quick", "_fast")}
    return [d for d in folders if (read_record(d) or {}).get("study") in names]


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section): the cases
    of every study among them, each with its figure OUT/accuracy_cost_CASE.png and table OUT/accuracy_cost_CASE.csv."""
    lines = list(INTRODUCTION)
    for case in CASES:
        dirs = of_study(STUDY_OF[case], folders)
        if dirs:
            lines += demote("\n".join(case_section(case, points(case, dirs), f"accuracy_cost_{case}", out))).splitlines() + \
                ["", f"![accuracy against cost: {CASES[case].title}](accuracy_cost_{case}.png)", ""]
    return "\n".join(lines)


def studies(case, args):
    """The Studies of a case for --build/--out: the morris_study runs of the grid, or the circle study."""
    manifest = cases.case("accuracy_cost")
    if STUDY_OF[case] == "circle":
        return [dataclasses.replace(s, name="study") for s in manifest.studies if s.record == RECORDS["circle"]]
    grid = next(g for g in manifest.grids if g["case"] == case)
    configurations = itertools.product(args.models.split(","), args.kernels.split(","), args.hdx.split(","),
                                       [int(n) for n in args.resolutions.split(",")])
    return [cases.grid_run(manifest.name, manifest.folder, grid, *c, prefix="runs") for c in configurations]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--case", default="equilibrium_rod", choices=sorted(CASES))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--models", default="csf,singularity_free,stress")
    parser.add_argument("--kernels", default="cubic,quintic,wendland_c2,wendland_c4")
    parser.add_argument("--hdx", default="1.0,1.5")
    parser.add_argument("--resolutions", default="25,50")
    parser.add_argument("--no-report", action="store_true", help="run only")
    args = parser.parse_args()
    if not (args.build and args.out):
        parser.error("--build and --out are needed")
    build, out = args.build.resolve(), args.out.resolve()
    plan = studies(args.case, args)
    pending = [s for s in plan if not make_report.reusable(s, build, out / s.name, make_report.PLANS['full'])]
    print(f"accuracy_cost: {len(plan)} runs, {len(pending)} to run", flush=True)
    lock = threading.Lock()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        list(pool.map(lambda s: make_report.run_study(s, build, out / s.name, make_report.PLANS['full'], lock), pending))
    if not args.no_report:
        cases = [c for c in CASES if STUDY_OF[c] == STUDY_OF[args.case]]
        for case in cases:
            write_section(case, [out / s.name for s in plan if read_record(out / s.name)], out,
                          "accuracy_cost" if len(cases) == 1 else f"accuracy_cost_{case}")
        print(f"accuracy_cost: wrote {out}/accuracy_cost*.md and .png")


if __name__ == "__main__":
    main()
