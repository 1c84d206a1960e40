// event_rk4 with a clamped normal force: the instant the clamped force reaches zero inside a
// contact is a kink of the force (its slope jumps) and is located as an event, so the scheme
// keeps its fourth order there. Checked on the first bounces of a particle dropped on a floor
// against the exact clamped solution (verification/analytic/bounce.hpp).
#include "analytic/bounce.hpp"
#include "io/scene_yaml.hpp"
#include "probes/apex_probe.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace vdem;

namespace {

const char* kDrop = R"(gravity: [0, 0, -9.81]
materials: [{name: m, density: 2600}]
contact: {k_n: 5.0e5, e_n: 0.5, end_of_contact: clamp}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]
particles: [{position: [0, 0, 0.5], radius: 0.1, material: m}]
integrator: event_rk4
time_step: {fraction_of_collision_time: 0.02}
end_time: 3.0
)";

// Largest relative error of the first three apexes against the exact clamped bounce.
double apex_error(double fraction) {
  Scene s = parse_scene(kDrop, "drop");
  s.time_step.value = fraction;
  const Particles p0 = make_particles(s);
  const int bounces = 3;
  const analytic::BounceSeries exact = analytic::exact_bounces(
      {p0.mass[0], 5.0e5, 0.5, 9.81, EndOfContact::Clamp}, 0.1, 0.5, bounces);
  ApexProbe probe(0, Vec3::UnitZ(), ApexProbe::Rule::Flight, bounces);
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        probe.observe(e.particles());
        e.run(s.end_time, [&](const auto& en) {
          probe.observe(en.particles());
          return !probe.done();
        });
      },
      sim);
  EXPECT_EQ(probe.apex_heights().size(), static_cast<std::size_t>(bounces));
  double worst = 0.0;
  for (int b = 0; b < bounces; ++b)
    worst = std::max(worst, std::abs(probe.apex_heights()[b] - exact.apex[b]) / exact.apex[b]);
  return worst;
}

} // namespace

TEST(EventRk4, ClampedContactKeepsFourthOrder) {
  // The clamp releases inside each contact (e_n = 0.5: the dashpot would pull before the
  // overlap closes), so each bounce has two events besides its start and end.
  const double e1 = apex_error(0.04), e2 = apex_error(0.02), e3 = apex_error(0.01);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  EXPECT_GT(order1, 3.5) << e1 << " " << e2;
  EXPECT_GT(order2, 3.5) << e2 << " " << e3;
  EXPECT_LT(e2, 1e-6);
}
