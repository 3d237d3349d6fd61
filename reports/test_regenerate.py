#!/usr/bin/python3
"""The regeneration of stale stored results (make_report.py --regenerate), end to end on two studies of the
pipeline plan (ctest report.regenerate; about 20 s): spread over invocations by a time budget, resumed where it
stopped, a planted stale result rerun and replaced, and nothing rerun once every result is current.

    test_regenerate.py BUILD
"""
import json
import pathlib
import subprocess
import sys
import tempfile
import unittest

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from study_io import current_fingerprint, read_record, record_fingerprint  # noqa: E402

BUILD = pathlib.Path(sys.argv.pop(1)).resolve() if len(sys.argv) > 1 else HERE.parent / "build"
STUDIES = "morris_equilibrium_rod,hydrostatic_column"


class Regenerate(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp())
        self.results = self.tmp / "results"
        self.results.mkdir()

    def regenerate(self, *extra):
        done = subprocess.run([sys.executable, str(HERE / "make_report.py"), "--build", str(BUILD), "--plan", "pipeline",
                               "--regenerate", "--results", str(self.results), "--out", str(self.tmp / "out"),
                               "--jobs", "2", "--studies", STUDIES, *extra], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        return done.stdout

    def stored(self):
        """The stored results, as CASE_RESULTS/STUDY (each case's stored-results folder of its case.json)."""
        return sorted(str(p.parent.relative_to(self.results)) for p in self.results.rglob("provenance.json"))

    def test_spread_resumed_replaced_and_then_idle(self):
        fingerprint = current_fingerprint(BUILD)
        first = self.regenerate("--budget-minutes", "0")  # the first study only
        self.assertIn("left for the next invocation", first)
        self.assertEqual(self.stored(), ["morris/morris_equilibrium_rod"])
        second = self.regenerate()
        self.assertIn("1 studies to run", second)  # the other one: the stored one is current
        self.assertEqual(self.stored(), ["hydrostatic_column/hydrostatic_column", "morris/morris_equilibrium_rod"])
        for folder in self.results.glob("*/*"):
            self.assertEqual(record_fingerprint(read_record(folder)), fingerprint)
        self.assertNotIn("studies to run", self.regenerate())  # all current: nothing runs

        planted = self.results / "hydrostatic_column" / "hydrostatic_column" / "provenance.json"  # a result made by other code
        record = json.loads(planted.read_text())
        record["provenance"]["physics_fingerprint"] = "0" * 16
        planted.write_text(json.dumps(record))
        (self.tmp / "out" / "studies" / "hydrostatic_column" / "provenance.json").unlink()  # no staged copy to reuse
        plan = self.regenerate("--dry-run")
        self.assertIn("1 studies to run", plan)
        self.assertRegex(plan, r"hydrostatic_column: \d+ s")  # estimated from the stale result it replaces
        self.assertIn("replacing 1 stale", self.regenerate())
        self.assertEqual(record_fingerprint(read_record(self.results / "hydrostatic_column" / "hydrostatic_column")), fingerprint)


if __name__ == "__main__":
    unittest.main()
