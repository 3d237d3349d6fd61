"""The Morris section's markdown: one table per case, the closing table, and the findings
("what the numbers say") formulated from the numbers.
"""
import csv
import math

import numpy as np

from morris_numbers import (difference_order, difference_text, expected_jump, fmt, inviscid_period, irrotational_damping,
                            laplace_label,
                            crossing_period_error_estimate, flags_text, jump_error, jump_error_estimate, late_speed, jump_text, observed_order, percent, percent_estimate, period_error,
                            viscous_reference)
from morris_runs import CLOSING_COLUMNS, FIT_FROM, INVISCID_MU_LIMIT, NOT_AVAILABLE, RHO, by_model
from convergence import RESOLVED_SIGMAS, order_text
from estimators import Estimate
from report_layout import table
from run_flags import FLAGS_LEGEND


def rod_rows(runs):
    rows = []
    for model_runs in by_model(runs).values():
        for i, r in enumerate(model_runs):
            rows.append([r.model, r.n, fmt(r.num("dx")), jump_text(r), fmt(expected_jump(r)), percent_estimate(jump_error_estimate(r)),
                         observed_order(model_runs[i - 1], r) if i else "–",
                         difference_text(model_runs[i - 2:i + 1]) if i >= 2 else "–",
                         fmt(r.num("max_speed_late")), fmt(r.num("capillary_number")),
                         fmt(r.final_max("max_speed")), fmt(r.mu * r.final_max("max_speed") / r.num("sigma")),
                         fmt(r.late_mean("mean_speed")), r.row["status"], flags_text(r), fmt(r.num("wall_seconds"), ".0f")])
    return rows


def rod_section(runs, title="Equilibrium rod", figure_prefix="morris"):
    L = laplace_label(runs[0])
    header = ["model", "particles across", "dx", "Δp (mean, t ≥ t_end/2)", L, "Δp error % ± standard error",
              "order vs previous resolution (from the error, ± its uncertainty)", "order from successive differences (limit)",
              "late max abs(v)", "Ca = μ max abs(v) / σ", "max abs(v), last 10 %", "Ca, last 10 %", "late mean abs(v)",
              "status", "flags", "wall s"]
    return [f"### {title}", "",
            f"R = {fmt(runs[0].num('radius'))}, {L} = {fmt(expected_jump(runs[0]))}, μ = {fmt(runs[0].mu)}, "
            f"t_end = {fmt(runs[0].num('t_final'))}. Δp: mean EOS pressure inside r < R - support minus outside "
            "r > R + support, averaged over the second half of the run; its standard error from the means of five "
            "contiguous batches of the samples (reports/estimators.py). Order vs previous resolution: "
            f"log(abs(e_coarse)/abs(e_fine)) / log(n_fine/n_coarse) of the Δp error against {L}, with the uncertainty "
            "propagated from the two errors' standard errors; 'not resolved' where the errors differ by less than two "
            "of their combined uncertainties or the finer one is within two of its own of 0 (reports/convergence.py). Order from "
            f"successive differences: log(abs(Δp_2n - Δp_n) / abs(Δp_4n - Δp_2n)) / log 2, which does not use {L}, "
            "with the geometric limit of the sequence in brackets. Late max abs(v): the largest particle speed over "
            "the second half (the parasitic current), and over the last 10 % of the run (it is still falling at t_end "
            "for most runs: the figure); late mean abs(v): the particle-mean speed averaged over the second half. "
            f"Flags: {FLAGS_LEGEND}",
            ""] + table(header, rod_rows(runs)) + \
        [f"![{title} pressure jump]({figure_prefix}_rod_pressure_jump.png)", "",
         f"![{title} parasitic currents]({figure_prefix}_parasitic.png)", ""]


def square_rows(runs):
    rows = []
    for r in runs:
        radius = r.num("radius")
        corner0 = fmt(r.series["corner_radius"][0]) if r.series else "–"
        rows.append([r.model, r.n, jump_text(r), percent_estimate(jump_error_estimate(r)), fmt(r.num("equivalent_radius")),
                     percent(r.num("equivalent_radius") / radius - 1), corner0, fmt(r.num("corner_radius")),
                     fmt(r.num("max_speed_late")), fmt(r.num("capillary_number")), r.row["status"], flags_text(r)])
    return rows


def square_section(runs):
    radius = runs[0].num("radius")
    header = ["model", "particles across", "Δp (mean, t ≥ t_end/2)", "Δp error % ± standard error", "equivalent radius at t_end",
              "equivalent radius error %", "corner radius at t = 0", "corner radius at t_end", "late max abs(v)",
              "Ca", "status", "flags"]
    return ["### Square droplet", "",
            f"Square of side 0.3 relaxing to the equal-area circle R = 0.3/√π = {fmt(radius)}, "
            f"Δp = σ/R = {fmt(expected_jump(runs[0]))}, μ = {fmt(runs[0].mu)}, t_end = {fmt(runs[0].num('t_final'))}. "
            "Equivalent radius: sqrt(2 <abs(x - xc)²>) over the drop's particles (R for a disc; side/√3 = 0.1732 "
            "for the square). Corner radius: the largest abs(x - xc) over the drop (the square's half-diagonal "
            "0.212, less at t = 0 because particle centres sit half a spacing inside the square; a circle's R, "
            "again less by about dx/2). Δp, late max abs(v) and Ca as for the rod.", ""] + \
        table(header, square_rows(runs)) + ["![Square droplet](morris_square.png)", ""]


def period_cells(run, column):
    period = run.num(column)
    return [fmt(period), percent(period_error(run, period))]


def viscous_period_error(run, period):
    """(T - T_visc) / T_visc against the viscous mode-2 period of the run's mu (NaN without the reference)."""
    reference = viscous_reference(run)
    return period / reference[0] - 1 if reference and not math.isnan(period) else math.nan


def oscillation_rows(runs):
    return [[r.model, r.n, fmt(r.mu)] + period_cells(r, "period_deformation")
            + [percent(viscous_period_error(r, r.num("period_deformation")))] + period_cells(r, "period_quarter_com")
            + period_cells(r, "period_x_semi_axis") + [jump_text(r), fmt(r.num("max_speed_late")),
                                                      fmt(r.num("capillary_number")), r.row["status"], flags_text(r)]
            for r in runs]


def reference_cells(run, fit):
    """Viscous reference (T, gamma) and the fit's relative differences from it."""
    reference = viscous_reference(run)
    if reference is None:
        return [NOT_AVAILABLE, "–", "–"]
    period, damping = reference
    differences = [percent_estimate(fit.estimate.scaled(1 / period, -1.0)), percent(fit.damping / damping - 1)] if fit else ["–", "–"]
    return [f"T {fmt(period)}, γ {fmt(damping)}"] + differences


def fit_rows(runs, fits):
    rows = []
    for r in runs:
        fit = fits[r.row["label"]]
        t0 = inviscid_period(r)
        versus_t0 = percent_estimate(fit.estimate.scaled(1 / t0, -1.0)) if r.mu <= INVISCID_MU_LIMIT else "–"
        cells = [fit.estimate.text(), versus_t0, fmt(fit.damping),
                 fmt(fit.rms_relative, ".2g")] if fit else ["fit failed" if r.series else "no series", "–", "–", "–"]
        rows.append([r.model, r.n, fmt(r.mu)] + cells + reference_cells(r, fit) + [fmt(irrotational_damping(r))])
    return rows


def oscillation_section(runs, fits, title="Oscillating rod", figure="morris_oscillation.png",
                        deformation="D = <(x - xc)²> - <(y - yc)²>"):
    t0 = inviscid_period(runs[0])
    header = ["model", "particles across", "μ", "T from D", "T from D vs T0 %", "T from D vs viscous reference %",
              "T from quarter-drop x_c",
              "vs T0 %", "T from x semi-axis", "vs T0 %", f"Δp (mean, t ≥ t_end/2; {laplace_label(runs[0])} = {fmt(expected_jump(runs[0]))})",
              "late max abs(v)", "Ca", "status", "flags"]
    fit_header = ["model", "particles across", "μ", "fitted T = 2π/ω ± uncertainty", "fitted T vs T0 %", "fitted γ",
                  "RMS residual / max abs(D)", "viscous reference (viscous_rod.py)", "fitted T vs reference %",
                  "fitted γ vs reference %", "irrotational estimate γ ≈ 2n²ν/R²"]
    return [f"### {title}", "",
            f"R = {fmt(runs[0].num('radius'))}, σ = {fmt(runs[0].num('sigma'))}, ρ = {fmt(RHO)} inside and out, "
            f"t_end = {fmt(runs[0].num('t_final'))}. Inviscid linear mode-2 period T0 = {t0:.4g} "
            "(reference/analytic.py). Periods from crossings of the mean (twice the mean crossing spacing; '–' = fewer "
            f"than two crossings) of the deformation moment {deformation}, of the x centre of mass "
            f"of the drop's quarter and of the x semi-axis. Errors against T0 only for μ ≤ {INVISCID_MU_LIMIT:g}: "
            f"with more viscosity the damping lengthens the period. Flags: {FLAGS_LEGEND}", ""] + \
        table(header, oscillation_rows(runs)) + \
        [f"Damped-sinusoid fit A exp(-γ t) cos(ω t + φ) + c to D(t) over t > {FIT_FROM:g} (least squares, initial "
         "guess ω = 2π/T0, γ = 10). The period's uncertainty combines the fit's standard error (from its covariance, "
         "the residuals taken as independent) and, as a systematic part, the difference between the fitted period and "
         "that of the crossings of the mean over the same samples (reports/estimators.py); 'fit only' where D crosses its "
         "mean fewer than twice (no second estimate: the uncertainty is the fit's alone). The RMS residual relative to the largest abs(D) says how well one damped mode "
         "describes the run. The irrotational γ is an order-of-magnitude estimate (it leaves out the interface's "
         "vortical layer), not a reference.", ""] + table(fit_header, fit_rows(runs, fits)) + \
        [f"![{title}]({figure})", ""]


def csv_number(value):
    return "" if value is None or not math.isfinite(value) else f"{value:.6g}"


def closing_rows(runs, fits):
    rows = []
    for r in runs:
        fit = fits.get(r.row["label"])
        oscillating = r.case == "oscillating_rod"
        period = period_error(r, r.num("period_deformation")) if oscillating else math.nan
        viscous = viscous_period_error(r, r.num("period_deformation")) if oscillating else math.nan
        rows.append({"case": r.case, "model": r.model, "particles_across": r.n, "mu": r.row["mu"],
                     "pressure_jump_error_rel": csv_number(jump_error(r)),
                     "capillary_number": r.row["capillary_number"], "period_error_rel": csv_number(period),
                     "period_error_viscous_rel": csv_number(viscous),
                     "period_fit": csv_number(fit.period) if fit else "",
                     "damping_fit": csv_number(fit.damping) if fit else "", "status": r.row["status"]})
    return rows


def write_closing_table(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=CLOSING_COLUMNS)
        writer.writeheader()
        writer.writerows(rows)




def finest(runs):
    """The finest resolution that every model of the runs reached (else the finest), and its runs."""
    common = set.intersection(*({r.n for r in model_runs} for model_runs in by_model(runs).values()))
    top = max(common or {r.n for r in runs})
    return top, [r for r in runs if r.n == top]


def best_jump_sentences(runs, what):
    usable = [r for r in runs if math.isfinite(jump_error(r))]
    if not usable:
        return []
    top, finest_runs = finest(usable)
    ranked = sorted(finest_runs, key=lambda r: abs(jump_error(r)))
    others = ", ".join(f"{r.model} {percent_estimate(jump_error_estimate(r))} %" for r in ranked[1:])
    return [f"{what}, {top} across: the smallest Δp error is {ranked[0].model}'s "
            f"({percent_estimate(jump_error_estimate(ranked[0]))} %, ± the standard error of the time mean)"
            + (f"; then {others}." if others else ".")]


def order_sentences(groups, error, what):
    """Per group of runs (in ascending resolution), the observed order of error(run), an Estimate, between successive
    resolutions: with its uncertainty, or "not resolved" where the change is within the errors' uncertainties
    (reports/convergence.py)."""
    lines = []
    for name, runs in groups.items():
        usable = [(r, error(r)) for r in runs]
        usable = [(r, e) for r, e in usable if math.isfinite(e.value)]
        parts = [f"{c.n}→{f.n}: {order_text(ec.value, ef.value, c.n, f.n, u_coarse=ec.uncertainty, u_fine=ef.uncertainty)} "
                 f"(error {percent_estimate(ec)} → {percent_estimate(ef)} %)" for (c, ec), (f, ef) in zip(usable, usable[1:])]
        if parts:
            lines.append(f"{what}, {name}: observed order of the error " + "; ".join(parts) + ".")
    return lines


def trend(estimates):
    """How the magnitude of an error (Estimates in ascending resolution) changes: falling or growing at every
    refinement only where each change exceeds RESOLVED_SIGMAS combined uncertainties (an unknown one taken as 0)."""
    changes = [(abs(b.value) - abs(a.value), math.hypot(a.uncertainty or 0.0, b.uncertainty or 0.0))
               for a, b in zip(estimates, estimates[1:])]
    if all(d < -RESOLVED_SIGMAS * u for d, u in changes):
        return "falls at every refinement"
    if all(d > RESOLVED_SIGMAS * u for d, u in changes):
        return "grows at every refinement"
    unresolved = f"though not by more than {RESOLVED_SIGMAS:g} uncertainties at every refinement"
    if all(d < 0 for d, _ in changes):
        return f"falls, {unresolved}"
    if all(d > 0 for d, _ in changes):
        return f"grows, {unresolved}"
    return "does not change monotonically"


def error_trend_sentences(runs, error, what):
    """Per model, the trend of error(run), an Estimate, with resolution (trend) and its values ± uncertainty."""
    lines = []
    for model, model_runs in by_model(runs).items():
        usable = [(r, error(r)) for r in model_runs]
        usable = [(r, e) for r, e in usable if math.isfinite(e.value)]
        if len(usable) >= 2:
            series = " → ".join(f"{percent_estimate(e)} % ({r.n})" for r, e in usable)
            lines.append(f"{model}: the abs. {what} {trend([e for _, e in usable])}: {series}.")
    return lines


def capillary_estimate(run):
    """μ v / σ, v the mean of the largest speed over the second half with its standard error (the summary's largest
    speed over the second half, no uncertainty, without series)."""
    speed = late_speed(run) if run.series else Estimate(run.num("max_speed_late"))
    return speed.scaled(run.mu / run.num("sigma"))


def capillary_sentence(runs, what):
    parts = []
    for model, model_runs in by_model(runs).items():
        ca = sorted((capillary_estimate(r) for r in model_runs), key=lambda e: e.value)
        parts.append(f"{model} {ca[0].text('.2g')} to {ca[-1].text('.2g')}")
    return (f"{what}: late capillary number μ v / σ (v the mean of the largest speed over the second half) "
            + "; ".join(parts) + ".")


def difference_sentences(runs):
    lines = []
    for model, model_runs in by_model(runs).items():
        for i in range(2, len(model_runs)):
            three = model_runs[i - 2:i + 1]
            result = difference_order(three)
            if not isinstance(result, tuple):
                continue
            limit_error = result[1] / expected_jump(three[-1]) - 1
            L = laplace_label(three[-1])
            line = (f"{model}, {three[0].n}/{three[1].n}/{three[2].n} across: successive differences shrink with "
                    f"order {result[0]:.3g} towards Δp ≈ {result[1]:.4g} ({percent(limit_error)} % from {L})")
            if trend([jump_error_estimate(r) for r in three]) != "falls at every refinement":
                line += f", while the error against {L} does not fall: converging, if at all, to a different value"
            lines.append(line + ".")
    return lines


def speed_outlier_sentences(runs, what, factor=5.0):
    """Runs whose late max speed exceeds factor x the median of the runs of the same mu."""
    lines = []
    for mu in sorted({r.mu for r in runs}):
        group = [r for r in runs if r.mu == mu]
        median = float(np.median([r.num("max_speed_late") for r in group]))
        high = [f"{r.model} {r.n} across ({fmt(r.num('max_speed_late'), '.3g')})" for r in group
                if r.num("max_speed_late") > factor * median]
        if high:
            lines.append(f"{what}, μ = {fmt(mu)}: late max abs(v) above {factor:g} x the median "
                         f"{fmt(median, '.3g')}: " + ", ".join(high) + ".")
    return lines


def rod_findings(runs, what="Equilibrium rod"):
    return best_jump_sentences(runs, what) + error_trend_sentences(runs, jump_error_estimate, "Δp error") + \
        difference_sentences(runs) + [capillary_sentence(runs, what)] + speed_outlier_sentences(runs, what)


def square_findings(runs):
    top, finest_runs = finest(runs)
    shapes = ", ".join(f"{r.model} corner {fmt(r.num('corner_radius'))} / equivalent {fmt(r.num('equivalent_radius'))}"
                       for r in finest_runs)
    return best_jump_sentences(runs, "Square droplet") + [
        f"Square droplet, {top} across, radii at t_end against R = {fmt(finest_runs[0].num('radius'))} "
        f"(a relaxed circle: corner ≈ equivalent ≈ R - dx/2 to R): {shapes}.",
        capillary_sentence(runs, "Square droplet")] + speed_outlier_sentences(runs, "Square droplet")


def period_sentences(runs, what="Oscillating rod"):
    inviscid = [r for r in runs if r.mu <= INVISCID_MU_LIMIT]
    error = lambda r: period_error(r, r.num("period_deformation"))
    t0 = inviscid_period(runs[0])
    lines = [f"{what}, μ ≤ {INVISCID_MU_LIMIT:g}, period from D against T0 = {t0:.4g} (± the crossings' standard error): " + s
             for s in error_trend_sentences(inviscid, crossing_period_error_estimate, "period error")]
    for mu in sorted({r.mu for r in inviscid}):
        reference = viscous_reference(next(r for r in inviscid if r.mu == mu))
        if reference:
            lines.append(f"At μ = {fmt(mu)} the viscous reference period is {fmt(reference[0])}, "
                         f"{percent(reference[0] / t0 - 1)} % over T0: part of those period errors is viscous, "
                         "not numerical.")
    missing = [f"{r.model} {r.n}" for r in inviscid if not math.isfinite(error(r))]
    if missing:
        lines.append("No period from D (fewer than two crossings): " + ", ".join(missing) + ".")
    return lines


def fit_summary(run, fit):
    """One model's fitted period and damping against the viscous reference (or T0 when it is missing)."""
    reference = viscous_reference(run)
    if reference is None:
        return (f"{run.model} T {fit.estimate.text()} ({percent_estimate(fit.estimate.scaled(1 / inviscid_period(run), -1.0))} % "
                f"vs T0), γ {fmt(fit.damping)}")
    return (f"{run.model} T {fit.estimate.text()} ({percent_estimate(fit.estimate.scaled(1 / reference[0], -1.0))} %), "
            f"γ {fmt(fit.damping)} ({percent(fit.damping / reference[1] - 1)} %)")


def fit_sentences(runs, fits, what="Oscillating rod"):
    lines = []
    for mu in sorted({r.mu for r in runs}):
        fitted = [r for r in runs if r.mu == mu and fits[r.row["label"]]]
        if not fitted:
            continue
        top, finest_runs = finest(fitted)
        reference = viscous_reference(fitted[0])
        against = (f"viscous reference T {fmt(reference[0])}, γ {fmt(reference[1])}" if reference else
                   f"{NOT_AVAILABLE}; irrotational estimate γ ≈ {fmt(irrotational_damping(fitted[0]))}")
        worst = max(fitted, key=lambda r: fits[r.row["label"]].rms_relative)
        lines.append(f"{what}, μ = {fmt(mu)}, damped fits at {top} across ({against}): "
                     + "; ".join(fit_summary(r, fits[r.row["label"]]) for r in finest_runs)
                     + f". Worst fit: {worst.model} {worst.n} across, RMS residual "
                     f"{fmt(100 * fits[worst.row['label']].rms_relative, '.2g')} % of max abs(D).")
    return lines


def compactness_sentence(runs, tolerance=0.05):
    """Oscillating-rod runs whose final equivalent radius is off R by more than the tolerance."""
    off = [f"{r.model} {r.n} across μ {fmt(r.mu)} ({fmt(r.num('equivalent_radius'))})" for r in runs
           if abs(r.num("equivalent_radius") / r.num("radius") - 1) > tolerance]
    if not off:
        return []
    return [f"Oscillating rod: equivalent radius at t_end more than {100 * tolerance:g} % from R = "
            f"{fmt(runs[0].num('radius'))} (the drop no longer a compact disc of its initial area): "
            + ", ".join(off) + "."]


def status_sentence(runs):
    blown = [r.row["label"] for r in runs if r.row["status"] != "ok"]
    return f"{len(runs)} runs, {len(blown)} blown up" + (f": {', '.join(blown)}." if blown else ".")


