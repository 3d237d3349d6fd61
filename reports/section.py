#!/usr/bin/python3
"""One case's report section from its study folders, as make_report writes it into the report.

    section.py CASE OUT STUDY_DIR [STUDY_DIR ...]

CASE: a case of verification/cases/cases.txt that has a section.py. Writes OUT/CASE.md and the section's figures
and tables into OUT.
"""
import argparse
import pathlib

import cases


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", choices=[c.name for c in cases.registered() if c.in_report])
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("results", type=pathlib.Path, nargs="+")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    text = cases.case(args.case).section.section(args.out, args.results)
    (args.out / f"{args.case}.md").write_text(text)
    print(f"section.py: wrote {args.out / (args.case + '.md')} and its figures")


if __name__ == "__main__":
    main()
