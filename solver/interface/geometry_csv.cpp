#include "interface/geometry_csv.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"

namespace sphst {

template <int Dim>
void write_geometry_csv(const std::filesystem::path& path, const Particles<Dim>& p, const InterfaceFields<Dim>& g) {
  std::vector<std::size_t> by_id(static_cast<std::size_t>(p.owned));
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t i, std::size_t j) { return p.id[i] < p.id[j]; });

  std::string text = std::string(geometry_csv_header) + "\n";
  char row[512];
  for (std::size_t s : by_id) {
    Real x[3] = {0, 0, 0}, n[3] = {0, 0, 0};
    for (int k = 0; k < Dim; ++k) {
      x[k] = p.position[s][k];
      n[k] = g.unit_normal[s][k];
    }
    const int length = std::snprintf(row, sizeof row, "%lld,%.17g,%.17g,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%.17g\n",
                                     static_cast<long long>(p.id[s]), x[0], x[1], x[2], static_cast<int>(p.phase[s]),
                                     g.color_smoothed[s], n[0], n[1], n[2], g.normal_magnitude[s],
                                     static_cast<int>(g.reliable[s]), g.kappa[s]);
    text.append(row, static_cast<std::size_t>(length));
  }
  write_file_atomically(path, text);
}

template void write_geometry_csv<2>(const std::filesystem::path&, const Particles<2>&, const InterfaceFields<2>&);
template void write_geometry_csv<3>(const std::filesystem::path&, const Particles<3>&, const InterfaceFields<3>&);

}  // namespace sphst
