#pragma once
// CSF surface tension of Morris (2000) (R 4.18, Brackbill et al. 1992): a per-particle force
// (sigma/rho) kappa n from the interface geometry; no pair loop of its own. Not momentum-
// conserving: its drift is measured by the tests, not zero by construction.
#include "physics/sweep.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {

template <int Dim, class Neighbours = NeighbourList<Dim>>
void add_csf_acceleration(const SurfaceTensionInputs<Dim, Neighbours>& in, std::span<Vec<Dim>> acceleration) {
  const Particles<Dim>& p = in.particles;
  const InterfaceFields<Dim>& g = in.geometry;
  for_each_owned_particle(p.owned, [&](Index a) {
    const auto s = static_cast<std::size_t>(a);
    acceleration[s] += csf_acceleration<Dim>(in.sigma, p.density[s], g.kappa[s], g.normal[s]);
  });
}

}  // namespace sphst
