#pragma once
// A kernel of a given shape (cubic_spline_monaghan1992.hpp, ...) in a given dimension, scaled by
// the smoothing length h: W(r) = sigma_d / h^d * f(r/h) (docs/formulation.md §1). A value type
// without virtual functions: hot loops are templated on it, and with_kernel() turns the
// scene's run-time KernelType into that compile-time choice once, outside the loop.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/types.hpp"
#include "kernels/cubic_spline_monaghan1992.hpp"
#include "kernels/gaussian_truncated.hpp"
#include "kernels/kernel_type.hpp"
#include "kernels/quintic_spline_morris1996.hpp"
#include "kernels/wendland_c2.hpp"
#include "kernels/wendland_c4.hpp"

namespace sphst {

template <class Shape, int Dim>
class Kernel {
 public:
  using shape_type = Shape;
  static constexpr int dim = Dim;

  explicit Kernel(Real h)
      : h_(h), inv_h_(1 / h), support_(Shape::support * h),
        norm_(Shape::template sigma<Dim>() / std::pow(h, Dim)), grad_norm_(norm_ / (h * h)) {
    // Round the support up (by an ulp or two at most) until r >= support() always gives
    // q = r / h >= Shape::support (multiplication rounds monotonically), so that W and F are
    // exactly zero from support() on and a neighbour search with that radius misses nothing.
    // Without this, r = support() can give q = 3 - 4e-16, where the truncated Gaussian is e^-9.
    while (support_ * inv_h_ < Shape::support)
      support_ = std::nextafter(support_, std::numeric_limits<Real>::infinity());
  }

  Real h() const { return h_; }
  // Support radius Shape::support * h (rounded up as above): W(r) = F(r) = 0 for r >= support().
  Real support() const { return support_; }

  // W(r) = sigma_d / h^d * f(r/h).
  Real W(Real r) const { return norm_ * Shape::f(r * inv_h_); }

  // F(r) = (dW/dr) / r = sigma_d / h^(d+2) * (df/dq)/q, finite at r = 0.
  Real F(Real r) const { return grad_norm_ * Shape::df_over_q(r * inv_h_); }

  // d2W/dr2 = sigma_d / h^(d+2) * d2f/dq2.
  Real d2W_dr2(Real r) const { return grad_norm_ * Shape::d2fdq2(r * inv_h_); }

  // The Hessian with respect to r_a of W(|r_a - r_b|): d2W/dr2 r^ r^T + F (I - r^ r^T), r^ = r_ab / r
  // (an even function of r_ab: the same for the pair seen from b); F(0) I at r = 0, its limit for the
  // kernels smooth at the origin (d2f/dq2(0) = (df/dq)/q at 0).
  Mat<Dim> hessian(const Vec<Dim>& r_ab) const {
    const Real r = r_ab.norm(), f = F(r);
    Mat<Dim> h = f * Mat<Dim>::Identity();
    if (r > 0) h += (d2W_dr2(r) - f) / (r * r) * (r_ab * r_ab.transpose());
    return h;
  }

  // The same Hessian applied to v without forming it, when r = |r_ab| is already known:
  // F v + (d2W/dr2 - F) r^ (r^ . v).
  Vec<Dim> hessian_times(const Vec<Dim>& r_ab, Real r, const Vec<Dim>& v) const { return hessian_times(r_ab, r, F(r), v); }
  // The same with F(r) given (a neighbour list's table holds it).
  Vec<Dim> hessian_times(const Vec<Dim>& r_ab, Real r, Real f, const Vec<Dim>& v) const {
    Vec<Dim> hv = f * v;
    if (r > 0) hv += ((d2W_dr2(r) - f) / (r * r) * r_ab.dot(v)) * r_ab;
    return hv;
  }

  // Gradient with respect to r_a of W(|r_a - r_b|), for r_ab = r_a - r_b: F(|r_ab|) r_ab.
  Vec<Dim> grad(const Vec<Dim>& r_ab) const { return grad(r_ab, r_ab.norm()); }
  // The same when r = |r_ab| is already known.
  Vec<Dim> grad(const Vec<Dim>& r_ab, Real r) const { return F(r) * r_ab; }

 private:
  Real h_, inv_h_, support_, norm_, grad_norm_;
};

// Calls fn(Kernel<Shape, Dim>(h)) for the shape named by type and returns its result (every
// instantiation of fn must return the same type). Wendland kernels throw std::invalid_argument
// in 1D.
template <int Dim, class Fn>
decltype(auto) with_kernel(KernelType type, Real h, Fn&& fn) {
  using Result = decltype(std::forward<Fn>(fn)(Kernel<CubicSpline, Dim>(h)));
  auto wendland = [&]<class Shape>() -> Result {
    if constexpr (Dim == 1)
      throw std::invalid_argument("wendland kernels are defined in 2D and 3D only");
    else
      return std::forward<Fn>(fn)(Kernel<Shape, Dim>(h));
  };
  switch (type) {
    case KernelType::cubic: return std::forward<Fn>(fn)(Kernel<CubicSpline, Dim>(h));
    case KernelType::quintic: return std::forward<Fn>(fn)(Kernel<QuinticSpline, Dim>(h));
    case KernelType::wendland_c2: return wendland.template operator()<WendlandC2>();
    case KernelType::wendland_c4: return wendland.template operator()<WendlandC4>();
    case KernelType::gaussian: return std::forward<Fn>(fn)(Kernel<GaussianTruncated, Dim>(h));
  }
  throw std::invalid_argument("with_kernel: invalid KernelType");
}

}  // namespace sphst
