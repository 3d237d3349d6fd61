#!/usr/bin/python3
"""`sphst analyse` on a run against the drop study on the same run (ctest e2e.analyse_matches_study).

    analyse_matches_study.py SPHST MORRIS_STUDY SCENE OUT

Runs the equilibrium rod (SCENE, csf) at 25 across to t = 0.4 twice: with `sphst run`, a particle file every 2
steps, then `sphst analyse`; and with `morris_study --quick`, which samples the same state every 2 steps in memory.
Both measure with analysis/drop_measure.hpp on the same states, so the pressure jump, the late largest speed, the
capillary number and the deformation period agree but for the study's CSV, which prints 6 significant digits (the
periods 6 decimals): a relative 5e-6 or an absolute 5e-7, half a unit in its last digit (the round-off of positions
wrapped into the box is far below). The
pressure jump's standard error must be present and positive.
"""
import csv
import json
import math
import pathlib
import shutil
import subprocess
import sys

sphst, study, scene, out = sys.argv[1:5]
out = pathlib.Path(out)
shutil.rmtree(out, ignore_errors=True)
subprocess.run([sphst, "run", scene, "--out", str(out / "run"), "--threads", "1", "--set", "discretization.dx=0.04",
                "--set", "time.t_end=0.4", "--set", "output.every=2"], check=True)
subprocess.run([sphst, "analyse", str(out / "run")], check=True)
subprocess.run([study, "equilibrium_rod", str(out / "study"), "--quick", "--model", "csf", "--resolution", "25"], check=True)
analysis = json.loads((out / "run" / "analysis.json").read_text())
with open(out / "study" / "equilibrium_rod_summary.csv") as f:
    row = next(csv.DictReader(f))
pairs = {"pressure jump": (analysis["pressure_jump"]["mean"], float(row["pressure_jump"])),
         "late largest speed": (analysis["max_speed_late"], float(row["max_speed_late"])),
         "capillary number": (analysis["capillary_number"], float(row["capillary_number"])),
         }
if analysis["deformation_period"] is not None:  # none when D is at round-off (the study times its noise)
    pairs["deformation period"] = (analysis["deformation_period"], float(row["period_deformation"]))
failed = [f"{name}: analyse {a!r}, study {b!r}" for name, (a, b) in pairs.items() if not math.isclose(a, b, rel_tol=5e-6, abs_tol=5e-7)]
error = analysis["pressure_jump"]["standard_error"]
if not (error and error > 0):
    failed.append(f"no positive standard error of the pressure jump: {error!r}")
print("\n".join(failed) or f"sphst analyse agrees with morris_study: {pairs}")
sys.exit(1 if failed else 0)
