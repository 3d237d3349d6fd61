#!/usr/bin/python3
"""The capillary wave against Prosperetti (1981) (docs/formulation.md §6.6, §7).

    section(OUT, STUDY_DIRS)   (reports/cases.py; alone: reports/section.py capillary_wave OUT STUDY_DIR...)

Reads capillary_wave_summary.csv and capillary_wave_series.csv (or gzipped copies) of the study
folders `capillary_wave_study` wrote; a run is its label and end time (runs to different end times
are tabulated apart: their rms errors cover different intervals); when one appears in more than
one folder the later folder wins. Returns the markdown (the section "Capillary wave against Prosperetti
(1981)": rms error per model and resolution, observed orders, first trough, run times, findings)
and OUT/capillary_wave.png (a(t)/a0 of every run against Prosperetti's curve from
reference/analytic.py and the inviscid cos(omega0 t)). The errors are the study's (computed in
C++ against reference/data/prosperetti_capillary_wave.csv, the tabulated Prosperetti solution).
"""
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[3] / "reference"))
from analytic import prosperetti_amplitude  # noqa: E402
from convergence import RESOLVED_SIGMAS, observed_order  # noqa: E402
from estimators import Estimate, rms_estimate  # noqa: E402
from figures import display_name, finish, plt  # noqa: E402
from study_io import read_runs_of  # noqa: E402
from report_layout import table_head  # noqa: E402
from run_flags import FLAGS_LEGEND, capillary_speed, series_flags  # noqa: E402

MODELS = ("csf", "singularity_free", "stress")


def read_runs(folders):
    """{(label, t_end): (summary row, [series rows])}, the later folder winning."""
    return read_runs_of(folders, "capillary_wave_summary.csv", ["capillary_wave_series.csv"],
                        key=lambda row: (row["label"], float(row["t_end"])))


def rms_error_estimate(row, series):
    """The run's rms error (the study's, against the tabulated reference: what the gate measures) as an Estimate. Its
    error is the sampling's (estimators.rms_estimate of the series against the closed form); its systematic part the
    spread of other estimators and references: the rms against the closed form (reference/analytic.py) minus the
    study's against the table (the table's interpolation); |a(0)/a0 - 1|, the amplitude measure's own error on the
    exact initial interface; and the periodic box's own departure from Prosperetti's infinitely deep fluids
    (box_error_floor). Below them the rms says nothing of the dynamics."""
    stored = float(row["rms_error"])
    if not series:
        return Estimate(stored, note="no series")
    t = np.array([float(s["t"]) for s in series])
    measured = np.array([float(s["amplitude"]) for s in series]) / float(row["a0"])
    sampled = rms_estimate(measured - prosperetti_amplitude(t, 1.0, **parameters(row)))
    systematic = math.hypot(sampled.value - stored, float(row["amplitude_t0_error"]), box_error_floor(row, float(row["t_end"])))
    return Estimate(stored, sampled.error, systematic)


def observed_orders(errors):
    """{n_fine: Order} between successive resolutions of one model, from {n: rms error Estimate}
    (convergence.observed_order with the errors' uncertainties)."""
    ns = sorted(errors)
    return {b: observed_order(errors[a].value, errors[b].value, a, b, errors[a].uncertainty, errors[b].uncertainty)
            for a, b in zip(ns, ns[1:])}


def order_cell(order):
    if order is None:
        return ""
    if order.value is None:
        return "not resolved" if order.reason.startswith("not resolved") else "none"
    return f"{order.value:.2f}" + ("" if order.uncertainty is None else f" ± {order.uncertainty:.2g}")


def by_model(runs):
    """{(model, t_end): {resolution: summary row}} of the runs that did not blow up, and the blown-up rows."""
    table, blown = {}, []
    for row, _ in runs.values():
        if row["status"] != "ok":
            blown.append(row)
            continue
        table.setdefault((row["model"], float(row["t_end"])), {})[int(row["resolution"])] = row
    return table, blown


def parameters(row):
    return dict(k=2 * math.pi, sigma=float(row["sigma"]), rho_upper=1.0, rho_lower=1.0, nu=float(row["nu"]))


def box_error_floor(row, t_end):
    """rms of a_ref(sigma / coth(pi)) - a_ref(sigma) over [0, t_end]: the doubly periodic box's band
    oscillates in its varicose mode, whose inviscid omega^2 is sigma k^3 / ((rho_1 + rho_2) coth(k d)),
    d = lambda / 2 (each fluid's layer between symmetry planes): an estimate of the error no resolution removes."""
    p = parameters(row)
    t = np.linspace(0, t_end, 2001)
    shifted = dict(p, sigma=p["sigma"] / (1 / math.tanh(math.pi)))
    return float(np.sqrt(np.mean((prosperetti_amplitude(t, 1.0, **shifted) - prosperetti_amplitude(t, 1.0, **p)) ** 2)))


GROWTH_FACTOR = 3.0  # a wave released from rest only decays: growth by more than this is an instability


def growth_since_release(series, t_end):
    """(early, late) largest speeds when the largest over the last 40 % of the run exceeds GROWTH_FACTOR times the
    largest over the first 30 % (the wave's own speed), else None: the flag a decaying wave must never carry, whatever
    its rms error says (the drop cases' late-growth flag compares the middle with the end, and misses a run that grew
    before its middle)."""
    t = [float(s["t"]) for s in series]
    speed = [float(s["max_speed"]) for s in series]
    early = max((v for tt, v in zip(t, speed) if tt <= 0.3 * t_end), default=0.0)
    late = max((v for tt, v in zip(t, speed) if tt >= 0.6 * t_end), default=0.0)
    return (early, late) if early > 0 and late > GROWTH_FACTOR * early else None


def growth_flag(series, t_end):
    grown = growth_since_release(series, t_end) if series else None
    return f"grows after release (max speed ×{grown[1] / grown[0]:.2g} from the first 30 % to the last 40 %)" if grown else None


def late_growth_sentences(runs):
    """The runs that grow after release (growth_since_release), in words."""
    lines = []
    for (label, t_end), (row, series) in sorted(runs.items()):
        grown = growth_since_release(series, t_end) if series else None
        if grown:
            lines.append(f"{row['model']} at {row['resolution']} per wavelength (to t = {t_end:g}): max abs(v) grows from "
                         f"{grown[0]:.3g} (t ≤ {0.3 * t_end:.2g}) to {grown[1]:.3g} (t ≥ {0.6 * t_end:.2g}): an instability, "
                         "not the decaying wave.")
    return lines


def summary(runs):
    table, blown = by_model(runs)
    md = ["## Capillary wave against Prosperetti (1981)", ""]
    if not table:
        return md + ["No complete capillary-wave run.", ""], []
    any_row = next(iter(next(iter(table.values())).values()))
    p = parameters(any_row)
    omega0 = math.sqrt(p["sigma"] * p["k"] ** 3 / 2)
    ends = sorted({t for _, t in table})
    md += [f"`capillary_wave_study` (verification/cases/capillary_wave/capillary_wave.toml, docs/formulation.md §6.6): a0 = "
           f"{float(any_row['a0'])} (a0 k = {float(any_row['a0']) * p['k']:.3f}), lambda = 1, sigma = {p['sigma']}, rho = 1 "
           f"in both fluids, nu = {p['nu']:.5f} (Laplace number {1 / p['nu'] ** 2:.0f}), c = 10, quintic hdx 1.5, "
           f"omega0 = {omega0:.3f}, runs to t = {', '.join(f'{t:g}' for t in ends)}. The amplitude is the first sine mode of the band's indicator, "
           "(2/L) sum V sin(kx); the error is the rms over the samples of (a - a_Prosperetti) / a0 (reference/analytic.py, "
           "tabulated in reference/data/prosperetti_capillary_wave.csv), ± its uncertainty: the sampling's (the larger change "
           "when only every other sample is kept) and, as systematic, the rms against the closed form minus that against the "
           "table, the amplitude measure's error at t = 0 and the box's own error below (reports/estimators.py). Order: log(e_coarse / e_fine) / "
           "log(n_fine / n_coarse) between successive resolutions ± its propagated uncertainty, none where the error does not "
           f"fall, not resolved where it falls by less than {RESOLVED_SIGMAS:g} uncertainties (reports/convergence.py). "
           f"Flags: {FLAGS_LEGEND} Here also *grows after release*: the largest speed over the last 40 % of the run "
           f"above {GROWTH_FACTOR:g} × that over the first 30 % (a wave released from rest only decays).", "",
           *table_head("| model | t_end | per wavelength | rms error | order | a(0)/a0 - 1 | first trough t (ref) | trough a/a0 (ref) | flags "
                       "| steps | wall s |")]
    findings = []
    rank = {m: i for i, m in enumerate(MODELS)}
    for model, t_end in sorted(table, key=lambda key: (key[1], rank.get(key[0], len(MODELS)), key[0])):
        rows = table[(model, t_end)]
        errors = {n: rms_error_estimate(r, runs[(r["label"], t_end)][1]) for n, r in rows.items()}
        orders = observed_orders(errors)
        for n in sorted(rows):
            r = rows[n]
            trough = f"{float(r['trough_time']):.4f} ({float(r['trough_time_ref']):.4f})" if r["trough_time"] else "-"
            depth = f"{float(r['trough_amplitude']):.4f} ({float(r['trough_amplitude_ref']):.4f})" if r["trough_time"] else "-"
            series = runs[(r["label"], t_end)][1]
            flagged = "; ".join(f for f in [series_flags(r, series, capillary_speed(p["sigma"], 1.0, 1 / n)),
                                            growth_flag(series, t_end)] if f and f != "–") or "–"
            md.append(f"| {model} | {t_end:g} | {n} | {errors[n].text('.4f')} | {order_cell(orders.get(n))} | "
                      f"{float(r['amplitude_t0_error']):+.1e} | {trough} | {depth} | {flagged} | {r['steps']} | "
                      f"{float(r['wall_seconds']):.0f} |")
        ns = sorted(errors)
        text = ", ".join(errors[n].text(".4f") for n in ns)
        where = f"at {', '.join(map(str, ns))} per wavelength"
        if len(ns) < 2:
            findings.append(f"{model} (to t = {t_end:g}): rms error {text} {where} only (no order).")
        elif all(o.value is not None for o in orders.values()):
            findings.append(f"{model} (to t = {t_end:g}): rms error {text} {where}, converging (orders "
                            f"{', '.join(order_cell(o) for o in orders.values())}).")
        elif all(errors[a].value > errors[b].value for a, b in zip(ns, ns[1:])):
            findings.append(f"{model} (to t = {t_end:g}): rms error {text} {where}: falling, but not by more than "
                            f"{RESOLVED_SIGMAS:g} uncertainties everywhere (orders "
                            f"{', '.join(order_cell(o) for o in orders.values())}): convergence not resolved.")
        else:
            findings.append(f"{model} (to t = {t_end:g}): rms error {text} {where}: does NOT converge monotonically "
                            "towards Prosperetti's solution.")
    findings += late_growth_sentences(runs)
    for t_end in ends:
        row = next(iter(next(rows for key, rows in table.items() if key[1] == t_end).values()))
        findings.append(f"To t = {t_end:g}: the periodic box's own error (the band's varicose mode, omega^2 lowered by coth(pi) "
                        f"= 1.0037 against infinitely deep fluids; irrotational estimate) is rms {box_error_floor(row, t_end):.4f} "
                        f"of a0, a floor no resolution removes; a factor-2 error in sigma would move Prosperetti's curve by rms "
                        f"{float(row['rms_doubled_sigma']):.3f} of a0.")
    findings += [f"{r['label']} blew up at t = {float(r['t_final']):.3f}." for r in blown]
    md += ["", "![capillary wave](capillary_wave.png)", "", "### What the numbers say", ""] + [f"- {f}" for f in findings]
    return md + [""], table


def plot(runs, out):
    keyed, _ = by_model(runs)
    table = {}  # per model all its runs, {(resolution, t_end): row}
    for (model, t_end), rows in keyed.items():
        table.setdefault(model, {}).update({(n, t_end): row for n, row in rows.items()})
    models = [m for m in MODELS if m in table]
    if not models:
        return
    fig, axes = plt.subplots(len(models), 1, figsize=(9, 3.2 * len(models)), sharex=True, squeeze=False)
    any_row = next(iter(table[models[0]].values()))
    t_end = max(float(r["t_end"]) for rows in table.values() for r in rows.values())
    t = np.linspace(0, t_end, 1001)
    p = parameters(any_row)
    reference = prosperetti_amplitude(t, 1.0, **p)
    omega0 = math.sqrt(p["sigma"] * p["k"] ** 3 / 2)
    for ax, model in zip(axes[:, 0], models):
        ax.plot(t, np.cos(omega0 * t), color="0.7", lw=1, ls=":", label="inviscid cos(omega0 t)")
        ax.plot(t, reference, color="k", lw=1.5, label="Prosperetti (1981)")
        for n, t_end in sorted(table[model]):
            row = table[model][(n, t_end)]
            series = runs[(row["label"], t_end)][1]
            ax.plot([float(s["t"]) for s in series], [float(s["amplitude"]) / float(row["a0"]) for s in series], lw=1,
                    label=f"{display_name(model)}, {n} per wavelength (to t = {t_end:g})")
        ax.set_ylabel("a(t) / a0")
        ax.set_title(f"{display_name(model)}: interface amplitude against Prosperetti (1981)", fontsize=9)
        ax.legend(fontsize=7, loc="upper right")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t")
    finish(fig, out, dpi=110)


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section)."""
    runs = read_runs(folders)
    md, _ = summary(runs)
    plot(runs, out / "capillary_wave.png")
    return "\n".join(md)
