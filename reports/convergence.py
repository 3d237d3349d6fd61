"""The observed order of convergence between two resolutions, for every report section: one formula, one rule for
when there is no order to quote."""
import math
from typing import NamedTuple, Optional


class Order(NamedTuple):
    value: Optional[float]  # None: no order to quote
    reason: str             # why not ("" with a value)


def observed_order(e_coarse, e_fine, n_coarse, n_fine):
    """log(|e_coarse| / |e_fine|) / log(n_fine / n_coarse): the order p of an error falling as n^-p from n_coarse to
    n_fine (n: particles across, per wavelength, or 1/dx). No order when an error is not finite or is zero, when the
    error changes sign (the two runs bracket the answer: the ratio of their magnitudes measures nothing), or when it
    does not fall."""
    if not (math.isfinite(e_coarse) and math.isfinite(e_fine)):
        return Order(None, "an error is not finite")
    if e_coarse == 0 or e_fine == 0:
        return Order(None, "an error is 0")
    ratio = abs(e_coarse / e_fine)
    if e_coarse * e_fine < 0:
        return Order(None, f"the error changes sign; its magnitude {'falls' if ratio > 1 else 'grows'} x{max(ratio, 1 / ratio):.3g}")
    if ratio <= 1:
        return Order(None, f"the error grows x{1 / ratio:.3g}")
    return Order(math.log(ratio) / math.log(n_fine / n_coarse), "")


def order_text(e_coarse, e_fine, n_coarse, n_fine, digits=".3g"):
    """The order formatted, or "none (reason)"."""
    order = observed_order(e_coarse, e_fine, n_coarse, n_fine)
    return format(order.value, digits) if order.value is not None else f"none ({order.reason})"
