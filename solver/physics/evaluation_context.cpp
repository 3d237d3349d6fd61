#include "physics/evaluation_context.hpp"

#include <algorithm>

namespace sphst {
namespace {

KernelStage kernel_stage(KernelType type, Real h) {
  // The support is a property of the kernel's shape, the same in every dimension.
  return {h, with_kernel<2>(type, h, [](const auto& kernel) { return kernel.support(); })};
}

}  // namespace

EvaluationContext make_evaluation_context(const SceneConfig& scene) {
  EvaluationContext context;
  context.kernel = scene.kernel;
  context.flow = kernel_stage(scene.kernel, scene.h());
  context.normal = kernel_stage(scene.kernel, scene.interface.hdx_normal * scene.dx);
  context.curvature = kernel_stage(scene.kernel, scene.interface.hdx_curvature * scene.dx);
  context.interface_support = std::max(context.normal.support, context.curvature.support);
  context.support = scene.physics.surface_tension.model == SurfaceTensionModel::none
                        ? context.flow.support
                        : std::max(context.flow.support, context.interface_support);
  context.sigma = scene.physics.surface_tension.sigma;
  context.reliable_eps = scene.interface.reliable_eps;
  context.dx = scene.dx;
  return context;
}

}  // namespace sphst
