#!/usr/bin/env bash
# Sets up, builds and runs the default scene (the static flat interface, docs/formulation.md §6.1),
# then plots its kinetic energy. Output: out/static_flat_interface/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/setup.sh
bash ci/build.sh
out=out/static_flat_interface
./build/solver/sphst run scenes/static_flat_interface.toml --out "$out" --overwrite
/usr/bin/python3 reports/plot_kinetic_energy.py "$out/diagnostics.csv" "$out/kinetic_energy.png"
echo "ci/demo.sh: wrote $out (open $out/particles.pvd in ParaView; plot: $out/kinetic_energy.png)"
