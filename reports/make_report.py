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
import json
import os
import pathlib
import shutil
import subprocess
import sys
import threading
import time

import cases
import claims
import precision_study
from report_layout import demote_to, move_long_tables, table_head, with_contents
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


STUDIES = cases.all_studies()  # every study of the registered cases in the report (verification/cases/cases.txt)


def stored_results(results_dir):
    """{record study name: [folders]} of the complete results below results_dir."""
    found = {}
    if results_dir:
        for path in sorted(pathlib.Path(results_dir).rglob("provenance.json")):
            record = read_record(path.parent)
            if record and record.get("schema") == "sphst-study/1" and record.get("status") == "complete":
                found.setdefault(record["study"], []).append(path.parent)
    return found


def case_folders(stored, record, results, case):
    """The stored results of a record that are its case's: those in the case's stored-results folder (a measurement
    elsewhere, such as a speed session's runs of the same program and record, is neither shown in the case's section
    nor replaced by its regeneration)."""
    if not results:
        return []
    home = (pathlib.Path(results) / cases.case(case).results).resolve()
    return [d for d in stored.get(record, []) if home == d.resolve() or home in d.resolve().parents]


def reusable(study, build, directory, plan):
    """A complete result of the same command, newer than the program and the study's inputs."""
    record = read_record(directory)
    if not record or record.get("status") != "complete":
        return False
    if record["command"].split() != study.command(build, directory, plan):  # the same program (build) and arguments
        return False
    made = (directory / "provenance.json").stat().st_mtime
    sources = [pathlib.Path(study.command(build, directory, plan)[0])] + [pathlib.Path(i) for i in study.inputs]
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


CLAIMS_HEADING = "## Claims: what the seed report and Morris (2000) concluded, and what we measured"  # the first section

def case_section(case_name, out, directories):
    """One case's section (its module's section(out, folders)), its headings from level 2."""
    return demote_to(cases.case(case_name).section.section(out, directories), 2)


def run_sections(section_dirs, out, jobs):
    """{case: markdown} of the cases in the report with results, each section in its own process, `jobs` at a time
    (each writes its own figures into OUT)."""
    names = [c.name for c in cases.registered() if c.in_report and section_dirs.get(c.name)]
    with concurrent.futures.ProcessPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {n: pool.submit(case_section, n, out, section_dirs[n]) for n in names}
        failed, texts = [], {}
        for name, future in futures.items():
            try:
                texts[name] = future.result()
            except Exception as error:  # a section's failure names the section, then stops the report
                print(f"make_report: the {name} section failed: {error!r}", flush=True)
                failed.append(name)
    if failed:
        sys.exit(f"make_report: sections failed: {', '.join(failed)}")
    return texts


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
    lines = table_head("| study | results | status | physics fingerprint | commit | wall s | command |")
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


MEASUREMENTS = REPORTS / "results"  # the stored results, and the speed and precision measurements (not studies make_report runs)


def speed_precision_section():
    """The stored speed measurements (reports/results/speed: benchmarks/loop_bound.py's tables) and the precision
    study (reports/results/precision, precision_study.py): measurements of one machine on one day, shown as stored,
    never rerun by make_report."""
    speed, precision = MEASUREMENTS / "speed", MEASUREMENTS / "precision"
    if not (precision / "precision.json").exists():
        return []
    lines = ["## Speed and precision (stored measurements)", "",
             "Measured once on the 2-core machine of the suite's CI (`reports/results/speed/README.md` gives the commands; "
             "`make report` does not rerun benchmarks: speed is measured, never asserted, and a shared machine gives "
             "other numbers on another day).", ""]
    for table in sorted(speed.glob("loop_bound_*.md")):  # a title line, then a heading per kernel
        title, *rest = table.read_text().splitlines()
        lines += [f"### {title}", "", demote_to("\n".join(rest), 4), ""]
    return lines + [demote_to("\n".join(precision_study.stored_section(precision)), 3), ""]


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


def commit_parts(directories, fingerprint):
    """Each commit that made the results in the folders, with its result count and whether they are current or
    stale ("-dirty" marking a result built from an uncommitted tree): ["`1234567890` (2 results, current)", ...]."""
    commits = {}
    for directory in directories:
        record = read_record(directory) or {}
        commit = record.get("provenance", {}).get("git_commit", "?")
        entry = commits.setdefault(commit, [0, 0])
        entry[0] += 1
        entry[1] += freshness([record], fingerprint) == "current"
    parts = []
    for commit, (count, current) in sorted(commits.items()):
        what = "current" if current == count else "stale" if current == 0 else f"{current} current, {count - current} stale"
        parts.append(f"`{commit.removesuffix('-dirty')[:10]}`{'-dirty' if commit.endswith('-dirty') else ''} "
                     f"({count} result{'s' * (count > 1)}, {what})")
    return parts


def made_by(directories, fingerprint):
    """Which code made a section's results: one line naming each commit with its result count, marking a result built
    from an uncommitted tree ("-dirty": no commit reproduces it) and one whose physics fingerprint is not the
    build's (stale), so a reader can tell which code made which verdict."""
    parts = commit_parts(directories, fingerprint)
    dirty = any("`-dirty" in part for part in parts)
    return (f"*Made by: {'; '.join(parts)}" + ("; -dirty: built from an uncommitted tree, which no commit reproduces" if dirty else "")
            + ". Folders and commands: the provenance table at the end.*") if parts else ""


def with_made_by(text, line):
    """The section's text with the made-by line under its first heading."""
    lines = text.splitlines()
    first = next((i for i, l in enumerate(lines) if l.startswith("#")), -1)
    return "\n".join(lines[:first + 1] + ["", line] + lines[first + 1:]) if line else text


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
    being regenerated alone) from the stored result it replaces, else the cost its case.json states."""
    estimates = {}
    for s in to_run:
        earlier = replaced.get(s.record_name(plan.quick), [])
        alone = len([t for t in STUDIES if t.record_name(plan.quick) == s.record_name(plan.quick)]) == 1
        earlier = earlier_seconds([out / "studies" / s.name] + (earlier if alone else []))
        estimates[s.name] = earlier if earlier is not None else s.expected_seconds(plan.quick)  # else the case.json's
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
            target = results / cases.case(study.case).results / study.name  # the case's stored-results folder
            if target.exists():
                shutil.rmtree(target)
            shutil.copytree(directory, target)
            for table in target.glob("*.csv"):
                if table.stat().st_size > 1 << 20:
                    with open(table, "rb") as f, gzip.open(table.with_name(table.name + ".gz"), "wb") as g:
                        shutil.copyfileobj(f, g)
                    table.unlink()
            used[study.name] = ("regenerated", target, study.group)
        print(f"make_report: stored {record} in {results} ({len(new)} results, replacing {len(old)} stale)", flush=True)
    return stored_results(results)


def print_plan(plan, to_run, out, jobs, replaced):
    """The studies about to run and the time they are expected to take (from earlier results)."""
    estimates = estimates_of(to_run, replaced, out, plan)
    known = [t for t in estimates.values() if t is not None]
    print(f"make_report: plan '{plan.name}': {len(to_run)} studies to run, {jobs} at a time"
          + (f"; estimated {sum(known):.0f} s of CPU, about {sum(known) / max(1, min(jobs, len(to_run))) / 60:.1f} min"
             f" of wall time" if known else "")
          + (f" ({len(to_run) - len(known)} without an estimate: not counted)" if len(known) < len(to_run) else ""),
          flush=True)
    for s in to_run:
        estimate = estimates[s.name]
        print(f"  {s.name}: {'%.0f s' % estimate if estimate is not None else 'no estimate'}", flush=True)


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
        folders = case_folders(stored, record, results, studies[0].case)
        if folders and not (args.regenerate and freshness([read_record(d) for d in folders], fingerprint) == "stale"):
            for directory in folders:
                used[f"{record} ({directory.name})"] = ("stored", directory, studies[0].group)
            continue
        replaced[record] = folders  # --regenerate: the stale results the new ones replace
        for study in studies:
            directory = out / "studies" / study.name
            if not plan.runs:
                missing.append(study.name)
            elif reusable(study, build, directory, plan):
                used[study.name] = ("reused", directory, study.group)
            else:
                to_run.append(study)
                used[study.name] = ("run now", directory, study.group)
    if args.regenerate and args.budget_minutes is not None:
        later = over_budget(to_run, replaced, out, plan, args.budget_minutes, args.jobs)
        to_run = [s for s in to_run if s.record_name(plan.quick) not in later]
        for study in plan_studies:
            record = study.record_name(plan.quick)
            if record in later:
                used.pop(study.name, None)
                for directory in replaced.pop(record):
                    used[f"{record} ({directory.name})"] = ("stored", directory, study.group)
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

    section_dirs = {}  # {case: its result folders}
    for study in plan_studies:
        record = study.record_name(plan.quick)
        directories = [out / "studies" / study.name] if record in replaced else case_folders(stored, record, results, study.case)
        section_dirs.setdefault(study.case, [])
        section_dirs[study.case] += [d for d in directories if d not in section_dirs[study.case]]
    for old in [p for pattern in ("*.md", "*.png", "*.csv", "*.html") for p in out.glob(pattern)]:
        old.unlink()  # the previous report's files: a figure this one does not make must not be linked
    texts = run_sections(section_dirs, out, args.jobs)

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
    claim_dirs = section_dirs.get("static_interface", []) + section_dirs.get("morris", [])
    md += ([made_by(claim_dirs, fingerprint), ""] if claim_dirs else [])
    md += claims.claims_section(section_dirs.get("static_interface", []), section_dirs.get("morris", []),
                                lambda folders: "; ".join(commit_parts(folders, fingerprint)))
    md += [""]
    for name, text in texts.items():  # in the order of verification/cases/cases.txt
        md += [with_made_by(text, made_by(section_dirs[name], fingerprint)), ""]
    md += speed_precision_section()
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
