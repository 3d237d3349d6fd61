// The capillary wave (verification/cases/capillary_wave/, docs/formulation.md §6.6): the interface-wave
// displacement of the initial lattice (solver/setup/interface_wave_displacement.hpp) against
// finite differences, the particles it makes (interface position, uniform summation density),
// the amplitude measure on particle sets whose answer is known, the reference table's reader, and
// the short gate against Prosperetti (1981).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include "capillary_wave_case.hpp"
#include "gate_bounds.hpp"
#include "run/simulation.hpp"
#include "setup/interface_wave_displacement.hpp"
#include "setup/make_particles.hpp"

namespace sphst::capillary_wave {
namespace {

constexpr Real a = 0.01, lambda = 1.0, extent = 0.5;  // the scene's wave
const Real k = 2 * std::numbers::pi / lambda;

// grad xi by central differences of step e at (x, s): [[dxa/dx, dxa/ds], [dxn/dx, dxn/ds]].
std::array<Real, 4> fd_gradient(Real x, Real s, Real e) {
  const auto at = [](Real x, Real s) { return interface_wave_displacement(a, lambda, extent, x, s); };
  const WaveDisplacement xp = at(x + e, s), xm = at(x - e, s), sp = at(x, s + e), sm = at(x, s - e);
  return {(xp.along - xm.along) / (2 * e), (sp.along - sm.along) / (2 * e), (xp.normal - xm.normal) / (2 * e),
          (sp.normal - sm.normal) / (2 * e)};
}

// Points off the planes s = 0 and |s| = extent, where the third derivative jumps.
std::vector<std::array<Real, 2>> sample_points() {
  std::vector<std::array<Real, 2>> points;
  for (Real x : {0.03, 0.21, 0.5, 0.77})
    for (Real s : {-0.45, -0.2, -0.013, 0.004, 0.1, 0.33, 0.49}) points.push_back({x, s});
  return points;
}

// Central differences of step e = 1e-5: truncation |xi'''| e^2 / 6 <= a (k + 6/d)^3 e^2 / 6 ~ 2e-10
// (each derivative of xi brings at most k or 6/d... ), round-off eps |xi| / e ~ 2e-13: the
// divergence, exactly 0, is below 1e-8 (the gradient's entries are up to a k = 0.063).
TEST(InterfaceWave, DisplacementIsDivergenceFree) {
  for (const auto& [x, s] : sample_points()) {
    const auto g = fd_gradient(x, s, 1e-5);
    EXPECT_LT(std::abs(g[0] + g[3]), 1e-8) << "x " << x << " s " << s;
  }
}

// The analytic Jacobian det(I + grad xi) against the determinant of the finite-difference
// gradient (the same 1e-8 bound on each entry; det is bilinear in entries of size < 0.1).
TEST(InterfaceWave, JacobianIsTheDeterminantOfTheDeformationGradient) {
  for (const auto& [x, s] : sample_points()) {
    const auto g = fd_gradient(x, s, 1e-5);
    const Real fd = (1 + g[0]) * (1 + g[3]) - g[1] * g[2];
    EXPECT_NEAR(interface_wave_displacement(a, lambda, extent, x, s).jacobian, fd, 1e-8) << "x " << x << " s " << s;
  }
}

// The interface's points move straight along the normal by a sin(kx) (their along-component is
// a/k cos(kx) df/ds = 0 at s = 0), the two sides meet (no slip, no gap: the field is continuous),
// and nothing beyond the extent moves.
TEST(InterfaceWave, InterfaceBecomesLevelPlusASineAndTheFieldIsContinuous) {
  for (Real x = 0; x < 1; x += 0.0625) {
    const WaveDisplacement on = interface_wave_displacement(a, lambda, extent, x, 0);
    EXPECT_EQ(on.along, 0.0);
    EXPECT_NEAR(on.normal, a * std::sin(k * x), 1e-17);
    const WaveDisplacement above = interface_wave_displacement(a, lambda, extent, x, 1e-9),
                           below = interface_wave_displacement(a, lambda, extent, x, -1e-9);
    // |d xi/ds| <= max(a/k 6/d^2, 1.5 a/d) = 0.038: points 2e-9 apart move within 8e-11 of each other.
    EXPECT_NEAR(above.along, below.along, 1e-10);
    EXPECT_NEAR(above.normal, below.normal, 1e-10);
    const WaveDisplacement far = interface_wave_displacement(a, lambda, extent, x, 0.5);
    EXPECT_EQ(far.along, 0.0);
    EXPECT_EQ(far.normal, 0.0);
    EXPECT_EQ(far.jacobian, 1.0);
  }
}

CapillaryWaveConfig config_at(int resolution) {
  CapillaryWaveConfig c;
  c.resolution = resolution;
  return c;
}

TEST(InterfaceWave, SceneKeysAreChecked) {
  const auto fails = [](const std::string& set, const std::string& key) {
    CapillaryWaveConfig c = config_at(32);
    c.overrides = {set};
    try {
      capillary_wave_scene(c);
      ADD_FAILURE() << set << ": expected SceneError";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.key(), key) << set << ": " << e.reason();
    }
  };
  fails("particles.interface_wave.wavelength=0.3", "particles.interface_wave.wavelength");  // 1 / 0.3 waves
  fails("particles.interface_wave.wavelength=-1", "particles.interface_wave.wavelength");
  fails("particles.interface_wave.along_axis=1", "particles.interface_wave.along_axis");
  fails("particles.interface_wave.normal_axis=2", "particles.interface_wave.normal_axis");
  fails("particles.interface_wave.amplitude=0.2", "particles.interface_wave.amplitude");  // gradient bound 3.2
  fails("particles.interface_wave.extent=1.5", "particles.interface_wave.extent");
  fails("particles.interface_wave.level=2.5", "particles.interface_wave.level");
  fails("particles.interface_wave.levle=1", "particles.interface_wave.levle");  // unknown key
}

Real max_density_deviation(const SceneConfig& scene, Particles<2> particles, Real reference) {
  const Simulation<2> sim(scene, std::move(particles));
  Real worst = 0;
  for (Index i = 0; i < sim.particles().owned; ++i)
    worst = std::max(worst, std::abs(sim.particles().density[static_cast<std::size_t>(i)] - reference));
  return worst;
}

// After make_particles the summation density of the scene with the wave is that of the flat
// lattice to within 2 e0, e0 = |rho_flat - rho0| the flat lattice's own kernel-sum error (1.6e-4
// at 32 per wavelength, quintic hdx 1.5): with m = rho0 dx^2 J the sum is the lattice rule of
// rho0 int W(x - X(xi)) J dxi = rho0, and a smooth strain of a few % (a k = 0.063, 6 a/(k d^2) =
// 0.038) changes the rule's aliasing error by at most its own size (measured: 0.77 e0). Without the
// mass scaling it is off by 1/J - 1, up to a^2 6/d^2 = 2.4e-3 (kernel-smoothed: 2.0e-3 measured;
// c^2 times that, 0.2, is half the capillary pressure a k^2 sigma = 0.39): more than 5 times the bound.
TEST(InterfaceWave, SummationDensityStaysUniform) {
  CapillaryWaveConfig c = config_at(32);
  const SceneConfig wave_scene = capillary_wave_scene(c);
  c.overrides = {"particles.interface_wave.amplitude=0"};
  const SceneConfig flat_scene = capillary_wave_scene(c);
  const Simulation<2> flat(flat_scene, make_particles<2>(flat_scene));
  const Real rho_flat = flat.particles().density[0];
  const Particles<2> waved = make_particles<2>(wave_scene);
  Particles<2> unscaled = waved;
  for (auto& m : unscaled.mass) m = std::pow(wave_scene.dx, 2);
  const Real scaled_error = max_density_deviation(wave_scene, waved, rho_flat),
             unscaled_error = max_density_deviation(wave_scene, unscaled, rho_flat);
  std::printf("flat lattice rho %.8f; max |rho - rho_flat| with the mass scaling %.3e, without %.3e\n", rho_flat,
              scaled_error, unscaled_error);
  const Real bound = 2 * std::abs(rho_flat - 1.0);
  EXPECT_LT(scaled_error, bound);
  EXPECT_GT(unscaled_error, 5 * bound);
}
// The amplitude measure at t = 0 against a0. The particles are the lattice rule on the band's
// cells mapped by the wave (the band edges and the level are cell faces): the exact integral
// (2/L) int sin(kX) J dxi over the band is a0 (the interface is exactly level + a0 sin kx), the
// x-direction is periodic (spectrally exact), and across s the integrand is smooth between
// s = -d, 0 (cell faces), so the error is the midpoint rule's (dx^2/24) [d/ds (sin(kX) J)] at
// them, |d/ds sin(kX)| <= k (a/k) 6/d^2: relative (2/L)(dx^2/24) 2 (6/d^2) L/2 / 1 = dx^2 / (2 d^2)
// = 2 dx^2. Measured: 8.2e-4 (32 per wavelength, bound 2.0e-3) and 8.7e-5 (64, bound 4.9e-4).
TEST(CapillaryWave, InitialAmplitudeIsA0) {
  for (int n : {32, 64}) {
    const SceneConfig scene = capillary_wave_scene(config_at(n));
    const Simulation<2> sim(scene, make_particles<2>(scene));
    const Real measured = wave_amplitude(sim.particles(), *scene.interface_wave, 1.0, 1);
    std::printf("n %d: a(0)/a0 - 1 = %.3e\n", n, measured / a - 1);
    const Real dx = 1.0 / n;
    EXPECT_LT(std::abs(measured / a - 1), dx * dx / (2 * extent * extent)) << n << " per wavelength";
  }
}

// The amplitude of a known particle set: a flat band of phase 1 (sum of sin(k x_i) over a whole
// number of wavelengths is 0 exactly) and a top row of volumes dx (dx + a sin(k x_i)), whose
// mode is (2/L) sum dx a sin^2(k x_i) = a exactly (discrete orthogonality, N >= 3 per
// wavelength); phase-0 particles and particles past `owned` (ghosts) are not counted.
TEST(CapillaryWave, AmplitudeOfAKnownParticleSet) {
  const int n = 16, rows = 5;
  const Real dx = 1.0 / n;
  Particles<2> p;
  p.resize(n * (rows + 2) + 3);
  std::size_t b = 0;
  for (int j = 0; j <= rows + 1; ++j)
    for (int i = 0; i < n; ++i, ++b) {
      const Real x = (i + 0.5) * dx;
      p.position[b] = Vec<2>(x, (j + 0.5) * dx);
      p.phase[b] = j == rows + 1 ? 0 : 1;
      p.density[b] = 2.0;
      const Real volume = j == rows ? dx * (dx + a * std::sin(k * x)) : dx * dx * (j == rows + 1 ? 3.7 : 1.0);
      p.mass[b] = 2.0 * volume;
    }
  p.owned = static_cast<Index>(b);
  for (; b < p.position.size(); ++b) p.position[b] = Vec<2>(0.25, 0.1), p.phase[b] = 1, p.mass[b] = 1, p.density[b] = 1;
  InterfaceWaveConfig wave;
  wave.wavelength = lambda;
  EXPECT_NEAR(wave_amplitude(p, wave, 1.0, 1), a, 1e-15);
}

// The table reader: a(0) = a0, the interpolation between rows (linear: within 1.5e-5 of the
// smooth curve), the parameters check, and the first trough of a sampled cosine: the parabola
// through three samples 0.01 apart puts it within omega^2 dt^2 / 24 of pi / omega in value.
TEST(CapillaryWave, ReferenceTableAndFirstTrough) {
  const ProsperettiTable table(ProsperettiTable::default_file());
  EXPECT_EQ(table.amplitude(0), 1.0);
  EXPECT_NEAR(table.amplitude(0.0005), 0.5 * (table.amplitude(0) + table.amplitude(0.001)), 1e-15);
  EXPECT_NO_THROW(table.check_parameters(1.0, std::sqrt(1.0 / 3000), k, a));
  EXPECT_THROW(table.check_parameters(2.0, std::sqrt(1.0 / 3000), k, a), std::invalid_argument);
  EXPECT_THROW(table.amplitude(table.t_end() + 0.1), std::out_of_range);
  const double omega = 11.14;
  std::vector<double> t, y;
  for (int i = 0; i <= 100; ++i) t.push_back(0.013 * i), y.push_back(std::cos(omega * t.back()));
  const auto trough = first_minimum(t, y);
  ASSERT_TRUE(trough);
  EXPECT_NEAR(trough->t, std::numbers::pi / omega, 1e-3);
  EXPECT_NEAR(trough->value, -1.0, omega * omega * 0.013 * 0.013 * omega * omega * 0.013 * 0.013 / 24);
  EXPECT_FALSE(first_minimum({0, 1, 2}, {1, 0.5, 0.2}));
}

// The gate: CSF at 32 per wavelength to t = 0.6 (about one inviscid period), the rms of
// (a - a_Prosperetti) / a0 over the samples within the bound stored in gates.csv (written by
// reports/gate_baselines.py from this configuration: the rms at that commit plus 3 times its
// uncertainty, the box's own error and the amplitude measure's at t = 0 in it; lower bound 0, an
// rms). The study shows the 32 error is discretisation (it falls at order 1.4 to 64 per wavelength),
// mostly a period 8 % long.
// Faults it must catch, planted: sigma doubled and halved (the reference kept at the scene's sigma:
// the force is wrong, not the scene), and the viscous term dropped (viscosity "none": the wave
// then decays only numerically, while Prosperetti's decays by e^(-2 nu k^2 t)).
const std::filesystem::path gates_file = std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/capillary_wave/gates.csv";

CapillaryWaveConfig gate_config(std::vector<std::string> overrides = {}) {
  CapillaryWaveConfig c = config_at(32);
  c.t_end = 0.6;
  c.overrides = std::move(overrides);
  return c;
}

// The rms error of a run against the reference of the scene's own sigma and nu (1, sqrt(1/3000)).
double gate_rms(const CapillaryWaveConfig& c) {
  CapillaryWaveResult r = run_capillary_wave(c);
  EXPECT_FALSE(r.blown_up) << c.label() << ": " << r.blow_up_reason;
  r.sigma = 1.0, r.nu = std::sqrt(1.0 / 3000);  // a planted fault is the solver's: compare with the scene's reference
  return rms_amplitude_error(r, ProsperettiTable(ProsperettiTable::default_file()));
}

TEST(CapillaryWave, GateAmplitudeFollowsProsperettiAt32PerWavelength) {
  const cases::GateBound bound = cases::gate_bound(gates_file, "amplitude_rms", "csf");
  const double rms = gate_rms(gate_config());
  std::printf("rms (a - a_ref)/a0 = %.4f, bound [%g, %g] (baseline at %s)\n", rms, bound.lower, bound.upper,
              bound.commit.c_str());
  EXPECT_TRUE(bound.error_holds(rms)) << rms;
}

TEST(CapillaryWave, GateCatchesAWrongSigmaAndADroppedViscosity) {
  const cases::GateBound bound = cases::gate_bound(gates_file, "amplitude_rms", "csf");
  const std::vector<std::vector<std::string>> faults = {
      {"physics.surface_tension.sigma=2"},
      {"physics.surface_tension.sigma=0.5"},
      {"physics.viscosity=\"none\"", "phase.0.mu=0", "phase.1.mu=0"}};
  for (const auto& fault : faults) {
    const double rms = gate_rms(gate_config(fault));
    std::printf("%s: rms %.4f\n", fault[0].c_str(), rms);
    EXPECT_FALSE(bound.error_holds(rms)) << fault[0] << ": rms " << rms;
  }
}

}  // namespace
}  // namespace sphst::capillary_wave
