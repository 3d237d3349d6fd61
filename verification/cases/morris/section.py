#!/usr/bin/python3
"""Tables, findings and figures of the Morris (2000) drop cases (docs/formulation.md §6.3-6.5, §7).

    section(OUT, STUDY_DIRS)   (reports/cases.py; alone: reports/section.py morris OUT STUDY_DIR...)

Reads every *_summary.csv and *_series.csv (or a gzipped copy, *.csv.gz) in the study folders
written by `morris_study`. Several folders may hold parts of the same case; when a run label
appears in more than one folder, the later folder on the command line wins. A run counts once
its summary row is written (a run still going has series rows but no summary row, and a line
being written has no newline yet: both are skipped). Writes into OUT:
  (returned)                     the section "Morris (2000) drop cases" (tables and findings),
  morris_table.csv               one row per run (case, model, resolution, mu) for a closing note,
  morris_rod_pressure_jump.png   equilibrium rod: Delta p and its error against resolution,
  morris_parasitic.png           equilibrium rod: max |v| and capillary number against time,
  morris_square.png              square droplet: corner and equivalent radius, Delta p against time,
  morris_oscillation.png         oscillating rod: normalised deformation and x semi-axis against time.
The oscillating rod's damped-sinusoid fits are compared with
reference/viscous_rod.py:viscous_rod_mode when that module exists. The parts: morris_runs.py
(reading), morris_numbers.py (errors, orders, fits), morris_tables.py (tables, findings),
morris_figures.py (figures).
"""

from morris_figures import plot_oscillation, plot_parasitic, plot_rod_jump, plot_square
from morris_numbers import damped_fit
from morris_runs import CASES, read_runs, runs_of
from morris_tables import (closing_rows, compactness_sentence, fit_sentences, oscillation_section, period_sentences,
                           rod_findings, rod_section, speed_outlier_sentences, square_findings, square_section,
                           status_sentence, write_closing_table)


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    runs, notes = read_runs(folders)
    rod, square, oscillating = (runs_of(runs, c) for c in CASES)
    fits = {r.row["label"]: damped_fit(r) for r in oscillating}
    schemes = ", ".join(sorted({f"{r.row['kernel']} kernel, hdx {r.row['hdx']}" for r in runs.values()}))
    md = ["## Morris (2000) drop cases", "",
          f"`morris_study` runs (docs/formulation.md §6.3-6.5), {schemes}, three surface-tension models; "
          "analytic values from reference/analytic.py (docs/formulation.md §7). Errors are (measured - analytic) / analytic.",
          ""]
    findings = [status_sentence(list(runs.values()))]
    if rod:
        md += rod_section(rod)
        findings += rod_findings(rod)
        plot_rod_jump(rod, out / "morris_rod_pressure_jump.png")
        plot_parasitic(rod, out / "morris_parasitic.png")
    if square:
        md += square_section(square)
        findings += square_findings(square)
        plot_square(square, out / "morris_square.png")
    if oscillating:
        md += oscillation_section(oscillating, fits)
        findings += period_sentences(oscillating) + fit_sentences(oscillating, fits) + \
            speed_outlier_sentences(oscillating, "Oscillating rod") + compactness_sentence(oscillating)
        plot_oscillation(oscillating, out / "morris_oscillation.png")
    md += ["### What the numbers say", ""] + [f"- {line}" for line in findings + notes] + [""]
    write_closing_table(out / "morris_table.csv", closing_rows(rod + square + oscillating, fits))
    return "\n".join(md)
