// The variational surface tension on the static flat interface (docs/formulation.md §4.4 and §6.1): the
// short versions of the stored runs (reports/results/static_interface/variational_*). From the lattice
// without a background pressure it blows up at once (the flat-lattice analysis,
// flat_lattice_stability.py, gives the reason: interface rows gain energy by moving towards their own
// bulk); from the arrangement relaxed from rest, with p_b = 10 sigma/h, it stays static by the
// issue's criterion: KE at most 10 x its start at all times, no particle across the interface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "static_interface.hpp"

namespace sphst {
namespace {

using surface_tension_cases::StaticInterfaceConfig;
using surface_tension_cases::StaticInterfaceResult;

StaticInterfaceConfig variational(double background_pressure) {
  StaticInterfaceConfig c;
  c.kernel = KernelType::wendland_c2;
  c.model = SurfaceTensionModel::variational;
  c.pressure = "rho2";
  c.background_pressure = background_pressure;
  return c;
}

TEST(VariationalStaticInterface, TheLatticeBlowsUpWithoutABackgroundPressure) {
  StaticInterfaceConfig c = variational(0);
  c.t_end = 0.05;
  const StaticInterfaceResult r = run_static_interface(c);
  EXPECT_TRUE(r.blown_up) << "reached t = " << r.samples.back().t;
  EXPECT_LT(r.samples.back().t, 0.01);  // the stored runs: t = 0.001-0.002 for every kernel
}

TEST(VariationalStaticInterface, RelaxedStartStaysStaticWithABackgroundPressure) {
  StaticInterfaceConfig c = variational(10 / (1.5 * 0.01));  // 10 sigma/h, sigma = 1, h = 1.5 dx
  c.relax_time = 1;
  c.t_end = 0.5;
  const StaticInterfaceResult r = run_static_interface(c);
  ASSERT_FALSE(r.blown_up) << r.blow_up_reason;
  EXPECT_LE(r.max_log10_ke_growth(), 1.0);  // KE <= 10 x its start at every sample
  EXPECT_EQ(r.max_crossed(), 0);
  // The force is the exact gradient of E_s, so kinetic + compressional + surface energy holds to the
  // integrator's O(dt^2): VariationalSurfaceEnergy.TotalEnergyErrorIsSecondOrderInDt measures 4.6e-5 at
  // dt = 1e-4 from the violent lattice start, the relaxed state is gentler (the stored runs: 5e-6 to
  // t = 10 at the automatic dt, 1.8e-4); 1e-4 is that fixed-dt error's order, not a fit to this run.
  const auto total = [](const auto& s) { return s.kinetic + s.compressional + s.surface; };
  double worst = 0;
  for (const auto& s : r.samples) worst = std::max(worst, std::abs(total(s) - total(r.samples.front())));
  EXPECT_LE(worst, 1e-4 * total(r.samples.front()));
  std::printf("relaxed start: max dlog10 KE %+.3f, max |E - E0|/E0 %.2e, E_s(0) %.4f\n", r.max_log10_ke_growth(),
              worst / total(r.samples.front()), r.samples.front().surface);
}

}  // namespace
}  // namespace sphst
