"""Analytic reference solutions for the sphst surface-tension benchmarks.

Every function states the source of its formula. Formulas and test cases are those of
docs/formulation.md (sections 6 and 7); "Lamb" is H. Lamb, Hydrodynamics,
6th ed., Cambridge University Press, 1932. SI-consistent units are assumed throughout;
angular frequencies are in rad per unit time and damping rates are amplitude rates
(amplitude ~ exp(-gamma t)).

Run with /usr/bin/python3 (it has numpy and scipy).
"""

import math

import numpy as np
from scipy.special import erfc, wofz


def laplace_pressure_jump(sigma, radius, dim):
    """Young-Laplace jump p_inside - p_outside of a circular rod (dim=2) or sphere (dim=3).

    sigma / R in 2D, 2 sigma / R in 3D (docs/formulation.md §7; Brackbill et al. 1992 use the
    2D value for their static cylinder).
    """
    if dim not in (2, 3):
        raise ValueError("dim must be 2 or 3")
    return (dim - 1) * sigma / radius


def drop_oscillation_omega_2d(n, sigma, rho_in, rho_out, radius):
    """Inviscid angular frequency of mode n of a 2D drop (circular rod) in another fluid.

    omega^2 = n (n^2 - 1) sigma / ((rho_in + rho_out) R^3) for planar modes cos(n theta):
    Rayleigh's liquid-cylinder result (Lamb 1932) with the outer fluid's inertia added, as
    in docs/formulation.md §7.
    """
    return math.sqrt(n * (n * n - 1) * sigma / ((rho_in + rho_out) * radius**3))


def drop_oscillation_period_2d(n, sigma, rho_in, rho_out, radius):
    """Period 2 pi / omega of mode n of a 2D drop (see drop_oscillation_omega_2d)."""
    return 2.0 * math.pi / drop_oscillation_omega_2d(n, sigma, rho_in, rho_out, radius)


def drop_oscillation_omega_3d(n, sigma, rho_in, rho_out, radius):
    """Inviscid angular frequency of mode n of a spherical drop in another fluid.

    omega^2 = n (n-1)(n+1)(n+2) sigma / ([(n+1) rho_in + n rho_out] R^3): Lamb 1932 §275;
    rho_out = 0 gives Rayleigh's free drop n (n-1)(n+2) sigma / (rho R^3).
    """
    numerator = n * (n - 1) * (n + 1) * (n + 2) * sigma
    return math.sqrt(numerator / (((n + 1) * rho_in + n * rho_out) * radius**3))


def drop_damping_rate_2d_irrotational(n, nu, radius):
    """Estimated amplitude damping rate 2 n^2 nu / R^2 of mode n of a 2D drop.

    An estimate, as docs/formulation.md §6.5 says: the viscous dissipation of the inviscid
    (irrotational) mode, for two fluids of equal density and equal kinematic viscosity nu
    inside and outside. Inside dissipates at 2 n (n-1) nu / R^2, outside at
    2 n (n+1) nu / R^2; equal densities give the two equal kinetic energies, hence the mean.
    It ignores the vortical boundary layer that the no-slip interface needs; on a flat
    two-fluid interface that layer gives a rate ~ sqrt(nu) which dominates for small nu
    (see prosperetti_amplitude), so treat this number as an order of magnitude.
    """
    return 2.0 * n * n * nu / radius**2


def drop_damping_rate_3d_lamb(n, nu, radius):
    """Amplitude damping rate (n-1)(2n+1) nu / R^2 of mode n of a drop in vacuum.

    Lamb 1932, viscous oscillations of a liquid globe (weak viscosity, no outer fluid;
    section number not checked here).
    """
    return (n - 1) * (2 * n + 1) * nu / radius**2


def capillary_wave_omega(k, sigma, rho_upper, rho_lower, g=0.0,
                         depth_upper=math.inf, depth_lower=math.inf):
    """Inviscid angular frequency of a capillary-gravity wave of wavenumber k on a flat interface.

    Two semi-infinite fluids (Lamb 1932; docs/formulation.md §7):
        omega^2 = (sigma k^3 + g k (rho_lower - rho_upper)) / (rho_lower + rho_upper).
    Fluid layers of finite depth between rigid lids (standard potential-flow result, as in
    Lamb 1932) replace each density by rho coth(k depth):
        omega^2 = (sigma k^3 + g k (rho_lower - rho_upper))
                  / (rho_lower coth(k h_lower) + rho_upper coth(k h_upper)).
    g is the gravity acceleration pointing from the upper to the lower fluid. Returns NaN
    when the interface is unstable (omega^2 < 0: heavy fluid on top, Rayleigh-Taylor).
    """
    restoring = sigma * k**3 + g * k * (rho_lower - rho_upper)
    inertia = rho_lower / math.tanh(k * depth_lower) + rho_upper / math.tanh(k * depth_upper)
    omega_squared = restoring / inertia
    return math.sqrt(omega_squared) if omega_squared >= 0.0 else math.nan


def prosperetti_quartic_coefficients(k, sigma, rho_upper, rho_lower, nu):
    """Coefficients (highest power first) of Prosperetti's quartic in z (Prosperetti 1981).

    z^4 - 4 beta eps z^3 + 2 (1 - 6 beta) eps^2 z^2 + 4 (1 - 3 beta) eps^3 z
        + (1 - 4 beta) eps^4 + omega0^2 = 0,
    eps = sqrt(nu k^2), beta = rho_l rho_u / (rho_l + rho_u)^2,
    omega0^2 = sigma k^3 / (rho_l + rho_u).
    With s the Laplace variable, Q(-sqrt(s + nu k^2)) = 0 (principal root) is the
    normal-mode dispersion relation of the interface; see prosperetti_amplitude and
    viscous_capillary_wave_modes.
    """
    beta = rho_lower * rho_upper / (rho_lower + rho_upper) ** 2
    eps = math.sqrt(nu) * k
    omega0_squared = sigma * k**3 / (rho_lower + rho_upper)
    return [1.0,
            -4.0 * beta * eps,
            2.0 * (1.0 - 6.0 * beta) * eps**2,
            4.0 * (1.0 - 3.0 * beta) * eps**3,
            (1.0 - 4.0 * beta) * eps**4 + omega0_squared]


def viscous_capillary_wave_modes(k, sigma, rho_upper, rho_lower, nu):
    """Complex rates s (amplitude ~ exp(s t)) of the normal modes of a viscous capillary wave.

    Two infinitely deep fluids of equal kinematic viscosity nu (Prosperetti 1981): the roots
    z_i of the quartic with Re z_i < 0 satisfy Q(-sqrt(s + nu k^2)) = 0 with the principal
    root, so s_i = z_i^2 - nu k^2. Damping rate -Re s, angular frequency |Im s|. Below
    critical damping there is one complex-conjugate pair; overdamped waves give real s.
    """
    z = np.roots(prosperetti_quartic_coefficients(k, sigma, rho_upper, rho_lower, nu))
    return np.array([zi * zi - nu * k * k for zi in z if zi.real < 0.0])


def _exp_erfc(z, t, eps_squared):
    """exp((z^2 - eps^2) t) erfc(z sqrt(t)) for complex z, without overflow.

    erfc(x) = exp(-x^2) w(i x), w = scipy.special.wofz (Faddeeva function), so
    exp(z^2 t) erfc(z sqrt t) = w(i z sqrt t). For Re z < 0, w(x) = 2 exp(-x^2) - w(-x) is
    used so that the growing exp(z^2 t) is combined with exp(-eps^2 t) before evaluation.
    """
    x = 1j * z * np.sqrt(t)
    damping = np.exp(-eps_squared * t)
    if z.real >= 0.0:
        return damping * wofz(x)
    return 2.0 * np.exp((z * z - eps_squared) * t) - damping * wofz(-x)


def prosperetti_amplitude(t, a0, k, sigma, rho_upper, rho_lower, nu):
    """Amplitude a(t) of a small capillary wave between two viscous fluids, released from rest.

    Source: A. Prosperetti, "Motion of two superposed viscous fluids", Phys. Fluids 24 (1981)
    1217-1223, the closed-form initial-value solution for fluids of EQUAL kinematic
    viscosity nu (the form Denner, Phys. Rev. E 94 (2016) 023110, uses as reference). The
    equation numbers could not be checked against the paper here, so none are quoted.
    Interface y = a(t) cos(kx), a(0) = a0, da/dt(0) = 0, no gravity, both fluids infinitely
    deep, linear theory (k a0 << 1):

        a(t)/a0 = 4 (1 - 4 beta) eps^4 / (8 (1 - 4 beta) eps^4 + omega0^2) erfc(eps sqrt t)
                  + sum_{i=1..4} z_i / Z_i * omega0^2 / (z_i^2 - eps^2)
                                 * exp((z_i^2 - eps^2) t) erfc(z_i sqrt t),

    eps^2 = nu k^2, beta = rho_l rho_u / (rho_l + rho_u)^2,
    omega0^2 = sigma k^3 / (rho_l + rho_u), z_i the four roots of the quartic Q of
    prosperetti_quartic_coefficients, and Z_i = prod_{j != i} (z_j - z_i).

    It is the exact inverse of the Laplace transform
        a^(s) = (a0 / s) [1 - omega0^2 / Q(-sqrt(s + nu k^2))],  Q the quartic,
    which follows from the linearised Navier-Stokes equations with continuity of velocity
    and of both stress components at the interface (derived again for this module by
    solving the five interface conditions symbolically; the test file solves them
    numerically and inverts the transform). The partial fractions in
    y = sqrt(s + nu k^2) give the coefficients above, the erfc(eps sqrt t) term coming from
    the pole s = 0. The equal-viscosity restriction matters: with nu_upper != nu_lower the
    transform involves two square roots sqrt(s + nu_u k^2), sqrt(s + nu_l k^2) and no
    longer inverts to this finite sum; do not use it there. rho_upper = 0 gives a free
    surface (one fluid). Repeated roots (exactly critical damping) make Z_i vanish;
    the formula is then singular and those parameters must be avoided.

    t may be a scalar or an array (t >= 0); returns a real array like t.
    """
    t = np.asarray(t, dtype=float)
    eps_squared = nu * k * k
    omega0_squared = sigma * k**3 / (rho_lower + rho_upper)
    beta = rho_lower * rho_upper / (rho_lower + rho_upper) ** 2
    z = np.roots(prosperetti_quartic_coefficients(k, sigma, rho_upper, rho_lower, nu))

    b4 = (1.0 - 4.0 * beta) * eps_squared**2
    amplitude = 4.0 * b4 / (8.0 * b4 + omega0_squared) * erfc(np.sqrt(eps_squared * t))
    for i, zi in enumerate(z):
        big_z = np.prod([zj - zi for j, zj in enumerate(z) if j != i])
        weight = zi / big_z * omega0_squared / (zi * zi - eps_squared)
        amplitude = amplitude + (weight * _exp_erfc(zi, t, eps_squared)).real
    return a0 * amplitude


def taylor_green_velocity(x, y, t, amplitude, k, nu):
    """Velocity (u, v) of the 2D Taylor-Green vortex, an exact Navier-Stokes solution.

    u = U sin(kx) cos(ky) e^(-2 nu k^2 t), v = -U cos(kx) sin(ky) e^(-2 nu k^2 t)
    (G. I. Taylor, Phil. Mag. 46 (1923) 671-674; named after Taylor & Green 1937).
    """
    decay = np.exp(-taylor_green_decay_rate(nu, k) * t)
    return (amplitude * np.sin(k * x) * np.cos(k * y) * decay,
            -amplitude * np.cos(k * x) * np.sin(k * y) * decay)


def taylor_green_pressure(x, y, t, amplitude, k, nu, rho):
    """Pressure of the 2D Taylor-Green vortex of taylor_green_velocity (up to a constant).

    p = (rho U^2 / 4) (cos(2kx) + cos(2ky)) e^(-4 nu k^2 t): it balances the advection
    term, so the velocity decays by viscosity alone.
    """
    decay = np.exp(-2.0 * taylor_green_decay_rate(nu, k) * t)
    return 0.25 * rho * amplitude**2 * (np.cos(2 * k * x) + np.cos(2 * k * y)) * decay


def taylor_green_decay_rate(nu, k):
    """Velocity-amplitude decay rate 2 nu k^2 of the 2D Taylor-Green vortex.

    For u = U sin(kx) cos(ky), v = -U cos(kx) sin(ky) (taylor_green_velocity), the
    Laplacian of each component is -2 k^2 times it, so |v| ~ exp(-2 nu k^2 t) and the
    kinetic energy ~ exp(-4 nu k^2 t) (twice this rate).
    """
    return 2.0 * nu * k * k
