#pragma once
// Every key a scene file may hold (docs/scene_reference.md), '#' standing for the index in an
// array of tables. read_scene_config checks a scene's keys against this list before it reads
// anything, so a misspelt table or key is named first, with "did you mean", instead of the
// missing-key or cross-key error it causes (a key listed here that the scene's choices do not
// use, such as gamma without eos = "tait", is still refused later as unknown).
#include <array>
#include <string_view>

namespace sphst {

inline constexpr std::array<std::string_view, 69> scene_keys{
    "dim",
    "domain.min", "domain.max", "domain.periodic", "domain.walls",
    "discretization.dx", "discretization.kernel", "discretization.hdx", "discretization.hdx_normal",
    "discretization.hdx_curvature", "discretization.skin", "discretization.pair_storage",
    "phase.#.name", "phase.#.rho0", "phase.#.c", "phase.#.mu", "phase.#.gamma",
    "particles.file", "particles.fill_phase",
    "particles.region.#.shape", "particles.region.#.phase", "particles.region.#.min", "particles.region.#.max",
    "particles.region.#.axis", "particles.region.#.center", "particles.region.#.radius",
    "particles.interface_wave.normal_axis", "particles.interface_wave.along_axis", "particles.interface_wave.level",
    "particles.interface_wave.amplitude", "particles.interface_wave.wavelength", "particles.interface_wave.extent",
    "initial.velocity.type", "initial.velocity.speed", "initial.velocity.seed", "initial.velocity.V0",
    "initial.velocity.r0", "initial.velocity.center", "initial.velocity.U", "initial.velocity.radius",
    "initial.hydrostatic",
    "time.t_end", "time.dt", "time.integrator", "time.allow_unstable_dt", "time.blowup_ke_factor",
    "output.every", "output.diagnostics_every", "output.checkpoint_every", "output.fields",
    "physics.density", "physics.eos", "physics.particle_volume", "physics.pressure", "physics.viscosity",
    "physics.artificial_alpha", "physics.xsph", "physics.background_pressure", "physics.shifting", "physics.thermal_energy", "physics.gravity",
    "physics.surface_tension.model", "physics.surface_tension.sigma", "physics.surface_tension.stabilised",
    "physics.surface_tension.pair.#.phases", "physics.surface_tension.pair.#.sigma",
    "interface.normal", "interface.curvature", "interface.reliable_eps",
};

}  // namespace sphst
