// Friction and rotation (contact/tangential.hpp): the conventions of the tangential laws, each
// tested so that the alternative choice fails (the cap on spring + dashpot, the history rotated
// into the new tangent plane at its length, the Coulomb bound with a pulling dashpot, the lever
// arm), and the dynamics they give against closed forms of rigid-body mechanics: slip then roll
// (MFIX DEM04), sliding-throughout oblique impacts, rolling without slip, the conservation of
// momentum and angular momentum, energy that never grows, walls as infinitely heavy spheres, and
// the three neighbour searches giving the same trajectory to the last bit.
#include "analytic/oblique_impact.hpp"
#include "base/errors.hpp"
#include "contact/tangential.hpp"
#include "io/scene_yaml.hpp"
#include "scene/contact_models.hpp"
#include "scene/properties.hpp"
#include "scene/stability.hpp"
#include "simulation/simulation.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

using namespace vdem;

namespace {

constexpr double kPi = std::numbers::pi;

PairProperties wall_pair(double m, double r) {
  return {m, r, 0, 0};
}

// A contact of a sphere of mass m, radius r on a wall of normal n at overlap delta, with the
// given relative velocity at the contact point.
ContactGeometry wall_contact(const Vec3& n, double delta, const Vec3& v, double m, double r) {
  ContactGeometry g;
  g.normal = n;
  g.overlap = delta;
  g.relative_velocity = v;
  g.lever_i = r - 0.5 * delta;
  g.pair = wall_pair(m, r);
  return g;
}

// The end state of a run of a scene, and the integrals an observer took along it.
struct Outcome {
  Particles p;
  double time = 0.0;                             // s, where the run ended
  double tangential_impulse_of_attraction = 0.0; // |sum of min(F_n, 0) dt|, on particle 0
  double normal_impulse = 0.0;                   // sum of F_n dt on particle 0
};

// Runs the scene to end_time; `n` is the wall normal for the impulse sums (zero: none).
Outcome run_scene(const Scene& s, const Vec3& n = Vec3::Zero()) {
  Simulation sim = compose(s);
  Outcome o;
  std::visit(
      [&](auto& e) {
        e.run(s.end_time, [&](const auto& eng) {
          if (n != Vec3::Zero()) {
            const double fn = eng.particles().force[0].dot(n);
            o.normal_impulse += fn * eng.dt();
            o.tangential_impulse_of_attraction += std::min(fn, 0.0) * eng.dt();
          }
          return true;
        });
        o.p = e.particles();
        o.time = e.time();
      },
      sim);
  o.tangential_impulse_of_attraction = std::abs(o.tangential_impulse_of_attraction);
  return o;
}

double rotational_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * p.angular_velocity[i].squaredNorm() / p.inv_inertia[i];
  return e;
}
double translational_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
  return e;
}

// A unit vector orthogonal to n.
Vec3 tangent_of(const Vec3& n) {
  return n.unitOrthogonal();
}

// One sphere and one wall through the origin with normal n, gravity g along -n (or none), and a
// linear or Mindlin friction law.
Scene sphere_on_wall(const Vec3& n, double g, const std::string& law, double mu, double e_n,
                     EndOfContact end) {
  Scene s;
  s.source = "test";
  s.gravity = -g * n;
  s.materials = {{"glass", 2500.0, 7.0e10, 0.25, std::nullopt, std::nullopt}};
  s.walls = {{Vec3::Zero(), n, "floor"}};
  s.contact.e_n = e_n;
  s.contact.end_of_contact = end;
  s.contact.tangential.friction = mu;
  if (law == "mindlin") {
    s.contact.law = NormalLaw::Hertz;
    s.contact.tangential.law = TangentialLaw::Mindlin;
  } else {
    s.contact.k_n = 1e5;
    s.contact.tangential.law = TangentialLaw::Linear;
    s.contact.tangential.k_t_ratio = 2.0 / 7.0;
  }
  s.integrator = IntegratorKind::VelocityVerlet;
  s.allow_initial_overlap = true;
  s.threads = 1;
  return s;
}

// MFIX DEM04's sphere (d = 1 mm, 1e4 kg/m^3, k_n = k_t = 1e4 N/m, e = 1: no dashpot, mu = 0.4)
// on a tilted floor of normal n, gravity 9.81 m/s^2 along -n, set sliding at u0 = 0.1 m/s along
// the tangent t without spin from its resting overlap delta = m g / k_n. Its closed form: the
// lever l = r - delta/2, the slip's end t_s = u0 / (mu g (1 + 2.5 l^2/r^2)), then the sticking
// mode of frequency omega_t = sqrt(3.5 k_t / m), in which the centre's speed swings by at most
// mu g / omega_t.
struct TiltedSlipRoll {
  Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  Vec3 t = tangent_of(n);
  double g = 9.81, u0 = 0.1, mu = 0.4, r = 5e-4, rho = 1e4, k = 1e4;
  double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  double delta = m * g / k, l = r - 0.5 * delta, lam = l * l / (r * r);
  double ts = u0 / (mu * g * (1.0 + 2.5 * lam));
  double omega_t = std::sqrt(3.5 * k / m), dv_stick = mu * g / omega_t;
  // The scene with integrator integ at the step dt (end_time left to the caller).
  Scene scene(IntegratorKind integ, double dt) const {
    Scene s = sphere_on_wall(n, g, "linear", mu, 1.0, EndOfContact::Pull);
    s.materials[0].density = rho;
    s.contact.k_n = k;
    s.contact.tangential.k_t_ratio = 1.0;
    s.integrator = integ;
    s.particles = {{(r - delta) * n, u0 * t, r, 0}};
    s.time_step.value = dt;
    return s;
  }
};

} // namespace

// --- The law's conventions ----------------------------------------------------------------

TEST(TangentialLaw, SlidingForceIsTheCapOnSpringPlusDashpot) {
  // A contact sliding fast with a strong tangential dashpot: |F_t| = mu F_n exactly, and the
  // reset history makes spring + dashpot equal the capped force. Capping the spring alone and
  // adding the dashpot after (MFIX) would give |F_t| = mu F_n + eta_t |v_t|, here 5x larger.
  const double m = 1e-3, r = 5e-3, k_n = 1e5, delta = 1e-5, mu = 0.3;
  const LinearSpringDashpot normal =
      LinearSpringDashpot::from_restitution(k_n, 0.5, EndOfContact::Clamp);
  const double eta_n = normal.eta(m);
  const LinearTangential t{k_n, 2.0 * normal.two_zeta_sqrt_k, mu, 1.0};
  const ContactModel<LinearSpringDashpot, LinearTangential> model{normal, t};
  const Vec3 n = Vec3::UnitZ();
  const Vec3 vt(2.0, 0.0, 0.0);
  const ContactGeometry g = wall_contact(n, delta, vt, m, r);
  decltype(model)::State st;
  const ContactResult c = model.evaluate<false>(g, st, 1e-6);
  const TangentialHistory& h = st.tangential;
  const double fn = c.force.dot(n);
  ASSERT_NEAR(fn, k_n * delta, 1e-12); // no normal rate: the spring alone
  const Vec3 ft = c.force - fn * n;
  EXPECT_NEAR(ft.norm(), mu * fn, 1e-15 * fn);
  EXPECT_LT(ft.dot(vt), 0.0); // against the sliding
  const double eta_t = 2.0 * eta_n;
  EXPECT_GT(eta_t * vt.norm(), 4.0 * mu * fn); // the alternative would be far off
  const Vec3 spring_plus_dashpot = -k_n * h.xi - eta_t * vt;
  EXPECT_LE((spring_plus_dashpot - ft).norm(), 1e-12 * ft.norm());
}

TEST(TangentialLaw, HistoryTurnsWithTheNormalKeepingItsLength) {
  // A stuck contact whose normal turns by 10 degrees with no sliding: the history is carried
  // into the new tangent plane at its former length (projection alone would shorten it by
  // cos 10 deg = 0.985, and keeping it as it was would leave a normal component).
  const double m = 1e-3, r = 5e-3, k_n = 1e5;
  const LinearTangential t{k_n, 0.0, 10.0, 1.0};
  TangentialHistory h;
  h.xi = Vec3(2e-7, 1e-7, 0.0);
  const double before = h.xi.norm();
  const double a = 10.0 * kPi / 180.0;
  const Vec3 n(std::sin(a), 0.0, std::cos(a));
  ContactResult out;
  t.add<false>(wall_contact(n, 1e-5, Vec3::Zero(), m, r), 1.0, h, 1e-6, out);
  EXPECT_NEAR(h.xi.dot(n), 0.0, 1e-22);
  EXPECT_NEAR(h.xi.norm(), before, 1e-15 * before);
  EXPECT_LE((out.force + k_n * h.xi).norm(), 1e-12 * out.force.norm());
}

TEST(TangentialLaw, CoulombBoundWithAPullingDashpotIsTheSpringAlone) {
  // The end of a pulling contact: the dashpot makes the normal force attractive. With `pull`
  // the limit sees the spring's k_n delta (> 0), with `clamp` the force itself, held at zero.
  const double m = 1e-3, r = 5e-3, k_n = 1e5, delta = 1e-6, mu = 0.3;
  const Vec3 n = Vec3::UnitZ();
  const Vec3 v(1.0, 0.0, 0.5); // separating at 0.5 m/s while sliding at 1 m/s
  for (EndOfContact end : {EndOfContact::Pull, EndOfContact::Clamp}) {
    const LinearSpringDashpot normal = LinearSpringDashpot::from_restitution(k_n, 0.3, end);
    const ContactModel<LinearSpringDashpot, LinearTangential> model{
        normal, LinearTangential{k_n, 0.0, mu, 1.0}};
    const ContactGeometry g = wall_contact(n, delta, v, m, r);
    ASSERT_LT(normal.unclamped_force(delta, g.normal_rate(), g.pair), 0.0);
    typename decltype(model)::State h;
    const ContactResult c = model.evaluate<false>(g, h, 1e-6);
    const double ft = (c.force - c.force.dot(n) * n).norm();
    if (end == EndOfContact::Pull)
      EXPECT_NEAR(ft, mu * k_n * delta, 1e-15);
    else
      EXPECT_EQ(ft, 0.0);
  }
}

TEST(TangentialLaw, TorquesActAtTheContactPointOfUnequalSpheres) {
  // Spheres of radii 1 and 3 mm at overlap 0.1 mm: the force acts r - delta/2 from each centre,
  // torque_i = (-l_i n) x F_t and torque_j = (l_j n) x (-F_t), whose ratio is l_i / l_j.
  const double ri = 1e-3, rj = 3e-3, delta = 1e-4;
  const Vec3 n = Vec3(1.0, 2.0, 2.0) / 3.0;
  ContactGeometry g;
  g.normal = n;
  g.overlap = delta;
  g.relative_velocity = Vec3(0.3, -0.2, 0.05);
  g.lever_i = ri - 0.5 * delta;
  g.lever_j = rj - 0.5 * delta;
  g.pair = {1e-5, ri * rj / (ri + rj), 0, 0};
  const LinearTangential t{1e4, 0.0, 1.0, 1.0};
  TangentialHistory h;
  ContactResult out;
  t.add<false>(g, 100.0, h, 1e-6, out);
  ASSERT_GT(out.force.norm(), 0.0);
  EXPECT_NEAR(out.force.dot(n), 0.0, 1e-18);
  const Vec3 ti = (-g.lever_i * n).cross(out.force), tj = (g.lever_j * n).cross(-out.force);
  EXPECT_LE((out.torque_i - ti).norm(), 1e-15 * ti.norm());
  EXPECT_LE((out.torque_j - tj).norm(), 1e-15 * tj.norm());
}

TEST(TangentialLaw, MindlinStiffnessIsEightGStarA) {
  // k_t = 8 G* sqrt(R* delta), G* from the moduli: a small displacement in one step of a
  // sticking contact gives F_t = -k_t v_t dt.
  const double e = 7e10, nu = 0.25, r = 5e-3, delta = 2e-6, m = 1e-3;
  const double gstar = effective_shear_modulus(e, nu, e, nu);
  EXPECT_NEAR(gstar, 1.0 / (2.0 * (2.0 - nu) * 2.0 * (1.0 + nu) / e), 1e-6);
  const MindlinTangential t{gstar, 0.0, 1.0, 1.0};
  ContactGeometry g = wall_contact(Vec3::UnitZ(), delta, Vec3(1e-3, 0, 0), m, r);
  g.pair.r_eff = r / 2.0;
  TangentialHistory h;
  ContactResult out;
  const double dt = 1e-7;
  t.add<false>(g, 1e3, h, dt, out);
  const double k_t = 8.0 * gstar * std::sqrt(r / 2.0 * delta);
  EXPECT_NEAR(out.force.x(), -k_t * 1e-3 * dt, 1e-12 * k_t * 1e-3 * dt);
}

// --- Dynamics against closed forms ---------------------------------------------------------

TEST(Friction, SlipThenRollOnAFloorOfAnyOrientation) {
  // MFIX DEM04's closed form: a sphere set sliding at u0 without spin decelerates at mu g while
  // friction's torque mu m g l (lever l = r - delta/2) spins it up, until it rolls at
  // t_s = u0 / (mu g (1 + 2.5 l^2/r^2)) (2 u0 / (7 mu g) for l = r), then at 5 u0 / 7. The floor
  // is tilted (any orientation must do), gravity along its normal; the sphere starts at its
  // resting overlap, so the normal force stays m g.
  const TiltedSlipRoll d;
  // Once it sticks, the tangential spring (undamped: e = 1 gives eta_n = 0) oscillates with the
  // energy it held at the limit, (mu m g)^2 / (2 k_t), in the sticking mode of frequency
  // omega_t = sqrt(3.5 k_t / m): the centre's speed then swings by at most mu g / omega_t
  // (4.8e-5 m/s here), the slip by mu g sqrt(3.5 m / k_t) (1.7e-4 m/s).
  const double slip_stick = d.mu * d.g * std::sqrt(3.5 * d.m / d.k);
  for (IntegratorKind integ : {IntegratorKind::VelocityVerlet, IntegratorKind::SymplecticEuler,
                               IntegratorKind::AdamsBashforthMfix}) {
    Scene s = d.scene(integ, 1e-6);
    for (double frac : {0.5, 3.0}) { // sliding, then rolling
      s.end_time = frac * d.ts;
      const Outcome o = run_scene(s);
      const Vec3 v = o.p.velocity[0], w = o.p.angular_velocity[0];
      const double slip = (v + w.cross(-d.l * d.n)).dot(d.t);
      if (frac < 1.0) {
        // Constant forces while sliding: every scheme is exact up to rounding and the step
        // the run ends on (within dt of end_time: mu g dt = 4e-6 m/s).
        EXPECT_NEAR(v.dot(d.t), d.u0 - d.mu * d.g * o.time, 1e-7) << to_string(integ);
        // The spin about n x t (rolling forward), 2.5 mu g l t / r^2.
        EXPECT_NEAR(w.dot(d.n.cross(d.t)), 2.5 * d.mu * d.g * d.l * o.time / (d.r * d.r),
                    1e-7 / d.r)
            << to_string(integ);
        EXPECT_NEAR(slip, d.u0 - d.mu * d.g * (1.0 + 2.5 * d.lam) * o.time, 2e-7)
            << to_string(integ);
      } else {
        EXPECT_NEAR(v.dot(d.t), 2.5 * d.lam / (1.0 + 2.5 * d.lam) * d.u0, 2.0 * d.dv_stick)
            << to_string(integ);
        EXPECT_NEAR(std::abs(v.dot(d.t) - 5.0 * d.u0 / 7.0), 0.0, 2.0 * d.dv_stick);
        EXPECT_LE(std::abs(slip), 2.0 * slip_stick) << to_string(integ);
      }
      EXPECT_NEAR(v.dot(d.n), 0.0, 1e-9) << to_string(integ);
    }
  }
}

TEST(Friction, RollingSphereKeepsItsSpeedAndTheSpinSignMatters) {
  // A sphere rolling without slip (v = w l along the floor) feels no friction and keeps its
  // speed; the same spin reversed slips at 2 v and is braked. A wrong sign of the spin term
  // in the contact's relative velocity (a bug peer codes shipped) swaps the two.
  const Vec3 n = Vec3(-0.2, 0.1, 1.0).normalized();
  const double g = 9.81, u = 0.2, r = 5e-3, k = 1e5;
  for (double sign : {1.0, -1.0}) {
    Scene s = sphere_on_wall(n, g, "linear", 0.3, 1.0, EndOfContact::Pull);
    s.contact.k_n = k;
    const double m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
    const double delta = m * g / k, l = r - 0.5 * delta;
    const Vec3 t = tangent_of(n);
    ParticleSpec p{(r - delta) * n, u * t, r, 0};
    p.angular_velocity = sign * (u / l) * n.cross(t);
    s.particles = {p};
    s.time_step.value = 1e-6;
    s.end_time = 0.01;
    const Outcome o = run_scene(s);
    if (sign > 0)
      EXPECT_NEAR(o.p.velocity[0].dot(t), u, 1e-12) << "rolling";
    else // sliding at 2u: braked by mu g over the whole run, 0.029 m/s
      EXPECT_NEAR(o.p.velocity[0].dot(t), u - 0.3 * g * o.time, 1e-7) << "slipping";
  }
}

namespace {

// A sphere (radius 2.5 mm, density 2500) hitting a wall of normal n at 3.9 m/s and angle theta
// from the normal, without gravity, starting just out of contact, for a few collision times.
// LSD k_n = 1e5 N/m: t_c = 1.3e-4 s, the step t_c / 300; Hertz (glass on a rigid wall): t_c
// about 1e-5 s, the step 2e-8 s.
Scene oblique_impact(const std::string& law, double theta, double mu, double e_n,
                     EndOfContact end) {
  const Vec3 n = Vec3(0.2, 0.9, -0.3).normalized();
  Scene s = sphere_on_wall(n, 0.0, law, mu, e_n, end);
  const double r = 2.5e-3, v = 3.9;
  const Vec3 t = tangent_of(n);
  const Vec3 vel = v * (std::sin(theta) * t - std::cos(theta) * n);
  s.allow_initial_overlap = false;
  s.particles = {{1.0001 * r * n, vel, r, 0}};
  s.time_step.value = law == "mindlin" ? 2e-8 : 4e-7;
  s.end_time = law == "mindlin" ? 3e-5 : 4e-4;
  return s;
}

} // namespace

TEST(Friction, ObliqueImpactThatSlidesThroughoutFollowsRigidBodyTheory) {
  // Sliding throughout (tan theta > 7/2 mu (1 + e)): v_t' = v_t - mu (1 + e) v_n and
  // w' = 5/2 mu (1 + e) v_n / r, for any normal law, where e is the impact's own restitution.
  const double mu = 0.1, theta = 60.0 * kPi / 180.0, e_n = 0.5;
  for (EndOfContact end : {EndOfContact::Pull, EndOfContact::Clamp}) {
    const char* name = end == EndOfContact::Pull ? "pull" : "clamp";
    Scene s = oblique_impact("linear", theta, mu, e_n, end);
    s.time_step.value = 4e-9; // t_c / 30,000
    const Vec3 n = s.walls[0].normal, t = tangent_of(n);
    const double vn = -s.particles[0].velocity.dot(n), vt = s.particles[0].velocity.dot(t);
    const Outcome o = run_scene(s, n);
    const double m = o.p.mass[0];
    const Vec3 v = o.p.velocity[0];
    ASSERT_GT(v.dot(n), 0.0) << "the impact has ended";
    const double e = v.dot(n) / vn;
    EXPECT_NEAR(o.normal_impulse, m * (1.0 + e) * vn, 1e-9 * m * vn);
    const double dvt_rigid = mu * (1.0 + e) * vn;
    const double dvt = vt - v.dot(t);
    const LinearSpringDashpot law = LinearSpringDashpot::from_restitution(s.contact.k_n, e_n, end);
    const double eta = law.eta(m), k_t = s.contact.tangential.k_t_ratio * s.contact.k_n;
    const double vs = vt; // no spin before: the slip is v_t
    if (end == EndOfContact::Pull) {
      // The Coulomb bound is the spring's k_n delta, whose impulse is the normal impulse but for
      // the dashpot's c delta' over the two steps that cut the contact's start and end: at most
      // 2 eta v_n dt, the allowance. Bounding by max(F_n, 0) would add mu times the attractive
      // tail's impulse, required to be 20x larger.
      const double tol = mu * 2.0 * eta * vn * s.time_step.value / m;
      EXPECT_NEAR(dvt, dvt_rigid, tol) << name;
      EXPECT_GT(mu * o.tangential_impulse_of_attraction / m, 20.0 * tol);
    } else {
      // Clamped, the normal force jumps to eta v_n at first touch while the spring starts from
      // zero: the contact sticks until k_t v_s t* = mu eta v_n, losing about mu eta v_n t* / 2 of
      // tangential impulse (1.2 % here); the rest slides as the theory says. 20 % of the loss
      // allows for the cap's growth over t* (k_n v_n t* against eta v_n: 8 %).
      const double tstar = mu * eta * vn / (k_t * vs);
      const double loss = 0.5 * mu * eta * vn * tstar / m;
      EXPECT_LT(dvt, dvt_rigid) << name;
      EXPECT_NEAR(dvt_rigid - dvt, loss, 0.2 * loss) << name;
    }
    // The spin: 5/2 of the change in v_t over r, times the mean lever (r - delta/2) / r, which
    // is above 1 - delta_max / (2 r) (delta_max = 6e-5 m here: 1.2 %).
    const double w_rigid = 2.5 * dvt / o.p.radius[0];
    const double w = o.p.angular_velocity[0].dot(n.cross(t));
    EXPECT_LT(w, w_rigid) << name;
    EXPECT_GT(w, w_rigid * (1.0 - 0.012)) << name;
  }
}

TEST(Friction, EnergyNeverGrowsInAnObliqueImpactAtAnyAngle) {
  // Elastic normal law (e = 1): the tangential spring stores and returns energy and sliding
  // dissipates it, so translational + rotational energy after the impact is at most what it was.
  // One code gained 34 % near 76 degrees; every degree from 1 to 89 is run, for both laws and
  // a stiff and a soft tangential spring. The allowance 1e-6 is far above velocity Verlet's
  // energy error at these steps (below 1e-8 measured) and far below any real injection.
  for (const std::string law : {"linear", "mindlin"})
    for (double kt : {1.0, 2.0 / 7.0}) {
      if (law == "mindlin" && kt != 1.0)
        continue; // Mindlin's stiffness comes from the moduli
      for (int deg = 1; deg <= 89; ++deg) {
        Scene s = oblique_impact(law, deg * kPi / 180.0, 0.5, 1.0, EndOfContact::Pull);
        s.contact.tangential.k_t_ratio = kt;
        Particles p0 = make_particles(s);
        const double e0 = translational_energy(p0);
        const Outcome o = run_scene(s);
        ASSERT_GT(o.p.velocity[0].dot(s.walls[0].normal), 0.0) << deg << " deg: not rebounded";
        const double e1 = translational_energy(o.p) + rotational_energy(o.p);
        EXPECT_LE(e1, e0 * (1.0 + 1e-6)) << law << " k_t/k_n " << kt << " at " << deg << " deg";
      }
    }
}

TEST(Friction, WallIsAnInfinitelyLargeAndHeavySphere) {
  // The same impact on the wall and on a sphere 1e8 times larger (so its surface is flat to
  // 2e-9 rad over the contact) and 1e24 times heavier, with the wall given the sphere's moduli:
  // the pair law and the wall law must then agree. What separates them: the pair's overlap is
  // computed from centres 2.5e5 m apart (a rounding of 5e-11 m against overlaps of 1e-5 m and
  // more): 1e-5 relative is the allowance.
  for (const std::string law : {"linear", "mindlin"}) {
    Scene wall = oblique_impact(law, 40.0 * kPi / 180.0, 0.3, 0.7, EndOfContact::Clamp);
    wall.contact.wall_youngs_modulus = wall.materials[0].youngs_modulus;
    wall.contact.wall_poisson_ratio = wall.materials[0].poisson_ratio;
    wall.particles[0].angular_velocity = Vec3(50.0, -20.0, 10.0);
    Scene pair = wall;
    const Vec3 n = wall.walls[0].normal;
    const double big = 1e8 * wall.particles[0].radius;
    pair.walls.clear();
    pair.particles.push_back({-big * n, Vec3::Zero(), big, 0});
    pair.neighbor_search.method = NeighborMethod::AllPairs;
    const Outcome a = run_scene(wall), b = run_scene(pair);
    const double v = a.p.velocity[0].norm(), w = a.p.angular_velocity[0].norm();
    EXPECT_LE((a.p.velocity[0] - b.p.velocity[0]).norm(), 1e-5 * v) << law;
    EXPECT_LE((a.p.angular_velocity[0] - b.p.angular_velocity[0]).norm(), 1e-5 * w) << law;
    EXPECT_GT((a.p.angular_velocity[0] - wall.particles[0].angular_velocity).norm(), 0.1 * w)
        << "friction acted";
  }
}

TEST(Friction, UnequalSpheresConserveMomentumAndAngularMomentum) {
  // Two spheres of radii 2 and 5 mm and different materials, spinning, meet obliquely: forces
  // are equal and opposite and act at one point, so linear momentum and angular momentum about
  // the origin (sum of m x cross v + I w) are conserved to rounding over the whole collision.
  for (const std::string law : {"linear", "mindlin"})
    for (RollingLaw rolling : {RollingLaw::None, RollingLaw::ConstantTorque, RollingLaw::Epsd}) {
      Scene s = sphere_on_wall(Vec3::UnitZ(), 0.0, law, 0.4, 0.6, EndOfContact::Pull);
      s.contact.rolling.law = rolling;
      s.contact.rolling.friction = 0.2;
      s.contact.rolling.damping = 0.3;
      s.walls.clear();
      s.materials.push_back({"steel", 7800.0, 2.0e11, 0.3, std::nullopt, std::nullopt});
      ParticleSpec a{Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.3, 0.0), 2e-3, 0};
      ParticleSpec b{7.02e-3 * Vec3(7.1, 1.5, 0.4).normalized(), Vec3(-0.5, 0.0, 0.1), 5e-3, 1};
      a.angular_velocity = Vec3(100.0, -40.0, 300.0);
      b.angular_velocity = Vec3(-20.0, 60.0, 0.0);
      s.particles = {a, b};
      s.neighbor_search.method = NeighborMethod::AllPairs;
      s.time_step.value = law == "mindlin" ? 1e-8 : 2e-7;
      s.end_time = law == "mindlin" ? 6e-5 : 4e-4;
      const auto sums = [](const Particles& p) {
        Vec3 lin = Vec3::Zero(), ang = Vec3::Zero();
        for (std::size_t i = 0; i < p.size(); ++i) {
          lin += p.mass[i] * p.velocity[i];
          ang += p.mass[i] * p.position[i].cross(p.velocity[i]) +
                 p.angular_velocity[i] / p.inv_inertia[i];
        }
        return std::pair(lin, ang);
      };
      Simulation sim = compose(s);
      std::visit(
          [&](auto& e) {
            // Not a structured binding: clang 14 cannot capture one in the lambda below.
            const std::pair<Vec3, Vec3> start = sums(e.particles());
            const Vec3 lin0 = start.first, ang0 = start.second;
            bool touched = false;
            e.run(s.end_time, [&](const auto& eng) {
              touched = touched || eng.particles().contacts[0] > 0;
              const auto [lin, ang] = sums(eng.particles());
              EXPECT_LE((lin - lin0).norm(), 1e-14 * lin0.norm()) << law;
              EXPECT_LE((ang - ang0).norm(), 1e-12 * ang0.norm()) << law;
              return !HasFailure();
            });
            EXPECT_TRUE(touched) << law;
            EXPECT_GT((e.particles().angular_velocity[0] - a.angular_velocity).norm(), 1.0) << law;
          },
          sim);
    }
}

namespace {

// The frictional bed of test::thrown_bed (e_n = 0.5) with the given search, to 0.08 s: 16,000
// steps, in which the bed lands and many contacts start and end.
Scene frictional_box(NeighborMethod method) {
  Scene s = test::thrown_bed(true, 0.5, 5e-6, 0.08);
  s.neighbor_search.method = method;
  return s;
}

} // namespace

TEST(Friction, TheThreeSearchesGiveTheSameTrajectoryToTheLastBit) {
  // History keyed by particle ids survives the Verlet list's rebuilds, the cell list's list of
  // every step and the all-pairs list alike: the trajectories agree bit for bit.
  const Outcome ref = run_scene(frictional_box(NeighborMethod::AllPairs));
  int touching = 0;
  for (int c : ref.p.contacts)
    touching += c;
  EXPECT_GT(touching, 50); // the bed has landed, with many contacts
  for (NeighborMethod m : {NeighborMethod::CellList, NeighborMethod::VerletList}) {
    const Outcome o = run_scene(frictional_box(m));
    for (std::size_t i = 0; i < ref.p.size(); ++i) {
      ASSERT_EQ(o.p.position[i], ref.p.position[i]) << "particle " << i;
      ASSERT_EQ(o.p.angular_velocity[i], ref.p.angular_velocity[i]) << "particle " << i;
    }
  }
}

TEST(Friction, StepCheckIncludesTheTangentialMode) {
  // Sticking, a sphere on a wall oscillates tangentially at sqrt(3.5 k_t / m) against the
  // normal sqrt(k_n / m): with k_t = k_n a step at 1.5 / omega_n is stable for the normal mode
  // of velocity Verlet (limit 2) but not for the tangential one (1.5 sqrt(3.5) = 2.8).
  Scene s = sphere_on_wall(Vec3::UnitZ(), 9.81, "linear", 0.5, 1.0, EndOfContact::Pull);
  s.contact.tangential.k_t_ratio = 1.0;
  s.particles = {{Vec3(0, 0, 0.01), Vec3::Zero(), 2.5e-3, 0}};
  s.end_time = 1.0;
  const double m = 2500.0 * 4.0 / 3.0 * kPi * std::pow(2.5e-3, 3);
  s.time_step.value = 1.5 / std::sqrt(s.contact.k_n / m);
  const StepAssessment with = assess_time_step(s);
  EXPECT_FALSE(with.stable());
  EXPECT_NEAR(with.omega0, std::sqrt(3.5 * s.contact.k_n / m), 1e-9 * with.omega0);
  s.contact.tangential.law = TangentialLaw::None;
  EXPECT_TRUE(assess_time_step(s).stable());
}

TEST(Friction, SceneKeysAreValidated) {
  const std::string head =
      R"(materials: [{name: a, density: 2500, youngs_modulus: 1e9, poisson_ratio: 0.3}]
particles: [{position: [0, 0, 0], radius: 0.01, material: a}]
integrator: velocity_verlet
time_step: {value: 1.0e-5}
end_time: 0.01
)";
  struct Bad {
    const char* contact;
    const char* key;
    const char* says;
  };
  const std::vector<Bad> bad = {
      {"{k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 1, friction: -0.1}}",
       "contact.tangential.friction", ">= 0"},
      {"{k_n: 1e5, e_n: 0.9, tangential: {law: linear, friction: 0.3}}", "contact.tangential",
       "k_t_ratio"},
      {"{k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t: 1, k_t_ratio: 1, friction: 0.3}}",
       "contact.tangential.k_t_ratio", "not both"},
      {"{k_n: 1e5, e_n: 0.9, tangential: {law: mindlin, friction: 0.3}}", "contact.tangential.law",
       "hertz"},
      {"{law: hertz, e_n: 0.9, tangential: {law: linear, k_t: 1, friction: 0.3}}",
       "contact.tangential.law", "mindlin"},
      {"{k_n: 1e5, e_n: 0.9, tangential: {law: coulomb, friction: 0.3}}", "contact.tangential.law",
       "unknown law 'coulomb'"},
      {"{k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 1}}",
       "contact.tangential.friction", "missing"},
      {"{k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 1, friction: 0.3, damping: -1}}",
       "contact.tangential.damping", ">= 0"},
      {"{law: hertz, e_n: 0.9, tangential: {law: mindlin, friction: 0.3, k_t: 4}}",
       "contact.tangential.k_t", "unknown key"},
  };
  for (const Bad& b : bad) {
    const std::string text = head + "contact: " + b.contact + "\n";
    try {
      parse_scene(text, "friction.yaml");
      ADD_FAILURE() << "accepted: " << b.contact;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), b.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.says), std::string::npos) << e.what();
    }
  }
  // A spin without a law that exerts torques is refused; with one it is accepted.
  const std::string spin = R"(materials: [{name: a, density: 2500}]
particles: [{position: [0, 0, 0], radius: 0.01, material: a, angular_velocity: [0, 0, 5]}]
integrator: velocity_verlet
time_step: {value: 1.0e-5}
end_time: 0.01
)";
  try {
    parse_scene(spin + "contact: {k_n: 1e5, e_n: 0.9}\n", "spin.yaml");
    ADD_FAILURE() << "a spin without friction was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "particles[0].angular_velocity") << e.what();
  }
  const Scene ok = parse_scene(
      spin +
          "contact: {k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 0.5, friction: 0.2, "
          "friction_wall: 0.7, damping: 0.25}}\n",
      "spin.yaml");
  EXPECT_EQ(ok.particles[0].angular_velocity, Vec3(0, 0, 5));
  EXPECT_EQ(ok.contact.tangential.law, TangentialLaw::Linear);
  EXPECT_EQ(ok.contact.tangential.k_t_ratio, 0.5);
  EXPECT_EQ(ok.contact.tangential.friction, 0.2);
  EXPECT_EQ(ok.contact.tangential.wall_friction(), 0.7);
  EXPECT_EQ(ok.contact.tangential.damping, 0.25);
}

TEST(Friction, EventRk4TakesRollingResistanceButNoEnergyBalanceWithIt) {
  // event_rk4 carries the tangential history and EPSD's rolling spring in its stages (the
  // EventRk4Rolling tests below), so both rolling laws are accepted; the energy balance, which
  // sees none of what the stages carry, is still refused with it, naming the key.
  Scene s = sphere_on_wall(Vec3::UnitZ(), 9.81, "linear", 0.5, 1.0, EndOfContact::Pull);
  s.particles = {{Vec3(0, 0, 0.01), Vec3::Zero(), 2.5e-3, 0}};
  s.integrator = IntegratorKind::EventRk4;
  s.time_step.value = 1e-6;
  s.end_time = 1e-3;
  EXPECT_NO_THROW(compose(s));
  for (RollingLaw law : {RollingLaw::ConstantTorque, RollingLaw::Epsd}) {
    s.contact.rolling.law = law;
    s.contact.rolling.friction = 0.1;
    s.energy = false;
    EXPECT_NO_THROW(compose(s));
    s.energy = true;
    try {
      compose(s);
      ADD_FAILURE() << "event_rk4 with rolling resistance and energy: true was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "energy");
      EXPECT_NE(std::string(e.what()).find("event_rk4"), std::string::npos) << e.what();
    }
  }
}

// --- event_rk4 with friction: the history as part of its ODE state --------------------------

TEST(EventRk4Friction, SlipThenRollIsExactWhileSlidingAndRollsAtTheClosedFormsSpeed) {
  // DEM04's closed form (SlipThenRollOnAFloorOfAnyOrientation above), with what the continuous
  // law adds at first touch: the spring starts from xi = 0, so the contact sticks until
  // k_t u0 t* = mu m g (t* = 2.1e-8 s here) while its force ramps up, which leaves the sphere
  // dv = mu g t* / 2 = 4.03e-8 m/s faster, and spun 2.5 l dv / r^2 less, than the closed form
  // that slides from t = 0 (a staged scheme's first step, k_t u0 dt >> mu m g, slides at once).
  // After it the forces are constant and RK4 integrates them exactly: limits of rounding
  // (1e-11 m/s, 1e-11 / r rad/s over ~900 steps). After the slip -> stick switch (an event) the
  // centre's speed swings about the rolling speed within the sticking bound mu g / omega_t:
  // measured at the step ends, 60 per sticking period, its centre 0.005 of the bound from
  // u_roll and its half range 0.9915 of the bound (limits 0.01 and 0.98 to 1.01).
  const TiltedSlipRoll d;
  const double u_roll = 2.5 * d.lam / (1.0 + 2.5 * d.lam) * d.u0;
  const double t_star = d.mu * d.m * d.g / (d.k * d.u0), dv_ramp = 0.5 * d.mu * d.g * t_star;
  // A step of 1e-5 s: 2 pi / omega_t = 6e-4 s, some 60 steps per sticking period.
  Scene s = d.scene(IntegratorKind::EventRk4, 1e-5);
  s.end_time = 3.0 * d.ts;
  Simulation sim = compose(s);
  double worst_slide_v = 0.0, worst_slide_w = 0.0, v_max = -1.0, v_min = 1.0;
  std::visit(
      [&](auto& e) {
        e.run(s.end_time, [&](const auto& eng) {
          const Vec3 v = eng.particles().velocity[0], w = eng.particles().angular_velocity[0];
          const double time = eng.time();
          if (time < d.ts) {
            worst_slide_v = std::max(worst_slide_v,
                                     std::abs(v.dot(d.t) - (d.u0 - d.mu * d.g * time + dv_ramp)));
            worst_slide_w = std::max(
                worst_slide_w, std::abs(w.dot(d.n.cross(d.t)) -
                                        2.5 * d.l * (d.mu * d.g * time - dv_ramp) / (d.r * d.r)));
          } else {
            v_max = std::max(v_max, v.dot(d.t));
            v_min = std::min(v_min, v.dot(d.t));
          }
          return true;
        });
      },
      sim);
  EXPECT_LT(worst_slide_v, 1e-11);
  EXPECT_LT(worst_slide_w, 1e-11 / d.r);
  EXPECT_NEAR(0.5 * (v_max + v_min), u_roll, 1e-2 * d.dv_stick);
  EXPECT_GT(0.5 * (v_max - v_min), 0.98 * d.dv_stick);
  EXPECT_LT(0.5 * (v_max - v_min), 1.01 * d.dv_stick);
}

TEST(EventRk4Friction, ObliqueImpactThatSlidesThroughoutIsTheRigidClosedForm) {
  // Sliding throughout, v_t' = v_t - mu (1 + e) v_n and w' = 5/2 mu (1 + e) v_n / r times the
  // mean lever (ObliqueImpactThatSlidesThroughoutFollowsRigidBodyTheory). With pull the Coulomb
  // bound's impulse is the spring's, which equals the normal impulse once the contact's start
  // and end are located: event_rk4 at t_c / 300 (4e-7 s) meets it to 1e-9 of mu (1 + e) v_n,
  // where the staged schemes need t_c / 30,000 for their 2 eta v_n dt allowance.
  const double mu = 0.1, theta = 60.0 * kPi / 180.0, e_n = 0.5;
  Scene s = oblique_impact("linear", theta, mu, e_n, EndOfContact::Pull);
  s.integrator = IntegratorKind::EventRk4;
  const Vec3 n = s.walls[0].normal, t = tangent_of(n);
  const double vn = -s.particles[0].velocity.dot(n), vt = s.particles[0].velocity.dot(t);
  const Outcome o = run_scene(s);
  const Vec3 v = o.p.velocity[0];
  ASSERT_GT(v.dot(n), 0.0) << "the impact has ended";
  const double e = v.dot(n) / vn;
  const double dvt_rigid = mu * (1.0 + e) * vn;
  EXPECT_NEAR(vt - v.dot(t), dvt_rigid, 1e-9 * dvt_rigid);
  const double w_rigid = 2.5 * (vt - v.dot(t)) / o.p.radius[0];
  const double w = o.p.angular_velocity[0].dot(n.cross(t));
  EXPECT_LT(w, w_rigid);
  EXPECT_GT(w, w_rigid * (1.0 - 0.012));
}

namespace {

// The oblique impact of oblique_impact() on its wall, run by event_rk4 at t_c / steps: the
// sphere's tangential velocity and spin after it.
struct Rebound {
  double v_t, w;
};
Rebound event_rk4_rebound(double theta, double mu, double steps) {
  Scene s = oblique_impact("linear", theta, mu, 1.0, EndOfContact::Pull);
  s.integrator = IntegratorKind::EventRk4;
  const double m = 2500.0 * 4.0 / 3.0 * kPi * std::pow(2.5e-3, 3);
  const double t_c = kPi * std::sqrt(m / s.contact.k_n);
  s.time_step.value = t_c / steps;
  s.end_time = 3.0 * t_c;
  const Vec3 n = s.walls[0].normal, t = tangent_of(n);
  const Outcome o = run_scene(s);
  return {o.p.velocity[0].dot(t), o.p.angular_velocity[0].dot(n.cross(t))};
}

} // namespace

TEST(EventRk4Friction, ObliqueImpactThatSticksConvergesToTheRk4ReferenceAtFourthOrder) {
  // At 20 degrees and mu = 0.3 the contact sticks at first touch (tan theta < 3.5 mu) and slips
  // once near the end, when the normal force has fallen below k_t |xi| / mu: a stick -> slip
  // switch inside the contact, and a slip phase the contact ends in. The reference is the
  // independent fine RK4 of the same contact (analytic/oblique_impact.hpp, 20,000 steps per
  // t_c, its own error below 1e-13 of v). event_rk4 at t_c / 25 ... t_c / 200: the error of v_t
  // and w falls as the step's 4th power (the observed order over the two finer halvings, 3.5 at
  // least), so the switch, located by bisection like a contact's start, costs no order.
  const double theta = 20.0 * kPi / 180.0, mu = 0.3, v = 3.9, r = 2.5e-3;
  const double m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
  analytic::ObliqueContact c;
  c.k_n = 1e5;
  c.k_t = 2.0 / 7.0 * c.k_n;
  c.e_n = 1.0;
  c.mu = mu;
  c.end = EndOfContact::Pull;
  const analytic::Incidence in{v * std::cos(theta), v * std::sin(theta)};
  const analytic::ObliqueOutcome ref =
      analytic::integrate_oblique_impact(c, {m, r}, analytic::wall(), in, 20000);
  ASSERT_TRUE(ref.sticks_first);
  ASSERT_GE(ref.mode_changes, 1);
  std::vector<double> err_v, err_w;
  for (double steps : {25.0, 50.0, 100.0, 200.0}) {
    const Rebound b = event_rk4_rebound(theta, mu, steps);
    err_v.push_back(std::abs(b.v_t - ref.v_t));
    err_w.push_back(std::abs(std::abs(b.w) - std::abs(ref.w1)));
    std::printf("t_c/%g: |v_t - ref| %.3e m/s, |w - ref| %.3e rad/s\n", steps, err_v.back(),
                err_w.back());
  }
  for (std::size_t k = 1; k + 1 < err_v.size(); ++k) {
    EXPECT_GT(std::log2(err_v[k] / err_v[k + 1]), 3.5) << k;
    EXPECT_GT(std::log2(err_w[k] / err_w[k + 1]), 3.5) << k;
  }
}

namespace {

// box(method) run with each neighbour search: the cell list's and the Verlet list's runs end
// where the all-pairs run does, positions and spins to the last bit; `touching` is the
// all-pairs run's number of touching contacts at the end.
template <class Box> void expect_every_search_gives_the_same_run(const Box& box, int& touching) {
  const Outcome ref = run_scene(box(NeighborMethod::AllPairs));
  touching = 0;
  for (int c : ref.p.contacts)
    touching += c;
  for (NeighborMethod m : {NeighborMethod::CellList, NeighborMethod::VerletList}) {
    const Outcome o = run_scene(box(m));
    for (std::size_t i = 0; i < ref.p.size(); ++i) {
      ASSERT_EQ(o.p.position[i], ref.p.position[i]) << "particle " << i;
      ASSERT_EQ(o.p.angular_velocity[i], ref.p.angular_velocity[i]) << "particle " << i;
    }
  }
}

} // namespace

TEST(EventRk4Friction, TheThreeSearchesGiveTheSameTrajectoryToTheLastBit) {
  // The frozen contacts' histories are written back to the tables keyed by ids, which survive
  // every rebuild: under event_rk4 too the three searches agree bit for bit.
  const auto box = [](NeighborMethod method) {
    Scene s = frictional_box(method);
    s.integrator = IntegratorKind::EventRk4;
    s.end_time = 0.03;
    return s;
  };
  int touching = 0;
  expect_every_search_gives_the_same_run(box, touching);
  EXPECT_GT(touching, 4); // spheres on the floor and on each other (measured 6)
}

namespace {

// A one-sphere scene run to its end_time: the sphere's velocity, and the steps whose rest
// event_rk4 took without locating a switch (-1 under another integrator).
struct OneSphereRun {
  Vec3 velocity;
  long unlocated;
};
OneSphereRun run_one_sphere(const std::string& text, const std::string& name) {
  const Scene scene = parse_scene(text, name);
  Simulation sim = compose(scene);
  OneSphereRun out{Vec3::Zero(), -1};
  std::visit(
      [&](auto& e) {
        e.run(scene.end_time);
        out.velocity = e.particles().velocity[0];
        if constexpr (requires { e.integrator().unlocated_switches; })
          out.unlocated = e.integrator().unlocated_switches;
      },
      sim);
  return out;
}

} // namespace

TEST(EventRk4Friction, AHertzMindlinContactThatMustSlideSlidesFromItsFirstInstant) {
  // DEM05's alumina sphere, Hertz + Mindlin, striking a floor at 50 degrees. Where the contact
  // begins, its Mindlin force k_t xi ~ 8 G* sqrt(R v_n t) v_t t and its limit mu F_n ~
  // mu 4/3 E* sqrt(R) (v_n t)^1.5 both grow from zero as t^1.5, at a ratio set by the angle
  // (above 1 at 50 degrees): a stick decided there (its force 0 < limit) ends at once, after
  // every freeze. It used to, each event at the start of its substep, ~1e13 of them a step
  // (ten minutes on the first contact step, deaf to SIGTERM), and again where the contact ends
  // (doc/physics.md section 3, "Modes that flip at once"). Now every switch is located and the
  // contact slides throughout, so its tangential impulse is mu times the normal one exactly:
  // v_t' = v_t - mu (v_n + v_n'), rigid-body theory with the run's own normal rebound.
  const std::string text = R"(gravity: [0, 0, 0]
materials: [{name: alumina, density: 4000, youngs_modulus: 3.8e11, poisson_ratio: 0.23}]
contact: {law: hertz, e_n: 1.0, tangential: {law: mindlin, friction: 0.092}}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]
particles: [{position: [0, 0, 0.00251], velocity: [2.98756, 0, -2.50687], radius: 0.0025,
             material: alumina}]
integrator: event_rk4
time_step: {value: 2.56e-7}
end_time: 3.0e-5
)";
  const auto [v, unlocated] = run_one_sphere(text, "mindlin50.yaml");
  const double vt_rigid = 2.98756 - 0.092 * 2.0 * 2.50687;
  std::printf("event_rk4 at 50 degrees: v_t' = %.12g (rigid %.12g), v_n' = %.12g\n", v.x(),
              vt_rigid, v.z());
  EXPECT_EQ(unlocated, 0);
  // Measured: v_t' on v_t - mu (v_n + v_n') to 1e-11 m/s; v_n' 1.6e-6 m/s above v_n (RK4's
  // truncation at 117 steps a contact, where the Hertz force grows as t^1.5 from its located
  // start), which the rigid formula with v_n' = v_n would carry as mu 1.6e-6 = 1.4e-7 m/s.
  EXPECT_NEAR(v.x(), 2.98756 - 0.092 * (2.50687 + v.z()), 1e-10);
  EXPECT_NEAR(v.x(), vt_rigid, 2e-7);
  EXPECT_NEAR(v.z(), 2.50687, 5e-6);
}

// ROLLING's spin in place without friction (mu = 0): the tangential contact has no limit, so
// it slides at zero force from the start; deciding it stuck (its trial force 0, held at the
// limit 0) broke the stick after every freeze, 64 stalled events and an unlocated rest in
// every step (16 us a step instead of 0.5).
TEST(EventRk4Friction, AContactWithoutFrictionSlidesAtZeroForceAndLocatesEverySwitch) {
  const std::string text = R"(gravity: [0, 0, -9.81]
materials: [{name: glass, density: 2500}]
contact: {k_n: 1.0e5, e_n: 0.5, end_of_contact: pull,
          tangential: {law: linear, k_t_ratio: 1.0, damping: 0.5, friction: 0.0},
          rolling: {law: constant_torque, friction: 0.05}}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]
particles: [{position: [0, 0, 0.00499987], velocity: [0, 0, 0], angular_velocity: [0, 10, 0],
             radius: 0.005, material: glass}]
integrator: event_rk4
time_step: {value: 1.0e-6}
end_time: 2.0e-3
allow_initial_overlap: true
)";
  const auto [v, unlocated] = run_one_sphere(text, "spin.yaml");
  EXPECT_EQ(unlocated, 0);
  EXPECT_EQ(v.x(), 0.0); // no friction: the spin drives no tangential motion
}

TEST(Friction, HertzStepFromAFractionOfTheFastestImpactsCollisionTime) {
  // A Hertz (+ Mindlin) scene may take its step as a fraction of the collision time: the
  // collision at the fastest impact the scene allows (its initial speed, spin energy and fall),
  // the shortest one, since t_c = 2.943 delta_max / v shrinks as v^(-1/5).
  const std::string text = R"(gravity: [0, 0, -9.81]
materials: [{name: glass, density: 2500, youngs_modulus: 7.0e10, poisson_ratio: 0.25}]
contact: {law: hertz, e_n: 0.9, tangential: {law: mindlin, friction: 0.3}}
walls: [{plane: {point: [0, 0, 0], normal: [0, 0, 1]}}]
particles: [{position: [0, 0, 0.01], velocity: [1, 0, -2], radius: 0.0025, material: glass}]
integrator: velocity_verlet
time_step: {fraction_of_collision_time: 0.02}
end_time: 0.01
)";
  const Scene s = parse_scene(text, "hertz.yaml");
  const double m = 2500.0 * 4.0 / 3.0 * kPi * std::pow(2.5e-3, 3);
  const double v = std::sqrt(5.0 + 2.0 * 9.81 * (0.01 - 2.5e-3)); // speed at the floor
  const double estar = 7.0e10 / (1.0 - 0.25 * 0.25);
  const double dmax = std::pow(15.0 * m * v * v / (16.0 * estar * std::sqrt(2.5e-3)), 0.4);
  const double tc = 2.0 * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9) * dmax / v;
  EXPECT_NEAR(resolve_time_step(s), 0.02 * tc, 1e-12 * tc);
  EXPECT_TRUE(assess_time_step(s).stable());
  // Nothing moves and nothing falls: no speed to set a Hertz collision time.
  std::string still = text;
  const auto swap = [&](const std::string& from, const std::string& to) {
    still.replace(still.find(from), from.size(), to);
  };
  swap("gravity: [0, 0, -9.81]", "gravity: [0, 0, 0]");
  swap("velocity: [1, 0, -2]", "velocity: [0, 0, 0]");
  try {
    parse_scene(still, "still.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "time_step");
    EXPECT_NE(std::string(e.what()).find("Hertz collision time needs one"), std::string::npos)
        << e.what();
  }
}

namespace {

// A sphere (r = 2.5 mm, glass) at rest on its resting overlap on a plane tilted by theta from
// gravity, or rolling without slip on a level one at speed u; linear friction mu = 0.5, the
// given rolling resistance.
Scene on_slope(double theta, double u, RollingLaw rolling, double mu_r) {
  const Vec3 n = Vec3(std::sin(theta), 0.0, std::cos(theta));
  Scene s = sphere_on_wall(n, 0.0, "linear", 0.5, 0.5, EndOfContact::Pull);
  const double g = 9.81, r = 2.5e-3, k = s.contact.k_n;
  s.gravity = Vec3(0, 0, -g);
  s.contact.tangential.damping = 0.5;
  s.contact.rolling = {rolling, mu_r, std::numeric_limits<double>::quiet_NaN(), 0.3};
  const double m = 2500.0 * 4.0 / 3.0 * kPi * r * r * r;
  const double delta = m * g * std::cos(theta) / k, l = r - 0.5 * delta;
  const Vec3 t = Vec3::UnitY().cross(n); // down the slope for theta > 0, along +x when level
  ParticleSpec p{(r - delta) * n, u * t, r, 0};
  p.angular_velocity = (u / l) * n.cross(t);
  s.particles = {p};
  s.time_step.value = 1e-6;
  return s;
}

} // namespace

TEST(Rolling, ConstantTorqueBrakesARollingSphereAtFiveSeventhsMuRG) {
  // Rolling without slip against a torque mu_r R* m g (R* = r on a wall): friction's force and
  // the torque together decelerate it at mu_r r g l / (0.4 r^2 + l^2), 5/7 mu_r g for l = r.
  // The tangential spring takes up the needed force at once; its oscillation moves the speed by
  // at most a / omega_t (omega_t = sqrt(3.5 k_t / m)): the allowance is twice that.
  const double u = 0.3, mu_r = 0.05, g = 9.81, r = 2.5e-3;
  for (RollingLaw law : {RollingLaw::ConstantTorque, RollingLaw::Epsd}) {
    Scene s = on_slope(0.0, u, law, mu_r);
    s.end_time = 0.02;
    const Outcome o = run_scene(s);
    const double m = o.p.mass[0], delta = m * g / s.contact.k_n, l = r - 0.5 * delta;
    const double a = mu_r * r * g * l / (0.4 * r * r + l * l);
    const double omega_t = std::sqrt(3.5 * s.contact.tangential.k_t_ratio * s.contact.k_n / m);
    // EPSD's spring reaches the cap within k_r's response: its lag is below the allowance too.
    EXPECT_NEAR(o.p.velocity[0].x(), u - a * o.time, 2.0 * a / omega_t + 1e-6)
        << (law == RollingLaw::Epsd ? "epsd" : "constant torque");
    EXPECT_NEAR(a / (mu_r * g), 5.0 / 7.0, 1e-5);
  }
}

TEST(Rolling, ASphereOnASlopeRollsDownOrIsHeldAsMuRAndTanThetaSay) {
  // theta = 10 deg: without rolling resistance it rolls (tan theta < 7/2 mu) at 5/7 g sin theta;
  // with EPSD and mu_r = 1.5 tan theta it is held, moving only by its springs' deflections
  // (about 1e-8 m here); the constant torque (model A) holds it too but chatters: its spin
  // reverses step after step, which the test counts (Ai et al. 2011 and Lethe report the same).
  const double theta = 10.0 * kPi / 180.0, g = 9.81;
  const Vec3 down = Vec3::UnitY().cross(Vec3(std::sin(theta), 0.0, std::cos(theta)));
  {
    Scene s = on_slope(theta, 0.0, RollingLaw::None, 0.0);
    s.end_time = 0.05;
    const Outcome o = run_scene(s);
    const double a = 5.0 / 7.0 * g * std::sin(theta);
    EXPECT_NEAR(o.p.velocity[0].dot(down), a * o.time, 2e-3 * a * o.time) << "rolls down";
  }
  double late[2] = {0.0, 0.0}; // epsd, constant torque: the largest spin over the last 20 %
  for (RollingLaw law : {RollingLaw::Epsd, RollingLaw::ConstantTorque}) {
    Scene s = on_slope(theta, 0.0, law, 1.5 * std::tan(theta));
    s.end_time = 0.05;
    const Vec3 x0 = s.particles[0].position;
    Simulation sim = compose(s);
    int reversals = 0;
    double last = 0.0, fastest = 0.0, late_spin = 0.0;
    std::visit(
        [&](auto& e) {
          e.run(s.end_time, [&](const auto& eng) {
            const double w = eng.particles().angular_velocity[0].y();
            reversals += (w > 0.0) != (last > 0.0);
            last = w;
            fastest = std::max(fastest, eng.particles().velocity[0].norm());
            if (eng.time() > 0.8 * s.end_time) // the last 10,000 steps
              late_spin = std::max(late_spin, std::abs(w));
            return true;
          });
          const double moved = (e.particles().position[0] - x0).norm();
          if (law == RollingLaw::Epsd) {
            EXPECT_LT(moved, 1e-7) << "epsd holds it";
          } else {
            EXPECT_LT(moved, 1e-5) << "constant torque holds it, chattering";
            // Measured: 275 reversals of the spin in 50,000 steps.
            EXPECT_GT(reversals, 100) << "the constant torque chatters at rest";
          }
        },
        sim);
    std::printf("rolling at rest on the slope: %s, %d spin reversals, late spin %.3g rad/s\n",
                law == RollingLaw::Epsd ? "epsd" : "constant torque", reversals, late_spin);
    late[law == RollingLaw::Epsd ? 0 : 1] = late_spin;
  }
  // EPSD's damped spring settles; the constant torque keeps flipping the spin by about
  // M dt / I each step.
  EXPECT_GT(late[1], 10.0 * late[0]) << "the constant torque chatters, epsd settles";
}

TEST(Rolling, SceneKeys) {
  const std::string head = R"(materials: [{name: a, density: 2500}]
particles: [{position: [0, 0, 0], radius: 0.01, material: a}]
integrator: velocity_verlet
time_step: {value: 1.0e-5}
end_time: 0.01
)";
  const auto error_of = [&](const std::string& contact) -> std::string {
    try {
      parse_scene(head + "contact: " + contact + "\n", "rolling.yaml");
    } catch (const InputError& e) {
      return e.key() + " | " + e.what();
    }
    return "accepted";
  };
  EXPECT_NE(error_of("{k_n: 1e5, e_n: 0.9, rolling: {law: epsd, friction: 0.1}}")
                .find("contact.rolling | "),
            std::string::npos);
  EXPECT_NE(error_of("{k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 1, friction: "
                     "0.3}, rolling: {law: epsd, friction: 0.1, damping: 2}}")
                .find("contact.rolling.damping | "),
            std::string::npos);
  EXPECT_NE(error_of("{k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 1, friction: "
                     "0.3}, rolling: {law: constant_torque, friction: 0.1, damping: 0.2}}")
                .find("contact.rolling.damping | "),
            std::string::npos);
  EXPECT_NE(error_of("{k_n: 1e5, e_n: 0.9, tangential: {law: linear, k_t_ratio: 1, friction: "
                     "0.3}, rolling: {law: viscous, friction: 0.1}}")
                .find("unknown law 'viscous'"),
            std::string::npos);
  const Scene ok = parse_scene(head + "contact: {k_n: 1e5, e_n: 0.9, tangential: {law: linear, "
                                      "k_t_ratio: 1, friction: 0.3}, rolling: {law: epsd, "
                                      "friction: 0.1, friction_wall: 0.2, damping: 0.3}}\n",
                               "rolling.yaml");
  EXPECT_EQ(ok.contact.rolling.law, RollingLaw::Epsd);
  EXPECT_EQ(ok.contact.rolling.friction, 0.1);
  EXPECT_EQ(ok.contact.rolling.wall_friction(), 0.2);
  EXPECT_EQ(ok.contact.rolling.damping, 0.3);
}

// --- event_rk4 with rolling resistance (doc/physics.md sections 3 and 9) --------------------

namespace {

// The scene run by event_rk4 at step dt to `end`.
Outcome run_event_rk4(Scene s, double dt, double end) {
  s.integrator = IntegratorKind::EventRk4;
  s.time_step.value = dt;
  s.end_time = end;
  return run_scene(s);
}

// log2 of the ratios of successive errors at halved steps.
std::vector<double> observed_orders(const std::vector<double>& e) {
  std::vector<double> q;
  for (std::size_t k = 0; k + 1 < e.size(); ++k)
    q.push_back(std::log2(e[k] / e[k + 1]));
  return q;
}

} // namespace

TEST(EventRk4Rolling, EpsdSpringThenCapOfASpinningSphereConvergesAtFourthOrder) {
  // A sphere spinning in place on a level floor without tangential friction (mu = 0), EPSD
  // without its dashpot: while the spring sticks, I w' = M and M' = -k_r w, so
  // w = w0 cos(W t) with W = sqrt(k_r / I) and |M| = I W w0 sin(W t); w0 is chosen so that the
  // spring reaches its cap mu_r r F_b at W t* = asin(0.8), a stick -> slip switch; then
  // w = w(t*) - (cap / I)(t - t*). The closed form is exact for the model (F_b = k_n delta0 at
  // the resting overlap, k_r = 2.25 mu_r^2 r^2 k_n constant for the linear law). event_rk4 at
  // T/10 ... T/80 (W dt = 0.14 ... 0.017): the error at the end falls as dt^4 (observed order
  // over each halving above 3.5, as the tangential switch's test asks), so the located switch
  // costs no order; measured errors are printed.
  const double mu_r = 0.05, k_n = 1e5, r = 2.5e-3;
  Scene s = on_slope(0.0, 0.0, RollingLaw::Epsd, mu_r);
  s.contact.tangential.friction = 0.0;
  s.contact.rolling.damping = 0.0;
  const double m = make_particles(s).mass[0], I = 0.4 * m * r * r;
  const double fb = k_n * (r - s.particles[0].position.z());
  const double cap = mu_r * r * fb, k_r = 2.25 * mu_r * mu_r * r * r * k_n;
  const double W = std::sqrt(k_r / I), w0 = cap / (0.8 * I * W);
  const double t_star = std::asin(0.8) / W, w_star = w0 * std::cos(W * t_star);
  const double T = t_star + 0.6 * w_star * I / cap; // before the spin stops
  const auto exact = [&](double t) {
    return t < t_star ? w0 * std::cos(W * t) : w_star - cap / I * (t - t_star);
  };
  s.particles[0].angular_velocity = Vec3(0.0, w0, 0.0);
  std::vector<double> err;
  for (int n : {10, 20, 40, 80}) {
    const Outcome o = run_event_rk4(s, T / n, T);
    err.push_back(std::abs(o.p.angular_velocity[0].y() - exact(o.time)));
    std::printf("epsd spin, T/%d: |w - closed form| %.3e rad/s (w0 %.4f)\n", n, err.back(), w0);
  }
  for (double q : observed_orders(err))
    EXPECT_GT(q, 3.5);
}

TEST(EventRk4Rolling, RollingDownAnInclineConvergesAtFourthOrderWithEitherLaw) {
  // Rolling down 10 degrees at mu_r = 0.1 < tan(theta): the rolling velocity never passes zero,
  // so model A's torque keeps its direction and is smooth, and EPSD's spring reaches its cap
  // (a located switch) after about 1e-7 s and slides on. With the tangential spring's swing
  // (omega_t = 2.5e4 rad/s) the motion is smooth between those events: against event_rk4 at
  // T/5120, the error of the speed and the spin at T/40 ... T/320 falls as dt^4 (observed order
  // over each halving above 3.5; measured 3.9 to 4.9); measured values are printed.
  const double theta = 10.0 * kPi / 180.0, T = 1e-3;
  for (RollingLaw law : {RollingLaw::ConstantTorque, RollingLaw::Epsd}) {
    const Scene s = on_slope(theta, 0.3, law, 0.1); // rolling without slip at 0.3 m/s
    const Vec3 n = s.walls[0].normal, down = Vec3::UnitY().cross(n), axis = n.cross(down);
    const Outcome ref = run_event_rk4(s, T / 5120, T);
    std::vector<double> ev, ew;
    for (int k : {40, 80, 160, 320}) {
      const Outcome o = run_event_rk4(s, T / k, T);
      ev.push_back(std::abs((o.p.velocity[0] - ref.p.velocity[0]).dot(down)));
      ew.push_back(std::abs((o.p.angular_velocity[0] - ref.p.angular_velocity[0]).dot(axis)));
      std::printf("%s incline, T/%d: |u - ref| %.3e m/s, |w - ref| %.3e rad/s\n",
                  law == RollingLaw::Epsd ? "epsd" : "constant torque", k, ev.back(), ew.back());
    }
    // The speed's error at T/320 is 2e-14 to 5e-14 m/s, at rounding (1e-16 of 0.3 m/s over
    // some 1,300 stages): its order is asserted over the halvings to T/160 only.
    const std::vector<double> qv = observed_orders(ev), qw = observed_orders(ew);
    for (std::size_t k = 0; k < qw.size(); ++k) {
      if (k + 1 < qv.size()) {
        EXPECT_GT(qv[k], 3.5) << k;
      }
      EXPECT_GT(qw[k], 3.5) << k;
    }
  }
}

TEST(EventRk4Rolling, ConstantTorqueIsExactUntilTheSpinStopsThenWithinAKick) {
  // Model A on a sphere spinning in place (mu = 0): the torque mu_r r F_b is constant while the
  // spin lasts, so RK4 integrates w = w0 - (5/2) mu_r g t / r exactly (rounding: 1e-12 rad/s).
  // The torque jumps where w_r passes zero, which event_rk4 does not locate (no state to switch;
  // doc/physics.md section 3). In the step where 0 < w < kick = M dt / I its stages see the
  // signs +, +, +, - (w - kick < 0 at the last), so w falls by 2/3 kick, to within half a kick
  // of zero; from there on the stages see -, +, -, + (w -+ kick/2 straddle zero), whose weights
  // 1, 2, 2, 1 cancel: the spin stays where it is, below half a kick, for good. An error
  // proportional to the step (first order), held still rather than chattering. Checked at
  // three steps: before the stop exact to rounding (1e-12 rad/s), after it constant and below
  // kick / 2.
  const double mu_r = 0.05, k_n = 1e5, r = 2.5e-3, w0 = 0.5;
  Scene s = on_slope(0.0, 0.0, RollingLaw::ConstantTorque, mu_r);
  s.contact.tangential.friction = 0.0;
  s.particles[0].angular_velocity = Vec3(0.0, w0, 0.0);
  const double m = make_particles(s).mass[0], I = 0.4 * m * r * r;
  const double cap = mu_r * r * k_n * (r - s.particles[0].position.z());
  const double t_stop = w0 * I / cap, T = 1.5 * t_stop;
  for (double dt : {1e-5, 5e-6, 2.5e-6}) {
    Scene run = s;
    run.integrator = IntegratorKind::EventRk4;
    run.time_step.value = dt;
    run.end_time = T;
    Simulation sim = compose(run);
    double worst_before = 0.0, worst_after = 0.0, first_after = 0.0, drift_after = 0.0;
    std::visit(
        [&](auto& e) {
          e.run(T, [&](const auto& eng) {
            const double w = eng.particles().angular_velocity[0].y(), t = eng.time();
            if (t < t_stop - dt)
              worst_before = std::max(worst_before, std::abs(w - (w0 - cap / I * t)));
            else if (t > t_stop + dt) {
              if (first_after == 0.0)
                first_after = w;
              worst_after = std::max(worst_after, std::abs(w));
              drift_after = std::max(drift_after, std::abs(w - first_after));
            }
            return true;
          });
        },
        sim);
    const double kick = cap * dt / I;
    std::printf("constant torque spin, dt %g: before the stop %.2e rad/s, after it %.3f kicks "
                "(kick %.3e rad/s)\n",
                dt, worst_before, worst_after / kick, kick);
    EXPECT_LT(worst_before, 1e-12);
    EXPECT_LT(worst_after, 0.5 * kick);
    EXPECT_LE(drift_after, 1e-12) << "the spin is held still";
  }
}

TEST(EventRk4Rolling, TheThreeSearchesGiveTheSameTrajectoryToTheLastBit) {
  // The rolling springs are written back to the tables with the tangential ones, keyed by ids:
  // the three searches agree bit for bit under event_rk4 with either rolling law.
  for (RollingLaw law : {RollingLaw::Epsd, RollingLaw::ConstantTorque}) {
    const auto box = [&](NeighborMethod method) {
      Scene s = frictional_box(method);
      s.integrator = IntegratorKind::EventRk4;
      s.contact.rolling = {law, 0.1, std::numeric_limits<double>::quiet_NaN(),
                           law == RollingLaw::Epsd ? 0.3 : 0.0};
      s.end_time = 0.03;
      return s;
    };
    int touching = 0;
    expect_every_search_gives_the_same_run(box, touching);
    std::printf("touching contacts at the end: %d\n", touching);
    EXPECT_GE(touching, 2); // spheres on the floor (measured 2 with EPSD)
  }
}
