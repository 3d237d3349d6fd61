#!/usr/bin/python3
"""Figures and tables of the interface-geometry convergence study (issue 4).

Reads DIR/geometry_errors.csv and DIR/geometry_orders.csv written by
build/verification/geometry_convergence --out DIR, and writes into OUT:
  geometry_<shape>_<normal>_<curvature>_<subset>_<arrangement>.png
                                             errors against dx (log-log): one figure per particle
                                             arrangement, one panel per metric, one line per
                                             kernel (quintic, cubic), hdx (1.0, 1.5) and series
  geometry_table.md                          errors and observed orders for quintic and cubic,
                                             hdx 1.0 and 1.5, on the circle (lattice, jittered,
                                             rings), for the chosen normal and curvature forms
Only rows with reliable_eps = --eps (default 0.01) are used; figures of the --shapes given (default:
every shape in the table; the report shows the circle's, about 4 s each).
Usage: section.py DIR OUT [--normal difference] [--curvature morris_corrected] [--eps 0.01] [--shapes circle,sine,...]
In the report (section(out, folders), reports/cases.py): the table and the circle's figures of the first folder.
"""
import argparse
import os
import pathlib
from collections import defaultdict

from figures import display_name, finish, plt  # noqa: E402

from convergence import fitted_order  # noqa: E402
from study_io import read_rows  # noqa: E402
from report_layout import table_head  # noqa: E402

METRICS = [("angle_l2", "normal angle L2 [rad]"), ("angle_linf", "normal angle Linf [rad]"),
           ("kappa_l2", "kappa L2 / kappa_ref"), ("kappa_linf", "kappa Linf / kappa_ref"),
           ("kappa_level_l2", "kappa - level-set kappa, L2 / kappa_ref"),
           ("kappa_mean_error", "|averaged kappa error| / kappa_ref")]
ARRANGEMENTS = ("lattice", "jitter0.1", "jitter0.2", "rings")
NORMAL, CURVATURE, EPS = "difference", "morris_corrected", 0.01  # the forms and reliability threshold shown by default


def relative(row, metric):
    value = abs(float(row[metric]))
    scale = float(row["kappa_scale"])
    return value / scale if metric.startswith("kappa") and scale > 0 else value


def series_key(row):
    return (row["arrangement"], row["kernel"], row["series"], row["series_hdx_normal"], row["series_hdx_curvature"])


def plot(rows, shape, normal, curvature, subset, out):
    """One figure per arrangement (2 x 3 panels, one per metric); the paths written."""
    chosen = [r for r in rows if r["shape"] == shape and r["normal"] == normal and r["curvature"] == curvature
              and r["subset"] == subset]
    groups = defaultdict(list)
    for r in chosen:
        groups[series_key(r)].append(r)
    paths = []
    for arrangement in [a for a in ARRANGEMENTS if any(r["arrangement"] == a for r in chosen)]:
        fig, axes = plt.subplots(2, 3, figsize=(12.6, 7.2))
        for key, group in sorted(groups.items()):
            of, kernel, series, hn, hc = key
            if of != arrangement or kernel not in ("quintic", "cubic") or hn != hc or hn not in ("1", "1.5"):
                continue
            group.sort(key=lambda r: -float(r["dx"]))
            dx = [float(r["dx"]) for r in group]
            style = ("-" if series == "fixed_hdx" else "--") + ("o" if kernel == "quintic" else "s")
            for ax, (metric, label) in zip(axes.flat, METRICS):
                ax.loglog(dx, [relative(r, metric) for r in group], style, markersize=3,
                          label=f"{display_name(kernel)}, {display_name(series)}, hdx {hn}")
                ax.set_title(label, fontsize=9)
                ax.set_xlabel("dx", fontsize=8)
                ax.grid(alpha=0.3, which="both")
        axes.flat[0].legend(fontsize=7)
        fig.suptitle(f"{shape}, {arrangement} particles: normal {normal}, curvature {curvature}, {subset} particles "
                     "(solid: fixed h/dx, dashed: fixed h)", fontsize=10)
        path = os.path.join(out, f"geometry_{shape}_{normal}_{curvature}_{subset}_{arrangement}.png")
        finish(fig, path, dpi=100)
        paths.append(path)
    return paths


def table(rows, orders, normal, curvature):
    """The table's markdown lines (a '###' title, '####' parts)."""
    lines = [f"### Circle R = 0.25: normal `{normal}`, curvature `{curvature}`", "",
             "Errors over the reliable particles within twice the normal support of the interface "
             "(`reliable`) and within h of it (`near`); kappa errors relative to 1/R = 4; `mean` is "
             "the delta-weighted mean curvature error sum (kappa - 1/R) V |n| / sum V |n| / (1/R) "
             "(signed); `level`: kappa against the curvature of the level set through each particle "
             "(1/r). `spurious`: reliable normals farther than two normal supports from the "
             "interface. Orders: least-squares slope of log error against log dx.", ""]
    chosen = [r for r in rows if r["shape"] == "circle" and r["normal"] == normal and r["curvature"] == curvature]
    for subset in ("reliable", "near"):
        lines += [f"#### {subset}", "",
                  *table_head("| arrangement | kernel | series | hdx | 1/dx | count | spurious | angle L2 | angle Linf | "
                              "kappa L2 | kappa Linf | level L2 | mean |")]
        for arrangement in ("lattice", "jitter0.1", "jitter0.2", "rings"):
            for kernel in ("quintic", "cubic"):
                for series in ("fixed_hdx", "fixed_h"):
                    for hdx in ("1", "1.5"):
                        group = [r for r in chosen if r["arrangement"] == arrangement and r["kernel"] == kernel
                                 and r["series"] == series and r["series_hdx_normal"] == hdx
                                 and r["series_hdx_curvature"] == hdx and r["subset"] == subset]
                        for r in sorted(group, key=lambda r: -float(r["dx"])):
                            scale = float(r["kappa_scale"])
                            lines.append(
                                f"| {arrangement} | {kernel} | {series} | {float(r['hdx_normal']):g} | "
                                f"{1 / float(r['dx']):.0f} | {r['count']} | {r['spurious']} | "
                                f"{float(r['angle_l2']):.2e} | {float(r['angle_linf']):.2e} | "
                                f"{float(r['kappa_l2']) / scale:.2e} | {float(r['kappa_linf']) / scale:.2e} | "
                                f"{float(r['kappa_level_l2']) / scale:.2e} | "
                                f"{float(r['kappa_mean_error']) / scale:+.2e} |")
        lines += ["", f"##### observed orders ({subset})", "",
                  *table_head("| arrangement | kernel | series | hdx | angle L2 | angle Linf | kappa L2 | kappa Linf | level L2 | "
                              "mean |")]
        fits = defaultdict(dict)
        steps = defaultdict(lambda: defaultdict(list))
        for o in orders:
            if (o["shape"] != "circle" or o["normal"] != normal or o["curvature"] != curvature
                    or o["subset"] != subset or o["series_hdx_normal"] != o["series_hdx_curvature"]):
                continue
            key = (o["arrangement"], o["kernel"], o["series"], o["series_hdx_normal"])
            steps[key][o["metric"]].append(o)
        for key, by_metric in steps.items():
            levels = sorted((r for r in chosen if (r["arrangement"], r["kernel"], r["series"], r["series_hdx_normal"]) == key
                             and r["series_hdx_curvature"] == key[3] and r["subset"] == subset),
                            key=lambda r: -float(r["dx"]))
            for metric, items in by_metric.items():
                # the study's fit spans every level (its dx_coarse/dx_fine are the series' ends); refitted here with
                # its standard error from the levels' errors
                ends = max(items, key=lambda o: float(o["dx_coarse"]) / float(o["dx_fine"]))
                fit = fitted_order([float(r["dx"]) for r in levels], [relative(r, metric) for r in levels])
                fits[key][metric] = (fit, [float(o["order"]) for o in items if o is not ends])
        for arrangement in ("lattice", "jitter0.1", "jitter0.2", "rings"):
            for kernel in ("quintic", "cubic"):
                for series in ("fixed_hdx", "fixed_h"):
                    for hdx in ("1", "1.5"):
                        f = fits.get((arrangement, kernel, series, hdx))
                        if not f:
                            continue
                        cells = []
                        for metric, _ in METRICS:
                            fit, pairs = f.get(metric, (None, []))
                            cells.append(f"{fit_text(fit)} ({', '.join(f'{p:.1f}' for p in pairs)})")
                        lines.append(f"| {arrangement} | {kernel} | {series} | {hdx} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append("Orders: the least-squares fit of log error against log dx over all levels ± its standard error (the "
                 "scatter of the levels about one power law; reports/convergence.py fitted_order; \"not resolved\" within "
                 "2 standard errors of 0), then (in brackets) the order between successive levels. The errors are exact for "
                 "their arrangement (a deterministic computation: round-off only); a jittered arrangement is one "
                 "realisation (one seed), whose spread over seeds is not measured here.")
    return lines


def fit_text(order):
    """A fitted order as 'p ± SE', 'not resolved (p ± SE)' or '–' (reports/convergence.py fitted_order)."""
    if order is None:
        return "–"
    if order.value is None:
        return f"not resolved (± {order.uncertainty:.2g})" if order.uncertainty is not None else "–"
    return f"{order.value:.2f}" + (f" ± {order.uncertainty:.2g}" if order.uncertainty is not None else "")


def read_study(folder, eps=EPS):
    """(error rows, order rows) of a geometry_convergence result at reliable_eps = eps."""
    rows = [r for r in read_rows(os.path.join(folder, "geometry_errors.csv")) if float(r["reliable_eps"]) == eps]
    orders = [o for o in read_rows(os.path.join(folder, "geometry_orders.csv")) if float(o["reliable_eps"]) == eps]
    return rows, orders


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section): the
    first folder's table and circle figures, for the default normal and curvature forms."""
    rows, orders = read_study(folders[0])
    figures = [path for subset in ("reliable", "near")
               for path in plot(rows, "circle", NORMAL, CURVATURE, subset, str(out)) if path]
    return "\n".join(["## Interface geometry: curvature and normal convergence", ""] + table(rows, orders, NORMAL, CURVATURE)
                     + [""] + [f"![{pathlib.Path(p).stem}]({pathlib.Path(p).name})" for p in sorted(figures)] + [""])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir")
    parser.add_argument("out")
    parser.add_argument("--normal", default=NORMAL)
    parser.add_argument("--curvature", default=CURVATURE)
    parser.add_argument("--eps", type=float, default=EPS)
    parser.add_argument("--shapes", help="comma-separated shapes to plot (default: all)")
    args = parser.parse_args()
    rows, orders = read_study(args.dir, args.eps)
    os.makedirs(args.out, exist_ok=True)
    written = [os.path.join(args.out, "geometry_table.md")]
    with open(written[0], "w") as f:
        f.write("\n".join(table(rows, orders, args.normal, args.curvature)) + "\n")
    shapes = sorted({r["shape"] for r in rows})
    for shape in args.shapes.split(",") if args.shapes else shapes:
        if shape not in shapes:
            parser.error(f"no rows of shape '{shape}' (the table has {', '.join(shapes)})")
        for subset in ("reliable", "near"):
            written += plot(rows, shape, args.normal, args.curvature, subset, args.out)
    for path in written:
        if path:
            print("wrote", path)


if __name__ == "__main__":
    main()
