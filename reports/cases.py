"""The verification cases as the report sees them: the folders registered in verification/cases/cases.txt, each with
its manifest case.json (verification/cases/README.md) and, when it is in the report, its section module section.py.

    Case.studies      the studies make_report runs for the case (quick and full arguments, record names, costs)
    Case.section      the section module, imported: section(out, folders) -> markdown, the one signature of every
                      section (it may write figures and CSV tables into `out`; `folders` are the case's study folders)
"""
import dataclasses
import functools
import importlib.util
import itertools
import json
import pathlib
import sys

SOURCE = pathlib.Path(__file__).resolve().parents[1]
CASES_DIR = SOURCE / "verification" / "cases"
REGISTRY = CASES_DIR / "cases.txt"


@dataclasses.dataclass(frozen=True)
class Study:
    name: str                 # its folder under OUT/studies (and under the case's stored results)
    record: str               # the "study" its provenance.json names (full plan)
    program: str              # the executable in BUILD/verification
    args: tuple               # full plan; "{dir}" stands for the output folder
    quick_args: tuple = None  # None: not part of the quick plan
    quick_record: str = None  # the record's name in the quick plan, when not record + "_quick"
    inputs: tuple = ()        # source files (absolute) whose change makes an earlier result not reusable
    case: str = ""            # the case whose section reads it
    takes_model: bool = False  # the program takes --model (the pipeline plan runs csf only)
    group: str = None         # the provenance table's row when several studies share one (a grid's runs)
    cost: dict = dataclasses.field(default_factory=dict, compare=False)  # expected CPU s: quick_s, full_s

    def command(self, build, directory, plan):
        args = list(self.quick_args if plan.quick else self.args) + (["--model", "csf"] if plan.one_model and self.takes_model else [])
        return [str(build / "verification" / self.program)] + [a.replace("{dir}", str(directory)) for a in args]

    def record_name(self, quick):
        """The study its provenance.json names: a quick run's carries "_quick" (or quick_record)."""
        return (self.quick_record or self.record + "_quick") if quick else self.record

    def expected_seconds(self, quick):
        """The manifest's expected CPU seconds of this study in the quick or the full plan (None: not stated)."""
        return self.cost.get("quick_s" if quick else "full_s")


@dataclasses.dataclass(frozen=True)
class Case:
    name: str
    folder: pathlib.Path
    title: str
    results: str          # its stored results: reports/results/RESULTS
    studies: tuple
    grids: tuple = ()     # the manifest's grids (configurations run under one record each), as read

    @property
    def in_report(self):
        return (self.folder / "section.py").exists()

    @property
    def section(self):
        """The case's section module (section.py), imported once."""
        return load_section(self.name)


def manifest_study(case, folder, entry):
    inputs = tuple(str((folder / i).resolve()) for i in entry.get("inputs", []))
    return Study(entry["name"], entry.get("record", entry["name"]), entry["program"], tuple(entry["full"]),
                 tuple(entry["quick"]) if "quick" in entry else None, entry.get("quick_record"), inputs, case,
                 entry.get("takes_model", False), cost=entry.get("cost", {}))


def grid_configurations(products):
    """The configurations of a grid: the union of its products, in order, each (model, kernel, hdx, n)."""
    keys = ("model", "kernel", "hdx", "n")
    return list(dict.fromkeys(itertools.chain.from_iterable(itertools.product(*(p[k] for k in keys)) for p in products)))


def grid_run(case, folder, grid, model, kernel, hdx, n, prefix=None):
    """One configuration of a grid (a case's runs over model x kernel x hdx x resolution, under the record
    accuracy_cost_CASE), as a study named PREFIX/CONFIGURATION (PREFIX: the record)."""
    record = f"accuracy_cost_{grid['case']}"
    args = [grid["case"], "{dir}", "--model", model, "--kernel", kernel, "--hdx", hdx, "--resolution", str(n)] + grid["args"]
    quick = [model, kernel, hdx, n] in grid["quick"]
    inputs = tuple(str((folder / i).resolve()) for i in grid.get("inputs", []))
    return Study(f"{record if prefix is None else prefix}/{model}_{kernel}_hdx{hdx}_n{n}", record, grid["program"],
                 tuple(args + ["--study", record]), tuple(args + ["--quick", "--study", record + "_quick"]) if quick else None,
                 None, inputs, case, group=record, cost=grid.get("cost", {}))


def read_case(name):
    folder = CASES_DIR / name
    path = folder / "case.json"
    if not path.exists():
        sys.exit(f"{REGISTRY}: the case '{name}' has no {path}")
    manifest = json.loads(path.read_text())
    studies = [manifest_study(name, folder, s) for s in manifest["studies"]]
    studies += [grid_run(name, folder, g, *c) for g in manifest.get("grids", []) for c in grid_configurations(g["products"])]
    return Case(name, folder, manifest["title"], manifest["results"], tuple(studies), tuple(manifest.get("grids", [])))


@functools.lru_cache(maxsize=None)
def registered():
    """The registered cases, in the report's order."""
    names = [line.strip() for line in REGISTRY.read_text().splitlines()]
    return tuple(read_case(n) for n in names if n and not n.startswith("#"))


def case(name):
    found = [c for c in registered() if c.name == name]
    if not found:
        sys.exit(f"no case '{name}' in {REGISTRY}")
    return found[0]


def all_studies():
    """Every study of the cases in the report, in the report's order."""
    return [s for c in registered() if c.in_report for s in c.studies]


@functools.lru_cache(maxsize=None)
def load_section(name):
    """The section module of a case: verification/cases/NAME/section.py, imported as NAME_section."""
    path = CASES_DIR / name / "section.py"
    spec = importlib.util.spec_from_file_location(f"{name}_section", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module
