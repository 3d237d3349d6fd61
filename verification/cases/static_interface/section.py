#!/usr/bin/python3
"""Tables, conclusions and figures of the static-interface KE study (docs/formulation.md §6.1).

Reads static_interface_summary.csv / static_interface_series.csv of each study folder written
by `static_interface_study` (the series may be gzipped) and gives the section (one row per configuration:
mean and range over seeds; the seed report's three conclusions checked) with its figures
OUT/static_interface_ke.png (log10 mean KE per particle against time, seed 1) and
OUT/static_interface_energy.png (the energy budget of the quintic hdx 1.5 runs, inviscid and mu = 0.01, seed 1:
kinetic, compressional and surface energy and their sum, relative to the start).
"""
import csv
import pathlib
from collections import defaultdict

from figures import display_name, finish, plt  # noqa: E402

from study_io import open_table, read_record, read_rows  # noqa: E402
from report_layout import table_head  # noqa: E402

MODELS = ("csf", "stress", "stress_stabilised", "stress_hu_adams", "singularity_free", "variational")


def configuration(row):
    mu = float(row.get("mu", 0) or 0)
    shifting = float(row.get("shifting", 0) or 0)
    stages = f"{float(row['hdx']):.1f}/{float(row['hdx_normal']):.1f}/{float(row['hdx_curvature']):.1f}"
    background = float(row.get("background_pressure", 0) or 0)
    relax = float(row.get("relax", 0) or 0)
    return (row["kernel"], stages, row["model"], mu, shifting, row.get("pressure") or "symmetric", background, relax)


def remedy_text(key):
    """The remedies of a configuration key, e.g. " mu 0.01", " A 2", " rho2 p_b 66.7 relaxed 2"."""
    return ((f" mu {key[3]:g}" if key[3] else "") + (f" A {key[4]:g}" if key[4] else "") +
            (f" {key[5]}" if key[5] != "symmetric" else "") + (f" p_b {key[6]:g}" if key[6] else "") +
            (f" relaxed {key[7]:g}" if key[7] else ""))


def spread(values, fmt):
    lo, hi, mean = min(values), max(values), sum(values) / len(values)
    return f"{mean:{fmt}} [{lo:{fmt}}, {hi:{fmt}}]" if len(values) > 1 else f"{mean:{fmt}}"


def read(dirs):
    groups, series, peak_speed = defaultdict(list), defaultdict(list), defaultdict(float)
    budget = defaultdict(list)
    for d in dirs:
        d = pathlib.Path(d)
        summary = read_rows(d / "static_interface_summary.csv")
        commit = ((read_record(d) or {}).get("provenance") or {}).get("git_commit", "?")
        for row in summary:
            row["made_by"] = commit.removesuffix("-dirty")[:7] + ("-dirty" if commit.endswith("-dirty") else "")
            groups[configuration(row)].append(row)
        labels = {row["label"]: configuration(row) for row in summary}
        seeds = {row["label"]: row["seed"] for row in summary}
        for row in csv.DictReader(open_table(d / "static_interface_series.csv")):
            peak_speed[row["label"]] = max(peak_speed[row["label"]], float(row["max_speed_over_capillary"]))
            if seeds.get(row["label"]) == "1":
                series[labels[row["label"]]].append((float(row["t"]), float(row["log10_mean_ke"])))
                budget[labels[row["label"]]].append(
                    tuple(float(row[k]) for k in ("t", "kinetic", "compressional", "surface")))
    for rows in groups.values():
        for r in rows:
            r["peak_speed_over_capillary"] = peak_speed[r["label"]]
    return groups, series, budget


def describe(key):
    return f"{key[0]} {key[1]} {key[2]}" + remedy_text(key)


def survival(rows):
    return [float(r["t_final"]) if r["status"] == "blown_up" else float("inf") for r in rows]


def compare(groups, better, worse, what):
    """Pairs of configurations differing only as (better, worse) say; survival time to blow-up (or
    the final KE growth if neither blows up) by seed; 'beyond spread' when every seed of one beats
    every seed of the other. Returns (pairs where it holds, pairs, markdown lines)."""
    lines, wins, clear = [], 0, 0
    for key, rows in sorted(groups.items()):
        other = worse(key)
        if other is None or other not in groups or not better(key):
            continue
        a, b = rows, groups[other]
        sa, sb = survival(a), survival(b)
        if all(x == float("inf") for x in sa + sb):
            ga = [float(r["log10_ke_growth"]) for r in a]
            gb = [float(r["log10_ke_growth"]) for r in b]
            win = sum(ga) / len(ga) < sum(gb) / len(gb)
            beyond = max(ga) < min(gb) if win else max(gb) < min(ga)
            detail = f"final dlog10 KE {spread(ga, '+.2f')} vs {spread(gb, '+.2f')}"
        else:
            mean = lambda v: sum(v) / len(v)
            win = mean(sa) > mean(sb)
            beyond = min(sa) > max(sb) if win else min(sb) > max(sa)
            fmt = lambda v: "stable" if v == float("inf") else f"{v:.3f}"
            detail = (f"blow-up t {fmt(mean(sa))} [{fmt(min(sa))}, {fmt(max(sa))}] vs "
                      f"{fmt(mean(sb))} [{fmt(min(sb))}, {fmt(max(sb))}]")
        wins += win
        clear += win and beyond
        lines.append(f"| {describe(key)} vs {other[0]} {other[1]} | {detail} | "
                     f"{'yes' if win else 'no'}{' (beyond seed spread)' if beyond else ''} |")
    summary = f"**{what}**: holds in {wins} of {len(lines)} pairs ({clear} beyond the seed spread)."
    table = ["", *table_head("| configuration vs | measured (mean [min, max] over seeds) | holds |")] + lines if lines else []
    return wins, len(lines), [summary] + table + [""]


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    groups, series, budget = read(folders)
    md = ["## Static flat interface, KE study (docs/formulation.md §6.1)", "",
          "Per configuration (kernel, hdx/normal-stage hdx/curvature-stage hdx, model, Morris mu, shifting A, "
          "pressure form, background pressure p_b and, for a relaxed start, the relaxation time), "
          "mean [min, max] over seeds. dlog10 KE: log10 of mean KE per particle at the end minus at t = 0 "
          "(+3 = blown up: KE > 1000 x start). crossed: particles more than 1.5 dx across their initial "
          "interface (max over the run). vmax/vcap: max speed over the capillary speed "
          "sqrt(sigma/(rho dx)) = 10, the largest over the run (the initial speed is 0.005 of it). made by: the "
          "commit of the study build that made the row's runs.", "",
          *table_head("| kernel | hdx (all/normal/curv.) | model | mu | A | pressure, p_b, relaxed | seeds | blown up | end t | final dlog10 KE | "
                      "max dlog10 KE | dlog10 KE at t = 0.05 | crossed | vmax/vcap | thickness | made by |")]
    for key, rows in sorted(groups.items()):
        f = lambda name: [float(r[name]) for r in rows]
        md.append(f"| {key[0]} | {key[1]} | {key[2]} | {key[3]:g} | {key[4]:g} | {key[5]}, {key[6]:g}, {key[7]:g} | {len(rows)} | "
                  f"{sum(r['status'] == 'blown_up' for r in rows)} | {spread(f('t_final'), '.3f')} | "
                  f"{spread(f('log10_ke_growth'), '+.2f')} | {spread(f('max_log10_ke_growth'), '+.2f')} | "
                  f"{spread(f('log10_ke_growth_at_gate'), '+.2f') if 'log10_ke_growth_at_gate' in rows[0] else '-'} | "
                  f"{spread(f('max_crossed'), '.0f')} | {spread(f('peak_speed_over_capillary'), '.3f')} | "
                  f"{spread(f('final_thickness'), '.4f')} | {', '.join(sorted({r['made_by'] for r in rows}))} |")
    md.append("")
    md.append("### The seed report's conclusions")
    md.append("")
    kernel_pair = lambda key: (("cubic",) + key[1:]) if key[0] == "quintic" else None
    md += compare(groups, lambda k: k[0] == "quintic", kernel_pair, "Quintic more stable than cubic")[2]
    hdx_pair = lambda key: (key[0], "1.0/1.0/1.0") + key[2:] if key[1] == "1.5/1.5/1.5" else None
    md += compare(groups, lambda k: k[1] == "1.5/1.5/1.5", hdx_pair, "hdx 1.5 more stable than hdx 1.0")[2]
    curv_pair = lambda key: (key[0], "1.0/1.0/1.0") + key[2:] if key[1] == "1.0/1.0/1.5" else None
    md += compare(groups, lambda k: k[1] == "1.0/1.0/1.5", curv_pair,
                  "Larger curvature h best: (b) curvature stage at 1.5 vs all at 1.0")[2]
    curv_vs_normal = lambda key: (key[0], "1.0/1.5/1.0") + key[2:] if key[1] == "1.0/1.0/1.5" else None
    md += compare(groups, lambda k: k[1] == "1.0/1.0/1.5", curv_vs_normal,
                  "Larger curvature h best: (b) curvature stage at 1.5 vs (a) normal stage at 1.5")[2]
    code_pair = lambda key: (key[0], "1.5/1.0/1.0") + key[2:] if key[1] == "1.5/1.5/1.5" else None
    md += compare(groups, lambda k: k[1] == "1.5/1.5/1.5", code_pair,
                  "Larger stage h best: all at 1.5 vs (c) the report's code (normal, curvature at 1.0)")[2]

    energy_gradient = [(key, points) for key, points in sorted(budget.items()) if key[2] == "variational" and key[5] == "rho2"]
    if energy_gradient:
        md += ["", "### The variational model's energy (seed 1)", "",
               "Its force is the exact gradient of the surface energy E_s (docs/formulation.md §4.4), so kinetic + "
               "compressional + surface energy is conserved to the integrator's O(dt^2). E_s at the start of the "
               "inviscid run over sigma L (L = 1, the two interfaces' length) is what the discrete measure counts for "
               "that arrangement (1 on the lattice).", "",
               *table_head("| configuration | E_s(0) / sigma L | E_s range / sigma L | max KE / KE(0) | max abs(E - E(0)) / E(0) | made by |")]
        for key, points in energy_gradient:
            total = [k + c + e for _, k, c, e in points]
            md.append(f"| {describe(key)} | {points[0][3]:.4f} | [{min(p[3] for p in points):.4f}, "
                      f"{max(p[3] for p in points):.4f}] | {max(p[1] for p in points) / points[0][1]:.2f} | "
                      f"{max(abs(e - total[0]) for e in total) / total[0]:.1e} | "
                      f"{', '.join(sorted({r['made_by'] for r in groups[key]}))} |")
        md.append("")

    fig, axes = plt.subplots(2, len(MODELS), figsize=(5 * len(MODELS), 8.5), sharey=True, sharex=True)
    plain = lambda k: not k[3] and not k[4] and k[5] == "symmetric" and not k[6] and not k[7]
    for row, (title, wanted) in enumerate((("inviscid (the report's scheme)", plain),
                                           ("with a remedy (mu, A: shifting, p_b)", lambda k: not plain(k)))):
        for ax, model in zip(axes[row], MODELS):
            for key, points in sorted(series.items()):
                if key[2] != model or key[1] not in ("1.5/1.5/1.5", "1.0/1.0/1.0") or not wanted(key):
                    continue
                t, ke = zip(*points)
                style = "-" if key[1] == "1.5/1.5/1.5" else "--"
                extra = remedy_text(key)
                ax.plot(t, [k - ke[0] for k in ke], style, label=f"{display_name(key[0])} hdx {key[1][:3]}{extra}")
            ax.set_title(f"{display_name(model)}, {title}", fontsize=9)
            ax.grid(alpha=0.3)
            if ax.lines:
                ax.legend(fontsize=6, ncol=2)
        axes[row][0].set_ylabel("log10 KE(t) - log10 KE(0) (seed 1)")
    for ax in axes[1]:
        ax.set_xlabel("t")
    finish(fig, out / "static_interface_ke.png")
    fig, axes = plt.subplots(1, len(MODELS), figsize=(5 * len(MODELS), 4.2), sharey=True)
    for ax, model in zip(axes, MODELS):
        for key, points in sorted(budget.items()):
            if key[:3] != ("quintic", "1.5/1.5/1.5", model) or key[4] or key[3] not in (0, 0.01) or key[6] or key[7]:
                continue
            t, kinetic, compressional, surface = zip(*points)
            total = [k + c + s for k, c, s in zip(kinetic, compressional, surface)]
            label = f"mu {key[3]:g}" if key[3] else "inviscid"
            style = "--" if key[3] else "-"
            for values, name, color in ((kinetic, "kinetic", "C0"), (compressional, "compressional", "C1"),
                                        ([s - surface[0] for s in surface], "surface - surface(0)", "C2"),
                                        ([e - total[0] for e in total], "total - total(0)", "k")):
                ax.plot(t, [v / kinetic[0] for v in values], style, color=color, label=f"{name}, {label}")
        ax.set_title(f"{display_name(model)}, quintic hdx 1.5, seed 1", fontsize=9)
        ax.set_yscale("symlog", linthresh=1e-2)
        ax.set_xlabel("t")
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(fontsize=6)
    axes[0].set_ylabel("energy / initial kinetic energy")
    finish(fig, out / "static_interface_energy.png")
    md += ["", "![KE](static_interface_ke.png)", "", "![energy](static_interface_energy.png)", ""]
    return "\n".join(md)

