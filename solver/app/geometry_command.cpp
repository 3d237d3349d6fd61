#include "app/geometry_command.hpp"

#include <omp.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "interface/geometry_csv.hpp"
#include "interface/interface_geometry.hpp"
#include "setup/scene_domain.hpp"
#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

struct GeometryOptions {
  std::string scene_path, out_dir;
  std::vector<std::string> overrides;
  int threads = 0;  // 0: OpenMP's default (OMP_NUM_THREADS, else all cores)
  bool overwrite = false;
};

// Builds the particles (a SceneError leaves nothing written), then checks the output file,
// computes the geometry and writes it. Returns the number of reliable normals.
template <int Dim>
Index write_geometry(const SceneConfig& scene, const std::filesystem::path& csv, bool overwrite) {
  for (int k = 0; k < Dim; ++k)
    if (scene.walls[static_cast<std::size_t>(k)])  // a wall's colour exists only as a run extrapolates it
      throw SceneError(scene.file, "domain.walls", "sphst geometry measures the fluid's interface alone: run it without walls");
  Particles<Dim> particles = make_particles<Dim>(scene);
  if (std::filesystem::exists(csv) && !overwrite)
    throw std::runtime_error(csv.string() + " exists (pass --overwrite to replace it)");
  const EvaluationContext context = make_evaluation_context(scene);
  CellGrid<Dim> grid(make_domain<Dim>(scene), context.interface_support);
  ParticleReorderer<Dim>().apply(particles, grid.build(particles.position));
  InterfaceFields<Dim> fields;
  compute_interface_geometry(context, scene.interface, particles, grid, fields);
  std::filesystem::create_directories(csv.parent_path());
  write_geometry_csv(csv, particles, fields);
  Index reliable = 0;
  for (Index a = 0; a < particles.owned; ++a) reliable += fields.reliable[static_cast<std::size_t>(a)];
  return reliable;
}

int run_geometry(const GeometryOptions& options) {
  try {
    const auto start = std::chrono::steady_clock::now();
    SceneDocument document = SceneDocument::load(options.scene_path);
    for (const std::string& assignment : options.overrides) document.apply_override(assignment);
    const SceneConfig scene = read_scene_config(document);
    if (scene.phases.size() != 2)
      throw SceneError(scene.file, "phase",
                       "interface geometry needs exactly two [[phase]] tables (colour 0 on the first, 1 on the "
                       "second), got " + std::to_string(scene.phases.size()));
    if (options.threads > 0) omp_set_num_threads(options.threads);
    const std::filesystem::path csv = std::filesystem::path(options.out_dir) / "geometry.csv";
    const Index reliable = scene.dim == 2 ? write_geometry<2>(scene, csv, options.overwrite)
                                          : write_geometry<3>(scene, csv, options.overwrite);
    std::cerr << "sphst: interface geometry with " << reliable << " reliable normals, "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s; wrote "
              << csv.string() << "\n";
    return cli::exit_ok;
  } catch (const SceneError& e) {
    std::cerr << "sphst: error in scene: " << e.what() << "\n";
    return cli::exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "sphst: error: " << e.what() << "\n";
    return cli::exit_error;
  }
}

}  // namespace

void add_geometry_command(CLI::App& app) {
  auto options = std::make_shared<GeometryOptions>();
  CLI::App* geometry = app.add_subcommand(
      "geometry", "compute the interface geometry of a scene's initial particles into DIR/geometry.csv");
  geometry->add_option("scene", options->scene_path, "scene file (TOML)")->required()->check(CLI::ExistingFile);
  geometry->add_option("--out", options->out_dir, "output folder (created if needed)")->required();
  geometry->add_option("--set", options->overrides,
                       "override a scene key, value in TOML syntax (e.g. 'interface.curvature=\"adami2010\"')");
  geometry->add_option("--threads", options->threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(cli::thread_count());
  geometry->add_flag("--overwrite", options->overwrite, "replace an existing DIR/geometry.csv");
  geometry->footer(std::string(cli::exit_codes) + "\n");
  geometry->callback([options] { throw CLI::RuntimeError(run_geometry(*options)); });
}

}  // namespace sphst
