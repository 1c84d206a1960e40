// Checkpoints and resumed runs (io/checkpoint.hpp, Engine::state / restore): a run stopped at a
// step drawn at random, checkpointed and resumed ends in the state of the uninterrupted run to
// the last bit, for every integrator, the fused one-particle pass and a many-particle bed on a
// Verlet list, and with contact history, rotation and Adams-Bashforth's previous rates; a
// checkpoint of another scene, format or kind of file is refused naming what differs.
// The seed of each draw is printed; VDEM_TEST_SEED=<seed> repeats a run.
#include "contact/contact_forces.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "io/checkpoint.hpp"
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

using namespace vdem;
namespace fs = std::filesystem;

namespace {

std::string temp_file(const std::string& name) {
  return test::temp_path("vdem_test_checkpoint", name);
}

// A seed from the environment (to repeat a run) or drawn afresh, printed either way.
unsigned test_seed(const std::string& what) {
  unsigned seed = std::random_device{}();
  if (const char* s = std::getenv("VDEM_TEST_SEED"))
    seed = static_cast<unsigned>(std::strtoul(s, nullptr, 10));
  std::cout << "[ seed     ] " << what << ": VDEM_TEST_SEED=" << seed << "\n";
  return seed;
}

long draw_step(unsigned seed, long last) {
  std::mt19937 rng(seed);
  return std::uniform_int_distribution<long>(1, last - 1)(rng);
}

// Bit for bit, not ==: +0 and -0 compare equal, and a NaN unequal to itself.
bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0);
}
void expect_same_state(const Particles& a, const Particles& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_TRUE(same_bits(a.position, b.position)) << what << ": positions differ";
  EXPECT_TRUE(same_bits(a.velocity, b.velocity)) << what << ": velocities differ";
  EXPECT_TRUE(same_bits(a.acceleration, b.acceleration)) << what << ": accelerations differ";
  EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity)) << what << ": spins differ";
  EXPECT_EQ(a.contacts, b.contacts) << what;
}

// Runs an engine to exactly `steps` steps from where it stands.
template <class E> void run_to(E& e, long steps) {
  e.run(1e300, [&](const auto& en) { return en.steps() < steps; });
}

// A bed of unequal spheres thrown about in a box under gravity: pair and wall contacts, and
// motion enough for the Verlet list to be rebuilt many times.
// periodic: the side walls replaced by periodic x and y, the tilted gravity driving the bed
// across the faces.
std::string bed_scene(const std::string& integrator, int n,
                      const std::string& contact = "{k_n: 200, e_n: 0.7}", bool periodic = false) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::pair<Vec3, double>> placed;
  std::string particles;
  // Periodic: the bed also drifts across the faces, 1 mm every 1000 steps or so, so particles
  // are wrapped all through the run, each at a rebuild.
  const Vec3 drift = periodic ? Vec3(0.8, 0.5, 0.0) : Vec3::Zero();
  while (static_cast<int>(placed.size()) < n) {
    const double r = 0.4e-3 + 0.4e-3 * u(rng);
    const Vec3 x(1e-3 + 8e-3 * u(rng), 1e-3 + 8e-3 * u(rng), 1e-3 + 8e-3 * u(rng));
    bool ok = true;
    for (const auto& [y, s] : placed)
      ok = ok && (x - y).norm() > 1.05 * (r + s);
    if (!ok)
      continue;
    placed.emplace_back(x, r);
    particles += fmt::format("  - {{position: [{:.17g}, {:.17g}, {:.17g}], velocity: [{:.17g}, "
                             "{:.17g}, {:.17g}], radius: {:.17g}, material: m}}\n",
                             x.x(), x.y(), x.z(), drift.x() + 0.3 * (u(rng) - 0.5),
                             drift.y() + 0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5), r);
  }
  return fmt::format(R"(gravity: [0.3, -0.2, -9.81]
materials: [{{name: m, density: 2500}}]
contact: {}
{}
neighbor_search: {{method: verlet_list}}
particles:
{}integrator: {}
time_step: {{fraction_of_collision_time: 0.02}}
end_time: 1.0
)",
                     contact,
                     periodic ? "walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}, {plane: "
                                "{point: [0, 0, 0.01], normal: [0, 0, -1]}}]\nperiodic: {x: [0, "
                                "0.01], y: [0, 0.01]}"
                              : "walls: [{box: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}}]",
                     particles, integrator);
}

std::string bounce_scene(const std::string& integrator) {
  return fmt::format(R"(gravity: [0, 0, -9.81]
materials: [{{name: m, density: 2600}}]
contact: {{k_n: 5.0e5, e_n: 0.9}}
walls: [{{box: {{min: [0, 0, 0], max: [1, 1, 1]}}}}]
particles: [{{position: [0.5, 0.5, 0.3], velocity: [0.1, 0, -1], radius: 0.1, material: m}}]
integrator: {}
time_step: {{fraction_of_collision_time: 0.01}}
end_time: 1.0
)",
                     integrator);
}

// Runs `scene` for `last` steps uninterrupted, and again stopped at a random step, checkpointed
// to an HDF5 file, composed afresh and resumed from it: the two must end in the same bits.
void expect_resume_is_bit_identical(const std::string& yaml, const std::string& name, long last,
                                    bool expect_contacts) {
  const Scene scene = parse_scene(yaml, name + ".yaml");
  Simulation whole = compose(scene);
  long contact_steps = 0;
  std::visit(
      [&](auto& e) {
        e.run(1e300, [&](const auto& en) {
          for (int c : en.particles().contacts)
            contact_steps += c;
          return en.steps() < last;
        });
      },
      whole);
  if (expect_contacts) {
    ASSERT_GT(contact_steps, 100) << name << ": the run must have contacts for this to test";
  }
  const long k = draw_step(test_seed(name), last);
  const std::string file = temp_file(name + ".h5");
  Simulation first = compose(scene);
  std::visit(
      [&](auto& e) {
        run_to(e, k);
        CheckpointData d{e.state(), {}, 0.0};
        write_checkpoint(file, scene, e.integrator_name(), e.time(), e.dt(), d);
      },
      first);
  Simulation resumed = compose(scene);
  std::visit(
      [&](auto& e) {
        CheckpointData d;
        d.engine = e.state();
        read_checkpoint(file, scene, e.integrator_name(), d);
        e.restore(d.engine);
        ASSERT_EQ(e.steps(), k);
        run_to(e, last);
        const auto& w = std::get<std::decay_t<decltype(e)>>(whole);
        // The resumed run rebuilt its list at the restored state, where the uninterrupted run
        // had the list of an earlier build: the rows differ, the forces must not.
        if (w.forces().search()) {
          EXPECT_GT(w.forces().search()->builds(), 5) << name << ": the list must be rebuilt";
        }
        EXPECT_EQ(e.steps(), w.steps());
        EXPECT_EQ(e.force_evaluations(), w.force_evaluations()) << name;
        expect_same_state(e.particles(), w.particles(), fmt::format("{} resumed at {}", name, k));
      },
      resumed);
}

const char* const kIntegrators[] = {"symplectic_euler", "velocity_verlet", "adams_bashforth_mfix",
                                    "event_rk4"};

} // namespace

TEST(Checkpoint, ResumedBounceIsBitIdenticalForEveryIntegrator) {
  // One particle on its floor: the fused per-particle pass with its wall clearances.
  for (const char* integ : kIntegrators)
    expect_resume_is_bit_identical(bounce_scene(integ), fmt::format("bounce_{}", integ), 8000,
                                   true);
}

TEST(Checkpoint, ResumedBedOnAVerletListIsBitIdenticalForEveryIntegrator) {
  // 40 spheres, pair and wall contacts, the Verlet list rebuilt at the restored state.
  for (const char* integ : kIntegrators)
    expect_resume_is_bit_identical(bed_scene(integ, 40), fmt::format("bed_{}", integ), 1500, true);
}

TEST(Checkpoint, FrictionalBedResumesBitIdenticallyWithItsHistoryAndSpins) {
  // The scene laws' own history: linear friction with rolling resistance (EPSD), and Mindlin,
  // whose tangential displacements and rolling springs, with the spins, must all come back.
  const std::string linear = "{k_n: 200, e_n: 0.7, tangential: {law: linear, k_t_ratio: 0.4, "
                             "damping: 0.5, friction: 0.5}, rolling: {law: epsd, friction: 0.1, "
                             "damping: 0.3}}";
  for (const char* integ : {"symplectic_euler", "velocity_verlet", "adams_bashforth_mfix"})
    expect_resume_is_bit_identical(bed_scene(integ, 40, linear),
                                   fmt::format("friction_bed_{}", integ), 1500, true);
}

// Moving walls stand where their motion has taken them at the restored time: a bed on a floor
// vibrating at Gamma = 3 (the floor at 40 Hz, 0.5 mm) under a lid of one triangle turning
// about the vertical resumes to the bit, for every integrator (event_rk4 poses the walls at each
// of its stages), its list rebuilt as the walls travel.
TEST(Checkpoint, ABedOnMovingWallsResumesBitIdentically) {
  const std::string walls =
      "walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1], motion: {amplitude: [0, 0, "
      "0.0005], frequency: 40}}}, {plane: {point: [0, 0, 0], normal: [1, 0, 0]}}, {plane: "
      "{point: [0.01, 0, 0], normal: [-1, 0, 0]}}, {plane: {point: [0, 0, 0], normal: [0, 1, "
      "0]}}, {plane: {point: [0, 0.01, 0], normal: [0, -1, 0]}}, {mesh: {vertices: [[0, 0, "
      "0.0099], [0.01, 0, 0.0099], [0, 0.01, 0.0099]], faces: [[0, 1, 2]], motion: "
      "{angular_velocity: [0, 0, 30], center: [0.005, 0.005, 0]}}}]";
  for (const char* integ : kIntegrators) {
    std::string yaml = bed_scene(integ, 40);
    const std::string box = "walls: [{box: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}}]";
    yaml.replace(yaml.find(box), box.size(), walls);
    expect_resume_is_bit_identical(yaml, fmt::format("moving_walls_{}", integ), 1500, true);
  }
}

// Periodic boundaries: positions are wrapped where the list is rebuilt, so a resumed run must
// rebuild the list the saved one had (at its build positions) to wrap at the same steps. For
// every integrator (event_rk4 wraps after its steps), frictionless and with friction's history
// across the faces; the particles stay within half a skin of the box throughout.
TEST(Checkpoint, PeriodicBedResumesBitIdentically) {
  const std::string linear = "{k_n: 200, e_n: 0.7, tangential: {law: linear, k_t_ratio: 0.4, "
                             "damping: 0.5, friction: 0.5}}";
  for (const char* integ : kIntegrators)
    for (const std::string& contact : {std::string("{k_n: 200, e_n: 0.7}"), linear}) {
      const std::string name = fmt::format("periodic_bed_{}_{}", integ, contact.size());
      const std::string yaml = bed_scene(integ, 40, contact, true);
      expect_resume_is_bit_identical(yaml, name, 1500, true);
      Simulation sim = compose(parse_scene(yaml, name + ".yaml"));
      std::visit(
          [&](auto& e) {
            const double skin = e.forces().search()->skin();
            double outside = 0.0; // farthest any centre stood outside [0, 0.01) along x, y
            int crossed = 0;
            e.run(1e300, [&](const auto& en) {
              for (const Vec3& x : en.particles().position)
                for (int a = 0; a < 2; ++a)
                  outside = std::max({outside, -x[a], x[a] - 0.01});
              return en.steps() < 3000;
            });
            for (const auto& im : e.particles().image)
              crossed += im[0] != 0 || im[1] != 0;
            EXPECT_LE(outside, 0.5 * skin) << name;
            EXPECT_GT(crossed, 0) << name << ": the bed must cross the faces";
          },
          sim);
    }
}

namespace {

// The test law of test_contact_history.cpp: a tangential spring on the accumulated sliding
// displacement, so a lost or misattached history changes the trajectory; it exerts torques.
struct HistorySpring {
  struct State {
    Vec3 xi = Vec3::Zero();
    double touched_for = 0.0; // a double field beside the Vec3, as friction states have
  };
  static constexpr bool has_state = true;
  static constexpr bool exerts_torque = true;
  double k_t = 100.0;
  template <bool kEnergies>
  void add(const ContactGeometry& g, double, State& s, double dt, ContactResult& out) const {
    const Vec3 vt = g.relative_velocity - g.relative_velocity.dot(g.normal) * g.normal;
    s.xi += vt * dt;
    s.xi -= s.xi.dot(g.normal) * g.normal;
    s.touched_for += dt;
    const Vec3 ft = -k_t * (1.0 + s.touched_for) * s.xi;
    out.force += ft;
    out.torque_i += (-g.lever_i * g.normal).cross(ft);
    out.torque_j += (g.lever_j * g.normal).cross(-ft);
  }
  double frequency_ratio(const PairProperties&) const { return 0.0; }
};
using HistoryModel = ContactModel<LinearSpringDashpot, HistorySpring>;

Engine<AdamsBashforthMfix> history_engine() {
  const Scene s = parse_scene(bed_scene("adams_bashforth_mfix", 120), "bed.yaml");
  Particles p = make_particles(s);
  p.enable_rotation();
  const HistoryModel model{LinearSpringDashpot::from_restitution(200.0, 0.7, EndOfContact::Pull),
                           HistorySpring{}};
  const double dt = 2e-6;
  auto forces = std::make_unique<ContactForces<HistoryModel>>(
      model, model, s.walls, s.gravity, make_neighbor_search(NeighborMethod::VerletList, 1e-4), 1,
      dt);
  return Engine<AdamsBashforthMfix>(std::move(p), std::move(forces), dt, EngineLimits{});
}

} // namespace

TEST(Checkpoint, ContactHistoryRotationAndAdamsBashforthRatesSurviveAResume) {
  const long last = 5000;
  Engine<AdamsBashforthMfix> whole = history_engine();
  const auto& f = dynamic_cast<const ContactForces<HistoryModel>&>(whole.forces());
  std::size_t touching = 0; // contact-steps carrying a history
  whole.run(1e300, [&](const auto& en) {
    touching += f.pair_history().active_contacts() + f.wall_history().active_contacts();
    return en.steps() < last;
  });
  ASSERT_GT(touching, 1000u) << "contacts must carry history for this to test";
  long k = draw_step(test_seed("history"), last);
  Engine<AdamsBashforthMfix> first = history_engine();
  run_to(first, k);
  // Stopped where some contact carries a history that is not zero and still touches at the
  // next step (the first such step from the one drawn; `ahead` runs one step in front), so that
  // losing it would show: a contact that has just begun has a zero history, and one that ends at
  // the next step never uses its history again (VDEM_TEST_SEED=2369472115 drew such a step).
  Engine<AdamsBashforthMfix> ahead = history_engine();
  run_to(ahead, k + 1);
  const auto carried = [&] {
    const std::vector<HistoryTable> now = first.state().contact_history;
    const std::vector<HistoryTable> next = ahead.state().contact_history;
    for (std::size_t t = 0; t < now.size(); ++t)
      for (std::size_t c = 0; c < now[t].keys.size(); ++c) {
        bool nonzero = false;
        for (std::size_t d = 0; d < now[t].doubles_per_state; ++d)
          nonzero = nonzero || now[t].states[c * now[t].doubles_per_state + d] != 0.0;
        for (std::size_t n = 0; nonzero && n < next[t].keys.size(); ++n)
          if (next[t].keys[n] == now[t].keys[c] && next[t].touching[n])
            return true;
      }
    return false;
  };
  while (!carried() && k < last - 2) {
    run_to(first, ++k);
    run_to(ahead, k + 1);
  }
  ASSERT_TRUE(carried());
  const EngineState state = first.state();
  ASSERT_EQ(state.contact_history.size(), 2u);
  ASSERT_EQ(state.contact_history[0].doubles_per_state, 4u); // Vec3 + double
  ASSERT_EQ(state.integrator.size(), 2u);
  EXPECT_FALSE(state.integrator[1].values.empty()) << "AB's previous angular accelerations";
  // Through the file: write, read into the state of a fresh engine, restore, run on.
  const std::string file = temp_file("history.h5");
  Scene none; // a scene built in code: no fingerprint of its own
  none.time_step.value = 2e-6;
  none.threads = 1;
  write_checkpoint(file, none, "adams_bashforth_mfix", first.time(), first.dt(), {state, {}, 0.0});
  Engine<AdamsBashforthMfix> resumed = history_engine();
  CheckpointData d;
  d.engine = resumed.state();
  read_checkpoint(file, none, "adams_bashforth_mfix", d);
  resumed.restore(d.engine);
  run_to(resumed, last);
  expect_same_state(resumed.particles(), whole.particles(), fmt::format("resumed at {}", k));
  // A resume that lost any part of the state ends elsewhere, so the comparison above can fail:
  // the contact histories, Adams-Bashforth's previous rates, the stored accelerations.
  const auto ends_elsewhere = [&](const char* what, auto&& lose) {
    Engine<AdamsBashforthMfix> forgetful = history_engine();
    EngineState lost = state;
    lose(lost);
    forgetful.restore(lost);
    run_to(forgetful, last);
    EXPECT_FALSE(same_bits(forgetful.particles().position, whole.particles().position))
        << "a resume without " << what << " ends in the same state";
  };
  ends_elsewhere("the contact histories", [](EngineState& s) {
    for (HistoryTable& t : s.contact_history)
      std::fill(t.states.begin(), t.states.end(), 0.0);
  });
  ends_elsewhere("the previous rates", [](EngineState& s) {
    for (NamedArray& a : s.integrator)
      a.values.clear(); // taken again from the current rates, as at a first step
  });
  ends_elsewhere("the accelerations", [](EngineState& s) {
    for (Vec3& a : s.particles.acceleration)
      a.setZero();
  });
}

namespace {

const std::string kSmall = test::ball_in_box_yaml("5.0e5");

std::string checkpoint_of(const std::string& yaml, const std::string& name) {
  const Scene s = parse_scene(yaml, "a.yaml");
  Simulation sim = compose(s);
  const std::string file = temp_file(name);
  std::visit(
      [&](auto& e) {
        run_to(e, 10);
        write_checkpoint(file, s, e.integrator_name(), e.time(), e.dt(), {e.state(), {}, 0.0});
      },
      sim);
  return file;
}

// The message read_checkpoint gives for `file` and the scene `yaml`; empty if accepted.
std::string refusal(const std::string& file, const std::string& yaml) {
  const Scene s = parse_scene(yaml, "b.yaml");
  Simulation sim = compose(s);
  try {
    std::visit(
        [&](auto& e) {
          CheckpointData d;
          d.engine = e.state();
          read_checkpoint(file, s, e.integrator_name(), d);
        },
        sim);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

} // namespace

TEST(Checkpoint, TheSameSceneWrittenOtherwiseIsAccepted) {
  const std::string file = checkpoint_of(kSmall, "same.h5");
  EXPECT_EQ(refusal(file, kSmall), "");
  // Comments, layout, key order and the spelling of numbers are not the scene's values; nor
  // are end_time and the outputs.
  const std::string other =
      "# a comment\n" +
      replaced(replaced(replaced(kSmall, "k_n: 5.0e5, e_n: 0.9", "e_n: 0.90, k_n: 500000"),
                        "end_time: 1.0", "end_time: 2.0"),
               "value: 1.0e-5", "value: 0.00001") +
      "outputs: {trajectory_csv: {file: x.csv, every_steps: 10}}\n";
  EXPECT_EQ(refusal(file, other), "");
}

TEST(Checkpoint, AnotherSceneIsRefusedNamingTheKeyThatDiffers) {
  const std::string file = checkpoint_of(kSmall, "other.h5");
  EXPECT_EQ(refusal(file, replaced(kSmall, "k_n: 5.0e5", "k_n: 5.0e6")),
            fmt::format("{}: scene_fingerprint: written for another scene (a.yaml): its "
                        "'contact' differs in b.yaml",
                        file));
  EXPECT_NE(refusal(file, replaced(kSmall, "0.5, 0.5, 0.5", "0.5, 0.5, 0.6"))
                .find("its 'particles' differs"),
            std::string::npos);
  EXPECT_NE(refusal(file, replaced(kSmall, "value: 1.0e-5", "value: 2.0e-5"))
                .find("its 'time_step' differs"),
            std::string::npos);
  EXPECT_NE(refusal(file, replaced(kSmall, "velocity_verlet", "symplectic_euler"))
                .find("integrator: written by a run with integrator velocity_verlet, the scene "
                      "has symplectic_euler"),
            std::string::npos);
}

TEST(Checkpoint, OtherFilesAndFormatsAreRefused) {
  const std::string text = temp_file("not_hdf5.h5");
  std::ofstream(text) << "time,id\n";
  EXPECT_EQ(refusal(text, kSmall),
            text + ": (file): is not an HDF5 file, so not a vdem checkpoint");
  EXPECT_EQ(refusal(temp_file("absent.h5"), kSmall),
            temp_file("absent.h5") + ": (file): does not exist");
  // An HDF5 file of another program.
  const std::string foreign = temp_file("foreign.h5");
  H5::H5File(foreign, H5F_ACC_TRUNC).close();
  EXPECT_NE(refusal(foreign, kSmall).find("format: not a vdem checkpoint"), std::string::npos);
  // A later format version.
  const std::string later = checkpoint_of(kSmall, "later.h5");
  {
    H5::H5File f(later, H5F_ACC_RDWR);
    const int v = kCheckpointFormatVersion + 1;
    f.openAttribute("format_version").write(H5::PredType::NATIVE_INT, &v);
  }
  EXPECT_EQ(refusal(later, kSmall),
            fmt::format("{}: format_version: checkpoint format {}, this vdem reads format {}",
                        later, kCheckpointFormatVersion + 1, kCheckpointFormatVersion));
}

TEST(Checkpoint, WrittenWholeOrNotAtAll) {
  // No temporary is left beside a written checkpoint, and a checkpoint that cannot be written
  // (its folder is a file) is an error naming it, leaving nothing under its name.
  const std::string file = checkpoint_of(kSmall, "whole.h5");
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file + ".part"));
  const Scene s = parse_scene(kSmall, "a.yaml");
  Simulation sim = compose(s);
  const std::string bad = file + "/inside.h5";
  std::visit(
      [&](auto& e) {
        try {
          write_checkpoint(bad, s, e.integrator_name(), e.time(), e.dt(), {e.state(), {}, 0.0});
          ADD_FAILURE() << "expected an error";
        } catch (const std::runtime_error& err) {
          EXPECT_EQ(std::string(err.what()).rfind(bad + ": cannot be created for writing", 0), 0u)
              << err.what();
        }
      },
      sim);
  EXPECT_FALSE(fs::exists(bad));
}
