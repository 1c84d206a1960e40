// Energy bookkeeping (doc/physics.md section 15): kinetic (translational + rotational) +
// potential + stored (normal, tangential and rolling springs) + dissipated (normal dashpot,
// tangential dashpot, Coulomb sliding, rolling, stiffness work) = initial, to the integrator's
// accuracy. Each part against a closed form where one exists (a damped head-on impact, MFIX
// DEM04's slip then roll, the sliding work mu m g times the distance slid), the whole balance on
// a frictional bed with rolling resistance and on a conservative one, each error shrinking with
// the step at an order these tests state; and the accounting changes no trajectory and costs a
// run that does not ask for it nothing (the loops it runs are the old ones).
#include "io/scene_yaml.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"
#include "walls/plane.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace vdem;

namespace {

constexpr double kPi = std::numbers::pi;

// What a run reports of its energy: the balance at the end, the largest |error| / |initial| over
// every step, the state at the end.
struct EnergyRun {
  EnergyBalance end;
  double worst_relative_error = 0.0;
  Particles p;
  double time = 0.0;
};

EnergyRun run_with_energy(const Scene& s) {
  Simulation sim = compose(s);
  EnergyRun r;
  std::visit(
      [&](auto& e) {
        const double initial = std::abs(e.energy()->initial);
        e.run(s.end_time, [&](const auto& eng) {
          r.worst_relative_error =
              std::max(r.worst_relative_error, std::abs(eng.energy()->error()) / initial);
          return true;
        });
        r.end = *e.energy();
        r.p = e.particles();
        r.time = e.time();
      },
      sim);
  return r;
}

// Two equal spheres (r = 2.5 mm, 2500 kg/m^3) meeting head-on at +-1 m/s without gravity, LSD
// k_n = 1e5 N/m and e_n, a step of t_c / steps_per_contact, run for three contact times.
Scene head_on(double e_n, EndOfContact end, IntegratorKind integ, double steps_per_contact) {
  Scene s;
  s.source = "test";
  s.gravity = Vec3::Zero();
  s.materials = {{"glass", 2500.0, 7.0e10, 0.25, std::nullopt, std::nullopt}};
  s.contact.k_n = 1e5;
  s.contact.e_n = e_n;
  s.contact.end_of_contact = end;
  const double r = 2.5e-3;
  s.particles = {{Vec3(-1.0001 * r, 0, 0), Vec3(1, 0, 0), r, 0},
                 {Vec3(1.0001 * r, 0, 0), Vec3(-1, 0, 0), r, 0}};
  s.neighbor_search.method = NeighborMethod::VerletList;
  s.integrator = integ;
  s.threads = 1;
  s.energy = true;
  const double m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
  const LinearSpringDashpot law = LinearSpringDashpot::from_restitution(1e5, e_n, end);
  const double tc = collision_time(1e5, law.eta(0.5 * m), 0.5 * m);
  s.time_step.value = tc / steps_per_contact;
  s.end_time = 3.0 * tc;
  return s;
}

// MFIX DEM04's sphere (d = 1 mm, 1e4 kg/m^3, k_n = k_t = 1e4 N/m, e = 1, mu = 0.4) set sliding
// at u0 = 0.1 m/s without spin on a floor, resting at its static overlap.
struct SlipRoll {
  double g = 9.81, u0 = 0.1, mu = 0.4, r = 5e-4, rho = 1e4, k = 1e4;
  double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  double delta = m * g / k, l = r - 0.5 * delta, lam = l * l / (r * r);
  double ts = u0 / (mu * g * (1.0 + 2.5 * lam)); // the end of the slip
  // The tangential spring's energy at the cap, (mu m g)^2 / (2 k_t): loaded in the first steps
  // and held while the sphere slides, so the bodies' loss less it is what sliding dissipates.
  double spring = std::pow(mu * m * g, 2) / (2.0 * k);
  Scene scene(double dt, double end_time) const {
    Scene s;
    s.source = "test";
    s.gravity = Vec3(0, 0, -g);
    s.materials = {{"dem04", rho, 7.0e10, 0.25, std::nullopt, std::nullopt}};
    s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
    s.contact.k_n = k;
    s.contact.e_n = 1.0;
    s.contact.tangential.law = TangentialLaw::Linear;
    s.contact.tangential.k_t_ratio = 1.0;
    s.contact.tangential.friction = mu;
    s.particles = {{Vec3(0, 0, r - delta), Vec3(u0, 0, 0), r, 0}};
    s.allow_initial_overlap = true;
    s.integrator = IntegratorKind::VelocityVerlet;
    s.time_step.value = dt;
    s.end_time = end_time;
    s.threads = 1;
    s.energy = true;
    return s;
  }
};

// The bed of test::thrown_bed, keeping its energy balance; the frictional one also with rolling
// resistance (EPSD, mu_r = 0.1, dashpot 0.3 of critical). Frictionless (mu = 0) and elastic
// (e_n = 1) for a conservative run.
Scene bed(bool frictional, double e_n, double dt, double end_time) {
  Scene s = test::thrown_bed(frictional, e_n, dt, end_time);
  if (frictional)
    s.contact.rolling = {RollingLaw::Epsd, 0.1, std::numeric_limits<double>::quiet_NaN(), 0.3};
  s.energy = true;
  return s;
}

} // namespace

TEST(Energy, DampedHeadOnImpactDissipatesOneMinusESquaredOfTheKineticEnergy) {
  // Two spheres meeting head-on: the normal dashpot takes (1 - e^2) of the relative kinetic
  // energy 1/2 m* v^2 (e the impact's own restitution, measured from the rebound), and nothing
  // else dissipates. Each scheme is first order over a contact (its onset falls inside a step,
  // doc/physics.md section 3), so the relative error of the dissipated energy must be below
  // 2 % at 100 steps per contact (measured: 0.7 % for velocity Verlet and symplectic Euler,
  // 0.02 % for Adams-Bashforth) and shrink by at least 2.5 over two halvings of the step (an
  // observed order of 0.66 or more; measured 1.0, and 1.7 to 3.2 for Adams-Bashforth).
  for (IntegratorKind integ : {IntegratorKind::VelocityVerlet, IntegratorKind::SymplecticEuler,
                               IntegratorKind::AdamsBashforthMfix, IntegratorKind::EventRk4})
    for (EndOfContact end : {EndOfContact::Pull, EndOfContact::Clamp}) {
      std::vector<double> errors;
      for (double n : {100.0, 200.0, 400.0}) {
        const Scene s = head_on(0.5, end, integ, n);
        const EnergyRun r = run_with_energy(s);
        const double m = r.p.mass[0], m_eff = 0.5 * m;
        const double v_rel = r.p.velocity[1].x() - r.p.velocity[0].x();
        ASSERT_GT(v_rel, 0.0) << "the spheres have separated";
        const double e = v_rel / 2.0;
        const double expected = (1.0 - e * e) * 0.5 * m_eff * 4.0;
        EXPECT_EQ(r.end.tangential + r.end.sliding + r.end.rolling + r.end.stiffness, 0.0);
        EXPECT_EQ(r.end.stored, 0.0) << "apart: no spring holds anything";
        errors.push_back(std::abs(r.end.normal - expected) / expected);
        // Against the asked restitution too (pull: e = e_n exactly; clamped: higher).
        if (end == EndOfContact::Pull) {
          EXPECT_NEAR(e, 0.5, 0.02) << to_string(integ);
        }
      }
      const std::string what =
          std::string(to_string(integ)) + (end == EndOfContact::Pull ? " pull" : " clamp");
      EXPECT_LT(errors[0], 0.02) << what;
      // event_rk4 integrates the powers by the trapezoid on the step's ends, which cuts the
      // dashpot's jump at first touch at a fraction of the step that varies with the step: its
      // error is first order but erratic (measured 0.06-0.9 %), so only the bound applies.
      if (integ != IntegratorKind::EventRk4) {
        EXPECT_GT(errors[0] / errors[2], 2.5) << what << ": " << errors[0] << " " << errors[2];
      } else {
        EXPECT_LT(std::max(errors[1], errors[2]), 0.02) << what;
      }
      std::printf("%s: |D_n - (1 - e^2) KE| / KE(1 - e^2) = %.3g, %.3g, %.3g at 100, 200, 400 "
                  "steps per contact\n",
                  what.c_str(), errors[0], errors[1], errors[2]);
    }
}

TEST(Energy, SlipThenRollDissipatesASeventhOfTheKineticEnergyBySliding) {
  // MFIX DEM04: sliding until it rolls at 5/7 u0 takes 1/2 m u0^2 - 1/2 (7/5) m (5 u0 / 7)^2 =
  // m u0^2 / 7 (with the lever r - delta/2: 1/2 m u0^2 - 1/2 m u_s^2 - 1/2 I w_s^2 at the end of
  // the slip, u_s = u0 - mu g t_s, w_s = 5/2 mu g l t_s / r^2), less the spring's (mu m g)^2 /
  // (2 k_t) that is still held (3e-6 of it). e = 1 and no dashpots: every other part is zero.
  // The sliding work is first order in the step (the spring's increment v_t dt adds
  // 1/2 k_t (v_t dt)^2 a step): relative error below 5e-4 at dt = 1 us (measured 2.8e-4) and
  // halving with the step (ratio above 1.6; measured 2.0, 2.0). The balance error, the same
  // first order, below 1e-3 of the sliding work (measured 2.7e-4).
  const SlipRoll c;
  const double us = c.u0 - c.mu * c.g * c.ts, ws = 2.5 * c.mu * c.g * c.l * c.ts / (c.r * c.r);
  const double expected =
      0.5 * c.m * (c.u0 * c.u0 - us * us) - 0.5 * 0.4 * c.m * c.r * c.r * ws * ws - c.spring;
  EXPECT_NEAR(expected, c.m * c.u0 * c.u0 / 7.0, 1e-4 * expected); // the lever's 1e-5
  std::vector<double> errors;
  for (double dt : {1e-6, 5e-7, 2.5e-7}) {
    const EnergyRun r = run_with_energy(c.scene(dt, 3.0 * c.ts));
    EXPECT_EQ(r.end.normal, 0.0);
    EXPECT_EQ(r.end.tangential, 0.0);
    EXPECT_EQ(r.end.rolling, 0.0);
    EXPECT_EQ(r.end.stiffness, 0.0);
    errors.push_back(std::abs(r.end.sliding - expected) / expected);
    EXPECT_LT(std::abs(r.end.error()), 1e-3 * expected) << "dt " << dt;
  }
  EXPECT_LT(errors[0], 5e-4);
  EXPECT_GT(errors[0] / errors[1], 1.6) << errors[0] << " " << errors[1];
  EXPECT_GT(errors[1] / errors[2], 1.6) << errors[1] << " " << errors[2];
  std::printf("slip then roll: |D_sliding - m u0^2/7| / (m u0^2/7) = %.3g, %.3g, %.3g at dt = 1, "
              "0.5, 0.25 us\n",
              errors[0], errors[1], errors[2]);
}

TEST(Energy, SlidingWorkIsMuMgTimesTheDistanceSlid) {
  // Half-way through the slip, the Coulomb force mu m g has acted against the slip over the
  // distance slid, s(t) = u0 t - 1/2 mu g (1 + 5/2 l^2/r^2) t^2 (the slip falls linearly): its
  // work mu m g s(t) is what sliding dissipated, but for the spring's share held at the cap. The
  // same first order: below 1e-4 relative at dt = 1 us (measured 3e-6).
  const SlipRoll c;
  for (double dt : {1e-6, 2.5e-7}) {
    const EnergyRun r = run_with_energy(c.scene(dt, 0.5 * c.ts));
    const double t = r.time;
    const double slid = c.u0 * t - 0.5 * c.mu * c.g * (1.0 + 2.5 * c.lam) * t * t;
    const double expected = c.mu * c.m * c.g * slid - c.spring;
    EXPECT_NEAR(r.end.sliding, expected, 1e-4 * expected) << "dt " << dt;
    EXPECT_NEAR(r.end.stored - 0.5 * c.k * c.delta * c.delta, c.spring, 1e-3 * c.spring)
        << "the tangential spring holds (mu m g)^2 / (2 k_t) while sliding";
  }
}

TEST(Energy, FrictionalBedWithRollingBalancesAndTheErrorShrinksWithTheStep) {
  // The whole balance on a bed that lands and settles: clamped LSD (e = 0.5), linear friction
  // mu = 0.5 with a tangential dashpot, EPSD rolling resistance with its dashpot. Every part
  // dissipates; the balance error, largest over every step relative to the initial energy, must
  // be below 3 % at dt = 1 us (t_c / 20 of the lightest pair; measured 0.94 %) and shrink by 1.6
  // or more per halving (an observed order of about 1, velocity Verlet's on dashpots; measured
  // 0.94, 0.46 and 0.23 % at 1, 0.5 and 0.25 us: ratios 2.03 and 2.03).
  std::vector<double> worst;
  for (double dt : {1e-6, 5e-7, 2.5e-7}) {
    const EnergyRun r = run_with_energy(bed(true, 0.5, dt, 0.03));
    EXPECT_GT(r.end.normal, 0.0);
    EXPECT_GT(r.end.tangential, 0.0);
    EXPECT_GT(r.end.sliding, 0.0);
    EXPECT_GT(r.end.rolling, 0.0);
    EXPECT_EQ(r.end.stiffness, 0.0) << "linear laws: stiffnesses do not follow the overlap";
    EXPECT_GT(r.end.kinetic_rotational, 0.0);
    worst.push_back(r.worst_relative_error);
    std::printf("frictional bed, dt = %.3g s: initial %.6g J; kinetic %.4g + %.4g, potential "
                "%.6g, stored %.4g; dissipated normal %.4g, tangential %.4g, sliding %.4g, "
                "rolling %.4g; worst |error| / initial %.3g\n",
                dt, r.end.initial, r.end.kinetic_translational, r.end.kinetic_rotational,
                r.end.potential, r.end.stored, r.end.normal, r.end.tangential, r.end.sliding,
                r.end.rolling, r.worst_relative_error);
  }
  EXPECT_LT(worst[0], 0.03);
  EXPECT_GT(worst[0] / worst[1], 1.6);
  EXPECT_GT(worst[1] / worst[2], 1.6);
}

TEST(Energy, ConservativeRunDissipatesNothingAndClosesAtTheIntegratorsOrder) {
  // e = 1 and mu = 0: every dissipated part is exactly zero (the dashpot is 0 and no law with
  // history acts) and the balance error is velocity Verlet's own energy error: below 3e-4 of the
  // initial energy at dt = 1 us (measured 6.4e-5 with g++, 5.8e-5 with clang) and shrinking with
  // the step. The bed is chaotic, so the two steps follow different trajectories after a few
  // collisions and the ratio depends on the compiler's rounding: 3.6 with g++ -O2 (an observed
  // order of 1.8), 1.74 with clang -O1 under the sanitizers. What is asserted is that halving the
  // step shrinks the error by more than 1.5; an accounting that missed a part would not shrink.
  std::vector<double> worst;
  for (double dt : {1e-6, 5e-7}) {
    const EnergyRun r = run_with_energy(bed(false, 1.0, dt, 0.03));
    EXPECT_EQ(r.end.dissipated(), 0.0);
    EXPECT_EQ(r.end.normal, 0.0);
    EXPECT_EQ(r.end.kinetic_rotational, 0.0);
    worst.push_back(r.worst_relative_error);
  }
  EXPECT_LT(worst[0], 3e-4);
  EXPECT_GT(worst[0] / worst[1], 1.5) << worst[0] << " " << worst[1];
  std::printf("conservative bed: worst |error| / initial = %.3g, %.3g at dt = 1, 0.5 us\n",
              worst[0], worst[1]);
}

TEST(Energy, AccountingChangesNoTrajectoryAndIsOffUnlessAsked) {
  // The accounting's loops give the forces of the plain ones: the same trajectory (to 1e-12 of
  // the box, a bound far below any change of the physics; bit for bit in practice).
  for (bool frictional : {true, false}) {
    Scene on = bed(frictional, 0.5, 5e-6, 0.01);
    Scene off = on;
    off.energy = false;
    const EnergyRun a = run_with_energy(on);
    Simulation sim = compose(off);
    std::visit(
        [&](auto& e) {
          EXPECT_FALSE(e.energy().has_value());
          EXPECT_FALSE(e.forces().energy_accounting());
          e.run(off.end_time);
          for (std::size_t i = 0; i < a.p.size(); ++i) {
            EXPECT_LT((e.particles().position[i] - a.p.position[i]).norm(), 1e-12 * 0.04);
            EXPECT_LT((e.particles().velocity[i] - a.p.velocity[i]).norm(), 1e-12);
          }
        },
        sim);
  }
  // One sphere bouncing on a floor: without accounting the engine's fused pass, with it the
  // staged loop over the same contact.
  Scene s = head_on(0.5, EndOfContact::Pull, IntegratorKind::VelocityVerlet, 100.0);
  s.particles.resize(1);
  s.particles[0].velocity = Vec3(0, 0, -1);
  s.particles[0].position = Vec3(0, 0, 1.0001 * s.particles[0].radius);
  s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "floor"}};
  s.neighbor_search.method = NeighborMethod::None;
  s.gravity = Vec3(0, 0, -9.81);
  const EnergyRun a = run_with_energy(s);
  EXPECT_GT(a.end.normal, 0.0);
  EXPECT_LT(std::abs(a.end.error()), 1e-2 * a.end.normal);
  s.energy = false;
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        e.run(s.end_time);
        EXPECT_LT((e.particles().position[0] - a.p.position[0]).norm(), 1e-15);
        EXPECT_LT((e.particles().velocity[0] - a.p.velocity[0]).norm(), 1e-12);
      },
      sim);
}

TEST(Energy, SceneKey) {
  const std::string base = R"(
materials: [{name: m, density: 1000.0}]
contact: {law: linear_spring_dashpot, k_n: 1.0e4, e_n: 0.9}
particles: [{position: [0, 0, 0], velocity: [0, 0, 0], radius: 0.01, material: m}]
integrator: velocity_verlet
time_step: {value: 1.0e-5}
end_time: 1.0e-3
)";
  EXPECT_FALSE(parse_scene(base, "s.yaml").energy);
  EXPECT_TRUE(parse_scene(base + "energy: true\n", "s.yaml").energy);
  const auto error_of = [](const std::string& text) {
    try {
      parse_scene(text, "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(base + "energy: yes please\n").find("energy: must be true or false"),
            std::string::npos);
  EXPECT_NE(error_of(base + "energy: true\ngas: {density: 1.2, viscosity: 1.8e-5, velocity: [0, 0, "
                            "0], drag: schiller_naumann}\n")
                .find("energy: the energy balance does not include the work of a gas"),
            std::string::npos);
}

// event_rk4 carries a tangential history in its RK4 stages (doc/physics.md section 3), where the
// accounting sees none of it: that pair is refused rather than balanced wrongly.
TEST(Energy, RefusedWithEventRk4AndATangentialHistory) {
  const std::string scene = R"(
materials: [{name: m, density: 1000.0}]
contact:
  law: linear_spring_dashpot
  k_n: 1.0e4
  e_n: 0.9
  tangential: {law: linear, k_t_ratio: 1.0, friction: 0.3}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]
particles: [{position: [0, 0, 0.02], velocity: [0.1, 0, 0], radius: 0.01, material: m}]
integrator: event_rk4
time_step: {value: 1.0e-5}
end_time: 1.0e-3
)";
  EXPECT_NO_THROW((void)compose(parse_scene(scene, "s.yaml")));
  try {
    (void)compose(parse_scene(scene + "energy: true\n", "s.yaml"));
    ADD_FAILURE() << "energy: true with event_rk4 and friction was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("energy: the energy balance does not follow event_rk4"),
              std::string::npos)
        << e.what();
  }
}
