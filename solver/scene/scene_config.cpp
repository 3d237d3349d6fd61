#include "scene/scene_config.hpp"

#include "scene/scene_keys.hpp"

#include "scene/value_checks.hpp"
#include "setup/interface_wave_displacement.hpp"
#include "surface_tension/surface_tension.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sphst {
namespace {

using namespace scene_checks;

void read_domain(SceneDocument& doc, SceneConfig& config) {
  config.domain_min = per_axis<Real>(doc, "domain.min", config.dim);
  config.domain_max = per_axis<Real>(doc, "domain.max", config.dim);
  check_ordered(doc, "domain.max", config.domain_min, config.domain_max, config.dim);
  config.periodic = per_axis<bool>(doc, "domain.periodic", config.dim, std::vector<bool>(config.dim, false));
  config.walls = per_axis<bool>(doc, "domain.walls", config.dim, std::vector<bool>(config.dim, false));
  for (int k = 0; k < config.dim; ++k)
    if (config.walls[k] && config.periodic[k])
      doc.fail("domain.walls", "axis " + std::to_string(k) + " is periodic: walls bound an open axis only");
}

void read_discretization(SceneDocument& doc, SceneConfig& config) {
  config.dx = positive(doc, "discretization.dx");
  try {
    config.kernel = parse_kernel_type(doc.get<std::string>("discretization.kernel"));
  } catch (const std::invalid_argument& error) {
    doc.fail("discretization.kernel", error.what());
  }
  config.hdx = positive(doc, "discretization.hdx");
  config.skin = non_negative(doc, "discretization.skin", config.skin);
  config.pair_storage = choice<PairStorage>(doc, "discretization.pair_storage",
                                            {{"full", PairStorage::full}, {"compact", PairStorage::compact}}, "full");
}

void read_phases(SceneDocument& doc, SceneConfig& config) {
  const std::size_t count = doc.table_array_size("phase");
  if (count == 0) doc.fail("phase", "at least one [[phase]] table is required");
  for (std::size_t i = 0; i < count; ++i) {
    const std::string table = "phase." + std::to_string(i);
    PhaseConfig phase;
    phase.name = doc.get<std::string>(key_in(table, "name"));
    for (const PhaseConfig& earlier : config.phases)
      if (earlier.name == phase.name) doc.fail(key_in(table, "name"), "duplicate phase name '" + phase.name + "'");
    phase.rho0 = positive(doc, key_in(table, "rho0"));
    phase.c = positive(doc, key_in(table, "c"));
    phase.mu = non_negative(doc, key_in(table, "mu"), 0);
    config.phases.push_back(phase);
  }
}

RegionConfig read_region(SceneDocument& doc, const std::string& table, const SceneConfig& config) {
  RegionConfig region;
  const std::string shape_key = key_in(table, "shape");
  const std::string shape = doc.get<std::string>(shape_key);
  const std::string ball = config.dim == 2 ? "disc" : "sphere";
  if (shape == "box") {
    region.shape = RegionConfig::Shape::box;
    region.min = per_axis<Real>(doc, key_in(table, "min"), config.dim);
    region.max = per_axis<Real>(doc, key_in(table, "max"), config.dim);
    check_ordered(doc, key_in(table, "max"), region.min, region.max, config.dim);
  } else if (shape == "band") {
    region.shape = RegionConfig::Shape::band;
    region.axis = integer_in(doc, key_in(table, "axis"), 0, config.dim - 1);
    region.lower = doc.get<Real>(key_in(table, "min"));
    region.upper = doc.get<Real>(key_in(table, "max"));
    checked(doc, key_in(table, "max"), region.upper, region.upper > region.lower,
            "must exceed min = " + to_text(region.lower));
  } else if (shape == ball) {
    region.shape = RegionConfig::Shape::ball;
    region.center = per_axis<Real>(doc, key_in(table, "center"), config.dim);
    region.radius = positive(doc, key_in(table, "radius"));
  } else {
    doc.fail(shape_key, "expected \"box\", \"band\" or \"" + ball + "\" in " + std::to_string(config.dim) +
                            "D, got \"" + shape + "\"");
  }
  region.phase = phase_index(doc, key_in(table, "phase"), config);
  return region;
}

// [particles.interface_wave] (scene_config.hpp: InterfaceWaveConfig).
InterfaceWaveConfig read_interface_wave(SceneDocument& doc, const SceneConfig& config) {
  const std::string table = "particles.interface_wave";
  InterfaceWaveConfig wave;
  wave.normal_axis = integer_in(doc, key_in(table, "normal_axis"), 0, config.dim - 1);
  wave.along_axis = integer_in(doc, key_in(table, "along_axis"), 0, config.dim - 1);
  if (wave.along_axis == wave.normal_axis) doc.fail(key_in(table, "along_axis"), "must differ from normal_axis");
  const int n = wave.normal_axis, x = wave.along_axis;
  wave.wavelength = positive(doc, key_in(table, "wavelength"));
  wave.extent = positive(doc, key_in(table, "extent"));
  wave.level = doc.get<Real>(key_in(table, "level"));
  const Real lo = config.domain_min[n], hi = config.domain_max[n];
  checked(doc, key_in(table, "level"), wave.level, lo < wave.level && wave.level < hi,
          "must lie inside the domain on the normal axis (" + to_text(lo) + " .. " + to_text(hi) + ")");
  if (config.periodic[n])
    checked(doc, key_in(table, "extent"), wave.extent, 2 * wave.extent <= hi - lo,
            "must be at most half the periodic length " + to_text(hi - lo) + " of the normal axis (else the "
            "displaced zone overlaps its own periodic image)");
  else
    checked(doc, key_in(table, "extent"), wave.extent, lo <= wave.level - wave.extent && wave.level + wave.extent <= hi,
            "must keep level -+ extent inside the (non-periodic) normal axis " + to_text(lo) + " .. " + to_text(hi));
  if (config.periodic[x]) {
    const Real waves = (config.domain_max[x] - config.domain_min[x]) / wave.wavelength;
    checked(doc, key_in(table, "wavelength"), wave.wavelength, std::abs(waves - std::round(waves)) <= 1e-9 * waves,
            "must divide the periodic length " + to_text(config.domain_max[x] - config.domain_min[x]) +
                " of the along axis a whole number of times");
  }
  wave.amplitude = doc.get<Real>(key_in(table, "amplitude"));
  const Real bound = interface_wave_gradient_bound(wave.amplitude, wave.wavelength, wave.extent);
  checked(doc, key_in(table, "amplitude"), wave.amplitude, std::isfinite(wave.amplitude) && bound < 1,
          "is too large: the displacement gradient's bound |a| sqrt(k^2 + 4.5/d^2 + 36/(k d^2)^2) = " + to_text(bound) +
              " must be < 1 for a one-to-one mapping (particles must not cross)");
  return wave;
}

void read_particles(SceneDocument& doc, SceneConfig& config) {
  const std::size_t region_count = doc.table_array_size("particles.region");
  if (doc.has("particles.file")) {
    if (region_count > 0 || doc.has("particles.fill_phase") || doc.has("particles.interface_wave"))
      doc.fail("particles", "give either file or a lattice fill (fill_phase, [[particles.region]], interface_wave), "
                            "not both");
    const std::filesystem::path file = doc.folder() / doc.get<std::string>("particles.file");
    if (!std::filesystem::is_regular_file(file)) doc.fail("particles.file", "file not found: " + file.string());
    config.particle_file = file;
    return;
  }
  config.fill_phase = phase_index(doc, "particles.fill_phase", config, 0);
  for (std::size_t i = 0; i < region_count; ++i)
    config.regions.push_back(read_region(doc, "particles.region." + std::to_string(i), config));
  if (doc.has("particles.interface_wave")) config.interface_wave = read_interface_wave(doc, config);
}

void read_initial(SceneDocument& doc, SceneConfig& config) {
  config.initial_hydrostatic = doc.get_or<bool>("initial.hydrostatic", false);
  if (config.initial_hydrostatic && config.particle_file)
    doc.fail("initial.hydrostatic", "needs a lattice fill (the layers are the fill's regions, not a particle file's phases)");
  InitialVelocityConfig& velocity = config.initial_velocity;
  const std::string type = doc.get_or<std::string>("initial.velocity.type", "zero");
  if (type == "zero") {
    velocity.type = InitialVelocityConfig::Type::zero;
  } else if (type == "random") {
    velocity.type = InitialVelocityConfig::Type::random;
    velocity.speed = non_negative(doc, "initial.velocity.speed");
    const std::int64_t seed = doc.get<std::int64_t>("initial.velocity.seed");
    velocity.seed = static_cast<std::uint64_t>(checked(doc, "initial.velocity.seed", seed, seed >= 0, "must be >= 0"));
  } else if (type == "file") {
    velocity.type = InitialVelocityConfig::Type::file;
    if (!config.particle_file) doc.fail("initial.velocity.type", "\"file\" needs a particle file ([particles] file)");
  } else if (type == "oscillating_rod") {
    velocity.type = InitialVelocityConfig::Type::oscillating_rod;
    if (config.dim != 2) doc.fail("initial.velocity.type", "\"oscillating_rod\" is a 2D velocity field (dim = 2)");
    velocity.V0 = positive(doc, "initial.velocity.V0");
    velocity.r0 = positive(doc, "initial.velocity.r0");
    velocity.center = per_axis<Real>(doc, "initial.velocity.center", 2);
  } else if (type == "drop_mode2") {
    velocity.type = InitialVelocityConfig::Type::drop_mode2;
    velocity.U = positive(doc, "initial.velocity.U");
    velocity.radius = positive(doc, "initial.velocity.radius");
    velocity.center = per_axis<Real>(doc, "initial.velocity.center", config.dim);
  } else {
    doc.fail("initial.velocity.type",
             "expected \"zero\", \"random\", \"file\", \"oscillating_rod\" or \"drop_mode2\", got \"" + type + "\"");
  }
}

void read_time(SceneDocument& doc, SceneConfig& config) {
  config.t_end = positive(doc, "time.t_end");
  if (doc.holds<std::string>("time.dt")) {
    const std::string dt = doc.get<std::string>("time.dt");
    if (dt != "auto") doc.fail("time.dt", "expected \"auto\" or a number > 0, got \"" + dt + "\"");
    config.dt = std::nullopt;
  } else {
    config.dt = positive(doc, "time.dt");
  }
}

void read_output(SceneDocument& doc, SceneConfig& config) {
  constexpr int max = std::numeric_limits<int>::max();
  config.output_every = integer_in(doc, "output.every", 1, max);
  config.diagnostics_every = integer_in(doc, "output.diagnostics_every", 1, max, 1);
  config.checkpoint_every = integer_in(doc, "output.checkpoint_every", 0, max, 0);
  const auto names = doc.get_or<std::vector<std::string>>("output.fields", {});
  const SurfaceTensionModel model = config.physics.surface_tension.model;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = "output.fields." + std::to_string(i);
    const auto named = std::find_if(output_field_names.begin(), output_field_names.end(),
                                    [&](const auto& entry) { return entry.first == names[i]; });
    if (named == output_field_names.end()) {
      std::string valid;
      for (const auto& [name, field] : output_field_names) valid += (valid.empty() ? "" : ", ") + std::string(name);
      doc.fail(key, "unknown field '" + names[i] + "' (valid: " + valid + ")");
    }
    const OutputField field = named->second;
    if (is_interface_field(field) && (model == SurfaceTensionModel::none || config.phases.size() != 2))
      doc.fail(key, "'" + names[i] + "' is computed only with a surface-tension model and two phases");
    if (field == OutputField::surface_tension_acceleration && model == SurfaceTensionModel::none)
      doc.fail(key, "'surface_tension_acceleration' needs a surface-tension model");
    if (field == OutputField::p_star && (model == SurfaceTensionModel::none || !surface_tension_model<2>(model).force_pressure))
      doc.fail(key, "'p_star' needs a surface-tension model that replaces the pressure (singularity_free)");
    if (std::find(config.output_fields.begin(), config.output_fields.end(), field) != config.output_fields.end())
      doc.fail(key, "'" + names[i] + "' is listed twice");
    config.output_fields.push_back(field);
  }
}

}  // namespace

SceneConfig read_scene_config(SceneDocument& doc) {
  doc.check_keys_known(scene_keys);  // a typo is named before the errors it causes
  SceneConfig config;
  config.file = doc.file();
  config.dim = integer_in(doc, "dim", 2, 3);
  read_domain(doc, config);
  read_discretization(doc, config);
  read_interface_config(doc, config);
  read_phases(doc, config);
  read_particles(doc, config);
  read_initial(doc, config);
  read_time(doc, config);
  read_physics_config(doc, config);
  if (config.initial_hydrostatic) {
    int axes = 0;
    for (int k = 0; k < config.dim; ++k) axes += config.physics.gravity[static_cast<std::size_t>(k)] != 0;
    if (axes != 1) doc.fail("initial.hydrostatic", "needs gravity along exactly one axis ([physics] gravity)");
  }
  read_output(doc, config);
  doc.check_all_consumed();
  return config;
}

}  // namespace sphst
