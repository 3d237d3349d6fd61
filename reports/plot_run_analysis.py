#!/usr/bin/python3
"""The pressure jump of a run against Laplace's, from `sphst analyse DIR` (its analysis.json and analysis_series.csv).

Usage: plot_run_analysis.py DIR [OUT.png]   (default DIR/pressure_jump.png)

Draws the measured jump at every particle file, the Laplace jump (the analytic line), and the mean over the second
half of the run with its standard error (the band), as `sphst analyse` computed them.
"""
import json
import pathlib
import sys

from figures import finish, plt
from study_io import read_rows

if len(sys.argv) not in (2, 3):
    sys.exit(__doc__)
run = pathlib.Path(sys.argv[1])
out = pathlib.Path(sys.argv[2]) if len(sys.argv) == 3 else run / "pressure_jump.png"
analysis = json.loads((run / "analysis.json").read_text())
if "pressure_jump" not in analysis:
    sys.exit(f"{run}: no drop was measured (see sphst analyse)")
rows = read_rows(run / "analysis_series.csv")
jump = analysis["pressure_jump"]
fig, ax = plt.subplots(figsize=(7, 4))
ax.plot([float(r["t"]) for r in rows], [float(r["pressure_jump"]) for r in rows], lw=0.8, color="C0",
        label="measured Δp (inside minus outside)")
ax.axhline(jump["laplace"], color="k", lw=1.2, label=f"Laplace {jump['laplace']:.4g}")
t0, t1 = analysis["estimates_from_t"], analysis["t"][1]
error = jump["standard_error"] or 0
ax.fill_between([t0, t1], jump["mean"] - error, jump["mean"] + error, color="C1", alpha=0.3, lw=0)
ax.plot([t0, t1], [jump["mean"]] * 2, color="C1", lw=1.5,
        label=f"mean over t ≥ {t0:.3g}: {jump['mean']:.4g} ± {error:.2g} ({100 * jump['relative_error']:+.2f} %)")
ax.set(xlabel="t", ylabel="Δp", title=f"Pressure jump of the drop ({run.name})")
finish(fig, out, [ax])
print(f"wrote {out}")
