// Flow verification studies (ctest label "study", or run by hand):
//   flow_study taylor_green OUT_DIR   decay rate against resolution, kernels and hdx
//   flow_study acoustic OUT_DIR       sound speed against resolution
// Each prints its table and writes it as OUT_DIR/flow_STUDY.csv with the observed orders, beside
// OUT_DIR/provenance.json (reports/SCHEMA.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <initializer_list>
#include <sstream>
#include <string>

#include "acoustic_wave.hpp"
#include "study_command_line.hpp"
#include "study_record.hpp"
#include "taylor_green.hpp"

using namespace sphst;
using namespace sphst::flow_cases;

namespace {

// Runs case(n) for every kernel, hdx and resolution of the sweep, printing and writing one CSV
// row each, with the observed order of error() between successive resolutions.
template <class Run, class Row>
int sweep(const std::filesystem::path& out, const std::string& header, std::initializer_list<int> resolutions, Run run,
          Row row) {
  std::ofstream csv(out);
  csv << "kernel,hdx,n," << header << ",observed_order\n";
  for (KernelType kernel : {KernelType::quintic, KernelType::cubic, KernelType::wendland_c4})
    for (double hdx : {1.3, 1.5, 2.0}) {
      double previous = 0;
      for (int n : resolutions) {
        const auto r = run(n, kernel, hdx);
        const double order = previous > 0 ? std::log2(previous / r.error()) : NAN;
        previous = r.error();
        std::ostringstream fields;
        row(fields, r);
        std::printf("%-12s hdx %.1f n %4d  %s  order %.2f\n", std::string(kernel_name(kernel)).c_str(), hdx, n,
                    fields.str().c_str(), order);
        std::fflush(stdout);
        csv << kernel_name(kernel) << ',' << hdx << ',' << n << ',' << fields.str() << ',' << order << '\n';
      }
    }
  return 0;
}

int taylor_green_study(const std::filesystem::path& out) {
  return sweep(out, "dt,steps,measured_rate,analytic_rate,lattice_rate,error,error_vs_lattice,particle_steps_per_second",
               {16, 32, 64, 128}, run_taylor_green, [](std::ostream& o, const TaylorGreenResult& r) {
                 o << r.dt << ',' << r.steps << ',' << r.measured_rate << ',' << r.analytic_rate << ',' << r.lattice_rate
                   << ',' << r.error() << ',' << r.error_vs_lattice() << ',' << r.particle_steps_per_second;
               });
}

int acoustic_study(const std::filesystem::path& out) {
  return sweep(out, "measured_speed,lattice_speed,error,error_vs_lattice", {25, 50, 100, 200}, run_acoustic_wave,
               [](std::ostream& o, const AcousticResult& r) {
                 o << r.measured_speed_ratio << ',' << r.lattice_speed_ratio << ',' << r.error() << ','
                   << r.error_vs_lattice();
               });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The flow studies: Taylor-Green vortex decay and the acoustic wave's speed of sound"};
  std::string which;
  std::filesystem::path out;
  app.add_option("study", which, "which study")->required()->check(CLI::IsMember({"taylor_green", "acoustic"}));
  app.add_option("out_dir", out, "output folder")->required();
  if (const int code = sphst::cli::parse(app, argc, argv); code >= 0) return code;
  const std::string table = "flow_" + which + ".csv";
  sphst::cases::StudyRecord record(out, "flow_" + which, argc, argv,
                                   {{table, {"kernel", "hdx", "n"}, "one run: kernel, hdx and particles per wavelength"}});
  const int status = (which == "taylor_green" ? taylor_green_study : acoustic_study)(out / table);
  if (status == 0) record.complete();
  return status;
}
