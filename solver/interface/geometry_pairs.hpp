#pragma once
// The interface-geometry formulas of docs/formulation.md §3, each written once: the term one
// neighbour b adds to particle a's sum, and the step that turns the sum into the result.
// Notation: V_b = m_b / rho_b, r_ab = x_a - x_b, grad_W = grad_a W_ab = F(|r_ab|) r_ab.
// Sign convention: n = grad c points into colour 1 and kappa = -div n^ (Brackbill's), so a
// colour-1 disc of radius R has kappa = +1/R and a colour-1 sphere +2/R.
#include "core/types.hpp"

namespace sphst {

// Smoothed colour, R 4.9: V_b c_b W_ab.
inline Real smoothed_color_term(Real V_b, Real c_b, Real W_ab) { return V_b * c_b * W_ab; }

// Raw colour gradient (the raw normal), R 4.8: V_b c_b grad_a W_ab.
template <int Dim>
Vec<Dim> raw_gradient_term(Real V_b, Real c_b, const Vec<Dim>& grad_W) {
  return (V_b * c_b) * grad_W;
}

// Difference-form gradient of a field f (Monaghan 1992; the normal R 4.10 for f = c~):
// V_b (f_b - f_a) grad_a W_ab.
template <int Dim>
Vec<Dim> difference_gradient_term(Real V_b, Real f_a, Real f_b, const Vec<Dim>& grad_W) {
  return (V_b * (f_b - f_a)) * grad_W;
}

// Bonet & Lok 1999 gradient correction (Comput. Methods Appl. Mech. Engrg. 180:97): the term
// V_b grad_a W_ab (x) r_ba of L_a^-1.
template <int Dim>
Mat<Dim> bonet_lok_inverse_term(Real V_b, const Vec<Dim>& grad_W, const Vec<Dim>& r_ab) {
  return (-V_b) * grad_W * r_ab.transpose();
}

// Reliable normal, R 4.13: N_a = 1 if |n_a| > eps (eps = reliable_eps / h of the normal stage).
inline bool is_reliable_normal(Real magnitude, Real eps) { return magnitude > eps; }

// Unit normal, R 4.14: n_a / |n_a| where the normal is reliable, else 0.
template <int Dim>
Vec<Dim> reliable_unit_normal(const Vec<Dim>& n, Real magnitude, bool reliable) {
  return reliable ? Vec<Dim>(n / magnitude) : Vec<Dim>::Zero();
}

// What a curvature formula sees of one pair (a, b): n^ and N of both, V_b, r_ab, W_ab and grad_a W_ab.
template <int Dim>
struct CurvaturePair {
  Real V_b;
  Vec<Dim> n_a, n_b;   // unit normals (zero where not reliable)
  Real both_reliable;  // min(N_a, N_b): 1 or 0
  Vec<Dim> r_ab, grad_W;
  Real W;
};

// The curvature formulas, selected at compile time by compute_curvature<Form>: each has a Sum
// over neighbours, add() for one pair and kappa() for the result at a reliable particle.

// Simple divergence, R 4.11: kappa_a = -sum_b V_b n^_b . grad_a W_ab.
struct SimpleDivergenceCurvature {
  struct Sum { Real div = 0; };
  template <int Dim>
  static void add(Sum& s, const CurvaturePair<Dim>& p) { s.div += p.V_b * p.n_b.dot(p.grad_W); }
  template <int Dim>
  static Real kappa(const Sum& s) { return -s.div; }
};

// Difference-form divergence, R 4.12: kappa_a = -sum_b V_b (n^_b - n^_a) . grad_a W_ab.
struct DifferenceDivergenceCurvature {
  struct Sum { Real div = 0; };
  template <int Dim>
  static void add(Sum& s, const CurvaturePair<Dim>& p) { s.div += p.V_b * (p.n_b - p.n_a).dot(p.grad_W); }
  template <int Dim>
  static Real kappa(const Sum& s) { return -s.div; }
};

// Morris 2000 corrected curvature, R 4.15-4.17: kappa_a = -[sum_b min(N_a,N_b) V_b (n^_b - n^_a) .
// grad_a W_ab] / f_a, f_a = sum_b min(N_a,N_b) V_b W_ab (f_a >= V_a W(0) > 0: a counts itself).
struct MorrisCorrectedCurvature {
  struct Sum { Real div = 0, f = 0; };
  template <int Dim>
  static void add(Sum& s, const CurvaturePair<Dim>& p) {
    s.div += p.both_reliable * p.V_b * (p.n_b - p.n_a).dot(p.grad_W);
    s.f += p.both_reliable * p.V_b * p.W;
  }
  template <int Dim>
  static Real kappa(const Sum& s) { return -s.div / s.f; }
};

// Adami, Hu & Adams 2010 reproducing divergence (their Eq. 20), in our sign convention:
// kappa_a = -d [sum_b V_b (n^_a - n^_b) . grad_a W_ab] / [sum_b V_b r_ab . grad_a W_ab], exact for a
// linear field where the moment matrix sum_b V_b r_ba (x) grad_a W_ab is isotropic. Both sums run
// over pairs with reliable normals, as in R 4.15-4.17, so n^ = 0 outside the band is not taken as
// data. A reliable particle without a reliable neighbour has no estimate: kappa = 0 there.
struct Adami2010Curvature {
  struct Sum { Real div = 0, moment = 0; };
  template <int Dim>
  static void add(Sum& s, const CurvaturePair<Dim>& p) {
    s.div += p.both_reliable * p.V_b * (p.n_a - p.n_b).dot(p.grad_W);
    s.moment += p.both_reliable * p.V_b * p.r_ab.dot(p.grad_W);
  }
  template <int Dim>
  static Real kappa(const Sum& s) { return s.moment != 0 ? -Dim * s.div / s.moment : 0; }
};

}  // namespace sphst
