#include "io/vtk_input.hpp"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace sphst {

std::vector<PvdSeries::Entry> read_pvd(const std::filesystem::path& pvd) {
  std::ifstream in(pvd);
  if (!in) throw std::runtime_error("cannot read " + pvd.string());
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  static const std::regex dataset(R"re(<DataSet timestep="([^"]*)"[^>]*file="([^"]*)")re");
  std::vector<PvdSeries::Entry> entries;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), dataset); it != std::sregex_iterator(); ++it)
    entries.push_back({static_cast<Real>(std::stod((*it)[1].str())), (*it)[2].str()});
  if (entries.empty()) throw std::runtime_error(pvd.string() + ": no datasets listed");
  return entries;
}

namespace {

vtkDataArray* point_array(vtkPolyData* poly, const char* name, int components, const std::filesystem::path& file) {
  vtkDataArray* array = poly->GetPointData()->GetArray(name);
  if (!array || array->GetNumberOfComponents() != components)
    throw std::runtime_error(file.string() + ": no point array '" + name + "' with " + std::to_string(components) +
                             " components");
  return array;
}

}  // namespace

template <int Dim>
Particles<Dim> read_particles_vtp(const std::filesystem::path& file) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !poly || !poly->GetPoints()) throw std::runtime_error("VTK could not read " + file.string());
  const Index n = poly->GetNumberOfPoints();
  Particles<Dim> p;
  p.resize(n);
  p.owned = n;
  vtkDataArray *id = point_array(poly, "id", 1, file), *phase = point_array(poly, "phase", 1, file),
               *mass = point_array(poly, "mass", 1, file), *density = point_array(poly, "density", 1, file),
               *pressure = point_array(poly, "pressure", 1, file), *color = point_array(poly, "color", 1, file),
               *velocity = point_array(poly, "velocity", 3, file);
  for (Index i = 0; i < n; ++i) {
    const auto a = static_cast<std::size_t>(i);
    double x[3], v[3];
    poly->GetPoint(i, x);
    velocity->GetTuple(i, v);
    for (int k = 0; k < Dim; ++k) p.position[a][k] = static_cast<Real>(x[k]), p.velocity[a][k] = static_cast<Real>(v[k]);
    p.id[a] = static_cast<Index>(id->GetTuple1(i));
    p.phase[a] = static_cast<std::int32_t>(phase->GetTuple1(i));
    p.mass[a] = static_cast<Real>(mass->GetTuple1(i));
    p.density[a] = static_cast<Real>(density->GetTuple1(i));
    p.pressure[a] = static_cast<Real>(pressure->GetTuple1(i));
    p.color[a] = static_cast<Real>(color->GetTuple1(i));
  }
  return p;
}

template Particles<2> read_particles_vtp<2>(const std::filesystem::path&);
template Particles<3> read_particles_vtp<3>(const std::filesystem::path&);

}  // namespace sphst
