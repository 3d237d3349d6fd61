// Checks DIR/geometry.csv written by `sphst geometry SCENE --out DIR`:
// - the header and one row per particle in id order (FORMAT: interface/geometry_csv.hpp);
// - every value is bitwise the library's: the checker builds the scene's particles and computes
//   the geometry with compute_interface_geometry itself (the program adds no physics of its own);
// - the file's own invariants: reliable is 0 or 1, n^ is a unit vector (to 8 u after the
//   round-trip print) where reliable and zero with kappa = 0 elsewhere;
// - for a scene whose only region is a disc or sphere of radius R: the delta-weighted mean
//   curvature sum kappa V |n| / sum V |n| over reliable particles is within --tolerance (relative)
//   of (d - 1)/R.
// Usage: check_geometry_output SCENE DIR --tolerance T. Exit code 0 when every check holds.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "interface/geometry_csv.hpp"
#include "interface/interface_geometry.hpp"
#include "run/simulation.hpp"  // make_domain
#include "scene/scene_config.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"

namespace {

int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok && ++failures <= 20) std::cerr << "FAILED: " << what << "\n";
}

template <int Dim>
void check_geometry(const sphst::SceneConfig& scene, const std::string& csv, double tolerance) {
  using namespace sphst;
  Particles<Dim> p = make_particles<Dim>(scene);
  const EvaluationContext context = make_evaluation_context(scene);
  CellGrid<Dim> grid(make_domain<Dim>(scene), context.interface_support);
  ParticleReorderer<Dim>().apply(p, grid.build(p.position));
  InterfaceFields<Dim> g;
  compute_interface_geometry(context, scene.interface, p, grid, g);
  std::vector<std::size_t> slot_of(static_cast<std::size_t>(p.owned));
  for (Index a = 0; a < p.owned; ++a) slot_of[static_cast<std::size_t>(p.id[static_cast<std::size_t>(a)])] = static_cast<std::size_t>(a);

  std::ifstream in(csv);
  std::string line;
  check(std::getline(in, line) && line == geometry_csv_header, csv + ": header is '" + geometry_csv_header + "'");
  const double u = std::numeric_limits<double>::epsilon() / 2;
  double weighted = 0, weight = 0;
  long long row = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() != 12 || row >= p.owned) {
      check(false, csv + ": row " + std::to_string(row) + " has 12 columns and belongs to a particle");
      break;
    }
    check(v[0] == static_cast<double>(row), csv + ": ids in order, row " + std::to_string(row));
    const std::size_t s = slot_of[static_cast<std::size_t>(row)];
    std::vector<double> expected{static_cast<double>(row), 0, 0, 0, static_cast<double>(p.phase[s]),
                                 g.color_smoothed[s], 0, 0, 0, g.normal_magnitude[s],
                                 static_cast<double>(g.reliable[s]), g.kappa[s]};
    for (int k = 0; k < Dim; ++k) {
      expected[static_cast<std::size_t>(1 + k)] = p.position[s][k];
      expected[static_cast<std::size_t>(6 + k)] = g.unit_normal[s][k];
    }
    check(v == expected, csv + ": row " + std::to_string(row) + " is bitwise the library's geometry");
    const double n2 = v[6] * v[6] + v[7] * v[7] + v[8] * v[8];
    if (v[10] == 1) {
      check(std::abs(n2 - 1) <= 8 * u, csv + ": unit normal where reliable, row " + std::to_string(row));
      weighted += v[11] * g.volume[s] * v[9];
      weight += g.volume[s] * v[9];
    } else {
      check(v[10] == 0 && n2 == 0 && v[11] == 0, csv + ": zero normal and kappa where not reliable, row " + std::to_string(row));
    }
    ++row;
  }
  check(row == p.owned, csv + ": one row per particle (" + std::to_string(p.owned) + ")");

  if (scene.regions.size() != 1 || scene.regions[0].shape != RegionConfig::Shape::ball) return;  // no exact curvature
  check(weight > 0, "the disc or sphere has reliable normals");
  if (weight == 0) return;
  const double exact = (Dim - 1) / scene.regions[0].radius, mean = weighted / weight;
  std::cout << "delta-weighted mean kappa " << mean << ", (d-1)/R = " << exact << ", relative error "
            << (mean - exact) / exact << " (tolerance " << tolerance << ")\n";
  check(std::abs(mean - exact) <= tolerance * exact, "mean curvature within the tolerance of (d-1)/R");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 || std::string(argv[3]) != "--tolerance") {
    std::cerr << "usage: check_geometry_output SCENE DIR --tolerance T\n";
    return 2;
  }
  try {
    sphst::SceneDocument document = sphst::SceneDocument::load(argv[1]);
    const sphst::SceneConfig scene = sphst::read_scene_config(document);
    const std::string csv = std::string(argv[2]) + "/geometry.csv";
    const double tolerance = std::atof(argv[4]);
    if (scene.dim == 2) check_geometry<2>(scene, csv, tolerance);
    else check_geometry<3>(scene, csv, tolerance);
  } catch (const std::exception& e) {
    std::cerr << "FAILED: " << e.what() << "\n";
    return 1;
  }
  if (failures > 0) std::cerr << failures << " checks failed\n";
  return failures == 0 ? 0 : 1;
}
