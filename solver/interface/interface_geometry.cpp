#include "interface/interface_geometry.hpp"

#include <type_traits>

#include "interface/geometry_stages.hpp"
#include "kernels/kernel.hpp"

namespace sphst {
namespace {

template <int Dim, class Neighbours>
void context_interface_geometry(const EvaluationContext& context, const InterfaceConfig& forms,
                                const Particles<Dim>& particles, const Neighbours& neighbours,
                                InterfaceFields<Dim>& fields, std::span<const Real> color) {
  with_stage_kernel<Dim>(context, context.normal, [&](const auto& kernel_normal) {
    const std::decay_t<decltype(kernel_normal)> kernel_curvature(context.curvature.h);
    compute_interface_geometry(particles, neighbours, kernel_normal, kernel_curvature, forms, fields, color);
  });
}

}  // namespace

template <int Dim>
void compute_interface_geometry(const EvaluationContext& context, const InterfaceConfig& forms,
                                const Particles<Dim>& particles, const CellGrid<Dim>& grid, InterfaceFields<Dim>& fields,
                                std::span<const Real> color) {
  context_interface_geometry(context, forms, particles, grid, fields, color);
}

template <int Dim>
void compute_interface_geometry(const EvaluationContext& context, const InterfaceConfig& forms,
                                const Particles<Dim>& particles, const NeighbourList<Dim>& neighbours,
                                InterfaceFields<Dim>& fields, std::span<const Real> color) {
  context_interface_geometry(context, forms, particles, neighbours, fields, color);
}

template void compute_interface_geometry<2>(const EvaluationContext&, const InterfaceConfig&, const Particles<2>&,
                                            const CellGrid<2>&, InterfaceFields<2>&, std::span<const Real>);
template void compute_interface_geometry<3>(const EvaluationContext&, const InterfaceConfig&, const Particles<3>&,
                                            const CellGrid<3>&, InterfaceFields<3>&, std::span<const Real>);
template void compute_interface_geometry<2>(const EvaluationContext&, const InterfaceConfig&, const Particles<2>&,
                                            const NeighbourList<2>&, InterfaceFields<2>&, std::span<const Real>);
template void compute_interface_geometry<3>(const EvaluationContext&, const InterfaceConfig&, const Particles<3>&,
                                            const NeighbourList<3>&, InterfaceFields<3>&, std::span<const Real>);

}  // namespace sphst
