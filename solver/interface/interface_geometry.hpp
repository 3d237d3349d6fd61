#pragma once
// Interface geometry of a scene (docs/formulation.md §3): the run-time choices of the scene (the
// kernel and the two stages' h of its EvaluationContext, the normal and curvature forms and
// reliable_eps of its InterfaceConfig) dispatched once into the templated stages of
// geometry_stages.hpp. The entry point for `sphst geometry` and for the time loop.
#include <span>

#include "interface/interface_fields.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"
#include "physics/evaluation_context.hpp"
#include "scene/interface_config.hpp"

namespace sphst {

// Computes every field of `fields` (resized to the particles) for the owned particles, which
// must be in the order of the last grid.build() (the grid's, or the one the list was built
// from). Throws std::invalid_argument if the search radius is smaller than
// context.interface_support. The colour is the particles' unless `color` is given (one value per
// particle: the colour C_k of one phase in a scene with three or more phases).
template <int Dim>
void compute_interface_geometry(const EvaluationContext& context, const InterfaceConfig& forms,
                                const Particles<Dim>& particles, const CellGrid<Dim>& grid, InterfaceFields<Dim>& fields,
                                std::span<const Real> color = {});
template <int Dim>
void compute_interface_geometry(const EvaluationContext& context, const InterfaceConfig& forms,
                                const Particles<Dim>& particles, const NeighbourList<Dim>& neighbours,
                                InterfaceFields<Dim>& fields, std::span<const Real> color = {});

}  // namespace sphst
