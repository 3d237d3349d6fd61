#!/usr/bin/python3
"""Tables, findings and figures of the 3D drop cases (docs/formulation.md §6.8, §7): the static sphere
(pressure jump against 2 sigma/R, parasitic currents) and the oscillating sphere (period against
the inviscid 3D mode-2 period of Lamb 1932 §275).

    section(OUT, STUDY_DIRS)   (reports/cases.py; alone: reports/section.py sphere_3d OUT STUDY_DIR...)

Reads the static_sphere and oscillating_sphere tables `morris_study` writes (as the morris section
reads the 2D cases, with the same rules for several folders and unfinished runs) and writes into
OUT (returning the section "3D drops"): sphere_rod_pressure_jump.png, sphere_parasitic.png and
sphere_oscillation.png. The tables and figures are the Morris report's, with 3D analytic values.
"""
from morris_figures import plot_oscillation, plot_parasitic, plot_rod_jump
from morris_numbers import damped_fit, fit_period_error, fmt, inviscid_period, jump_error_estimate
from morris_runs import SPHERE_CASES, by_model, read_runs, runs_of
from morris_tables import (fit_sentences, order_sentences, oscillation_section, period_sentences, rod_findings,
                           rod_section, status_sentence)

DEFORMATION_3D = "D = <x²> - (<y²> + <z²>)/2 (mode 2 about x, in the drop's centroid frame)"


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    runs, notes = read_runs(folders, SPHERE_CASES)
    static, oscillating = (runs_of(runs, c) for c in SPHERE_CASES)
    schemes = ", ".join(sorted({f"{r.row['kernel']} kernel, hdx {r.row['hdx']}" for r in runs.values()}))
    md = ["## 3D drops: static and oscillating sphere", "",
          f"`morris_study static_sphere` and `oscillating_sphere` runs (docs/formulation.md §6.8), {schemes}, in a periodic "
          "unit box; analytic values from reference/analytic.py (Young-Laplace 2σ/R, Lamb's 3D mode-2 frequency). "
          "Particles across the box 20, 30, 40: R/dx = 5, 7.5, 10, coarser than the 2D cases' 6.25 to 25 (a 3D "
          "run at 40 across holds 64 000 particles). Errors are (measured - analytic) / analytic.", ""]
    findings = [status_sentence(list(runs.values()))] if runs else ["No 3D runs found."]
    if static:
        md += rod_section(static, title="Static sphere", figure_prefix="sphere")
        findings += rod_findings(static, "Static sphere") + order_sentences(by_model(static), jump_error_estimate, "Static sphere Δp")
        plot_rod_jump(static, out / "sphere_rod_pressure_jump.png", title="Static sphere")
        plot_parasitic(static, out / "sphere_parasitic.png", title="Static sphere")
    if oscillating:
        fits = {r.row["label"]: damped_fit(r) for r in oscillating}
        md += oscillation_section(oscillating, fits, title="Oscillating sphere", figure="sphere_oscillation.png",
                                  deformation=DEFORMATION_3D)
        findings += period_sentences(oscillating, "Oscillating sphere") + \
            order_sentences(by_model(oscillating), fit_period_error, "Oscillating sphere period (damped fit)") + \
            fit_sentences(oscillating, fits, "Oscillating sphere") + \
            [f"Oscillating sphere: inviscid mode-2 period T0 = {fmt(inviscid_period(oscillating[0]))}; no viscous "
             "3D reference for two fluids is implemented (Lamb's rate is for a drop in vacuum), so the fitted damping "
             "is not compared."]
        plot_oscillation(oscillating, out / "sphere_oscillation.png", title="Oscillating sphere")
    md += ["### What the numbers say (3D)", ""] + [f"- {line}" for line in findings + notes] + [""]
    return "\n".join(md)
