// Contact history that persists: keyed by particle ids, carried across every rebuild and
// renumbering of the lists, created when a contact starts and dropped when it ends. Tested with
// a tangential spring whose force depends on the whole history of its contact (a test law: a
// linear spring on the accumulated tangential displacement, no Coulomb limit), so that losing
// or misattaching a history changes the trajectory.
#include "contact/contact_forces.hpp"
#include "contact/contact_history.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "scene/properties.hpp"
#include "simulation/engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

using namespace vdem;

namespace {

// The tangential displacement xi accumulates the sliding velocity, kept in the tangent plane;
// the force -k_t xi acts at the contact point, so it exerts torques on both bodies.
struct TestTangentialSpring {
  struct State {
    Vec3 xi = Vec3::Zero();
  };
  static constexpr bool has_state = true;
  static constexpr bool exerts_torque = true;
  double k_t = 0.0;
  template <bool kEnergies>
  void add(const ContactGeometry& g, double, State& s, double dt, ContactResult& out) const {
    const Vec3 vt = g.relative_velocity - g.relative_velocity.dot(g.normal) * g.normal;
    s.xi += vt * dt;
    s.xi -= s.xi.dot(g.normal) * g.normal;
    const Vec3 ft = -k_t * s.xi;
    out.force += ft;
    out.torque_i += (-g.lever_i * g.normal).cross(ft);
    out.torque_j += (g.lever_j * g.normal).cross(-ft);
  }
  double frequency_ratio(const PairProperties&) const { return 0.0; }
};
static_assert(TangentialContactLaw<TestTangentialSpring>);

using SpringModel = ContactModel<LinearSpringDashpot, TestTangentialSpring>;

// A dense gas of unequal spheres in a box under gravity: many pair and wall contacts, each
// lasting many steps, while the particles move far enough for the lists to be rebuilt.
Particles gas(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  while (static_cast<int>(p.size()) < n) {
    const double r = 0.4e-3 + 0.4e-3 * u(rng);
    const Vec3 x(1e-3 + 8e-3 * u(rng), 1e-3 + 8e-3 * u(rng), 1e-3 + 8e-3 * u(rng));
    bool ok = true;
    for (std::size_t j = 0; j < p.size() && ok; ++j)
      ok = (x - p.position[j]).norm() > 1.05 * (r + p.radius[j]);
    if (ok)
      p.add(x, 0.3 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5), r, 2500.0, 0,
            static_cast<int>(p.size()));
  }
  return p;
}

template <class Model> struct RunResult {
  Particles end;
  long rebuilds = 0;
  std::size_t history_entries_touching = 0;
};

template <class Model>
RunResult<Model> run(const Model& model, NeighborMethod method, double skin, long steps) {
  Particles p = gas(120, 5);
  if (Model::exerts_torque)
    p.enable_rotation();
  std::vector<PlaneWall> walls;
  for (const PlaneWall& w : make_box(Vec3::Zero(), Vec3::Constant(0.01)))
    walls.push_back(w);
  const double dt = 2e-6;
  auto forces = std::make_unique<ContactForces<Model>>(model, model, walls, Vec3(0, 0, -9.81),
                                                       make_neighbor_search(method, skin), 1, dt);
  const ContactForces<Model>* f = forces.get();
  Engine<VelocityVerlet> e(std::move(p), std::move(forces), dt, EngineLimits{});
  std::size_t touching = 0;
  e.run(steps * dt * (1 + 1e-12), [&](const auto&) {
    if constexpr (Model::has_state)
      touching += f->pair_history().active_contacts() + f->wall_history().active_contacts();
    return true;
  });
  return {e.particles(), f->search()->builds(), touching};
}

const SpringModel kSpring{LinearSpringDashpot::from_restitution(200.0, 0.7, EndOfContact::Pull),
                          TestTangentialSpring{100.0}};

} // namespace

TEST(ContactHistory, RebindCarriesStatesByKeyWhateverTheOrder) {
  struct S {
    double value = 0.0;
  };
  ContactHistory<S> h;
  // Three entries: pairs (ids) (1,2), (1,5), (3,4).
  const std::vector<std::uint64_t> before{pair_contact_key(1, 2), pair_contact_key(5, 1),
                                          pair_contact_key(3, 4)};
  h.rebind(3, [&](std::size_t k) { return before[k]; });
  h.begin(0).value = 12.0;
  h.begin(1).value = 15.0;
  h.begin(2).value = 34.0;
  h.end(2); // contact (3,4) has ended: its state must not come back
  // A rebuilt list, other order, one new candidate, one gone.
  const std::vector<std::uint64_t> after{pair_contact_key(4, 3), pair_contact_key(2, 9),
                                         pair_contact_key(1, 5), pair_contact_key(2, 1)};
  h.rebind(4, [&](std::size_t k) { return after[k]; });
  EXPECT_FALSE(h.touching(0));
  EXPECT_EQ(h.state(0).value, 0.0);
  EXPECT_FALSE(h.touching(1));
  EXPECT_TRUE(h.touching(2));
  EXPECT_EQ(h.state(2).value, 15.0);
  EXPECT_TRUE(h.touching(3));
  EXPECT_EQ(h.state(3).value, 12.0);
  EXPECT_EQ(h.active_contacts(), 2u);
  // A contact that starts afresh starts from State{}; one that goes on keeps its state.
  EXPECT_EQ(h.begin(0).value, 0.0);
  EXPECT_EQ(h.begin(3).value, 12.0);
  // Wall keys: the particle's id and the wall's index, distinct from pair keys' order.
  EXPECT_NE(wall_contact_key(1, 2), wall_contact_key(2, 1));
  EXPECT_EQ(pair_contact_key(7, 3), pair_contact_key(3, 7));
}

TEST(ContactHistory, RebuildingEveryStepGivesTheTrajectoryOfNeverRebuilding) {
  // The cell list rebuilds its list (and renumbers its entries) at every step; a Verlet list
  // with a skin larger than the box is built once. With the history keyed by ids, both carry
  // every contact's spring the same way, and the trajectories agree to the last bit.
  const long steps = 4000;
  const RunResult<SpringModel> every = run(kSpring, NeighborMethod::CellList, 0.0, steps);
  const RunResult<SpringModel> never = run(kSpring, NeighborMethod::VerletList, 1.0, steps);
  EXPECT_EQ(every.rebuilds, steps + 1);
  EXPECT_EQ(never.rebuilds, 1);
  // Contact-steps summed over the run: this gas's trajectory depends on the compiler's
  // rounding (the two searches agree bit for bit within one build), g++ 12 gives more than
  // 10,000, clang 14 (the sanitize preset) 9,357; 5,000 still asks for contacts that last over
  // many rebuilds (1.25 touching pairs or walls at every step on average).
  EXPECT_GT(every.history_entries_touching, 5000u) << "contacts must last for this to test";
  ASSERT_EQ(every.end.size(), never.end.size());
  for (std::size_t i = 0; i < every.end.size(); ++i) {
    ASSERT_EQ(every.end.position[i], never.end.position[i]) << "particle " << i;
    ASSERT_EQ(every.end.velocity[i], never.end.velocity[i]) << "particle " << i;
    ASSERT_EQ(every.end.angular_velocity[i], never.end.angular_velocity[i]) << "particle " << i;
  }
  // The springs matter: without them the run ends elsewhere, so the comparison above would see
  // a lost or misattached history.
  const RunResult<ContactModel<LinearSpringDashpot>> frictionless = run(
      ContactModel<LinearSpringDashpot>{kSpring.normal}, NeighborMethod::VerletList, 1.0, steps);
  double differs = 0.0;
  for (std::size_t i = 0; i < every.end.size(); ++i)
    differs = std::max(differs, (every.end.position[i] - frictionless.end.position[i]).norm());
  EXPECT_GT(differs, 1e-6);
}

TEST(ContactHistory, TorquesConserveAngularMomentumOfAnObliquePairImpact) {
  // Two unequal spheres meet off-centre without gravity or walls: the spring's force acts at one
  // contact point on both, so linear and angular momentum (orbital + spin, about the origin)
  // are conserved to round-off by symplectic Euler (its kick and drift keep x x v exact).
  Particles p;
  p.add(Vec3(0, 0, 0), Vec3(0.5, 0, 0), 1e-3, 2500.0, 0, 0);
  p.add(Vec3(2.5e-3, 0.9e-3, 0.2e-3), Vec3(-0.3, 0, 0), 1.5e-3, 4000.0, 0, 1);
  p.enable_rotation();
  const double dt = 1e-7;
  auto forces = std::make_unique<ContactForces<SpringModel>>(
      kSpring, kSpring, std::vector<PlaneWall>{}, Vec3::Zero(),
      make_neighbor_search(NeighborMethod::AllPairs, 0.0), 1, dt);
  Engine<SymplecticEuler> e(std::move(p), std::move(forces), dt, EngineLimits{});
  double scale = 0.0; // the size of the terms summed, for round-off
  const auto momenta = [&](const Particles& q) {
    Vec3 lin = Vec3::Zero(), ang = Vec3::Zero();
    for (std::size_t i = 0; i < q.size(); ++i) {
      lin += q.mass[i] * q.velocity[i];
      const Vec3 orbit = q.mass[i] * q.position[i].cross(q.velocity[i]);
      const Vec3 spin = q.angular_velocity[i] / q.inv_inertia[i];
      ang += orbit + spin;
      scale = std::max({scale, orbit.norm(), spin.norm()});
    }
    return std::pair{lin, ang};
  };
  const auto [lin0, ang0] = momenta(e.particles());
  long touching_steps = 0;
  const long steps = 20000; // the contact takes about 7000 (t_c = pi sqrt(m* / k) = 0.7 ms)
  e.run(steps * dt * (1 + 1e-12), [&](const auto& en) {
    touching_steps += en.particles().contacts[0];
    return true;
  });
  const auto [lin1, ang1] = momenta(e.particles());
  ASSERT_GT(touching_steps, 1000);
  ASSERT_EQ(e.particles().contacts[0], 0) << "the contact must have ended";
  EXPECT_GT(e.particles().angular_velocity[0].norm(), 1.0) << "the contact must spin them";
  // Round-off: a few units in the last place of the largest term, per step.
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_LT((lin1 - lin0).norm(), 4 * eps * steps * lin0.norm());
  EXPECT_LT((ang1 - ang0).norm(), 4 * eps * steps * scale);
}
