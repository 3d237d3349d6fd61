"""Estimates from the sampled series of a run, for the report and the README: the mean with its standard error by
batch means, the same rule as solver/analysis/series_estimates.hpp (`sphst analyse`; test_reports checks it on
the numbers verification/test_analysis.cpp checks the C++ one on). The samples of a run are correlated: the spread of the means of contiguous batches, not of the
samples, measures the uncertainty of their mean."""
import math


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
