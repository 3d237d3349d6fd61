#include "studies/geometry_case.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "interface/geometry_stages.hpp"
#include "kernels/kernel.hpp"
#include "neighbours/cell_grid.hpp"

namespace sphst::study {

std::string normal_variant_name(NormalVariant variant) {
  switch (variant) {
    case NormalVariant::raw: return "raw";
    case NormalVariant::difference: return "difference";
    case NormalVariant::difference_bonet_lok: return "difference_bonet_lok";
  }
  throw std::invalid_argument("normal_variant_name: invalid NormalVariant");
}

std::string curvature_form_name(CurvatureForm form) {
  switch (form) {
    case CurvatureForm::simple: return "simple";
    case CurvatureForm::difference: return "difference";
    case CurvatureForm::morris_corrected: return "morris_corrected";
    case CurvatureForm::adami2010: return "adami2010";
  }
  throw std::invalid_argument("curvature_form_name: invalid CurvatureForm");
}

template <int Dim>
std::vector<CaseResult> run_case(const ExactInterface<Dim>& shape, const GeometryCase& c,
                                 const std::vector<CurvatureForm>& forms) {
  Particles<Dim> particles = arrange_particles(shape, c.dx, c.arrangement);
  const Real h_normal = c.hdx_normal * c.dx, h_curvature = c.hdx_curvature * c.dx;
  return with_kernel<Dim>(c.kernel, h_normal, [&](const auto& kernel_normal) {
    const std::decay_t<decltype(kernel_normal)> kernel_curvature(h_curvature);
    CellGrid<Dim> grid(shape.domain(), std::max(kernel_normal.support(), kernel_curvature.support()));
    ParticleReorderer<Dim>().apply(particles, grid.build(particles.position));
    InterfaceFields<Dim> fields;
    const NormalForm form = c.normal == NormalVariant::raw ? NormalForm::raw : NormalForm::difference;
    compute_interface_normals(particles, grid, kernel_normal, form, c.reliable_eps, fields,
                              c.normal == NormalVariant::difference_bonet_lok);
    const Real reach = 2 * kernel_normal.support();
    Index spurious = 0;
    for (Index a = 0; a < particles.owned; ++a) {
      const auto s = static_cast<std::size_t>(a);
      spurious += fields.reliable[s] && !(std::abs(shape.closest(particles.position[s]).distance) < reach);
    }
    std::vector<CaseResult> results;
    for (CurvatureForm curvature : forms) {
      with_curvature_form(curvature, [&]<class Form>() {
        compute_curvature<Form>(particles, grid, kernel_curvature, fields);
      });
      results.push_back({curvature, particles.owned, spurious, measure_errors(particles, fields, shape, reach),
                         measure_errors(particles, fields, shape, h_normal)});
    }
    return results;
  });
}

template std::vector<CaseResult> run_case<2>(const ExactInterface<2>&, const GeometryCase&, const std::vector<CurvatureForm>&);
template std::vector<CaseResult> run_case<3>(const ExactInterface<3>&, const GeometryCase&, const std::vector<CurvatureForm>&);

}  // namespace sphst::study
