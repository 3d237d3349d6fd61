#include "scene/physics_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene_config.hpp"
#include "scene/value_checks.hpp"
#include "surface_tension/phase_decomposition.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst {

namespace {

constexpr const char* pair_key = "physics.surface_tension.pair";

// Three or more phases: one [[physics.surface_tension.pair]] per pair of phases (phases = [i, j],
// sigma >= 0), each exactly once, and their phase-wise decomposition (phase_decomposition.hpp).
void read_surface_tension_pairs(SceneDocument& doc, SceneConfig& config) {
  using namespace scene_checks;
  SurfaceTensionPhases& st = config.physics.surface_tension_phases;
  const int phases = static_cast<int>(config.phases.size());
  const std::string count_rule = std::to_string(phases) + " phases need one table per pair of phases (" +
                                 std::to_string(phases * (phases - 1) / 2) + " tables)";
  if (doc.has("physics.surface_tension.sigma"))
    doc.fail("physics.surface_tension.sigma", "a scene with " + count_rule +
                                                  " [[physics.surface_tension.pair]] with phases = [i, j] and sigma, not one sigma");
  const std::size_t count = doc.table_array_size(pair_key);
  if (count == 0) doc.fail(pair_key, "missing: " + count_rule);
  std::vector<std::vector<bool>> seen(static_cast<std::size_t>(phases), std::vector<bool>(static_cast<std::size_t>(phases)));
  for (std::size_t n = 0; n < count; ++n) {
    const std::string table = std::string(pair_key) + "." + std::to_string(n);
    const std::string phases_key = key_in(table, "phases");
    const auto ij = doc.get<std::vector<std::int64_t>>(phases_key);
    if (ij.size() != 2) doc.fail(phases_key, "expected two phase indices [i, j], got " + std::to_string(ij.size()));
    for (std::int64_t k : ij)
      if (k < 0 || k >= phases)
        doc.fail(phases_key, "phase index " + std::to_string(k) + " is out of range 0.." + std::to_string(phases - 1));
    if (ij[0] == ij[1]) doc.fail(phases_key, "the two phases must differ (got [" + std::to_string(ij[0]) + ", " + std::to_string(ij[1]) + "])");
    const SurfaceTensionPair pair{static_cast<int>(ij[0]), static_cast<int>(ij[1]), non_negative(doc, key_in(table, "sigma"))};
    auto&& slot = seen[static_cast<std::size_t>(std::min(pair.i, pair.j))][static_cast<std::size_t>(std::max(pair.i, pair.j))];
    if (slot) doc.fail(phases_key, "pair [" + std::to_string(pair.i) + ", " + std::to_string(pair.j) + "] is given more than once");
    slot = true;
    st.pairs.push_back(pair);
  }
  for (int i = 0; i < phases; ++i)
    for (int j = i + 1; j < phases; ++j)
      if (!seen[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)])
        doc.fail(pair_key, "pair [" + std::to_string(i) + ", " + std::to_string(j) + "] is missing: " + count_rule);
  try {
    st.phase_sigma = phase_wise_sigma(phases, st.pairs);
  } catch (const std::invalid_argument& error) {
    doc.fail(pair_key, error.what());
  }
  for (int k = 0; k < config.dim; ++k)
    if (config.walls[static_cast<std::size_t>(k)])
      doc.fail("domain.walls", "three-phase surface tension with walls is not supported (a wall particle extrapolates "
                               "one colour, not one per phase)");
}

}  // namespace

void read_physics_config(SceneDocument& doc, SceneConfig& config) {
  using namespace scene_checks;
  PhysicsConfig& physics = config.physics;
  physics.density = choice<DensityForm>(
      doc, "physics.density", {{"summation", DensityForm::summation}, {"continuity", DensityForm::continuity}},
      "summation");
  physics.volume = choice<ParticleVolume>(doc, "physics.particle_volume",
                                          {{"mass_over_density", ParticleVolume::mass_over_density},
                                           {"inverse_number_density", ParticleVolume::inverse_number_density}},
                                          "mass_over_density");
  physics.eos = choice<EosType>(doc, "physics.eos", {{"isothermal", EosType::isothermal}, {"tait", EosType::tait}},
                                "isothermal");
  physics.pressure = choice<PressureForm>(
      doc, "physics.pressure", {{"symmetric", PressureForm::symmetric}, {"rho2", PressureForm::rho2}, {"hu_adams", PressureForm::hu_adams}},
      "symmetric");
  physics.viscosity = choice<ViscosityModel>(doc, "physics.viscosity",
                                             {{"none", ViscosityModel::none},
                                              {"morris", ViscosityModel::morris},
                                              {"artificial", ViscosityModel::artificial}},
                                             "none");
  if (physics.viscosity == ViscosityModel::artificial) physics.artificial_alpha = positive(doc, "physics.artificial_alpha");
  else if (doc.has("physics.artificial_alpha"))
    doc.fail("physics.artificial_alpha", "applies only to viscosity = \"artificial\"");
  physics.xsph = non_negative(doc, "physics.xsph", 0);
  physics.background_pressure = non_negative(doc, "physics.background_pressure", 0);
  checked(doc, "physics.xsph", physics.xsph, physics.xsph <= 1, "must be <= 1");
  physics.shifting = non_negative(doc, "physics.shifting", 0);
  checked(doc, "physics.shifting", physics.shifting, physics.shifting <= 10, "must be <= 10 (Skillen et al. use 1 to 6)");
  physics.thermal_energy = doc.get_or<bool>("physics.thermal_energy", false);
  physics.gravity = per_axis<Real>(doc, "physics.gravity", config.dim, std::vector<Real>(config.dim, 0));
  for (int k = 0; k < config.dim; ++k) {
    if (!std::isfinite(physics.gravity[k])) doc.fail("physics.gravity", "must be finite on every axis");
    if (physics.gravity[k] != 0 && config.periodic[k])
      doc.fail("physics.gravity", "has a component along periodic axis " + std::to_string(k) +
                                      ": a periodic column has no hydrostatic balance and no potential energy (bound "
                                      "that axis with walls, [domain] walls)");
  }

  SurfaceTensionConfig& st = physics.surface_tension;
  const std::string model = doc.get_or<std::string>("physics.surface_tension.model", "none");
  if (model != "none") {
    try {
      st.model = surface_tension_model_named(model);
    } catch (const std::invalid_argument&) {
      doc.fail("physics.surface_tension.model",
               "expected \"none\" or a registered model (" + registered_surface_tension_models() + "), got \"" + model + "\"");
    }
  }
  if (st.model != SurfaceTensionModel::none) {
    if (surface_tension_model<2>(st.model).energy_gradient && config.kernel == KernelType::gaussian)
      doc.fail("physics.surface_tension.model",
               "\"" + model + "\" is the exact gradient of a surface energy, which needs a kernel that vanishes with its "
               "derivatives at the support; the truncated Gaussian does not (its W jumps at 3h): choose another "
               "[discretization] kernel");
    if (config.phases.size() < 2)
      doc.fail("physics.surface_tension.model", "surface tension needs at least two [[phase]] tables (got " +
                                                    std::to_string(config.phases.size()) + ")");
    if (config.phases.size() == 2) {
      st.sigma = positive(doc, "physics.surface_tension.sigma");
      if (doc.has(pair_key))
        doc.fail(pair_key, "applies only to three or more phases (two phases give sigma)");
    } else {
      read_surface_tension_pairs(doc, config);
    }
  } else {
    for (const char* key : {"physics.surface_tension.sigma", pair_key})
      if (doc.has(key)) doc.fail(key, "applies only with a surface-tension model");
  }
  if (st.model == SurfaceTensionModel::stress) st.stabilised = doc.get_or<bool>("physics.surface_tension.stabilised", false);
  else if (doc.has("physics.surface_tension.stabilised"))
    doc.fail("physics.surface_tension.stabilised", "applies only to model = \"stress\"");

  // Per phase: the Tait exponent only with the Tait EOS; a viscosity only with a model that
  // uses it (a mu > 0 that no term reads would be silently ignored).
  for (std::size_t i = 0; i < config.phases.size(); ++i) {
    const std::string table = "phase." + std::to_string(i);
    if (physics.eos == EosType::tait) config.phases[i].gamma = positive(doc, key_in(table, "gamma"));
    else if (doc.has(key_in(table, "gamma"))) doc.fail(key_in(table, "gamma"), "applies only to eos = \"tait\"");
    if (config.phases[i].mu > 0 && physics.viscosity != ViscosityModel::morris)
      doc.fail(key_in(table, "mu"), "mu > 0 needs [physics] viscosity = \"morris\" (the laminar viscosity that uses it)");
  }

  TimeIntegrationConfig& time = config.time;
  time.integrator = choice<IntegratorType>(doc, "time.integrator",
                                           {{"pec", IntegratorType::pec}, {"verlet", IntegratorType::verlet}}, "verlet");
  time.allow_unstable_dt = doc.get_or<bool>("time.allow_unstable_dt", false);
  if (doc.has("time.blowup_ke_factor")) {
    time.blowup_ke_factor = positive(doc, "time.blowup_ke_factor");
    checked(doc, "time.blowup_ke_factor", time.blowup_ke_factor, time.blowup_ke_factor > 1, "must be > 1");
  }
}

}  // namespace sphst
