#!/usr/bin/python3
"""The discrete surface energy of a flat interface against a gap opened between the phases.

    /usr/bin/python3 gap_energy.py

Two half-lattices (dx = 0.02, a periodic strip 0.5 wide, 12 rows each side), colour 0 below and 1
above, the upper one lifted by a gap g. E_s / sigma L with E_s = sigma sum_a V_a |n_a|, V = dx^2 and the
colour-difference normal n_a = sum_b V (c_b - c_a) grad_a W_ab of the variational model
(docs/formulation.md §4.4), quintic hdx 1.5; also with n normalised by the Shepard sum sum_b V W_ab
and by the Bonet-Lok moment sum_b V grad_a W_ab (x) (x_b - x_a) (its inverse applied). Prints one line
per form; its output is stored in reports/results/static_interface/gap_energy.txt (docs/formulation.md §8).
Runs in a few seconds.
"""
import datetime
import subprocess

import numpy as np

DX, HDX, WIDTH, ROWS = 0.02, 1.5, 0.5, 12
H = HDX * DX
GAPS = (0.0, 0.1, 0.25, 0.5, 1.0)  # in dx


def quintic(r):
    """W and dW/dr of the quintic spline (Morris 1996) in 2D, support 3h."""
    q = r / H
    scale = 7.0 / (478 * np.pi * H * H)
    terms = [(3 - q, 1), (2 - q, -6), (1 - q, 15)]
    w = sum(c * np.where(t > 0, t, 0) ** 5 for t, c in terms)
    dw = sum(-5 * c * np.where(t > 0, t, 0) ** 4 for t, c in terms)
    return scale * w, scale * dw / H


def energy(gap, form):
    """E_s / sigma L of the two half-lattices with the gap (in units of length) and the normal's form."""
    nx = round(WIDTH / DX)
    x = (np.arange(nx) + 0.5) * DX
    lower = -DX / 2 - DX * np.arange(ROWS)
    upper = DX / 2 + gap + DX * np.arange(ROWS)
    X = np.concatenate([np.tile(x, ROWS), np.tile(x, ROWS)])
    Y = np.concatenate([np.repeat(lower, nx), np.repeat(upper, nx)])
    C = np.concatenate([np.zeros(nx * ROWS), np.ones(nx * ROWS)])
    V = DX * DX
    total = 0.0
    for a in np.where(np.abs(Y) < 3 * H + gap + DX)[0]:  # beyond, no unlike neighbour: n = 0
        rx = X[a] - X
        rx -= WIDTH * np.round(rx / WIDTH)
        ry = Y[a] - Y
        r = np.hypot(rx, ry)
        near = (r > 0) & (r < 3 * H)
        w, dw = quintic(r[near])
        grad = np.stack([dw * rx[near] / r[near], dw * ry[near] / r[near]])  # grad_a W_ab
        n = (V * (C[near] - C[a]) * grad).sum(axis=1)
        if form == "shepard":
            n /= V * w.sum() + V * quintic(np.array([0.0]))[0][0]
        elif form == "bonet_lok":
            moment = V * grad @ np.stack([-rx[near], -ry[near]]).T  # sum_b V grad W (x) (x_b - x_a)
            n = np.linalg.solve(moment, n)
        total += V * np.linalg.norm(n)
    return total / WIDTH


def main():
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True).stdout.strip()
    print(f"# verification/cases/static_interface/gap_energy.py at commit {commit}{'-dirty' if dirty else ''}, "
          f"{datetime.datetime.utcnow():%Y-%m-%dT%H:%MZ}, numpy {np.__version__}")
    print("# E_s / sigma L of a flat lattice interface (quintic hdx 1.5, dx 0.02) against a gap g between the phases")
    print("form       " + "".join(f"  g={g:4.2f}dx" for g in GAPS))
    for form in ("plain", "shepard", "bonet_lok"):
        print(f"{form:10s} " + "".join(f"  {energy(g * DX, form):9.4f}" for g in GAPS))


if __name__ == "__main__":
    main()
