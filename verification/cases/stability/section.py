#!/usr/bin/python3
"""The stability map's report section (issue 7, "Stability at the extremes").

section(OUT, STUDY_DIRS) reads the first complete result among STUDY_DIRS, a result of `stability_study` (verification/cases/stability/study_main.cpp): stability_map.csv
(one row per cell: axis, value, model), stability_series.csv (the samples of every run; optional)
and provenance.json. It gives the section (a "## Stability at the extremes" section: the base
case, one table per axis with a row per value and a column per model, and a summary derived from the
rows) and writes OUT/stability_map.png (the map: one panel per axis, and the kinetic energy of the runs on
the dt axes). Tables may be gzipped (NAME.csv.gz, as kept in reports/results).
"""
import math
import pathlib
from collections import Counter, defaultdict

from figures import finish, plt  # noqa: E402

from estimators import batch_mean  # noqa: E402
from study_io import read_record, read_rows, table_path  # noqa: E402
from report_layout import table_head  # noqa: E402

AXES = {  # the study's axes in table order: (title, what the value is)
    "sigma": ("surface tension sigma", "sigma"),
    "sound_speed": ("sound speed c", "c"),
    "density_ratio": ("density ratio rho_drop / rho_outer", "ratio"),
    "hdx": ("smoothing length h / dx", "hdx"),
    "dt_capillary_bound": ("fixed dt where the capillary limit binds", "dt / capillary limit"),
    "dt_sound_bound": ("fixed dt where the sound limit binds", "dt / capillary limit"),
}
DT_AXES = ("dt_capillary_bound", "dt_sound_bound")
STATUS_ORDER = ("stable", "degraded", "blown_up")
STATUS_COLOURS = {"stable": "#4daf4a", "degraded": "#ff9f1c", "blown_up": "#d7191c"}
REASON_WORDS = {"ke_growth": "KE growth", "crossed": "particles across the interface", "widened": "interface widened",
                "inaccurate": "Δp more than 25 % off"}


def number(text):
    """A CSV number, None when empty."""
    return float(text) if text not in ("", None) else None


def fmt(value):
    """A parameter value as the tables show it: 0.001, 1000, 2.5."""
    return f"{value:g}"


def jump_error_text(row):
    """The pressure-jump error of a row, ± the standard error of its time mean when the series gave one
    (row["pressure_jump_error_se"], with_jump_errors); "n/a" where the run had no particle more than a kernel support
    inside the drop (R < support: hdx >= 2.1 at 25 across), so no inner pressure to measure."""
    error = float(row["pressure_jump_error"])
    if not math.isfinite(error):
        return "Δp n/a (R < support)"
    se = row.get("pressure_jump_error_se")
    return f"Δp {100 * error:+.1f}" + (f" ± {100 * se:.2g}" if se is not None else "") + " %"


def with_jump_errors(rows, series):
    """The rows, each stable one given pressure_jump_error_se: the batch-means standard error of the jump's time mean
    over t >= t_final / 2 (reports/estimators.py) relative to sigma / R, from its series."""
    for row in rows:
        samples = series.get(row["label"])
        if samples and row["status"] == "stable" and math.isfinite(float(row["pressure_jump_error"])):
            t_half = 0.5 * float(row["t_final"])
            _, se = batch_mean(p for t, p in zip(samples[0], samples[2]) if t >= t_half)
            if se is not None:
                row["pressure_jump_error_se"] = se / float(row["pressure_jump_expected"])
    return rows


def models_of(rows):
    """The models in order of first appearance."""
    return list(dict.fromkeys(r["model"] for r in rows))


def axes_of(rows):
    """The axes present, in the study's order."""
    present = {r["axis"] for r in rows}
    return [a for a in AXES if a in present] + sorted(present - set(AXES))


def axis_rows(rows, axis):
    """{value: {model: row}} for one axis, values ascending."""
    table = defaultdict(dict)
    for r in rows:
        if r["axis"] == axis:
            table[float(r["value"])][r["model"]] = r
    return dict(sorted(table.items()))


def longest_t_end(rows):
    return max(float(r["t_end"]) for r in rows)


def short_run(row, t_full):
    """True when the cell ran to a shorter t_end than the map's."""
    return float(row["t_end"]) < t_full * (1 - 1e-12)


def reason_text(row):
    return ", ".join(REASON_WORDS.get(r, r) for r in row["degraded_reasons"].split(";") if r)


def short_blow_up_reason(reason):
    """The blow-up reason without its numbers: "speed exceeds the sound speed"."""
    words = [w for w in reason.split() if not any(ch.isdigit() for ch in w)]
    return " ".join(words)


def cell_text(row, t_full):
    """A cell of an axis table: stable (with its pressure-jump error), degraded (reasons), blown up."""
    status = row["status"]
    if status == "stable":
        text = f"stable, {jump_error_text(row)}, Ca {float(row['capillary_number']):.1e}"
    elif status == "degraded":
        text = f"degraded ({reason_text(row)})"
    elif status == "blown_up":
        text = (f"blown up at step {row['blow_up_step']}, t = {float(row['blow_up_time']):.3g} "
                f"({short_blow_up_reason(row['blow_up_reason'])})")
    else:
        raise ValueError(f"unknown status '{status}' in {row['label']}")
    if short_run(row, t_full):
        text += f" [to t = {fmt(float(row['t_end']))}]"
    return text


BASE_PARAMETERS = (("sigma", "sigma"), ("sound_speed", "sound_speed"), ("density_ratio", "density_ratio"), ("hdx", "hdx"))


def base_case(rows):
    """(sigma, c, ratio, hdx) of the base case: each parameter's most common value over the automatic-dt rows
    of the other axes (those that do not vary it); None when no such rows are there (a one-axis study)."""
    base = []
    for parameter, own_axis in BASE_PARAMETERS:
        values = Counter(r[parameter] for r in rows if r["dt_mode"] == "auto" and r["axis"] != own_axis)
        if not values:
            return None
        base.append(values.most_common(1)[0][0])
    return tuple(base)


def describe_runs(axis, by_value, model):
    """One sentence fragment for one model on one axis: where it is stable, degraded, blown up."""
    values = [v for v in by_value if model in by_value[v]]
    statuses = [by_value[v][model]["status"] for v in values]
    name = AXES.get(axis, (axis, axis))[1]
    if all(s == "stable" for s in statuses):
        tested = f"{fmt(values[0])} to {fmt(values[-1])}" if len(values) > 1 else fmt(values[0])
        return f"{model} stable at every {name} tested ({tested})"
    parts = []
    stable = [v for v, s in zip(values, statuses) if s == "stable"]
    if stable:
        parts.append(f"stable at {name} = {', '.join(fmt(v) for v in stable)}")
    else:
        parts.append("never stable")
    for status, word in (("degraded", "degraded"), ("blown_up", "blown up")):
        at = [v for v, s in zip(values, statuses) if s == status]
        if at:
            parts.append(f"{word} at {', '.join(fmt(v) for v in at)}")
    return f"{model} " + "; ".join(parts)


def largest_stable_dt(by_value, model):
    """The largest fixed dt (as the row) below which every run of the model is stable, or None."""
    best = None
    for value in by_value:
        row = by_value[value].get(model)
        if row is None:
            continue
        if row["status"] != "stable":
            break
        best = row
    return best


def summary(rows):
    """The section's summary sentences, from the rows alone."""
    models = models_of(rows)
    lines = []
    for axis in axes_of(rows):
        by_value = axis_rows(rows, axis)
        fragments = [describe_runs(axis, by_value, m) for m in models if any(m in c for c in by_value.values())]
        lines.append(f"- **{AXES.get(axis, (axis,))[0]}**: " + "; ".join(fragments) + ".")
        if axis in DT_AXES:
            limits = []
            for m in models:
                row = largest_stable_dt(by_value, m)
                if row is None:
                    limits.append(f"{m} at none")
                else:
                    limits.append(f"{m} at {float(row['dt_over_capillary']):.3g} x the capillary limit "
                                  f"({float(row['dt_over_sound']):.3g} x the sound limit)")
            lines.append(f"  Largest fixed dt with every smaller one stable: {'; '.join(limits)}.")
    past = [r for r in rows if r["dt_mode"] == "fixed" and float(r["dt_over_capillary"]) > 1]
    if past:
        silent = [r for r in past if r["status"] == "stable"]
        if silent:
            which = ", ".join(f"{r['model']} at {float(r['dt_over_capillary']):.3g} x capillary "
                              f"({float(r['dt_over_sound']):.3g} x sound)" for r in silent)
            lines.append(f"- Of the {len(past)} runs with a fixed dt above the capillary limit, {len(silent)} "
                         f"{'was' if len(silent) == 1 else 'were'} judged stable: {which}.")
        else:
            lines.append(f"- Every one of the {len(past)} runs with a fixed dt above the capillary limit ended blown up "
                         "or degraded: none produced results silently.")
    return lines


def axis_table(rows, axis, models, t_full):
    """The markdown table of one axis."""
    by_value = axis_rows(rows, axis)
    name = AXES.get(axis, (axis, axis))[1]
    head = [name] + (["dt / sound limit", "dt / viscous limit"] if axis in DT_AXES else []) + models
    lines = table_head(head)
    for value, cells in by_value.items():
        any_row = next(iter(cells.values()))
        line = [fmt(value)]
        if axis in DT_AXES:
            line += [f"{float(any_row[k]):.3g}" for k in ("dt_over_sound", "dt_over_viscous")]
        line += [cell_text(cells[m], t_full) if m in cells else "" for m in models]
        lines.append("| " + " | ".join(line) + " |")
    return lines


def dt_axis_setting(rows, axis):
    """The sigma and c of a dt axis, for its heading."""
    r = next(r for r in rows if r["axis"] == axis)
    return f"sigma = {fmt(float(r['sigma']))}, c = {fmt(float(r['sound_speed']))}"


def map_section(rows, record):
    models = models_of(rows)
    t_full = longest_t_end(rows)
    first = rows[0]
    md = ["## Stability at the extremes", ""]
    if (record or {}).get("status") != "complete":
        md += [f"**Incomplete study** (status: {(record or {}).get('status', 'no provenance.json')}): the tables "
               "below are partial.", ""]
    base = base_case(rows)
    md += [f"The equilibrium rod (docs/formulation.md §6.3) at {first['particles_across']} particles across "
           f"(dx = {fmt(float(first['dx']))}), run to t = {fmt(t_full)} with every surface-tension model, one parameter "
           "varied at a time around the base case"
           + (f" sigma = {base[0]}, c = {base[1]}, rho_drop / rho_outer = {base[2]}, hdx = {base[3]}, automatic dt"
              if base else "") + " (`verification/cases/stability/`, `stability_study`). "
           "A run is *blown up* when the solver's detector stopped it (a non-finite value, or a speed above the "
           "sound speed), with the step, the time and the reason; *degraded* when it reached the end but its kinetic "
           "energy over the second half of the run peaked more than 10 times above its peak over the first half "
           "(start-up transient included), a particle ended more than 1.5 dx on the wrong side of the drop's "
           "equal-area circle, the rms width of the colour transition grew by more than dx / 2, or its pressure jump "
           "(mean over the second half) is more than 25 % off sigma / R (over twice the base case's own error at 25 "
           "across, 6-11 %: a run gone wrong, not a coarse one); *stable* otherwise, shown with the error of its "
           "pressure jump against sigma / R and its capillary number Ca = mu max|v| / sigma (second half): the verdict "
           "judges growth and a wrong jump, not the size of a steady parasitic flow, which Ca shows. "
           "The dt axes use a fixed dt, k times the capillary limit at t = 0, with `allow_unstable_dt`, in two "
           "settings chosen so that the capillary and sound limits separate (docs/formulation.md §5): there dt is also "
           "given as a multiple of the sound and viscous limits.", ""]
    short = [r for r in rows if short_run(r, t_full)]
    if short:
        md += [f"{len(short)} cells ran to a shorter time than t = {fmt(t_full)} (marked in the tables): "
               + ", ".join(sorted({f"{r['axis']} = {r['value']}" for r in short})) + ".", ""]
    base_rows = [r for r in rows if base and (r["sigma"], r["sound_speed"], r["density_ratio"], r["hdx"]) == base
                 and r["dt_mode"] == "auto"]
    seen = set()
    base_text = []
    for r in base_rows:
        if r["model"] not in seen:
            seen.add(r["model"])
            base_text.append(f"{r['model']} {cell_text(r, t_full)}")
    if base_text:
        md += ["Base case: " + "; ".join(base_text) + ".", ""]
    md += ["Summary:", ""] + summary(rows) + [""]
    for axis in axes_of(rows):
        title = AXES.get(axis, (axis,))[0]
        if axis in DT_AXES:
            title += f" ({dt_axis_setting(rows, axis)})"
        md += [f"### {title[0].upper() + title[1:]}", ""] + axis_table(rows, axis, models, t_full) + [""]
    md += ["![stability map](stability_map.png)", ""]
    return md


def read_series(directory):
    """{label: (t, kinetic energy, pressure jump)} from stability_series.csv, {} without it."""
    path = pathlib.Path(directory) / "stability_series.csv"
    if table_path(path) is None:
        return {}
    series = defaultdict(lambda: ([], [], []))
    for r in read_rows(path):
        for column, name in enumerate(("t", "kinetic_energy", "pressure_jump")):
            series[r["label"]][column].append(float(r[name]))
    return series


def patch_label(row):
    """The text on a map patch: the degraded reasons' initials (K, X, W), the blow-up step, nothing when stable."""
    if row["status"] == "degraded":
        return "".join({"ke_growth": "K", "crossed": "X", "widened": "W"}.get(r, "?") for r in row["degraded_reasons"].split(";"))
    if row["status"] == "blown_up":
        return f"step {row['blow_up_step']}"
    return ""


def figure(rows, series, path):
    """The map (one panel per axis: values x models coloured by status) and, with the series, the kinetic
    energy of the runs on the dt axes (one panel per model)."""
    axes = axes_of(rows)
    models = models_of(rows)
    dt_axes = [a for a in axes if a in DT_AXES] if series else []
    columns = 3
    map_rows = math.ceil(len(axes) / columns)
    fig, grid = plt.subplots(map_rows + (1 if dt_axes else 0), columns, figsize=(4.2 * columns, 2.6 * (map_rows + 1)),
                             squeeze=False)
    for k, axis in enumerate(axes):
        ax = grid[k // columns][k % columns]
        by_value = axis_rows(rows, axis)
        for i, cells in enumerate(by_value.values()):
            for j, m in enumerate(models):
                if m in cells:
                    ax.add_patch(plt.Rectangle((i - 0.45, j - 0.45), 0.9, 0.9, color=STATUS_COLOURS[cells[m]["status"]]))
                    ax.text(i, j, patch_label(cells[m]), ha="center", va="center", fontsize=6)
        ax.set_xlim(-0.5, len(by_value) - 0.5)
        ax.set_ylim(-0.5, len(models) - 0.5)
        ax.set_xticks(range(len(by_value)), [fmt(v) for v in by_value], fontsize=8)
        ax.set_yticks(range(len(models)), models, fontsize=8)
        ax.set_title(AXES.get(axis, (axis, axis))[1] + (f" ({dt_axis_setting(rows, axis)})" if axis in DT_AXES else ""),
                     fontsize=9)
    for k in range(len(axes), map_rows * columns):
        grid[k // columns][k % columns].axis("off")
    handles = [plt.Rectangle((0, 0), 1, 1, color=STATUS_COLOURS[s]) for s in STATUS_ORDER]
    fig.legend(handles, ["stable", "degraded (K: KE growth, X: crossed, W: widened)", "blown up (at step)"],
               loc="upper center", ncol=3, fontsize=9)
    if dt_axes:
        for j, m in enumerate(models[:columns]):
            ax = grid[map_rows][j]
            for axis, style in zip(dt_axes, ("-", ":")):
                for value, cells in axis_rows(rows, axis).items():
                    row = cells.get(m)
                    if row is None or row["label"] not in series:
                        continue
                    t, ke, _ = series[row["label"]]
                    positive = [(a, b) for a, b in zip(t, ke) if b > 0 and math.isfinite(b)]
                    if positive:
                        ax.semilogy(*zip(*positive), style, lw=1, label=f"{axis.removeprefix('dt_')} k={fmt(value)}")
            ax.set_title(f"{m}: kinetic energy on the dt axes", fontsize=9)
            ax.set_xlabel("t", fontsize=8)
            ax.legend(fontsize=5, ncol=2)
        for j in range(len(models), columns):
            grid[map_rows][j].axis("off")
    finish(fig, path, dpi=110, layout_rect=(0, 0, 1, 0.95))


def section(out, folders):
    """The section from the study folders (reports/cases.py: the one signature of every case's section): the map of
    the complete stability_study results together (a later folder's cell of an axis and label replacing an earlier
    one's: e.g. the models run apart; the base case is a cell of every axis), and its figure OUT/stability_map.png."""
    complete = [pathlib.Path(d) for d in folders if (read_record(d) or {}).get("status") == "complete"
                and table_path(pathlib.Path(d) / "stability_map.csv")]
    if not complete:
        return "## Stability at the extremes\n\nNo complete stability_study result.\n"
    by_label, series = {}, {}
    for folder in complete:
        by_label.update(((r["axis"], r["label"]), r) for r in read_rows(folder / "stability_map.csv"))
        series.update(read_series(folder))
    rows = list(by_label.values())
    if not rows:
        return f"## Stability at the extremes\n\n{complete[0]}/stability_map.csv has no rows.\n"
    rows = with_jump_errors(rows, series)
    figure(rows, series, out / "stability_map.png")
    return "\n".join(map_section(rows, read_record(complete[0]))) + "\n"
