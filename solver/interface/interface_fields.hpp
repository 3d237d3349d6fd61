#pragma once
// Per-particle interface geometry (docs/formulation.md §3), one array per quantity, indexed like the
// particle arrays. Recomputed from the particles whenever it is needed (after a reorder), so it
// is never reordered itself.
#include <cstdint>
#include <vector>

#include "core/named_arrays.hpp"
#include "core/types.hpp"

namespace sphst {

template <int Dim>
struct InterfaceFields : NamedArrays<InterfaceFields<Dim>> {
  std::vector<Real> volume;              // V_a = m_a / rho_a, used by every stage
  std::vector<Real> color_smoothed;      // c~_a (R 4.9)
  std::vector<Vec<Dim>> normal;          // n_a (R 4.8 or R 4.10): points into colour 1
  std::vector<Real> normal_magnitude;    // |n_a|, the surface delta (R 3.6)
  std::vector<std::uint8_t> reliable;    // N_a (R 4.13): 1 if |n_a| > eps, else 0
  std::vector<Vec<Dim>> unit_normal;     // n^_a (R 4.14): n_a / |n_a| where reliable, else 0
  std::vector<Real> kappa;               // curvature -div n^ (+1/R on a colour-1 disc); 0 where not reliable

  void resize(Index n) {
    const auto size = static_cast<std::size_t>(n);
    volume.resize(size);
    color_smoothed.resize(size);
    normal.resize(size);
    normal_magnitude.resize(size);
    reliable.resize(size);
    unit_normal.resize(size);
    kappa.resize(size);
  }

  // Every array (a checkpoint stores them with the rates): see NamedArrays.
  template <class Self, class Fn>
  static void visit_arrays(Self& f, Fn& fn) {
    fn("volume", f.volume); fn("color_smoothed", f.color_smoothed); fn("normal", f.normal);
    fn("normal_magnitude", f.normal_magnitude); fn("reliable", f.reliable); fn("unit_normal", f.unit_normal);
    fn("kappa", f.kappa);
  }
};

}  // namespace sphst
