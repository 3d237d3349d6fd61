#!/usr/bin/env bash
# Sets up, builds the sphst program and runs a surface-tension scene: the CSF equilibrium rod of
# Morris (2000) at 25 particles across (docs/formulation.md §6.3, about 15 s), then `sphst
# analyse` prints its pressure jump with the standard error against Laplace's sigma/R, and
# reports/plot_run_analysis.py draws it against the analytic line. Output: out/equilibrium_rod/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/setup.sh
bash ci/build.sh --program-only
out=out/equilibrium_rod
./build/solver/sphst run verification/cases/morris/equilibrium_rod.toml --out "$out" --overwrite \
  --set discretization.dx=0.04 --set time.t_end=2.0 --set output.every=10
./build/solver/sphst analyse "$out"
/usr/bin/python3 reports/plot_run_analysis.py "$out"
echo "ci/demo.sh: wrote $out (open $out/particles.pvd in ParaView; figure: $out/pressure_jump.png)"
