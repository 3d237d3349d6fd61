#pragma once
// Surface tension of a two-phase scene (docs/formulation.md §4; three or more phases: phase_wise.hpp): the model the scene names,
// registered in surface_tension.cpp (how to add one: docs/adding_a_surface_tension_model.md), each in its own file (csf_morris2000.hpp,
// stress_lafaurie1994.hpp, singularity_free_morris2000.hpp, variational_surface_energy.hpp). The interface geometry (colour,
// normals, curvature, docs/formulation.md §3) is computed first; a model then adds its
// acceleration and may replace the pressure the pressure force sees (p*). Called once per
// evaluation (a function pointer per evaluation, never per pair).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "interface/interface_fields.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"
#include "physics/evaluation_context.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

// What every model reads: the neighbour search is the solver's NeighbourList, or in a test
// anything the sweeps of interface/gather.hpp visit (the model functions are templates over it;
// the registry holds their NeighbourList instances).
template <int Dim, class Neighbours = NeighbourList<Dim>>
struct SurfaceTensionInputs {
  const Particles<Dim>& particles;
  const Neighbours& neighbours;
  const InterfaceFields<Dim>& geometry;
  const SceneConfig& scene;
  const EvaluationContext& context;  // the kernel stages (the pair sums use the curvature stage's)
  Real sigma;
};

// A registered model: its scene name and what it computes. add_acceleration adds to the
// acceleration; force_pressure (null for models that leave the pressure alone) replaces each
// owned particle's entry of `pressure`, which holds p on entry, by its p* computed from that
// entry: with three or more phases both are called once per phase (surface_tension/phase_wise.hpp)
// and their terms add up. pairwise_antisymmetric: its force is a sum of pair terms f_ab = -f_ba,
// so it conserves total momentum to round-off (what check_run_output and the conservation tests hold it to).
// compute_geometry (null: the interface geometry of docs/formulation.md §3) is a model's own geometry,
// computed in its place into the same fields from the colour (the particles', or C_k given as `color`);
// energy_gradient: the force is the exact gradient of the surface energy the diagnostics report, which
// needs a kernel that vanishes with its derivatives at the support (not the truncated Gaussian).
template <int Dim>
struct SurfaceTensionModelEntry {
  const char* name;
  void (*add_acceleration)(const SurfaceTensionInputs<Dim>& in, std::span<Vec<Dim>> acceleration);
  void (*force_pressure)(const SurfaceTensionInputs<Dim>& in, std::span<Real> pressure);
  bool pairwise_antisymmetric = false;
  void (*compute_geometry)(const SceneConfig& scene, const EvaluationContext& context, const Particles<Dim>& p,
                           const NeighbourList<Dim>& neighbours, std::span<const Real> color,
                           InterfaceFields<Dim>& geometry) = nullptr;
  bool energy_gradient = false;
};

// The entry for a model (throws std::invalid_argument for none).
template <int Dim>
const SurfaceTensionModelEntry<Dim>& surface_tension_model(SurfaceTensionModel model);

// The model whose registered name is `name` (throws std::invalid_argument for an unknown one).
SurfaceTensionModel surface_tension_model_named(std::string_view name);

// The registered names, comma-separated (for messages).
std::string registered_surface_tension_models();

// Every registered model, in registry order (what a study runs "each model" over).
std::vector<SurfaceTensionModel> all_surface_tension_models();

// Surface energy sigma sum_a V_a delta_s,a over owned particles (docs/formulation.md §2).
template <int Dim>
Real surface_energy(const Particles<Dim>& p, const InterfaceFields<Dim>& g, Real sigma);

}  // namespace sphst
