#pragma once
// One case of the geometry studies: a shape, an arrangement, dx, a kernel, the per-stage hdx and
// a normal form; the geometry is computed once per curvature form asked for (the normal stage is
// shared), and each is measured against the exact interface.
#include <string>
#include <vector>

#include "kernels/kernel_type.hpp"
#include "scene/interface_config.hpp"
#include "exact_interfaces.hpp"
#include "geometry_errors.hpp"
#include "particle_arrangements.hpp"

namespace sphst::study {

// The normal forms compared: the scene's two (R 4.8, R 4.10) and the difference form with the
// Bonet-Lok correction.
enum class NormalVariant { raw, difference, difference_bonet_lok };
std::string normal_variant_name(NormalVariant variant);
std::string curvature_form_name(CurvatureForm form);

struct GeometryCase {
  ArrangementSpec arrangement;
  Real dx = 0;
  KernelType kernel = KernelType::quintic;
  Real hdx_normal = 0, hdx_curvature = 0;
  Real reliable_eps = 0.01;  // in units of 1 / h_normal
  NormalVariant normal = NormalVariant::difference;
};

// The cost of one geometry evaluation (the geometry study's cost subsets): a stage repeated in
// batches of `calls` calls, each batch lasting at least the batch time asked for (far above the
// clock's resolution); the wall and CPU seconds per call are the medians over five batches. The
// grid is built before and not timed (a simulation shares it with the flow).
struct StageCost {
  Real wall_seconds = 0, cpu_seconds = 0;  // per call
  Index calls = 0;                         // per batch
};

struct CaseCost {
  StageCost normals, curvature;  // the normal stage (shared by the forms) and one curvature form
  // Neighbour pairs (a, b), a itself included, with |r_ab| below each stage's support: the work
  // of one sweep over the pairs, independent of the machine.
  Index pairs_normal = 0, pairs_curvature = 0;
};

// The normal of R 4.8 / R 4.10 can differ from zero only within twice the normal stage's support
// of the colour jump (the difference form differences c~, itself a sum over one support), so a
// reliable normal farther from the interface is noise of the arrangement (a particle volume
// sum that is not a partition of unity), not interface geometry: it is counted as spurious.
struct CaseResult {
  CurvatureForm curvature;
  Index particles = 0;
  Index spurious = 0;       // reliable particles farther than 2 support(h_normal) from the interface
  GeometryErrors reliable;  // over the other reliable particles
  GeometryErrors near;      // over the reliable particles within h_normal of the interface
  CaseCost cost;            // zero unless run_case was asked to time the stages
};

// Builds the particles, sorts them by cell, computes and measures; one result per form. With
// batch_seconds > 0 it also times the normal stage and each curvature form (CaseResult::cost).
template <int Dim>
std::vector<CaseResult> run_case(const ExactInterface<Dim>& shape, const GeometryCase& c,
                                 const std::vector<CurvatureForm>& forms, Real batch_seconds = 0);

}  // namespace sphst::study
