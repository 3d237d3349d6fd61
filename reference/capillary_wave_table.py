#!/usr/bin/python3
"""Writes (or checks) reference/data/prosperetti_capillary_wave.csv, the table the capillary-wave
gate and study (verification/cases/capillary_wave/) compare the SPH amplitude with.

    capillary_wave_table.py           # rewrite the table
    capillary_wave_table.py --check   # exit 1 unless the stored table is what this script writes
                                      # (header exactly, values to 1e-10: another libm may differ in the last digit)

The parameters (sigma, rho of both phases, mu, wavelength, amplitude) come from
verification/cases/capillary_wave/capillary_wave.toml; the values from analytic.py:prosperetti_amplitude
(Prosperetti 1981, tested in test_analytic.py), at t = 0, 0.001, ..., 2.5. Columns: a/a0 for the
scene's sigma, and a/a0 for 2 sigma (the gate shows that a factor-2 force error fails it). The
C++ reader interpolates linearly: the error is at most dt^2/8 max|a''| = 1.5e-5 a0 (|a''| <=
omega0^2 a0).
"""
import math
import pathlib
import sys
import tomllib

import numpy as np

from analytic import prosperetti_amplitude

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENE = ROOT / "verification/cases/capillary_wave/capillary_wave.toml"
TABLE = ROOT / "reference/data/prosperetti_capillary_wave.csv"
DT, T_END = 1e-3, 2.5


def scene_parameters():
    scene = tomllib.loads(SCENE.read_text())
    lower, upper = scene["phase"][1], scene["phase"][0]  # the band (below the wave's level) and the outer phase
    if lower["mu"] / lower["rho0"] != upper["mu"] / upper["rho0"]:
        sys.exit("capillary_wave_table.py: Prosperetti's closed form needs equal kinematic viscosities")
    wave = scene["particles"]["interface_wave"]
    return {"k": 2 * math.pi / wave["wavelength"], "sigma": scene["physics"]["surface_tension"]["sigma"],
            "rho_upper": upper["rho0"], "rho_lower": lower["rho0"], "nu": lower["mu"] / lower["rho0"],
            "a0": wave["amplitude"]}


def table_text():
    p = scene_parameters()
    t = np.round(np.arange(0, round(T_END / DT) + 1) * DT, 12)
    args = (p["k"], p["sigma"], p["rho_upper"], p["rho_lower"], p["nu"])
    a = prosperetti_amplitude(t, 1.0, *args)
    a2 = prosperetti_amplitude(t, 1.0, p["k"], 2 * p["sigma"], *args[2:])
    lines = ["# Prosperetti (1981) amplitude a(t)/a0 of a capillary wave released from rest between two infinitely deep",
             "# fluids of equal kinematic viscosity: reference/analytic.py:prosperetti_amplitude, written by",
             "# reference/capillary_wave_table.py from verification/cases/capillary_wave/capillary_wave.toml (do not edit).",
             "# parameters: " + " ".join(f"{key}={value!r}" for key, value in p.items()),
             "t,a_over_a0,a_over_a0_sigma2"]
    lines += [f"{ti:.3f},{ai:.12e},{bi:.12e}" for ti, ai, bi in zip(t, a, a2)]
    return "\n".join(lines) + "\n"


def same_table(stored, written):
    """Equal comment and header lines, values within 1e-10."""
    a, b = stored.splitlines(), written.splitlines()
    if len(a) != len(b) or a[:5] != b[:5]:
        return False
    values = lambda lines: np.array([[float(v) for v in line.split(",")] for line in lines[5:]])
    return np.allclose(values(a), values(b), rtol=0, atol=1e-10)


def main():
    text = table_text()
    if "--check" in sys.argv[1:]:
        if not TABLE.exists() or not same_table(TABLE.read_text(), text):
            sys.exit(f"{TABLE} is not what reference/capillary_wave_table.py writes from {SCENE}: rerun it")
        print(f"{TABLE.name}: up to date")
        return
    TABLE.write_text(text)
    print(f"wrote {TABLE}")


if __name__ == "__main__":
    main()
