// Particle generation: the cell-centred lattice fill, regions, masses, random initial
// velocities, and the particle CSV reader with each of its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <unistd.h>

#include "flow_test_support.hpp"
#include "setup/initial_velocity.hpp"
#include "setup/lattice_fill.hpp"
#include "setup/make_particles.hpp"
#include "setup/particle_csv.hpp"

namespace sphst {
namespace {

SceneConfig flat_interface_scene() {  // docs/formulation.md §6.1, built directly
  SceneConfig s;
  s.file = "flat.toml";
  s.dim = 2;
  s.domain_max = {0.5, 1.0, 0};
  s.periodic = {true, true, false};
  s.dx = 0.01;
  s.hdx = 1.5;
  s.phases = {{"outer", 1.0, 20.0, 0.0}, {"band", 1.0, 20.0, 0.0}};
  s.regions = {test::band_region(0.25, 0.75)};
  s.t_end = 0.5;
  s.output_every = 1;
  return s;
}

SceneConfig ball_scene(int dim, Real dx, Real radius) {
  SceneConfig s;
  s.file = "ball.toml";
  s.dim = dim;
  s.domain_max = {1, 1, dim == 3 ? 1.0 : 0.0};
  s.dx = dx;
  s.hdx = 1.5;
  s.phases = {{"outer", 1.0, 10.0, 0.0}, {"drop", 2.5, 10.0, 0.0}};
  RegionConfig ball;
  ball.shape = RegionConfig::Shape::ball;
  ball.center = {0.5, 0.5, dim == 3 ? 0.5 : 0.0};
  ball.radius = radius;
  ball.phase = 1;
  s.regions = {ball};
  return s;
}

TEST(LatticeFill, CellCentredFlatInterface) {
  const ParticleSeed seed = fill_lattice(flat_interface_scene());
  ASSERT_EQ(seed.size(), 5000u);  // 50 x 100
  int band = 0;
  for (std::size_t i = 0; i < seed.size(); ++i) {
    const std::size_t ix = i % 50, iy = i / 50;
    EXPECT_EQ(seed.position[i][0], (static_cast<Real>(ix) + 0.5) * 0.01);  // x = (i + 1/2) dx
    EXPECT_EQ(seed.position[i][1], (static_cast<Real>(iy) + 0.5) * 0.01);
    EXPECT_EQ(seed.position[i][2], 0.0);
    const bool inside = iy >= 25 && iy < 75;  // rows at y = 0.255 ... 0.745: none on y = 0.25
    EXPECT_EQ(seed.phase[i], inside ? 1 : 0);
    band += inside;
  }
  EXPECT_EQ(band, 2500);
}

// Lattice points inside a disc or sphere: N dx^d differs from the exact area (volume) by at
// most the area of the boundary layer one cell-diagonal thick (each cell straddling the
// boundary lies within half a diagonal of it): |N dx^d - |B|| <= |dB| sqrt(d) dx.
TEST(LatticeFill, BallRegionsHoldTheirAreaAndVolume) {
  for (int dim : {2, 3}) {
    for (Real dx : {0.04, 0.02, 0.01}) {
      if (dim == 3 && dx < 0.02) continue;
      const Real R = 0.3;
      const ParticleSeed seed = fill_lattice(ball_scene(dim, dx, R));
      Real inside = 0;
      for (auto phase : seed.phase) inside += phase;
      const Real measure = dim == 2 ? std::numbers::pi * R * R : 4.0 / 3.0 * std::numbers::pi * R * R * R;
      const Real boundary = dim == 2 ? 2 * std::numbers::pi * R : 4 * std::numbers::pi * R * R;
      EXPECT_LE(std::abs(inside * std::pow(dx, dim) - measure), boundary * std::sqrt(dim) * dx)
          << "dim " << dim << " dx " << dx;
    }
  }
}

TEST(LatticeFill, LaterRegionsWin) {
  SceneConfig s = ball_scene(2, 0.1, 0.25);  // disc of phase 1 ...
  s.phases.push_back({"third", 1.0, 10.0, 0.0});
  RegionConfig box;  // ... then a box of phase 2 over its right half
  box.shape = RegionConfig::Shape::box;
  box.min = {0.5, 0.0, 0};
  box.max = {1.0, 1.0, 0};
  box.phase = 2;
  s.regions.push_back(box);
  const ParticleSeed seed = fill_lattice(s);
  for (std::size_t i = 0; i < seed.size(); ++i) {
    const auto& x = seed.position[i];
    const bool in_box = x[0] > 0.5;
    const bool in_disc = std::hypot(x[0] - 0.5, x[1] - 0.5) < 0.25;
    EXPECT_EQ(seed.phase[i], in_box ? 2 : (in_disc ? 1 : 0));
  }
}

TEST(LatticeFill, RejectsSpacingThatDoesNotTileTheDomain) {
  SceneConfig s = flat_interface_scene();
  s.dx = 0.03;
  try {
    fill_lattice(s);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "discretization.dx");
    EXPECT_EQ(e.file(), "flat.toml");
    EXPECT_NE(e.reason().find("not a whole number of dx"), std::string::npos);
  }
}

TEST(MakeParticles, MassDensityColourAndIds) {
  const Particles<2> p = make_particles<2>(ball_scene(2, 0.05, 0.3));
  ASSERT_EQ(p.size(), 400);
  EXPECT_EQ(p.owned, 400);
  for (std::size_t i = 0; i < 400; ++i) {
    const Real rho0 = p.phase[i] == 0 ? 1.0 : 2.5;
    EXPECT_EQ(p.mass[i], rho0 * std::pow(0.05, 2));  // m = rho0 dx^d
    EXPECT_EQ(p.density[i], rho0);
    EXPECT_EQ(p.pressure[i], 0.0);
    EXPECT_EQ(p.color[i], p.phase[i] == 0 ? 0.0 : 1.0);
    EXPECT_EQ(p.id[i], static_cast<Index>(i));
    EXPECT_EQ(p.velocity[i], Vec<2>::Zero());
  }
}

// Random directions at a fixed speed, then the mass-weighted mean is subtracted: total
// momentum vanishes to round-off (N eps of the momentum scale), and by the triangle
// inequality every speed lies within |mean| of the requested speed.
template <int Dim>
void check_random_velocities() {
  const int n = 3000;
  std::vector<Vec<Dim>> v(n), again(n), other(n);
  std::vector<Real> mass(n);
  for (int i = 0; i < n; ++i) mass[i] = 1.0 + (i % 3);  // unequal masses
  const Real speed = 0.05;
  assign_random_velocities<Dim>(v, mass, speed, 1);
  assign_random_velocities<Dim>(again, mass, speed, 1);
  assign_random_velocities<Dim>(other, mass, speed, 2);
  Vec<Dim> momentum = Vec<Dim>::Zero();
  Real total_mass = 0;
  for (int i = 0; i < n; ++i) {
    momentum += mass[i] * v[i];
    total_mass += mass[i];
  }
  EXPECT_LE(momentum.norm(), 4 * n * std::numeric_limits<Real>::epsilon() * total_mass * speed);
  // |mean| of N random directions at this speed is ~ speed / sqrt(N): bound it at 6 sigma.
  const Real mean_bound = 6 * speed / std::sqrt(static_cast<Real>(n));
  Real mean_speed = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(v[i].norm(), speed, mean_bound);
    EXPECT_EQ(v[i], again[i]);  // the seed fixes the field bitwise
    mean_speed += v[i].norm() / n;
  }
  EXPECT_NEAR(mean_speed, speed, mean_bound);
  EXPECT_NE(v[0], other[0]);
}

TEST(InitialVelocity, RandomDirectionsFixedSpeedZeroMomentum2D) { check_random_velocities<2>(); }
TEST(InitialVelocity, RandomDirectionsFixedSpeedZeroMomentum3D) { check_random_velocities<3>(); }

TEST(InitialVelocity, DirectionsAreIsotropic) {
  // For uniform angles, <cos 2 theta> and <sin 2 theta> vanish with standard error 1/sqrt(2N).
  const int n = 20000;
  std::vector<Vec<2>> v(n);
  std::vector<Real> mass(n, 1.0);
  assign_random_velocities<2>(v, mass, 1.0, 5);
  Real c2 = 0, s2 = 0;
  for (const auto& u : v) {
    const Real theta = std::atan2(u[1], u[0]);
    c2 += std::cos(2 * theta) / n;
    s2 += std::sin(2 * theta) / n;
  }
  const Real five_sigma = 5 / std::sqrt(2.0 * n);
  EXPECT_LT(std::abs(c2), five_sigma);
  EXPECT_LT(std::abs(s2), five_sigma);
}

// The oscillating rod's field (docs/formulation.md §6.5) is divergence-free (its divergence is
// (x^2 - y^2)(f'/r + f/(r0 r)) with f = V0 e^(-r/r0)/r0, which vanishes): a central difference
// of step e leaves O(e^2) of the third derivatives, ~1e-6 of the gradient scale V0/r0 here. It
// stretches the drop along x and squeezes it along y (mode 2): u(x, 0) = V0 (x/r0) e^(-|x|/r0),
// v(0, y) = -V0 (y/r0) e^(-|y|/r0).
TEST(InitialVelocity, OscillatingRodFieldIsDivergenceFreeMode2) {
  const Vec<2> c(0.5, 0.5);
  const Real V0 = 10, r0 = 0.05, e = 1e-5;
  Real largest = 0;
  for (Real x = 0.31; x < 0.7; x += 0.037)
    for (Real y = 0.33; y < 0.7; y += 0.041) {
      auto u = [&](Real px, Real py) { return oscillating_rod_velocity(Vec<2>(px, py), c, V0, r0); };
      const Real div = (u(x + e, y)[0] - u(x - e, y)[0] + u(x, y + e)[1] - u(x, y - e)[1]) / (2 * e);
      largest = std::max(largest, std::abs(div));
    }
  EXPECT_LT(largest, 1e-3 * V0 / r0);
  EXPECT_NEAR(oscillating_rod_velocity(Vec<2>(0.55, 0.5), c, V0, r0)[0], V0 * std::exp(-1.0), 1e-12);
  EXPECT_NEAR(oscillating_rod_velocity(Vec<2>(0.5, 0.55), c, V0, r0)[1], -V0 * std::exp(-1.0), 1e-12);
  EXPECT_EQ(oscillating_rod_velocity(c, c, V0, r0), Vec<2>::Zero());
}

// The drop's mode-2 potential flow (setup/initial_velocity.hpp), in 2D and 3D: (1) divergence-free
// inside and outside (both are gradients of harmonic functions; a central difference of step e
// leaves O(e^2) of the third derivatives, ~1e-8 of U/R here); (2) the radial velocity is
// continuous across r = R (the tangential one jumps: a vortex sheet of the inviscid mode) and
// equals U P(x)/P(pole) there, U at the poles; (3) the radial velocity at the surface has the
// angular shape of P: v_r(R, theta) = U cos(2 theta) in 2D and U P2(cos theta) in 3D.
template <int Dim>
void expect_drop_mode2_field() {
  const Real R = 0.25, U = 0.5, e = 1e-5;
  const Vec<Dim> c = Vec<Dim>::Constant(0.5);
  auto v = [&](const Vec<Dim>& x) { return drop_mode2_velocity<Dim>(x, c, R, U); };
  Real largest_divergence = 0;
  for (Real r : {0.1, 0.2, 0.3, 0.45})
    for (int i = 0; i < 12; ++i) {
      Vec<Dim> d = Vec<Dim>::Zero();
      d[0] = std::cos(0.37 + 0.5 * i), d[1] = std::sin(0.37 + 0.5 * i);
      if constexpr (Dim == 3) d = Vec<3>(d[0] * std::cos(0.3 * i), d[1], d[0] * std::sin(0.3 * i));
      const Vec<Dim> x = c + r * d.normalized();
      Real divergence = 0;
      for (int k = 0; k < Dim; ++k) {
        const Vec<Dim> step = e * Vec<Dim>::Unit(k);
        divergence += (v(x + step)[k] - v(x - step)[k]) / (2 * e);
      }
      largest_divergence = std::max(largest_divergence, std::abs(divergence));
      if (r != 0.2) continue;  // the surface checks at this direction, just inside and outside R
      const Vec<Dim> n = d.normalized(), inside = c + R * (1 - 1e-12) * n, outside = c + R * (1 + 1e-12) * n;
      const Real cos_theta = n[0];
      const Real shape = Dim == 2 ? 2 * cos_theta * cos_theta - 1 : 0.5 * (3 * cos_theta * cos_theta - 1);
      EXPECT_NEAR(v(inside).dot(n), U * shape, 1e-9 * U);
      EXPECT_NEAR(v(outside).dot(n), U * shape, 1e-9 * U);
    }
  EXPECT_LT(largest_divergence, 1e-6 * U / R);
  Vec<Dim> pole = c;
  pole[0] += R;
  EXPECT_NEAR(v(pole)[0], U, 1e-12);
  EXPECT_EQ(v(c), Vec<Dim>::Zero());
}

TEST(InitialVelocity, DropModeTwoFieldIsHarmonicWithContinuousNormalVelocity2D) { expect_drop_mode2_field<2>(); }
TEST(InitialVelocity, DropModeTwoFieldIsHarmonicWithContinuousNormalVelocity3D) { expect_drop_mode2_field<3>(); }

class ParticleCsvTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& content) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("sphst_csv_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++) + ".csv");
    std::ofstream(path) << content;
    files_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const auto& f : files_) std::filesystem::remove(f);
  }
  void expect_error(const std::string& content, int dim, const std::string& reason_part) {
    const auto path = write(content);
    try {
      read_particle_csv(path, dim, 2);
      ADD_FAILURE() << "expected SceneError containing '" << reason_part << "' for:\n" << content;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.key(), "particles.file");
      EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
    }
  }

 private:
  int counter_ = 0;
  std::vector<std::filesystem::path> files_;
};

TEST_F(ParticleCsvTest, ReadsColumnsInAnyOrder) {
  const auto path = write("# comment\nphase,volume,v,u,y,x\n1,0.5,-2,3,0.25,0.125\n\n0,1e-3,0,0,1,2\n");
  const ParticleSeed seed = read_particle_csv(path, 2, 2);
  ASSERT_EQ(seed.size(), 2u);
  EXPECT_EQ(seed.position[0][0], 0.125);
  EXPECT_EQ(seed.position[0][1], 0.25);
  EXPECT_EQ(seed.phase[0], 1);
  EXPECT_EQ(seed.velocity[0][0], 3.0);
  EXPECT_EQ(seed.velocity[0][1], -2.0);
  EXPECT_EQ(seed.volume[1], 1e-3);
}

TEST_F(ParticleCsvTest, ThreeDimensionalWithoutOptionalColumns) {
  const ParticleSeed seed = read_particle_csv(write("x,y,z,phase\n1,2,3,0\n"), 3, 2);
  ASSERT_EQ(seed.size(), 1u);
  EXPECT_EQ(seed.position[0][2], 3.0);
  EXPECT_TRUE(seed.velocity.empty());
  EXPECT_TRUE(seed.volume.empty());
}

TEST_F(ParticleCsvTest, EachErrorNamesFileLineAndColumn) {
  expect_error("x,phase\n0,0\n", 2, "line 1: missing column 'y'");
  expect_error("x,y\n0,0\n", 2, "missing column 'phase'");
  expect_error("x,y,z,phase\n0,0,0,0\n", 2, "unknown column 'z' for a 2D scene");
  expect_error("x,y,phase,x\n", 2, "column 'x' appears twice");
  expect_error("x,y,phase,u\n0,0,0,1\n", 2, "give all velocity columns");
  expect_error("x,y,phase\n0,0,0\n0,zero,0\n", 2, "line 3: column 'y': 'zero' is not a finite number");
  expect_error("x,y,phase\n0,nan,0\n", 2, "column 'y': 'nan' is not a finite number");
  expect_error("x,y,phase\n0,0\n", 2, "line 2: expected 3 fields, found 2");
  expect_error("x,y,phase\n0,0,2\n", 2, "column 'phase'");
  expect_error("x,y,phase\n0,0,0.5\n", 2, "column 'phase'");
  expect_error("x,y,phase,volume\n0,0,0,0\n", 2, "column 'volume' must be > 0");
  expect_error("", 2, "no header line");
  expect_error("x,y,phase\n", 2, "no particles");
}

TEST_F(ParticleCsvTest, StreamEqualsFile) {
  const std::string text = "x,y,phase,u,v\n0.5,0.25,1,1,2\n0,1,0,-1,0\n";
  std::istringstream in(text);
  const ParticleSeed from_stream = read_particle_csv(in, "memory.csv", 2, 2);
  const ParticleSeed from_file = read_particle_csv(write(text), 2, 2);
  EXPECT_EQ(from_stream.position, from_file.position);
  EXPECT_EQ(from_stream.phase, from_file.phase);
  EXPECT_EQ(from_stream.velocity, from_file.velocity);
}

TEST_F(ParticleCsvTest, StreamErrorNamesTheGivenName) {
  std::istringstream in("x,y,phase\n0,0,7\n");
  try {
    read_particle_csv(in, "memory.csv", 2, 2);
    FAIL() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "memory.csv");
    EXPECT_EQ(e.key(), "particles.file");
    EXPECT_NE(e.reason().find("line 2: column 'phase'"), std::string::npos) << e.what();
  }
}

TEST_F(ParticleCsvTest, MakeParticlesTakesMassFromVolume) {
  SceneConfig s = ball_scene(2, 0.05, 0.3);
  s.regions.clear();
  s.particle_file = write("x,y,phase,volume\n0,0,1,0.5\n1,0,0,0.25\n");
  const Particles<2> p = make_particles<2>(s);
  EXPECT_EQ(p.mass[0], 2.5 * 0.5);  // rho0 * volume
  EXPECT_EQ(p.mass[1], 1.0 * 0.25);
}

TEST_F(ParticleCsvTest, VelocityColumnsAreNeverSilentlyIgnored) {
  SceneConfig s = ball_scene(2, 0.05, 0.3);
  s.particle_file = write("x,y,phase,u,v\n0,0,1,1,2\n");
  EXPECT_THROW(make_particles<2>(s), SceneError);  // type "zero" with velocities in the file
  s.initial_velocity.type = InitialVelocityConfig::Type::file;
  const Particles<2> p = make_particles<2>(s);
  EXPECT_EQ(p.velocity[0], Vec<2>(1, 2));
  s.particle_file = write("x,y,phase\n0,0,1\n");
  EXPECT_THROW(make_particles<2>(s), SceneError);  // type "file" without velocity columns
}

}  // namespace
}  // namespace sphst
