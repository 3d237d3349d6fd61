#pragma once
// Particle arrangements for the geometry studies, each filling an ExactInterface's periodic box
// with particles of density 1 and mass = volume (so V = m / rho is the volume given here):
// - lattice: cell-centred square (cubic) lattice, x = (i + 1/2) dx, V = dx^d;
// - jittered: the lattice with every coordinate moved by dx U(-jitter, jitter) (a fixed-seed
//   generator with its own uniform mapping, so the particles are the same on every platform),
//   wrapped into the box, V = dx^d;
// - rings (discs only, interface-fitted): concentric rings about the disc's centre at radii
//   r_k = (k + 1/2) dx, k = 0, 1, ..., with round(2 pi r_k / dx) equally spaced particles each
//   (odd rings turned by half a spacing), each with the area of its ring segment, out to the
//   largest ring inside the box (outer edge 0.5); the box corners beyond are filled with the
//   cell-centred lattice points at r >= 0.5. With R = 0.25 the interface falls exactly between
//   two rings when R/dx is a whole number, and the seam at r = 0.5 is 0.25 from it: it affects
//   the geometry of reliable particles only if twice the support exceeds 0.25 (see the study).
// Colour 1 (phase 1) where shape.inside(x); the particles come in generation order (ids 0..n-1),
// not yet sorted by cell.
#include <cstdint>
#include <string>

#include "particles/particles.hpp"
#include "exact_interfaces.hpp"

namespace sphst::study {

enum class Arrangement { lattice, jittered, rings };

struct ArrangementSpec {
  Arrangement kind = Arrangement::lattice;
  Real jitter = 0;         // jittered: amplitude in units of dx
  std::uint64_t seed = 1;  // jittered: generator seed
};

// "lattice", "jitter0.1", "rings", ...
std::string arrangement_name(const ArrangementSpec& spec);

// Throws std::invalid_argument for rings on a shape without a centre, or a box length that is
// not a whole number of dx.
template <int Dim>
Particles<Dim> arrange_particles(const ExactInterface<Dim>& shape, Real dx, const ArrangementSpec& spec);

}  // namespace sphst::study
