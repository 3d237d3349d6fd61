// Flow verification studies (ctest label "study", or run by hand):
//   flow_study taylor_green OUT.csv   decay rate against resolution, kernels and hdx
//   flow_study acoustic OUT.csv       sound speed against resolution
// Each prints its table and writes it as CSV with the observed orders.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "acoustic_wave.hpp"
#include "taylor_green.hpp"

using namespace sphst;
using namespace sphst::flow_cases;

namespace {

int taylor_green_study(const std::string& out) {
  std::ofstream csv(out);
  csv << "kernel,hdx,n,dt,steps,measured_rate,analytic_rate,lattice_rate,error,error_vs_lattice,observed_order,"
         "particle_steps_per_second\n";
  for (KernelType kernel : {KernelType::quintic, KernelType::cubic, KernelType::wendland_c4})
    for (double hdx : {1.3, 1.5, 2.0}) {
      double previous = 0;
      for (int n : {16, 32, 64, 128}) {
        const TaylorGreenResult r = run_taylor_green(n, kernel, hdx);
        const double order = previous > 0 ? std::log2(previous / r.error()) : NAN;
        previous = r.error();
        std::printf("%-12s hdx %.1f n %4d  rate %.5f analytic %.5f lattice %.5f  error %.3e  vs lattice %.3e  order %.2f\n",
                    std::string(kernel_name(kernel)).c_str(), hdx, n, r.measured_rate, r.analytic_rate, r.lattice_rate,
                    r.error(), r.error_vs_lattice(), order);
        csv << kernel_name(kernel) << ',' << hdx << ',' << n << ',' << r.dt << ',' << r.steps << ',' << r.measured_rate
            << ',' << r.analytic_rate << ',' << r.lattice_rate << ',' << r.error() << ',' << r.error_vs_lattice() << ','
            << order << ',' << r.particle_steps_per_second << '\n';
      }
    }
  return 0;
}

int acoustic_study(const std::string& out) {
  std::ofstream csv(out);
  csv << "kernel,hdx,n,measured_speed,lattice_speed,error,error_vs_lattice,observed_order\n";
  for (KernelType kernel : {KernelType::quintic, KernelType::cubic, KernelType::wendland_c4})
    for (double hdx : {1.3, 1.5, 2.0}) {
      double previous = 0;
      for (int n : {25, 50, 100, 200}) {
        const AcousticResult r = run_acoustic_wave(n, kernel, hdx);
        const double order = previous > 0 ? std::log2(previous / r.error()) : NAN;
        previous = r.error();
        std::printf("%-12s hdx %.1f n %4d  c_measured/c %.6f  lattice %.6f  error %.3e  vs lattice %.3e  order %.2f\n",
                    std::string(kernel_name(kernel)).c_str(), hdx, n, r.measured_speed_ratio, r.lattice_speed_ratio,
                    r.error(), r.error_vs_lattice(), order);
        csv << kernel_name(kernel) << ',' << hdx << ',' << n << ',' << r.measured_speed_ratio << ','
            << r.lattice_speed_ratio << ',' << r.error() << ',' << r.error_vs_lattice() << ',' << order << '\n';
      }
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: flow_study taylor_green|acoustic OUT.csv\n";
    return 2;
  }
  const std::string which = argv[1];
  if (which == "taylor_green") return taylor_green_study(argv[2]);
  if (which == "acoustic") return acoustic_study(argv[2]);
  std::cerr << "flow_study: unknown study '" << which << "'\n";
  return 2;
}
