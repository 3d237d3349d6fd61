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

template <class Array, class T>
void add_scalar(vtkPolyData* poly, const char* name, const std::vector<T>& values) {
  vtkNew<Array> array;
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
  poly->GetPointData()->AddArray(array);
}

template <int Dim>
void add_vector(vtkPolyData* poly, const char* name, const std::vector<Vec<Dim>>& values) {
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    for (int k = 0; k < 3; ++k) array->SetComponent(static_cast<vtkIdType>(i), k, k < Dim ? values[i][k] : 0.0);
  poly->GetPointData()->AddArray(array);
}

}  // namespace

template <int Dim>
std::filesystem::path write_particles_vtp(const std::filesystem::path& dir, Index step, Real time,
                                          const Particles<Dim>& p, const Domain<Dim>& domain) {
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06lld.vtp", static_cast<long long>(step));
  const std::filesystem::path path = dir / name;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(p.owned);
  vtkNew<vtkCellArray> vertices;
  for (Index i = 0; i < p.owned; ++i) {
    const Vec<Dim> x = domain.wrap(p.position[static_cast<std::size_t>(i)]);
    Eigen::Vector3d x3 = Eigen::Vector3d::Zero();
    x3.head<Dim>() = x.template cast<double>();
    points->SetPoint(i, x3.data());
    vertices->InsertNextCell(1);
    vertices->InsertCellPoint(i);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  add_scalar<vtkTypeInt64Array>(poly, "id", p.id);
  add_scalar<vtkIntArray>(poly, "phase", p.phase);
  add_scalar<vtkDoubleArray>(poly, "mass", p.mass);
  add_scalar<vtkDoubleArray>(poly, "density", p.density);
  add_scalar<vtkDoubleArray>(poly, "pressure", p.pressure);
  add_scalar<vtkDoubleArray>(poly, "color", p.color);
  add_vector<Dim>(poly, "velocity", p.velocity);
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
  return name;
}

PvdSeries::PvdSeries(std::filesystem::path dir, std::vector<Entry> entries)
    : dir_(std::move(dir)), entries_(std::move(entries)) {
  write();
}

void PvdSeries::add(Real time, const std::filesystem::path& file_name) {
  entries_.push_back({time, file_name});
  write();
}

void PvdSeries::write() const {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const Entry& e : entries_)
    xml << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file.string() << "\"/>\n";
  xml << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(dir_ / "particles.pvd", xml.str());
}

template std::filesystem::path write_particles_vtp<2>(const std::filesystem::path&, Index, Real, const Particles<2>&,
                                                     const Domain<2>&);
template std::filesystem::path write_particles_vtp<3>(const std::filesystem::path&, Index, Real, const Particles<3>&,
                                                     const Domain<3>&);

}  // namespace sphst
