// CI gate of the static-interface KE study (docs/formulation.md §6.1; issue: surface tension): every
// configuration of the gate set runs to t_gate = 0.05 without blowing up and with its KE growth
// log10 KE(t_gate) - log10 KE(0) at or below the bound stored in
// verification/cases/static_interface/static_interface_ke_gate.csv. That file is a regression baseline made
// by verification/cases/static_interface/make_static_interface_gate.py from the full study: its header states the commit,
// the study command and how each bound was derived (with its margin). The gate run is the
// study's run cut at t_gate (the study's step lands on t_gate), so an unchanged code reproduces
// the study's number.
//
// The gate must catch a broken force: the CSF force with its sign flipped or doubled, built
// through the library API (a scene refuses a negative sigma), fails it; half the force does
// not (a weaker surface tension is more static: the half-circle 2 sigma test catches that one).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "static_interface.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst {
namespace {

using surface_tension_cases::StaticInterfaceConfig;
using surface_tension_cases::StaticInterfaceResult;

struct GateRow {
  StaticInterfaceConfig config;
  double bound = 0;
};

std::vector<GateRow> read_gate_rows() {
  const std::filesystem::path file =
      std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/static_interface/static_interface_ke_gate.csv";
  std::ifstream in(file);
  EXPECT_TRUE(in) << "cannot read " << file;
  std::vector<GateRow> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // kernel,hdx,hdx_normal,hdx_curvature,model,mu,shifting,seed,t_gate,bound
      header = false;
      continue;
    }
    std::stringstream fields(line);
    std::vector<std::string> f;
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    EXPECT_EQ(f.size(), 10u) << file << ": " << line;
    if (f.size() != 10) continue;
    GateRow row;
    StaticInterfaceConfig& c = row.config;
    c.kernel = parse_kernel_type(f[0]);
    c.hdx = std::stod(f[1]);
    c.hdx_normal = std::stod(f[2]);
    c.hdx_curvature = std::stod(f[3]);
    c.model = surface_tension_model_named(f[4]);
    c.mu = std::stod(f[5]);
    c.shifting = std::stod(f[6]);
    c.seed = static_cast<unsigned>(std::stoul(f[7]));
    c.t_gate = c.t_end = std::stod(f[8]);
    row.bound = std::stod(f[9]);
    rows.push_back(row);
  }
  return rows;
}

StaticInterfaceResult run(StaticInterfaceConfig c, const SurfaceTensionModelEntry<2>* force = nullptr) {
  c.force = force;
  return surface_tension_cases::run_static_interface(c);
}

TEST(StaticInterfaceGate, NoGateConfigurationBlowsUpOrGainsEnergyBeyondItsBound) {
  const std::vector<GateRow> rows = read_gate_rows();
  ASSERT_FALSE(rows.empty());
  for (const GateRow& row : rows) {
    const StaticInterfaceResult r = run(row.config);
    std::printf("%-52s growth %+.3f (bound %+.3f)%s\n", row.config.label().c_str(), r.log10_ke_growth(), row.bound,
                r.blown_up ? " BLOWN UP" : "");
    EXPECT_FALSE(r.blown_up) << row.config.label() << ": " << r.blow_up_reason;
    EXPECT_LE(r.log10_ke_growth(), row.bound) << row.config.label();
  }
}

// The CSF force of the registry with sigma scaled: a broken force built through the library API.
template <int Numerator, int Denominator>
void scaled_csf(const SurfaceTensionInputs<2>& in, std::span<Vec<2>> acceleration) {
  const SurfaceTensionInputs<2> scaled{in.particles, in.neighbours, in.geometry, in.scene, in.context,
                                       in.sigma * Numerator / Denominator};
  surface_tension_model<2>(SurfaceTensionModel::csf).add_acceleration(scaled, acceleration);
}

TEST(StaticInterfaceGate, CatchesAFlippedOrDoubledForce) {
  const std::vector<GateRow> rows = read_gate_rows();
  const GateRow* csf = nullptr;
  for (const GateRow& row : rows)
    if (row.config.model == SurfaceTensionModel::csf && row.config.kernel == KernelType::quintic && !csf) csf = &row;
  ASSERT_NE(csf, nullptr) << "the gate set has no quintic CSF configuration";
  static const SurfaceTensionModelEntry<2> flipped{"csf_flipped", scaled_csf<-1, 1>, nullptr},
      doubled{"csf_doubled", scaled_csf<2, 1>, nullptr}, halved{"csf_halved", scaled_csf<1, 2>, nullptr};
  for (const auto* force : {&flipped, &doubled, &halved}) {
    const StaticInterfaceResult r = run(csf->config, force);
    std::printf("%s on %s: growth %+.3f (bound %+.3f)%s\n", force->name, csf->config.label().c_str(),
                r.log10_ke_growth(), csf->bound, r.blown_up ? " BLOWN UP" : "");
    const bool caught = r.blown_up || r.log10_ke_growth() > csf->bound;
    if (force == &halved) EXPECT_FALSE(caught) << "half the force is more static, not less";
    else EXPECT_TRUE(caught) << force->name;
  }
}

}  // namespace
}  // namespace sphst
