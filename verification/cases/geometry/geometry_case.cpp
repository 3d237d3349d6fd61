#include "geometry_case.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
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

namespace {

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// fn repeated: the number of calls per batch doubled until a batch lasts batch_seconds, then five
// batches of it (StageCost).
template <class Fn>
StageCost time_stage(Real batch_seconds, Fn&& fn) {
  StageCost cost{0, 0, 1};
  for (;;) {
    const double start = wall_now();
    for (Index i = 0; i < cost.calls; ++i) fn();
    if (wall_now() - start >= batch_seconds) break;
    cost.calls *= 2;
  }
  std::vector<double> wall, cpu;
  for (int batch = 0; batch < 5; ++batch) {
    const double start = wall_now(), start_cpu = cpu_now();
    for (Index i = 0; i < cost.calls; ++i) fn();
    wall.push_back((wall_now() - start) / static_cast<double>(cost.calls));
    cpu.push_back((cpu_now() - start_cpu) / static_cast<double>(cost.calls));
  }
  cost.wall_seconds = median(wall);
  cost.cpu_seconds = median(cpu);
  return cost;
}

}  // namespace

template <int Dim>
std::vector<CaseResult> run_case(const ExactInterface<Dim>& shape, const GeometryCase& c,
                                 const std::vector<CurvatureForm>& forms, Real batch_seconds) {
  Particles<Dim> particles = arrange_particles(shape, c.dx, c.arrangement);
  const Real h_normal = c.hdx_normal * c.dx, h_curvature = c.hdx_curvature * c.dx;
  return with_kernel<Dim>(c.kernel, h_normal, [&](const auto& kernel_normal) {
    const std::decay_t<decltype(kernel_normal)> kernel_curvature(h_curvature);
    CellGrid<Dim> grid(shape.domain(), std::max(kernel_normal.support(), kernel_curvature.support()));
    ParticleReorderer<Dim>().apply(particles, grid.build(particles.position));
    InterfaceFields<Dim> fields;
    const NormalForm form = c.normal == NormalVariant::raw ? NormalForm::raw : NormalForm::difference;
    auto normals = [&] {
      compute_interface_normals(particles, grid, kernel_normal, form, c.reliable_eps, fields,
                                c.normal == NormalVariant::difference_bonet_lok);
    };
    normals();
    CaseCost cost;
    if (batch_seconds > 0) {
      cost.normals = time_stage(batch_seconds, normals);
      const Real s_normal = kernel_normal.support() * kernel_normal.support(),
                 s_curvature = kernel_curvature.support() * kernel_curvature.support();
      for (Index a = 0; a < particles.owned; ++a)
        grid.for_each_neighbour(a, std::span<const Vec<Dim>>(particles.position), [&](Index, const Vec<Dim>&, Real r2) {
          cost.pairs_normal += r2 < s_normal;
          cost.pairs_curvature += r2 < s_curvature;
        });
    }
    const Real reach = 2 * kernel_normal.support();
    Index spurious = 0;
    for (Index a = 0; a < particles.owned; ++a) {
      const auto s = static_cast<std::size_t>(a);
      spurious += fields.reliable[s] && !(std::abs(shape.closest(particles.position[s]).distance) < reach);
    }
    std::vector<CaseResult> results;
    for (CurvatureForm curvature : forms) {
      auto kappa = [&] {
        with_curvature_form(curvature, [&]<class Form>() {
          compute_curvature<Form>(particles, grid, kernel_curvature, fields);
        });
      };
      kappa();
      if (batch_seconds > 0) cost.curvature = time_stage(batch_seconds, kappa);
      results.push_back({curvature, particles.owned, spurious, measure_errors(particles, fields, shape, reach),
                         measure_errors(particles, fields, shape, h_normal), cost});
    }
    return results;
  });
}

template std::vector<CaseResult> run_case<2>(const ExactInterface<2>&, const GeometryCase&, const std::vector<CurvatureForm>&,
                                             Real);
template std::vector<CaseResult> run_case<3>(const ExactInterface<3>&, const GeometryCase&, const std::vector<CurvatureForm>&,
                                             Real);

}  // namespace sphst::study
