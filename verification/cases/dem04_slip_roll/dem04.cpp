// DEM04, a sphere slipping then rolling on a rough floor (MFIX verification manual, DEM04): the
// sliding phase, the slip time and the rolling speed against the closed form
// (analytic/slip_roll.hpp), and, run as MFIX runs it, MFIX's published slip times and speeds;
// on a belt (the floor's surface at -u0, the sphere set down at rest), the same run seen from the
// belt. See README.md beside this file.
#include "analytic/slip_roll.hpp"
#include "harness/case_config.hpp"
#include "harness/mfix_table.hpp"
#include "harness/timed_run.hpp"
#include "io/scene_yaml.hpp"
#include "scene/properties.hpp"
#include "simulation/simulation.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vdem::verification {

namespace {

std::string key_of(const std::string& variant, const std::string& key) {
  return "variants." + variant + "." + key;
}

// How a variant runs the case (read from its case.yaml settings).
struct Variant {
  IntegratorKind integrator = IntegratorKind::VelocityVerlet;
  TimeStepSpec time_step;
  double g = 0;                     // m/s^2
  double end_time = 0;              // s
  bool touching = false;            // start at zero overlap (MFIX) instead of the resting overlap
  Vec3 floor_normal = Vec3::Zero(); // zero: the scene's
  bool belt = false; // the sphere at rest on the floor's surface moving at -u0 (a conveyor)
  double tol_sliding_u = 0, tol_sliding_w = 0; // m/s, rad/s
  double tol_ts_rel = 0;                       // |t_s - t_s*| / t_s*; or, touching:
  double tol_ts_omega = 0;                     // |t_s - t_s*| omega_n
  double tol_roll_rel = 0;                     // |u(t_s) - u_roll| / u0
  double tol_lever_rel = 0;                    // |u_roll - 5 u0 / 7| / u0
  double tol_stick = 0;                        // rolling phase, in sticking amplitudes
  // MFIX's tables; empty without.
  std::string scheme, times, velocities;
  double tol_vs_mfix_time = 0, tol_vs_mfix_velocity = 0, tol_mfix_omega = 0;
  bool mfix() const { return !times.empty(); }
};

// What one run measured.
struct Measured {
  double ts = std::nan("");      // slip time, interpolated, s
  double u_ts = std::nan("");    // speed at t_s, m/s
  double w_ts = std::nan("");    // spin at t_s, rad/s
  double ts_step = std::nan(""); // MFIX's way: the first step whose u - r w <= 0
  double u_step = std::nan("");  // the speed at that step
  double sliding_u = 0, sliding_w = 0;
  long sliding_steps = 0;
  double stick_u = 0, stick_slip = 0; // max over the rolling phase, in sticking amplitudes
  long rolling_steps = 0;
  double trajectory = 0; // max |u - u_exact(t)| over the run, in sticking amplitudes (study)
};

class Dem04 final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  PointRun prepare(const Point& point, const std::string& variant_name) const override {
    const Variant v = variant(variant_name);
    const Scene s = scene_for(point, v);
    return [this, point, v, s] {
      Measured m;
      PointResult result = execute(point, v, s, m, true);
      return result;
    };
  }

  StudyRun study_run(const Point& point, const std::string& variant_name,
                     const std::string& integrator, double fraction) const override {
    Variant v = variant(variant_name);
    const auto kind = integrator_from_string(integrator);
    if (!kind)
      throw std::invalid_argument("unknown integrator '" + integrator + "'");
    v.integrator = *kind;
    v.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime, fraction};
    Scene s = scene_for(point, v);
    const Reference ref = reference(s);
    // Past t_s by about 20 periods of the sticking oscillation (at mu = 0.4).
    s.end_time = 1.2 * ref.closed.slip_time();
    Measured m;
    const PointResult r = execute(point, v, s, m, false);
    const double e = m.trajectory;
    return {integrator, fraction, r.stats.dt,          r.stats.steps, r.stats.force_evaluations,
            e,          e,        r.stats.wall_seconds};
  }

private:
  Variant variant(const std::string& name) const {
    Variant v;
    v.integrator = c_.integrator(name, "integrator");
    if (c_.has(name, "time_step.rule")) {
      if (c_.text(name, "time_step.rule") != "mfix")
        throw InputError(c_.file(), key_of(name, "time_step.rule"), "unknown rule (known: mfix)");
      v.time_step = {TimeStepSpec::Kind::MfixRule, 0.0};
    } else {
      v.time_step = {TimeStepSpec::Kind::FractionOfCollisionTime,
                     c_.positive(name, "time_step.fraction_of_collision_time")};
    }
    v.g = c_.positive(name, "gravity");
    v.end_time = c_.positive(name, "end_time");
    const std::string start = c_.text(name, "start");
    if (start == "touching")
      v.touching = true;
    else if (start != "resting")
      throw InputError(c_.file(), key_of(name, "start"),
                       fmt::format("must be 'resting' or 'touching', not '{}'", start));
    const std::string floor = c_.text(name, "floor");
    if (floor == "belt")
      v.belt = true;
    else if (floor != "at_rest")
      throw InputError(c_.file(), key_of(name, "floor"),
                       fmt::format("must be 'at_rest' or 'belt', not '{}'", floor));
    if (c_.has(name, "floor_normal")) {
      const std::vector<double> n = c_.numbers(name, "floor_normal");
      if (n.size() != 3 || !(Vec3(n[0], n[1], n[2]).norm() > 0.0))
        throw InputError(c_.file(), key_of(name, "floor_normal"),
                         "must be three numbers, not all zero");
      v.floor_normal = Vec3(n[0], n[1], n[2]).normalized();
    }
    v.tol_sliding_u = c_.tolerance(name, "sliding_velocity_m_s");
    v.tol_sliding_w = c_.tolerance(name, "sliding_spin_rad_s");
    if (v.touching)
      v.tol_ts_omega = c_.tolerance(name, "slip_time_shift_times_omega_n");
    else
      v.tol_ts_rel = c_.tolerance(name, "slip_time_relative");
    v.tol_roll_rel = c_.tolerance(name, "rolling_velocity_relative");
    v.tol_lever_rel = c_.tolerance(name, "lever_vs_five_sevenths_relative");
    v.tol_stick = c_.tolerance(name, "rolling_in_sticking_amplitudes");
    if (c_.has(name, "mfix_tables")) {
      v.scheme = c_.text(name, "mfix_tables.scheme");
      v.times = c_.data_file(name, "mfix_tables.times");
      v.velocities = c_.data_file(name, "mfix_tables.velocities");
      v.tol_vs_mfix_time = c_.tolerance(name, "vs_mfix_time");
      v.tol_vs_mfix_velocity = c_.tolerance(name, "vs_mfix_velocity");
      v.tol_mfix_omega = c_.tolerance(name, "mfix_slip_time_shift_times_omega_n");
    }
    return v;
  }

  // The scene of a point: friction mu, the variant's gravity magnitude, integrator and step,
  // the floor turned to the variant's normal (everything rotated with it), the sphere re-placed
  // at the resting overlap (or touching) along the floor's normal.
  Scene scene_for(const Point& point, const Variant& v) const {
    Scene s = load_scene(c_.scene());
    s.contact.tangential.friction = s.contact.tangential.friction_wall = point.value("mu");
    const double g0 = s.gravity.norm();
    if (!(g0 > 0.0))
      throw InputError(s.source, "gravity", "DEM04 needs gravity towards a floor");
    s.gravity *= v.g / g0;
    s.integrator = v.integrator;
    s.time_step = v.time_step;
    s.end_time = v.end_time;
    s.outputs = {};
    if (s.particles.size() != 1)
      throw InputError(s.source, "particles", "DEM04 needs exactly one particle");
    if (s.walls.size() != 1)
      throw InputError(s.source, "walls", "DEM04 needs exactly one wall, the floor");
    PlaneWall& floor = s.walls[0];
    const Vec3 n0 = floor.normal.normalized();
    if ((s.gravity + s.gravity.dot(n0) * -n0).norm() > 1e-12 * v.g || s.gravity.dot(n0) >= 0.0)
      throw InputError(s.source, "gravity", "DEM04 needs gravity along the floor's -normal");
    if (v.floor_normal.norm() > 0.0) {
      const Eigen::Matrix3d rot =
          Eigen::Quaterniond::FromTwoVectors(n0, v.floor_normal).toRotationMatrix();
      s.gravity = rot * s.gravity;
      floor.point = rot * floor.point;
      floor.normal = v.floor_normal;
      for (ParticleSpec& p : s.particles) {
        p.position = rot * p.position;
        p.velocity = rot * p.velocity;
        p.angular_velocity = rot * p.angular_velocity;
      }
    }
    ParticleSpec& p = s.particles[0];
    const Vec3 n = floor.normal;
    if (std::abs(p.velocity.dot(n)) > 1e-12 * p.velocity.norm() || !(p.velocity.norm() > 0.0))
      throw InputError(s.source, "particles",
                       "DEM04 sets the sphere sliding along the floor: its velocity must be "
                       "non-zero and parallel to the floor" +
                           fmt::format(" ({} {} {}, normal {} {} {})", p.velocity.x(),
                                       p.velocity.y(), p.velocity.z(), n.x(), n.y(), n.z()));
    if (floor.surface_velocity != Vec3::Zero())
      throw InputError(s.source, "walls", "DEM04's floor is at rest (the belt variants move it)");
    // On a belt: the same motion relative to the floor's surface, from the sphere at rest.
    if (v.belt) {
      floor.surface_velocity = -p.velocity;
      p.velocity = Vec3::Zero();
    }
    // Resting: the spring holds the weight from the start, so the normal force is m g
    // throughout and the closed form's constant friction mu m g holds exactly. Touching (MFIX):
    // the undamped contact oscillates between 0 and 2 m g at omega_n = sqrt(k_n / m).
    const double mass = make_particles(s).mass[0];
    const double delta = v.touching ? 0.0 : mass * v.g / s.contact.k_n;
    p.position += (p.radius - delta - floor.signed_distance(p.position)) * n;
    s.allow_initial_overlap = true;
    validate_scene(s);
    return s;
  }

  struct Reference {
    analytic::SlipRoll closed; // with the lever r - delta/2
    Vec3 n, t, e;              // floor normal, sliding direction, spin axis n x t
    Vec3 belt;                 // the floor's surface velocity: u is taken relative to it
    double mass = 0, radius = 0, omega_n = 0, omega_t = 0;
  };

  static Reference reference(const Scene& s) {
    const Particles p = make_particles(s);
    Reference ref;
    ref.n = s.walls[0].normal;
    ref.belt = s.walls[0].surface_velocity;
    const Vec3 u0 = p.velocity[0] - ref.belt; // relative to the floor's surface
    ref.t = u0.normalized();
    ref.e = ref.n.cross(ref.t);
    ref.mass = p.mass[0];
    ref.radius = p.radius[0];
    const double g = s.gravity.norm(), k_n = s.contact.k_n;
    const double k_t = s.contact.tangential.k_t_ratio * k_n;
    const double delta = ref.mass * g / k_n; // the mean overlap, resting or oscillating about it
    const double lever = ref.radius - 0.5 * delta;
    ref.closed = {u0.norm(),
                  s.particles[0].angular_velocity.dot(ref.e),
                  s.contact.tangential.wall_friction(),
                  g,
                  ref.radius,
                  lever};
    ref.omega_n = std::sqrt(k_n / ref.mass);
    // The sticking mode: k_t (1/m + a^2/I), I = 2/5 m r^2.
    const double q = lever / ref.radius;
    ref.omega_t = std::sqrt(k_t / ref.mass * (1.0 + 2.5 * q * q));
    return ref;
  }

  PointResult execute(const Point& point, const Variant& v, const Scene& s, Measured& m,
                      bool checks) const {
    const Reference ref = reference(s);
    const analytic::SlipRoll& cf = ref.closed;
    const double a = cf.arm(), r = ref.radius, u0 = cf.u0, ts_exact = cf.slip_time();
    const double u_roll = cf.rolling_velocity();
    // The sticking oscillation (after t_s, undamped): the spring holds at most (mu m g)^2 /
    // (2 k_t), so the speed swings by at most mu g / omega_t about u_roll and the slip by
    // mu g (1 + 2.5 a^2 / r^2) / omega_t (doc/physics.md section 9).
    const double amp_u = cf.mu * cf.g / ref.omega_t;
    const double amp_slip = cf.slip_deceleration() / ref.omega_t;
    const double dt = resolve_time_step(s);

    PointResult result;
    result.point = point;
    result.table.columns = {"time_s",        "u_exact_m_s",  "u_vdem_m_s",
                            "w_exact_rad_s", "w_vdem_rad_s", "slip_m_s"};
    if (v.belt) // what the belt does to the sphere, seen from the ground
      result.table.columns.push_back("u_ground_m_s");
    const double sample_every = ts_exact / 10.0;
    double next_sample = 0.0;
    double prev_t = 0.0, prev_slip = cf.slip0(), prev_u = u0, prev_w = cf.w0;
    bool slipping = true, mfix_slipping = true;

    const auto observe = [&](const auto& en) {
      const double t = en.time();
      const Vec3 vel = en.particles().velocity[0] - ref.belt;
      const Vec3& om = en.particles().angular_velocity[0];
      const double u = vel.dot(ref.t), w = om.dot(ref.e), slip = u - a * w;
      // The study's error: the whole run against the closed form continued past t_s by the
      // sticking oscillation. At t_s the spring holds the Coulomb force mu m g and the slip is
      // zero, so afterwards the undamped spring swings as a cosine of omega_t and the speed is
      // u_roll - (mu g / omega_t) sin(omega_t (t - t_s)) (the bound the checks use is its
      // amplitude). Only meaningful from the resting overlap (constant normal force).
      const double u_exact =
          t < ts_exact ? cf.velocity(t) : u_roll - amp_u * std::sin(ref.omega_t * (t - ts_exact));
      m.trajectory = std::max(m.trajectory, std::abs(u - u_exact) / amp_u);
      if (t >= next_sample - 0.5 * dt) {
        result.table.rows.push_back({t, cf.velocity(t), u, cf.spin(t), w, slip});
        if (v.belt)
          result.table.rows.back().push_back(u + ref.belt.dot(ref.t));
        next_sample += sample_every;
      }
      if (slipping && slip <= 0.0) {
        // The slip falls linearly while sliding and turns smoothly into the sticking
        // oscillation (the spring starts from the Coulomb limit), so the zero between the last
        // two samples is located linearly; u and w are interpolated the same way.
        const double f = prev_slip / (prev_slip - slip);
        m.ts = prev_t + f * (t - prev_t);
        m.u_ts = prev_u + f * (u - prev_u);
        m.w_ts = prev_w + f * (w - prev_w);
        slipping = false;
      }
      // MFIX's detection: the first step whose slip with lever r is at or below zero.
      if (mfix_slipping && u - r * w <= 0.0) {
        m.ts_step = t;
        m.u_step = u;
        mfix_slipping = false;
      }
      if (t < ts_exact - 2.0 * dt && slipping) { // the sliding phase, where the closed form holds
        m.sliding_u = std::max(m.sliding_u, std::abs(u - cf.velocity(t)));
        m.sliding_w = std::max(m.sliding_w, std::abs(w - cf.spin(t)));
        ++m.sliding_steps;
      } else if (!slipping) {
        m.stick_u = std::max(m.stick_u, std::abs(u - u_roll) / amp_u);
        m.stick_slip = std::max(m.stick_slip, std::abs(slip) / amp_slip);
        ++m.rolling_steps;
      }
      prev_t = t;
      prev_slip = slip;
      prev_u = u;
      prev_w = w;
      return true;
    };

    run_timed(s, result.stats, [&](auto& engine) { engine.run(s.end_time, observe); });
    if (!checks)
      return result;

    if (m.sliding_steps == 0)
      m.sliding_u = m.sliding_w = std::nan("");
    if (m.rolling_steps == 0)
      m.stick_u = m.stick_slip = std::nan("");
    result.checks.push_back(at_most("sliding: max |u - u_exact| (m/s)", m.sliding_u,
                                    v.tol_sliding_u, "every step before t_s; case.yaml"));
    result.checks.push_back(at_most("sliding: max |w - w_exact| (rad/s)", m.sliding_w,
                                    v.tol_sliding_w, "every step before t_s; case.yaml"));
    if (v.touching)
      result.checks.push_back(at_most("|t_s - t_s,exact| omega_n",
                                      std::abs(m.ts - ts_exact) * ref.omega_n, v.tol_ts_omega,
                                      "the normal oscillation shifts t_s by at most 1/omega_n"));
    else
      result.checks.push_back(at_most("|t_s - t_s,exact| / t_s,exact",
                                      std::abs(m.ts - ts_exact) / ts_exact, v.tol_ts_rel,
                                      "the slip's zero located between steps; case.yaml"));
    result.checks.push_back(at_most("|u(t_s) - u_roll| / u0", std::abs(m.u_ts - u_roll) / u0,
                                    v.tol_roll_rel, "u_roll = u0 (1 - 1/(1 + 2.5 a^2/r^2))"));
    result.checks.push_back(at_most("|a w(t_s) - u_roll| / u0", std::abs(a * m.w_ts - u_roll) / u0,
                                    v.tol_roll_rel, "rolls without slip at t_s"));
    result.checks.push_back(at_most("|u_roll - 5 u0 / 7| / u0 (lever r - delta/2 vs r)",
                                    std::abs(u_roll - 5.0 * u0 / 7.0) / u0, v.tol_lever_rel,
                                    "closed form: the lever's delta/2"));
    result.checks.push_back(at_most("rolling: max |u - u_roll| / (mu g / omega_t)", m.stick_u,
                                    v.tol_stick, "the sticking oscillation's bound"));
    result.checks.push_back(at_most("rolling: max |slip| / (mu g (1 + 2.5 a^2/r^2) / omega_t)",
                                    m.stick_slip, v.tol_stick, "the sticking oscillation's bound"));
    if (v.mfix())
      mfix_checks(result, v, ref, m);
    return result;
  }

  void mfix_checks(PointResult& result, const Variant& v, const Reference& ref,
                   const Measured& m) const {
    const analytic::SlipRoll& cf = ref.closed;
    const double mu = cf.mu;
    const std::vector<double> time_row = mfix_row(v.times, v.scheme, mu);
    const std::vector<double> vel_row = mfix_row(v.velocities, v.scheme, mu);
    // MFIX's normalisation: t_s mu g / u0 (2/7 in the closed form with lever r), u / u0 (5/7).
    const double nd_time = m.ts_step * mu * cf.g / cf.u0, nd_vel = m.u_step / cf.u0;
    result.table.columns.push_back("vdem_ND_time_first_step");
    result.table.columns.push_back("mfix_ND_time");
    result.table.columns.push_back("vdem_ND_velocity_first_step");
    result.table.columns.push_back("mfix_ND_velocity");
    for (auto& row : result.table.rows) {
      row.push_back(nd_time);
      row.push_back(time_row[2]);
      row.push_back(nd_vel);
      row.push_back(vel_row[2]);
    }
    result.checks.push_back(within("closed forms: MFIX's TIME = 2/7", time_row[1], 2.0 / 7.0, 5e-9,
                                   "MFIX prints 8 decimals"));
    result.checks.push_back(within("closed forms: MFIX's TVEL = 5/7", vel_row[1], 5.0 / 7.0, 5e-9,
                                   "MFIX prints 8 decimals"));
    // MFIX's own slip time, in the bound its normal oscillation sets (its lever is r).
    const double mfix_ts = time_row[2] * cf.u0 / (mu * cf.g);
    result.checks.push_back(
        at_most("MFIX: |t_s - 2 u0 / (7 mu g)| omega_n",
                std::abs(mfix_ts - 2.0 * cf.u0 / (7.0 * mu * cf.g)) * ref.omega_n, v.tol_mfix_omega,
                "the normal oscillation's bound"));
    result.checks.push_back(within("vdem vs MFIX: t_s mu g / u0 at the first step past zero slip",
                                   nd_time, time_row[2], v.tol_vs_mfix_time,
                                   "the same set-up, scheme and step; case.yaml"));
    result.checks.push_back(within("vdem vs MFIX: u / u0 at the first step past zero slip", nd_vel,
                                   vel_row[2], v.tol_vs_mfix_velocity,
                                   "the same set-up, scheme and step; case.yaml"));
  }

  // The row (MEW, analytic, MFIX, % error) of the scheme's block for friction mu.
  static std::vector<double> mfix_row(const std::string& path, const std::string& scheme,
                                      double mu) {
    const std::vector<MfixBlock> table = read_mfix_table(path);
    const MfixBlock* block = find_mfix_block(table, {}, {{"Time Stepping Scheme", scheme}});
    if (!block)
      throw std::runtime_error(fmt::format("{}: no block for scheme {}", path, scheme));
    for (const auto& row : block->rows) {
      if (row.size() != 4)
        throw std::runtime_error(fmt::format(
            "{}: a row has {} columns, not 4 (MEW, analytic, MFIX, % error)", path, row.size()));
      if (std::abs(row[0] - mu) <= 1e-12 * mu)
        return row;
    }
    throw std::runtime_error(fmt::format("{}: no row for MEW = {}", path, mu));
  }
};

} // namespace

std::unique_ptr<Case> make_case_dem04_slip_roll(CaseConfig config) {
  return std::make_unique<Dem04>(std::move(config));
}

} // namespace vdem::verification
