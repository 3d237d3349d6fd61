"""The observed order of convergence between two resolutions, for every report section: one formula, one rule for
when there is no order to quote, and its uncertainty from the errors' when they are known; and the order fitted over
several resolutions with the standard error of the fit."""
import math

import numpy as np
from typing import NamedTuple, Optional

RESOLVED_SIGMAS = 2.0  # a change between two errors smaller than this many standard uncertainties is not resolved


class Order(NamedTuple):
    value: Optional[float]              # None: no order to quote
    reason: str                         # why not ("" with a value)
    uncertainty: Optional[float] = None  # propagated from the errors' uncertainties (None: they are unknown)


def observed_order(e_coarse, e_fine, n_coarse, n_fine, u_coarse=None, u_fine=None):
    """log(|e_coarse| / |e_fine|) / log(n_fine / n_coarse): the order p of an error falling as n^-p from n_coarse to
    n_fine (n: particles across, per wavelength, or 1/dx). No order when an error is not finite or is zero, when the
    error changes sign (the two runs bracket the answer: the ratio of their magnitudes measures nothing), or when it
    does not fall. With the errors' standard uncertainties u: "not resolved" when the change between the errors, or
    the finer error itself, is within RESOLVED_SIGMAS uncertainties (the ratio is then noise), else the order's
    uncertainty hypot(u_c / e_c, u_f / e_f) / log(n_fine / n_coarse)."""
    if not (math.isfinite(e_coarse) and math.isfinite(e_fine)):
        return Order(None, "an error is not finite")
    known = u_coarse is not None and u_fine is not None
    if known:
        change = abs(e_coarse - e_fine)
        if change <= RESOLVED_SIGMAS * math.hypot(u_coarse, u_fine):
            return Order(None, f"not resolved: the errors differ by {change:.2g}, within {RESOLVED_SIGMAS:g} x their "
                               f"uncertainty {math.hypot(u_coarse, u_fine):.2g}")
        if abs(e_fine) <= RESOLVED_SIGMAS * u_fine:
            return Order(None, f"not resolved: the finer error {e_fine:.2g} is within {RESOLVED_SIGMAS:g} x its "
                               f"uncertainty {u_fine:.2g} of 0")
    if e_coarse == 0 or e_fine == 0:
        return Order(None, "an error is 0")
    ratio = abs(e_coarse / e_fine)
    if e_coarse * e_fine < 0:
        return Order(None, f"the error changes sign; its magnitude {'falls' if ratio > 1 else 'grows'} x{max(ratio, 1 / ratio):.3g}")
    if ratio <= 1:
        return Order(None, f"the error grows x{1 / ratio:.3g}")
    log_ratio = math.log(n_fine / n_coarse)
    uncertainty = math.hypot(u_coarse / e_coarse, u_fine / e_fine) / log_ratio if known else None
    return Order(math.log(ratio) / log_ratio, "", uncertainty)


def order_text(e_coarse, e_fine, n_coarse, n_fine, digits=".3g", u_coarse=None, u_fine=None):
    """The order formatted (with ± its uncertainty when known), or "none (reason)"."""
    order = observed_order(e_coarse, e_fine, n_coarse, n_fine, u_coarse, u_fine)
    if order.value is None:
        return f"none ({order.reason})"
    return format(order.value, digits) + (f" ± {order.uncertainty:.2g}" if order.uncertainty is not None else "")


def fitted_order(spacings, errors):
    """The least-squares slope p of log|e| against log dx over the levels (e ~ dx^p: p > 0 converges), with its
    standard error from the scatter of the points about the line, sqrt(sum r^2 / (n - 2) / sum (x - mean x)^2) (how
    far the errors are from one power law; None below three levels). Levels whose error is 0 or not finite are left
    out. "not resolved" when |p| is within RESOLVED_SIGMAS standard errors of 0."""
    points = [(math.log(d), math.log(abs(e))) for d, e in zip(spacings, errors) if math.isfinite(e) and e != 0]
    if len(points) < 2:
        return Order(None, "fewer than two levels with an error")
    x, y = (np.array(v) for v in zip(*points))
    slope, intercept = np.polyfit(x, y, 1)
    uncertainty = None
    if len(points) >= 3:
        residual = y - (slope * x + intercept)
        uncertainty = float(math.sqrt(np.sum(residual ** 2) / (len(points) - 2) / np.sum((x - x.mean()) ** 2)))
        if abs(slope) <= RESOLVED_SIGMAS * uncertainty:
            return Order(None, f"not resolved: the fitted slope {slope:.2g} is within {RESOLVED_SIGMAS:g} x its standard "
                               f"error {uncertainty:.2g} of 0", uncertainty)
    return Order(float(slope), "", uncertainty)
