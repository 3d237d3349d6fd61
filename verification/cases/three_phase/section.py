#!/usr/bin/python3
"""The Neumann-triangle lens of three phases (docs/formulation.md §6.7; Hu & Adams 2006).

    section(OUT, STUDY_DIRS)   (reports/cases.py; alone: reports/section.py three_phase OUT STUDY_DIR...)

Reads neumann_lens_summary.csv and neumann_lens_series.csv (or gzipped copies) of the study folders
`three_phase_study` wrote; a run is its label and end time, the later folder winning. Returns
the markdown (the section "Three phases: the Neumann triangle": per coefficient set, model
and resolution the angles inside each phase at both triple points against the Neumann triangle's,
the error against the measurement's resolution 2 dx / R, the lens area and the pressure jump
against the arcs' Laplace pressures, run times) OUT/three_phase.png (kinetic energy of
every run: whether the lens had settled when it was measured) and, from neumann_lens_particles.csv
where the study wrote it, OUT/three_phase_lens.png (the final particles with the fitted arcs). The angles are the study's
(measured in C++, neumann_lens_case.cpp).
"""
import math
import pathlib

from figures import display_name, finish, plt
from study_io import read_rows, read_runs_of, table_path
from report_layout import table_head
from run_flags import FLAGS_LEGEND, capillary_speed, series_flags

MODELS = ("csf", "singularity_free", "stress")


def read_runs(folders):
    """{(label, t_end): (summary row, [series rows])}, the later folder winning."""
    return read_runs_of(folders, "neumann_lens_summary.csv", ["neumann_lens_series.csv"],
                        key=lambda row: (row["label"], float(row["t_end"])))


def lens_capillary_speed(row):
    """The capillary speed sqrt(sigma / (rho dx)) of the largest coefficient (rho = 1 in both lens scenes)."""
    return capillary_speed(max(float(row[f"sigma_{kl}"]) for kl in ("01", "02", "12")), 1.0, float(row["dx"]))


def angle_errors(row):
    """Largest |measured - Neumann| (deg) over both triple points and the three phases, and the bound 2 dx / R_min (deg)."""
    if row["valid"] != "1":
        return math.nan, math.nan
    worst = max(abs(float(row[f"{side}_{k}_deg"]) - float(row[f"neumann_{k}_deg"]))
                for side in ("left", "right") for k in range(3))
    bound = math.degrees(2 * float(row["dx"]) / min(float(row["r_02"]), float(row["r_12"])))
    return worst, bound


def summary(runs):
    md = ["## Three phases: the Neumann triangle", "",
          "A lens of phase 2 on the flat interface between phases 0 (below) and 1 (above), "
          "`verification/cases/three_phase/neumann_lens.toml` (sigma_01 = sigma_02 = sigma_12 = 1: every angle 120 deg) and "
          "`neumann_lens_unequal.toml` (sigma_01 = 1, sigma_02 = sigma_12 = 0.7: 135.6 / 135.6 / 88.8 deg), starting "
          "as a disc of radius 0.15, rho = 1, mu = 0.1, c = 20, quintic hdx 1.5, surface tension by the phase-wise "
          "decomposition (Hu & Adams 2006: sigma_k + sigma_l = sigma_kl, one colour per phase). At the end the "
          "0/2 and 1/2 interfaces (midpoints of particle pairs across them, away from the junction by one kernel "
          "support) are fitted by circles and the 0/1 interface by a line; at the two triple points (where the "
          "circles meet) the angle inside each phase is measured between the tangents and compared with the "
          "Neumann triangle (law of cosines on the triangle of forces). The measurement resolves an angle to "
          "about 2 dx / R (the triple point is placed to within dx along each arc), given as 'bound'. "
          f"Flags: {FLAGS_LEGEND}", ""]
    if not runs:
        return md + ["No results.", ""], []
    md += [*table_head("| set | model | n | t_end | status | left 0 / 1 / 2 (deg) | right 0 / 1 / 2 (deg) | Neumann (deg) | "
                       "max error (deg) | bound 2dx/R (deg) | R_02, R_12 | arc area / pi R0^2 | p_lens - p_out | Laplace s02/R02, s12/R12 | "
           "KE end / peak | flags | wall s |")]
    series_of = {(r["label"], float(r["t_end"])): ser for r, ser in runs.values()}
    rows = sorted((r for r, _ in runs.values()),
                  key=lambda r: (r["sigmas"], MODELS.index(r["model"]) if r["model"] in MODELS else 9, int(r["resolution"]),
                                 float(r["t_end"])))
    findings = []
    for r in rows:
        worst, bound = angle_errors(r)
        fmt = lambda side: " / ".join(f"{float(r[f'{side}_{k}_deg']):.1f}" for k in range(3))
        neumann = " / ".join(f"{float(r[f'neumann_{k}_deg']):.1f}" for k in range(3))
        status = r["status"] if r["valid"] == "1" else r["status"] + ", no lens"
        jump = float(r["pressure_lens"]) - float(r["pressure_outside"])
        ke = [float(x["kinetic_energy"]) for x in series_of[(r["label"], float(r["t_end"]))]]
        settled = f"{ke[-1] / max(ke):.1e}" if ke and max(ke) > 0 else "-"
        md.append(f"| {r['sigmas']} | {r['model']} | {r['resolution']} | {float(r['t_end']):g} | {status} | "
                  f"{fmt('left')} | {fmt('right')} | {neumann} | {worst:.1f} | {bound:.1f} | "
                  f"{float(r['r_02']):.3f}, {float(r['r_12']):.3f} | {float(r['arc_area']) / float(r['initial_area']):.3f} | "
                  f"{jump:.3f} | {float(r['laplace_02']):.3f}, {float(r['laplace_12']):.3f} | {settled} | "
                  f"{series_flags(r, series_of[(r['label'], float(r['t_end']))], lens_capillary_speed(r))} | "
                  f"{float(r['wall_seconds']):.0f} |")
        if r["valid"] == "1":
            findings.append((r, worst, bound))
    md += [""]
    within = [f"{r['sigmas']}/{r['model']}/n{r['resolution']}" for r, w, b in findings if w <= b]
    beyond = [f"{r['sigmas']}/{r['model']}/n{r['resolution']} ({w:.1f} > {b:.1f} deg)" for r, w, b in findings if w > b]
    md += [f"Within the measurement's resolution: {', '.join(within) or 'none'}. "
           f"Beyond it: {', '.join(beyond) or 'none'}.", ""]
    return md, findings


def plot(runs, out):
    if not runs:
        return
    fig, ax = plt.subplots(figsize=(8, 4))
    for (label, t_end), (row, series) in sorted(runs.items()):
        if series:
            ax.semilogy([float(s["t"]) for s in series], [max(float(s["kinetic_energy"]), 1e-16) for s in series], lw=1,
                        label=f"{row['sigmas']} {row['model']} n{row['resolution']}")
    ax.set_ylim(bottom=1e-6)  # the start at rest is 0
    ax.set_xlabel("t")
    ax.set_ylabel("kinetic energy")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    finish(fig, out, dpi=110)


def read_particles(folders):
    """{label: (x, y, phase) arrays} of the runs' final particles, the later folder winning."""
    import numpy as np
    found = {}
    for folder in map(pathlib.Path, folders):
        if not table_path(folder / "neumann_lens_particles.csv"):
            continue
        rows = {}
        for row in read_rows(folder / "neumann_lens_particles.csv"):
            rows.setdefault(row["label"], []).append((float(row["x"]), float(row["y"]), int(float(row["phase"]))))
        for label, points in rows.items():
            found[label] = np.array(points)
    return found


def plot_lenses(runs, particles, out):
    """The final particles near the lens of every run with a particle file, with the fitted arcs and line."""
    import numpy as np
    shown = sorted(((row, particles[row["label"]]) for row, _ in runs.values()
                    if row["label"] in particles and "cx_02" in row),
                   key=lambda rp: (rp[0]["sigmas"], rp[0]["model"], int(rp[0]["resolution"])))
    if not shown:
        return False
    cols = 3
    fig, axes = plt.subplots((len(shown) + cols - 1) // cols, cols, figsize=(4 * cols, 3.2 * ((len(shown) + cols - 1) // cols)),
                             squeeze=False)
    colours = np.array(["tab:blue", "tab:orange", "tab:green"])
    for ax, (row, pts) in zip(axes.flat, shown):
        ax.scatter(pts[:, 0], pts[:, 1], s=2 if int(row["resolution"]) <= 50 else 0.5, c=colours[pts[:, 2].astype(int)],
                   linewidths=0)
        if row["valid"] == "1":
            phi = np.linspace(0, 2 * math.pi, 400)
            for arc in ("02", "12"):
                r, cx, cy = float(row[f"r_{arc}"]), float(row[f"cx_{arc}"]), float(row[f"cy_{arc}"])
                ax.plot(cx + r * np.cos(phi), cy + r * np.sin(phi), "k-", lw=0.6)
            x = np.linspace(0, 1, 2)
            ax.plot(x, float(row["line_y0"]) + float(row["line_slope"]) * x, "k--", lw=0.6)
            angles = "\n".join(f"phase {k}: {float(row[f'left_{k}_deg']):.1f}° / {float(row[f'right_{k}_deg']):.1f}° "
                                f"(Neumann {float(row[f'neumann_{k}_deg']):.1f}°)" for k in range(3))
            ax.text(0.02, 0.02, "inside angle, left / right triple point\n" + angles, transform=ax.transAxes, fontsize=5.5,
                    va="bottom", bbox={"facecolor": "white", "alpha": 0.8, "lw": 0})
        ax.set_xlim(0.15, 0.85)
        ax.set_ylim(0.25, 0.75)
        ax.set_aspect("equal")
        ax.set(xlabel="x", ylabel="y")
        ax.set_title(f"{row['sigmas']} coefficients, {display_name(row['model'])}, {row['resolution']} across", fontsize=8)
        ax.tick_params(labelsize=6)
    for ax in list(axes.flat)[len(shown):]:
        ax.axis("off")
    handles = [plt.Line2D([], [], ls="", marker="o", ms=4, color=c, label=f"phase {k}") for k, c in enumerate(colours)]
    handles += [plt.Line2D([], [], color="k", lw=0.6, label="fitted arcs 0/2, 1/2"),
                plt.Line2D([], [], color="k", lw=0.6, ls="--", label="fitted line 0/1")]
    fig.legend(handles=handles, loc="upper center", ncol=5, fontsize=7, frameon=False)
    finish(fig, out, dpi=110, layout_rect=(0, 0, 1, 0.96))
    return True


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    runs = read_runs(folders)
    md, _ = summary(runs)
    md += ["![three-phase kinetic energy](three_phase.png)", ""]
    plot(runs, out / "three_phase.png")
    if plot_lenses(runs, read_particles(folders), out / "three_phase_lens.png"):
        md += ["Final particles near the lens (phase 0 blue, 1 orange, 2 green), the fitted circles (solid; the "
               "arcs between the triple points are the lens), the fitted 0/1 line (dashed), and in each panel the angle "
               "measured inside each phase at the left and right triple points against the Neumann triangle's:", "",
               "![three-phase lens shapes](three_phase_lens.png)", ""]
    return "\n".join(md)
