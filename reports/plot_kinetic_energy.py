#!/usr/bin/python3
"""Plots log10 of the mean kinetic energy per particle against time from a diagnostics.csv.

Usage: plot_kinetic_energy.py DIAGNOSTICS.csv OUT.png [--particles N]
The particle count is read from summary.json beside the CSV when not given.
"""
import argparse
import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("diagnostics", type=pathlib.Path)
    parser.add_argument("output", type=pathlib.Path)
    parser.add_argument("--particles", type=int, default=None)
    args = parser.parse_args()

    data = np.genfromtxt(args.diagnostics, delimiter=",", names=True)
    particles = args.particles
    if particles is None:
        summary = json.loads((args.diagnostics.parent / "summary.json").read_text())
        particles = summary["particles"]
    mean_ke = data["kinetic_energy"] / particles

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(data["t"], np.log10(mean_ke), lw=1.5)
    ax.set_xlabel("t")
    ax.set_ylabel("log10(mean kinetic energy per particle)")
    ax.set_title(args.diagnostics.parent.name)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
