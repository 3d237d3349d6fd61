#!/usr/bin/env python3
"""Which commit made each stored result, and whether the code that computes it has changed since.

Reads every JSON under reports/results/ that names the build's commit (a study's provenance.json,
a run's summary.json, a benchmark's context) and writes one table, reports/results/PROVENANCE.md:
per result folder, the commits that made it, whether the tree was dirty (uncommitted changes,
so no commit reproduces it exactly), and how many files of the solver (solver/) and of the case
code (verification/) differ between that commit and HEAD. A result whose commit is dirty, or
whose solver differs from HEAD's, is not what the current code computes bit for bit; whether it
still holds within its uncertainty is for a rerun to say (`make report` regeneration).

Usage: results_provenance.py [--results reports/results] [--out FILE] [--check]
  --check  print the table and exit 1 when a result folder names no commit at all.
"""
import argparse
import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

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


def table(results):
    commits, unnamed = defaultdict(set), set()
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
             "for the counts against the current tree.", "",
             "| result | commit | dirty | solver/ files changed since | verification/ files changed since |",
             "|---|---|---|---|---|"]
    for folder in sorted(commits):
        for commit in sorted(commits[folder]):
            clean = commit.removesuffix("-dirty")
            counts = [changed_files(clean, code) for code in CODE_FOLDERS]
            shown = ["not in this history" if n is None else str(n) for n in counts]
            lines.append(f"| {folder} | {clean[:10]} | {'yes' if commit.endswith('-dirty') else 'no'} | "
                         f"{shown[0]} | {shown[1]} |")
    for folder in sorted(unnamed):
        lines.append(f"| {folder} | none recorded | | | |")
    return "\n".join(lines) + "\n", sorted(unnamed)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--results", type=Path, default=ROOT / "reports" / "results")
    parser.add_argument("--out", type=Path, help="write the table here (default: print it)")
    parser.add_argument("--check", action="store_true", help="exit 1 when a result folder names no commit")
    args = parser.parse_args()
    text, unnamed = table(args.results)
    if args.out:
        args.out.write_text(text)
    else:
        sys.stdout.write(text)
    if args.check and unnamed:
        print(f"results naming no commit: {', '.join(unnamed)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
