#pragma once
// Particle storage: structure of arrays, physically reordered by cell for locality.
// Every per-particle array is listed once in visit_arrays (see NamedArrays), so a reorder can never
// forget one (the original id is kept in `id` for output).
#include <algorithm>
#include <cstdint>
#include <span>
#include <tuple>
#include <vector>

#include "core/named_arrays.hpp"
#include "core/parallel.hpp"
#include "core/types.hpp"

namespace sphst {

template <int Dim>
struct Particles : NamedArrays<Particles<Dim>> {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<Real> mass;
  std::vector<Real> density;
  std::vector<Real> pressure;
  std::vector<Real> color;            // 0 on phase 0, 1 on phase 1 (two-phase scenes)
  std::vector<std::int32_t> phase;    // index into the scene's [[phase]] list
  std::vector<Index> id;              // original id (order of generation or of the CSV file)
  std::vector<Real> internal_energy;  // thermal energy per unit mass: empty unless evolved
  // Kinetic energy the viscous force has taken from the particle since t = 0 (the work of its part of
  // each velocity update, run/simulation.hpp): empty without a viscosity model.
  std::vector<Real> viscous_dissipation;

  // Start-of-step copies kept by a multi-stage integrator (empty otherwise); reordered with
  // the rest because a multi-stage step re-sorts between its stages.
  std::vector<Vec<Dim>> position0, velocity0;
  std::vector<Real> density0, internal_energy0;

  // Where each particle stood at the last neighbour-list build (a Verlet skin only, else
  // empty): the lists' candidates are a function of it, so a checkpoint that holds it lets a
  // restart rebuild exactly the same lists (run/simulation.hpp).
  std::vector<Vec<Dim>> neighbour_origin;

  // Particles [0, owned) are this process's fluid; [owned, owned + walls) its fixed wall
  // particles (Adami et al. 2012: they carry a pressure, density, velocity, colour and phase
  // extrapolated from the fluid each evaluation, and are never integrated); [owned + walls,
  // size()) will hold halo copies once domain decomposition exists. Every loop that updates
  // state runs over owned particles.
  Index owned = 0;
  Index walls = 0;

  Index size() const { return static_cast<Index>(id.size()); }

  // Sizes the arrays every scene has; the optional ones stay empty until a model asks.
  void resize(Index n) {
    const auto size = static_cast<std::size_t>(n);
    position.resize(size); velocity.resize(size); mass.resize(size); density.resize(size);
    pressure.resize(size); color.resize(size); phase.resize(size); id.resize(size);
    owned = n;
    walls = 0;
  }

  // Every per-particle array, optional ones included (empty when unused): see NamedArrays.
  template <class Self, class Fn>
  static void visit_arrays(Self& p, Fn& fn) {
    fn("position", p.position); fn("velocity", p.velocity); fn("mass", p.mass); fn("density", p.density);
    fn("pressure", p.pressure); fn("color", p.color); fn("phase", p.phase); fn("id", p.id);
    fn("internal_energy", p.internal_energy); fn("viscous_dissipation", p.viscous_dissipation); fn("position0", p.position0); fn("velocity0", p.velocity0);
    fn("density0", p.density0); fn("internal_energy0", p.internal_energy0); fn("neighbour_origin", p.neighbour_origin);
  }
};

// Reorders the range [offset, offset + order.size()) of every array of `particles`:
// new[offset + i] = old[offset + order[i]]; the particles outside it keep their places (the owned
// range is sorted every step, the walls once). The scratch buffers
// persist between calls, so a reorder in the time loop allocates nothing after the first.
template <int Dim>
class ParticleReorderer {
 public:
  void apply(Particles<Dim>& particles, std::span<const Index> order, std::size_t offset = 0) {
    particles.for_each_array([&](const char*, auto& array) { permute(array, order, offset); });
  }

 private:
  template <class T>
  void permute(std::vector<T>& array, std::span<const Index> order, std::size_t offset) {
    if (array.empty()) return;  // an optional array not in use
    auto& scratch = std::get<std::vector<T>>(scratch_);
    scratch.resize(array.size());
    const std::size_t n = order.size(), end = offset + n;
    std::copy(array.begin(), array.begin() + static_cast<std::ptrdiff_t>(offset), scratch.begin());
#pragma omp parallel for schedule(static) if (n >= parallel_copy_from)
    for (std::size_t i = 0; i < n; ++i) scratch[offset + i] = array[offset + static_cast<std::size_t>(order[i])];
    std::copy(array.begin() + static_cast<std::ptrdiff_t>(end), array.end(), scratch.begin() + static_cast<std::ptrdiff_t>(end));
    array.swap(scratch);
  }

  std::tuple<std::vector<Vec<Dim>>, std::vector<Real>, std::vector<std::int32_t>, std::vector<Index>> scratch_;
};

}  // namespace sphst
