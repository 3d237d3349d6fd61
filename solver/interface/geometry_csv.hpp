#pragma once
// geometry.csv, written by `sphst geometry`: one row per particle in original-id order, columns
// id,x,y,z,phase,color_smoothed,nx,ny,nz,normal_magnitude,reliable,kappa
// (z, nz = 0 in 2D; nx, ny, nz the unit normal n^, zero where not reliable; reliable 0 or 1),
// every number at round-trip precision. Written atomically (io/atomic_file.hpp).
#include <filesystem>

#include "interface/interface_fields.hpp"
#include "particles/particles.hpp"

namespace sphst {

inline constexpr const char* geometry_csv_header =
    "id,x,y,z,phase,color_smoothed,nx,ny,nz,normal_magnitude,reliable,kappa";

template <int Dim>
void write_geometry_csv(const std::filesystem::path& path, const Particles<Dim>& particles,
                        const InterfaceFields<Dim>& fields);

}  // namespace sphst
