// Kernel property tests (docs/formulation.md §1), typed over every (shape, dimension) pair the suite
// defines: cubic, quintic and Gaussian in 1D/2D/3D, Wendland C2/C4 in 2D/3D. Everything goes
// through Kernel<Shape, Dim> with h != 1, so the h-scaling is tested too.
//
// Every tolerance below is derived (round-off, quadrature, Taylor remainder, or a Fourier tail
// bound), never read off a printed value of the quantity tested. The measured errors are printed ("[ measured ]") and
// recorded as test properties.
#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross

#include <math.h>  // POSIX ::j0 (see fourier_transform)

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "kernels/kernel.hpp"

namespace sphst {
namespace {

constexpr Real pi = std::numbers::pi;
constexpr Real eps = std::numeric_limits<Real>::epsilon();
constexpr Real test_h = 0.7;  // smoothing length of the single-kernel tests

// ---------------------------------------------------------------------------------------------
// The cases

template <class S, int D>
struct Case {
  using Shape = S;
  static constexpr int dim = D;
};

using Cases = ::testing::Types<
    Case<CubicSpline, 1>, Case<CubicSpline, 2>, Case<CubicSpline, 3>,
    Case<QuinticSpline, 1>, Case<QuinticSpline, 2>, Case<QuinticSpline, 3>,
    Case<WendlandC2, 2>, Case<WendlandC2, 3>, Case<WendlandC4, 2>, Case<WendlandC4, 3>,
    Case<GaussianTruncated, 1>, Case<GaussianTruncated, 2>, Case<GaussianTruncated, 3>>;

template <class C>
std::string case_name() {
  return std::string(kernel_name(C::Shape::type)) + "_" + std::to_string(C::dim) + "d";
}

struct CaseNames {
  template <class C>
  static std::string GetName(int) { return case_name<C>(); }
};

template <class Shape>
constexpr bool is_gaussian = std::is_same_v<Shape, GaussianTruncated>;

// Smoothness facts that fix how fast a shape's Fourier transform decays (lattice moments below):
// jump_order = order of the first derivative of f that jumps at a knot (the support included),
// odd_power = lowest odd power of q in f's expansion about q = 0 (it makes W(|x|) non-smooth at
// the origin). Cubic: f''' jumps at q = 1, 2; f = 1 - 3/2 q^2 + 3/4 q^3 near 0. Quintic: f^(5)
// jumps at 1, 2, 3; f = 66 - 60 q^2 + 30 q^4 - 10 q^5 near 0. Wendland C2: (2 - q)^4 at the
// support, f = 1 - 5/2 q^2 + 5/2 q^3 - ... near 0. Wendland C4: (2 - q)^6, first odd term q^5.
template <class Shape>
struct Smoothness;
template <>
struct Smoothness<CubicSpline> { static constexpr int jump_order = 3, odd_power = 3; };
template <>
struct Smoothness<QuinticSpline> { static constexpr int jump_order = 5, odd_power = 5; };
template <>
struct Smoothness<WendlandC2> { static constexpr int jump_order = 4, odd_power = 3; };
template <>
struct Smoothness<WendlandC4> { static constexpr int jump_order = 6, odd_power = 5; };

// Prints a measured value and records it as a test property (it appears in the XML report).
void report(const std::string& key, Real value) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.3e", value);
  std::cout << "[ measured ] " << key << " = " << text << "\n";
  ::testing::Test::RecordProperty(key, text);
}

// ---------------------------------------------------------------------------------------------
// Quadrature

// n-point Gauss-Legendre rule on [-1, 1]: Newton's method on the Legendre recurrence.
struct GaussLegendre {
  std::vector<Real> x, w;
  explicit GaussLegendre(int n) : x(n), w(n) {
    for (int i = 0; i < n; ++i) {
      Real z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0;
      for (int iter = 0; iter < 100; ++iter) {
        Real p1 = 1, p0 = 0;
        for (int j = 1; j <= n; ++j) {
          const Real pm = p0;
          p0 = p1;
          p1 = ((2 * j - 1) * z * p0 - (j - 1) * pm) / j;
        }
        dp = n * (z * p1 - p0) / (z * z - 1);
        const Real dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = z;
      w[i] = 2 / ((1 - z * z) * dp * dp);
    }
  }
};

// 16 points: exact for polynomials of degree <= 31 (every kernel here times r^(d-1) has degree
// <= 10), and for e^(ikr) over two wavelengths its error is ~1e-19 of the integrand's size.
const GaussLegendre& gl16() {
  static const GaussLegendre rule(16);
  return rule;
}

// Nodes and weights of the 16-point rule on `panels` equal panels of [a, b], appended.
void add_nodes(Real a, Real b, int panels, std::vector<Real>& x, std::vector<Real>& w) {
  const GaussLegendre& rule = gl16();
  const Real half = (b - a) / (2 * panels);
  for (int p = 0; p < panels; ++p) {
    const Real mid = a + (2 * p + 1) * half;
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
      x.push_back(mid + half * rule.x[i]);
      w.push_back(half * rule.w[i]);
    }
  }
}

// Area of the sphere of radius r in Dim dimensions (1D: the two points +-r).
template <int Dim>
Real sphere_area(Real r) {
  if constexpr (Dim == 1) return 2;
  else if constexpr (Dim == 2) return 2 * pi * r;
  else return 4 * pi * r * r;
}

// Integral of W over R^Dim, composite Gauss-Legendre on each interval [j h, (j+1) h] between the
// knots (all knots are at integer q).
template <class K>
Real integral_of_W(const K& kernel) {
  std::vector<Real> r, w;
  for (int j = 0; j < int(K::shape_type::support); ++j)
    add_nodes(j * kernel.h(), (j + 1) * kernel.h(), 1, r, w);
  Real sum = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    sum += w[i] * sphere_area<K::dim>(r[i]) * kernel.W(r[i]);
  return sum;
}

// ---------------------------------------------------------------------------------------------
// Sampled bounds used by the continuity and derivative tests

// sup |dW/dr| and sup |d2W/dr2| on [0, support): the first sampled on a grid of spacing
// support/n, the second from difference quotients of dW/dr on that grid (each quotient is
// W''(xi) for some xi by the mean value theorem, so it never exceeds the sup). Sampling
// misses the sups by O(spacing) relative; callers add 1 %.
template <class K>
std::pair<Real, Real> sup_dW_d2W(const K& kernel) {
  const int n = 20000;
  const Real dr = kernel.support() / n;
  Real sup1 = 0, sup2 = 0, prev = 0;
  for (int i = 0; i < n; ++i) {
    const Real r = i * dr, dW = kernel.F(r) * r;
    sup1 = std::max(sup1, std::abs(dW));
    if (i > 0) sup2 = std::max(sup2, std::abs(dW - prev) / dr);
    prev = dW;
  }
  return {sup1, sup2};
}

// sup |f'''| on [0, support) from third differences of f with step s (each is an average of f'''
// with positive weights, so it never exceeds the sup; the grid is fine enough that the largest
// one is within a few % of it; callers take 1.5 times this).
// The largest third forward difference / s^3 of g over [0, support) (s = 1e-3); with
// within_pieces only over stencils inside one piece between the integer knots.
template <class Shape, class G>
Real sup_third_difference(G g, bool within_pieces) {
  const Real s = 1e-3;
  Real sup = 0;
  for (Real q = 0; q + 3 * s < Shape::support; q += s / 2) {
    if (within_pieces && std::floor(q) != std::floor(q + 3 * s)) continue;
    sup = std::max(sup, std::abs(g(q + 3 * s) - 3 * g(q + 2 * s) + 3 * g(q + s) - g(q)) / (s * s * s));
  }
  return sup;
}

template <class Shape>
Real sup_d3f() { return sup_third_difference<Shape>(Shape::f, false); }

// derivative(q) against the central difference of g with step d, for q from 0 to support + 0.5 in
// steps of 1/512 except where skip(q) (a stencil across a jump); returns the largest difference.
template <class Shape, class G, class D, class Skip>
Real expect_central_difference(G g, D derivative, Real d, Real tol, Skip skip) {
  Real worst = 0;
  for (Real q = 0; q < Shape::support + 0.5; q += 1.0 / 512) {
    if (skip(q)) continue;
    const Real fd = (g(q + d) - g(q - d)) / (2 * d);
    EXPECT_NEAR(derivative(q), fd, tol) << "q = " << q;
    worst = std::max(worst, std::abs(derivative(q) - fd));
  }
  return worst;
}

// ---------------------------------------------------------------------------------------------

template <class C>
class KernelTest : public ::testing::Test {
 protected:
  using Shape = typename C::Shape;
  static constexpr int Dim = C::dim;
  using K = Kernel<Shape, Dim>;
  const K kernel{test_h};
};

TYPED_TEST_SUITE(KernelTest, Cases, CaseNames);

// (a) Normalisation: the quadrature is exact for the piecewise polynomials, so |I - 1| is
// round-off (1e-13 allows ~100 roundings of the O(1) partial sums). The truncated Gaussian is
// compared with its exact truncated integral (its quadrature error is ~1e-28), and its loss
// 1 - I with the values docs/formulation.md §1 documents (given there to two digits).
TYPED_TEST(KernelTest, IntegralOfWIsOneOrTheExactTruncatedValue) {
  using Shape = typename TestFixture::Shape;
  constexpr int Dim = TestFixture::Dim;
  const Real I = integral_of_W(this->kernel);
  report(case_name<TypeParam>() + ".normalisation.I_minus_1", I - 1);
  if constexpr (is_gaussian<Shape>) {
    const Real e9 = std::exp(-9.0);
    const Real exact = Dim == 1 ? std::erf(3.0)
                       : Dim == 2 ? 1 - e9
                                  : std::erf(3.0) - 6 / std::sqrt(pi) * e9;
    EXPECT_NEAR(I, exact, 1e-12);
    report(case_name<TypeParam>() + ".normalisation.I_minus_exact_truncated", I - exact);
    const std::array<Real, 3> documented_loss{2.2e-5, 1.2e-4, 4.4e-4};
    const std::array<Real, 3> half_last_digit{0.05e-5, 0.05e-4, 0.05e-4};
    EXPECT_NEAR(1 - I, documented_loss[Dim - 1], half_last_digit[Dim - 1]);
  } else {
    EXPECT_NEAR(I, 1, 1e-13);
  }
}

// (b) Continuity of W and dW/dq at the interior integer points q = 1, ..., support - 1 (the
// knots of the splines; ordinary points of the other shapes, where a bug could still put a
// jump): |W(k+e) - W(k-e)| <= 2 e h sup|W'|, |W'(k+e) - W'(k-e)| <= 2 e h sup|W''| (mean value
// theorem), plus 1 % for the sampled sups and 8 roundings of the values compared.
TYPED_TEST(KernelTest, WAndDWdqAreContinuousAtInteriorKnots) {
  using Shape = typename TestFixture::Shape;
  const auto& kernel = this->kernel;
  const Real h = kernel.h(), e = 1e-6;
  const auto [sup1, sup2] = sup_dW_d2W(kernel);
  auto dW = [&](Real r) { return kernel.F(r) * r; };
  for (int k = 1; k < int(Shape::support); ++k) {
    SCOPED_TRACE("knot q = " + std::to_string(k));
    const Real lo = (k - e) * h, hi = (k + e) * h;
    EXPECT_LE(std::abs(kernel.W(hi) - kernel.W(lo)),
              2 * e * h * sup1 * 1.01 + 8 * eps * kernel.W(0));
    EXPECT_LE(std::abs(dW(hi) - dW(lo)), 2 * e * h * sup2 * 1.01 + 8 * eps * sup1);
  }
}

// (b) At the support W and dW/dq vanish: exactly zero from the support on, and within
// e h sup|W'| (resp. e h sup|W''|) of zero at e below it. The truncated Gaussian is exempt (it is
// not shifted): there W must jump by exactly sigma e^-9 / h^d, as gaussian_truncated.hpp says.
TYPED_TEST(KernelTest, WAndDWdqVanishAtSupportExceptTheGaussianDocumentedJump) {
  using Shape = typename TestFixture::Shape;
  constexpr int Dim = TestFixture::Dim;
  const auto& kernel = this->kernel;
  const Real h = kernel.h(), e = 1e-6, support = kernel.support();
  const auto [sup1, sup2] = sup_dW_d2W(kernel);
  for (Real r : {support, support * (1 + 1e-12), 1.5 * support, 10 * support}) {
    EXPECT_EQ(kernel.W(r), 0) << "r / support = " << r / support;
    EXPECT_EQ(kernel.F(r), 0) << "r / support = " << r / support;
  }
  const Real below = (Shape::support - e) * h;
  if constexpr (is_gaussian<Shape>) {
    const Real jump = Shape::template sigma<Dim>() / std::pow(h, Dim) * std::exp(-9.0);
    EXPECT_NEAR(kernel.W(below), jump, e * h * sup1 * 1.01 + 8 * eps * jump);
  } else {
    EXPECT_LE(std::abs(kernel.W(below)), e * h * sup1 * 1.01);
    EXPECT_LE(std::abs(kernel.F(below) * below), e * h * sup2 * 1.01);
  }
}

// (c) dfdq is the derivative of f: central differences with step d have truncation error
// <= d^2/6 sup|f'''| (Taylor with integral remainder; f is C2 with bounded piecewise f''') and
// round-off <= 4 eps max|f| / d. Stencils straddling the Gaussian's cutoff are skipped.
TYPED_TEST(KernelTest, DfdqIsTheDerivativeOfF) {
  using Shape = typename TestFixture::Shape;
  const Real d = 1e-4, f_max = Shape::f(0), f3 = 1.5 * sup_d3f<Shape>();
  const Real tol = d * d / 6 * f3 + 4 * eps * f_max / d;
  const Real worst = expect_central_difference<Shape>(Shape::f, Shape::dfdq, d, tol, [&](Real q) {
    return is_gaussian<Shape> && std::abs(q - Shape::support) <= d;
  });
  report(case_name<TypeParam>() + ".dfdq_vs_central_difference.max_abs", worst);
}

// (c) The same through the kernel: F(r) r is dW/dr (this tests the 1/h^(d+2) of F against the
// 1/h^d of W), with the tolerance above scaled to W (step d h; W''' = norm f''' / h^3).
TYPED_TEST(KernelTest, FTimesRIsTheDerivativeOfW) {
  using Shape = typename TestFixture::Shape;
  constexpr int Dim = TestFixture::Dim;
  const auto& kernel = this->kernel;
  const Real h = kernel.h(), norm = Shape::template sigma<Dim>() / std::pow(h, Dim);
  const Real d = 1e-4 * h, f3 = 1.5 * sup_d3f<Shape>();
  const Real tol = d * d / 6 * norm * f3 / (h * h * h) + 4 * eps * kernel.W(0) / d;
  for (Real r = 0; r < kernel.support() * 1.2; r += kernel.support() / 700) {
    if (is_gaussian<Shape> && std::abs(r - kernel.support()) <= d) continue;
    EXPECT_NEAR(kernel.F(r) * r, (kernel.W(r + d) - kernel.W(r - d)) / (2 * d), tol)
        << "r / h = " << r / h;
  }
}

// The largest |f''''| between knots (all knots are at integer q), from third forward differences
// of dfdq whose stencil stays inside one piece (a stencil across a knot measures the jump of f'''
// there, which the central differences below never straddle).
template <class Shape>
Real sup_d4f() { return sup_third_difference<Shape>(Shape::dfdq, true); }

// The largest |df/dq| over [0, support], sampled finely (for the round-off bounds below).
template <class Shape>
Real sup_d1f() {
  Real sup = 0;
  for (Real q = 0; q <= Shape::support; q += 1.0 / 1024) sup = std::max(sup, std::abs(Shape::dfdq(q)));
  return sup;
}

// (c) d2fdq2 is the derivative of dfdq: central differences with step d inside a piece have
// truncation error <= d^2/6 sup|f''''| and round-off <= 4 eps max|f'| / d. Stencils straddling a
// knot (an integer q, where f''' of the splines jumps) are skipped.
TYPED_TEST(KernelTest, D2fdq2IsTheDerivativeOfDfdq) {
  using Shape = typename TestFixture::Shape;
  const Real d = 1e-4, f4 = 1.5 * sup_d4f<Shape>();
  const Real tol = d * d / 6 * f4 + 4 * eps * 1.01 * sup_d1f<Shape>() / d;
  const Real worst = expect_central_difference<Shape>(Shape::dfdq, Shape::d2fdq2, d, tol, [&](Real q) {
    return q > 0 && std::abs(q - std::round(q)) <= d;
  });
  report(case_name<TypeParam>() + ".d2fdq2_vs_central_difference.max_abs", worst);
}

// (c) The same through the kernel: d2W_dr2 is the derivative of F r = dW/dr (the 1/h^(d+2) of
// d2W/dr2 against F's), at r/h off the knots, with the tolerance above scaled to W.
TYPED_TEST(KernelTest, D2WDr2IsTheDerivativeOfDWDr) {
  using Shape = typename TestFixture::Shape;
  constexpr int Dim = TestFixture::Dim;
  const auto& kernel = this->kernel;
  const Real h = kernel.h(), norm = Shape::template sigma<Dim>() / std::pow(h, Dim);
  const Real dq = 1e-4, d = dq * h, f4 = 1.5 * sup_d4f<Shape>();
  const Real tol = norm / (h * h) * (dq * dq / 6 * f4 + 4 * eps * 1.01 * sup_d1f<Shape>() / dq);
  const auto dW = [&](Real r) { return kernel.F(r) * r; };
  for (Real r = kernel.support() / 701; r < kernel.support() * 1.2; r += kernel.support() / 701) {
    if (std::abs(r / h - std::round(r / h)) <= 2 * dq) continue;
    EXPECT_NEAR(kernel.d2W_dr2(r), (dW(r + d) - dW(r - d)) / (2 * d), tol) << "r / h = " << r / h;
  }
}

// (b) d2f/dq2 is continuous at the interior knots (every shape here is C2) and tends to 0 at the
// support, within 2 e sup|f'''| of it, except the truncated Gaussian's documented jump
// (4 * 9 - 2) e^-9; at the origin it is the limit (df/dq)/q there (so the Hessian is F(0) I).
TYPED_TEST(KernelTest, D2fdq2IsContinuousAndVanishesAtSupport) {
  using Shape = typename TestFixture::Shape;
  const Real e = 1e-6, f3 = 1.5 * sup_d3f<Shape>();
  for (int k = 1; k < int(Shape::support); ++k)
    EXPECT_LE(std::abs(Shape::d2fdq2(k + e) - Shape::d2fdq2(k - e)), 2 * e * f3 + 8 * eps * std::abs(Shape::d2fdq2(k)))
        << "knot q = " << k;
  const Real below = Shape::d2fdq2(Shape::support - e);
  if constexpr (is_gaussian<Shape>)
    EXPECT_NEAR(below, 34 * std::exp(-9.0), 2 * e * f3 + 8 * eps);
  else
    EXPECT_LE(std::abs(below), 2 * e * f3);
  EXPECT_EQ(Shape::d2fdq2(Shape::support), 0);
  EXPECT_EQ(Shape::d2fdq2(2 * Shape::support), 0);
  EXPECT_NEAR(Shape::d2fdq2(0), Shape::df_over_q(0), 8 * eps * std::abs(Shape::df_over_q(0)));
}

// (d) The Hessian: d2W/dr2 along r_ab and F across it (eigenvectors r^ and any t perpendicular),
// symmetric, even in r_ab bitwise, and F(0) I at the origin; each to round-off of its entries.
TYPED_TEST(KernelTest, HessianIsD2WDr2AlongTheLineAndFAcrossIt) {
  constexpr int Dim = TestFixture::Dim;
  const auto& kernel = this->kernel;
  std::mt19937_64 rng(2468);
  std::uniform_real_distribution<Real> uniform(-1, 1);
  EXPECT_TRUE(kernel.hessian(Vec<Dim>::Zero()) == kernel.F(0) * Mat<Dim>::Identity());
  for (int i = 0; i < 200; ++i) {
    const Vec<Dim> r_ab = Vec<Dim>::NullaryExpr([&] { return uniform(rng); }) * kernel.support();
    const Real r = r_ab.norm();
    if (r == 0) continue;
    const Mat<Dim> H = kernel.hessian(r_ab);
    const Real scale = 16 * eps * (std::abs(kernel.d2W_dr2(r)) + std::abs(kernel.F(r)));
    const Vec<Dim> along = r_ab / r;
    EXPECT_LE((H * along - kernel.d2W_dr2(r) * along).norm(), scale) << "r / h = " << r / kernel.h();
    if constexpr (Dim > 1) {
      Vec<Dim> across;  // perpendicular to along to round-off: the rotation by 90 degrees, a cross product
      if constexpr (Dim == 2)
        across << -along[1], along[0];
      else
        across = along.cross(Vec<Dim>(uniform(rng), uniform(rng), uniform(rng))).normalized();
      EXPECT_LE((H * across - kernel.F(r) * across).norm(), scale) << "r / h = " << r / kernel.h();
    }
    EXPECT_LE((H - H.transpose()).norm(), scale);
    EXPECT_TRUE(kernel.hessian(-r_ab) == H);
    // hessian_times (the variational force's product, without the matrix) is H v to round-off.
    const Vec<Dim> v = Vec<Dim>::NullaryExpr([&] { return uniform(rng); });
    EXPECT_LE((kernel.hessian_times(r_ab, r, v) - H * v).norm(), scale * v.norm()) << "r / h = " << r / kernel.h();
  }
  const Vec<Dim> v = Vec<Dim>::Ones();
  EXPECT_TRUE(kernel.hessian_times(Vec<Dim>::Zero(), 0, v) == kernel.F(0) * v);
}

// (d) Zero gradient at the origin; df_over_q(0) is finite and is the limit f''(0) of
// (df/dq)/q: 2 (f(d) - f(0)) / d^2 = f''(0) + (d/3) f'''(xi), so they agree within
// d/3 sup|f'''| + 4 eps f(0)/d^2.
TYPED_TEST(KernelTest, GradientIsZeroAtOriginAndDfOverQIsFiniteThere) {
  using Shape = typename TestFixture::Shape;
  constexpr int Dim = TestFixture::Dim;
  EXPECT_EQ(Shape::dfdq(0), 0);
  EXPECT_TRUE(this->kernel.grad(Vec<Dim>::Zero()).isZero(0));
  EXPECT_TRUE(this->kernel.grad(Vec<Dim>::Zero(), 0).isZero(0));
  ASSERT_TRUE(std::isfinite(Shape::df_over_q(0)));
  const Real d = 1e-4;
  EXPECT_NEAR(Shape::df_over_q(0), 2 * (Shape::f(d) - Shape::f(0)) / (d * d),
              d / 3 * 1.5 * sup_d3f<Shape>() + 4 * eps * Shape::f(0) / (d * d));
}

// (d) The gradient with respect to r_a points from a towards b (every shape here decreases
// strictly inside its support), along r_ab, with length |dW/dr|.
TYPED_TEST(KernelTest, GradientPointsFromAToB) {
  constexpr int Dim = TestFixture::Dim;
  const auto& kernel = this->kernel;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<Real> uniform(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Vec<Dim> r_ab = Vec<Dim>::NullaryExpr([&] { return uniform(rng); }) * kernel.support();
    const Real r = r_ab.norm();
    if (r >= kernel.support() || r == 0) continue;
    const Vec<Dim> g = kernel.grad(r_ab);
    EXPECT_LT(g.dot(r_ab), 0);
    EXPECT_NEAR(g.norm(), std::abs(kernel.F(r)) * r, 4 * eps * g.norm());
    EXPECT_NEAR(std::abs(g.dot(r_ab)), g.norm() * r, 16 * eps * g.norm() * r);  // parallel
  }
}

// (e) Antisymmetry, bitwise: grad(r_ab) == -grad(-r_ab), and grad(r_ab, |r_ab|) == grad(r_ab).
TYPED_TEST(KernelTest, GradientIsBitwiseAntisymmetric) {
  constexpr int Dim = TestFixture::Dim;
  const auto& kernel = this->kernel;
  auto bits = [](Real x) { return std::bit_cast<std::uint64_t>(x); };
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<Real> uniform(-1.2, 1.2);
  int nonzero = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec<Dim> r_ab = Vec<Dim>::NullaryExpr([&] { return uniform(rng); }) * kernel.support();
    const Vec<Dim> g = kernel.grad(r_ab), g_minus = kernel.grad(-r_ab),
                   g_known = kernel.grad(r_ab, r_ab.norm());
    for (int c = 0; c < Dim; ++c) {
      EXPECT_EQ(bits(g[c]), bits(-g_minus[c]));
      EXPECT_EQ(bits(g[c]), bits(g_known[c]));
    }
    nonzero += g.norm() > 0;
  }
  EXPECT_GT(nonzero, 100);  // the samples did reach inside the support
}

// ---------------------------------------------------------------------------------------------
// (f) Lattice moments on an infinite regular lattice of spacing dx, particle a at the origin:
//   S0 = sum_b V W_ab,   M = sum_b V r_ba (x) grad_a W_ab,   V = dx^d.
//
// Prediction by Poisson summation, sum_n V g(dx n) = sum_m g^(2 pi m / dx), with
// W^(k) = int W(|x|) e^(-i k.x) d^d x, radial (1D 2 int W cos(kr) dr, 2D 2 pi int W J0(kr) r dr,
// 3D 4 pi int W sin(kr)/(kr) r^2 dr) and W^(0) = int W = 1:
//   S0 - 1 = sum_{m != 0} W^(|K|),  K = 2 pi m / dx.
// For M: with a at the origin, r_ba = x_b and grad_a W_ab = -(grad W)(x_b), so M_ij is the
// lattice sum of g = -x_i d_j W. Since FT[d_j W] = i k_j W^ and FT[x_i u] = i d_{k_i} u^,
// g^ = d_{k_i}(k_j W^) = delta_ij W^ + k_i k_j / |k| W^'(|k|), and g^(0) = delta_ij, so
//   M_ij - delta_ij = sum_{m != 0} [delta_ij W^(|K|) + K_i K_j / |K| W^'(|K|)].
//
// The reciprocal sums are truncated at |m| <= m_c and the tail bounded:
// * Decay: a jump of the s-th derivative of f at a knot q_k > 0 contributes
//   ~ cos(kappa q_k + phase) kappa^-(s+1+(d-1)/2) to W^ (kappa = k h), and an odd power q^j in f
//   at the origin a non-oscillating kappa^-(j+d). kappa W^' loses one power for the
//   oscillating terms only. So |W^| <= A_W kappa^-p_W and |W^| + kappa |W^'| <= A_M kappa^-p_M
//   with p_W = min(s+1+(d-1)/2, j+d), p_M = min(s+(d-1)/2, j+d) (see Smoothness); p > d always.
// * Envelope: since all knots are at integer q, kappa^p W^ tends to a 2 pi-periodic function of
//   kappa (up to O(1/kappa) corrections); A is its maximum over the last two periods below the
//   cut, doubled to cover the corrections and the sampling.
// * Lattice tail: each m with |m| > m_c owns the unit cube around it, inside |x| > m_c - c,
//   c = sqrt(d)/2, where |m| >= |x| - c, so
//   sum_{|m| > m_c} |m|^-p <= S_d (1 + c/(m_c - 2c))^(d-1) (m_c - 2c)^(d-p) / (p - d).
// The cut is raised until the tail bounds fall below 1e-12, stop falling, or reach a cost cap
// (cubic and Wendland C2, whose transforms decay slowly, stop at the cap; their tolerance is
// that bound, loose for the cubic's M in 3D, where the terms decay only as kappa^-4).
// Round-off allowance, added to every tolerance: a direct sum has at most 15^d <= 3375 terms
// whose magnitudes add up to about 1, so its rounding is below 3375 u < 4e-13 even if every
// rounding adds up; the reciprocal sums' rounding (the phase error eps kappa r at every node,
// random over nodes and shells) was measured once against an evaluation with extended-precision
// nodes, phases and sums: below 2e-13. 1e-12 covers both.
//
// The truncated Gaussian's jump at 3h makes W^ decay like kappa^-(1+(d-1)/2), too slowly for
// this. It is predicted instead as the untruncated Gaussian, whose lattice sums Poisson gives
// in closed form (W^ = exp(-kappa^2/4), kappa W^' = -kappa^2/2 exp(-kappa^2/4); |m| <= 3 leaves
// a tail below e^-150), minus the direct sum of the untruncated Gaussian over the lattice points
// with q >= 3 (out to q = 9: the rest is below e^-70); its tolerance is the round-off allowance.

constexpr Real lattice_dx = 0.25;  // h = hdx * dx is then exact for hdx = 1 and 2, so points on
                                   // the sphere q = 3 get q = 3 exactly in kernel and prediction
constexpr std::array<Real, 5> hdx_values{1.0, 1.2, 1.3, 1.5, 2.0};
constexpr Real roundoff_allowance = 1e-12;

template <int Dim>
struct Moments {
  Real s0 = 0;
  Mat<Dim> m = Mat<Dim>::Zero();
};

template <int Dim>
using IVec = Eigen::Matrix<int, Dim, 1>;

// Calls fn(n) for every integer vector n in [-n_max, n_max]^Dim.
template <int Dim, class Fn>
void for_each_lattice_point(int n_max, Fn&& fn) {
  IVec<Dim> n = IVec<Dim>::Constant(-n_max);
  while (true) {
    fn(n);
    int c = 0;
    while (c < Dim && ++n[c] > n_max) n[c++] = -n_max;
    if (c == Dim) return;
  }
}

// The direct lattice sums S0 and M, straight from the kernel.
template <class K>
Moments<K::dim> direct_moments(const K& kernel, Real dx) {
  constexpr int Dim = K::dim;
  const Real V = std::pow(dx, Dim);
  Moments<Dim> sum;
  for_each_lattice_point<Dim>(int(kernel.support() / dx) + 1, [&](const IVec<Dim>& n) {
    const Vec<Dim> r_b = dx * n.template cast<Real>(), r_ab = -r_b;  // r_a = 0
    sum.s0 += V * kernel.W(r_ab.norm());
    sum.m += V * r_b * kernel.grad(r_ab).transpose();  // r_ba (x) grad_a W_ab
  });
  return sum;
}

// Quadrature nodes in r for the Fourier transforms up to k_max: 16-point Gauss-Legendre panels
// of at most two wavelengths 2 pi / k_max inside each interval between knots [j h, (j+1) h].
// Tabulates W and G = -r dW/dr = -r^2 F(r) at the nodes.
struct RadialNodes {
  std::vector<Real> r, w, W, G;
};

template <class K>
RadialNodes radial_nodes(const K& kernel, Real k_max) {
  RadialNodes nodes;
  const Real h = kernel.h();
  const int panels = std::max(1, int(std::ceil(k_max * h / (4 * pi))));
  for (int j = 0; j < int(K::shape_type::support); ++j)
    add_nodes(j * h, (j + 1) * h, panels, nodes.r, nodes.w);
  for (Real r : nodes.r) {
    nodes.W.push_back(kernel.W(r));
    nodes.G.push_back(-r * r * kernel.F(r));
  }
  return nodes;
}

// W^(k) and k W^'(k) of the radial kernel tabulated in `nodes` (which must resolve k). The
// latter as G^ - d W^: FT[x . grad W] = -(d W^ + k W^'), so with G = -x . grad W = -r dW/dr,
// k W^' = G^ - d W^. (Transforming G, rather than differentiating under the integral, keeps
// the factor k r, and with it the phase round-off eps (k r)^2, out of the integrand.)
// 2D uses the POSIX ::j0: libstdc++'s std::cyl_bessel_j is ~150 times slower and, at the
// arguments needed here (~1000), wrong from the 11th digit on.
template <int Dim>
std::pair<Real, Real> fourier_transform(const RadialNodes& nodes, Real k) {
  Real Wk = 0, Gk = 0;
  for (std::size_t i = 0; i < nodes.r.size(); ++i) {
    const Real r = nodes.r[i], kr = k * r;
    // The radial transform's weight: 1D 2 cos(kr), 2D 2 pi r J0(kr), 3D 4 pi r^2 sin(kr)/(kr).
    Real weight;
    if constexpr (Dim == 1) weight = 2 * std::cos(kr);
    else if constexpr (Dim == 2) weight = 2 * pi * r * ::j0(kr);
    else weight = 4 * pi * r * r * std::sin(kr) / kr;
    Wk += nodes.w[i] * weight * nodes.W[i];
    Gk += nodes.w[i] * weight * nodes.G[i];
  }
  return {Wk, Gk - Dim * Wk};
}

// Reciprocal shells n = |m|^2 (0 < n <= n_max): how many m, and sum of m m^T / n over them.
template <int Dim>
struct Shell {
  int count = 0;
  Mat<Dim> mm = Mat<Dim>::Zero();
};

template <int Dim>
std::vector<Shell<Dim>> reciprocal_shells(int n_max) {
  std::vector<Shell<Dim>> shells(n_max + 1);
  for_each_lattice_point<Dim>(int(std::sqrt(Real(n_max))), [&](const IVec<Dim>& m) {
    const int n = m.squaredNorm();
    if (n == 0 || n > n_max) return;
    const Vec<Dim> mr = m.template cast<Real>();
    ++shells[n].count;
    shells[n].mm += mr * mr.transpose() / Real(n);
  });
  return shells;
}

// sum over integer vectors |m| > m_c of |m|^-p (the bound derived above).
template <int Dim>
Real lattice_tail_bound(Real m_c, Real p) {
  const Real c = std::sqrt(Real(Dim)) / 2, s = m_c - 2 * c;
  return sphere_area<Dim>(1) * std::pow(1 + c / s, Dim - 1) * std::pow(s, Dim - p) / (p - Dim);
}

// Predicted S0 and M, the tolerances of the comparison, and the cut kappa_c (Poisson only).
template <int Dim>
struct PredictedMoments {
  Real s0 = 0;
  Mat<Dim> m = Mat<Dim>::Zero();
  Real tol_s0 = 0, tol_m = 0, kappa_cut = 0;
};

// Poisson prediction for the piecewise-polynomial kernels (see the comment above).
template <class K>
PredictedMoments<K::dim> poisson_moments(const K& kernel, Real dx) {
  using Shape = typename K::shape_type;
  constexpr int Dim = K::dim;
  const Real h = kernel.h(), hdx = h / dx;
  const Real s = Smoothness<Shape>::jump_order, j = Smoothness<Shape>::odd_power;
  const Real p_W = std::min(s + 1 + (Dim - 1) / 2.0, j + Dim);
  const Real p_M = std::min(s + (Dim - 1) / 2.0, j + Dim);
  const Real kappa_cap = Dim == 1 ? 4096 : 512;  // cost: the shells grow as kappa_cut^d

  // Tail bounds (W^ and M terms) beyond the cut kappa_c, from the envelope measured there.
  auto tail_bounds = [&](Real kappa_c) {
    const RadialNodes nodes = radial_nodes(kernel, kappa_c / h);
    Real A_W = 0, A_M = 0;
    for (int i = 0; i <= 128; ++i) {
      const Real kappa = kappa_c - 4 * pi * i / 128;
      const auto [Wk, kdWk] = fourier_transform<Dim>(nodes, kappa / h);
      A_W = std::max(A_W, std::abs(Wk) * std::pow(kappa, p_W));
      A_M = std::max(A_M, (std::abs(Wk) + std::abs(kdWk)) * std::pow(kappa, p_M));
    }
    const Real m_c = kappa_c / (2 * pi * hdx);
    return std::pair{2 * A_W * std::pow(2 * pi * hdx, -p_W) * lattice_tail_bound<Dim>(m_c, p_W),
                     2 * A_M * std::pow(2 * pi * hdx, -p_M) * lattice_tail_bound<Dim>(m_c, p_M)};
  };
  // The cut: doubled from 64 until both bounds are below 1e-12, the cap is reached, or the
  // bound grows again (the measured envelope has reached the transforms' round-off floor).
  Real kappa_c = 64;
  auto [tail_W, tail_M] = tail_bounds(kappa_c);
  while ((tail_W >= 1e-12 || tail_M >= 1e-12) && 2 * kappa_c <= kappa_cap) {
    const auto [next_W, next_M] = tail_bounds(2 * kappa_c);
    if (next_W + next_M >= tail_W + tail_M) break;
    kappa_c *= 2;
    tail_W = next_W;
    tail_M = next_M;
  }

  const Real m_c = kappa_c / (2 * pi * hdx);
  const int n_max = int(std::floor(m_c * m_c));
  const RadialNodes nodes = radial_nodes(kernel, kappa_c / h);
  const std::vector<Shell<Dim>> shells = reciprocal_shells<Dim>(n_max);
  PredictedMoments<Dim> pred;
  pred.s0 = 1;  // W^(0)
  pred.m = Mat<Dim>::Identity();
  for (int n = 1; n <= n_max; ++n) {
    if (shells[n].count == 0) continue;
    const auto [Wk, kdWk] = fourier_transform<Dim>(nodes, 2 * pi * std::sqrt(Real(n)) / dx);
    pred.s0 += shells[n].count * Wk;
    pred.m += shells[n].count * Wk * Mat<Dim>::Identity() + kdWk * shells[n].mm;
  }
  pred.kappa_cut = kappa_c;
  pred.tol_s0 = tail_W + roundoff_allowance;
  pred.tol_m = tail_M + roundoff_allowance;
  return pred;
}

// Prediction for the truncated Gaussian: untruncated (Poisson, closed form) minus its direct sum
// over the lattice points with q >= 3 (see the comment above).
template <class K>
PredictedMoments<K::dim> gaussian_moments(const K& kernel, Real dx) {
  constexpr int Dim = K::dim;
  const Real h = kernel.h(), hdx = h / dx, V = std::pow(dx, Dim);
  const Real norm = K::shape_type::template sigma<Dim>() / std::pow(h, Dim);
  PredictedMoments<Dim> pred;
  for_each_lattice_point<Dim>(3, [&](const IVec<Dim>& m) {  // the untruncated Gaussian
    const Real kappa2 = std::pow(2 * pi * hdx, 2) * m.squaredNorm(), Wk = std::exp(-kappa2 / 4);
    pred.s0 += Wk;
    pred.m += Wk * Mat<Dim>::Identity();
    if (m.squaredNorm() > 0) {
      const Vec<Dim> mr = m.template cast<Real>();
      pred.m += -kappa2 / 2 * Wk * mr * mr.transpose() / mr.squaredNorm();
    }
  });
  for_each_lattice_point<Dim>(int(9 * hdx) + 1, [&](const IVec<Dim>& n) {  // minus q >= 3
    const Vec<Dim> x = dx * n.template cast<Real>();
    const Real q = x.norm() / h;
    if (q < K::shape_type::support) return;
    const Real W = norm * std::exp(-q * q);
    pred.s0 -= V * W;
    pred.m -= V * (2 / (h * h)) * W * x * x.transpose();  // -x_i d_j W = (2/h^2) x_i x_j W
  });
  pred.tol_s0 = pred.tol_m = roundoff_allowance;
  return pred;
}

TYPED_TEST(KernelTest, LatticeMomentsMatchPoissonSummation) {
  using Shape = typename TestFixture::Shape;
  constexpr int Dim = TestFixture::Dim;
  for (Real hdx : hdx_values) {
    const Kernel<Shape, Dim> kernel(hdx * lattice_dx);
    char tag[64];
    std::snprintf(tag, sizeof tag, ".lattice.hdx_%.1f", hdx);
    const std::string key = case_name<TypeParam>() + tag;
    SCOPED_TRACE(key);
    const Moments<Dim> direct = direct_moments(kernel, lattice_dx);
    PredictedMoments<Dim> pred;
    if constexpr (is_gaussian<Shape>) pred = gaussian_moments(kernel, lattice_dx);
    else pred = poisson_moments(kernel, lattice_dx);
    const Real m_error = (direct.m - Mat<Dim>::Identity()).cwiseAbs().maxCoeff();
    const Real m_misfit = (direct.m - pred.m).cwiseAbs().maxCoeff();
    report(key + ".S0_minus_1", direct.s0 - 1);
    report(key + ".max_abs_M_minus_I", m_error);
    report(key + ".S0_direct_minus_predicted", direct.s0 - pred.s0);
    report(key + ".S0_tolerance", pred.tol_s0);
    report(key + ".M_max_abs_direct_minus_predicted", m_misfit);
    report(key + ".M_tolerance", pred.tol_m);
    if (!is_gaussian<Shape>) report(key + ".kappa_cut", pred.kappa_cut);
    EXPECT_NEAR(direct.s0, pred.s0, pred.tol_s0);
    EXPECT_LE(m_misfit, pred.tol_m);
  }
}

// with_kernel dispatches the run-time KernelType to the matching compile-time kernel, and
// refuses Wendland kernels in 1D.
TEST(KernelDispatch, WithKernelBuildsTheNamedShapeWithTheGivenH) {
  for (KernelType type : all_kernel_types) {
    const Real support = with_kernel<3>(type, test_h, [](const auto& k) { return k.support(); });
    EXPECT_DOUBLE_EQ(support, kernel_support_factor(type) * test_h) << kernel_name(type);
    const KernelType seen = with_kernel<2>(type, test_h, [](const auto& k) {
      return std::decay_t<decltype(k)>::shape_type::type;
    });
    EXPECT_EQ(seen, type);
  }
  auto get_h = [](const auto& k) { return k.h(); };
  EXPECT_THROW(with_kernel<1>(KernelType::wendland_c2, test_h, get_h), std::invalid_argument);
  EXPECT_THROW(with_kernel<1>(KernelType::wendland_c4, test_h, get_h), std::invalid_argument);
  EXPECT_EQ(with_kernel<1>(KernelType::quintic, test_h, get_h), test_h);
}

}  // namespace
}  // namespace sphst
