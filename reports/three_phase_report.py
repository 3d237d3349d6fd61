#!/usr/bin/python3
"""The Neumann-triangle lens of three phases (FORMULATION.md §6.7; Hu & Adams 2006).

    three_phase_report.py OUT_DIR STUDY_DIR [STUDY_DIR ...]

Reads neumann_lens_summary.csv and neumann_lens_series.csv (or gzipped copies) of the study folders
`three_phase_study` wrote; a run is its label and end time, the later folder winning. Writes
OUT_DIR/three_phase.md (the section "Three phases: the Neumann triangle": per coefficient set, model
and resolution the angles inside each phase at both triple points against the Neumann triangle's,
the error against the measurement's resolution 2 dx / R, the lens area and the pressure jump
against the arcs' Laplace pressures, run times) and OUT_DIR/three_phase.png (kinetic energy of
every run: whether the lens had settled when it was measured). The angles are the study's
(measured in C++, verification/three_phase/neumann_lens_case.cpp).
"""
import math
import pathlib
import sys

from study_io import read_rows, table_path

MODELS = ("csf", "singularity_free", "stress")


def read_runs(folders):
    """{(label, t_end): (summary row, [series rows])}, the later folder winning."""
    runs = {}
    for folder in map(pathlib.Path, folders):
        if not table_path(folder / "neumann_lens_summary.csv"):
            continue
        series = {}
        if table_path(folder / "neumann_lens_series.csv"):
            for row in read_rows(folder / "neumann_lens_series.csv"):
                series.setdefault(row["label"], []).append(row)
        for row in read_rows(folder / "neumann_lens_summary.csv"):
            runs[(row["label"], float(row["t_end"]))] = (row, series.get(row["label"], []))
    return runs


def angle_errors(row):
    """Largest |measured - Neumann| (deg) over both triple points and the three phases, and the bound 2 dx / R_min (deg)."""
    if row["valid"] != "1":
        return math.nan, math.nan
    worst = max(abs(float(row[f"{side}_{k}_deg"]) - float(row[f"neumann_{k}_deg"]))
                for side in ("left", "right") for k in range(3))
    bound = math.degrees(2 * float(row["dx"]) / min(float(row["r_02"]), float(row["r_12"])))
    return worst, bound


def section(runs):
    md = ["## Three phases: the Neumann triangle", "",
          "A lens of phase 2 on the flat interface between phases 0 (below) and 1 (above), "
          "`scenes/three_phase/neumann_lens.toml` (sigma_01 = sigma_02 = sigma_12 = 1: every angle 120 deg) and "
          "`neumann_lens_unequal.toml` (sigma_01 = 1, sigma_02 = sigma_12 = 0.7: 135.6 / 135.6 / 88.8 deg), starting "
          "as a disc of radius 0.15, rho = 1, mu = 0.1, c = 20, quintic hdx 1.5, surface tension by the phase-wise "
          "decomposition (Hu & Adams 2006: sigma_k + sigma_l = sigma_kl, one colour per phase). At the end the "
          "0/2 and 1/2 interfaces (midpoints of particle pairs across them, away from the junction by one kernel "
          "support) are fitted by circles and the 0/1 interface by a line; at the two triple points (where the "
          "circles meet) the angle inside each phase is measured between the tangents and compared with the "
          "Neumann triangle (law of cosines on the triangle of forces). The measurement resolves an angle to "
          "about 2 dx / R (the triple point is placed to within dx along each arc), given as 'bound'.", ""]
    if not runs:
        return md + ["No results.", ""], []
    md += ["| set | model | n | t_end | status | left 0 / 1 / 2 (deg) | right 0 / 1 / 2 (deg) | Neumann (deg) | "
           "max error (deg) | bound 2dx/R (deg) | R_02, R_12 | arc area / pi R0^2 | p_lens - p_out | Laplace s02/R02, s12/R12 | wall s |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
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
        md.append(f"| {r['sigmas']} | {r['model']} | {r['resolution']} | {float(r['t_end']):g} | {status} | "
                  f"{fmt('left')} | {fmt('right')} | {neumann} | {worst:.1f} | {bound:.1f} | "
                  f"{float(r['r_02']):.3f}, {float(r['r_12']):.3f} | {float(r['arc_area']) / float(r['initial_area']):.3f} | "
                  f"{jump:.3f} | {float(r['laplace_02']):.3f}, {float(r['laplace_12']):.3f} | {float(r['wall_seconds']):.0f} |")
        if r["valid"] == "1":
            findings.append((r, worst, bound))
    md += [""]
    within = [f"{r['sigmas']}/{r['model']}/n{r['resolution']}" for r, w, b in findings if w <= b]
    beyond = [f"{r['sigmas']}/{r['model']}/n{r['resolution']} ({w:.1f} > {b:.1f} deg)" for r, w, b in findings if w > b]
    md += [f"Within the measurement's resolution: {', '.join(within) or 'none'}. "
           f"Beyond it: {', '.join(beyond) or 'none'}.", ""]
    return md, findings


def plot(runs, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if not runs:
        return
    fig, ax = plt.subplots(figsize=(8, 4))
    for (label, t_end), (row, series) in sorted(runs.items()):
        if series:
            ax.semilogy([float(s["t"]) for s in series], [max(float(s["kinetic_energy"]), 1e-16) for s in series], lw=1,
                        label=f"{row['sigmas']} {row['model']} n{row['resolution']}")
    ax.set_xlabel("t")
    ax.set_ylabel("kinetic energy")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = pathlib.Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    runs = read_runs(sys.argv[2:])
    md, _ = section(runs)
    md += ["![three-phase kinetic energy](three_phase.png)", ""]
    (out / "three_phase.md").write_text("\n".join(md))
    plot(runs, out / "three_phase.png")
    print(f"wrote {out / 'three_phase.md'} and {out / 'three_phase.png'}")


if __name__ == "__main__":
    main()
