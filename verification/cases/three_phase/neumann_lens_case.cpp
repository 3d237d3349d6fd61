#include "neumann_lens_case.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "case_scene.hpp"
#include "run/time_loop.hpp"
#include "scene/scene_document.hpp"
#include "setup/make_particles.hpp"
#include "surface_tension/surface_tension.hpp"

namespace sphst::three_phase {

namespace {

const std::filesystem::path scene_folder = std::filesystem::path(SPHST_SOURCE_DIR) / "verification/cases/three_phase";
constexpr double initial_radius = 0.15;  // the scenes' disc of phase 2
constexpr double interface_level = 0.5;  // the scenes' 0/1 interface through the lens

using Point = Eigen::Vector2d;

double angle_between(const Point& u, const Point& v) { return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v)); }

// Kasa's algebraic circle fit: x^2 + y^2 + D x + E y + F = 0 in the least-squares sense.
LensShape::Circle fit_circle(const std::vector<Point>& points) {
  LensShape::Circle c;
  c.points = static_cast<int>(points.size());
  if (points.size() < 3) return c;
  Eigen::MatrixXd A(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    A(r, 0) = points[i].x(), A(r, 1) = points[i].y(), A(r, 2) = 1;
    b(r) = -points[i].squaredNorm();
  }
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
  c.cx = -x(0) / 2, c.cy = -x(1) / 2;
  c.radius = std::sqrt(c.cx * c.cx + c.cy * c.cy - x(2));
  double sum = 0;
  for (const Point& q : points) {
    const double d = (q - Point(c.cx, c.cy)).norm() - c.radius;
    sum += d * d;
  }
  c.rms = std::sqrt(sum / static_cast<double>(points.size()));
  return c;
}

// The points of `mine` farther than `exclusion` from every point of the `others`.
std::vector<Point> away_from(const std::vector<Point>& mine, std::initializer_list<const std::vector<Point>*> others,
                             double exclusion) {
  std::vector<Point> kept;
  for (const Point& q : mine) {
    bool near = false;
    for (const std::vector<Point>* other : others)
      for (const Point& o : *other) near = near || (q - o).squaredNorm() < exclusion * exclusion;
    if (!near) kept.push_back(q);
  }
  return kept;
}

// Area of the intersection of two discs (the lens between two arcs that bulge outward).
double disc_intersection_area(double r1, double r2, double d) {
  const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2 * d * r1), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2 * d * r2), -1.0, 1.0));
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * std::sqrt(std::max(0.0, k));
}

}  // namespace

const char* sigma_set_name(SigmaSet set) { return set == SigmaSet::equal ? "equal" : "unequal"; }

std::string LensConfig::label() const {
  char text[160];
  std::snprintf(text, sizeof text, "neumann_lens_%s_%s_n%d", sigma_set_name(sigmas), surface_tension_model<2>(model).name,
                resolution);
  return text;
}

double largest_angle_error(const LensShape& shape, const std::array<double, 3>& neumann) {
  double worst = 0;
  for (const auto& side : shape.angles)
    for (std::size_t k = 0; k < 3; ++k) worst = std::max(worst, std::abs(side[k] / neumann[k] - 1));
  return worst;
}

std::array<double, 3> neumann_angles(double s01, double s02, double s12) {
  const auto opposite = [](double s_opposite, double s_a, double s_b) {
    return std::acos(std::clamp((s_opposite * s_opposite - s_a * s_a - s_b * s_b) / (2 * s_a * s_b), -1.0, 1.0));
  };
  return {opposite(s12, s01, s02), opposite(s02, s01, s12), opposite(s01, s02, s12)};
}

LensShape measure_lens(const Particles<2>& p, double dx, double box_x, double exclusion) {
  std::vector<Point> p02, p12, p01;
  const double reach2 = 1.5 * dx * 1.5 * dx;
  for (Index a = 0; a < p.owned; ++a) {
    const auto sa = static_cast<std::size_t>(a);
    const int phase_a = p.phase[sa];
    const Point xa(p.position[sa][0], p.position[sa][1]);
    if (phase_a == 1 || (phase_a == 0 && std::abs(xa.y() - interface_level) > 0.25)) continue;
    for (Index b = 0; b < p.owned; ++b) {
      const auto sb = static_cast<std::size_t>(b);
      const int phase_b = p.phase[sb];
      if (phase_b == phase_a || (phase_a == 0 && phase_b != 1)) continue;  // pairs (2, 0), (2, 1), (0, 1)
      Point d(p.position[sb][0] - xa.x(), p.position[sb][1] - xa.y());
      d.x() -= box_x * std::round(d.x() / box_x);
      if (d.squaredNorm() >= reach2) continue;
      Point mid = xa + d / 2;
      mid.x() -= box_x * std::floor(mid.x() / box_x);
      (phase_a == 0 ? p01 : phase_b == 0 ? p02 : p12).push_back(mid);
    }
  }
  LensShape shape;
  const std::vector<Point> fit02 = away_from(p02, {&p12, &p01}, exclusion), fit12 = away_from(p12, {&p02, &p01}, exclusion),
                           fit01 = away_from(p01, {&p02, &p12}, exclusion);
  shape.arc_02 = fit_circle(fit02);
  shape.arc_12 = fit_circle(fit12);
  shape.line_points = static_cast<int>(fit01.size());
  if (fit01.size() >= 2) {
    Eigen::MatrixXd A(fit01.size(), 2);
    Eigen::VectorXd b(fit01.size());
    for (std::size_t i = 0; i < fit01.size(); ++i)
      A(static_cast<Eigen::Index>(i), 0) = 1, A(static_cast<Eigen::Index>(i), 1) = fit01[i].x(),
                                  b(static_cast<Eigen::Index>(i)) = fit01[i].y();
    const Eigen::Vector2d line = A.colPivHouseholderQr().solve(b);
    shape.line_y0 = line(0), shape.line_slope = line(1);
    shape.line_rms = std::sqrt((A * line - b).squaredNorm() / static_cast<double>(fit01.size()));
  }
  const LensShape::Circle &c1 = shape.arc_02, &c2 = shape.arc_12;
  const Point C1(c1.cx, c1.cy), C2(c2.cx, c2.cy);
  const double d = (C2 - C1).norm();
  if (c1.points < 3 || c2.points < 3 || fit01.size() < 2 || !(d > std::abs(c1.radius - c2.radius)) ||
      !(d < c1.radius + c2.radius))
    return shape;
  shape.valid = true;
  // The circles' intersections: along C1 -> C2 at distance a from C1, +-height across.
  const double a = (c1.radius * c1.radius - c2.radius * c2.radius + d * d) / (2 * d);
  const double height = std::sqrt(std::max(0.0, c1.radius * c1.radius - a * a));
  const Point along = (C2 - C1) / d, across(-along.y(), along.x());
  std::array<Point, 2> triple{C1 + a * along - height * across, C1 + a * along + height * across};
  if (triple[0].x() > triple[1].x()) std::swap(triple[0], triple[1]);
  Point mean02 = Point::Zero(), mean12 = Point::Zero();
  for (const Point& q : fit02) mean02 += q / static_cast<double>(fit02.size());
  for (const Point& q : fit12) mean12 += q / static_cast<double>(fit12.size());
  const Point lens_centre = (mean02 + mean12) / 2;
  // At a triple point P, the unit tangent of a circle leaving P towards its fitted points, and of
  // the line leaving P away from the lens.
  const auto circle_tangent = [](const Point& P, const Point& centre, const Point& towards) {
    const Point radial = (P - centre).normalized();
    const Point t(-radial.y(), radial.x());
    return t.dot(towards - P) >= 0 ? t : Point(-t);
  };
  for (std::size_t side = 0; side < 2; ++side) {
    const Point& P = triple[side];
    shape.triple_points[side] = {P.x(), P.y()};
    const Point t02 = circle_tangent(P, C1, mean02), t12 = circle_tangent(P, C2, mean12);
    Point t01 = Point(1, shape.line_slope).normalized();
    if (t01.dot(P - lens_centre) < 0) t01 = -t01;
    shape.angles[side] = {angle_between(t01, t02), angle_between(t01, t12), angle_between(t02, t12)};
    shape.line_offset = std::max(shape.line_offset, std::abs(P.y() - (shape.line_y0 + shape.line_slope * P.x())));
  }
  shape.area = disc_intersection_area(c1.radius, c2.radius, d);
  // Each arc runs between the triple points on the side of its fitted points: the minor arc when
  // the circle's centre is on the other side of the chord, else the major one.
  const Point chord = triple[1] - triple[0];
  const auto side_of = [&](const Point& q) { return chord.x() * (q - triple[0]).y() - chord.y() * (q - triple[0]).x(); };
  const auto arc_length = [&](const LensShape::Circle& c, const Point& centre, const Point& mean) {
    const double half = std::asin(std::min(1.0, chord.norm() / (2 * c.radius)));
    const bool minor = side_of(centre) * side_of(mean) < 0;
    return 2 * c.radius * (minor ? half : std::numbers::pi - half);
  };
  shape.perimeter = arc_length(c1, C1, mean02) + arc_length(c2, C2, mean12);
  return shape;
}

SceneConfig lens_scene(const LensConfig& config) {
  SceneDocument doc = SceneDocument::load(scene_folder / (config.sigmas == SigmaSet::equal ? "neumann_lens.toml"
                                                                                           : "neumann_lens_unequal.toml"));
  cases::override_string(doc, "physics.surface_tension.model", surface_tension_model<2>(config.model).name);
  cases::override_number(doc, "discretization.dx", 1.0 / config.resolution);
  if (config.t_end) cases::override_number(doc, "time.t_end", *config.t_end);
  return read_scene_config(doc);
}

LensResult run_lens(const LensConfig& config) {
  const SceneConfig scene = lens_scene(config);
  LensResult result;
  result.config = config;
  result.dx = scene.dx;
  result.h = scene.h();
  result.t_end = scene.t_end;
  const SurfaceTensionPhases& st = scene.physics.surface_tension_phases;
  for (const SurfaceTensionPair& pair : st.pairs) {
    const int other = 3 - pair.i - pair.j;  // the phase the pair does not touch: 2 for (0, 1), 1 for (0, 2), 0 for (1, 2)
    result.sigma_pairs[static_cast<std::size_t>(2 - other)] = pair.sigma;
  }
  for (std::size_t k = 0; k < 3; ++k) result.phase_sigma[k] = st.phase_sigma[k];
  result.neumann = neumann_angles(result.sigma_pairs[0], result.sigma_pairs[1], result.sigma_pairs[2]);
  result.initial_area = std::numbers::pi * initial_radius * initial_radius;
  Simulation<2> sim(scene, make_particles<2>(scene));
  result.support = sim.model().support();
  result.particles = sim.particles().owned;
  const auto lens_volume = [&] {
    const Particles<2>& p = sim.particles();
    double v = 0;
    for (Index a = 0; a < p.owned; ++a)
      if (p.phase[static_cast<std::size_t>(a)] == 2) v += p.mass[static_cast<std::size_t>(a)] / p.density[static_cast<std::size_t>(a)];
    return v;
  };
  result.lens_volume_t0 = lens_volume();
  const auto sample = [&](Real t, const Diagnostics& d) {
    result.samples.push_back({t, d.kinetic_energy, d.max_speed, d.surface_energy});
  };
  const auto start = std::chrono::steady_clock::now();
  sample(0, sim.diagnostics());
  const TimeLoop loop{.t_end = scene.t_end, .blowup_ke_factor = scene.time.blowup_ke_factor};
  const LoopEnd end = run_time_loop(sim, loop, [&](const StepReport& s) {
    if (s.step % config.record_every == 0 || s.last()) sample(s.t, s.diagnostics);
  });
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.steps = end.step;
  result.blown_up = end.blow_up.has_value();
  result.blow_up_reason = end.blow_up ? end.blow_up->reason : "";
  result.lens_volume = lens_volume();
  const Particles<2>& p = sim.particles();
  const double box_x = scene.domain_max[0] - scene.domain_min[0];
  result.shape = measure_lens(p, scene.dx, box_x, result.support);
  for (Index a = 0; a < p.owned; ++a) {
    const auto s = static_cast<std::size_t>(a);
    result.final_particles.push_back({p.position[s][0], p.position[s][1], static_cast<double>(p.phase[s])});
  }
  if (result.shape.valid) {
    // Mean EOS pressure in the lens core (deeper than one support inside both arcs) and in
    // phases 0 and 1 farther than one support outside either arc.
    const LensShape::Circle &c1 = result.shape.arc_02, &c2 = result.shape.arc_12;
    double in = 0, out = 0;
    long n_in = 0, n_out = 0;
    for (Index a = 0; a < p.owned; ++a) {
      const auto s = static_cast<std::size_t>(a);
      const Point x(p.position[s][0], p.position[s][1]);
      const double d1 = (x - Point(c1.cx, c1.cy)).norm() - c1.radius, d2 = (x - Point(c2.cx, c2.cy)).norm() - c2.radius;
      if (p.phase[s] == 2 && d1 < -result.support && d2 < -result.support) in += p.pressure[s], ++n_in;
      if (p.phase[s] != 2 && (d1 > result.support || d2 > result.support)) out += p.pressure[s], ++n_out;
    }
    result.pressure_lens = n_in > 0 ? in / static_cast<double>(n_in) : std::nan("");
    result.pressure_outside = n_out > 0 ? out / static_cast<double>(n_out) : std::nan("");
  }
  return result;
}

}  // namespace sphst::three_phase
