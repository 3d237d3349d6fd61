#pragma once
// The interface-geometry stages (docs/formulation.md §3), templated on the kernel K (which fixes the
// dimension) and on the neighbour search; each stage is one gather sweep (gather.hpp) over the
// pair formulas of geometry_pairs.hpp:
//   compute_volumes              m, rho                     -> volume
//   compute_smoothed_color       volume, colour             -> color_smoothed        R 4.9
//   compute_raw_normals          volume, colour             -> normal                R 4.8
//   compute_difference_normals   volume, color_smoothed     -> normal                R 4.10
//   finish_normals               normal                     -> normal_magnitude, reliable, unit_normal
//                                                                                     R 3.6, 4.13-4.14
//   compute_curvature<Form>      volume, unit_normal, reliable -> kappa               R 4.11/4.12/4.15-4.17, Adami 2010
// the general gradient operators behind the normals (raw and difference form, Bonet-Lok
// corrected), and the two stages in order: compute_interface_normals, compute_interface_geometry.
// The colour is the particles' (0 on phase 0, 1 elsewhere) unless a stage is given another one
// (one phase's colour C_k in a scene with three or more phases). Every stage's kernel brings its own h. W and F vanish from kernel.support() on, so one cell
// grid built for the largest support in use serves every stage; a smaller one is refused.
// Loops run over the owned particles and write only their own particle.
#include <Eigen/LU>
#include <span>
#include <stdexcept>
#include <string>

#include "interface/gather.hpp"
#include "interface/geometry_pairs.hpp"
#include "interface/interface_fields.hpp"
#include "particles/particles.hpp"
#include "scene/interface_config.hpp"

namespace sphst {

template <class Neighbours, class K>
void require_support(const Neighbours& neighbours, const K& kernel) {
  if (neighbours.support() < kernel.support())
    throw std::invalid_argument("interface geometry: the neighbour search radius " + std::to_string(neighbours.support()) +
                                " is smaller than the kernel support " + std::to_string(kernel.support()));
}

// V_a = m_a / rho_a.
template <int Dim>
void compute_volumes(const Particles<Dim>& p, InterfaceFields<Dim>& g) {
  for_each_owned_particle(p.owned, [&](Index a) {
    const auto s = static_cast<std::size_t>(a);
    g.volume[s] = p.mass[s] / p.density[s];
  });
}

// The colour a stage uses: `color` when given, else the particles' p.color.
template <int Dim>
std::span<const Real> stage_color(const Particles<Dim>& p, std::span<const Real> color) {
  return color.empty() ? std::span<const Real>(p.color) : color;
}

// Smoothed colour c~_a = sum_b V_b c_b W_ab (R 4.9).
template <class K, class Neighbours>
void compute_smoothed_color(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel,
                            InterfaceFields<K::dim>& g, std::span<const Real> color = {}) {
  constexpr int Dim = K::dim;
  require_support(neighbours, kernel);
  const std::span<const Real> c = stage_color(p, color);
  gather(
      neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, Real(0),
      [&](Real& sum, Index, Index b, const KernelPair<K>& k) {
        const auto sb = static_cast<std::size_t>(b);
        sum += smoothed_color_term(g.volume[sb], c[sb], k.W());
      },
      [&](Index a, Real sum) { g.color_smoothed[static_cast<std::size_t>(a)] = sum; });
}

// Raw gradient sum_b V_b f_b grad_a W_ab of a per-particle field f (R 4.8 for f = c).
template <class K, class Neighbours>
void raw_gradient(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel,
                  std::span<const Real> volume, std::span<const Real> field, std::span<Vec<K::dim>> gradient) {
  constexpr int Dim = K::dim;
  require_support(neighbours, kernel);
  gather(
      neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, Vec<Dim>::Zero().eval(),
      [&](Vec<Dim>& sum, Index, Index b, const KernelPair<K>& k) {
        const auto sb = static_cast<std::size_t>(b);
        sum += raw_gradient_term<Dim>(volume[sb], field[sb], k.grad());
      },
      [&](Index a, const Vec<Dim>& sum) { gradient[static_cast<std::size_t>(a)] = sum; });
}

// The sums of the difference-form gradient of f at particle a: sum_b V_b (f_b - f_a) grad_a W_ab
// and, for the Bonet-Lok correction, L_a^-1 = sum_b V_b grad_a W_ab (x) r_ba.
template <int Dim>
struct DifferenceGradientSum {
  Vec<Dim> gradient = Vec<Dim>::Zero();
  Mat<Dim> moment = Mat<Dim>::Zero();
};

// Difference-form gradient of f (Monaghan 1992; R 4.10 for f = c~); with bonet_lok_corrected,
// multiplied by L_a = (sum_b V_b grad_a W_ab (x) r_ba)^-1 (Bonet & Lok 1999), which makes it exact
// for linear f on any arrangement whose L_a^-1 is invertible (at least Dim independent r_ab).
template <class K, class Neighbours>
void difference_gradient(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel,
                         std::span<const Real> volume, std::span<const Real> field, std::span<Vec<K::dim>> gradient,
                         bool bonet_lok_corrected = false) {
  constexpr int Dim = K::dim;
  require_support(neighbours, kernel);
  gather(
      neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, DifferenceGradientSum<Dim>{},
      [&](DifferenceGradientSum<Dim>& sum, Index a, Index b, const KernelPair<K>& k) {
        const auto sa = static_cast<std::size_t>(a), sb = static_cast<std::size_t>(b);
        const Vec<Dim> grad_W = k.grad();
        sum.gradient += difference_gradient_term<Dim>(volume[sb], field[sa], field[sb], grad_W);
        if (bonet_lok_corrected) sum.moment += bonet_lok_inverse_term<Dim>(volume[sb], grad_W, k.r_ab);
      },
      [&](Index a, const DifferenceGradientSum<Dim>& sum) {
        gradient[static_cast<std::size_t>(a)] =
            bonet_lok_corrected ? Vec<Dim>(sum.moment.partialPivLu().solve(sum.gradient)) : sum.gradient;
      });
}

// Raw normal n_a = sum_b V_b c_b grad_a W_ab (R 4.8).
template <class K, class Neighbours>
void compute_raw_normals(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel,
                         InterfaceFields<K::dim>& g, std::span<const Real> color = {}) {
  raw_gradient(p, neighbours, kernel, std::span<const Real>(g.volume), stage_color(p, color),
               std::span<Vec<K::dim>>(g.normal));
}

// Difference-form normal n_a = sum_b V_b (c~_b - c~_a) grad_a W_ab (R 4.10); needs color_smoothed.
template <class K, class Neighbours>
void compute_difference_normals(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel,
                                InterfaceFields<K::dim>& g, bool bonet_lok_corrected = false) {
  difference_gradient(p, neighbours, kernel, std::span<const Real>(g.volume), std::span<const Real>(g.color_smoothed),
                      std::span<Vec<K::dim>>(g.normal), bonet_lok_corrected);
}

// Surface delta |n_a| (R 3.6), reliability N_a with eps = reliable_eps / h (R 4.13) and the unit
// normal (R 4.14), from g.normal; h is that of the normal stage.
template <int Dim>
void finish_normals(Index owned, Real reliable_eps, Real h_normal, InterfaceFields<Dim>& g) {
  const Real eps = reliable_eps / h_normal;
  for_each_owned_particle(owned, [&](Index a) {
    const auto s = static_cast<std::size_t>(a);
    const Real magnitude = g.normal[s].norm();
    const bool reliable = is_reliable_normal(magnitude, eps);
    g.normal_magnitude[s] = magnitude;
    g.reliable[s] = reliable ? 1 : 0;
    g.unit_normal[s] = reliable_unit_normal<Dim>(g.normal[s], magnitude, reliable);
  });
}

// kappa_a by the curvature formula Form (geometry_pairs.hpp) at reliable particles, 0 elsewhere.
template <class Form, class K, class Neighbours>
void compute_curvature(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel,
                       InterfaceFields<K::dim>& g) {
  constexpr int Dim = K::dim;
  require_support(neighbours, kernel);
  gather(
      neighbours, kernel, std::span<const Vec<Dim>>(p.position), p.owned, typename Form::Sum{},
      [&](typename Form::Sum& sum, Index a, Index b, const KernelPair<K>& k) {
        const auto sa = static_cast<std::size_t>(a), sb = static_cast<std::size_t>(b);
        Form::add(sum, CurvaturePair<Dim>{g.volume[sb], g.unit_normal[sa], g.unit_normal[sb], Real(g.reliable[sb]),
                                          k.r_ab, k.grad(), k.W()});
      },
      [&](Index a, const typename Form::Sum& sum) {
        const auto sa = static_cast<std::size_t>(a);
        g.kappa[sa] = g.reliable[sa] ? Form::template kappa<Dim>(sum) : 0;
      },
      [&](Index a) { return g.reliable[static_cast<std::size_t>(a)] != 0; });
}

// Calls fn.template operator()<Form>() with the formula type named by form.
template <class Fn>
decltype(auto) with_curvature_form(CurvatureForm form, Fn&& fn) {
  switch (form) {
    case CurvatureForm::simple: return fn.template operator()<SimpleDivergenceCurvature>();
    case CurvatureForm::difference: return fn.template operator()<DifferenceDivergenceCurvature>();
    case CurvatureForm::morris_corrected: return fn.template operator()<MorrisCorrectedCurvature>();
    case CurvatureForm::adami2010: return fn.template operator()<Adami2010Curvature>();
  }
  throw std::invalid_argument("with_curvature_form: invalid CurvatureForm");
}

// The normal stage with kernel_normal (its h is the stage's): volumes, smoothed colour, the
// normal in the given form, |n|, reliability with eps = reliable_eps / h and unit normals. With
// bonet_lok_corrected the difference-form normal is multiplied by L_a (a comparison the
// geometry study makes; no scene key selects it); the raw form has no such correction. `color`:
// see stage_color.
template <class K, class Neighbours>
void compute_interface_normals(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel_normal,
                               NormalForm form, Real reliable_eps, InterfaceFields<K::dim>& g,
                               bool bonet_lok_corrected = false, std::span<const Real> color = {}) {
  if (bonet_lok_corrected && form != NormalForm::difference)
    throw std::invalid_argument("compute_interface_normals: the Bonet-Lok correction applies to the difference form");
  g.resize(p.size());
  compute_volumes(p, g);
  compute_smoothed_color(p, neighbours, kernel_normal, g, color);
  switch (form) {
    case NormalForm::raw: compute_raw_normals(p, neighbours, kernel_normal, g, color); break;
    case NormalForm::difference: compute_difference_normals(p, neighbours, kernel_normal, g, bonet_lok_corrected); break;
  }
  finish_normals(p.owned, reliable_eps, kernel_normal.h(), g);
}

// The whole geometry: the normal stage with kernel_normal and the normal form and reliable_eps
// of config, then the curvature form of config with kernel_curvature. `neighbours` must reach
// the larger of the two supports. `color`: see stage_color.
template <class K, class Neighbours>
void compute_interface_geometry(const Particles<K::dim>& p, const Neighbours& neighbours, const K& kernel_normal,
                                const K& kernel_curvature, const InterfaceConfig& config,
                                InterfaceFields<K::dim>& g, std::span<const Real> color = {}) {
  require_support(neighbours, kernel_curvature);  // before any work, as the normal stage checks its own
  compute_interface_normals(p, neighbours, kernel_normal, config.normal, config.reliable_eps, g, false, color);
  with_curvature_form(config.curvature, [&]<class Form>() {
    compute_curvature<Form>(p, neighbours, kernel_curvature, g);
  });
}

}  // namespace sphst
