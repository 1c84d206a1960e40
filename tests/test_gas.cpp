// The uniform gas (forces/uniform_gas.hpp): the Schiller-Naumann drag against its drag
// coefficient form and Stokes' limit, buoyancy, the terminal slip, the drag's relaxation time,
// each integrator's stability on it, the pre-run step check, and the engine's two paths.
#include "io/scene_yaml.hpp"
#include "scene/properties.hpp"
#include "scene/stability.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace vdem;

namespace {

constexpr double kPi = std::numbers::pi;

// MFIX DEM06: a 100 um sphere of 2000 kg/m^3 released at rest in air rising at 0.4 m/s.
const char* kSettling = R"(gravity: [0, -9.81, 0]
materials: [{name: sand, density: 2000}]
contact: {k_n: 1.0, e_n: 1.0}
particles: [{position: [0, 0, 0], radius: 5.0e-5, material: sand}]
gas: {density: 1.2, viscosity: 1.8e-5, velocity: [0, 0.4, 0], drag: schiller_naumann}
integrator: symplectic_euler
time_step: {value: 1.0e-3}
end_time: 0.35
)";

GasSpec air() {
  return {1.2, 1.8e-5, Vec3(0.0, 0.4, 0.0), DragLaw::SchillerNaumann};
}

double sphere_mass(double d, double rho) {
  return rho * kPi / 6.0 * d * d * d;
}

} // namespace

TEST(GasDrag, SchillerNaumannIsTheDragCoefficientForm) {
  // F = 1/8 pi d^2 rho_g C_d |u - v| (u - v), C_d = 24/Re (1 + 0.15 Re^0.687): the framework
  // writes it as 3 pi mu d f(Re) (u - v), which is the same algebra without the division.
  const GasSpec g = air();
  const double d = 1e-4;
  for (double speed : {1e-6, 1e-3, 0.1, 0.457, 3.0, 100.0}) {
    const Vec3 v = g.velocity - speed * Vec3(0.6, -0.8, 0.0);
    const Vec3 slip = g.velocity - v;
    const double re = g.density * d * slip.norm() / g.viscosity;
    const double cd = 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
    const Vec3 expected = 0.125 * kPi * d * d * g.density * cd * slip.norm() * slip;
    const Vec3 f = drag_force(g, d, v);
    // A handful of roundings in each form: 1e-14 relative.
    EXPECT_LE((f - expected).norm(), 1e-14 * expected.norm()) << "Re = " << re;
    EXPECT_NEAR(particle_reynolds(g, d, slip), re, 1e-14 * re);
  }
}

TEST(GasDrag, StokesLimitAndNoSlip) {
  const GasSpec g = air();
  const double d = 1e-4;
  // Re -> 0: F -> 3 pi mu d (u - v); the correction is 0.15 Re^0.687 (1.5e-6 at Re = 1e-8).
  const Vec3 slip(0.0, 0.0, 1.5e-9); // Re = 1e-8
  const Vec3 f = drag_force(g, d, g.velocity - slip);
  const Vec3 stokes = 3.0 * kPi * g.viscosity * d * slip;
  EXPECT_NEAR(f.z() / stokes.z() - 1.0, 0.15 * std::pow(1e-8, 0.687), 1e-12);
  EXPECT_LT(std::abs(f.z() / stokes.z() - 1.0), 2e-6);
  // Re = 0 exactly: no division, no NaN, no force.
  const Vec3 none = drag_force(g, d, g.velocity);
  EXPECT_TRUE(none.allFinite());
  EXPECT_EQ(none, Vec3::Zero());
  EXPECT_EQ(schiller_naumann_factor(0.0), 1.0);
}

TEST(GasDrag, BuoyancyIsMinusGasDensityVolumeGravity) {
  // At no slip the gas exerts only its pressure gradient's force, -rho_g V g, whatever the
  // direction of gravity; unequal spheres each get their own.
  Particles p;
  p.add(Vec3::Zero(), Vec3::Zero(), 5e-5, 2000.0, 0, 0);
  p.add(Vec3::Ones(), Vec3::Zero(), 3e-4, 7800.0, 0, 1);
  const Vec3 gravity(1.0, -2.0, 9.0);
  GasSpec g = air();
  g.velocity = Vec3(0.3, -0.1, 0.2);
  const UniformGas gas(g, gravity, p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double volume = 4.0 / 3.0 * kPi * std::pow(p.radius[i], 3);
    const Vec3 expected = -g.density * volume / p.mass[i] * gravity;
    const Vec3 a = gas.acceleration(i, g.velocity);
    EXPECT_LE((a - expected).norm(), 1e-15 * expected.norm()) << i;
    // With slip, drag / m on top of it.
    const Vec3 v(0.1, 0.4, -0.3);
    const Vec3 with_drag = expected + drag_force(g, 2.0 * p.radius[i], v) / p.mass[i];
    EXPECT_LE((gas.acceleration(i, v) - with_drag).norm(), 1e-14 * with_drag.norm()) << i;
  }
}

TEST(GasDrag, TerminalSlipBalancesTheNetWeight) {
  const GasSpec g = air();
  const double d = 1e-4, rho = 2000.0, grav = 9.81;
  const double w = terminal_slip_speed(g, d, rho, grav);
  const double weight = sphere_mass(d, rho) * grav * (1.0 - g.density / rho);
  const double drag = drag_force(g, d, g.velocity - Vec3(0, w, 0)).norm();
  EXPECT_NEAR(drag, weight, 1e-13 * weight);
  EXPECT_GT(w, 0.4); // DEM06: the gas (0.4 m/s) cannot carry the particle up
  // A small sphere settles at Stokes' speed (rho_s - rho_g) g d^2 / (18 mu) over f(Re):
  // 1 - 2.95e-5 at d = 1 um (Re = 4e-6); taking Re at Stokes' speed moves f by 1e-9.
  const double small = 1e-6;
  const double stokes = (rho - g.density) * grav * small * small / (18.0 * g.viscosity);
  const double re = g.density * small * stokes / g.viscosity;
  EXPECT_NEAR(terminal_slip_speed(g, small, rho, grav) / stokes,
              1.0 / (1.0 + 0.15 * std::pow(re, 0.687)), 1e-8);
  EXPECT_EQ(terminal_slip_speed(g, d, rho, 0.0), 0.0);
}

TEST(GasDrag, RelaxationTimeIsTheInverseSlopeOfTheDragPerMass) {
  // tau = m / (d|F|/dw): a perturbation of the slip along itself relaxes at that rate.
  const GasSpec g = air();
  const double d = 1e-4, rho = 2000.0, m = sphere_mass(d, rho);
  for (double w : {1e-7, 0.1, 0.46, 5.0}) {
    const double h = 1e-6 * w;
    const auto drag = [&](double s) { return drag_force(g, d, g.velocity - Vec3(s, 0, 0)).x(); };
    const double slope = (drag(w + h) - drag(w - h)) / (2.0 * h);
    const double re = g.density * d * w / g.viscosity;
    // Central difference: error ~ h^2 f''' / 6, below 1e-8 relative here.
    EXPECT_NEAR(drag_relaxation_time(g, d, rho, re) * slope / m, 1.0, 1e-8) << w;
  }
}

TEST(RelaxationStability, LimitsMatchTheSchemesClosedForms) {
  // On v' = -v / tau, z = dt / tau: symplectic Euler multiplies by 1 - z; velocity Verlet, whose
  // forces see the half-step velocity, has eigenvalues 0 and 1 - z (its half-step velocities
  // follow explicit Euler); Adams-Bashforth's roots of r^2 - (1 - 3z/2) r - z/2 reach -1 at
  // z = 1; RK4 multiplies by 1 - z + z^2/2 - z^3/6 + z^4/24, which is -1 at z = 2.78529.
  EXPECT_NEAR(relaxation_stability_limit(IntegratorKind::SymplecticEuler), 2.0, 1e-6);
  EXPECT_NEAR(relaxation_stability_limit(IntegratorKind::VelocityVerlet), 2.0, 1e-6);
  EXPECT_NEAR(relaxation_stability_limit(IntegratorKind::AdamsBashforthMfix), 1.0, 1e-6);
  EXPECT_NEAR(relaxation_stability_limit(IntegratorKind::EventRk4), 2.785293563, 1e-6);
  for (double z : {0.1, 0.5, 1.5}) {
    EXPECT_NEAR(relaxation_amplification(IntegratorKind::SymplecticEuler, z), std::abs(1 - z),
                1e-12);
    EXPECT_NEAR(relaxation_amplification(IntegratorKind::VelocityVerlet, z), std::abs(1 - z),
                1e-12);
    const double rk4 = 1 - z + z * z / 2 - z * z * z / 6 + z * z * z * z / 24;
    EXPECT_NEAR(relaxation_amplification(IntegratorKind::EventRk4, z), std::abs(rk4), 1e-12);
  }
}

TEST(DragStepCheck, TakesTheRelaxationTimeAtTheLargestSlip) {
  Scene s = parse_scene(kSettling, "settling.yaml");
  ASSERT_TRUE(s.gas.has_value());
  const GasSpec& g = *s.gas;
  // Released at rest in a 0.4 m/s updraft, with no contact possible: the slip starts at 0.4 and
  // grows to the terminal slip, the largest it reaches.
  const double d = 1e-4, rho = 2000.0;
  const double w = terminal_slip_speed(g, d, rho, 9.81);
  ASSERT_GT(w, 0.4);
  const double re = g.density * d * w / g.viscosity;
  const double tau = sphere_mass(d, rho) /
                     (3.0 * kPi * g.viscosity * d * (1.0 + 0.15 * 1.687 * std::pow(re, 0.687)));
  const DragAssessment a = assess_drag_step(s);
  ASSERT_TRUE(a.applies);
  EXPECT_NEAR(a.reynolds, re, 1e-12 * re);
  EXPECT_NEAR(a.tau, tau, 1e-12 * tau);
  EXPECT_NEAR(a.max_stable_dt, 2.0 * tau, 1e-6 * tau); // symplectic Euler
  EXPECT_TRUE(a.stable());
  EXPECT_TRUE(stability_problems(s).empty());
  // A step past it is refused before the run, naming the limit and the step needed.
  s.time_step.value = 1.05 * a.max_stable_dt;
  s.end_time = 10.0;
  const auto problems = stability_problems(s);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("unstable step: the gas drag"), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find("must be below"), std::string::npos) << problems[0];
  EXPECT_THROW(compose(s), InputError);
  // Adams-Bashforth's limit is half of it.
  s.integrator = IntegratorKind::AdamsBashforthMfix;
  EXPECT_NEAR(assess_drag_step(s).max_stable_dt, tau, 1e-6 * tau);
  // No gas, no drag check.
  s.gas.reset();
  EXPECT_FALSE(assess_drag_step(s).applies);
}

TEST(DragStepCheck, TheLimitIsWhereTheRunTurnsUnstable) {
  // Released at its terminal velocity plus a small kick, the particle's deviation shrinks
  // each step below the limit and grows above it, as the check says, for each scheme.
  for (IntegratorKind k : {IntegratorKind::SymplecticEuler, IntegratorKind::VelocityVerlet,
                           IntegratorKind::AdamsBashforthMfix, IntegratorKind::EventRk4}) {
    SCOPED_TRACE(to_string(k));
    Scene s = parse_scene(kSettling, "settling.yaml");
    s.integrator = k;
    const double w = terminal_slip_speed(*s.gas, 1e-4, 2000.0, 9.81);
    const double v_t = 0.4 - w;
    s.particles[0].velocity = Vec3(0.0, v_t - 1e-4 * w, 0.0);
    const double limit = assess_drag_step(s).max_stable_dt;
    std::vector<double> deviation;
    for (double factor : {0.9, 1.1}) {
      s.time_step.value = factor * limit;
      s.end_time = 40.0 * s.time_step.value;
      s.stability_check = Scene::StabilityPolicy::Off;
      Simulation sim = compose(s);
      try {
        std::visit([&](auto& e) { e.run(s.end_time); }, sim);
        const double v =
            std::visit([](const auto& e) { return e.particles().velocity[0].y(); }, sim);
        deviation.push_back(std::abs(v - v_t) / (1e-4 * w));
      } catch (const InstabilityError&) {
        deviation.push_back(std::numeric_limits<double>::infinity()); // grew without bound
      }
    }
    // 40 steps at 0.9 of the limit: |rho| per step 0.8 (Euler, Verlet), 0.87 (Adams-Bashforth),
    // 0.66 (RK4), so below 0.2 by far; at 1.1 it is 1.2, 1.14 and 1.5: the deviation grows by
    // more than 10 (or the run blows up and stops).
    EXPECT_LT(deviation[0], 0.2);
    EXPECT_GT(deviation[1], 10.0);
  }
}

TEST(GasScene, RunsWithoutContactsAtAStepOfManyRadii) {
  // No contact is possible, so the travel checks (before and during the run) resolve nothing
  // and must not stop it: the particle moves about 1.1 radii per step at dt = 1e-3 s.
  const Scene s = parse_scene(kSettling, "settling.yaml");
  EXPECT_FALSE(scene_has_contacts(s));
  EXPECT_EQ(max_travel_per_step(s), 0.0);
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        ASSERT_NE(e.gas(), nullptr);
        e.run(s.end_time);
        const double v = e.particles().velocity[0].y();
        // Settled near 0.4 - w_t (symplectic Euler at dt/tau = 0.02: within 1 %).
        const double v_t = 0.4 - terminal_slip_speed(*s.gas, 1e-4, 2000.0, 9.81);
        EXPECT_NEAR(v, v_t, 0.01 * std::abs(v_t));
      },
      sim);
}

TEST(GasScene, CollisionTimeRuleWithoutContactsIsAnInputError) {
  std::string text = kSettling;
  text.replace(text.find("{value: 1.0e-3}"), 15, "{fraction_of_collision_time: 0.02}");
  try {
    parse_scene(text, "settling.yaml");
    FAIL() << "not refused";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("settling.yaml: time_step: the scene has no possible contact"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("give time_step.value"), std::string::npos) << msg;
  }
}

TEST(GasScene, SceneWithoutGasBuildsNone) {
  std::string text = kSettling;
  text.erase(text.find("gas:"), text.find("integrator:") - text.find("gas:"));
  const Scene s = parse_scene(text, "vacuum.yaml");
  EXPECT_FALSE(s.gas.has_value());
  Simulation sim = compose(s);
  std::visit([](auto& e) { EXPECT_EQ(e.gas(), nullptr); }, sim);
}

namespace {
// Three spheres in a box, in their own lanes, in a dense viscous gas flowing sideways and up:
// they hit the floor and the walls and are dragged (Re up to about 1e5).
const std::string kGasBox =
    test::three_lanes_yaml("gas: {density: 1000, viscosity: 1.0e-3, velocity: [0.3, 0, 0.5]}\n");
} // namespace

TEST(GasScene, FusedPassGivesTheStagedLoopsNumbersWithAGas) {
  // As without a gas (test_engine.cpp): the per-particle pass and the staged loops add the
  // gas's acceleration in the same order, so the trajectories agree to the last bit; and the
  // gas changes them (it acts on both paths).
  for (IntegratorKind k : {IntegratorKind::SymplecticEuler, IntegratorKind::VelocityVerlet,
                           IntegratorKind::AdamsBashforthMfix}) {
    SCOPED_TRACE(to_string(k));
    const test::FusedAndStaged runs =
        test::run_fused_and_staged(parse_scene(kGasBox, "gas_box"), k, 1.0);
    const std::vector<Particles>& end = runs.end;
    Scene vacuum = parse_scene(kGasBox, "gas_box");
    vacuum.integrator = k;
    vacuum.gas.reset();
    Simulation sim = compose(vacuum);
    std::visit([](auto& e) { e.run(1.0); }, sim);
    const Particles without = std::visit([](const auto& e) { return e.particles(); }, sim);
    EXPECT_GT(runs.wall_contacts, 1000);
    for (std::size_t i = 0; i < end[0].size(); ++i) {
      EXPECT_EQ(end[0].position[i], end[1].position[i]) << "particle " << i;
      EXPECT_EQ(end[0].velocity[i], end[1].velocity[i]) << "particle " << i;
      EXPECT_EQ(end[0].acceleration[i], end[1].acceleration[i]) << "particle " << i;
      EXPECT_GT((end[0].position[i] - without.position[i]).norm(), 1e-3) << "particle " << i;
    }
  }
}
