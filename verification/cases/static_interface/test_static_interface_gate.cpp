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
#include <string>
#include <vector>

#include "gate_bounds.hpp"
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

// The gate file's rows (columns kernel,hdx,hdx_normal,hdx_curvature,model,mu,shifting,seed,t_gate,bound).
std::vector<GateRow> read_gate_rows() {
  std::vector<GateRow> rows;
  for (const auto& f : cases::read_gate_file(std::filesystem::path(SPHST_SOURCE_DIR) /
                                             "verification/cases/static_interface/static_interface_ke_gate.csv")) {
    GateRow row;
    StaticInterfaceConfig& c = row.config;
    c.kernel = parse_kernel_type(f.at("kernel"));
    c.hdx = std::stod(f.at("hdx"));
    c.hdx_normal = std::stod(f.at("hdx_normal"));
    c.hdx_curvature = std::stod(f.at("hdx_curvature"));
    c.model = surface_tension_model_named(f.at("model"));
    c.mu = std::stod(f.at("mu"));
    c.shifting = std::stod(f.at("shifting"));
    c.seed = static_cast<unsigned>(std::stoul(f.at("seed")));
    c.t_gate = c.t_end = std::stod(f.at("t_gate"));
    row.bound = std::stod(f.at("bound"));
    rows.push_back(row);
  }
  EXPECT_FALSE(rows.empty()) << "the gate file has no rows";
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
