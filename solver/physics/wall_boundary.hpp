#pragma once
// Fixed wall particles (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057): before the forces of
// each evaluation every wall particle w takes from the fluid particles f within its support
//   p_w = (sum_f p_f W_wf + g . sum_f rho_f r_wf W_wf) / sum_f W_wf    (Adami Eq. 27, a fixed wall: a_w = 0),
//   v_w = 2 v_wall - sum_f v_f W_wf / sum_f W_wf, v_wall = 0            (Adami Eqs. 22-23: no slip),
// r_wf = x_w - x_f, the density of p_w under the EOS of the phase of its nearest fluid particle
// (the phase it then carries: Adami Eq. 28 for one fluid), the mass rho_w V_w of that density in
// its lattice volume V_w, and the Shepard mean of the fluid's colour (so a wall neither adds nor
// removes colour: the interface geometry sees the adjacent fluid continue into the wall, a
// neutral 90-degree contact). The fluid's pressure, viscous, continuity and density sums then
// treat wall particles as neighbours like any other. A wall particle with no fluid neighbour
// keeps p = 0 and its phase's rest density.
#include <limits>

#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"
#include "physics/equation_of_state.hpp"

namespace sphst {

// The wall particles [owned, owned + walls) from the fluid particles [0, owned) that
// `wall_neighbours` lists for them (NeighbourList::build_for_points). Each wall writes only its
// own entries.
template <class Kernel, int Dim>
void update_wall_particles(const Kernel& kernel, const NeighbourList<Dim>& wall_neighbours, Particles<Dim>& p,
                           const EquationOfState& eos, const Vec<Dim>& gravity, Real wall_volume) {
#pragma omp parallel for schedule(static)
  for (Index w = p.owned; w < p.owned + p.walls; ++w) {
    const auto sw = static_cast<std::size_t>(w);
    Real sum_W = 0, sum_pW = 0, sum_cW = 0, nearest = std::numeric_limits<Real>::infinity();
    Vec<Dim> sum_rho_rW = Vec<Dim>::Zero(), sum_vW = Vec<Dim>::Zero();
    std::int32_t phase = p.phase[sw];
    wall_neighbours.for_each_pair(w, [&](Index f, const Vec<Dim>& r_wf, Real r) {
      const auto sf = static_cast<std::size_t>(f);
      const Real W = kernel.W(r);
      sum_W += W;
      sum_pW += p.pressure[sf] * W;
      sum_rho_rW += p.density[sf] * W * r_wf;
      sum_vW += W * p.velocity[sf];
      sum_cW += W * p.color[sf];
      if (r < nearest) nearest = r, phase = p.phase[sf];
    });
    p.phase[sw] = phase;
    if (sum_W > 0) {
      p.pressure[sw] = (sum_pW + gravity.dot(sum_rho_rW)) / sum_W;
      p.velocity[sw] = -sum_vW / sum_W;
      p.color[sw] = sum_cW / sum_W;
    } else {
      p.pressure[sw] = 0;
      p.velocity[sw].setZero();
    }
    p.density[sw] = eos.density(phase, p.pressure[sw]);
    p.mass[sw] = p.density[sw] * wall_volume;
  }
}

}  // namespace sphst
