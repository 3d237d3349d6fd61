#!/usr/bin/python3
"""Runs the verification studies the report needs, or reuses their results, and writes the report.

    make_report.py --build BUILD --out OUT [--quick] [--results DIR] [--jobs N]

`make report` in the build folder runs this with OUT = reports/out (REPORT_QUICK=1: --quick,
REPORT_RESULTS=DIR: --results DIR). Writes OUT/report.md and OUT/report.html with the figures
beside them, and the studies it ran under OUT/studies/NAME/ (sphst-study/1, reports/SCHEMA.md).

A study is run unless OUT/studies/NAME holds a complete result of the same command that is
newer than the study program and the study's scene files. --results DIR: take the stored
results in DIR (any folder below it whose provenance.json names the study, e.g. reports/results)
in place of running that study, whatever their age; the report lists their commits. --quick:
the short version of every study, a few minutes on 2 cores. Studies run --jobs at a time (one
OpenMP thread each), their output lines prefixed by their name.
"""
import argparse
import concurrent.futures
import dataclasses
import datetime
import itertools
import json
import os
import pathlib
import shutil
import subprocess
import sys
import threading
import time

import claims
from study_io import current_fingerprint, read_record, read_rows, record_fingerprint, table_path

SOURCE = pathlib.Path(__file__).resolve().parents[1]
REPORTS = SOURCE / "reports"
USAGE = "usage.json"  # beside a study's results: the wall and CPU seconds of its process as run_study saw them


@dataclasses.dataclass
class Study:
    name: str                 # folder under OUT/studies
    record: str               # the "study" its provenance.json names (full mode)
    program: str              # its path under BUILD/verification
    args: list                # "{dir}" stands for the output folder
    quick_args: list = None   # None: not part of the quick report
    quick_record: str = None  # the record's name in quick mode, when not record + "_quick"
    inputs: tuple = ()        # source files whose change makes a result stale
    section: str = ""         # the report section that reads it

    def command(self, build, directory, quick):
        args = self.quick_args if quick else self.args
        return [str(build / "verification" / self.program)] + [a.replace("{dir}", str(directory)) for a in args]

    def record_name(self, quick):
        """The study its provenance.json names: a quick run's carries "_quick" (or quick_record)."""
        return (self.quick_record or self.record + "_quick") if quick else self.record


MORRIS_CASES = ("oscillating_rod", "equilibrium_rod", "square_droplet")
SPHERE_CASES = ("oscillating_sphere", "static_sphere")  # morris_study's 3D cases (reports/sphere_report.py)
DENSITY_RATIO_SCENES = {"density_ratio_static_drop": "scenes/density_ratio/static_drop.toml",  # density_ratio_report.py
                        "density_ratio_oscillating_drop": "scenes/density_ratio/oscillating_drop.toml"}
STATIC_SCENE = ("scenes/static_flat_interface.toml",)  # the static-interface cases start from it
STUDIES = [Study(f"morris_{c}", f"morris_{c}", "morris_study", [c, "{dir}"], [c, "{dir}", "--quick"],
                 inputs=(f"scenes/morris/{c}.toml",), section="morris") for c in MORRIS_CASES] + [
] + [Study(f"morris_{c}", f"morris_{c}", "morris_study", [c, "{dir}"], [c, "{dir}", "--quick"],
          inputs=(f"scenes/sphere_3d/{c}.toml",), section="sphere") for c in SPHERE_CASES] + [
] + [Study(f"morris_{c}", f"morris_{c}", "morris_study", [c, "{dir}"], [c, "{dir}", "--quick"],
          inputs=(scene,), section="density_ratio") for c, scene in DENSITY_RATIO_SCENES.items()] + [
    Study("static_interface", "static_interface", "static_interface_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=STATIC_SCENE, section="static_interface"),
    Study("static_interface_mu", "static_interface", "static_interface_study", ["{dir}", "--base-h", "--mu", "0.01"],
          inputs=STATIC_SCENE, section="static_interface"),
    Study("static_interface_mu001", "static_interface", "static_interface_study",
          ["{dir}", "--base-h", "--kernel", "quintic", "--mu", "0.001"], inputs=STATIC_SCENE, section="static_interface"),
    Study("static_interface_shift", "static_interface", "static_interface_study",
          ["{dir}", "--base-h", "--kernel", "quintic", "--shifting", "2"], inputs=STATIC_SCENE, section="static_interface"),
    Study("capillary_wave", "capillary_wave", "capillary_wave_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=("scenes/capillary_wave/capillary_wave.toml",), section="capillary_wave"),
    Study("hydrostatic_column", "hydrostatic_column", "hydrostatic_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=("scenes/walls/hydrostatic_column.toml",), section="hydrostatic"),
    Study("three_phase", "three_phase", "three_phase_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=("scenes/three_phase/neumann_lens.toml", "scenes/three_phase/neumann_lens_unequal.toml"),
          section="three_phase"),
    Study("geometry_convergence", "geometry_convergence_full", "geometry_convergence",
          ["--subset", "full", "--threads", "1", "--out", "{dir}"], ["--subset", "fast", "--threads", "1", "--out", "{dir}"],
          quick_record="geometry_convergence_fast", section="geometry"),
]

# Accuracy against cost (reports/accuracy_cost.py): one morris_study run per configuration, under its own record
# name (accuracy_cost_CASE, never read as the Morris study), and the geometry study's timed subset for the circle.
ACCURACY_COST_MU = {"oscillating_rod": "0.05"}  # the viscosity whose exact period (viscous_rod.py) the fits approach
ACCURACY_COST_GRID = {  # (models, kernels, hdx, resolutions): products, their union is the grid
    "equilibrium_rod": [(("csf", "singularity_free", "stress"), ("cubic", "quintic", "wendland_c2", "wendland_c4"),
                         ("1.0", "1.5"), (25, 50))],
    "oscillating_rod": [(("csf", "singularity_free"), ("cubic", "quintic", "wendland_c2"), ("1.0", "1.5"), (25, 50)),
                        # 100 across: not the quintic (an estimated 7 CPU minutes a run, 8 x its 50-across run: left out)
                        (("csf", "singularity_free"), ("cubic", "wendland_c2"), ("1.5",), (100,))],
}
ACCURACY_COST_QUICK = {("csf", "cubic", "1.5", 25), ("csf", "wendland_c2", "1.5", 25)}  # per case, the quick report's runs


def grid_configurations(products):
    return list(dict.fromkeys(itertools.chain.from_iterable(itertools.product(*p) for p in products)))


def accuracy_cost_run(case, model, kernel, hdx, n, prefix=""):
    """The morris_study run of one configuration of a case's accuracy-cost study (folder prefix + NAME)."""
    record = f"accuracy_cost_{case}"
    args = [case, "{dir}", "--model", model, "--kernel", kernel, "--hdx", hdx, "--resolution", str(n)]
    args += ["--mu", ACCURACY_COST_MU[case]] if case in ACCURACY_COST_MU else []
    quick = (model, kernel, hdx, n) in ACCURACY_COST_QUICK
    return Study(f"{prefix}{model}_{kernel}_hdx{hdx}_n{n}", record, "morris_study", args + ["--study", record],
                 args + ["--quick", "--study", record + "_quick"] if quick else None,
                 inputs=(f"scenes/morris/{case}.toml",), section=record)


ACCURACY_COST_CIRCLE = Study("accuracy_cost_circle", "geometry_convergence_cost", "geometry_convergence",
                             ["--subset", "cost", "--threads", "1", "--out", "{dir}"],
                             ["--subset", "cost_fast", "--threads", "1", "--out", "{dir}"],
                             quick_record="geometry_convergence_cost_fast", section="accuracy_cost_circle")
STUDIES += [accuracy_cost_run(case, *c, prefix=f"accuracy_cost_{case}/")
            for case, grid in ACCURACY_COST_GRID.items() for c in grid_configurations(grid)] + [ACCURACY_COST_CIRCLE]

# The stability map (verification/stability/study_main.cpp; its section: reports/stability_map.py --section OUT DIR).
STUDIES.append(Study("stability", "stability_map", "stability/stability_study", ["{dir}", "--jobs", "2"], ["{dir}", "--quick"],
                     inputs=("scenes/morris/equilibrium_rod.toml",), section="stability"))


def stored_results(results_dir):
    """{record study name: [folders]} of the complete results below results_dir."""
    found = {}
    if results_dir:
        for path in sorted(pathlib.Path(results_dir).rglob("provenance.json")):
            record = read_record(path.parent)
            if record and record.get("schema") == "sphst-study/1" and record.get("status") == "complete":
                found.setdefault(record["study"], []).append(path.parent)
    return found


def reusable(study, build, directory, quick):
    """A complete result of the same command, newer than the program and the study's inputs."""
    record = read_record(directory)
    if not record or record.get("status") != "complete":
        return False
    if record["command"].split() != study.command(build, directory, quick):  # the same program (build) and arguments
        return False
    made = (directory / "provenance.json").stat().st_mtime
    sources = [pathlib.Path(study.command(build, directory, quick)[0])] + [SOURCE / i for i in study.inputs]
    return all(made > s.stat().st_mtime for s in sources)


def run_study(study, build, directory, quick, lock):
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    command = study.command(build, directory, quick)
    start, load = time.time(), os.getloadavg()
    with open(directory.parent / f"{directory.name}.log", "w") as log:
        process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                   env=dict(os.environ, OMP_NUM_THREADS="1"))
        for line in process.stdout:
            log.write(line)
            with lock:
                print(f"[{study.name}] {line.rstrip()}", flush=True)
        status, cpu = wait_with_cpu(process)
    usage = {"wall_seconds": round(time.time() - start, 3), "cpu_seconds": round(cpu, 3), "niceness": os.nice(0),
             "load_average_start": load[0], "load_average_end": os.getloadavg()[0]}
    (directory / USAGE).write_text(json.dumps(usage) + "\n")
    with lock:
        print(f"[{study.name}] finished ({'ok' if status == 0 else f'exit status {status}'}) in {usage['wall_seconds']:.0f} s "
              f"({cpu:.0f} s CPU)", flush=True)
    return status


def wait_with_cpu(process):
    """(exit status, user + system CPU seconds) of a finished child process."""
    _, raw, rusage = os.wait4(process.pid, 0)
    process.returncode = os.waitstatus_to_exitcode(raw)
    return process.returncode, rusage.ru_utime + rusage.ru_stime


def group(study):
    """The provenance table's row of a study's results: one per accuracy-cost study, else its own (None)."""
    return study.section if study.section.startswith("accuracy_cost_") else None


def demote(markdown, levels=1):
    """Headings one level down, so a section's own '#' title nests under the report's."""
    return "\n".join("#" * levels + line if line.startswith("#") else line for line in markdown.splitlines())


def demote_to(markdown, level):
    """Headings shifted so that the first is at the given level (the others keep their depth below it)."""
    first = next((len(line) - len(line.lstrip("#")) for line in markdown.splitlines() if line.startswith("#")), level)
    return demote(markdown, max(0, level - first))


def run_section(script, arguments):
    subprocess.run([sys.executable, str(REPORTS / script)] + [str(a) for a in arguments], check=True)


def study_wall_seconds(directory):
    """The record's wall time, or (records converted from provenance.txt have none) the sum of
    the wall_seconds column of its summary tables."""
    record = read_record(directory) or {}
    if record.get("wall_seconds"):
        return record["wall_seconds"]
    total = 0.0
    for table in record.get("tables", []):
        if "t" not in table["keys"] and table_path(directory / table["file"]):
            total += sum(float(row.get("wall_seconds") or 0) for row in read_rows(directory / table["file"]))
    return total


def freshness(records, fingerprint):
    """'current' when every record names the physics fingerprint of the build making the report, else 'stale'
    (made by code that computes other numbers, or before fingerprints were recorded)."""
    return "current" if all(record_fingerprint(r) == fingerprint for r in records) else "stale"


def provenance_table(used, fingerprint):
    """One row per result; the results of a group (the runs of one accuracy-cost study) in one row."""
    lines = ["| study | results | status | physics fingerprint | commit | wall s | command |", "|---|---|---|---|---|---|---|"]
    rows = {}
    for name, (how, directory, group) in used.items():
        rows.setdefault((group or name, how), []).append(directory)
    for (name, how), directories in rows.items():
        records = [read_record(d) or {} for d in directories]
        commits = ", ".join(sorted({r.get("provenance", {}).get("git_commit", "?")[:12] for r in records}))
        statuses = ", ".join(sorted({r.get("status", "?") for r in records}))
        where = directories[0] if len(directories) == 1 else pathlib.Path(os.path.commonpath(directories))
        shown = os.path.relpath(where, SOURCE) if where.is_relative_to(SOURCE) else where
        command = records[0].get("command", "?")
        if len(directories) > 1:
            name, command = f"{name} ({len(directories)} runs)", f"{command}` and the other runs' `…"
        lines.append(f"| {name} | {how}: `{shown}` | {statuses} | {freshness(records, fingerprint)} | {commits} | "
                     f"{sum(study_wall_seconds(d) for d in directories):.0f} | `{command}` |")
    return lines


def accuracy_cost_section(out, section_dirs):
    """The accuracy-cost studies' sections (accuracy_cost.py --section), those of the plan only."""
    studies = [s for s in section_dirs if s.startswith("accuracy_cost_")]
    for section in studies:
        run_section("accuracy_cost.py", ["--section", section.removeprefix("accuracy_cost_"), out] + section_dirs[section])
    if not studies:
        return []
    return ["## Accuracy against cost", "",
            "For each case with an exact answer, the error of every configuration (surface-tension model or curvature "
            "form, kernel, hdx, resolution) against its cost, the Pareto front (the configurations no other one beats in "
            "both), and for a few target errors the cheapest configuration that reaches it (`reports/accuracy_cost.py`). "
            "Time is measured on one thread (OMP_NUM_THREADS=1); the CPU seconds of the run's process where they were "
            "recorded (make_report's runner saves them in usage.json; the circle's study measures them itself), else "
            "its wall seconds. The machine-independent cost is particle-steps (steps × particles to the same simulated "
            "time) for the drops, the neighbour pairs of the normal and curvature supports for the circle. A "
            "configuration converges when its error falls at every refinement; the lucky coarse points of the others "
            "are drawn hollow and tabulated apart.", ""] + \
        [demote((out / f"{section}.md").read_text(), 1) for section in studies] + [""]


MEASUREMENTS = REPORTS / "results"  # the stored speed and precision measurements (not studies make_report runs)


def speed_precision_section(out):
    """The stored speed measurements (reports/results/speed: benchmarks/loop_bound.py's tables) and the precision
    study (reports/results/precision, rendered by precision_study.py --section): measurements of one machine on one
    day, shown as stored, never rerun by make_report."""
    speed, precision = MEASUREMENTS / "speed", MEASUREMENTS / "precision"
    if not (precision / "precision.json").exists():
        return []
    run_section("precision_study.py", ["--section", out, precision])
    lines = ["## Speed and precision (stored measurements)", "",
             "Measured once on the 2-core machine of the suite's CI (`reports/results/speed/README.md` gives the commands; "
             "`make report` does not rerun benchmarks: speed is measured, never asserted, and a shared machine gives "
             "other numbers on another day).", ""]
    for table in sorted(speed.glob("loop_bound_*.md")):  # a title line, then a heading per kernel
        title, *rest = table.read_text().splitlines()
        lines += [f"### {title}", "", demote_to("\n".join(rest), 4), ""]
    return lines + [demote_to((out / "precision.md").read_text(), 3), ""]


def stability_section(out, directories):
    """The stability map's section (stability_map.py --section OUT DIR) from its first complete result; [] when
    there is none or the script is missing."""
    complete = [d for d in directories if (read_record(d) or {}).get("status") == "complete"]
    if not complete or not (REPORTS / "stability_map.py").exists():
        print("make_report: no stability section (no complete stability result, or reports/stability_map.py missing)",
              flush=True)
        return []
    if len(complete) > 1:
        print(f"make_report: {len(complete)} stability results; the section reads {complete[0]}", flush=True)
    run_section("stability_map.py", ["--section", out, complete[0]])
    text = (out / "stability_map.md").read_text()
    figure = [] if "stability_map.png" in text else ["![stability map](stability_map.png)", ""]
    return [demote_to(text, 2), ""] + figure


def stale_note(used, fingerprint):
    """The report's statement of the build's physics fingerprint and of the results made by another."""
    stale = sorted(name for name, (_, directory, _) in used.items()
                   if freshness([read_record(directory) or {}], fingerprint) == "stale")
    text = (f"Built with physics fingerprint `{fingerprint}` (`sphst fingerprint`: a hash of the results of a fixed set "
            "of short runs over every model, kernel and form). ")
    if not stale:
        return text + "Every result below was made by a build with that fingerprint."
    return text + (f"**{len(stale)} of {len(used)} results are stale**: made by a build with another fingerprint or "
                   "before fingerprints were recorded, so the current code may compute other numbers for them "
                   "(marked in the provenance table at the end; `reports/results_provenance.py --stale` lists them).")


def write_html(markdown_text, path):
    try:
        import markdown
    except ImportError:
        sys.exit("make_report.py: the Python package 'markdown' is missing (apt install python3-markdown; ci/setup.sh does)")
    body = markdown.markdown(markdown_text, extensions=["tables"])
    style = ("body{font-family:sans-serif;max-width:75em;margin:auto;padding:1em}table{border-collapse:collapse;"
             "font-size:85%}td,th{border:1px solid #bbb;padding:2px 6px}img{max-width:100%}code{font-size:85%}")
    path.write_text(f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>sphst report</title>"
                    f"<style>{style}</style></head><body>\n{body}\n</body></html>\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--quick", action="store_true", default=os.environ.get("REPORT_QUICK", "") not in ("", "0"))
    parser.add_argument("--results", type=pathlib.Path, default=os.environ.get("REPORT_RESULTS") or None)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    build, out = args.build.resolve(), args.out.resolve()
    if args.results and not args.results.is_absolute() and not args.results.exists():
        args.results = SOURCE / args.results  # REPORT_RESULTS=reports/results from the build folder
    start = time.time()
    fingerprint = current_fingerprint(build)
    stored = stored_results(args.results)
    plan = [s for s in STUDIES if not args.quick or s.quick_args is not None]
    used, to_run = {}, []
    for study in plan:
        record = study.record_name(args.quick)
        if record in stored:
            for directory in stored[record]:
                used[f"{record} ({directory.name})"] = ("stored", directory, group(study))
            continue
        directory = out / "studies" / study.name
        if reusable(study, build, directory, args.quick):
            used[study.name] = ("reused", directory, group(study))
        else:
            to_run.append(study)
            used[study.name] = ("run now", directory, group(study))
    print(f"make_report: {'quick' if args.quick else 'full'} report into {out}: {len(to_run)} studies to run"
          f" ({', '.join(s.name for s in to_run) or 'none'}), {len(used) - len(to_run)} results reused", flush=True)
    lock = threading.Lock()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        statuses = dict(zip((s.name for s in to_run),
                            pool.map(lambda s: run_study(s, build, out / "studies" / s.name, args.quick, lock), to_run)))
    failed = [name for name, status in statuses.items() if status != 0]
    if failed:
        sys.exit(f"make_report: studies failed: {', '.join(failed)} (logs: {out / 'studies'}/NAME.log)")

    section_dirs = {}
    for study in plan:
        record = study.record_name(args.quick)
        directories = stored.get(record) or [out / "studies" / study.name]
        section_dirs.setdefault(study.section, [])
        section_dirs[study.section] += [d for d in directories if d not in section_dirs[study.section]]
    run_section("plot_geometry_convergence.py", [section_dirs["geometry"][0], out])
    run_section("static_interface_report.py", [out] + section_dirs["static_interface"])
    run_section("morris_report.py", [out] + section_dirs["morris"])
    run_section("sphere_report.py", [out] + section_dirs["sphere"])
    run_section("capillary_wave_report.py", [out] + section_dirs["capillary_wave"])
    run_section("density_ratio_report.py", [out] + section_dirs["density_ratio"])
    run_section("hydrostatic_report.py", [out] + section_dirs["hydrostatic"])
    run_section("three_phase_report.py", [out] + section_dirs["three_phase"])
    accuracy_cost = accuracy_cost_section(out, section_dirs)
    stability = stability_section(out, section_dirs.get("stability", []))
    speed_precision = speed_precision_section(out)

    elapsed = time.time() - start
    study_hours = sum(study_wall_seconds(directory) for _, directory, _ in used.values()) / 3600
    md = ["# sphst verification report", "",
          f"{'Quick' if args.quick else 'Full'} report, made {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M UTC} "
          f"by `reports/make_report.py` in {elapsed:.0f} s ({len(to_run)} studies run, the others reused or stored); "
          f"the studies behind it took {study_hours:.1f} hours of wall time in all (the ones make_report runs use "
          f"one OpenMP thread each, {args.jobs} at a time; table at the end). "
          + ("Quick mode: coarse resolutions and short times only; its numbers show that the pipeline works, "
             "not the converged answers." if args.quick else ""), "",
          stale_note(used, fingerprint), "",
          "## Claims: what the seed report and Morris (2000) concluded, and what we measured", ""]
    md += claims.claims_section(section_dirs["static_interface"], section_dirs["morris"])
    md += ["", (out / "morris.md").read_text(), ""]
    md += [(out / "sphere.md").read_text(), ""]
    md += [(out / "capillary_wave.md").read_text(), ""]
    md += [(out / "density_ratio.md").read_text(), ""]
    md += [(out / "hydrostatic.md").read_text(), ""]
    md += [(out / "three_phase.md").read_text(), ""]
    md += [demote((out / "static_interface.md").read_text()), "", "![KE](static_interface_ke.png)", "",
           "![energy](static_interface_energy.png)", ""]
    md += ["## Interface geometry: curvature and normal convergence", "", demote((out / "geometry_table.md").read_text(), 2), ""]
    md += [f"![{p.stem}]({p.name})" for p in sorted(out.glob("geometry_circle_*.png"))] + [""]
    md += accuracy_cost
    md += stability
    md += speed_precision
    md += ["## Provenance of the results", ""] + provenance_table(used, fingerprint) + [""]
    text = "\n".join(md) + "\n"
    (out / "report.md").write_text(text)
    write_html(text, out / "report.html")
    print(f"make_report: wrote {out / 'report.md'} and {out / 'report.html'} in {elapsed:.0f} s", flush=True)


if __name__ == "__main__":
    main()
