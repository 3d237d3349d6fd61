#include "interface/interface_geometry.hpp"

#include <algorithm>

#include "interface/geometry_stages.hpp"
#include "kernels/kernel.hpp"

namespace sphst {

Real normal_stage_h(const SceneConfig& scene) { return scene.interface.hdx_normal * scene.dx; }
Real curvature_stage_h(const SceneConfig& scene) { return scene.interface.hdx_curvature * scene.dx; }

Real interface_support(const SceneConfig& scene) {
  auto support = [](const auto& kernel) { return kernel.support(); };
  // The support is a property of the shape, the same in every dimension.
  return std::max(with_kernel<2>(scene.kernel, normal_stage_h(scene), support),
                  with_kernel<2>(scene.kernel, curvature_stage_h(scene), support));
}

namespace {

template <int Dim, class Neighbours>
void scene_interface_geometry(const SceneConfig& scene, const Particles<Dim>& particles, const Neighbours& neighbours,
                              InterfaceFields<Dim>& fields, std::span<const Real> color) {
  with_kernel<Dim>(scene.kernel, normal_stage_h(scene), [&](const auto& kernel_normal) {
    const std::decay_t<decltype(kernel_normal)> kernel_curvature(curvature_stage_h(scene));
    compute_interface_geometry(particles, neighbours, kernel_normal, kernel_curvature, scene.interface, fields, color);
  });
}

}  // namespace

template <int Dim>
void compute_interface_geometry(const SceneConfig& scene, const Particles<Dim>& particles, const CellGrid<Dim>& grid,
                                InterfaceFields<Dim>& fields, std::span<const Real> color) {
  scene_interface_geometry(scene, particles, grid, fields, color);
}

template <int Dim>
void compute_interface_geometry(const SceneConfig& scene, const Particles<Dim>& particles,
                                const NeighbourList<Dim>& neighbours, InterfaceFields<Dim>& fields,
                                std::span<const Real> color) {
  scene_interface_geometry(scene, particles, neighbours, fields, color);
}

template void compute_interface_geometry<2>(const SceneConfig&, const Particles<2>&, const CellGrid<2>&,
                                            InterfaceFields<2>&, std::span<const Real>);
template void compute_interface_geometry<3>(const SceneConfig&, const Particles<3>&, const CellGrid<3>&,
                                            InterfaceFields<3>&, std::span<const Real>);
template void compute_interface_geometry<2>(const SceneConfig&, const Particles<2>&, const NeighbourList<2>&,
                                            InterfaceFields<2>&, std::span<const Real>);
template void compute_interface_geometry<3>(const SceneConfig&, const Particles<3>&, const NeighbourList<3>&,
                                            InterfaceFields<3>&, std::span<const Real>);

}  // namespace sphst
