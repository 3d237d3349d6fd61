"""The Morris cases' numbers: errors against the analytic values, observed orders, the damped-
sinusoid fit of the oscillating rod and the viscous reference (reference/viscous_rod.py).
"""
import math
import pathlib
import sys
from dataclasses import dataclass

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "reference"))
import analytic  # noqa: E402
from convergence import order_text  # noqa: E402
from estimators import Estimate, period_estimate, period_from_crossings, time_mean  # noqa: E402
from run_flags import capillary_speed, flags, resolution_growth  # noqa: E402

try:
    from viscous_rod import viscous_rod_mode  # noqa: E402
except ImportError:
    viscous_rod_mode = None
from morris_runs import FIT_FROM, INVISCID_MU_LIMIT, MODE, NA_INSIDE, RHO  # noqa: E402


def fmt(value, spec=".4g"):
    return "–" if value is None or not math.isfinite(value) else f"{value:{spec}}"


def percent(fraction):
    return fmt(100 * fraction, "+.3g")


def expected_jump(run):
    """Young-Laplace: sigma/R (2D), 2 sigma/R (3D)."""
    return analytic.laplace_pressure_jump(run.num("sigma"), run.num("radius"), run.dim)


def laplace_label(run):
    """How the Young-Laplace value is written: σ/R for a rod, 2σ/R for a sphere."""
    return "σ/R" if run.dim == 2 else "2σ/R"


def jump_error(run):
    """(Delta p - Laplace) / Laplace; NaN when no particle lay inside R - support."""
    return (run.num("pressure_jump") - expected_jump(run)) / expected_jump(run)


def jump_estimate(run):
    """Delta p with the standard error of its time mean: the batch mean (estimators.time_mean) of the series over the
    second half of the run, the samples the summary's mean is taken over; the summary's value alone without series."""
    if not run.series or "pressure_jump" not in run.series:
        return Estimate(run.num("pressure_jump"))
    return time_mean(run.series["t"], run.series["pressure_jump"], 0.5 * run.num("t_final"))


def jump_error_estimate(run):
    """The relative Delta p error against Young-Laplace, with its standard error."""
    return jump_estimate(run).scaled(1 / expected_jump(run), -1.0)


def percent_estimate(estimate):
    """A relative error in percent with its uncertainty ('+13.3 ± 0.53')."""
    return estimate.text("+.3g", 100)


def jump_text(run):
    return fmt(run.num("pressure_jump")) if math.isfinite(run.num("pressure_jump")) else NA_INSIDE


def inviscid_period(run):
    if run.dim == 3:
        return 2 * math.pi / analytic.drop_oscillation_omega_3d(MODE, run.num("sigma"), run.rho_in, run.rho_out,
                                                                 run.num("radius"))
    return analytic.drop_oscillation_period_2d(MODE, run.num("sigma"), run.rho_in, run.rho_out, run.num("radius"))


def period_error(run, period):
    """(T - T0) / T0 against the inviscid mode-2 period, only where viscosity is small enough."""
    return (period - inviscid_period(run)) / inviscid_period(run) if run.mu <= INVISCID_MU_LIMIT else math.nan


def crossing_period_error_estimate(run):
    """period_error of the period from crossings of D's mean (the summary's, as the C++ computes it), with the
    standard error of the crossings' period from its whole periods (estimators.period_from_crossings on the series;
    none without series)."""
    value = period_error(run, run.num("period_deformation"))
    if not run.series or not math.isfinite(value):
        return Estimate(value)
    crossing = period_from_crossings(run.series["t"], run.series["deformation"])
    return Estimate(value, None if crossing.error is None else crossing.error / inviscid_period(run))


def observed_order(coarse, fine):
    """The observed order of the pressure-jump error between two runs, with its uncertainty from the errors' standard
    errors, or "not resolved" (reports/convergence.py)."""
    c, f = jump_error_estimate(coarse), jump_error_estimate(fine)
    return order_text(c.value, f.value, coarse.n, fine.n, u_coarse=c.uncertainty, u_fine=f.uncertainty)


def difference_order(three):
    """(order, limit) from |dp_2n - dp_n| / |dp_4n - dp_2n| of three runs at a constant resolution
    ratio, and the geometric (Richardson) limit of the sequence; no analytic value needed.
    A string saying why when there is none."""
    a, b, c = (r.num("pressure_jump") for r in three)
    ratio = three[1].n / three[0].n
    if not all(map(math.isfinite, (a, b, c))) or not math.isclose(three[2].n / three[1].n, ratio):
        return "n/a"
    first, second = b - a, c - b
    if first * second <= 0:
        return "n/a (differences change sign)"
    if abs(second) >= abs(first):
        return "not convergent (differences grow)"
    q = second / first
    return math.log(1 / q) / math.log(ratio), c + second * q / (1 - q)


def difference_text(three):
    result = difference_order(three)
    return result if isinstance(result, str) else f"{result[0]:.3g} (limit {result[1]:.4g})"


@dataclass
class Fit:
    period: float         # the damped-sinusoid fit's period
    damping: float
    rms_relative: float   # RMS residual / max |D| over the fitted samples
    amplitude: float      # |A| of the fitted mode
    estimate: Estimate    # the period with the fit's standard error and, as systematic, its difference from the
                          # period of the crossings of the mean over the same samples


def damped_fit(run):
    """The damped-sinusoid fit A exp(-g t) cos(w t + phi) + c to D(t) for t > FIT_FROM (estimators.period_estimate;
    initial guess w from T0, g = 10, phi = -pi/2: D rises from 0); None when it fails."""
    if "_fit" in run.__dict__:  # fitted once per run (the tables and the flags ask for it)
        return run.__dict__["_fit"]
    result = None
    if run.series:
        t, d = run.series["t"], run.series["deformation"]
        estimate, fit, _ = period_estimate(t[t > FIT_FROM], d[t > FIT_FROM], inviscid_period(run))
        if fit is not None:
            result = Fit(fit.period.value, fit.damping, fit.rms_relative, fit.amplitude, estimate)
    run.__dict__["_fit"] = result
    return result


def fit_period_error(run):
    """(T - T0) / T0 of the damped fit's period, with its uncertainty (the fit's standard error and its difference from
    the crossings' period); NaN without a fit."""
    fit = damped_fit(run)
    return fit.estimate.scaled(1 / inviscid_period(run), -1.0) if fit else Estimate(math.nan)


OSCILLATING_CASES = ("oscillating_rod", "oscillating_sphere", "density_ratio_oscillating_drop")


STATIC_CASES = ("equilibrium_rod", "static_sphere", "density_ratio_static_drop")  # an equilibrium from the start


def late_speed(run):
    """The time mean of the largest speed over the second half of the run, with its batch-means standard error."""
    return time_mean(run.series["t"], run.series["max_speed"], 0.5 * run.num("t_final"))


def run_flags(run):
    """The run's flags (reports/run_flags.py: unstable, late growth, no oscillation, and for a static case speed
    growing with resolution against its coarser run); None without series."""
    if not run.series:
        return None
    oscillating = run.case in OSCILLATING_CASES
    fit = damped_fit(run) if oscillating else None
    found = flags(run.series["t"], run.series["max_speed"], run.num("t_final"), run.row["status"],
                  capillary_speed(run.num("sigma"), min(run.rho_in, run.rho_out), run.num("dx")),
                  run.series["deformation"] if oscillating else None, (fit.amplitude, fit.damping, fit.period) if fit else None)
    coarse = run.coarser
    if run.case in STATIC_CASES and coarse is not None and coarse.series and "ok" == run.row["status"] == coarse.row["status"]:
        growth = resolution_growth(coarse.n, late_speed(coarse), run.n, late_speed(run))
        found += [growth] if growth else []
    return found


def flags_text(run):
    """The run's flags as a table cell: '–' when none applies."""
    found = run_flags(run)
    return "no series" if found is None else "; ".join(found) or "–"


def viscous_reference(run):
    """(period, damping) of mode 2 from reference/viscous_rod.py (a 2D rod), or None when it is
    missing or the run is 3D."""
    if viscous_rod_mode is None or run.dim != 2:
        return None
    omega, gamma = viscous_rod_mode(MODE, run.num("sigma"), RHO, run.mu / RHO, run.num("radius"))
    return 2 * math.pi / omega, gamma


def irrotational_damping(run):
    """The 2D estimate 2 n^2 nu / R^2 (docs/formulation.md §6.5); NaN in 3D, where none is implemented for two fluids."""
    if run.dim != 2:
        return math.nan
    return analytic.drop_damping_rate_2d_irrotational(MODE, run.mu / RHO, run.num("radius"))


