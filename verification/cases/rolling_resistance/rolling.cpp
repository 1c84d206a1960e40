// ROLLING, rolling resistance on a plane (Ai, Chen, Rotter and Ooi 2011, their models A and C):
// a sphere spinning in place without tangential friction, rolling without slip on a level floor,
// rolling down an incline, and held at rest on one, on planes of several orientations. Every step
// is compared with the closed form (analytic/slip_roll.hpp and doc/physics.md section 12, with
// the contact's lever l = r - delta/2), within the springs' transients derived in README.md.
#include "analytic/slip_roll.hpp"
#include "harness/case_config.hpp"
#include "harness/geometry.hpp"
#include "harness/timed_run.hpp"
#include "io/scene_yaml.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace vdem::verification {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

enum class Motion { Spin, Roll, Incline, Rest };

// Quantity ids of a point's table (README.md lists them).
enum Row {
  kWorstError = 1, // worst |w - w(t)| (spin, rad/s) or |u - u(t)| (roll, incline, m/s)
  kRate,           // the fitted rate (slope of w or u over the run) against the closed form's
  kFiveSevenths,   // the closed form's rate with l = r (5/2 mu_r g / r, 5/7 mu_r g, ...)
  kMoved,          // at rest: largest displacement of the centre, m (reference: the bound)
  kLateSpin,       // at rest: largest |w| over the last 20 %, rad/s (reference: M dt / I)
  kSpinReversals,  // at rest: sign changes of the spin along the rolling axis
};

struct Setup {
  Motion motion = Motion::Spin;
  bool epsd = false;
  Scene scene;
  Vec3 normal, down, axis; // the plane's normal, down the slope (level: the rolling direction),
                           // the rolling axis normal x down
  double radius = 0, mass = 0, inertia = 0, lever = 0, g = 0, theta = 0, mu_r = 0;
  double w0 = 0, u0 = 0; // the start
  double rate = 0;       // closed form: dw/dt (spin) or du/dt (roll, incline), with the lever
  double rate_rigid = 0; // the same with l = r
  double allowance = 0;  // the transient bound (spin: rad/s; roll, incline: m/s; rest: m)
  double kick = 0;       // model A's M dt / I, rad/s
  double tol_spin = 0, tol_velocity = 0, tol_transient = 0, tol_late = 0, chatter_min = 0,
         chatter_max = 0;
};

class Rolling final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    Setup u;
    const std::string motion = point.option("motion");
    if (motion == "spin")
      u.motion = Motion::Spin;
    else if (motion == "roll")
      u.motion = Motion::Roll;
    else if (motion == "incline")
      u.motion = Motion::Incline;
    else if (motion == "rest")
      u.motion = Motion::Rest;
    else
      throw InputError(c_.file(), point.origin + ".motion",
                       fmt::format("must be spin, roll, incline or rest, got '{}' (point '{}')",
                                   motion, point.label));
    const std::string law = point.option("law");
    if (law != "constant_torque" && law != "epsd")
      throw InputError(
          c_.file(), point.origin + ".law",
          fmt::format("must be constant_torque or epsd, got '{}' (point '{}')", law, point.label));
    u.epsd = law == "epsd";
    u.mu_r = point.value("mu_r");
    if (!(u.mu_r > 0.0 && std::isfinite(u.mu_r)))
      throw InputError(c_.file(), point.origin + ".mu_r", "must be a finite number > 0");
    // Spinning in place has no tangential friction, so only the rolling torque acts.
    const double mu = u.motion == Motion::Spin ? 0.0 : point.value("mu");
    if (!(mu >= 0.0 && std::isfinite(mu)))
      throw InputError(c_.file(), point.origin + ".mu", "must be a finite number >= 0");
    const bool sloped = u.motion == Motion::Incline || u.motion == Motion::Rest;
    u.theta = sloped ? point.value("theta") * kDeg : 0.0;
    if (!(u.theta >= 0.0 && u.theta < 0.5 * std::numbers::pi))
      throw InputError(c_.file(), point.origin + ".theta", "must be in [0, 90) degrees");
    const double epsd_damping =
        u.epsd && u.motion == Motion::Rest ? point.value("epsd_damping") : 0.0;
    const double end = point.value("end");
    if (!(end > 0.0))
      throw InputError(c_.file(), point.origin + ".end", "must be > 0 (s)");

    u.radius = c_.positive(v, "sphere.radius");
    const double density = c_.positive(v, "sphere.density");
    u.g = c_.positive(v, "gravity");
    const std::vector<double> up = c_.numbers(v, "up");
    if (up.size() != 3 || !(Vec3(up[0], up[1], up[2]).norm() > 0.0) ||
        !std::isfinite(Vec3(up[0], up[1], up[2]).norm()))
      throw InputError(c_.file(), "settings.up (variant " + v + ")",
                       "must be a finite nonzero vector [x, y, z]");
    const double k_n = c_.positive(v, "k_n");
    const double e_n = c_.restitution(v, "e_n");
    const double k_t_ratio = c_.positive(v, "tangential.k_t_ratio");
    const double t_damping = c_.number(v, "tangential.damping");
    const double dt = c_.positive(v, "time_step");
    const double spin_speed = c_.positive(v, "spin_speed");
    const double roll_speed = c_.positive(v, "roll_speed");
    u.tol_spin = c_.tolerance(v, "spin_rad_s");
    u.tol_velocity = c_.tolerance(v, "velocity_m_s");
    u.tol_transient = c_.tolerance(v, "transient_bounds");
    u.tol_late = c_.tolerance(v, "epsd_late_spin_in_kicks");
    u.chatter_min = c_.tolerance(v, "chatter_kicks_min");
    u.chatter_max = c_.tolerance(v, "chatter_kicks_max");

    Scene s;
    s.source = c_.file();
    s.materials = {{"glass", density, 7.0e10, 0.25, std::nullopt, std::nullopt}};
    Scene one = s; // the mass as the framework computes it
    one.particles = {{Vec3::Zero(), Vec3::Zero(), u.radius, 0}};
    u.mass = make_particles(one).mass[0];
    u.inertia = 0.4 * u.mass * u.radius * u.radius;
    const double r = u.radius, m = u.mass, I = u.inertia;

    // The plane: up tilted by theta towards a horizontal direction h.
    const Vec3 U = Vec3(up[0], up[1], up[2]).normalized();
    const Vec3 h = tangent_to(U);
    u.normal = std::cos(u.theta) * U + std::sin(u.theta) * h;
    u.down = std::cos(u.theta) * h - std::sin(u.theta) * U;
    u.axis = u.normal.cross(u.down);
    s.gravity = -u.g * U;
    s.walls = {{Vec3::Zero(), u.normal, "plane"}};
    s.contact.law = NormalLaw::LinearSpringDashpot;
    s.contact.k_n = s.contact.k_n_wall = k_n;
    s.contact.e_n = s.contact.e_n_wall = e_n;
    s.contact.end_of_contact = EndOfContact::Pull;
    s.contact.tangential.law = TangentialLaw::Linear;
    s.contact.tangential.k_t_ratio = k_t_ratio;
    s.contact.tangential.damping = t_damping;
    s.contact.tangential.friction = mu;
    s.contact.rolling = {u.epsd ? RollingLaw::Epsd : RollingLaw::ConstantTorque, u.mu_r,
                         std::numeric_limits<double>::quiet_NaN(), epsd_damping};
    s.integrator = c_.integrator(v, "integrator");
    s.time_step = TimeStepSpec{TimeStepSpec::Kind::Value, dt};
    s.allow_initial_overlap = true;
    s.threads = 1;
    s.end_time = end;

    // At the resting overlap: the normal spring holds m g cos(theta), the bound F_b of both the
    // Coulomb limit and the rolling torque (R* = r on a wall).
    const double f_n = m * u.g * std::cos(u.theta);
    const double delta = f_n / k_n;
    u.lever = r - 0.5 * delta;
    const double l = u.lever;
    const double torque = u.mu_r * r * f_n; // M, the cap
    u.kick = torque * dt / I;
    const double k_r = 2.25 * u.mu_r * u.mu_r * r * r * k_n;
    const double k_t = k_t_ratio * k_n;
    // The sticking slip's oscillator: omega_t^2 = k_t (1/m + l^2 / I).
    const double omega_t = std::sqrt(k_t * (1.0 / m + l * l / I));
    // EPSD's spring ramps up to the cap M within tau = M / (k_r w0) while w ~ w0: it misses
    // M tau / 2 of angular impulse, which is M tau / (2 I) of spin when nothing else acts, and
    // (M tau / 2) l / (I + m l^2) of speed when friction holds the contact point (about the
    // contact point the rolling sphere's angular momentum is (I + m l^2) u / l).
    const auto lag = [&](double w0) { return torque * (torque / (k_r * w0)) / 2.0; };

    ParticleSpec p{(r - delta) * u.normal, Vec3::Zero(), r, 0};
    switch (u.motion) {
    case Motion::Spin:
      u.w0 = spin_speed;
      u.rate = -2.5 * u.mu_r * u.g / r; // I w' = -M, M = mu_r r m g
      u.rate_rigid = u.rate;
      // Exactly: while the spring sticks, I w' = M_k, M_k' = -k_r w, so w = w0 cos(W t),
      // W = sqrt(k_r / I); it reaches the cap at sin(x) = M / (I W w0), x = W t*, and from
      // there the spin lags w0 - (M / I) t by w0 (x sin x - (1 - cos x)), which is
      // M tau / (2 I) (1 + x^2 / 12 + ...): the linear form is short by x^2 / 12 (2.3e-5 here,
      // which event_rk4 resolves), plus spin_rad_s of rounding.
      if (u.epsd) {
        const double W = std::sqrt(k_r / I);
        const double x = std::asin(std::min(1.0, torque / (I * W * u.w0)));
        u.allowance = u.w0 * (x * std::sin(x) - (1.0 - std::cos(x))) + u.tol_spin;
      } else {
        u.allowance = 0.0;
      }
      p.angular_velocity = u.w0 * u.axis;
      break;
    case Motion::Roll:
    case Motion::Incline: {
      u.u0 = roll_speed;
      u.w0 = u.u0 / l;
      // m u' = m g sin + F, I w' = -l F - M, u = l w: u' = g (l sin - mu_r r cos) l /
      // (0.4 r^2 + l^2); level: mu_r r g l / (0.4 r^2 + l^2) against the motion.
      const double sn = std::sin(u.theta), cs = std::cos(u.theta);
      u.rate = u.g * (l * sn - u.mu_r * r * cs) * l / (0.4 * r * r + l * l);
      u.rate_rigid = 5.0 / 7.0 * u.g * (sn - u.mu_r * cs);
      // The friction the rolling needs, |F*| / m = |g sin - u'|, is a step at the start that the
      // spring takes up from zero: the speed swings about the closed form by at most
      // |F*| / (m omega_t) (doc: README, "Transients").
      u.allowance =
          std::abs(u.g * sn - u.rate) / omega_t + (u.epsd ? lag(u.w0) * l / (I + m * l * l) : 0.0);
      p.velocity = u.u0 * u.down;
      p.angular_velocity = u.w0 * u.axis;
      break;
    }
    case Motion::Rest: {
      if (!(std::tan(u.theta) <= u.mu_r && std::tan(u.theta) <= mu))
        throw InputError(c_.file(), point.origin + ".mu_r",
                         "a point at rest needs tan(theta) <= mu_r and <= mu");
      // Held, friction carries F = m g sin(theta) and the rolling spring its moment l F: the
      // centre moves by F / k_t + l^2 F / k_r statically, at most twice that while the loads
      // are taken up from zero.
      // Model A has no rolling spring: its chattering spin, at most chatter_kicks_max kicks,
      // rolls the centre by at most l times that over the run.
      const double f = m * u.g * std::sin(u.theta);
      u.allowance = 2.0 * (f / k_t + (u.epsd ? l * l * f / k_r : 0.0)) +
                    (u.epsd ? 0.0 : l * u.chatter_max * u.kick * end);
      break;
    }
    }
    s.particles = {p};
    validate_scene(s);
    u.scene = std::move(s);
    return [point, u] { return execute(point, u); };
  }

private:
  static PointResult execute(const Point& point, const Setup& u) {
    PointResult result;
    result.point = point;
    result.table.columns = comparison_columns();
    const ComparisonRows row{result.table};
    const Scene& s = u.scene;
    double worst = 0.0, moved = 0.0, late_spin = 0.0, last_w = 0.0;
    int reversals = 0;
    long samples = 0;
    // The least-squares slope of the observed w or u against t, as the closed form's plus its
    // residual's.
    double st = 0, sy = 0, stt = 0, sty = 0;
    const Vec3 x0 = s.particles[0].position;
    run_timed(s, result.stats, [&](auto& engine) {
      engine.run(s.end_time, [&](const auto& e) {
        const Particles& p = e.particles();
        const double t = e.time();
        const double w = p.angular_velocity[0].dot(u.axis);
        ++samples;
        double y = 0.0, expected = 0.0;
        if (u.motion == Motion::Spin) {
          y = w;
          expected = u.w0 + u.rate * t;
        } else if (u.motion != Motion::Rest) {
          y = p.velocity[0].dot(u.down);
          expected = u.u0 + u.rate * t;
        } else {
          moved = std::max(moved, (p.position[0] - x0).norm());
          reversals += (w > 0.0) != (last_w > 0.0);
          last_w = w;
          if (t > 0.8 * s.end_time)
            late_spin = std::max(late_spin, std::abs(w));
          return true;
        }
        worst = std::max(worst, std::abs(y - expected));
        // The residual's slope, about the middle of the run (no cancellation).
        const double tc = t - 0.5 * s.end_time, res = y - expected;
        st += tc;
        sy += res;
        stt += tc * tc;
        sty += tc * res;
        return true;
      });
    });
    result.checks.push_back(
        is_true("every step observed", samples == result.stats.steps, "the run's observer"));

    if (u.motion == Motion::Rest) {
      row(kMoved, moved, u.allowance);
      row(kLateSpin, late_spin, u.kick);
      row(kSpinReversals, reversals, 0.0);
      result.checks.push_back(at_most(
          "at rest: largest displacement of the centre (m)", moved, u.tol_transient * u.allowance,
          u.epsd ? "twice the springs' static deflections"
                 : "twice friction's deflection, and the chatter's roll"));
      if (u.epsd) {
        result.checks.push_back(at_most("model C settles: largest |w| over the last 20 % (rad/s)",
                                        late_spin, u.tol_late * u.kick,
                                        "a fraction of model A's kick M dt / I"));
      } else {
        result.checks.push_back(at_least("model A chatters: largest |w| over the last 20 % / kick",
                                         late_spin / u.kick, u.chatter_min,
                                         "the torque flips w by about M dt / I each step"));
        result.checks.push_back(at_most("model A chatters: largest |w| over the last 20 % / kick",
                                        late_spin / u.kick, u.chatter_max,
                                        "no more than about one kick"));
      }
      fmt::print("ROLLING {}: moved {:.3e} m (bound {:.3e}), late |w| {:.3e} rad/s = {:.3g} "
                 "kicks ({:.3e} rad/s), {} spin reversals in {} steps\n",
                 point.label, moved, u.allowance, late_spin, late_spin / u.kick, u.kick, reversals,
                 result.stats.steps);
      return result;
    }

    const double n = double(samples);
    const double slope = u.rate + (n * sty - st * sy) / (n * stt - st * st);
    row(kWorstError, worst, u.allowance);
    row(kRate, slope, u.rate);
    row(kFiveSevenths, u.rate, u.rate_rigid);
    const double rounding = u.motion == Motion::Spin ? u.tol_spin : u.tol_velocity;
    const char* what = u.motion == Motion::Spin ? "max |w - (w0 + w' t)| over the steps (rad/s)"
                                                : "max |u - (u0 + u' t)| over the steps (m/s)";
    result.checks.push_back(at_most(what, worst, u.tol_transient * u.allowance + rounding,
                                    "the springs' transients (README) and round-off"));
    // The least-squares slope of a curve within E of the line over [0, T] is within 3 E / T of
    // the line's: the rate is checked against the closed form with that allowance.
    const double rate_allowance = 3.0 * (u.tol_transient * u.allowance + rounding) / s.end_time;
    result.checks.push_back(within(u.motion == Motion::Spin
                                       ? "least-squares rate of w vs the closed form (rad/s^2)"
                                       : "least-squares rate of u vs the closed form (m/s^2)",
                                   slope, u.rate, rate_allowance, "3 x the allowance / T"));
    fmt::print("ROLLING {}: worst {:.3e} (allowance {:.3e}), rate {:.8g} (closed form {:.8g}, "
               "l = r {:.8g})\n",
               point.label, worst, u.allowance, slope, u.rate, u.rate_rigid);
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_case_rolling_resistance(CaseConfig config) {
  return std::make_unique<Rolling>(std::move(config));
}

} // namespace vdem::verification
