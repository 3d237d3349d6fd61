#!/usr/bin/python3
"""The energy-budget section (case README.md): which surface-tension forms create energy.

Reads energy_budget_summary.csv / energy_budget_series.csv of each study folder written by
`energy_budget_study` and gives one table per (viscosity, background pressure): for each form, the budget
error max |B - B0| / B0 at the three steps, the observed orders, the signed error at the end of the finest
run and the verdict; with the figure OUT/energy_budget.png ((B - B0) / B0 against t at the finest step).
"""
import math
import pathlib
from collections import defaultdict

from figures import display_name, finish, plt  # noqa: E402

from study_io import read_record, read_rows  # noqa: E402
from report_layout import table_head  # noqa: E402

# An order within this of 2 is the integrator's (the margin of the unit gates: the pre-asymptotic range).
ORDER_MARGIN = 0.25
# Errors that change by less than this fraction when dt halves are the form's own, not the integrator's.
DT_INDEPENDENT = 0.1


def made_by(folder):
    commit = ((read_record(folder) or {}).get("provenance") or {}).get("git_commit", "?")
    return commit.removesuffix("-dirty")[:7] + ("-dirty" if commit.endswith("-dirty") else "")


def read(folders):
    """{(mu, p_b): {form: [rows by dt, largest first]}}, {label: [(t, (B - B0)/B0)]}."""
    runs, series = defaultdict(lambda: defaultdict(list)), {}
    for folder in map(pathlib.Path, folders):
        commit = made_by(folder)
        rows = read_rows(folder / "energy_budget_summary.csv")
        for row in rows:
            row["made_by"] = commit
            runs[(float(row["mu"]), float(row["background_pressure"]))][row["form"]].append(row)
        budget0 = {row["label"]: float(row["budget0"]) for row in rows}
        for row in read_rows(folder / "energy_budget_series.csv"):
            b = sum(float(row[k]) for k in ("kinetic", "compressional", "surface", "dissipation"))
            b0 = budget0[row["label"]]
            series.setdefault(row["label"], []).append((float(row["t"]), (b - b0) / b0))
    for by_form in runs.values():
        for rows in by_form.values():
            rows.sort(key=lambda r: -float(r["dt"]))
    return runs, series


def verdict(rows):
    """What the budget errors of one form at successive halvings of dt say."""
    blown = [r for r in rows if r["status"] != "ok"]
    if blown:
        return "blew up at t = " + ", ".join(f"{float(r['t_final']):.4f} (dt {float(r['dt']):g})" for r in blown)
    errors = [float(r["max_budget_error"]) for r in rows]
    orders = [math.log2(a / b) for a, b in zip(errors, errors[1:])]
    if orders and all(abs(p - 2) <= ORDER_MARGIN for p in orders):
        return "conserves: O(dt^2)"
    change = abs(errors[-2] - errors[-1]) / errors[-1] if len(errors) > 1 else math.inf
    if change < DT_INDEPENDENT:
        final = float(rows[-1]["final_budget_error"])
        if abs(final) < 0.5 * errors[-1]:
            return "not conserved: the error does not fall with dt (and changes sign)"
        return ("creates" if final > 0 else "destroys") + " energy: the error does not fall with dt"
    return "not resolved (neither dt^2 nor dt-independent)"


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    runs, series = read(folders)
    md = ["## The energy budget: which surface-tension forms create energy", "",
          "The oscillating rod of Morris (2000) at 50 across (energy_budget/oscillating_drop.toml: quintic hdx 1.5, "
          "c = 40, V0 = 10, to t = 0.1), with summation density, the p/rho^2 pressure form and velocity Verlet at a "
          "fixed step, under which the flow alone conserves kinetic + compressional energy to O(dt^2) "
          "(docs/formulation.md §2). B = kinetic + compressional + surface + viscous dissipation D. "
          f"The table gives max |B - B0| / B0 at dt = 1e-4, 5e-5 and 2.5e-5, the observed orders and the signed "
          "(B - B0) / B0 at the end of the finest run. The verdict reads:", "",
          f"- **conserves**: every order is within {ORDER_MARGIN} of 2, the integrator's order.",
          f"- **creates/destroys energy**: the error changes by less than {DT_INDEPENDENT:.0%} between the two "
          "finest steps, so it is the form's own semi-discrete error, not the integrator's.",
          "- **not resolved**: neither.", "",
          "D/B0 is at the end of the finest run. E_s(0)/B0 is the share of the surface energy at the start. "
          "made by: the commit of the study build.", ""]
    for (mu, p_b), by_form in sorted(runs.items()):
        md += [f"### {'inviscid' if mu == 0 else f'Morris mu = {mu:g}'}, p_b = {p_b:.4g}", "",
               *table_head("| form | max abs(B - B0)/B0 (dt, dt/2, dt/4) | observed orders | (B - B0)/B0 at the end | "
                           "D/B0 | E_s(0)/B0 | verdict | made by |")]
        for form, rows in sorted(by_form.items()):
            errors = [float(r["max_budget_error"]) for r in rows]
            orders = [math.log2(a / b) for a, b in zip(errors, errors[1:]) if a > 0 and b > 0]
            last = rows[-1]
            md.append(f"| {form} | {', '.join(f'{e:.3e}' for e in errors)} | {', '.join(f'{p:.2f}' for p in orders)} | "
                      f"{float(last['final_budget_error']):+.3e} | {float(last['final_dissipation']):.3f} | "
                      f"{float(last['surface0']) / float(last['budget0']):.3f} | {verdict(rows)} | "
                      f"{', '.join(sorted({r['made_by'] for r in rows}))} |")
        md.append("")

    cases = sorted(runs)
    fig, axes = plt.subplots(1, len(cases), figsize=(4.6 * len(cases), 4), sharey=True, squeeze=False)
    for ax, (mu, p_b) in zip(axes[0], cases):
        for form, rows in sorted(runs[(mu, p_b)].items()):
            finest = rows[-1]
            t, e = zip(*series.get(finest["label"], [(0, 0)]))
            ax.plot(t, e, label=display_name(form))
        ax.set_title(f"{'inviscid' if mu == 0 else f'mu {mu:g}'}, p_b {p_b:.4g}, dt {float(rows[-1]['dt']):g}", fontsize=9)
        ax.set_yscale("symlog", linthresh=1e-6)
        ax.set_xlabel("t")
    axes[0][0].set_ylabel("(B - B0) / B0")
    finish(fig, out / "energy_budget.png", axes[0])
    md += ["![energy budget](energy_budget.png)", ""]
    return "\n".join(md)
