"""The report's claim-by-claim section: what the seed report (and, through it, Morris 2000 and
the papers it cites) concluded, what Brackbill et al. (1992) published, and what our studies
measured, each verdict computed from the study results (no number here is typed in by hand
except the published ones, each with its source).
"""
import math

import cases
from convergence import RESOLVED_SIGMAS
from estimators import Estimate
from morris_numbers import jump_error_estimate, late_speed
from morris_runs import read_runs, runs_of
from report_layout import table_head
from run_flags import resolution_growth

static = cases.load_section("static_interface")  # its table readers

# Brackbill, Kothe & Zemach (1992), J. Comput. Phys. 100:335-354, static cylinder (docs/formulation.md
# §7): mean pressure jump over sigma/R between these bounds for their smoothed methods on grids
# with R/dx = 10 and 20.
BRACKBILL_RATIO = (0.957, 1.034)
BRACKBILL_R_OVER_DX = (10, 20)


def verdict(holds, pairs):
    if pairs == 0:
        return "not measured in this report"
    share = holds / pairs
    return "confirmed" if share >= 0.8 else "partly" if share >= 0.2 else "not confirmed"


MORRIS_SCHEME = {"kernel": "quintic", "hdx": 1.5}  # the scheme of Morris's cases (docs/formulation.md §6.3-6.5)


def rod_series(runs, model):
    """(particles across, relative jump error with its standard error, late speed and capillary number as Estimates,
    R/dx, status, the run) of the equilibrium rod of Morris's scheme, by resolution (one run per resolution: the last read). The
    late speed is the mean of the largest speed over the second half with its standard error (morris_numbers.late_speed;
    without series the summary's largest speed over the second half, no uncertainty), Ca = mu v / sigma."""
    chosen = {r.n: r for r in runs_of(runs, "equilibrium_rod") if r.row["model"] == model
              and r.row["kernel"] == MORRIS_SCHEME["kernel"] and float(r.row["hdx"]) == MORRIS_SCHEME["hdx"]}
    series = []
    for n, r in sorted(chosen.items()):
        speed = late_speed(r) if r.series else Estimate(r.num("max_speed_late"), note="largest over the second half")
        series.append((n, jump_error_estimate(r), speed, speed.scaled(r.mu / r.num("sigma")), r.num("radius") / r.num("dx"),
                       r.row["status"], r))
    return series


def describe_rod(series):
    return "; ".join(f"{n} across: Δp error {e.text('+.1f', 100)} %, late speed {v.text('.3g')} (Ca {ca.text('.2g')})"
                     + (f", {status}" if status != "ok" else "") for n, e, v, ca, _, status, _ in series)


def speed_grows(series):
    """The late speed rises beyond RESOLVED_SIGMAS standard errors from the coarsest to the finest run."""
    (n0, _, v0, *_), (n1, _, v1, *_) = series[0], series[-1]
    return resolution_growth(n0, v0, n1, v1) is not None


def falls(coarse, fine):
    """The magnitude of an error estimate falls from coarse to fine by more than RESOLVED_SIGMAS uncertainties."""
    u = math.hypot(coarse.uncertainty or 0.0, fine.uncertainty or 0.0)
    return abs(coarse.value) - abs(fine.value) > RESOLVED_SIGMAS * u


def folders_of(*series):
    """The study folders the runs of rod_series came from."""
    return sorted({run.folder for rows in series for *_, run in rows})


def resolution_claims(rows):
    """(claim, what we measured, verdict, the folders it was computed from) of the rod's resolution claims."""
    lines = []
    stress = rod_series(rows, "stress")
    if len(stress) >= 2:
        grows = falls(stress[-1][1], stress[0][1]) and speed_grows(stress)  # both rise, resolved
        blown = sum(s[5] == "blown_up" for s in stress)
        verdict = ("not confirmed" if not grows else
                   f"confirmed: error and parasitic speed grow with resolution, {blown} blow-up(s)" if blown else
                   "partly: error and parasitic speed grow with resolution, but no blow-up within the run")
        lines.append(("Seed report, after Morris (2000): the momentum-conserving (stress) form is potentially unstable; "
                      "as the resolution increases the peak of delta_s grows and the method blows up",
                      f"equilibrium rod, stress: {describe_rod(stress)}", verdict, folders_of(stress)))
    free = rod_series(rows, "singularity_free")
    if len(free) >= 2:
        better = falls(free[0][1], free[-1][1]) and free[-1][3].value <= 2 * free[0][3].value and all(s[5] == "ok" for s in free)
        lines.append(("Seed report: the singularity-free form is expected to be more stable as the resolution increases",
                      f"equilibrium rod, singularity-free: {describe_rod(free)}",
                      "confirmed: the error falls (by more than two of its standard errors), no blow-up, the capillary "
                      "number stays within a factor 2"
                      if better else "not confirmed", folders_of(free)))
    csf = rod_series(rows, "csf")
    if csf:
        capillary = sorted((s[3] for s in csf), key=lambda e: e.value)
        lines.append(("Seed report, after Rudman (1998) and Lafaurie et al. (1994): CSF has parasitic currents at the interface",
                      f"equilibrium rod, CSF: {describe_rod(csf)}",
                      f"confirmed: parasitic capillary numbers {capillary[0].text('.2g')} to {capillary[-1].text('.2g')}"
                      + (", rising with resolution beyond 2 standard errors" if speed_grows(csf) else "")
                      + " (see the parasitic-current figure)" if capillary[0].value > 0 else "not confirmed",
                      folders_of(csf)))
        resolved = [(e, rdx) for _, e, _, _, rdx, status, _ in csf if rdx >= BRACKBILL_R_OVER_DX[0] and status == "ok"]
        if resolved:
            ratios = ", ".join(f"{e.scaled(1.0, 1.0).text('.3f')} at R/dx = {rdx:g}" for e, rdx in resolved)
            within = all(BRACKBILL_RATIO[0] <= 1 + e.value <= BRACKBILL_RATIO[1] for e, _ in resolved)
            lines.append((f"Brackbill et al. (1992), static cylinder: Δp / (sigma/R) = {BRACKBILL_RATIO[0]} to "
                          f"{BRACKBILL_RATIO[1]} with R/dx = {BRACKBILL_R_OVER_DX[0]} and {BRACKBILL_R_OVER_DX[1]} (their grid CSF)",
                          f"our SPH CSF rod at every R/dx of at least {BRACKBILL_R_OVER_DX[0]}: {ratios}",
                          "within their range" if within else "outside their range", folders_of(csf)))
    return lines


def claims_section(static_dirs, morris_dirs, made_by):
    """Markdown lines: one table row per claim, with the source, what we measured, the verdict and the code that made it
    (made_by(folders): the commits of the study folders the verdict was computed from)."""
    rows = []
    if static_dirs:
        groups, _, _ = static.read(static_dirs)
        pairs = [
            ("Seed report: the quintic spline is more stable than the cubic", lambda k: k[0] == "quintic",
             lambda k: (("cubic",) + k[1:]) if k[0] == "quintic" else None, "Quintic more stable than cubic"),
            ("Seed report: the larger smoothing length hdx = 1.5 is more stable than 1.0", lambda k: k[1] == "1.5/1.5/1.5",
             lambda k: (k[0], "1.0/1.0/1.0") + k[2:] if k[1] == "1.5/1.5/1.5" else None, "hdx 1.5 over 1.0"),
            ("Seed report: best when the curvature h is larger than the delta-function h (vs all at 1.0)",
             lambda k: k[1] == "1.0/1.0/1.5", lambda k: (k[0], "1.0/1.0/1.0") + k[2:] if k[1] == "1.0/1.0/1.5" else None,
             "curvature stage 1.5 over all 1.0"),
            ("Seed report: best when the curvature h is larger (vs the normal stage at 1.5)",
             lambda k: k[1] == "1.0/1.0/1.5", lambda k: (k[0], "1.0/1.5/1.0") + k[2:] if k[1] == "1.0/1.0/1.5" else None,
             "curvature stage 1.5 over normal stage 1.5"),
        ]
        for claim, better, worse, what in pairs:
            holds, n, _ = static.compare(groups, better, worse, what)
            rows.append((claim, f"static flat interface (§6.1), pairs of configurations differing only so: holds in "
                                f"{holds} of {n}", verdict(holds, n), static_dirs))
        inviscid = [r for key, rs in groups.items() if key[3] == 0 and key[4] == 0 for r in rs]
        if inviscid:
            blown = sum(r["status"] == "blown_up" for r in inviscid)
            grew = sum(r["status"] == "ok" and float(r["log10_ke_growth"]) > 0 for r in inviscid)
            static_runs = len(inviscid) - blown - grew
            rows.append(("Seed report: the scheme keeps a flat interface static (KE at or below its start), inviscid",
                         f"of {len(inviscid)} inviscid runs, {blown} blow up (KE > 1000 x start) before t_end, {grew} "
                         f"end above their start KE, {static_runs} end at or below it",
                         verdict(static_runs, len(inviscid)), static_dirs))
    if morris_dirs:
        rows += resolution_claims(read_runs(morris_dirs)[0])
    lines = ["Each verdict is computed from the results listed under Provenance; its last column names the commits "
             "that made the results it was computed from. No numbers from Morris (2000) "
             "itself are available to this project (docs/formulation.md §7): his conclusions enter only as the seed "
             "report states them.", "", *table_head("| claim (source) | what we measured | verdict | made by |")]
    lines += [f"| {c} | {m} | **{v}** | {made_by(folders)} |" for c, m, v, folders in rows]
    return lines
