// Composition and the step loop: what a scene declares is what is built; pair forces obey
// Newton's third law; a run that goes unstable stops with a message that says why.
#include "harness/sums.hpp"
#include "io/scene_yaml.hpp"
#include "scene/contact_models.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <string>
#include <vector>

using namespace vdem;

namespace {

const std::string kBounce = test::ball_in_box_yaml("5.0e6");

// Two spheres flying at each other without gravity or walls.
const char* kPair = R"(materials: [{name: m, density: 2500}]
contact: {k_n: 1.0e4, e_n: 0.7}
particles:
  - {position: [0, 0, 0], velocity: [1, 0.2, 0], radius: 0.01, material: m}
  - {position: [0.05, 0.003, 0], velocity: [-0.5, 0, 0.1], radius: 0.015, material: m}
integrator: symplectic_euler
time_step: {fraction_of_collision_time: 0.01}
end_time: 0.1
)";

using verification::momentum;

} // namespace

TEST(Compose, OneParticleSceneBuildsNoPairLoop) {
  const Simulation sim = compose(parse_scene(kBounce, "bounce"));
  ASSERT_TRUE(std::holds_alternative<Engine<VelocityVerlet>>(sim));
  const ForceField& f = std::get<Engine<VelocityVerlet>>(sim).forces();
  EXPECT_EQ(f.search(), nullptr);
  EXPECT_TRUE(f.per_particle());
  EXPECT_NE(dynamic_cast<const ContactForces<LsdModel>*>(&f), nullptr);
  EXPECT_FALSE(f.has_history()); // frictionless: no contact history at all
  EXPECT_FALSE(f.exerts_torque());
  EXPECT_FALSE(std::get<Engine<VelocityVerlet>>(sim).particles().rotates());
}

TEST(Compose, TwoParticleSceneBuildsThePairLoop) {
  const Simulation sim = compose(parse_scene(kPair, "pair"));
  ASSERT_TRUE(std::holds_alternative<Engine<SymplecticEuler>>(sim));
  const ForceField& f = std::get<Engine<SymplecticEuler>>(sim).forces();
  ASSERT_NE(f.search(), nullptr);
  EXPECT_EQ(f.search()->method(), NeighborMethod::VerletList);
  EXPECT_FALSE(f.per_particle());
}

TEST(Compose, HertzSceneGetsTheHertzContactLoop) {
  Scene s = parse_scene(kBounce, "bounce");
  s.contact.law = NormalLaw::Hertz;
  s.materials[0].youngs_modulus = 1e7;
  s.materials[0].poisson_ratio = 0.3;
  const Simulation sim = compose(s);
  EXPECT_NE(dynamic_cast<const ContactForces<HertzModel>*>(
                &std::get<Engine<VelocityVerlet>>(sim).forces()),
            nullptr);
}

TEST(Compose, ThreadCountIsTheScenesAndLeaksIntoNoOtherRun) {
  // The engine passes its count to every loop; nothing sets OpenMP's process-wide default, so
  // a scene without `threads:` gets the default whatever ran before it.
  Scene s = parse_scene(kPair, "pair");
  const int default_threads = resolve_threads(s);
#ifdef _OPENMP
  const int openmp_default = omp_get_max_threads();
#endif
  s.threads = 3;
  Simulation three = compose(s);
  std::visit(
      [](auto& e) {
        EXPECT_EQ(e.threads(), 3);
        e.run(0.001);
      },
      three);
  s.threads = 0;
  Simulation unset = compose(s);
  std::visit([&](auto& e) { EXPECT_EQ(e.threads(), default_threads); }, unset);
#ifdef _OPENMP
  EXPECT_EQ(omp_get_max_threads(), openmp_default);
#endif
}

TEST(Compose, DefaultIsOneThreadUnlessOmpNumThreadsAsks) {
  // A default must not assume an idle machine (tools/bench/threads_under_load.py): one thread,
  // unless the scene or OMP_NUM_THREADS asks for more.
  Scene s = parse_scene(kPair, "pair");
  const char* saved = std::getenv("OMP_NUM_THREADS");
  const std::string keep = saved ? saved : "";
  unsetenv("OMP_NUM_THREADS");
  EXPECT_EQ(resolve_threads(s), 1);
#ifdef _OPENMP
  setenv("OMP_NUM_THREADS", "2", 1);
  EXPECT_EQ(resolve_threads(s), omp_get_max_threads()); // OpenMP's count, read at its start
#endif
  s.threads = 2;
  EXPECT_EQ(resolve_threads(s), 2);
  if (saved)
    setenv("OMP_NUM_THREADS", keep.c_str(), 1);
  else
    unsetenv("OMP_NUM_THREADS");
}

TEST(PairContact, NewtonsThirdLawAndMomentumToRoundOff) {
  Simulation sim = compose(parse_scene(kPair, "pair"));
  std::visit(
      [](auto& e) {
        const Vec3 p0 = momentum(e.particles());
        bool touched = false;
        e.run(0.1, [&](const auto& en) {
          const Particles& p = en.particles();
          if (p.contacts[0] > 0) {
            touched = true;
            // Force computed once and applied to both: the sum is exactly zero.
            EXPECT_EQ((p.force[0] + p.force[1]).norm(), 0.0);
          }
          return true;
        });
        EXPECT_TRUE(touched);
        EXPECT_LT((momentum(e.particles()) - p0).norm(), 1e-15 * p0.norm() * 1e3);
        // They collided and separated: the relative velocity along x has reversed.
        EXPECT_GT(e.particles().velocity[1].x(), e.particles().velocity[0].x());
      },
      sim);
}

TEST(Instability, ParticlePassingThroughTheFloorStopsTheRun) {
  // tests/data/tunnelling.yaml: 1.5 radii per step against a soft floor.
  const Scene s = load_scene(VDEM_DATA_ROOT "/tests/data/tunnelling.yaml");
  Simulation sim = compose(s);
  try {
    std::visit([](auto& e) { e.run(1.0); }, sim);
    FAIL() << "no instability reported";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("1.48 radii in one step"), std::string::npos) << e.what();
  }
}

TEST(Instability, CentreThroughAWallStopsTheRun) {
  // A very soft floor (k_n = 1 N/m) and small steps: nothing moves far in a step, but the
  // particle sinks metres into the floor; the run must stop when its centre crosses the wall.
  Scene s = parse_scene(kBounce, "bounce");
  s.contact.k_n = s.contact.k_n_wall = 1.0;
  s.time_step = {TimeStepSpec::Kind::Value, 1e-3};
  Simulation sim = compose(s);
  try {
    std::visit([](auto& e) { e.run(5.0); }, sim);
    FAIL() << "no instability reported";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("crossed a wall"), std::string::npos) << e.what();
  }
}

TEST(StabilityCheck, RefusesAStepAboveTheLimitAndNamesTheStepNeeded) {
  Scene s = parse_scene(kBounce, "bounce");
  s.time_step.value = 1e-3; // omega0 dt = sqrt(5e6 / 10.9) 1e-3 = 0.68 ... below 1.93: fine
  EXPECT_NO_THROW(compose(s));
  s.time_step.value = 3e-3; // omega0 dt = 2.03 > 1.93
  try {
    compose(s);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("limit 1.934"), std::string::npos) << msg;
    EXPECT_NE(msg.find("must be below 0.00285"), std::string::npos) << msg;
  }
  s.stability_check = Scene::StabilityPolicy::Warn;
  EXPECT_EQ(stability_problems(s).size(), 1u);
  EXPECT_NO_THROW(compose(s));
}

TEST(Instability, EnergyBlowUpStopsTheRun) {
  // MFIX's Adams-Bashforth on an undamped contact at omega0 dt = 0.4 pi grows by ~30 % per step
  // (doc/physics.md section 4). Released just above the floor, the energy passes the bound long
  // before the overlap reaches the radius.
  Scene s = parse_scene(kBounce, "bounce");
  s.particles[0].position.z() = 0.1001;
  s.contact.e_n = s.contact.e_n_wall = 1.0;
  s.integrator = IntegratorKind::AdamsBashforthMfix;
  s.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime, 0.4};
  s.stability_check = Scene::StabilityPolicy::Off; // the check before the run would refuse it
  Simulation sim = compose(s);
  try {
    std::visit([](auto& e) { e.run(10.0); }, sim);
    FAIL() << "no instability reported";
  } catch (const InstabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("energy blow-up"), std::string::npos) << e.what();
  }
}

TEST(Engine, StableBounceRunsToTheEnd) {
  Simulation sim = compose(parse_scene(kBounce, "bounce"));
  std::visit(
      [](auto& e) {
        e.run(1.0);
        EXPECT_EQ(e.steps(), 100000);
        EXPECT_NEAR(e.time(), 1.0, 1e-12);
      },
      sim);
}

TEST(EventRk4, PairCollisionRestitutionAtACoarseStep) {
  // The event-locating integrator on a particle pair (a Verlet list finds the contact about to
  // begin): at only ~50 steps per contact the restitution is right to 1e-6 (measured 1.1e-7: RK4
  // truncation at pi/50 per step), where velocity
  // Verlet needs t_c/2000 for 1e-4 (HEADON).
  Scene s = parse_scene(kPair, "pair");
  s.particles[1].position = Vec3(0.03, 0.0, 0.0); // head-on along x
  s.particles[0].velocity = Vec3(1.0, 0.0, 0.0);
  s.particles[1].velocity = Vec3(-1.0, 0.0, 0.0);
  s.particles[1].radius = s.particles[0].radius;
  s.integrator = IntegratorKind::EventRk4;
  s.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime, 0.02};
  Simulation sim = compose(s);
  std::visit(
      [&](auto& e) {
        e.run(0.1);
        const Particles& p = e.particles();
        const double m = p.mass[0];
        const double e_exact =
            restitution_from_damping(damping_from_restitution(0.7, m / 2, 1e4), m / 2, 1e4);
        const double e_out = (p.velocity[1].x() - p.velocity[0].x()) / 2.0;
        EXPECT_NEAR(e_out, e_exact, 1e-6);
        EXPECT_NEAR(e_exact, 0.7, 1e-12);
      },
      sim);
}

namespace {
// Three spheres in a box, each in its own lane, hitting the floor and the walls, never each other.
const std::string kApart = test::three_lanes_yaml();
} // namespace

TEST(FusedPass, SameNumbersAsTheStagedLoopForEveryStagedIntegrator) {
  // Without pair contacts the engine takes each step particle by particle, skipping the walls
  // of a particle that cannot reach them; with a neighbour search it runs the integrator's
  // stages over all particles and tests wall candidates. Same operations in the same order,
  // so the trajectories must agree to the last bit.
  for (IntegratorKind k : {IntegratorKind::SymplecticEuler, IntegratorKind::VelocityVerlet,
                           IntegratorKind::AdamsBashforthMfix}) {
    SCOPED_TRACE(static_cast<int>(k));
    const test::FusedAndStaged runs =
        test::run_fused_and_staged(parse_scene(kApart, "apart"), k, 1.0);
    const std::vector<Particles>& end = runs.end;
    EXPECT_GT(runs.wall_contacts, 1000) << "the particles must hit walls for this to test anything";
    for (std::size_t i = 0; i < end[0].size(); ++i) {
      EXPECT_EQ(end[0].position[i], end[1].position[i]) << "particle " << i;
      EXPECT_EQ(end[0].velocity[i], end[1].velocity[i]) << "particle " << i;
      EXPECT_EQ(end[0].acceleration[i], end[1].acceleration[i]);
    }
  }
}

TEST(Instability, NonFiniteVelocityStopsTheRunOnEitherPath) {
  for (NeighborMethod m : {NeighborMethod::None, NeighborMethod::VerletList}) {
    Scene s = parse_scene(kApart, "apart");
    s.neighbor_search.method = m;
    s.particles[1].velocity.y() = std::numeric_limits<double>::quiet_NaN(); // a bad state
    Simulation sim = compose(s);
    try {
      std::visit([](auto& e) { e.run(1.0); }, sim);
      FAIL() << "no instability reported";
    } catch (const InstabilityError& e) {
      EXPECT_NE(std::string(e.what()).find("particle 1 has a non-finite position or velocity"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("step 1,"), std::string::npos) << e.what();
    }
  }
}

TEST(FusedPass, TwoThreadsGiveTheSameNumbersAsOne) {
  // Above kParallelMinParticles the fused pass runs on the engine's threads; each particle's
  // step depends on its own state only, so the run must not change by a bit.
  Scene s = parse_scene(kApart, "apart");
  s.neighbor_search.method = NeighborMethod::None;
  const ParticleSpec base = s.particles[0];
  s.particles.clear();
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 12; ++k) { // 4800 particles
        ParticleSpec p = base;
        p.radius = 0.02;
        p.position = Vec3(0.1 + 0.14 * i, 0.1 + 0.14 * j, 0.05 + 0.07 * k);
        p.velocity = Vec3(0.5 * ((i + k) % 5 - 2), 0.3 * ((j + 2 * k) % 3 - 1), -0.2 * (k % 4));
        s.particles.push_back(p);
      }
  ASSERT_GE(s.particles.size(), kParallelMinParticles);
  std::vector<Particles> end;
  long wall_contacts = 0;
  for (int threads : {1, 2}) {
    s.threads = threads;
    Simulation sim = compose(s);
    std::visit(
        [&](auto& e) {
          e.run(0.2, [&](const auto& en) {
            for (int c : en.particles().contacts)
              wall_contacts += c;
            return true;
          });
          end.push_back(e.particles());
        },
        sim);
  }
  EXPECT_GT(wall_contacts, 1000);
  for (std::size_t i = 0; i < end[0].size(); ++i) {
    ASSERT_EQ(end[0].position[i], end[1].position[i]) << "particle " << i;
    ASSERT_EQ(end[0].velocity[i], end[1].velocity[i]) << "particle " << i;
  }
}

// End time: a run ends at the first step at or past end_time (to a relative 1e-9), never short
// of it and past it by less than a step; a multiple of dt up to rounding takes exactly that many.
TEST(EndTime, StepCountIsTheFirstStepAtOrPast) {
  for (const double dt : {7.3e-6, 3e-5, 1e-5, 1e-3, 0.1 / 3.0, 0.1}) {
    for (const long n : {1L, 2L, 3L, 7L, 10L, 1000L, 3000L, 20000L, 410959L, 10000000L}) {
      const double exact = static_cast<double>(n) * dt;
      EXPECT_EQ(steps_to_reach(0.0, exact, dt), n) << n << " * " << dt;
      EXPECT_EQ(steps_to_reach(0.0, exact * (1 + 1e-12), dt), n) << n << " * " << dt;
      EXPECT_EQ(steps_to_reach(0.0, exact * (1 - 1e-12), dt), n) << n << " * " << dt;
      // Anything further past n * dt than rounding needs one step more.
      EXPECT_EQ(steps_to_reach(0.0, exact + 0.3 * dt, dt), n + 1) << n << " * " << dt;
      EXPECT_EQ(steps_to_reach(0.0, exact + 0.7 * dt, dt), n + 1) << n << " * " << dt;
      // From a later origin (a second run continuing the first).
      EXPECT_EQ(steps_to_reach(1.0, 1.0 + exact, dt), n) << n << " * " << dt;
    }
  }
  EXPECT_EQ(steps_to_reach(0.0, 0.0, 1e-3), 0);
  EXPECT_EQ(steps_to_reach(1.0, 0.5, 1e-3), 0);
}

TEST(EndTime, RunEndsAtTheFirstStepAtOrPastEndTime) {
  // end_time 3.0 with dt = 7.3e-6 s (410958.9 steps), and end times that are a third or a
  // tenth of a step past a multiple, which rounding to the nearest step used to stop short of.
  struct Case {
    double dt, end;
  };
  for (const Case c : {Case{7.3e-6, 3.0}, Case{3e-5, 0.1}, Case{1e-4, 0.10003}, Case{1e-4, 0.10001},
                       Case{1e-4, 0.10009}}) {
    Scene s = parse_scene(kBounce, "bounce");
    s.time_step.value = c.dt;
    Simulation sim = compose(s);
    std::visit(
        [&](auto& e) {
          long observed = 0;
          e.run(c.end, [&](const auto&) {
            ++observed;
            return true;
          });
          EXPECT_GE(e.time(), c.end) << c.dt << " to " << c.end;
          EXPECT_LT(e.time() - c.end, c.dt) << c.dt << " to " << c.end;
          EXPECT_EQ(observed, e.steps());
        },
        sim);
  }
  // A multiple of dt takes exactly that many steps, also when asked for as n * dt * (1 + 1e-12).
  for (const double factor : {1.0, 1 + 1e-12, 1 - 1e-12}) {
    Scene s = parse_scene(kBounce, "bounce");
    s.time_step.value = 1e-5;
    Simulation sim = compose(s);
    std::visit(
        [&](auto& e) {
          e.run(0.1 * factor);
          EXPECT_EQ(e.steps(), 10000);
          e.run(e.time() + 3000 * e.dt() * factor); // a second run continues from the first
          EXPECT_EQ(e.steps(), 13000);
        },
        sim);
  }
}
