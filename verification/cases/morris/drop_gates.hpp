// The drop-case gates' runs (test_morris_cases.cpp, ../sphere_3d/test_sphere_3d.cpp): the study's
// own run of a configuration (its sampling), the same run with a planted fault, and the measures the
// gates bound (against CASE/gates.csv, verification/gate_bounds.hpp).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gate_bounds.hpp"
#include "morris_case.hpp"

namespace sphst::morris_cases {

using cases::GateBound;
using cases::gate_bound;

// A gate's configuration, sampled as the study samples it (so the study's run is the gate's).
inline DropCaseConfig gate_config(DropCase drop_case, SurfaceTensionModel model, int across, double t_end) {
  DropCaseConfig c;
  c.drop_case = drop_case;
  c.model = model;
  c.particles_across = across;
  c.t_end = t_end;
  c.record_every = study_record_every(c);
  return c;
}

// The same run with sigma (1 in the scenes) set to `sigma`: a planted fault.
inline DropCaseConfig with_sigma(DropCaseConfig c, double sigma) {
  c.overrides.push_back("physics.surface_tension.sigma=" + std::to_string(sigma));
  return c;
}

// The pressure jump's time mean over the second half of the run (as the study's summary).
inline double gate_jump(const DropCaseConfig& c) {
  const DropCaseResult r = run_drop_case(c);
  EXPECT_FALSE(r.blown_up) << c.label() << ": " << r.blow_up_reason;
  return mean_pressure_jump(r, 0.5 * *c.t_end);
}

// The period of the deformation moment from crossings of its mean (NaN without two crossings).
inline double gate_period(const DropCaseConfig& c) {
  const DropCaseResult r = run_drop_case(c);
  EXPECT_FALSE(r.blown_up) << c.label() << ": " << r.blow_up_reason;
  return sample_period(r, &DropSample::deformation).value_or(NAN);
}

// The gate holds on the measured value (the message gives its error and the bounds).
inline void expect_within(const GateBound& bound, double measured, const std::string& what) {
  EXPECT_TRUE(bound.holds(measured)) << what << ": error " << bound.relative_error(measured) << " outside ["
                                     << bound.lower << ", " << bound.upper << "]";
}

// The drop gates' planted faults: the same run with sigma doubled and halved; the gate must fail on both.
template <class Measure>
void expect_sigma_faults_caught(const DropCaseConfig& c, const GateBound& bound, Measure measure) {
  for (double sigma : {2.0, 0.5}) EXPECT_FALSE(bound.holds(measure(with_sigma(c, sigma)))) << c.label() << ", sigma " << sigma;
}

}  // namespace sphst::morris_cases
