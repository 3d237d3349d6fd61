#include "capillary_wave_case.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "case_scene.hpp"
#include "run/fixed_time_step.hpp"
#include "run/time_loop.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::capillary_wave {

namespace {

const std::filesystem::path scene_file = std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/capillary_wave/capillary_wave.toml";
constexpr int band_phase = 1;  // the scene's phase below the wave's level

}  // namespace

std::string CapillaryWaveConfig::label() const {
  char text[200];
  std::snprintf(text, sizeof text, "capillary_wave_%s_%s_hdx%g_n%d", surface_tension_model<2>(model).name,
                std::string(kernel_name(kernel)).c_str(), hdx, resolution);
  return text;
}

SceneConfig capillary_wave_scene(const CapillaryWaveConfig& config) {
  SceneDocument doc = SceneDocument::load(scene_file);
  cases::override_surface_tension(doc, config.model, doc.get<double>("physics.surface_tension.sigma"));
  cases::override_string(doc, "discretization.kernel", std::string(kernel_name(config.kernel)));
  cases::override_number(doc, "discretization.hdx", config.hdx);
  cases::override_number(doc, "discretization.dx", doc.get<double>("particles.interface_wave.wavelength") / config.resolution);
  if (config.t_end) cases::override_number(doc, "time.t_end", *config.t_end);
  for (const std::string& o : config.overrides) doc.apply_override(o);
  return read_scene_config(doc);
}

Real wave_amplitude(const Particles<2>& p, const InterfaceWaveConfig& wave, Real along_length, int phase) {
  const Real k = 2 * std::numbers::pi / wave.wavelength;
  Real sum = 0;
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    if (p.phase[s] == phase) sum += p.mass[s] / p.density[s] * std::sin(k * p.position[s][wave.along_axis]);
  }
  return 2 * sum / along_length;
}

CapillaryWaveResult run_capillary_wave(const CapillaryWaveConfig& config) {
  const SceneConfig scene = capillary_wave_scene(config);
  if (!scene.interface_wave) throw std::invalid_argument(scene_file.string() + ": no [particles.interface_wave]");
  const InterfaceWaveConfig& wave = *scene.interface_wave;
  const Real along_length = scene.domain_max[wave.along_axis] - scene.domain_min[wave.along_axis];
  Simulation<2> sim(scene, make_particles<2>(scene));
  CapillaryWaveResult result;
  result.config = config;
  result.dx = scene.dx;
  result.sigma = scene.physics.surface_tension.sigma;
  result.nu = scene.phases[band_phase].mu / scene.phases[band_phase].rho0;
  result.a0 = wave.amplitude;
  result.k = 2 * std::numbers::pi / wave.wavelength;
  result.t_end = scene.t_end;
  result.particles = sim.particles().owned;
  result.initial_limits = sim.time_step_limits(sim.diagnostics().max_speed);
  check_fixed_time_step(scene, result.initial_limits);
  result.samples.reserve(static_cast<std::size_t>(scene.t_end / smallest_limit(result.initial_limits).dt / config.record_every) + 16);
  const auto sample = [&](Real t, const Diagnostics& d) {
    result.samples.push_back({t, wave_amplitude(sim.particles(), wave, along_length, band_phase), d.kinetic_energy, d.max_speed});
  };
  const auto start = std::chrono::steady_clock::now();
  sample(0, sim.diagnostics());
  const TimeLoop loop{.t_end = scene.t_end, .blowup_ke_factor = scene.time.blowup_ke_factor, .fixed_dt = scene.dt};
  const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
    if (s.step % config.record_every == 0 || s.last()) sample(s.t, s.diagnostics);
  });
  result.steps = end.step;
  result.blown_up = end.blow_up.has_value();
  result.blow_up_reason = end.blow_up ? end.blow_up->reason : "";
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::filesystem::path ProsperettiTable::default_file() {
  return std::filesystem::path(SPHST_SOURCE_DIR) / "reference/data/prosperetti_capillary_wave.csv";
}

ProsperettiTable::ProsperettiTable(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# parameters:", 0) == 0) {  // "# parameters: k=6.28 sigma=1.0 ... a0=0.01"
      std::istringstream words(line.substr(13));
      for (std::string word; words >> word;) {
        const auto eq = word.find('=');
        const std::string key = word.substr(0, eq);
        const double value = std::stod(word.substr(eq + 1));
        if (key == "k") k_ = value;
        if (key == "sigma") sigma_ = value;
        if (key == "nu") nu_ = value;
        if (key == "a0") a0_ = value;
      }
    }
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    double t, a, a2;
    char comma1, comma2;
    std::istringstream row(line);
    if (row >> t >> comma1 >> a >> comma2 >> a2) t_.push_back(t), a_.push_back(a), a2_.push_back(a2);
  }
  if (t_.size() < 2 || k_ == 0) throw std::runtime_error(file.string() + ": no parameters line or fewer than two rows");
}

void ProsperettiTable::check_parameters(double sigma, double nu, double k, double a0) const {
  const auto same = [](double x, double y) { return std::abs(x - y) <= 1e-12 * std::abs(y); };
  if (!(same(sigma, sigma_) && same(nu, nu_) && same(k, k_) && same(a0, a0_)))
    throw std::invalid_argument("the run's sigma, nu, k, a0 are not those of the Prosperetti table "
                                "(reference/capillary_wave_table.py writes it from the scene file)");
}

double ProsperettiTable::amplitude(double t, bool doubled_sigma) const {
  const double dt = t_[1] - t_[0];
  if (t < 0 || t > t_.back() * (1 + 1e-12)) throw std::out_of_range("t = " + std::to_string(t) + " beyond the Prosperetti table");
  const std::size_t i = std::min(static_cast<std::size_t>(t / dt), t_.size() - 2);
  const double w = (t - t_[i]) / dt;
  const std::vector<double>& a = doubled_sigma ? a2_ : a_;
  return (1 - w) * a[i] + w * a[i + 1];
}

double rms_amplitude_error(const CapillaryWaveResult& result, const ProsperettiTable& table) {
  table.check_parameters(result.sigma, result.nu, result.k, result.a0);
  double sum = 0;
  for (const WaveSample& s : result.samples) {
    const double e = s.amplitude / result.a0 - table.amplitude(s.t);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(result.samples.size()));
}

double rms_doubled_sigma_difference(const CapillaryWaveResult& result, const ProsperettiTable& table) {
  double sum = 0;
  for (const WaveSample& s : result.samples) {
    const double e = table.amplitude(s.t, true) - table.amplitude(s.t);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(result.samples.size()));
}

std::optional<Extremum> first_minimum(const std::vector<double>& t, const std::vector<double>& y) {
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (!(y[i] < 0 && y[i] <= y[i - 1] && y[i] <= y[i + 1])) continue;
    // The parabola through (t[i-1], y[i-1]), (t[i], y[i]), (t[i+1], y[i+1]) (any spacing).
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double d0 = (y[i] - y[i - 1]) / h0, d1 = (y[i + 1] - y[i]) / h1, curvature = (d1 - d0) / (0.5 * (h0 + h1));
    if (!(curvature > 0)) return Extremum{t[i], y[i]};
    const double slope_at_i = (d0 * h1 + d1 * h0) / (h0 + h1), shift = -slope_at_i / curvature;
    return Extremum{t[i] + shift, y[i] + 0.5 * slope_at_i * shift};
  }
  return std::nullopt;
}

}  // namespace sphst::capillary_wave
