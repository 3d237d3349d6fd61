"""Tests of reference/analytic.py.

Run from the repository root with
    /usr/bin/python3 -m unittest reference/test_analytic.py
or  /usr/bin/python3 reference/test_analytic.py
Every tolerance is justified where it is used. "rel" means relative error.
"""

import math
import os
import sys
import tomllib
import unittest

import mpmath
import numpy as np
from scipy.optimize import minimize_scalar

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analytic as an  # noqa: E402

# Round-off: closed-form expressions of a few operations agree to a few ulps.
ROUND_OFF = 1e-13


class LaplacePressureJump(unittest.TestCase):
    def test_published_and_formulation_numbers(self):
        # docs/formulation.md §6.3: rod R = 0.25, sigma = 1 gives 4.
        self.assertAlmostEqual(an.laplace_pressure_jump(1.0, 0.25, 2), 4.0, delta=ROUND_OFF)
        # Brackbill et al. 1992 cylinder as quoted in docs/formulation.md §7: R = 2, sigma = 23.61,
        # Delta p = 11.805 (an exact decimal of sigma / R).
        self.assertAlmostEqual(an.laplace_pressure_jump(23.61, 2.0, 2), 11.805, delta=ROUND_OFF)
        # docs/formulation.md §6.4: square drop relaxes to R = 0.3 / sqrt(pi), Delta p = 5.908
        # (given to 4 digits, so 5e-4).
        self.assertAlmostEqual(an.laplace_pressure_jump(1.0, 0.3 / math.sqrt(math.pi), 2),
                               5.908, delta=5e-4)

    def test_sphere_is_twice_the_rod(self):
        self.assertAlmostEqual(an.laplace_pressure_jump(0.7, 0.1, 3), 14.0, delta=ROUND_OFF)

    def test_rejects_other_dimensions(self):
        with self.assertRaises(ValueError):
            an.laplace_pressure_jump(1.0, 1.0, 1)


class DropOscillation(unittest.TestCase):
    def test_formulation_section_7_mode_2(self):
        # docs/formulation.md §7 gives omega = 19.365 and T = 0.3245 (rounded to the last digit
        # shown, so half a unit of it).
        omega = an.drop_oscillation_omega_2d(2, 1.0, 1.0, 1.0, 0.2)
        period = an.drop_oscillation_period_2d(2, 1.0, 1.0, 1.0, 0.2)
        self.assertAlmostEqual(omega, 19.365, delta=5e-4)
        self.assertAlmostEqual(period, 0.3245, delta=5e-5)
        self.assertAlmostEqual(omega * period, 2.0 * math.pi, delta=ROUND_OFF)

    def test_mode_1_is_a_translation(self):
        self.assertEqual(an.drop_oscillation_omega_2d(1, 1.0, 1.0, 1.0, 0.2), 0.0)
        self.assertEqual(an.drop_oscillation_omega_3d(1, 1.0, 1.0, 1.0, 0.2), 0.0)

    def test_3d_limits_of_rayleigh(self):
        # Free drop (rho_out = 0): omega^2 = n (n-1)(n+2) sigma / (rho R^3) (Rayleigh 1879).
        omega = an.drop_oscillation_omega_3d(2, 2.0, 3.0, 0.0, 0.5)
        self.assertAlmostEqual(omega**2 / (8.0 * 2.0 / (3.0 * 0.125)), 1.0, delta=ROUND_OFF)
        # Bubble (rho_in = 0): omega^2 = (n-1)(n+1)(n+2) sigma / (rho_out R^3).
        omega = an.drop_oscillation_omega_3d(3, 2.0, 0.0, 3.0, 0.5)
        self.assertAlmostEqual(omega**2 / (40.0 * 2.0 / (3.0 * 0.125)), 1.0, delta=ROUND_OFF)

    def test_damping_rates(self):
        # docs/formulation.md §6.5: mu = 0.05 (rho = 1), R = 0.2, mode 2 gives 10 per unit time.
        self.assertAlmostEqual(an.drop_damping_rate_2d_irrotational(2, 0.05, 0.2), 10.0,
                               delta=ROUND_OFF)
        # Lamb's 3D rate for n = 2 is 5 nu / R^2.
        self.assertAlmostEqual(an.drop_damping_rate_3d_lamb(2, 0.01, 0.1), 5.0, delta=ROUND_OFF)


class CapillaryWaveDispersion(unittest.TestCase):
    def test_capillary_and_gravity_terms(self):
        k = 2.0 * math.pi
        self.assertAlmostEqual(an.capillary_wave_omega(k, 1.0, 1.0, 1.0),
                               math.sqrt(k**3 / 2.0), delta=ROUND_OFF)
        # Deep-water gravity wave, one fluid: omega^2 = g k.
        self.assertAlmostEqual(an.capillary_wave_omega(k, 0.0, 0.0, 1.0, g=9.81)**2,
                               9.81 * k, delta=ROUND_OFF)

    def test_heavy_fluid_on_top_is_unstable(self):
        # Rayleigh-Taylor (docs/formulation.md §7): below the capillary cut-off k^2 < g A (rho1 +
        # rho2) / sigma there is no oscillation.
        self.assertTrue(math.isnan(an.capillary_wave_omega(1.0, 0.01, 2.0, 1.0, g=9.81)))

    def test_finite_depth(self):
        # Shallow water, one fluid, gravity only: omega^2 = g k tanh(k h) -> g k^2 h with a
        # relative correction -(k h)^2 / 3 = -3.3e-5 for k h = 0.01; 1e-4 bounds it.
        k, depth = 1.0, 0.01
        omega = an.capillary_wave_omega(k, 0.0, 0.0, 1.0, g=9.81, depth_lower=depth)
        self.assertAlmostEqual(omega**2 / (9.81 * k * k * depth), 1.0, delta=1e-4)
        # Depth 40 wavelengths: coth(k h) - 1 = 2 exp(-2 k h) is below round-off.
        deep = an.capillary_wave_omega(k, 1.0, 1.0, 2.0, depth_lower=40 * 2 * math.pi,
                                       depth_upper=40 * 2 * math.pi)
        self.assertAlmostEqual(deep, an.capillary_wave_omega(k, 1.0, 1.0, 2.0), delta=ROUND_OFF)


def laplace_amplitude_from_interface_conditions(s, a0, k, sigma, rho_upper, rho_lower, nu):
    """Laplace transform a^(s), solved from the linearised interface conditions (not the quartic).

    Lower fluid y < 0: phi = A e^{ky}, psi = C e^{my}; upper: phi = B e^{-ky}, psi = D e^{-my};
    u = phi_x + psi_y, v = phi_y - psi_x, m = sqrt(k^2 + s / nu), p = -rho s phi (both fluids
    start at rest). Rows: continuity of u and v, of the shear stress mu (u_y + v_x), of the
    normal stress -p + 2 mu v_y with the capillary jump sigma eta_xx, and the kinematic
    condition s a^ - a0 = v(0). Unknowns (A, B, C, D, a^).
    """
    i = mpmath.mpc(0, 1)
    m = mpmath.sqrt(k * k + s / nu)
    mu_l, mu_u = rho_lower * nu, rho_upper * nu
    matrix = mpmath.matrix([
        [i * k, -i * k, m, m, 0],
        [k, k, -i * k, i * k, 0],
        [2 * i * k * k * mu_l, 2 * i * k * k * mu_u,
         mu_l * (m * m + k * k), -mu_u * (m * m + k * k), 0],
        [rho_lower * s + 2 * mu_l * k * k, -(rho_upper * s + 2 * mu_u * k * k),
         -2 * i * k * m * mu_l, -2 * i * k * m * mu_u, sigma * k * k],
        [k, 0, -i * k, 0, -s]])
    return mpmath.lu_solve(matrix, mpmath.matrix([0, 0, 0, 0, -a0]))[4]


def envelope_peak(t_centre, period, args):
    """Largest |a| within half a period of t_centre (searched in the offset, so that the
    optimiser's relative tolerance applies to the offset and not to t)."""
    offsets = np.linspace(-0.5 * period, 0.5 * period, 65)
    best = int(np.argmax(np.abs(an.prosperetti_amplitude(t_centre + offsets, 1.0, *args))))
    result = minimize_scalar(lambda x: -abs(an.prosperetti_amplitude(t_centre + x, 1.0, *args)),
                             bounds=(offsets[max(best - 1, 0)], offsets[min(best + 1, 64)]),
                             method="bounded", options={"xatol": 1e-9 * period})
    return t_centre + result.x, -result.fun


def measured_decay_rate(args, first_period):
    """Envelope decay rate between period first_period and the time where the envelope is 1/e."""
    rate = -an.viscous_capillary_wave_modes(*args)[0].real
    period = 2.0 * math.pi / abs(an.viscous_capillary_wave_modes(*args)[0].imag)
    t1, e1 = envelope_peak(first_period * period, period, args)
    t2, e2 = envelope_peak(round(1.0 / (rate * period)) * period, period, args)
    return math.log(e1 / e2) / (t2 - t1)


def small_viscosity_rate(k, sigma, rho_upper, rho_lower, nu):
    """-Re s of the least-damped mode expanded in eps = sqrt(nu) k (derived from the quartic by
    substituting z = z0 + c1 eps + c2 eps^2 + c3 eps^3, z0^2 = i omega0, Re z0 < 0)."""
    beta = rho_lower * rho_upper / (rho_lower + rho_upper) ** 2
    omega0 = math.sqrt(sigma * k**3 / (rho_lower + rho_upper))
    eps = math.sqrt(nu) * k
    return (math.sqrt(2.0 * omega0) * beta * eps
            - (4 * beta**2 + 6 * beta - 2) * eps**2
            + (7 * beta**3 + 18 * beta**2 + 3 * beta - 2) * eps**3 / math.sqrt(2.0 * omega0))


class ProsperettiAmplitude(unittest.TestCase):
    # A water-like, an air-water-like (rho ratio 1e-3), a free-surface (rho_upper = 0) and a
    # strongly damped case, all with k = 2 pi, sigma = 1: (rho_upper, rho_lower, nu).
    CASES = [(1.0, 1.0, 0.01), (0.001, 1.0, 0.05), (0.0, 1.0, 0.02), (1.0, 1.0, 1.0)]
    K = 2.0 * math.pi

    def test_starts_at_a0(self):
        for rho_u, rho_l, nu in self.CASES:
            a = an.prosperetti_amplitude(0.0, 0.3, self.K, 1.0, rho_u, rho_l, nu)
            self.assertAlmostEqual(a / 0.3, 1.0, delta=ROUND_OFF)

    def test_short_time_expansion_from_rest(self):
        # The large-s expansion of the transform (see prosperetti_amplitude) gives
        #   a/a0 = 1 - w0^2 t^2/2 + 32/(15 sqrt(pi)) beta eps w0^2 t^{5/2}
        #          + (4 - 12 beta - 16 beta^2) eps^2 w0^2 t^3 / 6 + O(t^{7/2}),
        # so da/dt(0) = 0 and d2a/dt2(0) = -w0^2 a0: the fluids start from rest and the first
        # acceleration is inviscid. At w0 t = 1e-3 the O(t^{7/2}) remainder is about
        # (w0 t)^{3/2} ~ 3e-5 of the t^2 term for these parameters (eps^2/w0 <= 3.5);
        # we require 1e-3 of it. Round-off in a - a0 (1e-16) is 2e-10 of the t^2 term.
        for rho_u, rho_l, nu in self.CASES:
            beta = rho_l * rho_u / (rho_l + rho_u) ** 2
            w0sq = self.K**3 / (rho_l + rho_u)
            eps = math.sqrt(nu) * self.K
            t = 1e-3 / math.sqrt(w0sq)
            a = an.prosperetti_amplitude(t, 1.0, self.K, 1.0, rho_u, rho_l, nu)
            series = (1.0 - w0sq * t * t / 2
                      + 32 / (15 * math.sqrt(math.pi)) * beta * eps * w0sq * t**2.5
                      + (4 - 12 * beta - 16 * beta**2) * eps**2 * w0sq * t**3 / 6)
            self.assertLess(abs(a - series) / (w0sq * t * t / 2), 1e-3, (rho_u, rho_l, nu))

    def test_inviscid_limit_is_a_cosine(self):
        k, rho_u, rho_l = self.K, 1.0, 1.0
        omega0 = an.capillary_wave_omega(k, 1.0, rho_u, rho_l)
        t = np.linspace(0.0, 5 * 2 * math.pi / omega0, 501)
        # nu = 0 exactly: the quartic is z^4 + w0^2 and the sum is cos(w0 t) (round-off,
        # amplified by the 1/Z_i weights to ~1e-15).
        exact = an.prosperetti_amplitude(t, 1.0, k, 1.0, rho_u, rho_l, 0.0)
        self.assertLess(np.abs(exact - np.cos(omega0 * t)).max(), ROUND_OFF)
        # nu -> 0: the least-damped mode s = -i w0 ... shifts by O(eps) in both real and
        # imaginary parts, |ds| = 2 beta sqrt(w0) eps to first order, so |a - cos| <= |ds| t
        # (1 + O(eps)); we require 1.1 |ds| t_max and that the error falls as sqrt(nu).
        errors = []
        for nu in (1e-8, 1e-10):
            ds = 2.0 * 0.25 * math.sqrt(omega0) * math.sqrt(nu) * k
            error = np.abs(an.prosperetti_amplitude(t, 1.0, k, 1.0, rho_u, rho_l, nu)
                           - np.cos(omega0 * t)).max()
            self.assertLess(error, 1.1 * ds * t[-1])
            errors.append(error)
        self.assertAlmostEqual(errors[0] / errors[1], 10.0, delta=0.1)

    def test_free_surface_decays_at_two_nu_k_squared(self):
        # One fluid (rho_upper = 0, beta = 0), nu k^2 / w0 = 1e-6: Lamb's weak-viscosity rate
        # 2 nu k^2 is the nu -> 0 limit of the least-damped root; its first correction is
        # -(1/sqrt 2) sqrt(nu k^2 / w0) = -7.1e-4 relative, so 2e-3 is the tolerance against
        # 2 nu k^2. Against the three-term expansion the first neglected term is
        # O(nu k^2 / w0) = 1e-6 relative. The envelope is measured from the closed form over
        # one e-folding (t up to 5e5, 8e4 periods), starting after 10 periods (the non-modal
        # part of the solution is < 1e-9 of a0 there).
        args = (1.0, 1.0, 0.0, 1.0, 1e-6)  # k, sigma, rho_upper, rho_lower, nu
        rate = measured_decay_rate(args, first_period=10)
        self.assertAlmostEqual(rate / 2e-6, 1.0, delta=2e-3)
        self.assertAlmostEqual(rate / small_viscosity_rate(*args), 1.0, delta=1e-6)

    def test_two_fluids_decay_faster_than_two_nu_k_squared(self):
        # Equal densities (beta = 1/4), nu k^2 / w0 = 1.4e-6. The velocity jump of the two
        # potential flows at the interface needs a vortical layer, whose dissipation gives
        # the O(sqrt(nu)) rate beta k sqrt(2 nu w0): here 149 times 2 nu k^2. The expansion's
        # first neglected term is O(nu^2 k^4 / sqrt(w0^3)), 1e-9 relative; the tolerance 1e-6
        # covers the non-modal part of the solution, which decays like t^{-3/2} and is 2e-8
        # of a0 after 100 periods, where the measurement starts.
        args = (1.0, 1.0, 1.0, 1.0, 1e-6)
        rate = measured_decay_rate(args, first_period=100)
        self.assertAlmostEqual(rate / small_viscosity_rate(*args), 1.0, delta=1e-6)
        self.assertGreater(rate / 2e-6, 100.0)

    def test_matches_numerical_laplace_inversion(self):
        # Talbot inversion (mpmath, 30 digits) of the transform solved from the interface
        # conditions: an independent route to a(t). Both agree to ~1e-14 of a0 in these
        # cases; 1e-8 a0 is asked (the brief's "1e-6 relative", measured against a0 because
        # a(t) crosses zero), and 1e-6 relative to a(t) itself where |a| > 1e-3 a0.
        for rho_u, rho_l, nu in self.CASES:
            def transform(s):
                return laplace_amplitude_from_interface_conditions(
                    s, 1, mpmath.mpf(self.K), 1, rho_u, rho_l, mpmath.mpf(nu))
            for t in (0.05, 0.3, 1.0, 2.0):
                with mpmath.workdps(30):
                    reference = float(mpmath.invertlaplace(transform, t, method="talbot"))
                a = float(an.prosperetti_amplitude(t, 1.0, self.K, 1.0, rho_u, rho_l, nu))
                self.assertLess(abs(a - reference), 1e-8, (rho_u, rho_l, nu, t))
                if abs(reference) > 1e-3:
                    self.assertLess(abs(a / reference - 1.0), 1e-6, (rho_u, rho_l, nu, t))

    def test_modes_solve_the_dispersion_relation(self):
        # Each returned s must make the transform's denominator Q(-sqrt(s + nu k^2)) vanish
        # (relative to omega0^2: round-off of the quartic roots).
        for rho_u, rho_l, nu in self.CASES:
            coefficients = an.prosperetti_quartic_coefficients(self.K, 1.0, rho_u, rho_l, nu)
            for s in an.viscous_capillary_wave_modes(self.K, 1.0, rho_u, rho_l, nu):
                residual = np.polyval(coefficients, -np.sqrt(s + nu * self.K**2))
                self.assertLess(abs(residual) / coefficients[-1], 1e-12)


class TaylorGreen(unittest.TestCase):
    def test_is_a_navier_stokes_solution(self):
        # Residual of du/dt + (u.grad)u + grad p / rho - nu lap u by central differences
        # (step 1e-4: truncation ~ 1e-8, round-off ~ 1e-16 / 1e-8 = 1e-8 of the terms, which
        # are O(1) here); 1e-6 leaves room and fails for a wrong rate (error ~ nu k^2 = 0.4).
        U, k, nu, rho, h = 1.3, 2.0, 0.1, 1.7, 1e-4
        for x, y, t in [(0.3, 0.1, 0.2), (1.1, -0.7, 0.05)]:
            def vel(x, y, t):
                return np.array(an.taylor_green_velocity(x, y, t, U, k, nu))

            def p(x, y):
                return an.taylor_green_pressure(x, y, t, U, k, nu, rho)
            u = vel(x, y, t)
            dudt = (vel(x, y, t + h) - vel(x, y, t - h)) / (2 * h)
            dudx = (vel(x + h, y, t) - vel(x - h, y, t)) / (2 * h)
            dudy = (vel(x, y + h, t) - vel(x, y - h, t)) / (2 * h)
            lap = (vel(x + h, y, t) + vel(x - h, y, t) + vel(x, y + h, t) + vel(x, y - h, t)
                   - 4 * u) / h**2
            grad_p = np.array([p(x + h, y) - p(x - h, y), p(x, y + h) - p(x, y - h)]) / (2 * h)
            residual = dudt + u[0] * dudx + u[1] * dudy + grad_p / rho - nu * lap
            self.assertLess(np.abs(residual).max(), 1e-6)

    def test_kinetic_energy_decays_at_twice_the_velocity_rate(self):
        # Mean of |u|^2 over a period cell on a uniform grid is exact for these trigonometric
        # polynomials (round-off only).
        U, k, nu, t = 1.0, 2.0 * math.pi, 0.01, 0.7
        x, y = np.meshgrid(np.arange(32) / 32.0, np.arange(32) / 32.0)

        def kinetic(t):
            u, v = an.taylor_green_velocity(x, y, t, U, k, nu)
            return np.mean(u * u + v * v)
        ratio = kinetic(t) / kinetic(0.0)
        self.assertAlmostEqual(ratio / math.exp(-2 * an.taylor_green_decay_rate(nu, k) * t), 1.0,
                               delta=ROUND_OFF)
        self.assertAlmostEqual(an.taylor_green_decay_rate(nu, k), 2 * nu * k * k, delta=ROUND_OFF)


class MorrisTestDefinitions(unittest.TestCase):
    def test_expected_values_match_the_functions(self):
        # The file's analytic values are quoted to the digits of docs/formulation.md: half a unit
        # of the last digit given.
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data",
                            "morris2000_test_definitions.toml")
        with open(path, "rb") as f:
            tests = tomllib.load(f)
        self.assertFalse(tests["morris2000_numerical_results_available"])
        rod = tests["equilibrium_rod"]
        self.assertAlmostEqual(an.laplace_pressure_jump(rod["sigma"], rod["radius"], 2),
                               rod["expected_pressure_jump"], delta=ROUND_OFF)
        square = tests["square_droplet"]
        side = square["square"][1] - square["square"][0]
        radius = side / math.sqrt(math.pi)
        self.assertAlmostEqual(radius, square["expected_final_radius"], delta=5e-5)
        self.assertAlmostEqual(an.laplace_pressure_jump(square["sigma"], radius, 2),
                               square["expected_pressure_jump"], delta=5e-4)
        drop = tests["oscillating_rod"]
        args = (drop["expected_mode"], drop["sigma"], drop["rho_in"], drop["rho_out"],
                drop["radius"])
        self.assertAlmostEqual(an.drop_oscillation_omega_2d(*args),
                               drop["expected_inviscid_omega"], delta=5e-4)
        self.assertAlmostEqual(an.drop_oscillation_period_2d(*args),
                               drop["expected_inviscid_period"], delta=5e-5)


if __name__ == "__main__":
    unittest.main()
