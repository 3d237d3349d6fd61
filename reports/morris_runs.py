"""The Morris drop-case runs as read from `morris_study` folders (reports/SCHEMA.md): the
constants of the cases, one Run per configuration (summary row and series), grouped by case and model.
"""
import csv
import io
import math
import pathlib
from collections import defaultdict
from dataclasses import dataclass, field

import numpy as np

from study_io import open_table, table_path


MODELS = ("csf", "stress", "singularity_free", "stress_stabilised", "stress_hu_adams", "variational")
STATUSES = ("ok", "blown_up")
CASES = ("equilibrium_rod", "square_droplet", "oscillating_rod")  # morris_study's cases and table names
SPHERE_CASES = ("static_sphere", "oscillating_sphere")  # its 3D cases (docs/formulation.md §6.8; verification/cases/sphere_3d/section.py)
# its density-ratio cases (docs/formulation.md §6.7; verification/cases/density_ratio/section.py)
DENSITY_RATIO_CASES = ("density_ratio_static_drop", "density_ratio_oscillating_drop")
DIM = {"static_sphere": 3, "oscillating_sphere": 3}   # 2 for the others
MODE = 2                    # the oscillating rod's initial field excites mode 2 (docs/formulation.md §6.5)
RHO = 1.0                   # rho_in = rho_out of a summary written before it held the densities (docs/formulation.md §6.5)
INVISCID_MU_LIMIT = 0.005   # compare periods with the inviscid T0 only up to this mu (docs/formulation.md §6.5)
FIT_FROM = 0.02             # the damped-sinusoid fit skips the start-up before this time
CLOSING_COLUMNS = ("case", "model", "particles_across", "mu", "pressure_jump_error_rel", "capillary_number",
                   "period_error_rel", "period_error_viscous_rel", "period_fit", "damping_fit", "status")
NA_INSIDE = "n/a (no particle inside R - support)"
NOT_AVAILABLE = "viscous reference not available"


@dataclass
class Run:
    row: dict                                    # the summary row, as strings
    series: dict = field(default_factory=dict)   # series column -> np.ndarray ({} when missing)
    folder: pathlib.Path = None                  # the study folder it was read from
    coarser: "Run" = field(default=None, repr=False, compare=False)  # the same configuration's next coarser run

    def num(self, key):
        value = self.row[key]
        return float(value) if value != "" else math.nan

    @property
    def case(self):
        return self.row["case"]

    @property
    def model(self):
        """The model's name, with the kernel and hdx when they are not Morris's quintic 1.5 (so that
        runs of other schemes are grouped, and their orders computed, apart)."""
        scheme = (self.row["kernel"], float(self.row["hdx"]))
        return self.row["model"] + ("" if scheme == ("quintic", 1.5) else f" ({scheme[0]} hdx {scheme[1]:g})") + \
            self.formulation_suffix

    @property
    def rho_in(self):
        return self.num("rho_in") if self.row.get("rho_in") else RHO

    @property
    def rho_out(self):
        return self.num("rho_out") if self.row.get("rho_out") else RHO

    @property
    def mass_formulation(self):
        return self.row.get("particle_volume", "mass_over_density") == "mass_over_density"

    @property
    def formulation_suffix(self):
        """'' for Morris' setting (equal densities, mass formulation), else e.g. ' [1:1000, number density]'
        (the density-ratio cases' three formulations are told apart by it)."""
        if self.rho_in == self.rho_out and self.mass_formulation:
            return ""
        ratio = f"1:{self.rho_in / self.rho_out:g}"
        return f" [{ratio}, {'mass' if self.mass_formulation else 'number density'}]"

    @property
    def key(self):
        """The summary table's key columns (reports/SCHEMA.md): one configuration, whatever its label."""
        return (self.case, self.model, self.n, self.mu)

    @property
    def dim(self):
        return DIM.get(self.case, 2)

    @property
    def n(self):
        return int(self.row["particles_across"])

    @property
    def mu(self):
        return self.num("mu")

    def late_mean(self, column):
        """Time mean of a series column over the second half of the run (as the summary's late values)."""
        if not self.series:
            return math.nan
        t = self.series["t"]
        return float(np.mean(self.series[column][t >= 0.5 * self.num("t_final")]))

    def final_max(self, column):
        """Largest value of a series column over the last 10 % of the run (the parasitic speed at
        the end, where the second half's maximum may be an earlier burst)."""
        if not self.series:
            return math.nan
        t = self.series["t"]
        return float(np.max(self.series[column][t >= 0.9 * self.num("t_final")]))




def complete_rows(path):
    """CSV rows, without a last line that is still being written (no newline yet)."""
    with open_table(path) as f:
        lines = f.read().splitlines(keepends=True)
    if lines and not lines[-1].endswith("\n"):
        lines.pop()
    return list(csv.DictReader(io.StringIO("".join(lines))))


def read_series(path, labels):
    """Series of the given labels: label -> column -> array."""
    columns = defaultdict(lambda: defaultdict(list))
    if table_path(path) is None:
        return {}
    for row in complete_rows(path):
        if row["label"] in labels:
            for key, value in row.items():
                if key != "label":
                    columns[row["label"]][key].append(float(value))
    return {label: {k: np.array(v) for k, v in cols.items()} for label, cols in columns.items()}


def finished_rows(folder, cases=CASES):
    """(summary table path, {label: row}) of each of the cases' summary tables in a folder,
    finished runs only (a folder may hold other studies' tables: the scorecard's)."""
    for case in cases:
        path = folder / f"{case}_summary.csv"
        if table_path(path):
            yield path, {r["label"]: r for r in complete_rows(path) if r.get("status") in STATUSES}


def summary_rows(dirs):
    """The finished runs' summary rows of the folders, one per configuration (Run.key), a later
    folder's row replacing an earlier one's (what claims.py, scorecard.py, the accuracy-cost section read)."""
    rows = {}
    for d in dirs:
        for _, table in finished_rows(pathlib.Path(d)):
            rows.update({Run(row).key: row for row in table.values()})
    return list(rows.values())


def read_folder(folder, notes, cases=CASES):
    """Finished runs of one study folder with their series: Run.key -> Run."""
    runs = {}
    for path, rows in finished_rows(folder, cases):
        series = read_series(path.with_name(path.name.replace("_summary.csv", "_series.csv")), rows)
        for label, row in rows.items():
            run = Run(row, series.get(label, {}), folder)
            if not run.series or run.series["t"][-1] < (1 - 1e-3) * run.num("t_final"):
                notes.append(f"{folder}: series of {label} missing or shorter than its run; its time plots are left out.")
                run.series = {}
            runs[run.key] = run
    return runs


def read_runs(dirs, cases=CASES):
    """({Run.key: Run}, notes) of the folders, a later folder's run of a key replacing an earlier one's; each run
    linked to the next coarser run of its configuration (Run.coarser)."""
    runs, notes = {}, []
    for d in dirs:
        runs.update(read_folder(pathlib.Path(d), notes, cases))
    configurations = defaultdict(list)
    for run in runs.values():
        configurations[(run.case, run.model, run.mu)].append(run)
    for chain in configurations.values():
        chain.sort(key=lambda r: r.n)
        for coarse, fine in zip(chain, chain[1:]):
            fine.coarser = coarse
    return runs, notes


def runs_of(runs, case):
    order = lambda r: (MODELS.index(r.model) if r.model in MODELS else len(MODELS), r.model, r.mu, r.n)
    return sorted((r for r in runs.values() if r.case == case), key=order)


def by_model(runs):
    groups = defaultdict(list)
    for r in runs:
        groups[r.model].append(r)
    return groups


