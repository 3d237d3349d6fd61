"""The Morris section's figures (matplotlib, Agg): pressure jump against resolution, parasitic
currents, square relaxation, oscillation histories with the viscous reference.
"""
import math

from figures import display_name, finish, plt  # noqa: E402
import numpy as np  # noqa: E402

from morris_runs import INVISCID_MU_LIMIT, MODELS, NOT_AVAILABLE, by_model  # noqa: E402
from morris_numbers import expected_jump, fmt, inviscid_period, jump_error, laplace_label, viscous_reference  # noqa: E402


def resolution_styles(runs):
    ns = sorted({r.n for r in runs})
    return {n: f"C{i}" for i, n in enumerate(ns)}


def plot_rod_jump(runs, path, title="Equilibrium rod"):
    L = laplace_label(runs[0])
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for i, (model, model_runs) in enumerate(by_model(runs).items()):
        usable = [r for r in model_runs if math.isfinite(jump_error(r))]
        left.plot([r.n for r in usable], [r.num("pressure_jump") for r in usable], "o-", color=f"C{i}", label=display_name(model))
        right.loglog([r.num("dx") for r in usable], [abs(jump_error(r)) for r in usable], "o-", color=f"C{i}",
                     label=model)
    left.axhline(expected_jump(runs[0]), color="k", ls="--", label=f"{L} = {fmt(expected_jump(runs[0]))}")
    left.set(xlabel="particles across the unit box", ylabel="Δp (mean over t ≥ t_end/2)",
             title=f"{title}: pressure jump")
    add_reference_slopes(right, [r for r in runs if math.isfinite(jump_error(r))])
    right.set(xlabel="dx", ylabel=f"abs(Δp - {L}) / ({L})", title="Relative error of Δp")
    for ax in (left, right):
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    finish(fig, path, dpi=120)


def add_reference_slopes(ax, runs):
    """Lines of slope 1 and 2 through the geometric mean of the errors at the coarsest dx."""
    dx = np.array(sorted({r.num("dx") for r in runs}))
    coarse = [abs(jump_error(r)) for r in runs if r.num("dx") == dx[-1]]
    anchor = math.exp(np.mean(np.log(coarse)))
    for slope, style in ((1, ":"), (2, "-.")):
        ax.loglog(dx, anchor * (dx / dx[-1]) ** slope, "k" + style, lw=1, label=f"slope {slope}")


def plot_parasitic(runs, path, title="Equilibrium rod"):
    groups = by_model(runs)
    fig, axes = plt.subplots(1, len(groups), figsize=(5 * len(groups), 4.2), sharey=True, squeeze=False)
    colours = resolution_styles(runs)
    for ax, (model, model_runs) in zip(axes[0], groups.items()):
        for r in (r for r in model_runs if r.series):
            ax.semilogy(r.series["t"], r.series["max_speed"], color=colours[r.n], lw=1, label=f"{r.n} across")
        add_capillary_axis(ax, model_runs)
        ax.set(title=display_name(model), xlabel="t")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("max abs(v) over the particles")
    fig.suptitle(f"{title}: parasitic currents")
    finish(fig, path, dpi=120)


def add_capillary_axis(ax, runs):
    """A right-hand axis in Ca = mu max|v| / sigma when every run of the panel has the same mu/sigma."""
    scales = {r.mu / r.num("sigma") for r in runs}
    if len(scales) == 1:
        scale = scales.pop()
        secondary = ax.secondary_yaxis("right", functions=(lambda v: v * scale, lambda c: c / scale))
        secondary.set_ylabel("Ca = μ max abs(v) / σ")


def plot_square(runs, path):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    styles = dict(zip(sorted({r.n for r in runs}), ("--", "-", ":", "-.")))
    radius, jump = runs[0].num("radius"), expected_jump(runs[0])
    for r in (r for r in runs if r.series):
        colour, style = f"C{MODELS.index(r.model) if r.model in MODELS else 3}", styles[r.n]
        for ax, column in zip(axes, ("corner_radius", "equivalent_radius", "pressure_jump")):
            ax.plot(r.series["t"], r.series[column], style, color=colour, lw=1, label=f"{display_name(r.model)} {r.n} across")
    for ax, value, name in zip(axes, (radius, radius, jump), ("R", "R", "σ/R")):
        ax.axhline(value, color="k", lw=1, label=f"circle's {name} = {fmt(value)}")
    axes[0].set(ylabel="corner radius: max abs(x - xc)", title="Square droplet: corner radius")
    axes[1].set(ylabel="equivalent radius sqrt(2 <abs(x - xc)²>)", title="Equivalent radius")
    axes[2].set(ylabel="Δp (instantaneous)", title="Pressure jump", ylim=(0, 2 * jump))
    for ax in axes:
        ax.set_xlabel("t")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    finish(fig, path, dpi=120)


def plot_oscillation(runs, path, title="Oscillating rod"):
    groups, mus = by_model(runs), sorted({r.mu for r in runs})
    fig, axes = plt.subplots(len(groups), len(mus) + 1, figsize=(5 * (len(mus) + 1), 3.3 * len(groups)),
                             sharex=True, squeeze=False)
    colours, t0 = resolution_styles(runs), inviscid_period(runs[0])
    for row, (model, model_runs) in zip(axes, groups.items()):
        for ax, mu in zip(row, mus):
            for r in (r for r in model_runs if r.mu == mu and r.series):
                ax.plot(r.series["t"], normalised_deformation(r), color=colours[r.n], lw=1, label=f"{r.n} across")
            mark_half_periods(ax, t0, runs[0].num("t_final"))
            add_viscous_envelope(ax, [r for r in model_runs if r.mu == mu])
            ax.set(title=f"{display_name(model)}, μ = {fmt(mu)}", ylabel="D / max abs(D) over t ≤ T0")
        for r in (r for r in model_runs if r.series):
            style = "-" if r.mu <= INVISCID_MU_LIMIT else "--"
            row[-1].plot(r.series["t"], r.series["x_semi_axis"], style, color=colours[r.n], lw=1,
                         label=f"{r.n} across, μ {fmt(r.mu)}")
        row[-1].axhline(runs[0].num("radius"), color="k", lw=1, label="R")
        row[-1].set(title=f"{display_name(model)}: x semi-axis", ylabel="half the x-extent of the drop")
        for ax in row:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("t")
    fig.suptitle(f"{title} (dotted: multiples of T0/2 = {t0 / 2:.4g}, the inviscid zero crossings of D)")
    finish(fig, path, dpi=120)


def normalised_deformation(run):
    t, d = run.series["t"], run.series["deformation"]
    return d / np.max(np.abs(d[t <= inviscid_period(run)]))


def mark_half_periods(ax, t0, t_end):
    for k in range(1, int(t_end / (t0 / 2)) + 1):
        ax.axvline(k * t0 / 2, color="grey", ls=":", lw=0.8)


def add_viscous_envelope(ax, runs):
    """exp(-γ t) sin(ω t) normalised to its maximum and its ± envelope, (ω, γ) from viscous_rod.py."""
    reference = viscous_reference(runs[0]) if runs else None
    if reference is None:
        ax.text(0.98, 0.04, NOT_AVAILABLE, transform=ax.transAxes, ha="right", fontsize=7)
        return
    omega, gamma = 2 * math.pi / reference[0], reference[1]
    t_max = math.atan2(omega, gamma) / omega
    t = np.linspace(0, runs[0].num("t_final"), 200)
    envelope = np.exp(-gamma * (t - t_max)) / math.sin(omega * t_max)
    ax.plot(t, envelope * np.sin(omega * t), color="grey", lw=1.5, alpha=0.7,
            label=f"viscous reference e^(-γt) sin(ωt), T {fmt(reference[0])}, γ {fmt(gamma)}")
    ax.plot(t, envelope, "k--", lw=1, label="its envelope")
    ax.plot(t, -envelope, "k--", lw=1)


