// The flow physics' building blocks against analytic values: equations of state and their
// compressional energies, the time-step limits of docs/formulation.md §5, and summation density on
// a uniform lattice (equal to rho0 times the lattice sum S0 of the kernel).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flow_test_support.hpp"
#include "setup/make_particles.hpp"
#include "physics/equation_of_state.hpp"
#include "physics/time_step_limits.hpp"

namespace sphst {
namespace {

constexpr Real eps = std::numeric_limits<Real>::epsilon();

// Central difference of g at x with step d: error <= d^2/6 max|g'''| + eps |g| / d.
template <class G>
Real derivative(G g, Real x, Real d) {
  return (g(x + d) - g(x - d)) / (2 * d);
}

TEST(EquationOfState, PressureVanishesAtRho0AndItsSlopeIsCSquared) {
  const Real rho0 = 1000, c = 20;
  EXPECT_EQ(isothermal_pressure(rho0, rho0, c), 0.0);
  EXPECT_EQ(tait_pressure(rho0, rho0, c, 7), 0.0);
  EXPECT_EQ(isothermal_pressure(1010, rho0, c), c * c * 10);  // linear: exact
  // Tait: dp/drho at rho0 is c^2 (the sound speed is c at rest); d = 1e-3 rho0 gives a
  // truncation error d^2/6 p''' ~ 1e-6 c^2 (gamma = 7: p''' = c^2 (gamma-1)(gamma-2)/rho0^2).
  const Real slope = derivative([&](Real r) { return tait_pressure(r, rho0, c, 7); }, rho0, 1.0);
  EXPECT_NEAR(slope, c * c, 1e-5 * c * c);
  // gamma = 1 is the isothermal EOS.
  EXPECT_NEAR(tait_pressure(1013, rho0, c, 1), isothermal_pressure(1013, rho0, c), 1e-12 * c * c * 13);
}

// du/drho = p / rho^2 with u(rho0) = 0 (docs/formulation.md §2), checked by central differences
// (step 1e-4 rho0: truncation ~1e-8 relative, round-off ~eps |u| / 1e-4 ~ 1e-12 relative).
TEST(EquationOfState, CompressionalEnergyIsTheIntegralOfPOverRhoSquared) {
  const Real rho0 = 2, c = 15;
  for (Real gamma : {7.0, 1.4}) {
    EXPECT_EQ(tait_compressional_energy(rho0, rho0, c, gamma), 0.0);
    for (Real rho : {1.9, 2.0, 2.05, 2.3}) {
      const Real d = 1e-4 * rho0;
      const Real du = derivative([&](Real r) { return tait_compressional_energy(r, rho0, c, gamma); }, rho, d);
      EXPECT_NEAR(du, tait_pressure(rho, rho0, c, gamma) / (rho * rho), 1e-7 * c * c / rho0) << gamma << " " << rho;
    }
  }
  EXPECT_EQ(isothermal_compressional_energy(rho0, rho0, c), 0.0);
  for (Real rho : {1.9, 2.05, 2.3}) {
    const Real du = derivative([&](Real r) { return isothermal_compressional_energy(r, rho0, c); }, rho, 2e-4);
    EXPECT_NEAR(du, isothermal_pressure(rho, rho0, c) / (rho * rho), 1e-7 * c * c / rho0);
  }
}

// A background pressure p_b shifts p by p_b and u by p_b (1/rho0 - 1/rho), so du/drho = p/rho^2
// still holds for the shifted p (the same differences and tolerance as above, p_b = 3 c^2 rho0 adding
// at most p_b/rho^2 ~ 3 c^2/rho0 to the scale), and density() inverts pressure() (to a few u).
TEST(EquationOfState, BackgroundPressureKeepsEnergyAndInverse) {
  const Real rho0 = 2, c = 15;
  for (EosType type : {EosType::isothermal, EosType::tait}) {
    EquationOfState eos{type, {rho0}, {c}, {7.0}, 3 * c * c * rho0};
    EXPECT_EQ(eos.pressure(0, rho0), eos.background);
    EXPECT_EQ(eos.compressional_energy(0, rho0), 0.0);
    for (Real rho : {1.9, 2.05, 2.3}) {
      const Real du = derivative([&](Real r) { return eos.compressional_energy(0, r); }, rho, 2e-4);
      EXPECT_NEAR(du, eos.pressure(0, rho) / (rho * rho), 4e-7 * c * c / rho0) << static_cast<int>(type) << " " << rho;
      EXPECT_NEAR(eos.density(0, eos.pressure(0, rho)), rho, 1e-13 * rho);
    }
  }
}

// The numbers quoted in docs/formulation.md §5 for dx = 0.01, hdx 1.5, c = 20: sound limit 1.9e-4.
TEST(TimeStepLimits, FormulasOfSection5) {
  const Real h = 1.5 * 0.01;
  EXPECT_DOUBLE_EQ(sound_time_step_limit(h, 20, 0), 0.25 * h / 20);
  EXPECT_NEAR(sound_time_step_limit(h, 20, 0), 1.9e-4, 0.05e-4);
  EXPECT_DOUBLE_EQ(viscous_time_step_limit(h, 0.05), 0.125 * h * h / 0.05);
  EXPECT_DOUBLE_EQ(force_time_step_limit(h, 4.0), 0.25 * std::sqrt(h / 4.0));
  EXPECT_TRUE(std::isinf(viscous_time_step_limit(h, 0)));
  EXPECT_TRUE(std::isinf(force_time_step_limit(h, 0)));
  const std::array<TimeStepLimit, 3> limits{TimeStepLimit{"sound", 3e-4}, TimeStepLimit{"force", 1e-4}, TimeStepLimit{"viscous", 2e-4}};
  EXPECT_STREQ(smallest_limit(limits).name, "force");
}

// On a periodic square lattice every particle sees the same neighbourhood, so summation
// density is rho0 S0 with S0 = dx^d sum over lattice offsets of W (computed here directly from
// the kernel, independently of the neighbour search), to round-off (n_nb eps). S0 - 1 is the
// kernel's lattice error (see test_kernels' Poisson-summation check); it is printed per
// kernel and hdx.
struct LatticeSum {
  Real S0 = 0;        // dx^d sum over lattice offsets of W
  Index offsets = 0;  // how many offsets W reaches
};

template <class Shape, int Dim>
LatticeSum lattice_sum(const Kernel<Shape, Dim>& kernel, Real dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx));
  LatticeSum sum;
  std::array<int, Dim> i{};
  i.fill(-reach);
  while (true) {
    Vec<Dim> r;
    for (int k = 0; k < Dim; ++k) r[k] = i[k] * dx;
    sum.S0 += std::pow(dx, Dim) * kernel.W(r.norm());
    sum.offsets += kernel.W(r.norm()) > 0;
    int k = 0;
    while (k < Dim && ++i[k] > reach) i[k++] = -reach;
    if (k == Dim) break;
  }
  return sum;
}

template <int Dim, class Shape>
void check_lattice_density(Real hdx) {
  const Real dx = 0.05, L = 1.0;
  SceneConfig scene = test::box_scene(Dim, L, dx, Shape::type, hdx, true);
  scene.phases = {{"only", 3.0, 10.0, 0.0}};
  const Kernel<Shape, Dim> kernel(scene.h());
  const int n = static_cast<int>(std::lround(L / dx));
  const auto [S0, offsets] = lattice_sum(kernel, dx);
  Particles<Dim> p;
  Index count = 1;
  for (int k = 0; k < Dim; ++k) count *= n;
  p.resize(count);
  for (Index a = 0; a < count; ++a) {
    Index rest = a;
    for (int k = 0; k < Dim; ++k) {
      p.position[static_cast<std::size_t>(a)][k] = (static_cast<Real>(rest % n) + 0.5) * dx;
      rest /= n;
    }
    p.mass[static_cast<std::size_t>(a)] = 3.0 * std::pow(dx, Dim);
    p.id[static_cast<std::size_t>(a)] = a;
  }
  Simulation<Dim> sim(scene, std::move(p));
  for (const Real rho : sim.particles().density) ASSERT_NEAR(rho, 3.0 * S0, static_cast<Real>(offsets) * eps * 3.0 * S0);
  std::cout << Dim << "D " << kernel_name(Shape::type) << " hdx " << hdx << ": rho/rho0 - 1 = " << S0 - 1 << "\n";
}

TEST(SummationDensity, UniformLatticeGivesRho0TimesTheLatticeSum) {
  for (Real hdx : {1.0, 1.3, 1.5, 2.0}) {
    check_lattice_density<2, CubicSpline>(hdx);
    check_lattice_density<2, QuinticSpline>(hdx);
    check_lattice_density<2, WendlandC2>(hdx);
    check_lattice_density<2, WendlandC4>(hdx);
    // The truncated Gaussian jumps by sigma e^-9 at q = 3, where an integer hdx puts lattice
    // points exactly: rounding of the pair vector then decides whether they count (documented
    // in gaussian_truncated.hpp), so it is checked at the non-integer hdx only.
    if (hdx != std::floor(hdx)) check_lattice_density<2, GaussianTruncated>(hdx);
  }
  for (Real hdx : {1.3, 1.5}) {
    check_lattice_density<3, CubicSpline>(hdx);
    check_lattice_density<3, QuinticSpline>(hdx);
  }
}

// Across a density jump of 1:1000 on the same lattice, number-density summation (Hu & Adams
// 2006) gives every particle its own phase's rho0 S0, next to the interface too, to round-off:
// rho_a = m_a sum_b W_ab does not see the neighbours' masses. Mass summation does: a light
// particle a spacing from the interface sums heavy masses and is off by orders of magnitude
// (printed: the smearing the volume formulation removes).
TEST(SummationDensity, NumberDensityIsBlindToADensityJump) {
  SceneConfig scene = test::box_scene(2, 1.0, 0.05, KernelType::quintic, 1.5, true);
  scene.phases = {{"air", 1e-3, 10.0 * std::sqrt(1000.0), 0.0}, {"water", 1.0, 10.0, 0.0}};
  scene.regions = {test::band_region(0.25, 0.75)};
  const auto [S0, offsets] = lattice_sum(Kernel<QuinticSpline, 2>(scene.h()), scene.dx);
  Real worst_mass_form = 0;
  for (ParticleVolume volume : {ParticleVolume::inverse_number_density, ParticleVolume::mass_over_density}) {
    scene.physics.volume = volume;
    const Simulation<2> sim(scene, make_particles<2>(scene));
    const Particles<2>& p = sim.particles();
    for (std::size_t a = 0; a < static_cast<std::size_t>(p.owned); ++a) {
      const Real expected = scene.phases[static_cast<std::size_t>(p.phase[a])].rho0 * S0;
      if (volume == ParticleVolume::inverse_number_density)
        ASSERT_NEAR(p.density[a], expected, static_cast<Real>(offsets) * eps * expected) << "particle " << a;
      else
        worst_mass_form = std::max(worst_mass_form, std::abs(p.density[a] / expected - 1));
    }
  }
  std::cout << "mass summation at a 1:1000 jump: worst |rho / (rho0 S0) - 1| = " << worst_mass_form << "\n";
  EXPECT_GT(worst_mass_form, 1.0);  // the light side next to the interface: heavy masses dominate its sum
}

}  // namespace
}  // namespace sphst
