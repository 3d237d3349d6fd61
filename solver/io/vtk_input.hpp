#pragma once
// Reading back a run's ParaView output (io/vtk_output.hpp): the particles.pvd collection and each
// particle file, by VTK's XML reader. Fields are read as written: positions wrapped into the
// periodic box, exact doubles.
#include <filesystem>
#include <vector>

#include "io/vtk_output.hpp"
#include "particles/particles.hpp"

namespace sphst {

// The entries of DIR/particles.pvd in order; std::runtime_error naming the file when it cannot be read.
std::vector<PvdSeries::Entry> read_pvd(const std::filesystem::path& pvd);

// The owned particles of one file (position, velocity, mass, density, pressure, colour, phase, id).
template <int Dim>
Particles<Dim> read_particles_vtp(const std::filesystem::path& file);

}  // namespace sphst
