#pragma once
// Definitions of FluidModel<Dim>, instantiated once per dimension (fluid_model_2d.cpp,
// fluid_model_3d.cpp). The force sweep is templated on kernel, pressure form, viscosity model
// and density form: the scene's run-time choices are dispatched once per evaluation. The sweeps
// take the neighbour search as a template parameter (a NeighbourList in the solver, anything
// for_each_kernel_pair of interface/gather.hpp visits in a test).
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include "interface/gather.hpp"
#include "kernels/kernel.hpp"
#include "physics/fluid_model.hpp"
#include "physics/pair_terms.hpp"
#include "interface/interface_geometry.hpp"
#include "physics/sweep.hpp"
#include "physics/wall_boundary.hpp"
#include "surface_tension/phase_wise.hpp"
#include "surface_tension/surface_tension.hpp"
#include "surface_tension/surface_tension_pairs.hpp"

namespace sphst {
namespace fluid_detail {

template <int Dim>
struct ForceInputs {
  const Particles<Dim>& p;
  std::span<const Real> pressure;  // p, or p* when a surface-tension model replaces it
  const std::vector<Real>& mu;  // per phase
  const std::vector<Real>& c;   // per phase
  Real h, alpha;
  bool number_density;  // ParticleVolume::inverse_number_density: continuity advances m_a sum_b W_ab
};

// The fused pressure + viscosity (+ continuity) sweep: one gather loop over neighbour pairs.
template <PressureForm P, ViscosityModel V, bool Continuity, class Kernel, class Neighbours, int Dim>
void force_sweep(const Kernel& kernel, const Neighbours& neighbours, const ForceInputs<Dim>& in, Rates<Dim>& out) {
  const Particles<Dim>& p = in.p;
  const std::span<const Vec<Dim>> positions(p.position);
  const Real eta2 = 0.01 * in.h * in.h;
  for_each_owned_particle(p.owned, [&](Index a) {
    const auto sa = static_cast<std::size_t>(a);
    const Vec<Dim> v_a = p.velocity[sa];
    const Real rho_a = p.density[sa], p_a = in.pressure[sa], m_a = p.mass[sa], V_a = m_a / rho_a;
    const Real mu_a = in.mu[static_cast<std::size_t>(p.phase[sa])];
    const Real c_a = in.c[static_cast<std::size_t>(p.phase[sa])];
    Vec<Dim> acc = Vec<Dim>::Zero(), acc_viscous = Vec<Dim>::Zero();  // acc includes acc_viscous (summed pair by pair)
    Real drho = 0;
    for_each_kernel_pair(neighbours, positions, kernel, a, [&](Index b, const KernelPair<Kernel>& k) {
      if (b == a) return;
      const auto sb = static_cast<std::size_t>(b);
      const Vec<Dim>& r_ab = k.r_ab;
      const Vec<Dim> grad_W = k.grad();
      const Real m_b = p.mass[sb], rho_b = p.density[sb];
      if constexpr (P == PressureForm::symmetric)
        acc += symmetric_pressure_term<Dim>(m_b, p_a, in.pressure[sb], rho_a, rho_b, grad_W);
      else if constexpr (P == PressureForm::rho2)
        acc += rho2_pressure_term<Dim>(m_b, p_a, in.pressure[sb], rho_a, rho_b, grad_W);
      else
        acc += hu_adams_pressure_term<Dim>(m_a, p_a, in.pressure[sb], V_a, m_b / rho_b, grad_W);
      if constexpr (V != ViscosityModel::none || Continuity) {
        const Vec<Dim> v_ab = v_a - p.velocity[sb];
        const auto phase_b = static_cast<std::size_t>(p.phase[sb]);
        const Real r2 = r_ab.squaredNorm();
        if constexpr (V != ViscosityModel::none) {
          Vec<Dim> viscous;
          if constexpr (V == ViscosityModel::morris)
            viscous = morris_viscosity_term<Dim>(m_b, mu_a, in.mu[phase_b], rho_a, rho_b, r_ab, r2, grad_W, v_ab, eta2);
          else
            viscous = artificial_viscosity_term<Dim>(m_b, in.alpha, in.h, 0.5 * (c_a + in.c[phase_b]), 0.5 * (rho_a + rho_b),
                                                     r_ab, r2, v_ab, grad_W);
          acc += viscous;
          acc_viscous += viscous;
        }
        if constexpr (Continuity) drho += continuity_term<Dim>(in.number_density ? m_a : m_b, v_ab, grad_W);
      }
    });
    out.acceleration[sa] = acc;
    if constexpr (V != ViscosityModel::none) out.viscous_acceleration[sa] = acc_viscous;
    if constexpr (Continuity) out.density_rate[sa] = drho;
  });
}

template <ParticleVolume Volume, class Kernel, class Neighbours, int Dim>
void density_summation_sweep(const Kernel& kernel, const Neighbours& neighbours, Particles<Dim>& p) {
  for_each_owned_particle(p.owned, [&](Index a) {
    const Real m_a = p.mass[static_cast<std::size_t>(a)];
    Real rho = 0;
    for_each_kernel_pair(neighbours, std::span<const Vec<Dim>>(p.position), kernel, a, [&](Index b, const KernelPair<Kernel>& k) {
      if constexpr (Volume == ParticleVolume::mass_over_density)
        rho += density_summation_term(p.mass[static_cast<std::size_t>(b)], k.W());
      else
        rho += number_density_summation_term(m_a, k.W());
    });
    p.density[static_cast<std::size_t>(a)] = rho;
  });
}

template <class Kernel, class Neighbours, int Dim>
void xsph_sweep(const Kernel& kernel, const Neighbours& neighbours, const Particles<Dim>& p, Real eps, Rates<Dim>& out) {
  for_each_owned_particle(p.owned, [&](Index a) {
    const auto sa = static_cast<std::size_t>(a);
    Vec<Dim> dv = Vec<Dim>::Zero();
    for_each_kernel_pair(neighbours, std::span<const Vec<Dim>>(p.position), kernel, a, [&](Index b, const KernelPair<Kernel>& k) {
      const auto sb = static_cast<std::size_t>(b);
      dv += xsph_term<Dim>(eps, p.mass[sb], p.velocity[sb] - p.velocity[sa], p.density[sa], p.density[sb], k.W());
    });
    out.xsph_velocity[sa] = dv;
  });
}

template <class Kernel, class Neighbours, int Dim>
void thermal_energy_sweep(const Kernel& kernel, const Neighbours& neighbours, const Particles<Dim>& p, Rates<Dim>& out) {
  for_each_owned_particle(p.owned, [&](Index a) {
    const auto sa = static_cast<std::size_t>(a);
    Real du = 0;
    for_each_kernel_pair(neighbours, std::span<const Vec<Dim>>(p.position), kernel, a, [&](Index b, const KernelPair<Kernel>& k) {
      if (b == a) return;
      const auto sb = static_cast<std::size_t>(b);
      du += thermal_energy_term<Dim>(p.mass[sb], p.pressure[sa], p.pressure[sb], p.density[sa], p.density[sb],
                                     p.velocity[sa] - p.velocity[sb], k.grad());
    });
    out.energy_rate[sa] = du;
  });
}

// Particle-shifting velocity (pair_terms.hpp) from the concentration gradient and, in the same
// loop, the phase-difference normal sum_b V_b [phase_b != phase_a] grad W_ab, reliable where
// |n| h > eps.
template <class Kernel, class Neighbours, int Dim>
void shifting_sweep(const Kernel& kernel, const Neighbours& neighbours, const Particles<Dim>& p, Real A, Real h, Real dx,
                    Real reliable_eps, Rates<Dim>& out) {
  const Real W_dx = kernel.W(dx);
  for_each_owned_particle(p.owned, [&](Index a) {
    const auto sa = static_cast<std::size_t>(a);
    Vec<Dim> grad_C = Vec<Dim>::Zero(), n = Vec<Dim>::Zero();
    for_each_kernel_pair(neighbours, std::span<const Vec<Dim>>(p.position), kernel, a, [&](Index b, const KernelPair<Kernel>& k) {
      if (b == a) return;
      const auto sb = static_cast<std::size_t>(b);
      const Real V_b = p.mass[sb] / p.density[sb];
      const Vec<Dim> grad_W = k.grad();
      grad_C += shifting_gradient_term<Dim>(V_b, k.W(), W_dx, grad_W);
      if (p.phase[sb] != p.phase[sa]) n += V_b * grad_W;
    });
    const Real n_norm = n.norm();
    const Vec<Dim> n_unit = n_norm * h > reliable_eps ? Vec<Dim>(n / n_norm) : Vec<Dim>::Zero();
    out.shifting_velocity[sa] = shifting_velocity<Dim>(A, h, p.velocity[sa].norm(), grad_C, n_unit);
  });
}

// Calls fn.template operator()<P, V, Continuity>() for the scene's run-time choices.
template <class Fn>
void with_force_terms(const PhysicsConfig& physics, Fn&& fn) {
  auto with_density = [&]<PressureForm P, ViscosityModel V>() {
    if (physics.density == DensityForm::continuity) fn.template operator()<P, V, true>();
    else fn.template operator()<P, V, false>();
  };
  auto with_viscosity = [&]<PressureForm P>() {
    switch (physics.viscosity) {
      case ViscosityModel::none: return with_density.template operator()<P, ViscosityModel::none>();
      case ViscosityModel::morris: return with_density.template operator()<P, ViscosityModel::morris>();
      case ViscosityModel::artificial: return with_density.template operator()<P, ViscosityModel::artificial>();
    }
  };
  switch (physics.pressure) {
    case PressureForm::symmetric: return with_viscosity.template operator()<PressureForm::symmetric>();
    case PressureForm::rho2: return with_viscosity.template operator()<PressureForm::rho2>();
    case PressureForm::hu_adams: return with_viscosity.template operator()<PressureForm::hu_adams>();
  }
}

}  // namespace fluid_detail

template <int Dim>
FluidModel<Dim>::FluidModel(const SceneConfig& scene, const SurfaceTensionModelEntry<Dim>* surface_tension)
    : scene_(scene), surface_tension_(surface_tension), context_(make_evaluation_context(scene)) {
  const SurfaceTensionModel named = scene.physics.surface_tension.model;
  if (surface_tension && named == SurfaceTensionModel::none)
    throw std::invalid_argument("a surface-tension model in place of the scene's needs a scene with one (for sigma)");
  if (!surface_tension && named != SurfaceTensionModel::none) surface_tension_ = &surface_tension_model<Dim>(named);
  eos_.type = scene_.physics.eos;
  eos_.background = scene_.physics.background_pressure;
  for (const PhaseConfig& phase : scene.phases) {
    eos_.rho0.push_back(phase.rho0);
    eos_.c.push_back(phase.c);
    eos_.gamma.push_back(phase.gamma);
    mu_.push_back(phase.mu);
    c_.push_back(phase.c);
    c_max_ = std::max(c_max_, phase.c);
    if (scene_.physics.viscosity == ViscosityModel::morris) nu_max_ = std::max(nu_max_, phase.mu / phase.rho0);
  }
  for (int k = 0; k < Dim; ++k) gravity_[k] = scene.physics.gravity[static_cast<std::size_t>(k)];
}

template <int Dim>
Real FluidModel<Dim>::capillary_time_step() const {
  if (!has_surface_tension()) return std::numeric_limits<Real>::infinity();
  return sphst::capillary_time_step(scene_, context_.flow.h);
}

template <int Dim>
Real FluidModel<Dim>::surface_energy(const Particles<Dim>& p, const Rates<Dim>& rates) const {
  return has_surface_tension() ? sphst::surface_energy<Dim>(scene_, p, rates.interface, rates.phase_interface) : 0;
}

template <int Dim>
void FluidModel<Dim>::allocate(Particles<Dim>& p, Rates<Dim>& rates) const {
  const auto n = static_cast<std::size_t>(p.size());
  rates.acceleration.assign(n, Vec<Dim>::Zero());
  if (scene_.physics.viscosity != ViscosityModel::none) {
    rates.viscous_acceleration.assign(n, Vec<Dim>::Zero());
    if (p.viscous_dissipation.empty()) p.viscous_dissipation.assign(n, 0);
  }
  if (scene_.physics.density == DensityForm::continuity) rates.density_rate.assign(n, 0);
  if (scene_.physics.xsph > 0) rates.xsph_velocity.assign(n, Vec<Dim>::Zero());
  if (scene_.physics.shifting > 0) rates.shifting_velocity.assign(n, Vec<Dim>::Zero());
  if (scene_.physics.thermal_energy) {
    rates.energy_rate.assign(n, 0);
    if (p.internal_energy.empty()) p.internal_energy.assign(n, 0);
  }
  if (has_surface_tension()) {
    if (scene_.physics.surface_tension_phases.multiphase()) {
      rates.phase_interface.resize(scene_.phases.size());
      for (InterfaceFields<Dim>& fields : rates.phase_interface) fields.resize(p.size());
      rates.phase_color.assign(n, 0);
    } else {
      rates.interface.resize(p.size());
    }
    if (surface_tension_->force_pressure) rates.force_pressure.assign(n, 0);
  }
}

template <int Dim>
void FluidModel<Dim>::surface_tension_acceleration(const Particles<Dim>& p, const NeighbourList<Dim>& neighbours,
                                                   const Rates<Dim>& rates, std::span<Vec<Dim>> out) const {
  std::fill(out.begin(), out.end(), Vec<Dim>::Zero());
  if (!surface_tension_) return;
  for_each_surface_tension_input<Dim>(scene_, context_, p, neighbours, rates.interface, rates.phase_interface,
                                      [&](const SurfaceTensionInputs<Dim>& in) { surface_tension_->add_acceleration(in, out); });
}

template <int Dim>
void FluidModel<Dim>::evaluate(Particles<Dim>& p, const NeighbourList<Dim>& neighbours, Rates<Dim>& rates,
                               StageTimers& timers, const NeighbourList<Dim>* wall_neighbours) const {
  if (p.walls > 0 && !wall_neighbours) throw std::invalid_argument("FluidModel::evaluate: wall particles need their neighbour list");
  with_stage_kernel<Dim>(context_, context_.flow, [&](const auto& kernel) {
    if (scene_.physics.density == DensityForm::summation)
      timers.time("density", [&] {
        if (scene_.physics.volume == ParticleVolume::mass_over_density)
          fluid_detail::density_summation_sweep<ParticleVolume::mass_over_density>(kernel, neighbours, p);
        else
          fluid_detail::density_summation_sweep<ParticleVolume::inverse_number_density>(kernel, neighbours, p);
      });
    if (has_surface_tension())
      timers.time("interface", [&] {
        compute_surface_tension_geometry<Dim>(scene_, context_, *surface_tension_, p, neighbours, rates.interface, rates.phase_interface,
                                              rates.phase_color);
      });
    timers.time("pressure", [&] {
      for_each_owned_particle(p.owned, [&](Index a) {
        const auto s = static_cast<std::size_t>(a);
        p.pressure[s] = eos_.pressure(p.phase[s], p.density[s]);
      });
    });
    if (p.walls > 0)
      timers.time("walls", [&] { update_wall_particles(kernel, *wall_neighbours, p, eos_, gravity_, std::pow(scene_.dx, Dim)); });
    const auto for_each_st_input = [&](auto&& fn) {
      for_each_surface_tension_input<Dim>(scene_, context_, p, neighbours, rates.interface, rates.phase_interface, fn);
    };
    if (surface_tension_ && surface_tension_->force_pressure)
      timers.time("surface_tension", [&] {
        // p* starts from p (walls keep it: no interface reaches them), each geometry replaces it in turn.
        std::copy(p.pressure.begin(), p.pressure.end(), rates.force_pressure.begin());
        for_each_st_input([&](const SurfaceTensionInputs<Dim>& in) { surface_tension_->force_pressure(in, rates.force_pressure); });
      });
    timers.time("forces", [&] {
      const std::span<const Real> pressure = rates.force_pressure.empty() ? std::span<const Real>(p.pressure)
                                                                          : std::span<const Real>(rates.force_pressure);
      const fluid_detail::ForceInputs<Dim> in{p, pressure, mu_, c_, context_.flow.h, scene_.physics.artificial_alpha,
                                              scene_.physics.volume == ParticleVolume::inverse_number_density};
      fluid_detail::with_force_terms(scene_.physics, [&]<PressureForm P, ViscosityModel V, bool Continuity>() {
        fluid_detail::force_sweep<P, V, Continuity>(kernel, neighbours, in, rates);
      });
      if (scene_.physics.xsph > 0) fluid_detail::xsph_sweep(kernel, neighbours, p, scene_.physics.xsph, rates);
      if (scene_.physics.thermal_energy) fluid_detail::thermal_energy_sweep(kernel, neighbours, p, rates);
    });
    if (scene_.physics.shifting > 0)
      timers.time("shifting", [&] {
        fluid_detail::shifting_sweep(kernel, neighbours, p, scene_.physics.shifting, context_.flow.h, context_.dx,
                                     context_.reliable_eps, rates);
      });
    if (surface_tension_)
      timers.time("surface_tension", [&] {
        for_each_st_input([&](const SurfaceTensionInputs<Dim>& in) { surface_tension_->add_acceleration(in, rates.acceleration); });
      });
  });
  const bool gravity = scene_.physics.has_gravity();
  Real a_max = 0;  // a fixed-order reduction
  for (Index a = 0; a < p.owned; ++a) {
    Vec<Dim>& acc = rates.acceleration[static_cast<std::size_t>(a)];
    if (gravity) acc += gravity_;  // the body force
    a_max = std::max(a_max, acc.norm());
  }
  rates.max_acceleration = a_max;
}

template <int Dim>
Real FluidModel<Dim>::potential_energy(const Particles<Dim>& p) const {
  Real energy = 0;
  for (Index a = 0; a < p.owned; ++a) energy -= p.mass[static_cast<std::size_t>(a)] * gravity_.dot(p.position[static_cast<std::size_t>(a)]);
  return energy;
}

template <int Dim>
Real FluidModel<Dim>::compressional_energy(const Particles<Dim>& p) const {
  Real energy = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    energy += p.mass[s] * eos_.compressional_energy(p.phase[s], p.density[s]);
  }
  return energy;
}

}  // namespace sphst
