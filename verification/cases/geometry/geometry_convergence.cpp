// The interface-geometry convergence study (issue 4; docs/formulation.md §3, §6.2): for each shape,
// particle arrangement, kernel, per-stage hdx, normal form and curvature form, the errors of the
// normal angle and of kappa over the reliable particles (and over those within h_normal of the
// interface), the error of the interface-averaged curvature, at a sequence of resolutions dx
// halving either at fixed hdx or at fixed h, and the observed orders between them.
//
//   geometry_convergence --out DIR [--subset fast|full|cost|cost_fast] [--threads N]
//
// writes DIR/geometry_errors.csv (one row per case, resolution, curvature form and subset) and
// DIR/geometry_orders.csv (observed order of each error between successive resolutions, and the
// least-squares slope over all of them). Nothing is asserted here: the gates are in
// verification/test_interface_*.cpp. "fast" is the subset that ctest runs as a unit test.
// "cost" (and its short version "cost_fast") is the accuracy-cost study's circle (issue 7;
// verification/cases/accuracy_cost/section.py): the lattice disc over kernel x hdx x curvature form x resolution, each
// row of DIR/geometry_cost.csv the errors and the cost of one evaluation (geometry_case.hpp:
// CaseCost; run it with --threads 1), and no orders.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "io/atomic_file.hpp"
#include "app/cli.hpp"
#include "geometry_case.hpp"
#include "study_record.hpp"

namespace sphst::study {
namespace {

// A sequence of resolutions dx = 1/n (n in cells per unit length): at fixed hdx, or at fixed h
// (the hdx given at the first n, growing as n does).
struct Series {
  bool fixed_h = false;
  Real hdx_normal = 0, hdx_curvature = 0;
  std::vector<int> n;
};

struct Sweep {
  int dim = 2;
  std::function<std::unique_ptr<ExactInterface<2>>()> shape_2d;  // one of the two is set
  std::function<std::unique_ptr<ExactInterface<3>>()> shape_3d;
  std::vector<ArrangementSpec> arrangements;
  std::vector<KernelType> kernels;
  std::vector<NormalVariant> normals;
  std::vector<CurvatureForm> forms;
  std::vector<Series> series;
  std::vector<Real> reliable_eps{0.01};  // in units of 1 / h_normal
  Real batch_seconds = 0;                // > 0: each stage timed in batches this long (the cost subsets)
};

const ArrangementSpec lattice{Arrangement::lattice};
const ArrangementSpec jitter01{Arrangement::jittered, 0.1, 20240611};
const ArrangementSpec jitter02{Arrangement::jittered, 0.2, 20240611};
const ArrangementSpec rings{Arrangement::rings};
const std::vector<CurvatureForm> all_forms{CurvatureForm::simple, CurvatureForm::difference,
                                           CurvatureForm::morris_corrected, CurvatureForm::adami2010};
const std::vector<NormalVariant> all_normals{NormalVariant::raw, NormalVariant::difference,
                                             NormalVariant::difference_bonet_lok};
const std::vector<KernelType> all_kernels(all_kernel_types.begin(), all_kernel_types.end());

std::vector<Series> fixed_hdx_series(const std::vector<Real>& hdx, const std::vector<int>& n) {
  std::vector<Series> out;
  for (Real value : hdx) out.push_back({false, value, value, n});
  return out;
}

std::vector<Series> concat(std::vector<Series> a, const std::vector<Series>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<Sweep> fast_sweeps() {
  const std::vector<int> n{40, 80, 160};
  Sweep circle;
  circle.shape_2d = [] { return centred_ball<2>(); };
  circle.arrangements = {lattice, jitter01, rings};
  circle.kernels = {KernelType::quintic, KernelType::cubic};
  circle.normals = {NormalVariant::difference};
  circle.forms = {CurvatureForm::morris_corrected, CurvatureForm::adami2010};
  circle.series = concat(fixed_hdx_series({1.0, 1.5}, n), {{true, 1.0, 1.0, n}});
  return {circle};
}

std::vector<Sweep> full_sweeps() {
  const std::vector<int> n5{40, 80, 160, 320, 640}, n4{40, 80, 160, 320};
  const std::vector<Real> hdx{1.0, 1.3, 1.5, 2.0, 2.5, 3.0};
  const std::vector<Series> fixed_h{{true, 1.0, 1.0, n4}, {true, 1.5, 1.5, n4}};
  // The report's "varied h" (a larger h for the curvature than for the delta) and its opposite.
  const std::vector<Series> staged{{false, 1.0, 1.5, n4}, {false, 1.5, 1.0, n4}, {false, 1.0, 2.0, n4}};

  Sweep circle;
  circle.shape_2d = [] { return centred_ball<2>(); };
  circle.arrangements = {lattice, jitter01, jitter02, rings};
  circle.kernels = all_kernels;
  circle.normals = all_normals;
  circle.forms = all_forms;
  circle.series = concat(concat(fixed_hdx_series(hdx, n5), fixed_h), staged);

  // A larger reliable_eps against the spurious normals of jittered arrangements.
  Sweep circle_eps = circle;
  circle_eps.arrangements = {lattice, jitter01, jitter02};
  circle_eps.kernels = {KernelType::quintic, KernelType::cubic};
  circle_eps.normals = {NormalVariant::difference};
  circle_eps.forms = {CurvatureForm::morris_corrected, CurvatureForm::adami2010};
  circle_eps.series = concat(fixed_hdx_series({1.0, 1.5}, n5), fixed_h);
  circle_eps.reliable_eps = {0.05, 0.1, 0.2};

  Sweep flat = circle;
  flat.shape_2d = [] { return flat_band(); };
  flat.arrangements = {lattice, jitter01};
  flat.series = concat(fixed_hdx_series(hdx, n4), fixed_h);

  Sweep sine = flat;
  sine.shape_2d = [] { return sine_band(); };

  Sweep sphere;
  sphere.dim = 3;
  sphere.shape_3d = [] { return centred_ball<3>(); };
  sphere.arrangements = {lattice, jitter01};
  sphere.kernels = {KernelType::quintic, KernelType::cubic, KernelType::wendland_c2};
  sphere.normals = {NormalVariant::raw, NormalVariant::difference};
  sphere.forms = all_forms;
  // At fixed h the 3D cost grows as (h/dx)^6: that series stops at h/dx = 2.
  sphere.series = concat(fixed_hdx_series({1.0, 1.5, 2.0}, {16, 32, 64}), {{true, 1.0, 1.0, {16, 24, 32}}});
  return {circle, circle_eps, flat, sine, sphere};
}

// The accuracy-cost study's circle: the lattice disc, the difference normal (the scene's
// default), every kernel and curvature form, hdx 1 to 3, 1/dx = 40 to 320.
std::vector<Sweep> cost_sweeps(bool fast) {
  Sweep circle;
  circle.shape_2d = [] { return centred_ball<2>(); };
  circle.arrangements = {lattice};
  circle.normals = {NormalVariant::difference};
  circle.kernels = fast ? std::vector<KernelType>{KernelType::cubic, KernelType::quintic, KernelType::wendland_c2}
                        : all_kernels;
  circle.forms = fast ? std::vector<CurvatureForm>{CurvatureForm::morris_corrected, CurvatureForm::adami2010} : all_forms;
  circle.series = fast ? fixed_hdx_series({1.0, 1.5}, {40, 80}) : fixed_hdx_series({1.0, 1.5, 2.0, 3.0}, {40, 80, 160, 320});
  circle.batch_seconds = fast ? 0.01 : 0.05;
  return {circle};
}

// One measured row, as written to geometry_errors.csv (geometry_cost.csv: with the cost).
struct Row {
  std::string shape, arrangement, kernel, normal, curvature, series;
  Real series_hdx_normal, series_hdx_curvature;  // the series' hdx at its coarsest dx
  Real reliable_eps;
  Real hdx_normal, hdx_curvature, dx;
  Index particles, spurious;
  std::string subset;
  Real kappa_scale;
  GeometryErrors e;
  CaseCost cost;
};

constexpr const char* errors_header =
    "shape,arrangement,kernel,normal,curvature,series,series_hdx_normal,series_hdx_curvature,reliable_eps,"
    "hdx_normal,hdx_curvature,dx,h_normal,h_curvature,particles,spurious,subset,count,kappa_scale,angle_l2,angle_linf,kappa_l2,"
    "kappa_linf,kappa_level_l2,kappa_level_linf,kappa_mean_error";

std::string csv_row(const Row& r) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "%s,%s,%s,%s,%s,%s,%g,%g,%g,%g,%g,%.17g,%.17g,%.17g,%lld,%lld,%s,%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                "%.17g\n",
                r.shape.c_str(), r.arrangement.c_str(), r.kernel.c_str(), r.normal.c_str(), r.curvature.c_str(),
                r.series.c_str(), r.series_hdx_normal, r.series_hdx_curvature, r.reliable_eps, r.hdx_normal,
                r.hdx_curvature, r.dx,
                r.hdx_normal * r.dx, r.hdx_curvature * r.dx, static_cast<long long>(r.particles),
                static_cast<long long>(r.spurious), r.subset.c_str(),
                static_cast<long long>(r.e.count), r.kappa_scale, r.e.angle_l2, r.e.angle_linf, r.e.kappa_l2,
                r.e.kappa_linf, r.e.kappa_level_l2, r.e.kappa_level_linf, r.e.kappa_mean_error);
  return text;
}

// The cost columns of geometry_cost.csv: wall_seconds and cpu_seconds are those of one evaluation
// (the normal stage and the row's curvature form), calls_* the calls per timed batch.
constexpr const char* cost_header =
    ",pairs_normal,pairs_curvature,calls_normal,calls_curvature,wall_seconds_normal,wall_seconds_curvature,wall_seconds,"
    "cpu_seconds";

std::string cost_columns(const CaseCost& c) {
  char text[512];
  std::snprintf(text, sizeof text, ",%lld,%lld,%lld,%lld,%.6g,%.6g,%.6g,%.6g\n", static_cast<long long>(c.pairs_normal),
                static_cast<long long>(c.pairs_curvature), static_cast<long long>(c.normals.calls),
                static_cast<long long>(c.curvature.calls), c.normals.wall_seconds, c.curvature.wall_seconds,
                c.normals.wall_seconds + c.curvature.wall_seconds, c.normals.cpu_seconds + c.curvature.cpu_seconds);
  return text;
}

// One row of the errors file (with the cost columns when the sweep is timed).
std::string output_row(const Row& r, bool timed) {
  std::string text = csv_row(r);
  if (timed) text.replace(text.size() - 1, 1, cost_columns(r.cost));
  return text;
}

// Observed orders: log(e_coarse / e_fine) / log(dx_coarse / dx_fine) for successive rows of
// one series, and the least-squares slope of log e against log dx over all of them.
std::string orders_csv(const std::vector<Row>& rows) {
  using Key = std::tuple<std::string, std::string, std::string, std::string, std::string, std::string, Real, Real,
                         Real, std::string>;
  std::map<Key, std::vector<const Row*>> groups;
  for (const Row& r : rows)
    groups[{r.shape, r.arrangement, r.kernel, r.normal, r.curvature, r.series, r.series_hdx_normal,
            r.series_hdx_curvature, r.reliable_eps, r.subset}]
        .push_back(&r);
  const std::vector<std::pair<const char*, Real GeometryErrors::*>> metrics{
      {"angle_l2", &GeometryErrors::angle_l2},   {"angle_linf", &GeometryErrors::angle_linf},
      {"kappa_l2", &GeometryErrors::kappa_l2},   {"kappa_linf", &GeometryErrors::kappa_linf},
      {"kappa_level_l2", &GeometryErrors::kappa_level_l2}, {"kappa_level_linf", &GeometryErrors::kappa_level_linf},
      {"kappa_mean_error", &GeometryErrors::kappa_mean_error}};
  std::string text =
      "shape,arrangement,kernel,normal,curvature,series,series_hdx_normal,series_hdx_curvature,reliable_eps,subset,"
      "metric,dx_coarse,dx_fine,order\n";
  char line[1024];
  for (const auto& [key, group] : groups) {
    const auto& [shape, arrangement, kernel, normal, curvature, series, hdx_n, hdx_c, eps, subset] = key;
    for (const auto& [metric, member] : metrics) {
      // The row's leading fields, formatted here: clang 14 cannot capture structured bindings.
      char fields[768];
      std::snprintf(fields, sizeof fields, "%s,%s,%s,%s,%s,%s,%g,%g,%g,%s,%s", shape.c_str(), arrangement.c_str(),
                    kernel.c_str(), normal.c_str(), curvature.c_str(), series.c_str(), hdx_n, hdx_c, eps,
                    subset.c_str(), metric);
      auto emit = [&](Real dx_coarse, Real dx_fine, Real order) {
        std::snprintf(line, sizeof line, "%s,%.17g,%.17g,%.6g\n", fields, dx_coarse, dx_fine, order);
        text += line;
      };
      Real sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (std::size_t i = 0; i < group.size(); ++i) {
        const Real x = std::log(group[i]->dx), y = std::log(std::abs(group[i]->e.*member));
        sx += x; sy += y; sxx += x * x; sxy += x * y;
        if (i > 0)
          emit(group[i - 1]->dx, group[i]->dx,
               std::log(std::abs(group[i - 1]->e.*member) / std::abs(group[i]->e.*member)) /
                   std::log(group[i - 1]->dx / group[i]->dx));
      }
      const Real m = static_cast<Real>(group.size());
      if (group.size() > 2) emit(group.front()->dx, group.back()->dx, (m * sxy - sx * sy) / (m * sxx - sx * sx));
    }
  }
  return text;
}

// One resolution of a series: every normal form, all curvature forms, both subsets. Each row
// goes to rows and, at once, to the open errors file.
template <int Dim>
void run_resolution(const Sweep& sweep, const ExactInterface<Dim>& shape, GeometryCase c, const Series& series,
                    std::vector<Row>& rows, std::FILE* errors) {
  for (NormalVariant normal : sweep.normals) {
    c.normal = normal;
    for (const CaseResult& result : run_case(shape, c, sweep.forms, sweep.batch_seconds)) {
      Row row{shape.name(), arrangement_name(c.arrangement), std::string(kernel_name(c.kernel)),
              normal_variant_name(normal), curvature_form_name(result.curvature),
              series.fixed_h ? "fixed_h" : "fixed_hdx", series.hdx_normal, series.hdx_curvature, c.reliable_eps,
              c.hdx_normal, c.hdx_curvature, c.dx, result.particles, result.spurious, "reliable",
              shape.curvature_scale(), result.reliable, result.cost};
      rows.push_back(row);
      row.subset = "near";
      row.e = result.near;
      rows.push_back(row);
      const bool timed = sweep.batch_seconds > 0;
      std::fputs((output_row(rows[rows.size() - 2], timed) + output_row(rows.back(), timed)).c_str(), errors);
    }
  }
  std::fflush(errors);
  std::fprintf(stderr, "  %s %s %s %s hdx %g/%g n %.0f eps %g\n", shape.name().c_str(),
               arrangement_name(c.arrangement).c_str(), std::string(kernel_name(c.kernel)).c_str(),
               series.fixed_h ? "fixed_h" : "fixed_hdx", c.hdx_normal, c.hdx_curvature, 1 / c.dx, c.reliable_eps);
}

template <int Dim>
void run_sweep(const Sweep& sweep, const ExactInterface<Dim>& shape, std::vector<Row>& rows, std::FILE* errors) {
  GeometryCase c;
  for (Real eps : sweep.reliable_eps)
    for (const ArrangementSpec& arrangement : sweep.arrangements)
      for (KernelType kernel : sweep.kernels)
        for (const Series& series : sweep.series)
          for (int n : series.n) {
            const Real grow = series.fixed_h ? static_cast<Real>(n) / series.n.front() : 1;
            c.reliable_eps = eps;
            c.arrangement = arrangement;
            c.dx = 1.0 / n;
            c.kernel = kernel;
            c.hdx_normal = series.hdx_normal * grow;
            c.hdx_curvature = series.hdx_curvature * grow;
            run_resolution(sweep, shape, c, series, rows, errors);
          }
}

}  // namespace
}  // namespace sphst::study

int main(int argc, char** argv) {
  using namespace sphst::study;
  CLI::App app{"interface-geometry convergence study (writes geometry_errors.csv, geometry_orders.csv)"};
  std::string out_dir, subset = "full";
  int threads = 0;
  app.add_option("--out", out_dir, "output folder")->required();
  app.add_option("--subset", subset, "fast (the ctest subset), full, or the accuracy-cost circle: cost, cost_fast")
      ->check(CLI::IsMember({"fast", "full", "cost", "cost_fast"}));
  app.add_option("--threads", threads, "OpenMP threads (default: OpenMP's)")->check(sphst::cli::thread_count());
  if (const int code = sphst::cli::parse(app, argc, argv); code >= 0) return code;
  if (threads > 0) omp_set_num_threads(threads);

  const auto start = std::chrono::steady_clock::now();
  // The errors are written row by row to a temporary file (a long sweep can be watched there)
  // that takes its final name when the sweep is complete.
  const bool cost = subset.starts_with("cost");
  const std::filesystem::path dir(out_dir), errors_path = dir / (cost ? "geometry_cost.csv" : "geometry_errors.csv");
  const std::vector<std::string> series_keys = {"shape", "arrangement", "kernel", "normal", "curvature", "series",
                                                "series_hdx_normal", "series_hdx_curvature", "reliable_eps"};
  std::vector<std::string> error_keys = series_keys, order_keys = series_keys;
  error_keys.insert(error_keys.end(), {"dx", "subset"});
  order_keys.insert(order_keys.end(), {"subset", "metric", "dx_coarse", "dx_fine"});
  using Tables = std::vector<sphst::cases::StudyTable>;
  sphst::cases::StudyRecord record(dir, "geometry_convergence_" + subset, argc, argv,
                                   cost ? Tables{{"geometry_cost.csv", error_keys,
                                                  "the errors of one form at one dx and the wall and CPU seconds of one evaluation"}}
                                        : Tables{{"geometry_errors.csv", error_keys, "the errors of one form on one arrangement at one dx"},
                                                 {"geometry_orders.csv", order_keys, "the observed order between two successive dx, or the least-squares fit from the coarsest to the finest"}});
  const std::filesystem::path partial = sphst::temporary_sibling(errors_path);
  std::FILE* errors = std::fopen(partial.c_str(), "w");
  if (!errors) {
    std::fprintf(stderr, "geometry_convergence: cannot create %s\n", partial.c_str());
    return 1;
  }
  std::fprintf(errors, "%s%s\n", errors_header, cost ? cost_header : "");
  std::vector<Row> rows;
  for (const Sweep& sweep : cost ? cost_sweeps(subset == "cost_fast") : subset == "fast" ? fast_sweeps() : full_sweeps()) {
    if (sweep.dim == 2) run_sweep<2>(sweep, *sweep.shape_2d(), rows, errors);
    else run_sweep<3>(sweep, *sweep.shape_3d(), rows, errors);
  }
  const bool written = std::ferror(errors) == 0;
  if (std::fclose(errors) != 0 || !written) {
    std::fprintf(stderr, "geometry_convergence: cannot write %s\n", partial.c_str());
    return 1;
  }
  sphst::commit_temporary(partial, errors_path);
  if (!cost) sphst::write_file_atomically(dir / "geometry_orders.csv", orders_csv(rows));
  record.complete();
  std::fprintf(stderr, "geometry_convergence (%s): %zu rows in %.1f s; wrote %s\n", subset.c_str(), rows.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
               errors_path.c_str());
  return 0;
}
