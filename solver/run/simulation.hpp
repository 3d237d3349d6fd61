#pragma once
// One simulation: the particles, the cell grid, the neighbour lists, the flow model, and the
// scene's integrator. The neighbour lists are Verlet lists with the scene's skin: rebuilt, with
// the particles wrapped into the periodic domain and re-sorted by cell, before an evaluation at
// which some particle has moved by half the skin since the last build (or at every evaluation
// when the skin is 0), and only refreshed otherwise. Between rebuilds a particle may stand up to
// half the skin beyond a periodic boundary. Rates are always in the current storage order and
// are consumed before the next sort; only state that lives across a sort (positions,
// velocities, densities, integrator copies) is reordered.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "kernels/kernel.hpp"
#include "neighbours/cell_grid.hpp"
#include "neighbours/neighbour_list.hpp"
#include "particles/particles.hpp"
#include "physics/fluid_model.hpp"
#include "physics/sweep.hpp"
#include "physics/time_step_limits.hpp"
#include "run/diagnostics.hpp"
#include "run/stage_timers.hpp"
#include "scene/scene_config.hpp"
#include "setup/scene_domain.hpp"

namespace sphst {

template <int Dim>
class Simulation {
 public:
  // Sorts the particles, allocates what the scene's models need and evaluates the rates at t = 0.
  // surface_tension: a model in place of the scene's (see FluidModel).
  Simulation(const SceneConfig& scene, Particles<Dim> particles,
             const SurfaceTensionModelEntry<Dim>* surface_tension = nullptr)
      : Simulation(scene, surface_tension) {
    particles_ = std::move(particles);
    for (auto& x : particles_.position) x = domain_.wrap(x);
    allocate_state();
    sort_walls();
    evaluate();
  }

  // Continues a run from a saved state (a checkpoint): sizes the arrays of the owned and wall particles as the
  // scene's models use them, lets `restore(particles, rates)` fill them, and evaluates nothing:
  // the saved rates are those the next step starts from.
  template <class Restore>
  Simulation(const SceneConfig& scene, Index owned, Index walls, Restore&& restore) : Simulation(scene, nullptr) {
    particles_.resize(owned + walls);
    particles_.owned = owned;
    particles_.walls = walls;
    allocate_state();
    restore(particles_, rates_);
    sort_walls();  // the saved walls are in this order already: the sort only rebuilds their grid
    if (uses_skin()) resume_neighbour_lists();
  }

  const Particles<Dim>& particles() const { return particles_; }
  Particles<Dim>& particles() { return particles_; }
  const Rates<Dim>& rates() const { return rates_; }
  const FluidModel<Dim>& model() const { return model_; }
  StageTimers& timers() { return timers_; }
  const NeighbourList<Dim>& neighbours() const { return neighbours_; }
  const Domain<Dim>& domain() const { return domain_; }
  // The neighbour lists built so far (each build sorts the particles by cell).
  Index neighbour_builds() const { return neighbour_builds_; }

  // The stability limits at the current state (docs/formulation.md §5).
  std::array<TimeStepLimit, 4> time_step_limits(Real max_speed) const {
    return {TimeStepLimit{"sound", sound_time_step_limit(model_.h(), model_.max_sound_speed(), max_speed)},
            TimeStepLimit{"force", force_time_step_limit(model_.h(), rates_.max_acceleration)},
            TimeStepLimit{"viscous", viscous_time_step_limit(model_.h(), model_.max_kinematic_viscosity())},
            TimeStepLimit{"capillary", model_.capillary_time_step()}};
  }

  void step(Real dt) {
    if (integrator_ == IntegratorType::verlet) step_verlet(dt);
    else step_pec(dt);
  }

  Diagnostics diagnostics() const {
    Diagnostics d = compute_diagnostics(particles_);
    d.compressional_energy = model_.compressional_energy(particles_);
    d.surface_energy = model_.surface_energy(particles_, rates_);
    d.potential_energy = model_.potential_energy(particles_);
    if (!particles_.internal_energy.empty())
      for (Index a = 0; a < particles_.owned; ++a)
        d.thermal_energy += particles_.mass[static_cast<std::size_t>(a)] * particles_.internal_energy[static_cast<std::size_t>(a)];
    if (!particles_.viscous_dissipation.empty())
      for (Index a = 0; a < particles_.owned; ++a) d.viscous_dissipation += particles_.viscous_dissipation[static_cast<std::size_t>(a)];
    return d;
  }

 private:
  // Rebuilds the neighbour lists if they are stale, refreshes them otherwise, and evaluates the
  // rates.
  void evaluate() {
    if (neighbour_lists_are_stale()) {
      rebuild_neighbour_lists();
    } else {
      timers_.time("neighbour_list", [&] {
        neighbours_.refresh();
        if (particles_.walls > 0) wall_neighbours_.refresh();
      });
    }
    // W and F of the flow kernel at every pair, once: the sweeps with that kernel (and the
    // interface stages when their h is the flow's) read them.
    timers_.time("kernel_table", [&] {
      with_stage_kernel<Dim>(model_.context(), model_.context().flow, [&](const auto& kernel) { neighbours_.tabulate(kernel); });
    });
    model_.evaluate(particles_, neighbours_, rates_, timers_, particles_.walls > 0 ? &wall_neighbours_ : nullptr);
  }

  // True when a rebuild is due: no skin, a forced rebuild, or some owned particle has moved by
  // (nearly) half the skin since the last build. The slack covers the round-off of the pair
  // vectors the lists compare: a few units in the last place of the largest coordinate (bounded
  // by the sum over axes of the domain's largest |bound|).
  bool neighbour_lists_are_stale() const {
    if (!built_ || !uses_skin()) return true;
    Real coordinate_scale = neighbours_.reach();  // bounds |x| in the domain, plus the reach
    for (int k = 0; k < Dim; ++k) coordinate_scale += std::max(std::abs(domain_.min[k]), std::abs(domain_.max[k]));
    const Real slack = 16 * std::numeric_limits<Real>::epsilon() * coordinate_scale;
    const Real half_skin = Real(0.5) * (neighbours_.reach() - neighbours_.support()) - slack;
    Real max_d2 = 0;  // a max reduction: the same for any thread count
    const auto& x = particles_.position;
#pragma omp parallel for schedule(static) reduction(max : max_d2)
    for (Index a = 0; a < particles_.owned; ++a)
      max_d2 = std::max(max_d2, (x[static_cast<std::size_t>(a)] - particles_.neighbour_origin[static_cast<std::size_t>(a)]).squaredNorm());
    return !(max_d2 < half_skin * half_skin);  // a non-finite position rebuilds too
  }

  // Wraps the owned particles into the periodic domain, sorts them by cell (the walls keep their
  // once-sorted order) and lists the pairs of the fluid particles and of the walls.
  void rebuild_neighbour_lists() {
    auto& p = particles_;
    timers_.time("grid_build", [&] {
      for_each_owned_particle(p.owned, [&](Index a) { p.position[static_cast<std::size_t>(a)] = domain_.wrap(p.position[static_cast<std::size_t>(a)]); });
      reorder_.apply(p, grid_.build(std::span<const Vec<Dim>>(p.position.data(), static_cast<std::size_t>(p.owned))));
    });
    const CellGrid<Dim>* walls = p.walls > 0 ? &wall_grid_ : nullptr;
    timers_.time("neighbour_list", [&] {
      neighbours_.build(grid_, p.position, p.owned, walls, model_.support());
      if (walls) wall_neighbours_.build_for_points(grid_, p.position, p.owned, p.walls, model_.support());
    });
    if (uses_skin()) std::copy(p.position.begin(), p.position.end(), p.neighbour_origin.begin());  // walls included
    built_ = true;
    ++neighbour_builds_;
  }

  // A restart's lists: the candidates of the checkpointed run's last build, found again at the
  // positions of that build (Particles::neighbour_origin, in whose cell order the particles
  // still are: the sort is the identity), then refreshed at the current positions. The run
  // continues bitwise as if it had not stopped, whatever step the checkpoint was written at.
  void resume_neighbour_lists() {
    auto& p = particles_;
    timers_.time("grid_build", [&] {
      reorder_.apply(p, grid_.build(std::span<const Vec<Dim>>(p.neighbour_origin.data(), static_cast<std::size_t>(p.owned))));
    });
    const std::span<const Vec<Dim>> origin(p.neighbour_origin);  // after the reorder, which may swap the arrays
    timers_.time("neighbour_list", [&] {
      neighbours_.build(grid_, origin, p.owned, p.walls > 0 ? &wall_grid_ : nullptr, model_.support());
      neighbours_.read_positions(p.position);
      neighbours_.refresh();
      if (p.walls > 0) {
        wall_neighbours_.build_for_points(grid_, origin, p.owned, p.walls, model_.support());
        wall_neighbours_.read_positions(p.position);
        wall_neighbours_.refresh();
      }
    });
    built_ = true;
  }

  // Verlet lists (a skin the periodic box leaves room for): the grid reaches beyond the support.
  bool uses_skin() const { return grid_.support() > model_.support(); }

  // The wall particles never move: sorted by cell once, into their own grid.
  void sort_walls() {
    if (particles_.walls == 0) return;
    const std::span<const Vec<Dim>> walls(particles_.position.data() + particles_.owned, static_cast<std::size_t>(particles_.walls));
    reorder_.apply(particles_, wall_grid_.build(walls), static_cast<std::size_t>(particles_.owned));
  }

  Simulation(const SceneConfig& scene, const SurfaceTensionModelEntry<Dim>* surface_tension)
      : integrator_(scene.time.integrator),
        domain_(make_domain<Dim>(scene)),
        model_(scene, surface_tension),
        grid_(domain_, neighbour_reach(scene, domain_, model_.support())),
        wall_grid_(domain_, grid_.support()),
        neighbours_(scene.pair_storage) {}

  // The radius the Verlet lists find candidates within: (1 + skin) x the support, less where a
  // periodic axis is shorter than twice that (at most one image of a particle within the reach).
  static Real neighbour_reach(const SceneConfig& scene, const Domain<Dim>& domain, Real support) {
    Real reach = (1 + scene.skin) * support;
    for (int k = 0; k < Dim; ++k)
      if (domain.periodic[k]) reach = std::min(reach, Real(0.5) * domain.length(k));
    return std::max(reach, support);
  }

  // The rate arrays and the optional particle arrays the models and the integrator use.
  void allocate_state() {
    model_.allocate(particles_, rates_);
    const auto n = static_cast<std::size_t>(particles_.size());
    if (integrator_ == IntegratorType::pec) {
      particles_.position0.resize(n);
      particles_.velocity0.resize(n);
    }
    if (model_.physics().density == DensityForm::continuity) particles_.density0.resize(n);
    if (uses_skin()) particles_.neighbour_origin.resize(n);
    if (!particles_.internal_energy.empty() && integrator_ == IntegratorType::pec) particles_.internal_energy0.resize(n);
  }

  // Kick-drift-kick velocity Verlet (symplectic for conservative forces), one evaluation per
  // step. A continuity density is kicked like the velocity; the evaluation at t + dt sees it
  // predicted as rho + dt drho/dt.
  void step_verlet(Real dt) {
    auto& p = particles_;
    const bool continuity = !rates_.density_rate.empty();
    timers_.time("integration", [&] {
      for_each_owned_particle(p.owned, [&](Index a) {
        const auto s = static_cast<std::size_t>(a);
        kick_velocity(s, p.velocity[s], 0.5 * dt);
        if (continuity) {
          p.density0[s] = p.density[s] + 0.5 * dt * rates_.density_rate[s];
          p.density[s] = p.density0[s] + 0.5 * dt * rates_.density_rate[s];
        }
        if (!p.internal_energy.empty()) p.internal_energy[s] += 0.5 * dt * rates_.energy_rate[s];
        p.position[s] += dt * moving_velocity(s);
      });
    });
    evaluate();
    timers_.time("integration", [&] {
      for_each_owned_particle(p.owned, [&](Index a) {
        const auto s = static_cast<std::size_t>(a);
        kick_velocity(s, p.velocity[s], 0.5 * dt);
        if (continuity) p.density[s] = p.density0[s] + 0.5 * dt * rates_.density_rate[s];
        if (!p.internal_energy.empty()) p.internal_energy[s] += 0.5 * dt * rates_.energy_rate[s];
      });
    });
  }

  // Predictor-corrector (midpoint), two evaluations per step, as in the seed report's
  // framework: predict the state at t + dt/2 from the rates at t, evaluate there, advance the
  // start-of-step state by dt with the midpoint rates, evaluate at t + dt.
  void step_pec(Real dt) {
    auto& p = particles_;
    const bool continuity = !rates_.density_rate.empty(), thermal = !p.internal_energy.empty();
    timers_.time("integration", [&] {
      for_each_owned_particle(p.owned, [&](Index a) {
        const auto s = static_cast<std::size_t>(a);
        p.position0[s] = p.position[s];
        p.velocity0[s] = p.velocity[s];
        p.position[s] += 0.5 * dt * moving_velocity(s);
        p.velocity[s] += 0.5 * dt * rates_.acceleration[s];
        if (continuity) {
          p.density0[s] = p.density[s];
          p.density[s] += 0.5 * dt * rates_.density_rate[s];
        }
        if (thermal) {
          p.internal_energy0[s] = p.internal_energy[s];
          p.internal_energy[s] += 0.5 * dt * rates_.energy_rate[s];
        }
      });
    });
    evaluate();
    timers_.time("integration", [&] {
      for_each_owned_particle(p.owned, [&](Index a) {
        const auto s = static_cast<std::size_t>(a);
        p.position[s] = p.position0[s] + dt * moving_velocity(s);
        p.velocity[s] = p.velocity0[s];
        kick_velocity(s, p.velocity[s], dt);
        if (continuity) p.density[s] = p.density0[s] + dt * rates_.density_rate[s];
        if (thermal) p.internal_energy[s] = p.internal_energy0[s] + dt * rates_.energy_rate[s];
      });
    });
    evaluate();
  }

  // v += dt_kick a with the current rates, and the kinetic energy the viscous part of that update takes
  // added to the particle's dissipation: -m (v + dv/2) . dt_kick a_viscous, the exact split of the
  // kinetic-energy change m (v + dv/2) . dv between the force's parts (docs/formulation.md §2).
  void kick_velocity(std::size_t s, Vec<Dim>& v, Real dt_kick) {
    const Vec<Dim> dv = dt_kick * rates_.acceleration[s];
    if (!rates_.viscous_acceleration.empty())
      particles_.viscous_dissipation[s] -= particles_.mass[s] * (v + Real(0.5) * dv).dot(dt_kick * rates_.viscous_acceleration[s]);
    v += dv;
  }

  // The velocity particles move with: v, plus the XSPH correction (R 2.21) and the
  // particle-shifting velocity when selected.
  Vec<Dim> moving_velocity(std::size_t s) const {
    Vec<Dim> v = particles_.velocity[s];
    if (!rates_.xsph_velocity.empty()) v += rates_.xsph_velocity[s];
    if (!rates_.shifting_velocity.empty()) v += rates_.shifting_velocity[s];
    return v;
  }

  IntegratorType integrator_;
  Domain<Dim> domain_;
  FluidModel<Dim> model_;
  CellGrid<Dim> grid_;       // the owned particles', rebuilt with the lists
  CellGrid<Dim> wall_grid_;  // the wall particles', built once
  NeighbourList<Dim> neighbours_;       // the owned particles' pairs
  NeighbourList<Dim> wall_neighbours_;  // the wall particles' pairs with the owned ones
  bool built_ = false;                  // the lists exist
  Index neighbour_builds_ = 0;
  Particles<Dim> particles_;
  ParticleReorderer<Dim> reorder_;
  Rates<Dim> rates_;
  StageTimers timers_;
};

}  // namespace sphst
