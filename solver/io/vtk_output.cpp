#include "io/vtk_output.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace sphst {
namespace {

// The values [begin, end) of a per-particle array (the owned particles come first, the walls after them).
template <class T>
std::span<const T> slice(const std::vector<T>& values, Index begin, Index end) {
  return {values.data() + begin, static_cast<std::size_t>(end - begin)};
}

template <class Array, class T>
void add_scalar(vtkPolyData* poly, const char* name, std::span<const T> values) {
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
  poly->GetPointData()->AddArray(array);
}

template <int Dim>
void add_vector(vtkPolyData* poly, const char* name, std::span<const Vec<Dim>> values) {
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    for (int k = 0; k < 3; ++k) array->SetComponent(static_cast<vtkIdType>(i), k, k < Dim ? values[i][k] : 0.0);
  poly->GetPointData()->AddArray(array);
}


// Writes the particles [begin, end) of p with their fields (and the extra arrays, over the same
// range) to path, through a temporary sibling.
template <int Dim>
void write_points_vtp(const std::filesystem::path& path, Real time, const Particles<Dim>& p, const Domain<Dim>& domain,
                      Index begin, Index end, const ExtraPointArrays<Dim>& extra) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(end - begin);
  vtkNew<vtkCellArray> vertices;
  for (Index i = begin; i < end; ++i) {
    const Vec<Dim> x = domain.wrap(p.position[static_cast<std::size_t>(i)]);
    Eigen::Vector3d x3 = Eigen::Vector3d::Zero();
    x3.head<Dim>() = x.template cast<double>();
    points->SetPoint(i - begin, x3.data());
    vertices->InsertNextCell(1);
    vertices->InsertCellPoint(i - begin);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  add_scalar<vtkTypeInt64Array>(poly, "id", slice(p.id, begin, end));
  add_scalar<vtkIntArray>(poly, "phase", slice(p.phase, begin, end));
  add_scalar<vtkDoubleArray>(poly, "mass", slice(p.mass, begin, end));
  add_scalar<vtkDoubleArray>(poly, "density", slice(p.density, begin, end));
  add_scalar<vtkDoubleArray>(poly, "pressure", slice(p.pressure, begin, end));
  add_scalar<vtkDoubleArray>(poly, "color", slice(p.color, begin, end));
  add_vector<Dim>(poly, "velocity", slice(p.velocity, begin, end));
  for (const auto& [name, values] : extra.scalars) add_scalar<vtkDoubleArray>(poly, name.c_str(), values);
  for (const auto& [name, values] : extra.vectors) add_vector<Dim>(poly, name.c_str(), values);
  vtkNew<vtkDoubleArray> time_value;  // ParaView shows it as the dataset's time
  time_value->SetName("TimeValue");
  time_value->InsertNextValue(time);
  poly->GetFieldData()->AddArray(time_value);

  const std::filesystem::path temporary = temporary_sibling(path);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(poly);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary: exact doubles, compact
  if (writer->Write() != 1) throw std::runtime_error("VTK could not write " + path.string());
  commit_temporary(temporary, path);
}

std::string step_file_name(const char* prefix, Index step) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%06lld.vtp", prefix, static_cast<long long>(step));
  return name;
}

}  // namespace

template <int Dim>
std::filesystem::path write_particles_vtp(const std::filesystem::path& dir, Index step, Real time,
                                          const Particles<Dim>& p, const Domain<Dim>& domain,
                                          const ExtraPointArrays<Dim>& extra) {
  const std::string name = step_file_name("particles", step);
  write_points_vtp(dir / name, time, p, domain, 0, p.owned, extra);
  if (p.walls > 0) write_points_vtp(dir / wall_file_name(name), time, p, domain, p.owned, p.owned + p.walls, {});
  return name;
}

std::filesystem::path wall_file_name(const std::filesystem::path& particle_file) {
  std::string name = particle_file.filename().string();
  return name.replace(0, std::string("particles").size(), "walls");
}

PvdSeries::PvdSeries(std::filesystem::path dir, bool walls, std::vector<Entry> entries)
    : dir_(std::move(dir)), walls_(walls), entries_(std::move(entries)) {
  write();
}

void PvdSeries::add(Real time, const std::filesystem::path& file_name) {
  entries_.push_back({time, file_name});
  write();
}

void PvdSeries::write() const {
  for (const bool walls : {false, true}) {
    if (walls && !walls_) break;
    std::ostringstream xml;
    xml.precision(17);
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
    for (const Entry& e : entries_)
      xml << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\""
          << (walls ? wall_file_name(e.file) : e.file).string() << "\"/>\n";
    xml << "  </Collection>\n</VTKFile>\n";
    write_file_atomically(dir_ / (walls ? "walls.pvd" : "particles.pvd"), xml.str());
  }
}

template std::filesystem::path write_particles_vtp<2>(const std::filesystem::path&, Index, Real, const Particles<2>&,
                                                     const Domain<2>&, const ExtraPointArrays<2>&);
template std::filesystem::path write_particles_vtp<3>(const std::filesystem::path&, Index, Real, const Particles<3>&,
                                                     const Domain<3>&, const ExtraPointArrays<3>&);

}  // namespace sphst
