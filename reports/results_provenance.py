#!/usr/bin/env python3
"""Which commit made each stored result, whether the code that computes it has changed since, and
which study results are stale.

Reads every JSON under reports/results/ that names the build's commit (a study's provenance.json,
a run's summary.json, a benchmark's context) and writes one table, reports/results/PROVENANCE.md:
per result folder, the commits that made it, whether the tree was dirty (uncommitted changes,
so no commit reproduces it exactly), and how many files of the solver (solver/) and of the case
code (verification/) differ between that commit and HEAD. A result whose commit is dirty, or
whose solver differs from HEAD's, is not what the current code computes bit for bit; whether it
still holds within its uncertainty is for a rerun to say (`make report` regeneration).

A study result (a provenance.json record, reports/SCHEMA.md) also records the physics fingerprint
of the build that made it (`sphst fingerprint`). With --build or --fingerprint, the table says
for each study result whether it is current (its fingerprint is the build's: that build computes
the same bits on the fingerprint's runs) or stale (another fingerprint, or none recorded: made
before fingerprints). Speed and precision measurements are not study results: "-".

Usage: results_provenance.py [--results reports/results] [--out FILE] [--check]
                             [--build BUILD | --fingerprint HEX] [--stale]
  --check  print the table and exit 1 when a result folder names no commit at all, or when a
           result that records a fingerprint was built from an uncommitted tree (no result is
           stored from one).
  --stale  print only the stale study results, one per line, and how many there are (exit 0).
"""
import argparse
import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

from study_io import current_fingerprint, record_fingerprint
from report_layout import table_head

ROOT = Path(__file__).resolve().parent.parent
COMMIT_KEYS = ("git_commit", "sphst_git_commit", "commit")
CODE_FOLDERS = ("solver", "verification")


def commits_in(value):
    """Every commit string a JSON value names under one of COMMIT_KEYS, at any depth."""
    if isinstance(value, dict):
        for key, item in value.items():
            if key in COMMIT_KEYS and isinstance(item, str) and len(item.removesuffix("-dirty")) == 40:
                yield item
            else:
                yield from commits_in(item)
    elif isinstance(value, list):
        for item in value:
            yield from commits_in(item)


def result_folder(path, results):
    """A result is the folder two levels below results/ (case/run), or one for a flat case."""
    parts = path.relative_to(results).parts[:-1]
    return "/".join(parts[:2]) if parts else "."


def git(*args):
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)


def changed_files(commit, folder):
    """Files of `folder` that differ between commit and HEAD, or None when git does not know it."""
    done = git("diff", r"-I^[[:space:]]*(//|#)", commit, "HEAD", "--", folder)  # whole-line comments ignored
    return None if done.returncode != 0 else done.stdout.count("\ndiff --git ") + done.stdout.startswith("diff --git ")


def study_fingerprints(results):
    """{result folder: set of the fingerprints its study records name (None: a record without one)}."""
    found = defaultdict(set)
    for path in sorted(results.rglob("provenance.json")):
        try:
            record = json.loads(path.read_text())
        except json.JSONDecodeError:
            continue
        if record.get("schema") == "sphst-study/1":
            found[result_folder(path, results)].add(record_fingerprint(record))
    return found


def staleness(fingerprints, current):
    """'current', 'stale' or '-' (not a study result) of a folder's record fingerprints."""
    if not fingerprints:
        return "-"
    return "current" if fingerprints == {current} else "stale"


def stale_results(results, current):
    """[(folder, reason)] of the stale study results."""
    stale = []
    for folder, fingerprints in sorted(study_fingerprints(results).items()):
        if staleness(fingerprints, current) == "stale":
            named = sorted(f for f in fingerprints if f)
            reason = ("made by a build with fingerprint " + ", ".join(named) if named else "") + \
                     (" and " if named and None in fingerprints else "") + \
                     ("no fingerprint recorded (made before fingerprints)" if None in fingerprints else "")
            stale.append((folder, reason))
    return stale


def dirty_fingerprinted(results):
    """Result folders whose study records carry a fingerprint but name an uncommitted tree."""
    dirty = set()
    for path in sorted(results.rglob("provenance.json")):
        try:
            record = json.loads(path.read_text())
        except json.JSONDecodeError:
            continue
        if record_fingerprint(record) and any(c.endswith("-dirty") for c in commits_in(record)):
            dirty.add(result_folder(path, results))
    return sorted(dirty)


def table(results, current=None):
    commits, unnamed = defaultdict(set), set()
    fingerprints = study_fingerprints(results)
    for path in sorted(results.rglob("*.json")):
        folder = result_folder(path, results)
        try:
            found = set(commits_in(json.loads(path.read_text())))
        except json.JSONDecodeError:
            continue
        commits[folder] |= found
        if not found:
            unnamed.add(folder)
    # A folder whose own files name no commit is an aggregate of its runs when those do
    # (precision/precision.json of precision/rod_*/): its rows are theirs.
    named = {folder for folder, found in commits.items() if found}
    unnamed = {folder for folder in unnamed - named
               if not any(other.startswith(("" if folder == "." else folder + "/")) for other in named)}
    for folder in [folder for folder, found in commits.items() if not found]:
        del commits[folder]
    lines = ["# Provenance of the stored results", "",
             "Made by `reports/results_provenance.py` from the commits the result files name. "
             "\"dirty\": built from a tree with uncommitted changes (no commit reproduces it exactly). "
             "The last two columns count the files of solver/ and verification/ whose code (comments "
             "aside) differs between the result's commit and the commit this table was made at (the "
             "commit that adds it): 0 and 0 means that code computes the same bits. Rerun the script "
             "for the counts against the current tree."
             + (f" \"stale\": a study result whose recorded physics fingerprint is not {current}, the one of the "
                "build this table was made with (or that records none: made before fingerprints); \"-\": not a "
                "study result (speed, precision measurements)." if current else ""), "",
             *table_head(["result", "commit", "dirty", "solver/ files changed since", "verification/ files changed since"]
                         + (["physics fingerprint"] if current else []))]
    for folder in sorted(commits):
        for commit in sorted(commits[folder]):
            clean = commit.removesuffix("-dirty")
            counts = [changed_files(clean, code) for code in CODE_FOLDERS]
            shown = ["not in this history" if n is None else str(n) for n in counts]
            lines.append(f"| {folder} | {clean[:10]} | {'yes' if commit.endswith('-dirty') else 'no'} | "
                         f"{shown[0]} | {shown[1]} |" + (f" {staleness(fingerprints.get(folder), current)} |" if current else ""))
    for folder in sorted(unnamed):
        lines.append(f"| {folder} | none recorded | | | |" + (" |" if current else ""))
    return "\n".join(lines) + "\n", sorted(unnamed)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", type=Path, default=ROOT / "reports" / "results")
    parser.add_argument("--out", type=Path, help="write the table here (default: print it)")
    parser.add_argument("--check", action="store_true",
                        help="exit 1 when a result names no commit, or records a fingerprint and a dirty tree")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--build", type=Path, help="the build folder whose sphst fingerprint is current")
    which.add_argument("--fingerprint", help="the current physics fingerprint (16 hex digits)")
    parser.add_argument("--stale", action="store_true", help="list only the stale study results")
    args = parser.parse_args()
    current = args.fingerprint or (current_fingerprint(args.build) if args.build else None)
    if args.stale:
        if not current:
            parser.error("--stale needs --build or --fingerprint")
        stale = stale_results(args.results, current)
        for folder, reason in stale:
            print(f"stale: {folder}: {reason}")
        total = len(study_fingerprints(args.results))
        print(f"{len(stale)} of {total} stored study results are stale against the physics fingerprint {current}")
        return 0
    text, unnamed = table(args.results, current)
    if args.out:
        args.out.write_text(text)
    else:
        sys.stdout.write(text)
    status = 0
    if args.check and unnamed:
        print(f"results naming no commit: {', '.join(unnamed)}", file=sys.stderr)
        status = 1
    if args.check and dirty_fingerprinted(args.results):
        print("results built from an uncommitted tree (commit first, then rerun the study): "
              f"{', '.join(dirty_fingerprinted(args.results))}", file=sys.stderr)
        status = 1
    return status


if __name__ == "__main__":
    sys.exit(main())
