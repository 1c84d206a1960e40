// THORNTON, the oblique impact of Thornton, Cummins and Cleary (2011): an elastic (or damped)
// sphere strikes a rigid wall at 5 m/s and 1 to 45 degrees from the normal, with Coulomb friction
// and without gravity. The normalised rebound slip psi2 and spin Omega, the rebound angles and the
// tangential restitution are checked against an independent fine integration of the same contact
// at every angle, and against rigid-body theory where the contact slides throughout; at the loop
// angle (5 degrees) the tangential force against the tangential displacement is compared with the
// integration's history at every step of the contact. README.md beside this file says why each
// limit is what it is.
#include "analytic/impact.hpp"
#include "analytic/oblique_impact.hpp"
#include "contact/hertz.hpp"
#include "contact/tangential.hpp"
#include "harness/case_config.hpp"
#include "io/scene_yaml.hpp"
#include "oblique/oblique_runs.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace vdem::verification {

namespace {

using oblique::kDeg;

// One step of the simulated contact: time since first touch, F_t on the sphere along t, and the
// tangential displacement (the integral of the slip at the contact point since first touch).
struct LoopSample {
  double time = 0, force = 0, displacement = 0;
};

// The observables of one impact in the wall's frame (oblique_runs.hpp) and the loop.
struct Observed : oblique::Observed {
  double centre_angle = 0, contact_point_angle = 0; // deg
  std::vector<LoopSample> loop;                     // filled at the loop angle only
};

// Quantity ids of a point's table (README.md lists them).
enum Row {
  kPsi1 = 1,         // psi1 = 2 tan(theta) / (mu (1 + e)), the input (both columns alike)
  kPsi2,             // 2 v_s' / (mu (1 + e) v_n)
  kOmega,            // 2 r w' / (mu (1 + e) v_n)
  kCentreAngle,      // rebound angle of the centre, deg
  kContactAngle,     // rebound angle of the contact point, deg
  kSpin,             // r w' / v
  kTangentialRatio,  // v_t' / v_t
  kNormalRatio,      // v_n' / v_n
  kRigidTangential,  // v_t' / v against rigid-body theory (sliding throughout only)
  kRigidOmega,       // Omega against rigid theory's 5 (sliding throughout only)
  kLoopForce,        // the loop: worst |F_t - F_t,ref| over the steps, N (reference column: limit)
  kLoopDisplacement, // the loop: worst |D - D_ref|, m (reference column: limit)
  kReferenceModes,   // the integration's stick/slip switches (simulated column: the count;
                     // reference column: 1 if it sticks at first touch)
  kLoopSampleD = 20, // the loop's samples, in pairs at one time: D (m), then F_t (N)
  kLoopSampleF
};

struct Setup {
  bool hertz = false;
  bool loop = false;
  double theta = 0;  // rad
  double speed = 0;  // m/s
  double radius = 0; // m
  double e_n = 1.0;
  double dt = 0;      // s
  double t_touch = 0; // s, first touch (no gravity: gap / v_n)
  // The sphere on the wall (oblique_runs.hpp): n the wall's normal, t along the incident
  // tangential velocity, spins along n x t.
  oblique::Impact impact;
  double reference_steps = 0;
  long loop_samples = 0; // rows of the loop in the table (tools/plots/thornton_loop.py)
  oblique::PlaneTolerances tol;
  double tol_psi2 = 0, tol_omega = 0, tol_loop_force = 0, tol_loop_displacement = 0;
};

// The reference history's value at time t (linear between its samples, which include every
// stick/slip switch the integration located).
template <class Get>
double history_at(const std::vector<analytic::ContactSample>& h, double t, Get get) {
  if (t <= h.front().time)
    return get(h.front());
  if (t >= h.back().time)
    return get(h.back());
  const auto it =
      std::lower_bound(h.begin(), h.end(), t, [](const analytic::ContactSample& s, double value) {
        return s.time < value;
      });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double f = (t - lo.time) / (hi.time - lo.time);
  return get(lo) + f * (get(hi) - get(lo));
}

class Thornton final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    Setup u;
    u.hertz = oblique::read_hertz(c_, point, "linear");
    u.theta = oblique::read_theta(c_, point, false);
    const double theta_deg = point.value("theta");
    u.loop = std::abs(theta_deg - c_.positive(v, "loop_angle")) < 1e-9;
    u.loop_samples = c_.integer(v, "loop_table_samples");
    if (u.loop_samples < 0)
      throw InputError(c_.file(), "settings.loop_table_samples", "must be >= 0");

    u.radius = c_.positive(v, "sphere.radius");
    const double density = c_.positive(v, "sphere.density");
    const double youngs = c_.positive(v, "sphere.youngs_modulus");
    const double poisson = c_.number(v, "sphere.poisson_ratio");
    if (!(poisson >= 0.0 && poisson < 0.5))
      throw InputError(c_.file(), "settings.sphere.poisson_ratio", "must be in [0, 0.5)");
    u.speed = c_.positive(v, "sphere.speed");
    oblique::Impact& im = u.impact;
    im.n = oblique::read_normal(c_, v);
    const double mu = c_.positive(v, "friction");
    u.e_n = c_.restitution(v, "e_n");
    const double steps = c_.positive(v, "time_step.steps_per_contact");
    u.reference_steps = c_.positive(v, "reference_steps_per_scale");
    u.tol = oblique::read_plane_tolerances(c_, v);
    u.tol_psi2 = c_.tolerance(v, "psi2");
    u.tol_omega = c_.tolerance(v, "omega");
    u.tol_loop_force = c_.tolerance(v, "loop_force_in_step_changes");
    u.tol_loop_displacement = c_.tolerance(v, "loop_displacement_in_step_changes");

    Scene& s = im.scene;
    s.source = c_.file();
    s.materials = {{"sphere", density, youngs, poisson, std::nullopt, std::nullopt}};
    oblique::sphere_on_plane(im, u.radius);
    const double m_eff = analytic::effective_mass(im.a, im.b);
    const double r_eff = analytic::effective_radius(im.a, im.b);
    const double inf = std::numeric_limits<double>::infinity();
    const double e_star = effective_modulus(youngs, poisson, inf, 0.0);
    const double g_star = effective_shear_modulus(youngs, poisson, inf, 0.0);
    // Hertz's elastic contact time at the full speed head on (the shortest); the linear law's
    // k_n gives the same undamped half period, pi sqrt(m / k_n) = t_c.
    const double tc = analytic::hertz_impact(u.speed, m_eff, r_eff, e_star).contact_time;
    const double k_n = std::numbers::pi * std::numbers::pi * m_eff / (tc * tc);
    const double k_t = k_n * 2.0 * (1.0 - poisson) / (2.0 - poisson);

    im.contact.hertz = u.hertz;
    im.contact.k_n = k_n;
    im.contact.k_t = k_t;
    im.contact.e_star = e_star;
    im.contact.g_star = g_star;
    im.contact.e_n = u.e_n;
    im.contact.mu = mu;
    im.contact.end = EndOfContact::Pull;
    oblique::set_contact(s, im.contact);
    s.integrator = c_.integrator(v, "integrator");
    u.dt = tc / steps;
    s.time_step = TimeStepSpec{TimeStepSpec::Kind::Value, u.dt};
    if (u.hertz && u.e_n < 1.0) {
      // vdem's Mindlin dashpot, 2 sqrt(5/6) |beta| sqrt(k_t m*) with k_t = 8 G* sqrt(R* delta),
      // is the reference's coefficient times delta^(1/4) (contact/tangential.hpp).
      const double ln_e = std::log(u.e_n);
      const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
      im.contact.tangential_damping = 2.0 * std::sqrt(5.0 / 6.0) * std::abs(beta) *
                                      std::sqrt(8.0 * g_star * std::sqrt(r_eff) * m_eff);
    }
    const double gap = 0.01 * u.radius;
    oblique::place_on_plane(im, u.speed, u.theta, gap, tc);
    u.t_touch = gap / (u.speed * std::cos(u.theta));
    validate_scene(s);
    return [this, point, u] { return execute(point, u); };
  }

private:
  Observed simulate(const Setup& u, PointResult& result) const {
    const oblique::Impact& im = u.impact;
    const double r = u.radius;
    // The loop: after each step inside the contact, F_t and the displacement, the slip at the
    // contact point v_s = v_t - (r - delta/2) w integrated by the trapezoid rule from first
    // touch (the free flight's slip before the first step inside).
    std::vector<LoopSample> loop;
    double last_time = u.t_touch, last_slip = im.in.v_t, displacement = 0.0;
    bool inside = false, done = false;
    Observed o;
    static_cast<oblique::Observed&>(o) = oblique::simulate(im, result.stats, [&](const auto& e) {
      if (!u.loop || done)
        return;
      const Particles& p = e.particles();
      const double overlap = r - p.position[0].dot(im.n);
      if (!(overlap > 0.0)) {
        done = inside;
        return;
      }
      const double slip =
          p.velocity[0].dot(im.t) - (r - 0.5 * overlap) * p.angular_velocity[0].dot(im.axis);
      const double time = e.time();
      displacement += 0.5 * (slip + last_slip) * (time - last_time);
      inside = true;
      last_time = time;
      last_slip = slip;
      loop.push_back({time - u.t_touch, p.force[0].dot(im.t), displacement});
    });
    o.loop = std::move(loop);
    o.centre_angle = std::atan2(o.v_t, o.v_n) / kDeg;
    o.contact_point_angle = std::atan2(o.slip, o.v_n) / kDeg;
    return o;
  }

  // The loop's checks: every simulated step against the reference history at the same time.
  void check_loop(const Setup& u, const Observed& o, const std::vector<analytic::ContactSample>& h,
                  PointResult& result) const {
    const ComparisonRows row{result.table};
    result.checks.push_back(is_true("the loop: the reference has a history", h.size() >= 2,
                                    "integrate_oblique_impact samples every step"));
    if (h.size() < 2)
      return;
    // The scales: the largest change of the reference's F_t and displacement over one step dt.
    double max_rate = 0.0, max_slip = 0.0;
    for (std::size_t i = 1; i < h.size(); ++i) {
      const double span = h[i].time - h[i - 1].time;
      if (span > 0.0) {
        max_rate =
            std::max(max_rate, std::abs(h[i].tangential_force - h[i - 1].tangential_force) / span);
        max_slip = std::max(max_slip, std::abs(h[i].displacement - h[i - 1].displacement) / span);
      }
    }
    const double force_limit = u.tol_loop_force * max_rate * u.dt;
    const double displacement_limit = u.tol_loop_displacement * max_slip * u.dt;
    double worst_force = o.loop.empty() ? std::nan("") : 0.0;
    double worst_displacement = worst_force;
    const std::size_t every =
        u.loop_samples > 0 ? std::max<std::size_t>(1, o.loop.size() / u.loop_samples) : 0;
    for (std::size_t i = 0; i < o.loop.size(); ++i) {
      const LoopSample& x = o.loop[i];
      const double f = history_at(
          h, x.time, [](const analytic::ContactSample& c) { return c.tangential_force; });
      const double d =
          history_at(h, x.time, [](const analytic::ContactSample& c) { return c.displacement; });
      worst_force = std::max(worst_force, std::abs(x.force - f));
      worst_displacement = std::max(worst_displacement, std::abs(x.displacement - d));
      if (every > 0 && (i % every == 0 || i + 1 == o.loop.size())) {
        row(kLoopSampleD, x.displacement, d);
        row(kLoopSampleF, x.force, f);
      }
    }
    row(kLoopForce, worst_force, force_limit);
    row(kLoopDisplacement, worst_displacement, displacement_limit);
    const double contact_time = h.back().time;
    result.checks.push_back(at_least("the loop: steps inside the contact", double(o.loop.size()),
                                     0.9 * contact_time / u.dt,
                                     "the contact lasts t_contact / dt steps"));
    result.checks.push_back(at_most("the loop: max |F_t - F_t,ref(t)| over the steps (N)",
                                    worst_force, force_limit,
                                    "loop_force_in_step_changes x max |dF_t/dt|_ref x dt"));
    result.checks.push_back(at_most("the loop: max |D - D_ref(t)| over the steps (m)",
                                    worst_displacement, displacement_limit,
                                    "loop_displacement_in_step_changes x max |v_s|_ref x dt"));
    fmt::print("THORNTON loop {}: {} steps, |dF_t| {:.3e} N of {:.3e} (max |dF/dt| dt), |dD| "
               "{:.3e} m of {:.3e} (max |v_s| dt); largest |F_t| {:.3e} N\n",
               u.hertz ? "hertz" : "linear", o.loop.size(), worst_force, max_rate * u.dt,
               worst_displacement, max_slip * u.dt,
               std::max_element(h.begin(), h.end(), [](const auto& x, const auto& y) {
                 return std::abs(x.tangential_force) < std::abs(y.tangential_force);
               })->tangential_force);
  }

  PointResult execute(const Point& point, const Setup& u) const {
    const oblique::Impact& im = u.impact;
    PointResult result;
    result.point = point;
    result.table.columns = comparison_columns();
    const Observed o = simulate(u, result);
    const ComparisonRows row{result.table};
    result.checks.push_back(is_true("the impact has ended: apart and separating", o.separated,
                                    "the run lasts the approach, 3 contact times and more"));

    // The reference: the fine integration at N and 2N steps per scale, its change bounding its
    // own error.
    std::vector<analytic::ContactSample> history;
    const oblique::References refs =
        oblique::integrate_references(im, u.reference_steps, u.loop ? &history : nullptr);
    const auto& ref = refs.fine;
    const double v = u.speed, r = u.radius;
    result.checks.push_back(oblique::reference_change_over_speed(refs, v, r, u.tol.reference));

    // Thornton's normalised variables, with e the integration's v_n' / v_n (e_n for the linear
    // law; damped Hertz's restitution is close to e_n) and the full radius in the slip.
    const double e = ref.v_n / im.in.v_n;
    const double scale = im.contact.mu * (1.0 + e) * im.in.v_n;
    const double psi1 = 2.0 * im.in.v_t / scale;
    const double psi2 = 2.0 * (o.v_t - r * o.w1) / scale, psi2_ref = 2.0 * ref.slip / scale;
    const double omega = 2.0 * r * o.w1 / scale, omega_ref = 2.0 * r * ref.w1 / scale;
    row(kPsi1, psi1, psi1);
    row(kPsi2, psi2, psi2_ref);
    row(kOmega, omega, omega_ref);
    const double ref_centre = ref.centre_angle / kDeg, ref_contact = ref.contact_point_angle / kDeg;
    row(kCentreAngle, o.centre_angle, ref_centre);
    row(kContactAngle, o.contact_point_angle, ref_contact);
    row(kSpin, r * o.w1 / v, r * ref.w1 / v);
    row(kTangentialRatio, o.v_t / im.in.v_t, ref.v_t / im.in.v_t);
    row(kNormalRatio, o.v_n / im.in.v_n, ref.v_n / im.in.v_n);

    result.checks.push_back(
        within("psi2 (rebound slip) vs the fine integration", psi2, psi2_ref, u.tol_psi2, "row 2"));
    result.checks.push_back(within("Omega (rebound spin) vs the fine integration", omega, omega_ref,
                                   u.tol_omega, "row 3"));
    result.checks.push_back(within("rebound angle of the centre (deg) vs the fine integration",
                                   o.centre_angle, ref_centre, u.tol.angle, "row 4"));
    result.checks.push_back(within("rebound angle of the contact point (deg) vs the integration",
                                   o.contact_point_angle, ref_contact, u.tol.angle, "row 5"));
    result.checks.push_back(within("spin r w' / v vs the fine integration", r * o.w1 / v,
                                   r * ref.w1 / v, u.tol.spin, "row 6"));
    result.checks.push_back(within("tangential restitution v_t' / v_t vs the fine integration",
                                   o.v_t / im.in.v_t, ref.v_t / im.in.v_t, u.tol.ratio, "row 7"));
    result.checks.push_back(within("normal restitution v_n' / v_n vs the fine integration",
                                   o.v_n / im.in.v_n, ref.v_n / im.in.v_n, u.tol.normal, "row 8"));
    // Mindlin's stiffness on the whole displacement gains energy while loading (doc/physics.md
    // section 10), so the loss is compared with the integration's, not with zero.
    result.checks.push_back(within(
        "energy after / before - 1 vs the fine integration", o.energy_out / o.energy_in - 1.0,
        ref.energy_out / ref.energy_in - 1.0, u.tol.energy, "the same contact, the same loss"));

    result.table.rows.push_back(
        {double(kReferenceModes), double(ref.mode_changes), ref.sticks_first ? 1.0 : 0.0, 0.0});
    // Sliding throughout: rigid-body theory is exact for v_t' (the bound's impulse is the whole
    // normal impulse, doc/physics.md section 10) and gives Omega = 5 to the lever's delta/2.
    // Not with a tangential dashpot (damped Mindlin): its part of the trial force lets the
    // contact stick again while rigid theory slides (the integration switches 5 to 7 times at
    // every angle, README), so the theory does not describe that contact.
    const auto rigid = analytic::rigid_oblique_impact(im.a, im.b, im.in, im.contact.mu, e);
    if (rigid.slides_throughout && im.contact.tangential_damping == 0.0) {
      const double vt_rigid = im.in.v_t - im.contact.mu * (im.in.v_n + o.v_n);
      row(kRigidTangential, o.v_t / v, vt_rigid / v);
      row(kRigidOmega, omega, 5.0);
      result.checks.push_back(within("sliding throughout: v_t' / v vs rigid-body theory", o.v_t / v,
                                     vt_rigid / v, u.tol.rigid, "row 9"));
      result.checks.push_back(within("sliding throughout: the reference's v_t' vs rigid theory",
                                     ref.v_t / v, rigid.v_t / v, u.tol.reference,
                                     "the two references agree"));
      // Omega between 5 (1 - delta_max / (2 r)) and 5 (the lever is r - delta/2), psi2 then
      // psi1 - 2 - Omega: the same band shifted.
      result.checks.push_back(at_most("sliding throughout: Omega at most rigid theory's 5",
                                      omega - 5.0, u.tol_omega, "row 10"));
      result.checks.push_back(at_least("sliding throughout: Omega at least 5 (1 - d_max / 2r)",
                                       omega - 5.0 * (1.0 - ref.max_overlap / (2.0 * r)),
                                       -u.tol_omega, "the lever is at least r - delta_max / 2"));
    }
    if (u.loop)
      check_loop(u, o, history, result);
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_case_thornton_oblique_impact(CaseConfig config) {
  return std::make_unique<Thornton>(std::move(config));
}

} // namespace vdem::verification
