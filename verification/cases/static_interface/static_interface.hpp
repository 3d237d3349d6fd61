#pragma once
// The static flat interface KE study (docs/formulation.md §6.1; the seed report's test): the scene
// verification/cases/static_interface/static_flat_interface.toml with sigma = 1 and one configuration (kernel, hdx,
// per-stage hdx, surface-tension model, seed), run to t_end with the automatic time step.
// Recorded every `record_every` steps: log10 of the mean KE per particle, the max speed over
// the capillary speed sqrt(sigma/(rho dx)), the energy budget, the number of particles that
// crossed the interface (a band particle more than 1.5 dx beyond its initial band edge, or the
// reverse) and the interface thickness (area of 0.05 < smoothed colour < 0.95 over the
// interface length).
#include <limits>
#include <string>
#include <vector>

#include "kernels/kernel_type.hpp"
#include "scene/physics_config.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::surface_tension_cases {

struct StaticInterfaceConfig {
  KernelType kernel = KernelType::quintic;
  double hdx = 1.5, hdx_normal = 1.5, hdx_curvature = 1.5;
  SurfaceTensionModel model = SurfaceTensionModel::csf;
  bool stabilised = false;  // the stress form's S* = S - I max(delta) (R 4.22)
  double sigma = 1.0;
  unsigned seed = 1;
  double t_end = 0.5;
  // The CI gate's end time: the step is clipped to land on it and the state there is recorded, so
  // the gate (the same run with t_end = t_gate) reproduces the study's run up to t_gate exactly.
  double t_gate = 0.05;
  int record_every = 20;
  double mu = 0;        // Morris viscosity of both phases (0: inviscid, as in §6.1)
  double shifting = 0;  // particle-shifting coefficient A (0: off, as in §6.1)
  std::string pressure;          // [physics] pressure form ("": the scene's, symmetric, as in §6.1)
  double background_pressure = 0;  // [physics] background_pressure (0: none, as in §6.1)
  // > 0: start from a relaxed arrangement instead of the lattice: the same scene from rest with Morris
  // viscosity relax_mu run to relax_time, then its positions with the scene's own initial velocities.
  double relax_time = 0;
  double relax_mu = 0.05;
  // A surface-tension force in place of the model's (the library API; a test's broken force).
  const SurfaceTensionModelEntry<2>* force = nullptr;
  std::string model_name() const;  // the model's registered name, "stress_stabilised" for S*
  std::string label() const;  // e.g. "quintic_hdx1.5_n1.5_k1.5_csf_seed1", "..._mu0.01", "..._shift2", "..._rho2_pb66.7_relax1"
};

struct StaticInterfaceSample {
  double t, log10_mean_ke, max_speed_over_capillary, kinetic, compressional, surface;
  int crossed;
  double thickness;
};

struct StaticInterfaceResult {
  StaticInterfaceConfig config;
  std::vector<StaticInterfaceSample> samples;
  bool blown_up = false;
  std::string blow_up_reason;
  double log10_ke_growth_at_gate = std::numeric_limits<double>::quiet_NaN();  // log10 KE(t_gate) - log10 KE(0); NaN if not reached
  double wall_seconds = 0;
  long steps = 0;
  double log10_ke_growth() const { return samples.back().log10_mean_ke - samples.front().log10_mean_ke; }
  double max_log10_ke_growth() const;
  int max_crossed() const;
};

StaticInterfaceResult run_static_interface(const StaticInterfaceConfig& config);

}  // namespace sphst::surface_tension_cases
