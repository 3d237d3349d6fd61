// The study's exact interfaces and particle arrangements (verification/cases/geometry/), which the
// geometry gates rely on: closest points against a brute-force search along the curve, the
// sign conventions of normal, distance and curvature, and the ring arrangement's volumes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "exact_interfaces.hpp"
#include "particle_arrangements.hpp"

namespace sphst {
namespace {

constexpr Real pi = std::numbers::pi;

// Sine band: the distance d of a point to the nearest of the curves y0 + A sin(2 pi t) (and their
// periodic images), sampled every dt = 4e-5 in t: the nearest sample lies within dt/2 of the
// foot, at most ds = dt/2 sqrt(1 + f'^2) along the curve, and the distance grows from the foot as
// d + (1 - k d) s^2 / (2 d) (k the curvature, signed towards the point, |k| <= 4 pi^2 A), so the
// sampled minimum exceeds d by at most dt^2 (1 + (2 pi A)^2) (1 + 4 pi^2 A d) / (8 d), and never
// falls below it. The side (inside = between the curves) is the vertical order. Checked for points
// within 0.2 of an interface, where the closest point is unique.
TEST(ExactInterfaces, SineBandClosestPointsMatchABruteForceSearch) {
  const auto sine = study::sine_band(0.05);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<Real> uniform(0, 1);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec<2> x(uniform(rng), uniform(rng));
    Real best = std::numeric_limits<Real>::infinity();
    for (Real y0 : {-0.75, -0.25, 0.25, 0.75, 1.25, 1.75})
      for (Real t = x[0] - 0.25; t <= x[0] + 0.25; t += 4e-5)
        best = std::min(best, std::hypot(t - x[0], y0 + 0.05 * std::sin(2 * pi * t) - x[1]));
    if (best > 0.2) continue;
    const study::InterfacePoint<2> p = sine->closest(x);
    const Real d = std::abs(p.distance), dt = 4e-5, slope2 = std::pow(2 * pi * 0.05, 2);
    EXPECT_GE(best, d - 1e-15) << x.transpose();
    EXPECT_LE(best - d, dt * dt * (1 + slope2) * (1 + 4 * pi * pi * 0.05 * d) / (8 * d) + 1e-15) << x.transpose();
    const Real lower = 0.25 + 0.05 * std::sin(2 * pi * x[0]), upper = lower + 0.5;
    EXPECT_EQ(sine->inside(x), lower < x[1] && x[1] < upper) << x.transpose();
    EXPECT_NEAR(p.normal.norm(), 1, 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

// Convention: the normal points into colour 1 (moving along it raises the signed distance) and
// kappa = -div n^: +1/R on the disc, +2/R on the sphere, and on the sine band positive where the
// colour-1 side is convex (below a crest of the upper curve).
TEST(ExactInterfaces, SignConventions) {
  const auto disc = study::centred_ball<2>(), flat = study::flat_band(), sine = study::sine_band(0.05);
  const auto sphere = study::centred_ball<3>();
  const Vec<2> x(0.5 + 0.2, 0.5);
  EXPECT_EQ(disc->closest(x).kappa, 4.0);
  EXPECT_NEAR(disc->closest(x).distance, 0.05, 1e-15);
  EXPECT_NEAR(disc->closest(x).kappa_level, 1 / 0.2, 1e-12);
  EXPECT_LT(disc->closest(x).normal[0], 0);
  EXPECT_EQ(sphere->closest(Vec<3>(0.5, 0.5, 0.8)).kappa, 8.0);
  EXPECT_NEAR(sphere->closest(Vec<3>(0.5, 0.5, 0.8)).kappa_level, 2 / 0.3, 1e-12);
  EXPECT_EQ(flat->closest(Vec<2>(0.1, 0.3)).normal[1], 1.0);
  EXPECT_EQ(flat->closest(Vec<2>(0.1, 0.7)).normal[1], -1.0);
  const study::InterfacePoint<2> crest = sine->closest(Vec<2>(0.25, 0.78));  // upper crest at y = 0.8
  EXPECT_NEAR(crest.kappa, 0.05 * 4 * pi * pi, 1e-9);
  EXPECT_NEAR(crest.distance, 0.02, 1e-9);
  EXPECT_NEAR(crest.normal[1], -1, 1e-12);
  const study::InterfacePoint<2> trough = sine->closest(Vec<2>(0.25, 0.32));  // lower crest at y = 0.3
  EXPECT_NEAR(trough.kappa, -0.05 * 4 * pi * pi, 1e-9);  // colour 1 above a crest: concave
}

// Rings: every ring segment's volume is pi ((k+1)^2 - k^2) dx^2 / N_k, so the rings' volumes add
// up to pi (K dx)^2 and the whole arrangement to the box area (the lattice cells beyond the rings
// are counted whole: their sum differs from the box area outside the rings by less than the cells
// the circle r = K dx cuts, 2 pi K dx * sqrt(2) dx).
TEST(ParticleArrangements, RingVolumesTileTheDisc) {
  const auto disc = study::centred_ball<2>();
  const Real dx = 1.0 / 80;
  const Particles<2> p = study::arrange_particles(*disc, dx, {study::Arrangement::rings});
  Real rings = 0, total = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    total += p.mass[s];
    if ((p.position[s] - Vec<2>(0.5, 0.5)).norm() < 0.5) rings += p.mass[s];
  }
  EXPECT_NEAR(rings, pi * 0.25, 1e-12);
  EXPECT_NEAR(total, 1.0, 2 * pi * 0.5 * std::sqrt(2.0) * dx);
  Index inside = 0;
  for (Index a = 0; a < p.owned; ++a) inside += p.phase[static_cast<std::size_t>(a)];
  Index expected = 0;  // rings k < R / dx = 20 lie inside
  for (int k = 0; k < 20; ++k) expected += std::lround(2 * pi * (k + 0.5));
  EXPECT_EQ(inside, expected);
}

}  // namespace
}  // namespace sphst
