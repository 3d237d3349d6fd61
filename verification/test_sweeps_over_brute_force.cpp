// The flow sweeps and the surface-tension models are templates over the neighbour search: run
// over test::BruteForceNeighbours (every pair within the support, by brute force, in index
// order) they agree with the run over the simulation's NeighbourList to the round-off of a sum
// taken in another order. The pair terms are bitwise the same (the same pair vectors,
// neighbours/neighbour_list.hpp; the list's candidates beyond a kernel's support add exact
// zeros), so a sum of N terms differs by at most 2 gamma_N sum |terms| (Higham §3.1, as in
// test_interface_stages.cpp), with sum |terms| summed here over the brute-force pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <vector>

#include "flow_test_support.hpp"
#include "interface_test_support.hpp"
#include "physics/fluid_model_impl.hpp"
#include "setup/make_particles.hpp"
#include "surface_tension/csf_morris2000.hpp"
#include "surface_tension/singularity_free_morris2000.hpp"
#include "surface_tension/stress_lafaurie1994.hpp"

namespace sphst {
namespace {

using test::gamma;

// A heavy band in a periodic box with random velocities (speed 1, Mach 0.1), Morris viscosity,
// continuity density and surface tension of `model` with the curvature stage at hdx_curvature.
SceneConfig band_scene(SurfaceTensionModel model, Real hdx_curvature) {
  SceneConfig scene = test::box_scene(2, 0.5, 0.02, KernelType::quintic, 1.3, true);  // 25 x 25
  scene.regions = {test::band_region(0.15, 0.35)};
  scene.phases[0].mu = 0.01;
  scene.phases[1].mu = 0.02;
  scene.physics.viscosity = ViscosityModel::morris;
  scene.physics.density = DensityForm::continuity;
  scene.physics.surface_tension = {model, 1.0, true};
  scene.interface.hdx_normal = 1.3;
  scene.interface.hdx_curvature = hdx_curvature;
  scene.initial_velocity = {InitialVelocityConfig::Type::random, 1.0, 5};
  return scene;
}

// |x| componentwise.
Vec<2> abs(const Vec<2>& x) { return x.cwiseAbs(); }

TEST(SweepsOverBruteForce, ForceSweepAgreesWithTheNeighbourList) {
  const SceneConfig scene = band_scene(SurfaceTensionModel::csf, 1.3);
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Particles<2>& p = sim.particles();
  const test::BruteForceNeighbours<2> brute{make_domain<2>(scene), sim.model().support()};
  const std::vector<Real> mu{scene.phases[0].mu, scene.phases[1].mu}, c{scene.phases[0].c, scene.phases[1].c};
  const fluid_detail::ForceInputs<2> in{p, p.pressure, mu, c, scene.h(), 0, false};
  const Kernel<QuinticSpline, 2> kernel(scene.h());
  Rates<2> fast, slow;
  for (Rates<2>* r : {&fast, &slow}) {
    r->acceleration.assign(static_cast<std::size_t>(p.size()), Vec<2>::Zero());
    r->density_rate.assign(static_cast<std::size_t>(p.size()), 0);
    r->viscous_acceleration.assign(static_cast<std::size_t>(p.size()), Vec<2>::Zero());
  }
  using fluid_detail::force_sweep;
  force_sweep<PressureForm::symmetric, ViscosityModel::morris, true>(kernel, sim.neighbours(), in, fast);
  force_sweep<PressureForm::symmetric, ViscosityModel::morris, true>(kernel, brute, in, slow);
  const Real eta2 = 0.01 * scene.h() * scene.h();
  Index compared = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    // The sweep adds two terms per neighbour to the acceleration, one to the density rate.
    Vec<2> acc_terms = Vec<2>::Zero();
    Real drho_terms = 0;
    Index n = 0;
    brute.for_each_neighbour(a, std::span<const Vec<2>>(p.position), [&](Index b, const Vec<2>& r_ab, Real r2) {
      if (b == a) return;
      const auto sb = static_cast<std::size_t>(b);
      const Vec<2> grad_W = kernel.grad(r_ab, std::sqrt(r2));
      const Vec<2> v_ab = p.velocity[sa] - p.velocity[sb];
      const Real mu_a = mu[static_cast<std::size_t>(p.phase[sa])], mu_b = mu[static_cast<std::size_t>(p.phase[sb])];
      acc_terms += abs(symmetric_pressure_term<2>(p.mass[sb], p.pressure[sa], p.pressure[sb], p.density[sa], p.density[sb], grad_W)) +
                   abs(morris_viscosity_term<2>(p.mass[sb], mu_a, mu_b, p.density[sa], p.density[sb], r_ab, r2, grad_W, v_ab, eta2));
      drho_terms += std::abs(continuity_term<2>(p.mass[sb], v_ab, grad_W));
      ++n;
    });
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(slow.acceleration[sa][k], fast.acceleration[sa][k], 2 * gamma(2 * n) * acc_terms[k]) << "particle " << a;
    EXPECT_NEAR(slow.density_rate[sa], fast.density_rate[sa], 2 * gamma(n) * drho_terms) << "particle " << a;
    compared += fast.acceleration[sa] != slow.acceleration[sa];
  }
  std::printf("force sweep: %lld of %lld accelerations differ in the last bits\n", static_cast<long long>(compared),
              static_cast<long long>(p.owned));
}

// Each registered model's acceleration over the two searches, from the simulation's geometry.
// The stress model's pair sum bounds as the force sweep's; the singularity-free model scales its
// sum grad kappa by s = -sigma c~ / rho (one rounding each: |fl(s x) - fl(s y)| <= |s| |x - y| +
// u (|s x| + |s y|) to first order); CSF has no pair loop and agrees exactly.
template <class Model>
void check_model(SurfaceTensionModel model, Real hdx_curvature, Model&& add_acceleration) {
  SCOPED_TRACE("hdx_curvature " + std::to_string(hdx_curvature));
  const SceneConfig scene = band_scene(model, hdx_curvature);
  Simulation<2> sim(scene, make_particles<2>(scene));
  const Particles<2>& p = sim.particles();
  const InterfaceFields<2>& g = sim.rates().interface;
  const test::BruteForceNeighbours<2> brute{make_domain<2>(scene), sim.model().support()};
  const Real sigma = scene.physics.surface_tension.sigma;
  std::vector<Vec<2>> fast(static_cast<std::size_t>(p.size()), Vec<2>::Zero()), slow = fast;
  const EvaluationContext& context = sim.model().context();
  add_acceleration(SurfaceTensionInputs<2>{p, sim.neighbours(), g, scene, context, sigma}, std::span<Vec<2>>(fast));
  add_acceleration(SurfaceTensionInputs<2, test::BruteForceNeighbours<2>>{p, brute, g, scene, context, sigma},
                   std::span<Vec<2>>(slow));
  const Kernel<QuinticSpline, 2> kernel(context.curvature.h);
  Real offset = 0;
  for (Index a = 0; a < p.owned; ++a) offset = std::max(offset, g.normal_magnitude[static_cast<std::size_t>(a)]);
  constexpr Real u = test::unit_roundoff;
  Index nonzero = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    Vec<2> terms = Vec<2>::Zero();
    Index n = 0;
    brute.for_each_neighbour(a, std::span<const Vec<2>>(p.position), [&](Index b, const Vec<2>& r_ab, Real r2) {
      const auto sb = static_cast<std::size_t>(b);
      const Vec<2> grad_W = kernel.grad(r_ab, std::sqrt(r2));
      if (model == SurfaceTensionModel::stress && b != a) {
        const auto S = [&](std::size_t s) {
          return capillary_stress_times<2>(g.normal_magnitude[s], g.unit_normal[s], g.reliable[s] != 0, offset, grad_W);
        };
        terms += abs(stress_term<2>(sigma, p.mass[sb], S(sa), S(sb), p.density[sa], p.density[sb]));
      }
      if (model == SurfaceTensionModel::singularity_free)
        terms += abs(difference_gradient_term<2>(g.volume[sb], g.kappa[sa], g.kappa[sb], grad_W));
      ++n;
    });
    Vec<2> bound = 2 * gamma(n) * terms;
    if (model == SurfaceTensionModel::singularity_free)
      bound = std::abs(sigma * g.color_smoothed[sa] / p.density[sa]) * bound + u * (abs(fast[sa]) + abs(slow[sa]));
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(slow[sa][k], fast[sa][k], bound[k]) << "particle " << a;
    nonzero += fast[sa] != Vec<2>::Zero();
  }
  EXPECT_GT(nonzero, 0);
}

TEST(SweepsOverBruteForce, SurfaceTensionModelsAgreeWithTheNeighbourList) {
  for (Real hdx_curvature : {1.3, 1.5}) {  // the flow's h (the list's kernel table) and another
    check_model(SurfaceTensionModel::csf, hdx_curvature,
                [](const auto& in, std::span<Vec<2>> acc) { add_csf_acceleration(in, acc); });
    check_model(SurfaceTensionModel::stress, hdx_curvature,
                [](const auto& in, std::span<Vec<2>> acc) { add_stress_acceleration(in, acc); });
    check_model(SurfaceTensionModel::singularity_free, hdx_curvature,
                [](const auto& in, std::span<Vec<2>> acc) { add_singularity_free_acceleration(in, acc); });
  }
}

}  // namespace
}  // namespace sphst
