#include "exact_interfaces.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace sphst::study {
namespace {

constexpr Real pi = std::numbers::pi;

template <int Dim>
Domain<Dim> periodic_box(const Vec<Dim>& max) {
  Domain<Dim> d;
  d.max = max;
  d.periodic.fill(true);
  return d;
}

class FlatBand final : public ExactInterface<2> {
 public:
  std::string name() const override { return "flat"; }
  Real curvature_scale() const override { return 0; }
  Domain<2> domain() const override { return periodic_box<2>(Vec<2>(0.5, 1.0)); }
  InterfacePoint<2> closest(const Vec<2>& x) const override {
    const Real to_lower = x[1] - 0.25, to_upper = 0.75 - x[1];  // both > 0 inside the band
    if (std::abs(to_lower) <= std::abs(to_upper)) return interface_point<2>(Vec<2>(0, 1), 0, to_lower);
    return interface_point<2>(Vec<2>(0, -1), 0, to_upper);
  }
};

template <int Dim>
class CentredBall final : public ExactInterface<Dim> {
 public:
  explicit CentredBall(Real radius) : radius_(radius) {}
  std::string name() const override { return Dim == 2 ? "circle" : "sphere"; }
  Real curvature_scale() const override { return (Dim - 1) / radius_; }
  Domain<Dim> domain() const override { return periodic_box<Dim>(Vec<Dim>::Ones()); }
  InterfacePoint<Dim> closest(const Vec<Dim>& x) const override {
    const Vec<Dim> d = x - centre();
    const Real r = d.norm();
    return interface_point<Dim>(-d / r, 1 / radius_, radius_ - r);
  }
  std::optional<Vec<Dim>> center() const override { return centre(); }

 private:
  static Vec<Dim> centre() { return Vec<Dim>::Constant(0.5); }
  Real radius_;
};

// Interfaces y = y0 + A sin(2 pi x), y0 = 0.25 (colour 1 above it) and 0.75 (colour 1 below it),
// and their periodic images y0 +- 1. The point's side is exact from the vertical order; the
// closest point is sought on the curve nearest in the vertical: the nearest curve in true
// distance is within 0.25 (the vertical gap to it is at most 0.25), any other curve is farther
// than 0.25 / sqrt(1 + (2 pi A)^2) = 0.2386, so the choice can differ only for points in the
// middle of the bands, never within 0.23 of an interface. On that curve g(t) = (t - p_x)^2 +
// (f(t) - p_y)^2 has g'' = 2 (1 + f'^2 + (f - p_y) f'') > 0 while |f - p_y| < 0.5 (|f''| <= 1.97),
// so Newton's method from t = p_x converges to the closest point.
class SineBand final : public ExactInterface<2> {
 public:
  explicit SineBand(Real amplitude) : a_(amplitude) {}
  std::string name() const override { return "sine"; }
  Real curvature_scale() const override { return a_ * 4 * pi * pi; }
  Domain<2> domain() const override { return periodic_box<2>(Vec<2>(1.0, 1.0)); }
  InterfacePoint<2> closest(const Vec<2>& x) const override {
    // The vertically nearest of the curves y0 = -0.75, -0.25, 0.25, 0.75, 1.25, 1.75 (the point
    // has 0 <= y < 1): colour 1 above those with y0 = 0.25 mod 1, below the others.
    Real best = std::numeric_limits<Real>::infinity(), y0 = 0;
    for (Real c : {-0.75, -0.25, 0.25, 0.75, 1.25, 1.75}) {
      const Real gap = std::abs(x[1] - (c + a_ * std::sin(2 * pi * x[0])));
      if (gap < best) best = gap, y0 = c;
    }
    const bool colour_above = std::abs(std::remainder(y0 - 0.25, 1.0)) < 0.1;
    return on_curve(x, y0, colour_above ? +1 : -1);
  }

 private:
  // side = +1: colour 1 above the curve, -1: below. For y = f(x) the upward normal is
  // (-f', 1)/s and div of it is -f''/s^3 (s = sqrt(1 + f'^2)); the normal into colour 1 is
  // side times it, and kappa = -div n^ = side f''/s^3.
  InterfacePoint<2> on_curve(const Vec<2>& p, Real y0, int side) const {
    const Real k = 2 * pi;
    auto f = [&](Real t) { return y0 + a_ * std::sin(k * t); };
    auto df = [&](Real t) { return a_ * k * std::cos(k * t); };
    auto d2f = [&](Real t) { return -a_ * k * k * std::sin(k * t); };
    Real t = p[0];
    for (int it = 0; it < 100; ++it) {
      const Real g1 = (t - p[0]) + (f(t) - p[1]) * df(t);
      const Real g2 = 1 + df(t) * df(t) + (f(t) - p[1]) * d2f(t);
      const Real step = g1 / g2;
      t -= step;
      if (std::abs(step) < 1e-15) break;
    }
    const Real s = std::sqrt(1 + df(t) * df(t));
    const Vec<2> up(-df(t) / s, 1 / s);
    const Vec<2> foot(t, f(t));
    const Real distance = side * (p - foot).dot(up);
    return interface_point<2>(side * up, side * d2f(t) / (s * s * s), distance);
  }
  Real a_;
};

}  // namespace

std::unique_ptr<ExactInterface<2>> flat_band() { return std::make_unique<FlatBand>(); }

template <int Dim>
std::unique_ptr<ExactInterface<Dim>> centred_ball(Real radius) {
  return std::make_unique<CentredBall<Dim>>(radius);
}
template std::unique_ptr<ExactInterface<2>> centred_ball<2>(Real);
template std::unique_ptr<ExactInterface<3>> centred_ball<3>(Real);

std::unique_ptr<ExactInterface<2>> sine_band(Real amplitude) { return std::make_unique<SineBand>(amplitude); }

}  // namespace sphst::study
