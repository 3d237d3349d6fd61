#!/usr/bin/python3
"""The hydrostatic column between walls (verification/cases/hydrostatic/hydrostatic_column.toml): the wall boundary
(Adami, Hu & Adams 2012) and gravity verified on a fluid at rest.

    section(OUT, STUDY_DIRS)   (reports/cases.py; alone: reports/section.py hydrostatic OUT STUDY_DIR...)

Reads hydrostatic_summary.csv, hydrostatic_series.csv and hydrostatic_profile.csv (or gzipped
copies) of the folders `hydrostatic_study` wrote, a later folder's run of the same dx and end time
replacing an earlier one's. Returns the markdown (the section "Hydrostatic column between
walls": the spurious speed and the pressure profile against the exact isothermal column per
resolution, with observed orders) and OUT/hydrostatic.png.
"""
import math

import numpy as np

from convergence import order_text
from estimators import time_mean
from figures import finish, plt
from report_layout import table
from run_flags import series_flags
from study_io import read_runs_of


def read_runs(folders):
    """{(dx, t_end): (summary row, series rows, profile rows)}, the later folder winning."""
    return read_runs_of(folders, "hydrostatic_summary.csv", ["hydrostatic_series.csv", "hydrostatic_profile.csv"],
                        key=lambda row: (float(row["dx"]), float(row["t_end"])))


def fmt(value, spec=".3g"):
    return "–" if value is None or not math.isfinite(value) else f"{value:{spec}}"


def late_mean(run, column):
    """The time mean of a series column over t >= t_end / 2 with its batch-means standard error (reports/
    estimators.py): the late state's level, which a single snapshot (the column at t_end, swinging by about 20 %
    with the acoustic modes) does not give."""
    row, series, _ = run
    return time_mean([float(s["t"]) for s in series], [float(s[column]) for s in series], 0.5 * float(row["t_end"]))


def orders(runs, column):
    """Observed orders of a series column's late mean (late_mean) between successive spacings of the same end time,
    with their uncertainty from the means' standard errors: [(t_end, dx_c, dx_f, e_c, e_f, order text)]."""
    lines = []
    for t_end in sorted({key[1] for key in runs}):
        chosen = [runs[key] for key in sorted(runs, reverse=True) if key[1] == t_end and runs[key][1]]
        for coarse, fine in zip(chosen, chosen[1:]):
            e_c, e_f = late_mean(coarse, column), late_mean(fine, column)
            ratio = float(coarse[0]["dx"]) / float(fine[0]["dx"])  # n = 1/dx: the ratio of the spacings
            lines.append((t_end, coarse[0]["dx"], fine[0]["dx"], e_c, e_f,
                          order_text(e_c.value, e_f.value, 1.0, ratio, ".3g", e_c.uncertainty, e_f.uncertainty)))
    return lines


def late_text(run, column, scale=1.0):
    return late_mean(run, column).text(".3g", scale) if run[1] else "–"


def plot(runs, path):
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for i, (key, (row, series, profile)) in enumerate(sorted(runs.items(), reverse=True)):
        label = f"dx {row['dx']}, t_end {fmt(float(row['t_end']), 'g')}"
        if series:
            left.semilogy([float(s["t"]) for s in series], [max(float(s["max_speed"]), 1e-12) for s in series],
                          color=f"C{i}", lw=1, label=label)
        if profile:
            y = np.array([float(p["y"]) for p in profile])
            error = np.array([float(p["pressure"]) - float(p["pressure_exact"]) for p in profile])
            right.plot(error, y, ".", color=f"C{i}", ms=2, label=label)
    left.set(xlabel="t", ylabel="max abs(v) / sqrt(g H)", title="Spurious speed")
    right.set(xlabel="p - p_exact - c²ρ0(S - 1) at t_end", ylabel="y", title="Pressure against the exact column")
    finish(fig, path, (left, right))


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    runs = read_runs(folders)
    md = ["## Hydrostatic column between walls", ""]
    if not runs:
        return "\n".join(md + ["No hydrostatic-column runs found.", ""])
    first = next(iter(runs.values()))[0]
    rho_g_h = float(first["rho_g_h"])
    md += ["`hydrostatic_study` (verification/cases/hydrostatic/hydrostatic_column.toml): a column of height H = "
           f"{fmt(float(first['height']), 'g')}, periodic across, between wall particles a support thick (Adami, Hu & "
           f"Adams 2012: pressure extrapolated with the g · r term, no-slip velocity), g = {fmt(float(first['gravity']), 'g')}, "
           f"c = {fmt(float(first['c']), 'g')}, ρ0 = {fmt(float(first['rho0']), 'g')}, Morris viscosity, quintic hdx 1.5, "
           "started from the exact isothermal column ([initial] hydrostatic). The pressure is compared with that column "
           "plus the uniform offset c²ρ0(S - 1) of the kernel's lattice sum S, which no pressure force sees. Speeds in "
           f"units of sqrt(gH); ρ0 g H = {fmt(rho_g_h, 'g')}. Flags: *unstable* (blown up) and *late growth* as in the "
           "drop sections (no surface tension: no capillary speed). The means over the second half carry their batch-means "
           "standard error (reports/estimators.py); the orders are those of the means, ± their propagated uncertainty.", ""]
    header = ["dx", "fluid + wall particles", "t_end", "status", "max abs(v)", "max abs(v), t ≥ t_end/2",
              "max abs(v), mean over t ≥ t_end/2", "max abs(p - exact - offset) at t_end",
              "the same, mean over t ≥ t_end/2", "/ ρ0 g H", "lattice offset", "mass change",
              "energy change / E0", "flags", "steps", "wall s"]
    rows = [[row["dx"], f"{row['particles']} + {row['wall_particles']}", fmt(float(row["t_end"]), "g"), row["status"],
             fmt(float(row["max_speed"])), fmt(float(row["max_speed_late"])), late_text(run, "max_speed"),
             fmt(float(row["max_pressure_error_final"])), late_text(run, "max_pressure_error"),
             late_text(run, "max_pressure_error", 1 / rho_g_h), fmt(float(row["lattice_offset"])),
             fmt(float(row["mass_change"])), fmt(float(row["energy_change"]) / float(row["energy0"])),
             series_flags(row, series, math.inf), row["steps"], fmt(float(row["wall_seconds"]), ".0f")]
            for run in (runs[key] for key in sorted(runs, reverse=True)) for row, series, _ in [run]]
    md += table(header, rows) + ["![hydrostatic column](hydrostatic.png)", ""]
    findings = []
    for column, what in (("max_speed", "late spurious speed"), ("max_pressure_error", "largest pressure error")):
        for t_end, dx_c, dx_f, e_c, e_f, order in orders(runs, column):
            findings.append(f"{what.capitalize()}, mean over t ≥ t_end/2 (t_end {fmt(t_end, 'g')}): {e_c.text('.3g')} at dx "
                            f"{dx_c} → {e_f.text('.3g')} at dx {dx_f}, observed order {order}.")
    findings.append("The energy is reported, not held: the wall condition is not derived from a Lagrangian (the walls' "
                    "state follows the fluid's), so total energy is not a discrete invariant with walls.")
    md += ["### What the numbers say (hydrostatic column)", ""] + [f"- {line}" for line in findings] + [""]
    plot(runs, out / "hydrostatic.png")
    return "\n".join(md)
