"""Estimates from the sampled series of a run, each with its uncertainty, for every report section, the README and the
gates that read series: the time mean with its standard error by batch means, the period of an oscillation from a
damped-sinusoid fit and from crossings of the mean (their difference reported as a systematic uncertainty), the rms
of a residual with its sampling uncertainty, and the
same rules as solver/analysis/series_estimates.hpp (`sphst analyse`; test_reports checks both on the numbers
verification/test_analysis.cpp checks the C++ on).

The samples of a run are correlated: the spread of the means of contiguous batches, not of the samples, measures the
uncertainty of their mean.
"""
import dataclasses
import math
from typing import Optional

import numpy as np
from scipy.optimize import curve_fit

CROSSING_BAND = 0.25  # a crossing of the mean goes from beyond -band to beyond +band, band this fraction of the half range


@dataclasses.dataclass(frozen=True)
class Estimate:
    value: float
    error: Optional[float] = None  # statistical standard error (None: not estimable from the samples)
    systematic: float = 0.0        # the spread between estimators of the same quantity
    note: str = ""                 # what the uncertainty leaves out (shown after it)

    @property
    def uncertainty(self):
        """The standard error and the systematic spread together (None when neither is known)."""
        if self.error is None and not self.systematic:
            return None
        return math.hypot(self.error or 0.0, self.systematic)

    def scaled(self, factor, offset=0.0):
        """factor * value + offset, its uncertainties scaled alike (e.g. a relative error from a mean)."""
        return Estimate(factor * self.value + offset, None if self.error is None else abs(factor) * self.error,
                        abs(factor) * self.systematic, self.note)

    def text(self, spec=".4g", scale=1.0, unit=""):
        """'value ± uncertainty' (value alone when the uncertainty is unknown), both times `scale`."""
        if not math.isfinite(self.value):
            return "–"
        u = self.uncertainty
        return (f"{scale * self.value:{spec}}" + (f" ± {scale * u:.2g}" if u is not None else "") + unit
                + (f" ({self.note})" if self.note else ""))


def batch_mean(samples, batches=5):
    """(mean, standard error or None): the samples cut into `batches` contiguous batches of equal size (the first
    samples left out when they do not divide), the error the standard deviation of the batch means over
    sqrt(batches); None below two samples per batch."""
    samples = list(samples)
    if not samples:
        return math.nan, None
    mean = sum(samples) / len(samples)
    size = len(samples) // batches
    if batches < 2 or size < 2:
        return mean, None
    first = len(samples) - size * batches
    means = [sum(samples[first + b * size:first + (b + 1) * size]) / size for b in range(batches)]
    centre = sum(means) / batches
    return mean, math.sqrt(sum((m - centre) ** 2 for m in means) / (batches - 1) / batches)


def time_mean(t, y, start):
    """The batch mean of y over the samples at t >= start, as an Estimate."""
    return Estimate(*batch_mean(float(v) for s, v in zip(t, y) if s >= start))


def rms_estimate(residual, systematic=0.0):
    """The rms of a sampled residual (an rms error over the samples of a run) as an Estimate. Its error is the
    sampling's: the larger change of the rms when only every other sample is kept (the even or the odd ones), what
    halving the sampling does and so a bound on what a finer one would still do (for a smooth residual it falls
    as the spacing squared, for noise it is the rms's own sampling noise); `systematic` the spread of other
    estimators of the same rms (None below four samples)."""
    r = np.asarray(residual, dtype=float)
    if len(r) == 0:
        return Estimate(math.nan)
    rms = float(np.sqrt(np.mean(r ** 2)))
    if len(r) < 4:
        return Estimate(rms, None, systematic)
    error = max(abs(float(np.sqrt(np.mean(half ** 2))) - rms) for half in (r[0::2], r[1::2]))
    return Estimate(rms, error, systematic)


def crossings(t, y):
    """The times y crosses its mean, with hysteresis (it must pass from beyond -band to beyond +band, band a quarter of
    the half range), each interpolated linearly between the samples on either side of the mean."""
    y = np.asarray(y, dtype=float)
    t = np.asarray(t, dtype=float)
    if len(y) < 3:
        return []
    mean = float(np.mean(y))
    band = CROSSING_BAND * 0.5 * float(np.max(y) - np.min(y))
    found, side = [], 0
    for i, v in enumerate(y - mean):
        now = 1 if v > band else -1 if v < -band else 0
        if now == 0:
            continue
        if side != 0 and now != side:
            j = i
            while j > 0 and (y[j - 1] - mean) * now > 0:
                j -= 1
            a, b = y[j - 1] - mean, y[j] - mean
            found.append(t[j - 1] + (t[j] - t[j - 1]) * a / (a - b))
        side = now
    return found


def period_from_crossings(t, y):
    """Twice the mean spacing of the crossings of the mean (the rule of series_estimates.hpp); NaN below two
    crossings. Its standard error from the spread of the whole periods c[i+2] - c[i] over the number of independent
    ones, (crossings - 1) / 2 (None below four crossings): half periods alternate in length when the mean is off the
    oscillation's centre line (a damped or nonlinear oscillation), which whole periods cancel and the period's
    estimate does not suffer from."""
    c = crossings(t, y)
    if len(c) < 2:
        return Estimate(math.nan)
    periods = np.asarray(c[2:]) - np.asarray(c[:-2])
    error = float(np.std(periods, ddof=1)) / math.sqrt((len(c) - 1) / 2) if len(periods) >= 2 else None
    return Estimate(2 * (c[-1] - c[0]) / (len(c) - 1), error)


@dataclasses.dataclass(frozen=True)
class Fit:
    period: Estimate
    damping: float
    amplitude: float      # |A| of the fitted mode
    rms_relative: float   # RMS residual / max |y| over the fitted samples


def damped(t, amplitude, damping, omega, phase, offset):
    return amplitude * np.exp(-damping * t) * np.cos(omega * t + phase) + offset


def damped_fit(t, y, period_guess, damping_guess=10.0, phase_guess=-math.pi / 2):
    """Least-squares fit of A exp(-g t) cos(w t + phi) + c to the samples (None when it fails); the period 2 pi / w
    with the standard error from the fit's covariance (the residuals taken as independent: a lower bound when they
    are correlated)."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    if len(t) < 6 or not np.any(y):
        return None
    guess = (float(np.max(np.abs(y))), damping_guess, 2 * math.pi / period_guess, phase_guess, 0.0)
    try:
        p, covariance = curve_fit(damped, t, y, p0=guess, maxfev=20000)
    except (RuntimeError, ValueError):
        return None
    omega = abs(p[2])
    variance = covariance[2][2] if np.all(np.isfinite(covariance)) else math.nan
    error = 2 * math.pi / omega ** 2 * math.sqrt(variance) if variance >= 0 else None
    rms = math.sqrt(float(np.mean((y - damped(t, *p)) ** 2)))
    return Fit(Estimate(2 * math.pi / omega, error), float(p[1]), abs(float(p[0])), rms / float(np.max(np.abs(y))))


def period_estimate(t, y, period_guess):
    """The period of a damped oscillation: the damped-sinusoid fit's (its covariance error as the statistical one),
    with the difference from the crossings' period as the systematic uncertainty; the crossings' period alone when the
    fit fails. Returns (Estimate, fit or None, crossings' Estimate)."""
    fit = damped_fit(t, y, period_guess)
    crossing = period_from_crossings(t, y)
    if fit is None:
        return dataclasses.replace(crossing, note="crossings only"), None, crossing
    if not math.isfinite(crossing.value):
        return Estimate(fit.period.value, fit.period.error, note="fit only"), fit, crossing
    return Estimate(fit.period.value, fit.period.error, abs(fit.period.value - crossing.value)), fit, crossing
