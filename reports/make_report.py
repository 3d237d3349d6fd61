#!/usr/bin/python3
"""Writes the verification report from study results: stored ones by default, or after running a plan.

    make_report.py --build BUILD --out OUT [--plan stored|pipeline|quick|full] [--results DIR] [--jobs N]
                   [--dry-run] [--regenerate [--budget-minutes M]] [--studies A,B,...]

--plan stored (the default; `make report`): the report from the stored results in --results (default
reports/results: any folder below it whose provenance.json names a study), running nothing; a study
with no stored result is listed as missing. Under a minute.
--plan quick | full (`make report_quick`, `make report_full`): the short or the whole version of
every study. A study is taken from --results when given and stored there; else it is reused from
OUT/studies/NAME when that holds a complete result of the same command newer than the study
program and its scene files (so a stopped plan resumes where it stopped); else it is run. The plan
and its time estimate (from earlier results of each study) are printed before anything runs;
--dry-run stops there. --plan pipeline (ctest report.pipeline): the quick plan with one
surface-tension model (csf) wherever a study takes --model: a check that every study program,
section and the report work together, in a few minutes.
--regenerate (with a plan that runs and --results DIR): the studies whose results in DIR are stale (their
physics fingerprint is not the build's, or they have none) or missing are rerun, and each record's new
results are stored as DIR/NAME (the study's name), replacing the stale folders of that record; a result built
from an uncommitted tree is never stored into reports/results. --budget-minutes M: only the records whose
estimated time fits in M minutes (at least one), so a regeneration can be spread over several invocations; each
invocation goes on where the last stopped (complete studies in OUT/studies are reused, current stored ones
kept). --studies A,B: only these studies of the plan.
Studies run --jobs at a time (one OpenMP thread each), their output lines prefixed by their name,
into OUT/studies/NAME/ (sphst-study/1, reports/SCHEMA.md). Writes OUT/report.md and OUT/report.html
with the figures beside them; it stops with an error rather than link a figure it did not make.
"""
import argparse
import concurrent.futures
import re
import dataclasses
import datetime
import gzip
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
from report_layout import move_long_tables, with_contents
from study_io import current_fingerprint, read_record, read_rows, record_fingerprint, table_path

SOURCE = pathlib.Path(__file__).resolve().parents[1]
REPORTS = SOURCE / "reports"
USAGE = "usage.json"  # beside a study's results: the wall and CPU seconds of its process as run_study saw them


@dataclasses.dataclass(frozen=True)
class Plan:
    name: str
    quick: bool      # the studies' short versions (quick_args), under their quick record names
    one_model: bool  # csf only, wherever a study takes --model
    runs: bool       # runs the studies it has no result of (stored: never)


PLANS = {"stored": Plan("stored", False, False, False), "pipeline": Plan("pipeline", True, True, True),
         "quick": Plan("quick", True, False, True), "full": Plan("full", False, False, True)}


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
    takes_model: bool = False  # the program takes --model (the pipeline plan runs csf only)

    def command(self, build, directory, plan):
        args = (self.quick_args if plan.quick else self.args) + (["--model", "csf"] if plan.one_model and self.takes_model else [])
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
                 inputs=(f"scenes/morris/{c}.toml",), section="morris", takes_model=True) for c in MORRIS_CASES] + [
] + [Study(f"morris_{c}", f"morris_{c}", "morris_study", [c, "{dir}"], [c, "{dir}", "--quick"],
          inputs=(f"scenes/sphere_3d/{c}.toml",), section="sphere", takes_model=True) for c in SPHERE_CASES] + [
] + [Study(f"morris_{c}", f"morris_{c}", "morris_study", [c, "{dir}"], [c, "{dir}", "--quick"],
          inputs=(scene,), section="density_ratio", takes_model=True) for c, scene in DENSITY_RATIO_SCENES.items()] + [
    Study("static_interface", "static_interface", "static_interface_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=STATIC_SCENE, section="static_interface", takes_model=True),
    Study("static_interface_mu", "static_interface", "static_interface_study", ["{dir}", "--base-h", "--mu", "0.01"],
          inputs=STATIC_SCENE, section="static_interface"),
    Study("static_interface_mu001", "static_interface", "static_interface_study",
          ["{dir}", "--base-h", "--kernel", "quintic", "--mu", "0.001"], inputs=STATIC_SCENE, section="static_interface"),
    Study("static_interface_shift", "static_interface", "static_interface_study",
          ["{dir}", "--base-h", "--kernel", "quintic", "--shifting", "2"], inputs=STATIC_SCENE, section="static_interface"),
    Study("capillary_wave", "capillary_wave", "capillary_wave_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=("scenes/capillary_wave/capillary_wave.toml",), section="capillary_wave", takes_model=True),
    Study("hydrostatic_column", "hydrostatic_column", "hydrostatic_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=("scenes/walls/hydrostatic_column.toml",), section="hydrostatic"),
    Study("three_phase", "three_phase", "three_phase_study", ["{dir}"], ["{dir}", "--quick"],
          inputs=("scenes/three_phase/neumann_lens.toml", "scenes/three_phase/neumann_lens_unequal.toml"),
          section="three_phase", takes_model=True),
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
                     inputs=("scenes/morris/equilibrium_rod.toml",), section="stability", takes_model=True))


def stored_results(results_dir):
    """{record study name: [folders]} of the complete results below results_dir."""
    found = {}
    if results_dir:
        for path in sorted(pathlib.Path(results_dir).rglob("provenance.json")):
            record = read_record(path.parent)
            if record and record.get("schema") == "sphst-study/1" and record.get("status") == "complete":
                found.setdefault(record["study"], []).append(path.parent)
    return found


def reusable(study, build, directory, plan):
    """A complete result of the same command, newer than the program and the study's inputs."""
    record = read_record(directory)
    if not record or record.get("status") != "complete":
        return False
    if record["command"].split() != study.command(build, directory, plan):  # the same program (build) and arguments
        return False
    made = (directory / "provenance.json").stat().st_mtime
    sources = [pathlib.Path(study.command(build, directory, plan)[0])] + [SOURCE / i for i in study.inputs]
    return all(made > s.stat().st_mtime for s in sources)


def run_study(study, build, directory, plan, lock):
    if directory.exists():
        shutil.rmtree(directory)
    directory.mkdir(parents=True)
    command = study.command(build, directory, plan)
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


CLAIMS_HEADING = "## Claims: what the seed report and Morris (2000) concluded, and what we measured"  # the first section

# The sections written by reports/NAME_report.py OUT DIRS (OUT/NAME.md), in the report's order after the claims
# (static_interface comes after them, demoted).
SECTIONS = ("static_interface", "morris", "sphere", "capillary_wave", "density_ratio", "hydrostatic", "three_phase")


def run_sections(commands, jobs):
    """Runs the section scripts [(script, arguments)] of reports/, `jobs` at a time (each writes its own files)."""
    def run(command):
        script, arguments = command
        return subprocess.run([sys.executable, str(REPORTS / script)] + [str(a) for a in arguments]).returncode
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        failed = [c[0] for c, status in zip(commands, pool.map(run, commands)) if status != 0]
    if failed:
        sys.exit(f"make_report: section scripts failed: {', '.join(failed)}")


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


def accuracy_cost_commands(out, section_dirs):
    """The section scripts of the accuracy-cost studies of the plan (accuracy_cost.py --section)."""
    return [("accuracy_cost.py", ["--section", section.removeprefix("accuracy_cost_"), out] + directories)
            for section, directories in section_dirs.items() if section.startswith("accuracy_cost_")]


def accuracy_cost_section(out, section_dirs):
    """The accuracy-cost studies' sections, as accuracy_cost_commands wrote them."""
    studies = [s for s in section_dirs if s.startswith("accuracy_cost_")]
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


def precision_commands(out):
    """The precision study's section script (precision_study.py --section), when its results are stored."""
    precision = MEASUREMENTS / "precision"
    return [("precision_study.py", ["--section", out, precision])] if (precision / "precision.json").exists() else []


def speed_precision_section(out):
    """The stored speed measurements (reports/results/speed: benchmarks/loop_bound.py's tables) and the precision
    study (reports/results/precision, rendered by precision_study.py --section): measurements of one machine on one
    day, shown as stored, never rerun by make_report."""
    speed = MEASUREMENTS / "speed"
    if not (out / "precision.md").exists():
        return []
    lines = ["## Speed and precision (stored measurements)", "",
             "Measured once on the 2-core machine of the suite's CI (`reports/results/speed/README.md` gives the commands; "
             "`make report` does not rerun benchmarks: speed is measured, never asserted, and a shared machine gives "
             "other numbers on another day).", ""]
    for table in sorted(speed.glob("loop_bound_*.md")):  # a title line, then a heading per kernel
        title, *rest = table.read_text().splitlines()
        lines += [f"### {title}", "", demote_to("\n".join(rest), 4), ""]
    return lines + [demote_to((out / "precision.md").read_text(), 3), ""]


def stability_commands(out, directories):
    """The stability map's section script (stability_map.py --section OUT DIR) on its first complete result."""
    complete = [d for d in directories if (read_record(d) or {}).get("status") == "complete"]
    if not complete:
        print("make_report: no stability section (no complete stability result)", flush=True)
        return []
    if len(complete) > 1:
        print(f"make_report: {len(complete)} stability results; the section reads {complete[0]}", flush=True)
    return [("stability_map.py", ["--section", out, complete[0]])]


def stability_section(out):
    """The stability map's section as stability_commands wrote it; [] when it did not run."""
    if not (out / "stability_map.md").exists():
        return []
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


def earlier_seconds(directories):
    """The CPU (else wall) seconds an earlier result of a study took, from the first folder that recorded them."""
    for directory in directories:
        usage = directory / USAGE
        if usage.exists():
            return json.loads(usage.read_text())["cpu_seconds"]
        if (read_record(directory) or {}).get("status") == "complete" and study_wall_seconds(directory):
            return study_wall_seconds(directory)
    return None


def estimates_of(to_run, replaced, out, plan):
    """{study name: expected CPU seconds or None}: from an earlier result in OUT/studies, else (a study of a record
    being regenerated alone) from the stored result it replaces."""
    estimates = {}
    for s in to_run:
        earlier = replaced.get(s.record_name(plan.quick), [])
        alone = len([t for t in STUDIES if t.record_name(plan.quick) == s.record_name(plan.quick)]) == 1
        estimates[s.name] = earlier_seconds([out / "studies" / s.name] + (earlier if alone else []))
    return estimates


def over_budget(to_run, replaced, out, plan, minutes, jobs):
    """The records left out of a regeneration so that the estimated wall time of the rest fits in `minutes` (records
    in plan order; the first is always kept; a record with an unknown estimate is kept only as the first)."""
    estimates, used, later = estimates_of(to_run, replaced, out, plan), 0.0, set()
    records = list(dict.fromkeys(s.record_name(plan.quick) for s in to_run))
    for i, record in enumerate(records):
        times = [estimates[s.name] for s in to_run if s.record_name(plan.quick) == record]
        cost = None if None in times else sum(times) / max(1, jobs)
        if i > 0 and (cost is None or used + cost > 60 * minutes):
            later.add(record)
        else:
            used += cost or 0
    return later


def store_results(plan_studies, replaced, out, results, plan, used):
    """Stores the new results of the regenerated records in RESULTS/NAME (each study's name), replacing the stale
    folders of the same record; series tables over 1 MB gzipped (every reader takes both). Refuses a result built
    from an uncommitted tree when RESULTS is the repository's reports/results. Returns the stored results anew."""
    for record, old in replaced.items():
        studies = [s for s in plan_studies if s.record_name(plan.quick) == record]
        new = [out / "studies" / s.name for s in studies]
        if not all((read_record(d) or {}).get("status") == "complete" for d in new):
            continue
        dirty = [d for d in new if read_record(d)["provenance"]["git_commit"].endswith("-dirty")]
        if dirty and results.resolve() == MEASUREMENTS.resolve():
            print(f"make_report: not stored (built from an uncommitted tree: commit, rebuild, rerun): {record}", flush=True)
            continue
        for directory in old:
            shutil.rmtree(directory)
        for study, directory in zip(studies, new):
            target = results / study.name
            if target.exists():
                shutil.rmtree(target)
            shutil.copytree(directory, target)
            for table in target.glob("*.csv"):
                if table.stat().st_size > 1 << 20:
                    with open(table, "rb") as f, gzip.open(table.with_name(table.name + ".gz"), "wb") as g:
                        shutil.copyfileobj(f, g)
                    table.unlink()
            used[study.name] = ("regenerated", target, group(study))
        print(f"make_report: stored {record} in {results} ({len(new)} results, replacing {len(old)} stale)", flush=True)
    return stored_results(results)


def print_plan(plan, to_run, out, jobs, replaced):
    """The studies about to run and the time they are expected to take (from earlier results)."""
    estimates = estimates_of(to_run, replaced, out, plan)
    known = [t for t in estimates.values() if t is not None]
    print(f"make_report: plan '{plan.name}': {len(to_run)} studies to run, {jobs} at a time"
          + (f"; estimated {sum(known):.0f} s of CPU, about {sum(known) / max(1, min(jobs, len(to_run))) / 60:.1f} min"
             f" of wall time" if known else "")
          + (f" ({len(to_run) - len(known)} without an earlier time: not counted)" if len(known) < len(to_run) else ""),
          flush=True)
    for s in to_run:
        estimate = estimates[s.name]
        print(f"  {s.name}: {'%.0f s' % estimate if estimate is not None else 'no earlier time'}", flush=True)


def linked_figures(markdown_text):
    """The image files a report's markdown links."""
    return sorted(set(re.findall(r"!\[[^\]]*\]\(([^)\s]+)\)", markdown_text)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=pathlib.Path, required=True)
    parser.add_argument("--out", type=pathlib.Path, required=True)
    parser.add_argument("--plan", choices=list(PLANS), default="stored")
    parser.add_argument("--results", type=pathlib.Path, help="stored results to use (default with --plan stored: "
                        "reports/results)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--dry-run", action="store_true", help="print the plan and its time estimate, run nothing")
    parser.add_argument("--regenerate", action="store_true",
                        help="rerun the studies whose results in --results are stale or missing and store the new ones there")
    parser.add_argument("--budget-minutes", type=float,
                        help="with --regenerate: only the studies whose estimated time fits (at least one); the next "
                             "invocation goes on with the rest")
    parser.add_argument("--studies", help="comma-separated study names (make_report.STUDIES): only these")
    args = parser.parse_args()
    plan = PLANS[args.plan]
    if args.regenerate and not (plan.runs and args.results):
        parser.error("--regenerate needs a plan that runs (quick, full, pipeline) and --results")
    build, out = args.build.resolve(), args.out.resolve()
    results = args.results or (MEASUREMENTS if plan.name == "stored" else None)
    if results and not results.is_absolute() and not results.exists():
        results = SOURCE / results  # --results reports/results from the build folder
    start = time.time()
    fingerprint = current_fingerprint(build)
    stored = stored_results(results)
    only = set(args.studies.split(",")) if args.studies else None
    plan_studies = [s for s in STUDIES if (not plan.quick or s.quick_args is not None) and (only is None or s.name in only)]
    used, to_run, missing, replaced = {}, [], [], {}
    by_record = {}
    for study in plan_studies:  # in plan order
        by_record.setdefault(study.record_name(plan.quick), []).append(study)
    for record, studies in by_record.items():
        folders = stored.get(record, [])
        if folders and not (args.regenerate and freshness([read_record(d) for d in folders], fingerprint) == "stale"):
            for directory in folders:
                used[f"{record} ({directory.name})"] = ("stored", directory, group(studies[0]))
            continue
        replaced[record] = folders  # --regenerate: the stale results the new ones replace
        for study in studies:
            directory = out / "studies" / study.name
            if not plan.runs:
                missing.append(study.name)
            elif reusable(study, build, directory, plan):
                used[study.name] = ("reused", directory, group(study))
            else:
                to_run.append(study)
                used[study.name] = ("run now", directory, group(study))
    if args.regenerate and args.budget_minutes is not None:
        later = over_budget(to_run, replaced, out, plan, args.budget_minutes, args.jobs)
        to_run = [s for s in to_run if s.record_name(plan.quick) not in later]
        for study in plan_studies:
            record = study.record_name(plan.quick)
            if record in later:
                used.pop(study.name, None)
                for directory in replaced.pop(record):
                    used[f"{record} ({directory.name})"] = ("stored", directory, group(study))
        if later:
            print(f"make_report: left for the next invocation (over the {args.budget_minutes:g}-minute budget): "
                  f"{', '.join(sorted(later))}", flush=True)
    plan_studies = [s for s in plan_studies if s.name not in missing]
    print(f"make_report: {plan.name} report into {out}: {len(used) - len(to_run)} results stored or reused"
          + (f"; no stored result of {len(missing)} studies (left out: {', '.join(missing)})" if missing else ""), flush=True)
    if to_run:
        print_plan(plan, to_run, out, args.jobs, replaced)
    if args.dry_run:
        return
    lock = threading.Lock()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        statuses = dict(zip((s.name for s in to_run),
                            pool.map(lambda s: run_study(s, build, out / "studies" / s.name, plan, lock), to_run)))
    failed = [name for name, status in statuses.items() if status != 0]
    if failed:
        sys.exit(f"make_report: studies failed: {', '.join(failed)} (logs: {out / 'studies'}/NAME.log)")
    if args.regenerate:
        stored = store_results(plan_studies, replaced, out, results, plan, used)
    out.mkdir(parents=True, exist_ok=True)

    section_dirs = {}
    for study in plan_studies:
        record = study.record_name(plan.quick)
        directories = [out / "studies" / study.name] if record in replaced else stored.get(record, [])
        section_dirs.setdefault(study.section, [])
        section_dirs[study.section] += [d for d in directories if d not in section_dirs[study.section]]
    for section in ("geometry", "static_interface", "morris", "sphere", "capillary_wave", "density_ratio", "hydrostatic",
                    "three_phase"):
        section_dirs.setdefault(section, [])
    geometry = section_dirs["geometry"][:1]
    for section in SECTIONS + ("stability_map", "precision", "geometry_table"):  # sections that may not run this time
        (out / f"{section}.md").unlink(missing_ok=True)
    commands = [("plot_geometry_convergence.py", [geometry[0], out, "--shapes", "circle"])] if geometry else []  # the figures shown
    commands += [(f"{section}_report.py", [out] + section_dirs[section]) for section in SECTIONS if section_dirs[section]]
    commands += accuracy_cost_commands(out, section_dirs) + stability_commands(out, section_dirs.get("stability", []))
    commands += precision_commands(out)
    run_sections(commands, args.jobs)
    accuracy_cost = accuracy_cost_section(out, section_dirs)
    stability = stability_section(out)
    speed_precision = speed_precision_section(out)

    elapsed = time.time() - start
    study_hours = sum(study_wall_seconds(directory) for _, directory, _ in used.values()) / 3600
    made = f"made {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M UTC} by `reports/make_report.py` in {elapsed:.0f} s"
    md = ["# sphst verification report", "",
          (f"Report from the stored results, {made}, running nothing" if not plan.runs else
           f"Plan '{plan.name}', {made} ({len(to_run)} studies run, one OpenMP thread each, {args.jobs} at a time; the "
           "others reused or stored)")
          + f"; the studies behind it took {study_hours:.1f} hours of wall time in all (table at the end). "
          + ("Quick plan: coarse resolutions and short times only; its numbers show that the pipeline works, "
             "not the converged answers. " if plan.quick else "")
          + ("The pipeline plan runs one surface-tension model (csf). " if plan.one_model else "")
          + (f"No stored result of: {', '.join(missing)} (their sections are left out or say so)." if missing else ""), "",
          stale_note(used, fingerprint), "",
          CLAIMS_HEADING, ""]
    md += claims.claims_section(section_dirs["static_interface"], section_dirs["morris"])
    md += [""]
    for section in SECTIONS[1:]:
        md += [(out / f"{section}.md").read_text(), ""] if (out / f"{section}.md").exists() else []
    if (out / "static_interface.md").exists():
        md += [demote((out / "static_interface.md").read_text()), "", "![KE](static_interface_ke.png)", "",
               "![energy](static_interface_energy.png)", ""]
    if geometry:
        md += ["## Interface geometry: curvature and normal convergence", "", demote((out / "geometry_table.md").read_text(), 2), ""]
    md += [f"![{p.stem}]({p.name})" for p in sorted(out.glob("geometry_circle_*.png"))] + [""] if geometry else []
    md += accuracy_cost
    md += stability
    md += speed_precision
    lines, _ = move_long_tables("\n".join(md).splitlines(), out)  # the sections' texts in lines; provenance stays whole
    lines += ["## Provenance of the results", ""] + provenance_table(used, fingerprint) + [""]
    text = "\n".join(with_contents(lines, CLAIMS_HEADING)) + "\n"
    unmade = [f for f in linked_figures(text) if not (out / f).exists()]
    if unmade:
        sys.exit(f"make_report: the report links figures that were not made: {', '.join(unmade)}")
    (out / "report.md").write_text(text)
    write_html(text, out / "report.html")
    print(f"make_report: wrote {out / 'report.md'} and {out / 'report.html'} in {elapsed:.0f} s", flush=True)


if __name__ == "__main__":
    main()
