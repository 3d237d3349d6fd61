"""The estimator module (reports/estimators.py) and the observed order with its uncertainty (reports/convergence.py)
on synthetic series whose answers are known: an AR(1) series (the standard error of a correlated mean), a damped
cosine with white noise (the period from the fit and from crossings), a sampled sine (the rule of
solver/analysis/series_estimates.hpp), error pairs of known order, and series made to carry each run flag
(reports/run_flags.py). Every tolerance is derived in its test from
the sampling statistics or the discretisation. Run: /usr/bin/python3 -m unittest reports/test_estimators.py
"""
import math
import pathlib
import sys
import unittest

import numpy as np
from scipy.signal import lfilter

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from convergence import fitted_order, observed_order, order_text  # noqa: E402
from estimators import (Estimate, batch_mean, damped_fit, period_estimate, period_from_crossings, rms_estimate,  # noqa: E402
                        time_mean)
from run_flags import flags, resolution_growth  # noqa: E402


def ar1(rng, n, phi):
    """x_i = phi x_(i-1) + e_i, e ~ N(0, 1), started from its stationary distribution."""
    e = rng.standard_normal(n)
    e[0] /= math.sqrt(1 - phi ** 2)
    return lfilter([1.0], [1.0, -phi], e)


class StandardErrorOfACorrelatedMean(unittest.TestCase):
    """AR(1) with phi = 0.9: the variance of the mean of n samples is (1 / (1 - phi^2)) (1 + phi) / (1 - phi) / n
    (to O(1/n^2)), 19 times the naive variance / n. Batch means of 5 batches of 4000 (correlation time
    (1 + phi) / (1 - phi) = 19 samples: batch bias ~ 19/4000, negligible) estimate it with 4 degrees of freedom."""
    PHI, N, REPEATS = 0.9, 20000, 200

    def setUp(self):
        rng = np.random.default_rng(20261221)
        self.series = [ar1(rng, self.N, self.PHI) for _ in range(self.REPEATS)]
        self.true_variance = (1 / (1 - self.PHI ** 2)) * (1 + self.PHI) / (1 - self.PHI) / self.N

    def test_the_squared_standard_error_is_the_variance_of_the_mean_on_average(self):
        estimates = np.array([batch_mean(x)[1] ** 2 for x in self.series])
        # each estimate is variance x chi2_4 / 4: relative spread sqrt(2/4); the mean of 200: 0.71 / sqrt(200) = 5 %
        tolerance = 3 * math.sqrt(2 / 4) / math.sqrt(self.REPEATS)
        self.assertLess(abs(estimates.mean() / self.true_variance - 1), tolerance)

    def test_the_mean_falls_within_two_standard_errors_as_often_as_t_with_4_degrees_of_freedom_says(self):
        inside = np.mean([abs(np.mean(x)) <= 2 * batch_mean(x)[1] for x in self.series])
        expected = 0.8838  # P(|t_4| <= 2)
        tolerance = 3 * math.sqrt(expected * (1 - expected) / self.REPEATS)  # binomial spread of the fraction
        self.assertLess(abs(inside - expected), tolerance)

    def test_the_naive_error_of_independent_samples_would_be_four_times_too_small(self):
        naive = np.mean([np.var(x, ddof=1) / self.N for x in self.series])
        self.assertLess(naive, self.true_variance / 10)  # 1/19 of it: why the batches

    def test_time_mean_is_the_batch_mean_of_the_samples_from_start(self):
        t = np.arange(100) * 0.1
        y = np.sin(t)
        self.assertEqual(time_mean(t, y, 5.0), Estimate(*batch_mean(y[t >= 5.0])))


class PeriodOfADampedOscillation(unittest.TestCase):
    """y = exp(-gamma t) cos(2 pi t / T) + noise, T = 0.4, gamma = 1, t in [0, 2] every 1e-3, white noise of 1 % of
    the amplitude: the fit's model is exact and its covariance error valid, so the fitted period is within 3 of its
    standard errors of T (a 0.3 % chance to fail for one seed; the seed is fixed)."""
    T, GAMMA = 0.4, 1.0

    def series(self, noise, seed=7):
        t = np.arange(0, 2.0 + 1e-12, 1e-3)
        rng = np.random.default_rng(seed)
        return t, np.exp(-self.GAMMA * t) * np.cos(2 * math.pi * t / self.T) + noise * rng.standard_normal(len(t))

    def test_the_fitted_period_is_within_three_standard_errors(self):
        estimate, fit, _ = period_estimate(*self.series(0.01), period_guess=0.35)
        self.assertIsNotNone(fit)
        self.assertLess(abs(fit.period.value - self.T), 3 * fit.period.error)
        self.assertLess(abs(fit.damping - self.GAMMA), 0.05)  # 1 % noise over 5 periods: the rate to a few %

    def test_the_crossings_differ_by_their_bias_and_the_estimate_carries_it_as_systematic(self):
        estimate, fit, crossing = period_estimate(*self.series(0.01), period_guess=0.35)
        self.assertAlmostEqual(estimate.systematic, abs(fit.period.value - crossing.value), places=15)
        # the crossings of the samples' mean, not of 0: the damping shifts the mean and the crossings with it
        self.assertGreater(estimate.systematic, fit.period.error)
        self.assertLess(abs(estimate.value - self.T), 2 * estimate.uncertainty)

    def test_without_crossings_the_fit_stands_alone_and_says_so(self):
        t = np.arange(0, 0.15, 1e-3)  # less than half a period: one crossing of the mean at most
        y = np.exp(-self.GAMMA * t) * np.cos(2 * math.pi * t / self.T)
        estimate, fit, crossing = period_estimate(t, y, period_guess=self.T)
        self.assertTrue(math.isnan(crossing.value))
        self.assertEqual(estimate.note, "fit only")


class PeriodFromCrossings(unittest.TestCase):
    def test_is_the_period_of_a_sampled_sine_over_whole_periods(self):
        # the case test_analysis.cpp checks the C++ rule on: crossings 1e-3 apart, linear interpolation, O(dt^2 / T)
        t = np.arange(901) * 1e-3
        estimate = period_from_crossings(t, np.sin(2 * math.pi * t / 0.3))
        self.assertLess(abs(estimate.value - 0.3), 1e-5)
        self.assertLess(estimate.error, 1e-5)  # equal half periods: their spread is interpolation round-off

    def test_over_a_fraction_of_a_period_more_the_crossings_are_biased_and_the_fit_spread_carries_it(self):
        # 3.33 periods: the samples' mean is off 0, half periods alternate and an odd count of them biases the
        # crossings' period (+0.9 %, the bias test_analysis.cpp names); the fit is unbiased, and period_estimate
        # carries the difference as its systematic uncertainty
        t = np.arange(1000) * 1e-3
        y = np.sin(2 * math.pi * t / 0.3)
        crossing = period_from_crossings(t, y)
        self.assertGreater(crossing.value / 0.3 - 1, 0.005)
        estimate, fit, _ = period_estimate(t, y, period_guess=0.3)
        self.assertLess(abs(fit.period.value - 0.3), 1e-6)
        self.assertAlmostEqual(estimate.systematic, crossing.value - fit.period.value, places=12)

    def test_has_no_period_below_two_crossings(self):
        self.assertTrue(math.isnan(period_from_crossings([0, 1, 2, 3], [0, 1, 2, 3]).value))


class RmsOfAResidual(unittest.TestCase):
    def test_a_smooth_residual_lies_within_its_sampling_error_of_the_integral_rms(self):
        # r = t on [0, 1], 101 samples with both ends: the mean of the squares is biased by the end weight, O(spacing);
        # halving the sampling doubles the spacing and so moves the rms by about that bias again: the error bounds it
        # and is not more than twice it
        estimate = rms_estimate(np.linspace(0, 1, 101))
        bias = abs(estimate.value - 1 / math.sqrt(3))
        self.assertLessEqual(bias, estimate.error)
        self.assertLessEqual(estimate.error, 2 * bias)

    def test_for_white_noise_the_squared_error_is_the_variance_of_the_rms_on_average(self):
        # rms of n N(0, 1) samples: var = 1 / (2 n) to first order; the even and the odd halves' rms differ from the
        # whole's by +-(ms_even - ms_odd) / 4 to first order, whose variance is the same 1 / (2 n); over 400 series
        # the ratio of the two estimated variances has a relative standard deviation of about sqrt(2 / 400 * 2) = 0.1
        rng = np.random.default_rng(7)
        estimates = [rms_estimate(rng.standard_normal(1000)) for _ in range(400)]
        variance = np.var([e.value for e in estimates], ddof=1)
        self.assertLess(abs(np.mean([e.error ** 2 for e in estimates]) / variance - 1), 3 * 0.1)

    def test_carries_a_systematic_spread_and_has_no_error_below_four_samples(self):
        self.assertEqual(rms_estimate([3.0, 4.0], 0.1), Estimate(math.sqrt(12.5), None, 0.1))
        self.assertTrue(math.isnan(rms_estimate([]).value))


class OrderWithItsUncertainty(unittest.TestCase):
    def test_a_second_order_error_with_its_propagated_uncertainty(self):
        order = observed_order(0.1, 0.025, 25, 50, 0.001, 0.001)
        self.assertAlmostEqual(order.value, 2.0, places=12)
        self.assertAlmostEqual(order.uncertainty, math.hypot(0.01, 0.04) / math.log(2), places=12)
        self.assertEqual(order_text(0.1, 0.025, 25, 50, u_coarse=0.001, u_fine=0.001), "2 ± 0.059")

    def test_a_change_within_the_noise_is_not_resolved(self):
        order = observed_order(0.10, 0.08, 25, 50, 0.03, 0.03)  # differ by 0.02 < 2 x hypot(0.03, 0.03)
        self.assertIsNone(order.value)
        self.assertTrue(order.reason.startswith("not resolved"))

    def test_a_finer_error_within_its_uncertainty_of_zero_is_not_resolved(self):
        order = observed_order(0.1, 0.001, 25, 50, 0.001, 0.002)
        self.assertIsNone(order.value)
        self.assertIn("of 0", order.reason)

    def test_without_uncertainties_the_order_is_as_before(self):
        self.assertEqual(observed_order(0.1, 0.025, 25, 50), (2.0, "", None))


class FittedOrder(unittest.TestCase):
    def test_an_exact_power_law_has_its_order_and_no_scatter(self):
        dx = [0.04, 0.02, 0.01, 0.005]
        order = fitted_order(dx, [3 * d ** 1.5 for d in dx])
        self.assertAlmostEqual(order.value, 1.5, places=12)
        self.assertLess(order.uncertainty, 1e-12)

    def test_the_standard_error_is_the_textbook_slope_error_of_the_scatter(self):
        # log e = 2 log dx + (+d, -d, -d, +d): residuals about the fitted line give the slope's standard error
        # sqrt(sum r^2 / (n - 2) / Sxx); here the perturbation is symmetric about the centre, so the slope stays 2
        dx = np.array([0.04, 0.02, 0.01, 0.005])
        d = 0.1
        order = fitted_order(dx, dx ** 2 * np.exp([d, -d, -d, d]))
        x = np.log(dx)
        self.assertAlmostEqual(order.value, 2.0, places=12)
        self.assertAlmostEqual(order.uncertainty, math.sqrt(4 * d ** 2 / 2 / np.sum((x - x.mean()) ** 2)), places=12)

    def test_a_flat_noisy_error_is_not_resolved_and_two_levels_have_no_error(self):
        self.assertIsNone(fitted_order([0.04, 0.02, 0.01], [1.0, 1.2, 0.9]).value)
        self.assertIsNone(fitted_order([0.04, 0.02], [4.0, 1.0]).uncertainty)
        self.assertAlmostEqual(fitted_order([0.04, 0.02], [4.0, 1.0]).value, 2.0, places=12)


class EstimateText(unittest.TestCase):
    def test_scaled_and_written(self):
        e = Estimate(4.5306, 0.0213).scaled(1 / 4, -1.0)
        self.assertAlmostEqual(e.value, 0.13265, places=12)
        self.assertEqual(e.text("+.3g", 100), "+13.3 ± 0.53")
        self.assertEqual(Estimate(1.0).text(), "1")
        self.assertEqual(Estimate(1.0, 0.1, 0.2, "fit only").text(), "1 ± 0.22 (fit only)")


class RunFlags(unittest.TestCase):
    """Each flag on a series made to carry it, and none on a run that settles."""
    t = np.linspace(0, 2, 401)

    def test_a_settling_run_carries_no_flag(self):
        self.assertEqual(flags(self.t, 0.05 * np.exp(-self.t) + 0.01, 2.0, "ok", 5.0), [])

    def test_growth_in_the_last_fifth_is_late_growth(self):
        speed = 0.01 + 0.1 * np.maximum(self.t - 1.6, 0)  # 0.01 in the middle fifth, 0.05 at the end: x5
        self.assertEqual(len(flags(self.t, speed, 2.0, "ok", 5.0)), 1)
        self.assertTrue(flags(self.t, speed, 2.0, "ok", 5.0)[0].startswith("late growth (max speed ×5"))
        self.assertEqual(flags(self.t, 0.01 + 0.01 * np.maximum(self.t - 1.6, 0), 2.0, "ok", 5.0), [])  # x1.4: below 2

    def test_a_blow_up_or_a_speed_beyond_the_capillary_speed_is_unstable(self):
        self.assertEqual(flags(self.t, np.full_like(self.t, 0.01), 2.0, "blown_up", 5.0), ["unstable (blown up)"])
        self.assertTrue(flags(self.t, np.full_like(self.t, 6.0), 2.0, "ok", 5.0)[0].startswith("unstable (max speed 6"))

    def test_a_late_speed_rising_with_resolution_beyond_two_standard_errors_is_flagged(self):
        # 0.016 +- 0.001 -> 0.035 +- 0.004 (the rod's CSF 50 -> 100 across): 0.019 > 2 hypot(0.001, 0.004) = 0.0082
        self.assertIn("speed grows with resolution", resolution_growth(50, Estimate(0.016, 0.001), 100, Estimate(0.035, 0.004)))
        # 0.38 +- 0.038 -> 0.57 +- 0.12: 0.19 < 2 hypot = 0.25: within the noise; a fall or an unknown error: none
        self.assertIsNone(resolution_growth(25, Estimate(0.38, 0.038), 50, Estimate(0.57, 0.12)))
        self.assertIsNone(resolution_growth(25, Estimate(0.05, 0.001), 50, Estimate(0.01, 0.001)))
        self.assertIsNone(resolution_growth(25, Estimate(0.01), 50, Estimate(0.05, 0.001)))

    def test_a_deformation_that_goes_somewhere_and_stays_is_no_oscillation(self):
        frozen = 0.0015 * (1 - np.exp(-self.t / 0.01))  # locked particles: D rises once and freezes
        fit = damped_fit(self.t, frozen, 0.33)
        found = flags(self.t, np.full_like(self.t, 0.01), 2.0, "ok", 5.0, frozen,
                      (fit.amplitude, fit.damping, fit.period.value) if fit else None)
        self.assertTrue(found and found[0].startswith("no oscillation"), found)
        ringing = 0.004 * np.exp(-self.t) * np.sin(2 * math.pi * self.t / 0.33)
        fit = damped_fit(self.t, ringing, 0.33)
        mode = (fit.amplitude, fit.damping, fit.period.value)
        self.assertEqual(flags(self.t, np.full_like(self.t, 0.01), 2.0, "ok", 5.0, ringing, mode), [])
        # the Morris rod's strongest physical damping (mu = 0.05: gamma 4.9, T 0.40, x7 a period) is not flagged
        self.assertEqual(flags(self.t, np.full_like(self.t, 0.01), 2.0, "ok", 5.0, ringing, (0.004, 4.9, 0.403)), [])


if __name__ == "__main__":
    unittest.main()
