#include "app/analyse_command.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "analysis/run_analysis.hpp"
#include "app/cli.hpp"
#include "scene/scene_document.hpp"

namespace sphst {
namespace {

void print(const std::string& dir, const analysis::RunAnalysis& a) {
  std::printf("sphst analyse: %s: %dD, %zu particle files, t %.4g to %.4g; estimates over t >= %.4g\n", dir.c_str(), a.dim,
              a.files, a.t_first, a.t_last, a.t_from);
  if (a.has_drop) {
    const auto& p = a.pressure_jump;
    std::printf("  pressure jump (mean p inside r < R - %.4g minus outside r > R + %.4g, R = %.4g): %.5g", a.support,
                a.support, a.radius, p.mean);
    if (p.standard_error) std::printf(" +- %.2g (standard error, %d batch means)", *p.standard_error, p.batches);
    else std::printf(" (too few samples for a standard error)");
    std::printf("\n  Laplace %s = %.5g: relative error %+.3f %%", a.dim == 2 ? "sigma/R" : "2 sigma/R", a.laplace,
                100 * (p.mean / a.laplace - 1));
    if (p.standard_error) std::printf(" +- %.2f %%", 100 * *p.standard_error / a.laplace);
    std::printf("\n  deformation D = %s: half-range %.3g R^2, period (crossings of its mean) %s\n",
                a.dim == 3 ? "<x^2> - (<y^2> + <z^2>)/2" : "<x^2> - <y^2>", a.deformation_half_range / (a.radius * a.radius),
                a.deformation_period ? std::to_string(*a.deformation_period).c_str()
                                     : "none (fewer than two crossings, or D at round-off: below 1e-9 R^2)");
  } else {
    std::printf("  no drop to measure (no disc, sphere or box region of phase 1 in a two-phase scene)\n");
  }
  std::printf("  largest speed over t >= %.4g: %.4g; capillary number mu |v|max / sigma: %.3g\n", a.t_from,
              a.max_speed_late, a.capillary_number);
  if (a.energy) {
    const analysis::EnergyBudget& e = *a.energy;
    std::printf("  energy (kinetic + compressional + surface + potential): %.6g -> %.6g (%+.3g %%); final kinetic %.3g\n",
                e.initial_total, e.final_total, 100 * (e.final_total / e.initial_total - 1), e.final_kinetic);
    if (e.final_dissipation != 0)
      std::printf("  viscous dissipation D: %.6g; budget energy + D: %+.3g %% (the energy the discretisation created or "
                  "destroyed: docs/formulation.md §2)\n",
                  e.final_dissipation, 100 * ((e.final_total + e.final_dissipation) / e.initial_total - 1));
  }
}

}  // namespace

void add_analyse_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "analyse", "analyse a finished run folder: the drop's pressure jump with its standard error against Laplace, its "
                 "deformation period, the parasitic capillary number and the energy budget (writes DIR/analysis.json "
                 "and DIR/analysis_series.csv)");
  auto dir = std::make_shared<std::string>();
  command->add_option("dir", *dir, "the run's output folder (sphst run --out DIR)")->required()->check(CLI::ExistingDirectory);
  command->callback([dir] {
    try {
      const analysis::RunAnalysis a = analysis::analyse_run(*dir);
      analysis::write_run_analysis(*dir, a);
      print(*dir, a);
    } catch (const std::exception& error) {
      std::cerr << "sphst analyse: " << error.what() << "\n";
      throw CLI::RuntimeError(cli::exit_error);
    }
    throw CLI::RuntimeError(cli::exit_ok);
  });
}

}  // namespace sphst
