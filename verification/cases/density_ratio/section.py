#!/usr/bin/python3
"""Drops at a density ratio of 1000 with the volume formulation of Hu & Adams (2006) (docs/formulation.md
§6.7): the static drop (pressure jump against sigma/R) and the oscillating drop (period against
the inviscid mode-2 period for the drop's two densities).

    section(OUT, STUDY_DIRS)   (reports/cases.py; alone: reports/section.py density_ratio OUT STUDY_DIR...)

Reads the density_ratio_static_drop and density_ratio_oscillating_drop tables `morris_study`
writes (morris_runs.py: the same rules for several folders and unfinished runs). Each
configuration runs in three formulations, told apart in the tables: number-density volumes at
1:1000 (the scenes'), the same at ratio 1 (the outer fluid given the drop's density: the Morris
rods), and Morris' mass formulation at 1:1000 (the control). Returns the markdown (the
section "Density ratio 1000"), density_ratio_static.png and density_ratio_oscillation.png.
"""
import math
from collections import defaultdict

import numpy as np

from figures import display_name, finish, plt
from morris_numbers import (expected_jump, fit_period_error, flags_text, fmt, inviscid_period, jump_error, jump_error_estimate,
                            late_speed, percent, percent_estimate)
from morris_runs import DENSITY_RATIO_CASES, MODELS, read_runs, runs_of
from convergence import RESOLVED_SIGMAS
from morris_tables import order_sentences
from run_flags import FLAGS_LEGEND, resolution_growth
from report_layout import table

STATIC, OSCILLATING = DENSITY_RATIO_CASES


def formulation(run):
    return f"1:{run.rho_in / run.rho_out:g}, {'mass' if run.mass_formulation else 'number density'}"


def base_model(run):
    return run.row["model"]


def status(run):
    if run.row["status"] == "ok":
        return "ok"
    return f"blown up at t = {fmt(run.num('t_final'), '.3g')} (step {run.row['steps']})"


def ordered(runs):
    return sorted(runs, key=lambda r: (MODELS.index(base_model(r)) if base_model(r) in MODELS else len(MODELS),
                                       r.rho_out, r.mass_formulation, r.n))


def period_error(run):
    return run.num("period_deformation") / inviscid_period(run) - 1


def groups_of(runs):
    """{"model [formulation]": its runs that did not blow up, in ascending resolution}."""
    groups = defaultdict(list)
    for r in ordered(runs):
        if r.row["status"] == "ok":
            groups[f"{base_model(r)} [{formulation(r)}]"].append(r)
    return groups


def ratio_comparison(runs, error, what):
    """At each model and resolution: the 1:1000 error next to the ratio-1 error."""
    pairs = defaultdict(dict)
    for r in runs:
        if not r.mass_formulation and r.row["status"] == "ok":
            pairs[(base_model(r), r.n)][r.rho_in / r.rho_out] = r
    lines = []
    for (model, n), by_ratio in sorted(pairs.items()):
        if 1000.0 in by_ratio and 1.0 in by_ratio:
            lines.append(f"{what}, {model}, {n} across: {percent(error(by_ratio[1000.0]))} % at 1:1000 against "
                         f"{percent(error(by_ratio[1.0]))} % at ratio 1.")
    return lines


def speed_sentences(runs):
    """Per model, the late speed (the mean of the largest speed over the second half, with its standard error) of the
    number-density runs at 1:1000 and at ratio 1 at each resolution, and whether it rises with resolution beyond the
    noise (run_flags.resolution_growth, the flag the static table shows): the light phase's speeds are the suspects."""
    lines, groups = [], groups_of(runs)
    for name, chain in groups.items():
        if "number density" not in name or len(chain) < 2 or not all(r.series for r in chain):
            continue
        speeds = [late_speed(r) for r in chain]
        grows = [resolution_growth(a.n, sa, b.n, sb) for (a, sa), (b, sb) in zip(zip(chain, speeds), zip(chain[1:], speeds[1:]))]
        first, last = speeds[0], speeds[-1]
        if any(grows):
            verdict = f"rises with resolution beyond {RESOLVED_SIGMAS:g} standard errors (flagged)"
        elif first.value - last.value > RESOLVED_SIGMAS * math.hypot(first.error, last.error):
            verdict = "falls with resolution"
        else:
            verdict = (f"×{last.value / first.value:.2g} from the coarsest to the finest, within {RESOLVED_SIGMAS:g} "
                       "standard errors: no trend resolved with these resolutions")
        companion = {r.n: r for r in groups.get(name.replace("[1:1000,", "[1:1,"), []) if r.series} if "1:1000" in name else {}
        against = [f"×{s.value / late_speed(companion[r.n]).value:.2g} at {r.n}" for r, s in zip(chain, speeds) if r.n in companion]
        lines.append(f"Static drop late speed (mean of the largest speed over t ≥ t_end/2), {name}: "
                     + ", ".join(f"{s.text('.2g')} at {r.n}" for r, s in zip(chain, speeds)) + f" across: {verdict}"
                     + (f"; against ratio 1 at the same resolution: {', '.join(against)}" if against else "") + ".")
    return lines


def mass_sentences(runs, what):
    mass = [r for r in runs if r.mass_formulation]
    blown = [r for r in mass if r.row["status"] != "ok"]
    if not mass:
        return []
    return [f"{what}: Morris' mass formulation at 1:1000 blew up in {len(blown)} of {len(mass)} runs"
            + (f" ({'; '.join(f'{base_model(r)} {r.n} across: {status(r)}' for r in blown)})" if blown else "")
            + ": mass summation gives the light particles next to the drop the drop's masses, hundreds of times "
            "their own density (verification/test_flow_building_blocks.cpp), and so pressures far beyond the jump."]


def static_section(runs, out):
    header = ["model", "formulation", "particles across", "status", f"Δp (σ/R = {fmt(expected_jump(runs[0]))})",
              "Δp error % ± standard error", "late max abs(v)", "Ca = μ_drop max abs(v) / σ", "flags", "steps", "wall s"]
    rows = [[base_model(r), formulation(r), r.n, status(r), fmt(r.num("pressure_jump")),
             percent_estimate(jump_error_estimate(r)) if r.row["status"] == "ok" else "–", fmt(r.num("max_speed_late"), ".3g"),
             fmt(r.num("capillary_number"), ".3g"), flags_text(r), r.row["steps"], fmt(r.num("wall_seconds"), ".0f")]
            for r in ordered(runs)]
    plot_static(runs, out / "density_ratio_static.png")
    return ["### Static drop", "",
            f"R = {fmt(runs[0].num('radius'))}, σ = {fmt(runs[0].num('sigma'))}, drop ρ = {fmt(runs[0].rho_in)}, "
            f"μ = {fmt(runs[0].mu)}, t_end = {fmt(max(r.num('t_final') for r in runs))}; Δp is the mean over "
            "t ≥ t_end/2 of the mean EOS pressure inside r < R - support minus outside r > R + support. The largest "
            "speeds at 1:1000 are the light phase's (its particles carry a thousandth of the mass). "
            f"Flags: {FLAGS_LEGEND}", ""] + \
        table(header, rows) + ["![static drop](density_ratio_static.png)", ""]


def oscillating_section(runs, out):
    header = ["model", "formulation", "particles across", "status", "T from D", "inviscid T0", "T error %",
              "fitted T error % ± uncertainty", "late max abs(v)", "flags", "steps", "wall s"]
    rows = [[base_model(r), formulation(r), r.n, status(r), fmt(r.num("period_deformation")), fmt(inviscid_period(r)),
             percent(period_error(r)) if r.row["status"] == "ok" else "–",
             percent_estimate(fit_period_error(r)) if r.row["status"] == "ok" else "–", fmt(r.num("max_speed_late"), ".3g"),
             flags_text(r), r.row["steps"], fmt(r.num("wall_seconds"), ".0f")] for r in ordered(runs)]
    plot_oscillation(runs, out / "density_ratio_oscillation.png")
    return ["### Oscillating drop", "",
            f"R = {fmt(runs[0].num('radius'))}, σ = {fmt(runs[0].num('sigma'))}, drop ρ = {fmt(runs[0].rho_in)}, "
            f"μ = {fmt(runs[0].mu)} (the outer fluid: the same kinematic viscosity), started by the exact mode-2 "
            "potential flow. T0 = 2π / sqrt(6σ / ((ρ_in + ρ_out) R³)) for each run's densities (reference/analytic.py): "
            "the light outer fluid shortens it by sqrt((1 + 1/1000) / 2) = 0.7075. Periods from crossings of the mean of "
            "the deformation moment D = <(x - xc)²> - <(y - yc)²>; the fitted period's uncertainty as in the Morris "
            f"section (reports/estimators.py). Flags: {FLAGS_LEGEND}", ""] + \
        table(header, rows) + ["![oscillating drop](density_ratio_oscillation.png)", ""]


def finest_ok(runs, model, mass):
    usable = [r for r in runs if base_model(r) == model and r.mass_formulation == mass and r.series]
    return {ratio: max((r for r in usable if r.rho_in / r.rho_out == ratio), key=lambda r: r.n, default=None)
            for ratio in (1000.0, 1.0)}


def model_axes(runs, height=3.6):
    models = [m for m in MODELS if any(base_model(r) == m for r in runs)]
    fig, axes = plt.subplots(1, len(models), figsize=(5 * len(models), height), squeeze=False)
    return fig, list(zip(axes[0], models))


def plot_static(runs, path):
    fig, axes = model_axes(runs)
    for ax, model in axes:
        for (ratio, r), style in zip(finest_ok(runs, model, False).items(), ("-", "--")):
            if r is not None:
                ax.plot(r.series["t"], r.series["pressure_jump"], style, lw=1, label=f"1:{ratio:g}, {r.n} across")
        ax.axhline(expected_jump(runs[0]), color="k", lw=1, ls=":", label="σ/R")
        ax.set(title=f"{display_name(model)}: number density", xlabel="t", ylabel="Δp")
        ax.set_ylim(0, 2.5 * expected_jump(runs[0]))
    finish(fig, path, [ax for ax, _ in axes])


def plot_oscillation(runs, path):
    fig, axes = model_axes(runs)
    for ax, model in axes:
        for (ratio, r), style in zip(finest_ok(runs, model, False).items(), ("-", "--")):
            if r is not None:
                t0, d = inviscid_period(r), r.series["deformation"]
                ax.plot(r.series["t"] / t0, d / np.max(np.abs(d)), style, lw=1, label=f"1:{ratio:g}, {r.n} across")
        ax.plot(np.linspace(0, 3, 300), np.sin(2 * np.pi * np.linspace(0, 3, 300)), "k:", lw=1, label="sin(2π t/T0)")
        ax.set(title=f"{display_name(model)}: number density", xlabel="t / T0 (each run's own)", ylabel="D / max abs(D)")
    finish(fig, path, [ax for ax, _ in axes])


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    runs, notes = read_runs(folders, DENSITY_RATIO_CASES)
    static, oscillating = runs_of(runs, STATIC), runs_of(runs, OSCILLATING)
    md = ["## Density ratio 1000: the volume formulation", "",
          "`morris_study density_ratio_static_drop` and `density_ratio_oscillating_drop` (verification/cases/density_ratio, "
          "docs/formulation.md §6.7): a drop of density 1 in a fluid of density 0.001 with the drop's bulk modulus ρ0c² "
          "and kinematic viscosity, quintic hdx 1.5, particle volumes 1/Σ_b W_ab and the Hu & Adams (2006) pressure "
          "force ([physics] particle_volume = \"inverse_number_density\", pressure = \"hu_adams\"). Each configuration "
          "also runs at ratio 1 (the same scene with the outer density, sound speed and viscosity of the drop) and "
          "with Morris' mass formulation at 1:1000.", ""]
    findings = []
    if static:
        md += static_section(static, out)
        findings += ratio_comparison(static, jump_error, "Static drop Δp") + \
            order_sentences(groups_of(static), jump_error_estimate, "Static drop Δp") + speed_sentences(static) + \
            mass_sentences(static, "Static drop")
    if oscillating:
        md += oscillating_section(oscillating, out)
        findings += ratio_comparison(oscillating, period_error, "Oscillating drop period") + \
            order_sentences(groups_of(oscillating), fit_period_error, "Oscillating drop period (damped fit)") + \
            mass_sentences(oscillating, "Oscillating drop")
    if not runs:
        findings = ["No density-ratio runs found."]
    md += ["### What the numbers say (density ratio)", ""] + [f"- {line}" for line in findings + notes] + [""]
    return "\n".join(md)
