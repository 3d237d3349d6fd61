#include "run/physics_fingerprint.hpp"

#include <string_view>

#include "core/content_hash.hpp"
#include "run/time_loop.hpp"
#include "scene/scene_config.hpp"
#include "setup/make_particles.hpp"

namespace sphst {
namespace {

// The base scenes, small versions of the verification cases (verification/cases/): each case below is one of
// them with overrides.
constexpr std::string_view rod_2d = R"(dim = 2
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
periodic = [true, true]
[discretization]
dx = 0.05
kernel = "quintic"
hdx = 1.5
[[phase]]
name = "outer"
rho0 = 1.0
c = 20.0
mu = 0.05
[[phase]]
name = "drop"
rho0 = 1.0
c = 20.0
mu = 0.05
[physics]
viscosity = "morris"
surface_tension = { model = "csf", sigma = 1.0 }
[particles]
fill_phase = 0
[[particles.region]]
shape = "disc"
center = [0.5, 0.5]
radius = 0.25
phase = 1
[initial]
velocity = { type = "random", speed = 0.05, seed = 1 }
[time]
t_end = 1.0
dt = "auto"
[output]
every = 1000
)";

constexpr std::string_view wave_2d = R"(dim = 2
[domain]
min = [0.0, 0.0]
max = [1.0, 2.0]
periodic = [true, true]
[discretization]
dx = 0.0625
kernel = "wendland_c4"
hdx = 1.5
[[phase]]
name = "outer"
rho0 = 1.0
c = 10.0
mu = 0.02
[[phase]]
name = "band"
rho0 = 1.0
c = 10.0
mu = 0.02
[physics]
viscosity = "morris"
surface_tension = { model = "csf", sigma = 1.0 }
[particles]
fill_phase = 0
[[particles.region]]
shape = "band"
axis = 1
min = 0.5
max = 1.5
phase = 1
[particles.interface_wave]
normal_axis = 1
along_axis = 0
level = 1.5
amplitude = 0.02
wavelength = 1.0
extent = 0.5
[time]
t_end = 1.0
dt = "auto"
[output]
every = 1000
)";

constexpr std::string_view lens_2d = R"(dim = 2
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
periodic = [true, true]
[discretization]
dx = 0.05
kernel = "quintic"
hdx = 1.5
[[phase]]
name = "bottom"
rho0 = 1.0
c = 20.0
mu = 0.1
[[phase]]
name = "top"
rho0 = 1.0
c = 20.0
mu = 0.1
[[phase]]
name = "lens"
rho0 = 1.0
c = 20.0
mu = 0.1
[physics]
viscosity = "morris"
[physics.surface_tension]
model = "csf"
[[physics.surface_tension.pair]]
phases = [0, 1]
sigma = 1.0
[[physics.surface_tension.pair]]
phases = [0, 2]
sigma = 0.8
[[physics.surface_tension.pair]]
phases = [1, 2]
sigma = 1.2
[particles]
fill_phase = 0
[[particles.region]]
shape = "band"
axis = 1
min = 0.5
max = 1.0
phase = 1
[[particles.region]]
shape = "disc"
center = [0.5, 0.5]
radius = 0.2
phase = 2
[time]
t_end = 1.0
dt = "auto"
[output]
every = 1000
)";

constexpr std::string_view column_2d = R"(dim = 2
[domain]
min = [0.0, 0.0]
max = [0.2, 0.4]
periodic = [true, false]
walls = [false, true]
[discretization]
dx = 0.02
kernel = "gaussian"
hdx = 1.2
[[phase]]
name = "water"
rho0 = 1.0
c = 10.0
mu = 0.01
[physics]
viscosity = "morris"
gravity = [0.0, -1.0]
[initial]
hydrostatic = true
[time]
t_end = 1.0
dt = "auto"
[output]
every = 1000
)";

constexpr std::string_view sphere_3d = R"(dim = 3
[domain]
min = [0.0, 0.0, 0.0]
max = [1.0, 1.0, 1.0]
periodic = [true, true, true]
[discretization]
dx = 0.1
kernel = "wendland_c2"
hdx = 1.5
[[phase]]
name = "outer"
rho0 = 1.0
c = 20.0
mu = 0.05
[[phase]]
name = "drop"
rho0 = 1.0
c = 20.0
mu = 0.05
[physics]
viscosity = "morris"
surface_tension = { model = "csf", sigma = 1.0 }
[particles]
fill_phase = 0
[[particles.region]]
shape = "sphere"
center = [0.5, 0.5, 0.5]
radius = 0.3
phase = 1
[time]
t_end = 1.0
dt = "auto"
[output]
every = 1000
)";

FingerprintCase make_case(std::string name, std::string_view base, std::initializer_list<std::string_view> overrides,
                          Index steps) {
  SceneDocument scene = SceneDocument::parse(base, "fingerprint/" + name + ".toml");
  for (std::string_view assignment : overrides) scene.apply_override(assignment);
  return {std::move(name), std::move(scene), steps};
}

template <class T>
void add_bytes(ContentHash& hash, const std::vector<T>& values) {
  hash.add(std::string_view(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)));
}

template <class T>
void add_value(ContentHash& hash, const T& value) {
  hash.add(std::string_view(reinterpret_cast<const char*>(&value), sizeof value));
}

void add_diagnostics(ContentHash& hash, const Diagnostics& d) {
  for (Real x : {d.kinetic_energy, d.momentum[0], d.momentum[1], d.momentum[2], d.angular_momentum_z, d.mass, d.max_speed,
                 d.compressional_energy, d.thermal_energy, d.surface_energy, d.potential_energy, d.viscous_dissipation})
    add_value(hash, x);
  add_value(hash, d.fastest_particle);
  add_value(hash, d.first_non_finite.value_or(-1));
}

template <int Dim>
FingerprintRun run_case(const FingerprintCase& c, const SceneConfig& scene) {
  Simulation<Dim> sim(scene, make_particles<Dim>(scene));
  const TimeLoop loop{.t_end = scene.t_end, .blowup_ke_factor = scene.time.blowup_ke_factor, .fixed_dt = scene.dt};
  ContentHash hash;
  const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
    add_value(hash, s.dt);  // every step's dt: the automatic step reads every stability limit
    if (s.step < c.steps && !s.last()) return LoopControl::go_on;
    add_diagnostics(hash, s.diagnostics);
    return LoopControl::stop;
  });
  const Particles<Dim>& p = sim.particles();
  add_bytes(hash, p.position);
  add_bytes(hash, p.velocity);
  add_bytes(hash, p.mass);
  add_bytes(hash, p.density);
  add_bytes(hash, p.pressure);
  add_bytes(hash, p.color);
  add_bytes(hash, p.phase);
  add_bytes(hash, p.id);
  add_bytes(hash, p.internal_energy);
  add_value(hash, end.t);
  return {c.name, p.owned, end.step, end.t, hash.hex()};
}

}  // namespace

std::vector<FingerprintCase> fingerprint_cases() {
  std::vector<FingerprintCase> cases;
  // The rod three ways: each model with its own kernel and forms.
  cases.push_back(make_case("rod_csf_quintic", rod_2d, {}, 10));
  cases.push_back(make_case("rod_stress_cubic_pec", rod_2d,
                            {"discretization.kernel='cubic'", "discretization.hdx=1.3",
                             "physics.surface_tension={model='stress', sigma=1.0, stabilised=true}",
                             "physics.density='continuity'", "physics.pressure='rho2'", "physics.eos='tait'",
                             "phase.0.gamma=7.0", "phase.1.gamma=7.0", "time.integrator='pec'", "interface.normal='raw'",
                             "interface.curvature='simple'"},
                            10));
  cases.push_back(make_case("rod_singularity_free_wendland_c2", rod_2d,
                            {"discretization.kernel='wendland_c2'", "discretization.hdx=2.0",
                             "discretization.hdx_normal=2.0", "discretization.hdx_curvature=2.5",
                             "discretization.skin=0.0", "discretization.pair_storage='compact'",
                             "physics.surface_tension={model='singularity_free', sigma=1.0}",
                             "physics.particle_volume='inverse_number_density'", "physics.pressure='hu_adams'",
                             "physics.viscosity='artificial'", "physics.artificial_alpha=0.1", "phase.0.mu=0.0",
                             "phase.1.mu=0.0", "phase.1.rho0=10.0", "physics.xsph=0.1", "physics.thermal_energy=true",
                             "interface.curvature='difference'"},
                            10));
  cases.push_back(make_case("rod_variational_quintic", rod_2d,
                            {"physics.surface_tension={model='variational', sigma=1.0}", "physics.pressure='rho2'",
                             "physics.background_pressure=100.0"},
                            10));
  cases.push_back(make_case("rod_stress_hu_adams_cubic", rod_2d,
                            {"discretization.kernel='cubic'", "physics.surface_tension={model='stress_hu_adams', sigma=1.0}"},
                            10));
  cases.push_back(make_case("capillary_wave_wendland_c4", wave_2d,
                            {"interface.curvature='adami2010'", "physics.shifting=1.0"}, 10));
  cases.push_back(make_case("walled_column_gaussian", column_2d, {}, 10));
  cases.push_back(make_case("three_phase_lens", lens_2d, {}, 10));
  cases.push_back(make_case("sphere_csf_wendland_c2", sphere_3d, {}, 4));
  cases.push_back(make_case("sphere_singularity_free_cubic", sphere_3d,
                            {"discretization.kernel='cubic'", "physics.surface_tension={model='singularity_free', sigma=1.0}",
                             "physics.density='continuity'", "physics.particle_volume='inverse_number_density'",
                             "time.integrator='pec'", "interface.curvature='adami2010'",
                             "initial.velocity={type='drop_mode2', U=0.1, radius=0.3, center=[0.5, 0.5, 0.5]}"},
                            4));
  cases.push_back(make_case("sphere_stress_quintic", sphere_3d,
                            {"discretization.kernel='quintic'", "discretization.hdx=1.2",
                             "physics.surface_tension={model='stress', sigma=1.0}", "physics.pressure='rho2'"},
                            4));
  return cases;
}

FingerprintRun run_fingerprint_case(const FingerprintCase& c) {
  SceneDocument document = c.scene;
  const SceneConfig scene = read_scene_config(document);
  return scene.dim == 2 ? run_case<2>(c, scene) : run_case<3>(c, scene);
}

PhysicsFingerprint physics_fingerprint() {
  PhysicsFingerprint fingerprint;
  ContentHash hash;
  for (const FingerprintCase& c : fingerprint_cases()) {
    fingerprint.runs.push_back(run_fingerprint_case(c));
    hash.add(fingerprint.runs.back().name);
    hash.add(fingerprint.runs.back().hash);
  }
  fingerprint.hash = hash.hex();
  return fingerprint;
}

}  // namespace sphst
