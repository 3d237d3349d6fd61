// Interface geometry on the cases where the answer is exact (issue 4 gates; docs/formulation.md §3):
// - a flat interface on a lattice: unit normals exactly +-y and zero curvature, to round-off;
// - a linear field: the difference-form gradient (R 4.10) is off by exactly its lattice moment
//   matrix, M^T g instead of g, and the Bonet-Lok corrected form is exact on any arrangement;
// - the sign convention on a colour-1 disc and sphere: n^ points into colour 1 (the centre) and
//   kappa is positive, +1/R and +2/R.
// Every tolerance is a round-off bound derived in the comment above its test from the sums
// involved (gamma_n of interface_test_support.hpp), never from the values the test prints.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "interface/geometry_stages.hpp"
#include "interface_test_support.hpp"
#include "kernels/kernel.hpp"
#include "exact_interfaces.hpp"
#include "particle_arrangements.hpp"

namespace sphst {
namespace {

using test::gamma;
using test::report;
using test::unit_roundoff;

std::string tag(KernelType kernel, Real hdx_normal, Real hdx_curvature) {
  char text[64];
  std::snprintf(text, sizeof text, "%s.hdx_%.1f_%.1f", std::string(kernel_name(kernel)).c_str(), hdx_normal,
                hdx_curvature);
  return text;
}

// ---------------------------------------------------------------------------------------------
// Flat interface: the band 0.25 < y < 0.75 of the periodic box 0.5 x 1 on the cell-centred
// lattice with dx = 1/64, so positions (i + 1/2) dx and every pair vector are exact binary
// fractions and mirror neighbours (x -> -x) give bitwise equal |r|, W and F. In exact arithmetic
// over the computed kernel values, every particle of a row then has the same c~ and n, n_x = 0,
// and the reliable particles near y = 0.25 (0.75) have n^ = +y (-y) exactly; the curvature of
// the corrected forms (over reliable pairs only) is exactly 0. What is left is round-off, bounded
// with N = most neighbours, S = max sum V W, G = max sum V |grad W| (normal stage), G_c (curvature
// stage), u = 2^-53:
//   c~:  |dc~| <= gamma_N S                              (sum of N terms <= S)
//   n_x: raw        |n_x| <= gamma_{N+2} G               (|c_b| <= 1)
//        difference |n_x| <= (gamma_{N+3} + 2 gamma_N) S G   (|c~_b - c~_a| <= S, plus the dc~ of both)
//   n^:  |n^_x| <= |n_x| / eps, |n^_y| = 1 - O(n^_x^2) + 2u: every component within
//        d = |n_x| / eps + 2u of +-e_y (eps = 0.01 / h < |n| where reliable);
//   kappa: the pair differences n^_b - n^_a are at most 2d, so the numerators are at most
//        2 d G_c (1 + gamma_N); Morris divides by f_a >= V W_c(0) (a counts itself), Adami
//        multiplies by d_dim = 2 and divides by |sum V r . grad W| >= 2 V dx^2 |F_c(dx)| (the two
//        row neighbours at +-dx, reliable like a). The simple and difference forms (R 4.11, R 4.12)
//        sum over unreliable neighbours too (n^ = 0 there), so at the edges of the reliable band
//        they are not zero; they are checked where every neighbour is reliable: difference
//        |kappa| <= 2 d G_c (1 + gamma_N), simple (which relies on sum V grad W = 0, exact by
//        the mirror symmetry) |kappa| <= (gamma_{N+2} + d) G_c.

struct FlatBounds {
  Real normal = 0;  // d: bound on each component of n^ -+ e_y
  Real morris = 0, adami = 0, difference = 0, simple = 0;
};

template <class K>
FlatBounds flat_bounds(const Particles<2>& p, const CellGrid<2>& grid, const K& kn, const K& kc, NormalForm form,
                       Real dx) {
  const test::KernelSums sn = test::kernel_sums(p, grid, kn), sc = test::kernel_sums(p, grid, kc);
  const Index N = std::max(sn.max_count(), sc.max_count());
  const Real S = sn.max_s(), G = sn.max_g(), Gc = sc.max_g(), V = dx * dx, eps = 0.01 / kn.h();
  const Real n_x = form == NormalForm::raw ? gamma(N + 2) * G : (gamma(N + 3) + 2 * gamma(N)) * S * G;
  FlatBounds b;
  b.normal = n_x / eps + 2 * unit_roundoff;
  const Real numerator = 2 * b.normal * Gc * (1 + gamma(N));
  b.morris = numerator / (V * kc.W(0));
  b.adami = 2 * numerator / (2 * V * dx * dx * std::abs(kc.F(dx)));
  b.difference = numerator;
  b.simple = (gamma(N + 2) + b.normal) * Gc;
  return b;
}

TEST(InterfaceFlat, UnitNormalsAreExactAndCurvatureIsZeroToRoundOff) {
  const auto shape = study::flat_band();
  const Real dx = 1.0 / 64;
  const std::vector<std::pair<Real, Real>> stage_hdx{{1.0, 1.0}, {1.3, 1.3}, {1.5, 1.5},
                                                     {2.0, 2.0}, {1.0, 1.5}, {1.5, 1.0}};
  Index interior_checked = 0;
  for (KernelType kernel : all_kernel_types)
    for (const auto& hdx_pair : stage_hdx)
      for (NormalForm form : {NormalForm::raw, NormalForm::difference}) {
        const Real hn = hdx_pair.first, hc = hdx_pair.second;  // not a structured binding: lambdas capture them
        const std::string key = tag(kernel, hn, hc) + (form == NormalForm::raw ? ".raw" : ".difference");
        SCOPED_TRACE(key);
        Particles<2> p = study::arrange_particles(*shape, dx, {study::Arrangement::lattice});
        with_kernel<2>(kernel, hn * dx, [&](const auto& kn) {
          const std::decay_t<decltype(kn)> kc(hc * dx);
          CellGrid<2> grid(shape->domain(), std::max(kn.support(), kc.support()));
          ParticleReorderer<2>().apply(p, grid.build(p.position));
          InterfaceFields<2> g;
          compute_interface_normals(p, grid, kn, form, 0.01, g);
          const FlatBounds bound = flat_bounds(p, grid, kn, kc, form, dx);

          Index lower = 0, upper = 0;
          Real worst_normal = 0;
          std::vector<std::uint8_t> interior(static_cast<std::size_t>(p.owned), 0);
          for (Index a = 0; a < p.owned; ++a) {
            const auto s = static_cast<std::size_t>(a);
            if (!g.reliable[s]) continue;
            const Real sign = p.position[s][1] < 0.5 ? 1 : -1;  // into the band: +y at y = 0.25
            (sign > 0 ? lower : upper) += 1;
            worst_normal = std::max({worst_normal, std::abs(g.unit_normal[s][0]), std::abs(g.unit_normal[s][1] - sign)});
            bool all_reliable = true;
            grid.for_each_neighbour(a, std::span<const Vec<2>>(p.position), [&](Index b, const Vec<2>&, Real r2) {
              all_reliable = all_reliable && (std::sqrt(r2) >= kc.support() || g.reliable[static_cast<std::size_t>(b)]);
            });
            interior[s] = all_reliable;
          }
          EXPECT_GT(lower, 0);
          EXPECT_EQ(lower, upper);  // the two interfaces mirror each other
          EXPECT_LE(worst_normal, bound.normal);

          for (CurvatureForm curvature : {CurvatureForm::simple, CurvatureForm::difference,
                                          CurvatureForm::morris_corrected, CurvatureForm::adami2010}) {
            with_curvature_form(curvature, [&]<class Form>() { compute_curvature<Form>(p, grid, kc, g); });
            const bool everywhere = curvature == CurvatureForm::morris_corrected || curvature == CurvatureForm::adami2010;
            const Real tol = curvature == CurvatureForm::morris_corrected ? bound.morris
                             : curvature == CurvatureForm::adami2010      ? bound.adami
                             : curvature == CurvatureForm::difference     ? bound.difference
                                                                          : bound.simple;
            Real worst = 0;
            for (Index a = 0; a < p.owned; ++a) {
              const auto s = static_cast<std::size_t>(a);
              if (!g.reliable[s]) {
                EXPECT_EQ(g.kappa[s], 0);
                continue;
              }
              if (!everywhere && !interior[s]) continue;
              worst = std::max(worst, std::abs(g.kappa[s]));
              interior_checked += !everywhere;
            }
            EXPECT_LE(worst, tol) << "curvature " << static_cast<int>(curvature);
            if (curvature == CurvatureForm::morris_corrected) {
              report(key + ".max_abs_kappa_morris", worst);
              report(key + ".tolerance_morris", tol);
            }
          }
        });
      }
  EXPECT_GT(interior_checked, 0);  // the simple and difference forms were checked somewhere
}

// ---------------------------------------------------------------------------------------------
// Linear field f = g . x + c0 on a cell-centred lattice of the open unit box, dx = 1/32 (2D) or
// 1/16 (3D), g and c0 binary fractions: positions, pair vectors, f and every f_b - f_a are exact.
// (1) At a particle whose support lies inside the box, the difference-form gradient (R 4.10)
//     sum_b V (f_b - f_a) grad_a W_ab equals M^T g, M = sum_b V r_ba (x) grad_a W_ab, the lattice
//     moment matrix (docs/formulation.md §1), so it is off by exactly (M^T - I) g. The test sums M
//     itself over the same (bitwise equal) pair terms in another order, so the two differ only by
//     the rounding of the products and of the two sums:
//       |grad_k - (M^T g)_k| <= 2 gamma_{N+d+2} sum_b V (sum_i |g_i r_ba,i|) |grad_k W_ab|.
//     On the lattice M = m I (mirror and axis-swap symmetry): the off-diagonal entries and the
//     differences of diagonal ones are bounded by 2 gamma_N sum_b V |r_ba,i grad_j W|, and m - 1
//     (the relative error of the uncorrected gradient) is reported per kernel and hdx.
// (2) The Bonet-Lok corrected gradient L_a sum_b V (f_b - f_a) grad_a W_ab, L_a = (sum_b V grad_a
//     W_ab (x) r_ba)^-1 = (M^T)^-1, is exact for linear f at every particle, including those
//     whose support the box truncates, and on a jittered lattice. With A, b the computed matrix
//     and right-hand side and A_x, b_x their exact values (A_x g = b_x exactly),
//       |A - A_x| <= (u + gamma_{N+2}) sum_b V |grad W| |r_ba|^T   (r_ab rounded once when
//                                                                   positions are not exact),
//       |b - b_x| <= gamma_{N+2} sum_b V |f_b - f_a| |grad W| + (2 df + u |f_b - f_a|) terms,
//       df = gamma_{d+1} (sum_i |g_i x_i| + |c0|) (the rounding of each f),
//     and partial-pivoting LU solves (A + E) x = b with |E| <= 2 d gamma_{3d} |A| (Higham §9.3,
//     |L||U| <= 2 d |A| for these small, diagonally dominant matrices), so to first order
//       |x - g|_inf <= ||A^-1||_inf ( |b - b_x|_inf + (|A - A_x| + |E|)_inf |g|_inf ).

template <int Dim>
struct LinearField {
  Vec<Dim> g;
  Real c0 = 0.125;
  LinearField() {
    const Real values[3] = {0.375, -0.625, 0.4375};
    for (int k = 0; k < Dim; ++k) g[k] = values[k];
  }
  Real operator()(const Vec<Dim>& x) const { return g.dot(x) + c0; }
};

template <int Dim>
Particles<Dim> open_lattice(Real dx, Real jitter, std::uint64_t seed) {
  const int n = static_cast<int>(std::lround(1 / dx));
  Index count = 1;
  for (int k = 0; k < Dim; ++k) count *= n;
  Particles<Dim> p;
  p.resize(count);
  std::mt19937_64 rng(seed);
  for (Index i = 0; i < count; ++i) {
    const auto s = static_cast<std::size_t>(i);
    Index rest = i;
    for (int k = 0; k < Dim; ++k) {
      p.position[s][k] = (static_cast<Real>(rest % n) + 0.5) * dx;
      if (jitter > 0) p.position[s][k] += jitter * dx * (2 * (static_cast<Real>(rng() >> 11) * 0x1.0p-53) - 1);
      rest /= n;
    }
    p.velocity[s].setZero();
    p.mass[s] = std::pow(dx, Dim);
    p.density[s] = 1;
    p.pressure[s] = 0;
    p.color[s] = 0;
    p.phase[s] = 0;
    p.id[s] = i;
  }
  return p;
}

template <int Dim>
Domain<Dim> open_unit_box() {
  Domain<Dim> d;
  d.max = Vec<Dim>::Ones();
  return d;  // periodic on no axis
}

// The difference-form gradient of the linear field f on particles p (sorted by the returned
// grid), with the volumes V = m (unit density), optionally Bonet-Lok corrected.
template <int Dim, class K>
struct LinearFieldGradient {
  CellGrid<Dim> grid;
  LinearField<Dim> f;
  std::vector<Real> volume, field;
  std::vector<Vec<Dim>> gradient;
};

template <int Dim, class K>
LinearFieldGradient<Dim, K> linear_field_gradient(Particles<Dim>& p, const K& kernel, bool bonet_lok_corrected) {
  LinearFieldGradient<Dim, K> out{CellGrid<Dim>(open_unit_box<Dim>(), kernel.support()), {}, {}, {}, {}};
  ParticleReorderer<Dim>().apply(p, out.grid.build(p.position));
  out.volume = p.mass;
  for (const auto& x : p.position) out.field.push_back(out.f(x));
  out.gradient.resize(p.position.size());
  difference_gradient(p, out.grid, kernel, std::span<const Real>(out.volume), std::span<const Real>(out.field),
                      std::span<Vec<Dim>>(out.gradient), bonet_lok_corrected);
  return out;
}

template <int Dim, class K>
void check_uncorrected_gradient_is_moment_matrix(const K& kernel, Real dx, const std::string& key) {
  Particles<Dim> p = open_lattice<Dim>(dx, 0, 0);
  // Named references, not structured bindings: clang 14 cannot capture bindings in a lambda.
  const auto fit = linear_field_gradient<Dim>(p, kernel, false);
  const auto& grid = fit.grid;
  const auto& f = fit.f;
  const auto& volume = fit.volume;
  const auto& gradient = fit.gradient;
  Index interior = 0;
  Real m_minus_1 = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    const Vec<Dim>& x = p.position[s];
    if ((x.array() < kernel.support()).any() || (x.array() > 1 - kernel.support()).any()) continue;
    ++interior;
    Mat<Dim> M = Mat<Dim>::Zero(), M_abs = Mat<Dim>::Zero();
    Vec<Dim> T = Vec<Dim>::Zero();
    Index N = 0;
    grid.for_each_neighbour(a, std::span<const Vec<Dim>>(p.position), [&](Index b, const Vec<Dim>& r_ab, Real r2) {
      const Vec<Dim> grad_W = kernel.grad(r_ab, std::sqrt(r2));
      const Real V = volume[static_cast<std::size_t>(b)];
      M += V * (-r_ab) * grad_W.transpose();
      M_abs += V * r_ab.cwiseAbs() * grad_W.cwiseAbs().transpose();
      T += V * (f.g.cwiseProduct(r_ab).cwiseAbs().sum()) * grad_W.cwiseAbs();
      ++N;
    });
    const Vec<Dim> expected = M.transpose() * f.g;
    for (int k = 0; k < Dim; ++k) EXPECT_NEAR(gradient[s][k], expected[k], 2 * gamma(N + Dim + 2) * T[k]);
    for (int i = 0; i < Dim; ++i)
      for (int j = 0; j < Dim; ++j) {
        const Real tol = 2 * gamma(N) * (M_abs(i, j) + M_abs(0, 0));
        EXPECT_NEAR(M(i, j), i == j ? M(0, 0) : 0, tol) << "M(" << i << "," << j << ")";
      }
    m_minus_1 = M(0, 0) - 1;
  }
  EXPECT_GT(interior, 0);
  report(key + ".lattice_moment_m_minus_1", m_minus_1);
}

template <int Dim, class K>
void check_bonet_lok_gradient_is_exact(const K& kernel, Real dx, Real jitter, const std::string& key) {
  Particles<Dim> p = open_lattice<Dim>(dx, jitter, 99);
  // Named references, not structured bindings: clang 14 cannot capture bindings in a lambda.
  const auto fit = linear_field_gradient<Dim>(p, kernel, true);
  const auto& grid = fit.grid;
  const auto& f = fit.f;
  const auto& volume = fit.volume;
  const auto& field = fit.field;
  const auto& gradient = fit.gradient;
  const Real u = unit_roundoff, exact_positions = jitter == 0 ? 0 : u;
  Real worst = 0, worst_ratio = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    Mat<Dim> A = Mat<Dim>::Zero(), A_err = Mat<Dim>::Zero();
    Vec<Dim> b_err = Vec<Dim>::Zero();
    Index N = 0;
    auto df = [&](const Vec<Dim>& x) { return gamma(Dim + 1) * (f.g.cwiseProduct(x).cwiseAbs().sum() + f.c0); };
    grid.for_each_neighbour(a, std::span<const Vec<Dim>>(p.position), [&](Index b, const Vec<Dim>& r_ab, Real r2) {
      const auto sb = static_cast<std::size_t>(b);
      const Vec<Dim> grad_W = kernel.grad(r_ab, std::sqrt(r2));
      const Real V = volume[sb], dfield = std::abs(field[sb] - field[s]);
      A += V * grad_W * (-r_ab).transpose();
      A_err += V * grad_W.cwiseAbs() * r_ab.cwiseAbs().transpose();
      b_err += V * (dfield + 2 * (df(p.position[s]) + df(p.position[sb])) / gamma(N + 2) + u * dfield / gamma(N + 2)) *
               grad_W.cwiseAbs();
      ++N;
    });
    A_err = (exact_positions + gamma(N + 2)) * A_err + 2 * Dim * gamma(3 * Dim) * A.cwiseAbs();
    b_err *= gamma(N + 2);
    const Real inverse_norm = A.inverse().cwiseAbs().rowwise().sum().maxCoeff();
    const Real tol = inverse_norm * (b_err.maxCoeff() + A_err.rowwise().sum().maxCoeff() * f.g.cwiseAbs().maxCoeff());
    const Real error = (gradient[s] - f.g).cwiseAbs().maxCoeff();
    EXPECT_LE(error, tol) << "particle at " << p.position[s].transpose();
    worst = std::max(worst, error);
    worst_ratio = std::max(worst_ratio, error / tol);
  }
  report(key + ".bonet_lok_max_abs_error", worst);
  report(key + ".bonet_lok_error_over_tolerance", worst_ratio);
}

template <int Dim>
void linear_field_cases(Real dx) {
  for (KernelType kernel : all_kernel_types)
    for (Real hdx : {1.0, 1.3, 1.5, 2.0}) {
      const std::string key = std::string(kernel_name(kernel)) + "_" + std::to_string(Dim) + "d.hdx_" +
                              std::to_string(hdx).substr(0, 3);
      SCOPED_TRACE(key);
      with_kernel<Dim>(kernel, hdx * dx, [&](const auto& k) {
        check_uncorrected_gradient_is_moment_matrix<Dim>(k, dx, key);
        check_bonet_lok_gradient_is_exact<Dim>(k, dx, 0, key + ".lattice");
        check_bonet_lok_gradient_is_exact<Dim>(k, dx, 0.2, key + ".jitter0.2");
      });
    }
}

TEST(InterfaceLinearField, DifferenceGradientIsOffByTheMomentMatrixAndBonetLokIsExact2D) { linear_field_cases<2>(1.0 / 32); }
TEST(InterfaceLinearField, DifferenceGradientIsOffByTheMomentMatrixAndBonetLokIsExact3D) { linear_field_cases<3>(1.0 / 16); }

// ---------------------------------------------------------------------------------------------
// Sign convention (geometry_pairs.hpp): on a colour-1 disc (dx = 1/80) and sphere (dx = 1/32)
// of radius R = 0.25 on the lattice, quintic, hdx 1.5, every reliable particle within h of the
// interface has n^ pointing into colour 1, n^ . (centre - x) > 0 (the normal angle errors of
// this case are far below the 90 degrees this allows), and the delta-weighted mean of kappa is
// positive and within 50 % of (d - 1)/R: the errors this catches (a sign: -100 %, the 2D value
// in 3D: -50 %, a missing d in Adami's form: -50 % or -67 %) are all at least 50 %, and an
// accuracy gate belongs to the convergence tests, not here.
template <int Dim>
void check_sign_convention(Real dx) {
  const auto shape = study::centred_ball<Dim>();
  Particles<Dim> p = study::arrange_particles(*shape, dx, {study::Arrangement::lattice});
  const Kernel<QuinticSpline, Dim> k(1.5 * dx);
  CellGrid<Dim> grid(shape->domain(), k.support());
  ParticleReorderer<Dim>().apply(p, grid.build(p.position));
  InterfaceFields<Dim> g;
  compute_interface_normals(p, grid, k, NormalForm::difference, 0.01, g);
  const Vec<Dim> centre = *shape->center();
  const Real exact = (Dim - 1) / 0.25;
  Index near = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    if (!g.reliable[s] || std::abs((p.position[s] - centre).norm() - 0.25) >= k.h()) continue;
    EXPECT_GT(g.unit_normal[s].dot(centre - p.position[s]), 0) << "at " << p.position[s].transpose();
    ++near;
  }
  EXPECT_GT(near, 0);
  for (CurvatureForm curvature : {CurvatureForm::simple, CurvatureForm::difference, CurvatureForm::morris_corrected,
                                  CurvatureForm::adami2010}) {
    with_curvature_form(curvature, [&]<class Form>() { compute_curvature<Form>(p, grid, k, g); });
    Real weighted = 0, weight = 0;
    for (Index a = 0; a < p.owned; ++a) {
      const auto s = static_cast<std::size_t>(a);
      if (!g.reliable[s]) continue;
      weighted += g.kappa[s] * g.volume[s] * g.normal_magnitude[s];
      weight += g.volume[s] * g.normal_magnitude[s];
    }
    const Real mean = weighted / weight;
    report(std::to_string(Dim) + "d.curvature_form_" + std::to_string(static_cast<int>(curvature)) +
               ".mean_kappa_times_R_over_d_minus_1",
           mean / exact);
    EXPECT_GT(mean, 0.5 * exact) << "curvature form " << static_cast<int>(curvature);
    EXPECT_LT(mean, 1.5 * exact) << "curvature form " << static_cast<int>(curvature);
  }
}

TEST(InterfaceSignConvention, NormalsPointIntoColourOneAndADropHasPositiveCurvature) {
  check_sign_convention<2>(1.0 / 80);
  check_sign_convention<3>(1.0 / 32);
}

}  // namespace
}  // namespace sphst
