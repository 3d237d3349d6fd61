#pragma once
// Particle CSV files: a header line naming the columns x,y[,z],phase[,u,v[,w]][,volume]
// (any order), then one particle per line. Blank lines and lines starting with '#' are skipped.
#include <filesystem>
#include <istream>

#include "setup/particle_seed.hpp"

namespace sphst {

// Reads the file for a scene of dimension dim with num_phases phases. Any problem (missing
// column, unknown column, a column that does not belong to this dimension, a malformed or
// non-finite number, a phase index out of range, a volume <= 0) throws SceneError naming
// the CSV file, the line and the column.
ParticleSeed read_particle_csv(const std::filesystem::path& file, int dim, int num_phases);
// The same for CSV text from a stream; errors name `name` as the file.
ParticleSeed read_particle_csv(std::istream& in, const std::filesystem::path& name, int dim, int num_phases);

}  // namespace sphst
