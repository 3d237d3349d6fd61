// Convergence gates of the interface geometry (issue 4) on the circle and the sphere, R = 0.25
// in the periodic unit box, for the quantities that analysis says converge, at their expected
// orders. The full picture, including what does not converge, is the study
// (verification/cases/geometry/geometry_convergence.cpp, docs/studies.md, "Interface geometry").
//
// What converges, and at which order:
// - At fixed h (dx -> 0, h/dx growing) the SPH sums tend to their continuum integrals, and for a
//   disc or ball the continuum normal of the smoothed colour is exactly radial. The normal angle
//   error is then the quadrature error of a sum over a colour jump: every particle represents a
//   cell of size ~dx, only the cells the jump cuts are misweighted (by at most their own
//   contribution), and there are O(h/dx) of them per support (O((h/dx)^2) in 3D), each worth
//   O(dx^d |grad W|); relative to |n| ~ 1/h that is O(dx/h). A jittered lattice adds a random
//   error of relative size O((dx/h)^2) (the zeroth moment of V W with V = dx^d). So the angle
//   error falls at least at first order: expected order >= 1.
// - The curvature is a difference quotient of n^ over one support: its discretisation error is
//   that of n^ divided by h, so at fixed h it also falls at order >= 1, towards its continuum
//   value. Measured against the curvature of the level set through each particle (1/r on the
//   disc, 2/r on the sphere; exact_interfaces.hpp) the continuum error of the corrected forms is
//   O((h/R)^2) (Morris' form tends to W * (1/r) = (1/r)(1 + M2 h^2 / (4 r^2)), M2 = int |x|^2 W / h^2,
//   in 2D, and to 2/r exactly in 3D, where 1/r is harmonic); with h/R = 0.1 (2D) and 0.2 (3D)
//   that floor lies far below the errors at these resolutions, except on the rings, which reach
//   it from the start: rings are gated on the normal's order and on the floor itself. Morris'
//   floor has two parts: the smoothing M2 (h/r)^2 / 4 in the band (0.24 (h/r)^2 quintic, 0.16
//   cubic), and the truncation of its sums at the edge of the reliable band, which W weights by
//   its tail beyond ~2.5 h (f(2.5)/f(0) = 5e-4 for the quintic); the discretisation error of the
//   rings at the finest level (angle error < 1e-4 rad, times the operator's gain R/h = 10) is
//   below 1e-3. So at fixed h on the rings, Morris' level-set curvature error must lie below
//   (h/R)^2, four times its leading term. (Adami's form normalises by sum r . grad W, which
//   weights that tail by r^2: its band-edge bias is larger and not bounded here; the study
//   measures it.)
// - Not gated, because analysis says they do not converge: pointwise kappa at fixed hdx (its
//   discretisation error ~ (angle error)/h grows as 1/dx on a lattice), and the interface-averaged
//   curvature at fixed hdx (no analysis predicts cancellation of the lattice errors; measured in
//   the study).
// Gate: the least-squares order over the three resolutions is >= 0.9, the expected 1 less a
// margin of 0.1 for a fit whose coarsest level (R/dx = 10 in 2D, 5 in 3D) is not asymptotic.
// Errors are over the reliable particles within h_normal of the interface (the "near" subset),
// which excludes the spurious reliable normals that a jittered lattice produces inside the drop
// (counted in the study).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "interface_test_support.hpp"
#include "geometry_case.hpp"

namespace sphst {
namespace {

using study::GeometryCase;
using study::GeometryErrors;

constexpr Real expected_order = 1, order_margin = 0.1;

// Least-squares slope of log e against log dx.
Real fitted_order(const std::vector<Real>& dx, const std::vector<Real>& e) {
  Real sx = 0, sy = 0, sxx = 0, sxy = 0;
  const auto m = static_cast<Real>(dx.size());
  for (std::size_t i = 0; i < dx.size(); ++i) {
    const Real x = std::log(dx[i]), y = std::log(e[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

// The errors of one curvature form along a series.
struct Series {
  std::vector<Real> dx, angle, kappa_level;
};

// The series at fixed h = hdx0 / n0 for every form: dx = 1/n for each n, hdx = hdx0 n / n0 for
// both stages (the normal stage is computed once per resolution and shared by the forms).
template <int Dim>
std::vector<Series> fixed_h_series(const study::ExactInterface<Dim>& shape, const study::ArrangementSpec& arrangement,
                                   KernelType kernel, const std::vector<CurvatureForm>& forms, Real hdx0,
                                   const std::vector<int>& n) {
  std::vector<Series> series(forms.size());
  for (int cells : n) {
    GeometryCase c;
    c.arrangement = arrangement;
    c.dx = 1.0 / cells;
    c.kernel = kernel;
    c.hdx_normal = c.hdx_curvature = hdx0 * cells / n.front();
    const std::vector<study::CaseResult> results = study::run_case(shape, c, forms);
    for (std::size_t f = 0; f < forms.size(); ++f) {
      const GeometryErrors& e = results[f].near;
      EXPECT_GT(e.count, 0);
      series[f].dx.push_back(c.dx);
      series[f].angle.push_back(e.angle_l2);
      series[f].kappa_level.push_back(e.kappa_level_l2);
    }
  }
  return series;
}

template <int Dim>
void check_fixed_h(const study::ExactInterface<Dim>& shape, const study::ArrangementSpec& arrangement,
                   bool gate_curvature, const std::vector<int>& n) {
  const std::vector<CurvatureForm> forms{CurvatureForm::morris_corrected, CurvatureForm::adami2010};
  for (KernelType kernel : {KernelType::quintic, KernelType::cubic}) {
    const std::string key =
        shape.name() + "." + study::arrangement_name(arrangement) + "." + std::string(kernel_name(kernel)) + ".fixed_h";
    SCOPED_TRACE(key);
    const std::vector<Series> series = fixed_h_series(shape, arrangement, kernel, forms, 1.0, n);
    const Real angle_order = fitted_order(series[0].dx, series[0].angle);  // the same normals for every form
    test::report(key + ".angle_l2_order", angle_order);
    test::report(key + ".angle_l2_finest", series[0].angle.back());
    EXPECT_GE(angle_order, expected_order - order_margin);
    for (std::size_t f = 0; f < forms.size(); ++f) {
      const Real kappa_order = fitted_order(series[f].dx, series[f].kappa_level);
      const std::string form = std::string(".") + study::curvature_form_name(forms[f]);
      test::report(key + form + ".kappa_level_l2_order", kappa_order);
      test::report(key + form + ".kappa_level_l2_finest_relative",
                   series[f].kappa_level.back() / shape.curvature_scale());
      if (gate_curvature) {
        EXPECT_GE(kappa_order, expected_order - order_margin) << study::curvature_form_name(forms[f]);
      }
    }
  }
}

const study::ArrangementSpec lattice{study::Arrangement::lattice};
const study::ArrangementSpec jittered{study::Arrangement::jittered, 0.1, 20240611};
const study::ArrangementSpec rings{study::Arrangement::rings};

// Circle: h = 1/40 = 0.1 R; dx = 1/40, 1/80, 1/160 (h/dx = 1, 2, 4).
TEST(InterfaceConvergence, CircleAtFixedHNormalAndCurvatureConvergeAtFirstOrder) {
  const auto circle = study::centred_ball<2>();
  const std::vector<int> n{40, 80, 160};
  check_fixed_h(*circle, lattice, true, n);
  check_fixed_h(*circle, jittered, true, n);
  check_fixed_h(*circle, rings, false, n);
}

// Rings at fixed h = 1/40 = 0.1 R: Morris' level-set curvature error at the finest level (h/dx =
// 4) below its continuum bound (h/R)^2 (see the top of the file).
TEST(InterfaceConvergence, CircleRingsAtFixedHReachMorrisContinuumFloor) {
  const auto circle = study::centred_ball<2>();
  const std::vector<int> n{40, 80, 160};
  const Real h_over_R = (1.0 / n.front()) / 0.25;
  for (KernelType kernel : {KernelType::quintic, KernelType::cubic}) {
    const Series s = fixed_h_series(*circle, rings, kernel, {CurvatureForm::morris_corrected}, 1.0, n).front();
    const Real relative = s.kappa_level.back() / circle->curvature_scale();
    test::report(std::string("circle.rings.") + std::string(kernel_name(kernel)) + ".fixed_h.morris.kappa_level_l2_finest_relative",
                 relative);
    EXPECT_LE(relative, h_over_R * h_over_R) << kernel_name(kernel);
    EXPECT_LE(s.angle.back(), 1e-4) << kernel_name(kernel);  // the premise of the bound
  }
}

// Sphere: h = 1/20 = 0.2 R; dx = 1/20, 1/26, 1/32 (h/dx = 1, 1.3, 1.6; the cost grows as
// (h/dx)^6 at fixed h in 3D).
TEST(InterfaceConvergence, SphereAtFixedHNormalAndCurvatureConvergeAtFirstOrder) {
  const auto sphere = study::centred_ball<3>();
  const std::vector<int> n{20, 26, 32};
  check_fixed_h(*sphere, lattice, true, n);
  check_fixed_h(*sphere, jittered, true, n);
}

}  // namespace
}  // namespace sphst
