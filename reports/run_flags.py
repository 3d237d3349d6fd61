"""Flags on a run whose numbers should not be read as they stand, each with its stated threshold, shown beside the
run in every table of the drop cases:

- unstable: the run blew up (the solver's detector stopped it), or its largest particle speed exceeded the capillary
  speed sqrt(sigma / (rho_min dx)) (the speed of a capillary wave of the particle spacing: a surface-tension flow
  resolved by the particles stays well below it);
- late growth: the largest speed over the last 20 % of the run is above LATE_GROWTH_FACTOR times that over the middle
  20 % (40-60 %): the flow is not settling, whatever the time mean says;
- no oscillation (oscillating cases): the damped-sinusoid fit failed, its amplitude is below NO_OSCILLATION_FRACTION
  of the largest deformation |D| of the run, or its mode decays by more than OVERDAMPED_DECAY within one period
  (gamma T > ln 100: damping near or beyond critical, gamma ~ omega, where a mode relaxes instead of oscillating):
  D went somewhere and stayed (locked particles);
- speed grows with resolution (static cases, against the next coarser run of the same configuration): the time mean
  of the largest speed over the second half exceeds the coarser run's by more than RESOLVED_SIGMAS of their combined
  batch-means standard errors: the spurious currents of an equilibrium do not fall as the particles refine, so
  they are not discretisation error on its way out.
"""
import math

import numpy as np

from convergence import RESOLVED_SIGMAS

LATE_GROWTH_FACTOR = 2.0
NO_OSCILLATION_FRACTION = 0.1
OVERDAMPED_DECAY = 100.0
MIDDLE, LATE = (0.4, 0.6), (0.8, 1.0)  # fractions of the run's end time
FLAGS_LEGEND = (f"*unstable*: blown up, or a particle faster than the capillary speed sqrt(σ / (ρ_min dx)); *late "
                f"growth*: the largest speed over the last 20 % of the run above {LATE_GROWTH_FACTOR:g} × that over the "
                f"middle 20 %; *no oscillation* (oscillating cases): no damped-sinusoid fit, its amplitude below "
                f"{NO_OSCILLATION_FRACTION:g} of the largest abs(D), or its mode decaying more than ×{OVERDAMPED_DECAY:g} "
                "in a period (near or beyond critical damping); *speed grows with resolution* (static cases): the mean "
                "largest speed over the second half above the next coarser run's by more than "
                f"{RESOLVED_SIGMAS:g} standard errors (reports/run_flags.py).")


def capillary_speed(sigma, rho_min, dx):
    return math.sqrt(sigma / (rho_min * dx))


def window_max(t, values, t_end, window):
    chosen = values[(t >= window[0] * t_end) & (t <= window[1] * t_end)]
    return float(np.max(chosen)) if len(chosen) else math.nan


def flags(t, max_speed, t_end, status, speed_limit, deformation=None, mode=None):
    """The flags of one run from its series (t, max_speed, and for an oscillating case its deformation and the fitted
    mode (amplitude, damping rate, period), None when the fit failed); [] when none applies."""
    t, max_speed = np.asarray(t, dtype=float), np.asarray(max_speed, dtype=float)
    found = []
    if status != "ok":
        found.append("unstable (blown up)")
    elif len(max_speed) and np.max(max_speed) > speed_limit:
        found.append(f"unstable (max speed {np.max(max_speed):.2g} > capillary speed {speed_limit:.2g})")
    late, middle = window_max(t, max_speed, t_end, LATE), window_max(t, max_speed, t_end, MIDDLE)
    if middle > 0 and late > LATE_GROWTH_FACTOR * middle:
        found.append(f"late growth (max speed ×{late / middle:.2g} from the middle to the last 20 %)")
    if deformation is not None:
        largest = float(np.max(np.abs(deformation))) if len(deformation) else 0.0
        if mode is None:
            found.append("no oscillation (no fit)")
        elif mode[0] < NO_OSCILLATION_FRACTION * largest:
            found.append(f"no oscillation (fitted amplitude {mode[0] / largest:.2g} of the largest abs(D))")
        elif mode[1] * mode[2] > math.log(OVERDAMPED_DECAY):
            found.append(f"no oscillation (the fitted mode decays ×{math.exp(min(mode[1] * mode[2], 700)):.2g} in a period)")
    return found


def series_flags(row, series_rows, speed_limit):
    """The flags (unstable, late growth) of a study's summary row and its series rows (t, max_speed), as text: '–' when
    none applies."""
    t = [float(x["t"]) for x in series_rows]
    speeds = [float(x["max_speed"]) for x in series_rows]
    t_end = float(row.get("t_final") or row["t_end"])
    return "; ".join(flags(t, speeds, t_end, row["status"], speed_limit)) or "–"


def resolution_growth(coarse_n, coarse, fine_n, fine):
    """The flag of a static run whose late speed (an estimators.Estimate: the time mean of the largest speed over the
    second half) exceeds that of the coarser run of its configuration by more than RESOLVED_SIGMAS combined standard
    errors; None when it does not (or an error is unknown)."""
    if coarse.error is None or fine.error is None:
        return None
    if fine.value - coarse.value <= RESOLVED_SIGMAS * math.hypot(coarse.error, fine.error):
        return None
    return (f"speed grows with resolution (late mean max speed {coarse.text('.2g')} at {coarse_n} → {fine.text('.2g')} "
            f"at {fine_n} across)")
