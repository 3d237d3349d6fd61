"""Reading study results of the sphst-study/1 schema (reports/SCHEMA.md): the record
provenance.json of a study folder and its CSV tables, each either NAME.csv or a gzipped copy
NAME.csv.gz (as kept in reports/results/).
"""
import csv
import gzip
import json
import pathlib
import sys


def table_path(path):
    """NAME.csv if it exists, else NAME.csv.gz if that does, else None."""
    path = pathlib.Path(path)
    if path.suffix == ".gz":
        return path if path.exists() else None
    for candidate in (path, path.with_name(path.name + ".gz")):
        if candidate.exists():
            return candidate
    return None


def open_table(path):
    """A text stream of the table NAME.csv or its gzipped copy (FileNotFoundError naming NAME.csv)."""
    found = table_path(path)
    if found is None:
        raise FileNotFoundError(f"{path} (nor {path}.gz) not found")
    return gzip.open(found, "rt", newline="") if found.suffix == ".gz" else open(found, newline="")


def read_rows(path):
    """The rows of a table as dicts."""
    with open_table(path) as f:
        return list(csv.DictReader(f))


def section_arguments(usage):
    """A section script's command line `OUT_DIR STUDY_DIR [STUDY_DIR ...]`: (OUT_DIR, created if
    missing, [STUDY_DIR, ...]); exits with `usage` (the script's docstring) when it is short."""
    if len(sys.argv) < 3:
        sys.exit(usage)
    out = pathlib.Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    return out, sys.argv[2:]


def read_runs_of(folders, summary, side_tables=(), key=lambda row: row["label"]):
    """{key(row): (summary row, rows of the first side table with its label, ...)} over the folders'
    `summary` tables (folders without one are skipped; a missing side table gives no rows), a later
    folder's run replacing an earlier one's under the same key."""
    runs = {}
    for folder in map(pathlib.Path, folders):
        if not table_path(folder / summary):
            continue
        sides = []
        for name in side_tables:
            by_label = {}
            if table_path(folder / name):
                for row in read_rows(folder / name):
                    by_label.setdefault(row["label"], []).append(row)
            sides.append(by_label)
        for row in read_rows(folder / summary):
            runs[key(row)] = (row, *(side.get(row["label"], []) for side in sides))
    return runs


def read_record(directory):
    """The study record provenance.json of a folder, or None when there is none or it is unreadable."""
    try:
        return json.loads((pathlib.Path(directory) / "provenance.json").read_text())
    except (OSError, ValueError):
        return None


def record_fingerprint(record):
    """The physics fingerprint (`sphst fingerprint`) of the build that made a study record, or None
    (records made before the fingerprint existed)."""
    return ((record or {}).get("provenance") or {}).get("physics_fingerprint")


def current_fingerprint(build):
    """The physics fingerprint of the build folder's sphst program: the last line of `sphst
    fingerprint` (about a second). SystemExit naming the program when it cannot be run."""
    import subprocess
    program = pathlib.Path(build) / "solver" / "sphst"
    try:
        done = subprocess.run([str(program), "fingerprint"], capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError) as error:
        sys.exit(f"cannot run {program} fingerprint: {error}")
    return done.stdout.strip().splitlines()[-1]
