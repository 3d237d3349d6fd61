#pragma once
// The physics fingerprint of a build (`sphst fingerprint`): a hash of the results of a fixed
// set of short runs that between them use every surface-tension model, kernel, density,
// volume, pressure and EOS form, integrator, normal and curvature form, 2D and 3D, walls,
// gravity and three phases. Every result bit of every run enters the hash (positions,
// velocities, masses, densities, pressures, colours, thermal energies and the diagnostics of the
// last step), so two builds with equal fingerprints compute the same numbers on these runs, and
// a stored study result whose recorded fingerprint differs from the current build's is stale.
// The runs are deterministic for any thread count. FNV-1a 64 (core/content_hash.hpp): it
// identifies, it does not authenticate.
#include <string>
#include <vector>

#include "core/types.hpp"
#include "scene/scene_document.hpp"

namespace sphst {

// One run of the set: a scene held in the program (it reads no file) and its number of steps.
struct FingerprintCase {
  std::string name;
  SceneDocument scene;
  Index steps;
};

struct FingerprintRun {
  std::string name;
  Index particles = 0;
  Index steps = 0;
  Real t = 0;         // time reached
  std::string hash;   // of this run's results
};

struct PhysicsFingerprint {
  std::vector<FingerprintRun> runs;
  std::string hash;  // of the runs' names and hashes, in order
};

// The fixed set (its scenes validate: read_scene_config accepts each).
std::vector<FingerprintCase> fingerprint_cases();

// Runs one case (with the current OpenMP thread count) and hashes its results.
FingerprintRun run_fingerprint_case(const FingerprintCase& c);

// Runs the whole set.
PhysicsFingerprint physics_fingerprint();

}  // namespace sphst
