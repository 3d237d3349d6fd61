"""Tests of reference/viscous_rod.py (viscous 2D drop, equal inner and outer rho and nu).

Run from the repository root with
    /usr/bin/python3 -m unittest reference/test_viscous_rod.py
Checks: the small-nu limit and its exponents; the closed-form dispersion relation against the
five interface conditions solved as a determinant; the flat-interface limit against
Prosperetti's quartic (analytic.py); the oscillating-rod benchmark numbers (printed).
"""

import math
import os
import sys
import unittest

import mpmath

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import analytic as an  # noqa: E402
import viscous_rod as vr  # noqa: E402

# The oscillating-rod benchmark (docs/formulation.md §6.5 via analytic.py): n = 2, R = 0.2.
N, SIGMA, RHO, RADIUS = 2, 1.0, 1.0, 0.2
# Three decades of nu below the benchmark values, where the boundary layer is thin.
SMALL_NUS = (5e-8, 5e-7, 5e-6, 5e-5)


def local_exponents(nus, values):
    """Slopes d log(value) / d log(nu) between successive points."""
    return [math.log(values[i + 1] / values[i]) / math.log(nus[i + 1] / nus[i])
            for i in range(len(nus) - 1)]


def interface_condition_matrix(s, n, sigma, rho, nu, radius):
    """The five linearised interface conditions as a matrix acting on (a, b, c, d, eta).

    Built from the raw conditions (K), (V), (T), (N) of the viscous_rod docstring, without
    its equal-viscosity reductions, Bessel equation or Wronskian. Unknowns, scaled so that
    each is the value at r = R of its part of f: inside f = a (r/R)^n + b I_n(kr)/I_n(kR),
    outside f = c (R/r)^n + d K_n(kr)/K_n(kR), k = sqrt(s/nu). Bessel derivatives from the
    recurrences DLMF 10.29.1 (2 Z_n' = Z_(n-1) + Z_(n+1), Z = I_n or e^(n pi i) K_n), twice;
    the orders n-2..n+2 from Z_(n-1) - Z_(n+1) = (2n/x) Z_n (same equation) and two calls.
    """
    sigma, rho, nu, radius = (mpmath.mpf(v) for v in (sigma, rho, nu, radius))
    mu = rho * nu
    k = mpmath.sqrt(s / nu)
    x = k * radius

    bessel_i = {n: mpmath.besseli(n, x), n + 1: mpmath.besseli(n + 1, x)}
    bessel_k = {n: mpmath.besselk(n, x), n + 1: mpmath.besselk(n + 1, x)}
    # I_(m-1) = I_(m+1) + (2m/x) I_m and K_(m-1) = K_(m+1) - (2m/x) K_m, down and then up.
    for m in (n, n - 1):
        bessel_i[m - 1] = bessel_i[m + 1] + 2 * m / x * bessel_i[m]
        bessel_k[m - 1] = bessel_k[m + 1] - 2 * m / x * bessel_k[m]
    bessel_i[n + 2] = bessel_i[n] - 2 * (n + 1) / x * bessel_i[n + 1]
    bessel_k[n + 2] = bessel_k[n] + 2 * (n + 1) / x * bessel_k[n + 1]
    i_ratio_1 = (bessel_i[n - 1] + bessel_i[n + 1]) / (2 * bessel_i[n])
    i_ratio_2 = (bessel_i[n - 2] + 2 * bessel_i[n] + bessel_i[n + 2]) / (4 * bessel_i[n])
    k_ratio_1 = -(bessel_k[n - 1] + bessel_k[n + 1]) / (2 * bessel_k[n])
    k_ratio_2 = (bessel_k[n - 2] + 2 * bessel_k[n] + bessel_k[n + 2]) / (4 * bessel_k[n])
    # Per basis function: side (+1 inside, -1 outside: the sign in the jump [q] = in - out),
    # f, f', f'' at r = R and p / cos(n theta) there, p = -rho s phi with phi = A r^n
    # cos(n theta) inside and -C r^-n cos(n theta) outside; the rotational parts carry no p.
    basis = [
        (+1, 1, n / radius, n * (n - 1) / radius**2, -rho * s),
        (+1, 1, k * i_ratio_1, k * k * i_ratio_2, 0),
        (-1, 1, -n / radius, n * (n + 1) / radius**2, rho * s),
        (-1, 1, k * k_ratio_1, k * k * k_ratio_2, 0),
    ]
    rows = [[], [], [], [], []]
    for side, f, fp, fpp, p in basis:
        rows[0].append(n * f / radius if side > 0 else 0)  # (K): u_r inside / cos(n theta)
        rows[1].append(side * f)  # (V): u_r
        rows[2].append(side * fp)  # (V): u_theta
        rows[3].append(side * mu * (-fpp + fp / radius - n * n * f / radius**2))  # (T)
        rows[4].append(side * (-p + 2 * mu * n * (fp / radius - f / radius**2)))  # (N)
    eta_column = [-s, 0, 0, 0, sigma * (n * n - 1) / radius**2]
    for row, entry in zip(rows, eta_column):
        row.append(entry)
    return mpmath.matrix(rows)


def row_scaling(m):
    """Diagonal matrix dividing each row of m by its largest entry (modulus)."""
    return mpmath.diag([1 / max(abs(m[i, j]) for j in range(m.cols)) for i in range(m.rows)])


def determinant_mode(n, sigma, rho, nu, radius):
    """Root s of det(interface_condition_matrix), started from the inviscid frequency and
    the irrotational damping estimate of analytic.py (independent of viscous_rod's start).

    Rows are divided by their largest entry at the start point: a constant scaling, so the
    roots are unchanged and the determinant is O(1) there.
    """
    omega0 = an.drop_oscillation_omega_2d(n, sigma, rho, rho, radius)
    start = mpmath.mpc(-an.drop_damping_rate_2d_irrotational(n, nu, radius), omega0)
    scale = row_scaling(interface_condition_matrix(start, n, sigma, rho, nu, radius))

    def det(s):
        return mpmath.det(scale * interface_condition_matrix(s, n, sigma, rho, nu, radius))

    return mpmath.findroot(det, start, tol=vr.ROOT_TOLERANCE)


class SmallViscosityLimit(unittest.TestCase):
    def test_inviscid_frequency_is_rayleighs(self):
        # Same formula as analytic.py (Rayleigh/Lamb with outer inertia): a few ulps.
        omega0 = an.drop_oscillation_omega_2d(N, SIGMA, RHO, RHO, RADIUS)
        self.assertAlmostEqual(math.sqrt(vr.inviscid_omega_squared(N, SIGMA, RHO, RADIUS)),
                               omega0, delta=1e-13 * omega0)

    def test_damping_scales_like_sqrt_nu(self):
        omega0 = an.drop_oscillation_omega_2d(N, SIGMA, RHO, RHO, RADIUS)
        modes = [vr.viscous_rod_mode(N, SIGMA, RHO, nu, RADIUS) for nu in SMALL_NUS]
        gammas = [gamma for _, gamma in modes]
        # gamma = a sqrt(nu) (1 + u) + O(nu^(3/2)), a = n sqrt(omega0/2) / (2R),
        # u = (n^2 nu / (4 R^2)) / (a sqrt(nu)) (viscous_rod docstring). The exponent over the
        # sweep is 1/2 + [ln(1 + u_max) - ln(1 + u_min)] / ln(nu_max / nu_min), below u_max.
        def u(nu):
            return (N * N * nu / (4 * RADIUS**2)) / (N * math.sqrt(omega0 * nu / 2) / (2 * RADIUS))

        exponent = math.log(gammas[-1] / gammas[0]) / math.log(SMALL_NUS[-1] / SMALL_NUS[0])
        print(f"\nsmall-nu sweep n = {N}, R = {RADIUS}: d log gamma / d log nu over "
              f"nu = {SMALL_NUS[0]:g}..{SMALL_NUS[-1]:g} is {exponent:.4f}; local "
              + ", ".join(f"{p:.4f}" for p in local_exponents(SMALL_NUS, gammas)))
        self.assertAlmostEqual(exponent, 0.5, delta=u(SMALL_NUS[-1]))
        # omega -> omega0 and gamma -> 0, with equal sqrt(nu) shifts (boundary layer):
        # (omega0 - omega) / gamma = 1 - u + O(u^2); 2 u bounds the deviation.
        omega, gamma = modes[0]
        self.assertAlmostEqual((omega0 - omega) / gamma, 1.0, delta=2 * u(SMALL_NUS[0]))

    def test_expansion_error_is_order_nu_squared(self):
        # The three-term expansion leaves O(y^4) = O(nu^2). A wrong y^3 coefficient (nonzero for
        # n = 3) would leave O(nu^(3/2)), a wrong y^2 one O(nu): 0.25, half the gap to 3/2,
        # tells them apart. The roots (30 digits) are far more accurate than these errors.
        with mpmath.workdps(vr.WORKING_DIGITS):
            errors = {n: [abs(vr.viscous_rod_rate(n, SIGMA, RHO, nu, RADIUS)
                              - vr.boundary_layer_expansion(n, mpmath.mpf(SIGMA), mpmath.mpf(RHO),
                                                            mpmath.mpf(nu), mpmath.mpf(RADIUS)))
                          for nu in SMALL_NUS]
                      for n in (2, 3)}
        for n in (2, 3):
            exponents = local_exponents(SMALL_NUS, [float(e) for e in errors[n]])
            print(f"\nexpansion error exponents n = {n}: "
                  + ", ".join(f"{p:.4f}" for p in exponents))
            for p in exponents:
                self.assertAlmostEqual(p, 2.0, delta=0.25)


class DeterminantCrossCheck(unittest.TestCase):
    CASES = ((2, 0.05), (2, 0.005), (3, 0.05))

    def test_determinant_root_is_closed_form_root(self):
        # Each root is within its last secant step (< ROOT_TOLERANCE |s|) of the true one.
        with mpmath.workdps(vr.WORKING_DIGITS):
            for n, nu in self.CASES:
                s_closed = vr.viscous_rod_rate(n, SIGMA, RHO, nu, RADIUS)
                s_det = determinant_mode(n, SIGMA, RHO, nu, RADIUS)
                self.assertLess(abs(s_det - s_closed), 2 * vr.ROOT_TOLERANCE * abs(s_closed))

    def test_null_vector_satisfies_every_condition(self):
        # At the root, fix eta = 1 and solve (K), (V), (T) for (a, b, c, d): the normal-stress
        # row must then vanish too, and the vector must have the structure used in the
        # closed-form reduction (a = c, b = d, b = -2 n I_n K_n a). Zero here means at the
        # level of the root tolerance (1e-25) times O(1) conditioning; 1e-20 leaves room and
        # is far below the O(1) of a wrong construction.
        zero = mpmath.mpf(10) ** -20
        with mpmath.workdps(vr.WORKING_DIGITS):
            for n, nu in self.CASES:
                s = vr.viscous_rod_rate(n, SIGMA, RHO, nu, RADIUS)
                m = interface_condition_matrix(s, n, SIGMA, RHO, nu, RADIUS)
                m = row_scaling(m) * m
                a, b, c, d = mpmath.lu_solve(m[0:4, 0:4], -m[0:4, 4])
                normal_stress = sum(m[4, j] * v for j, v in enumerate((a, b, c, d, 1)))
                self.assertLess(abs(normal_stress), zero)
                x = RADIUS * mpmath.sqrt(s / nu)
                product = mpmath.besseli(n, x) * mpmath.besselk(n, x)
                self.assertLess(abs(a - c), zero * abs(a))
                self.assertLess(abs(b - d), zero * abs(a))
                self.assertLess(abs(b + 2 * n * product * a), zero * abs(a))


class FlatInterfaceLimit(unittest.TestCase):
    def test_large_n_at_fixed_wavenumber_tends_to_prosperetti(self):
        # R = n / kappa, n -> inf: relative corrections O(1/n^2) (viscous_rod docstring), so
        # the error falls 4-fold per doubling of n (exponent 2); an O(1/n) error would give 1,
        # no convergence 0; 0.5 tells them apart. kappa = 10 is the benchmark's n / R.
        kappa = 10.0
        orders = (40, 80, 160)
        for nu in (0.05, 0.005):
            flat = [m for m in an.viscous_capillary_wave_modes(kappa, SIGMA, RHO, RHO, nu)
                    if m.imag > 0]
            self.assertEqual(len(flat), 1)
            errors = [float(abs(vr.viscous_rod_rate(n, SIGMA, RHO, nu, n / kappa) - flat[0]))
                      for n in orders]
            exponents = [math.log2(errors[i] / errors[i + 1]) for i in range(len(errors) - 1)]
            print(f"\nflat limit nu = {nu}: |s_rod - s_flat| = "
                  + ", ".join(f"{e:.3e}" for e in errors) + f" for n = {orders}; exponents "
                  + ", ".join(f"{p:.4f}" for p in exponents))
            for p in exponents:
                self.assertAlmostEqual(p, 2.0, delta=0.5)


class BenchmarkNumbers(unittest.TestCase):
    def test_oscillating_rod_modes(self):
        print()
        for nu in (0.05, 0.005):
            omega, gamma = vr.viscous_rod_mode(N, SIGMA, RHO, nu, RADIUS)
            s = vr.viscous_rod_rate(N, SIGMA, RHO, nu, RADIUS)
            # Floats are the rounded 30-digit root: within one ulp.
            self.assertLessEqual(abs(omega - s.imag), math.ulp(omega))
            self.assertLessEqual(abs(gamma + s.real), math.ulp(gamma))
            irrotational = an.drop_damping_rate_2d_irrotational(N, nu, RADIUS)
            print(f"n = {N}, R = {RADIUS}, nu = {nu}: omega = {omega:.6f}, period = "
                  f"{2 * math.pi / omega:.6f}, gamma = {gamma:.6f}, gamma / (2 n^2 nu / R^2)"
                  f" = {gamma / irrotational:.6f}")

    def test_rejects_modes_without_restoring_force(self):
        for n in (0, 1):
            with self.assertRaises(ValueError):
                vr.viscous_rod_mode(n, SIGMA, RHO, 0.05, RADIUS)


if __name__ == "__main__":
    unittest.main()
