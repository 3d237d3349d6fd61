#pragma once
// The numbers one evaluation reads, derived once from the scene: the kernel type, the smoothing
// length and support of each kernel stage (the flow's h = hdx dx, docs/formulation.md §1; the
// interface's normal stage hdx_normal dx and curvature stage hdx_curvature dx, §3), the largest
// support the evaluation needs (the neighbour lists' radius), the two-phase sigma, reliable_eps
// and dx. FluidModel holds one; the interface geometry and the surface-tension models read it
// (SurfaceTensionInputs). with_stage_kernel is the one place a stage's kernel type is dispatched.
#include <utility>

#include "kernels/kernel.hpp"
#include "scene/scene_config.hpp"

namespace sphst {

struct KernelStage {
  Real h = 0;        // smoothing length
  Real support = 0;  // the kernel's support radius at h
};

struct EvaluationContext {
  KernelType kernel{};
  KernelStage flow, normal, curvature;
  Real interface_support = 0;  // the larger of the two interface stages' supports
  Real support = 0;            // the flow's, or with surface tension the largest of all stages'
  Real sigma = 0;              // two phases (three or more: each phase's sigma_k comes with its geometry)
  Real reliable_eps = 0;       // |n| h_normal > reliable_eps marks a reliable normal (R 4.13)
  Real dx = 0;
};

EvaluationContext make_evaluation_context(const SceneConfig& scene);

// fn(kernel): the scene's kernel type at the stage's smoothing length.
template <int Dim, class Fn>
decltype(auto) with_stage_kernel(const EvaluationContext& context, const KernelStage& stage, Fn&& fn) {
  return with_kernel<Dim>(context.kernel, stage.h, std::forward<Fn>(fn));
}

}  // namespace sphst
