#pragma once
// The capillary-wave case (docs/formulation.md §6.6, §7; issue 8): verification/cases/capillary_wave/
// capillary_wave.toml run with a chosen surface-tension model, kernel, hdx and resolution
// (particles per wavelength), its wave amplitude measured every `record_every` steps and compared
// with Prosperetti's (1981) viscous initial-value solution, tabulated in
// reference/data/prosperetti_capillary_wave.csv (reference/capillary_wave_table.py).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kernels/kernel_type.hpp"
#include "particles/particles.hpp"
#include "physics/time_step_limits.hpp"
#include "scene/physics_config.hpp"
#include "scene/scene_config.hpp"

namespace sphst::capillary_wave {

struct CapillaryWaveConfig {
  SurfaceTensionModel model = SurfaceTensionModel::csf;
  KernelType kernel = KernelType::quintic;
  double hdx = 1.5;
  int resolution = 32;          // particles per wavelength: dx = wavelength / resolution
  std::optional<double> t_end;  // the scene's when not given
  int record_every = 8;
  std::vector<std::string> overrides;  // further scene overrides (`sphst run --set` syntax), applied last
  std::string label() const;           // e.g. "capillary_wave_csf_quintic_hdx1.5_n32"
};

struct WaveSample {
  double t;
  double amplitude;  // wave_amplitude of the band
  double kinetic_energy, max_speed;
};

struct CapillaryWaveResult {
  CapillaryWaveConfig config;
  double dx = 0, sigma = 0, nu = 0, a0 = 0, k = 0, t_end = 0;
  std::vector<WaveSample> samples;
  bool blown_up = false;
  std::string blow_up_reason;
  std::array<TimeStepLimit, 4> initial_limits{};  // sound, force, viscous, capillary at t = 0
  long steps = 0, particles = 0;
  double wall_seconds = 0;
};

// The scene a configuration runs: the scene file with the configuration's overrides.
SceneConfig capillary_wave_scene(const CapillaryWaveConfig& config);

CapillaryWaveResult run_capillary_wave(const CapillaryWaveConfig& config);

// The first sine Fourier mode of the indicator of `phase`: (2/L) sum over its owned particles
// of V_b sin(k x_b), V_b = m_b / rho_b, x along the wave, L the box length along it. For a phase
// filling the band between a lower interface y = y1 + eta_1(x) and an upper one
// y = y2 + eta_2(x) it is (the sine mode of eta_2) - (that of eta_1), whatever the lattice: the
// band's whole volume is counted, never cut (a cut parallel to the interface would cross the
// moving fluid and bias the measure by the flow there, e^(-k lambda / 2) = 4 % of a at half the
// band). With one interface of the scene's band displaced it is the wave's amplitude; in the
// doubly periodic box it follows the band's varicose mode (both interfaces in opposite phase).
Real wave_amplitude(const Particles<2>& p, const InterfaceWaveConfig& wave, Real along_length, int phase);

// Prosperetti's a(t)/a0 at the scene's parameters (and at 2 sigma), read from the table.
class ProsperettiTable {
 public:
  // Throws std::runtime_error if the file cannot be read or has no rows.
  explicit ProsperettiTable(const std::filesystem::path& file);
  static std::filesystem::path default_file();  // reference/data/prosperetti_capillary_wave.csv
  // Throws std::invalid_argument unless sigma, nu, k and a0 are the table's (relative 1e-12).
  void check_parameters(double sigma, double nu, double k, double a0) const;
  // Linear interpolation of a(t)/a0 (at 2 sigma when doubled_sigma); throws outside the table.
  double amplitude(double t, bool doubled_sigma = false) const;
  double t_end() const { return t_.back(); }

 private:
  std::vector<double> t_, a_, a2_;
  double sigma_ = 0, nu_ = 0, k_ = 0, a0_ = 0;
};

// rms over the samples of (a(t) - a0 a_ref(t)) / a0, the reference at the scene's sigma.
double rms_amplitude_error(const CapillaryWaveResult& result, const ProsperettiTable& table);

// rms over the samples' times of a_ref(t; 2 sigma) - a_ref(t; sigma), in units of a0: what a
// factor-2 error in the surface-tension force would add.
double rms_doubled_sigma_difference(const CapillaryWaveResult& result, const ProsperettiTable& table);

// The first minimum of a sampled signal after t = 0: time and value, refined by the parabola
// through the lowest sample and its two neighbours. Empty when no interior minimum exists.
struct Extremum {
  double t, value;
};
std::optional<Extremum> first_minimum(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace sphst::capillary_wave
