#include "analytic/oblique_impact.hpp"

#include "analytic/impact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vdem::analytic {

namespace {

// overlap, its rate, v_t, w1, w2, xi, integral of v_s
using State = std::array<double, 7>;
enum { D, DD, VT, W1, W2, XI, DISP };

double zeta_of(double e_n) {
  const double ln_e = std::log(e_n);
  return -ln_e / std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
}

// The contact's forces and rates, written from the formulas of the header.
struct Model {
  const ObliqueContact& c;
  double m = 0.0, inv_m = 0.0, r_eff = 0.0;
  double r1 = 0.0, inv_i1 = 0.0, r2 = 0.0, inv_i2 = 0.0;
  bool spin2 = false;            // the partner is a sphere (a wall does not turn)
  double eta_n = 0.0;            // linear normal dashpot, N s/m
  double big_k = 0.0, c_h = 0.0; // Hertz: K and the dashpot's coefficient of delta^(1/4)
  bool clamp = false;

  Model(const ObliqueContact& contact, const Sphere& a, const Sphere& b)
      : c(contact), m(effective_mass(a, b)), inv_m(1.0 / m), r_eff(effective_radius(a, b)),
        r1(a.radius), inv_i1(2.5 / (a.mass * a.radius * a.radius)), r2(b.radius),
        inv_i2(std::isfinite(b.mass) ? 2.5 / (b.mass * b.radius * b.radius) : 0.0),
        spin2(std::isfinite(b.mass)), clamp(contact.end == EndOfContact::Clamp) {
    const double zeta = zeta_of(c.e_n);
    eta_n = 2.0 * zeta * std::sqrt(m * c.k_n);
    big_k = 4.0 / 3.0 * c.e_star * std::sqrt(r_eff);
    c_h = 2.0 * std::sqrt(5.0 / 6.0) * zeta * std::sqrt(2.0 * c.e_star * std::sqrt(r_eff) * m);
  }

  double elastic(double d) const {
    if (d <= 0.0)
      return 0.0;
    return c.hertz ? big_k * d * std::sqrt(d) : c.k_n * d;
  }
  double unclamped(double d, double r) const {
    if (!c.hertz)
      return c.k_n * d + eta_n * r;
    return d <= 0.0 ? 0.0 : big_k * d * std::sqrt(d) + c_h * std::sqrt(std::sqrt(d)) * r;
  }
  double normal(double d, double r) const {
    const double f = unclamped(d, r);
    return clamp ? std::max(f, 0.0) : f;
  }
  double bound_force(double d, double r) const {
    const double f = unclamped(d, r);
    if (clamp)
      return std::max(f, 0.0);
    switch (c.bound) {
    case FrictionBound::AbsoluteForce:
      return std::abs(f);
    case FrictionBound::PositiveForce:
      return std::max(f, 0.0);
    case FrictionBound::Convention:
      break;
    }
    return elastic(d);
  }
  // d/dt of the bound force along the motion, for the slip -> stick test.
  double bound_rate(double d, double r) const {
    const double rr = -normal(d, r) * inv_m; // delta''
    const double elastic_rate =
        c.hertz ? (d > 0.0 ? 1.5 * big_k * std::sqrt(d) * r : 0.0) : c.k_n * r;
    double dashpot_rate = eta_n * rr;
    if (c.hertz)
      dashpot_rate =
          d > 0.0 ? c_h * (0.25 * r * r / std::pow(d, 0.75) + std::pow(d, 0.25) * rr) : 0.0;
    const double f = unclamped(d, r), f_rate = elastic_rate + dashpot_rate;
    if (clamp)
      return f > 0.0 ? f_rate : 0.0;
    switch (c.bound) {
    case FrictionBound::AbsoluteForce:
      return f >= 0.0 ? f_rate : -f_rate;
    case FrictionBound::PositiveForce:
      return f > 0.0 ? f_rate : 0.0;
    case FrictionBound::Convention:
      break;
    }
    return elastic_rate;
  }
  double k_t(double d) const {
    if (!c.hertz)
      return c.k_t;
    return d > 0.0 ? 8.0 * c.g_star * std::sqrt(r_eff * d) : 0.0;
  }
  double k_t_rate(double d, double r) const { // dk_t/dt
    return c.hertz && d > 0.0 ? 4.0 * c.g_star * std::sqrt(r_eff / d) * r : 0.0;
  }
  double eta_t(double d) const {
    if (!c.hertz)
      return c.tangential_damping;
    return d > 0.0 ? c.tangential_damping * std::sqrt(std::sqrt(d)) : 0.0;
  }
  double eta_t_rate(double d, double r) const {
    return c.hertz && d > 0.0 ? 0.25 * c.tangential_damping * r / std::pow(d, 0.75) : 0.0;
  }
  double lever1(double d) const { return r1 - 0.5 * d; }
  double lever2(double d) const { return spin2 ? r2 - 0.5 * d : 0.0; }
  double slip(const State& y) const {
    return y[VT] - lever1(y[D]) * y[W1] - (spin2 ? lever2(y[D]) * y[W2] : 0.0);
  }
  // k_t xi + eta_t v_s: minus the trial tangential force.
  double spring_and_dashpot(const State& y) const {
    return k_t(y[D]) * y[XI] + eta_t(y[D]) * slip(y);
  }
  // In slip (direction s) the force is -s mu F_b, and xi the displacement that, with the
  // dashpot, gives it: xi = (s mu F_b - eta_t v_s) / k_t (0 where there is no spring).
  double slip_spring(const State& y, int s) const {
    const double kt = k_t(y[D]);
    if (kt <= 0.0)
      return 0.0;
    return (s * c.mu * bound_force(y[D], y[DD]) - eta_t(y[D]) * slip(y)) / kt;
  }
  double tangential(const State& y, bool sticking, int s) const {
    return sticking ? -spring_and_dashpot(y) : -s * c.mu * bound_force(y[D], y[DD]);
  }
  double slip_compliance(double d) const { // d(v_s)/dt per unit F_t
    const double l1 = lever1(d), l2 = lever2(d);
    return inv_m + l1 * l1 * inv_i1 + (spin2 ? l2 * l2 * inv_i2 : 0.0);
  }
  State rate(const State& y, bool sticking, int s) const {
    const double ft = tangential(y, sticking, s);
    const double vs = slip(y);
    return {y[DD],
            -normal(y[D], y[DD]) * inv_m,
            ft * inv_m,
            -lever1(y[D]) * ft * inv_i1,
            spin2 ? -lever2(y[D]) * ft * inv_i2 : 0.0,
            sticking ? vs : 0.0,
            vs};
  }
  // Sliding in direction s goes on while s (k_t xi + eta_t v_s), moved as if sticking, would
  // grow faster than mu F_b: its rate minus the bound's (the force is continuous at a switch,
  // so v_s' is the same in both modes there).
  double slip_margin_rate(const State& y, int s) const {
    const double d = y[D], r = y[DD], vs = slip(y);
    const double ft = -s * c.mu * bound_force(d, r);
    const double vs_rate = ft * slip_compliance(d) + 0.5 * r * (y[W1] + (spin2 ? y[W2] : 0.0));
    const double trial_rate =
        k_t_rate(d, r) * y[XI] + k_t(d) * vs + eta_t_rate(d, r) * vs + eta_t(d) * vs_rate;
    return s * trial_rate - c.mu * bound_rate(d, r);
  }
  double energy(const State& y) const {
    const double d = std::max(y[D], 0.0);
    const double kinetic = 0.5 * m * (y[DD] * y[DD] + y[VT] * y[VT]) +
                           0.5 * y[W1] * y[W1] / inv_i1 +
                           (spin2 ? 0.5 * y[W2] * y[W2] / inv_i2 : 0.0);
    const double normal_energy = c.hertz ? 0.4 * big_k * d * d * std::sqrt(d) : 0.5 * c.k_n * d * d;
    return kinetic + normal_energy + 0.5 * k_t(d) * y[XI] * y[XI];
  }
  double kinetic(const State& y) const {
    return 0.5 * m * (y[DD] * y[DD] + y[VT] * y[VT]) + 0.5 * y[W1] * y[W1] / inv_i1 +
           (spin2 ? 0.5 * y[W2] * y[W2] / inv_i2 : 0.0);
  }
};

} // namespace

bool sticks_at_first_touch(const ObliqueContact& c, const Sphere& a, const Sphere& b,
                           const Incidence& in) {
  const double vs = std::abs(incident_slip(a, b, in));
  const Model model(c, a, b);
  // With clamp and a normal dashpot, F_b starts at the dashpot's value: the dashpots compare.
  // Otherwise F_b starts from zero, a tangential dashpot's jump is taken up at once by the reset
  // of xi, and the springs compare.
  if (c.end == EndOfContact::Clamp && c.e_n < 1.0) {
    const double normal_dashpot = c.hertz ? model.c_h : model.eta_n;
    return c.tangential_damping * vs <= c.mu * normal_dashpot * in.v_n;
  }
  if (c.hertz)
    return 8.0 * c.g_star * vs <= c.mu * 4.0 / 3.0 * c.e_star * in.v_n;
  return c.k_t * vs <= c.mu * c.k_n * in.v_n;
}

ObliqueOutcome integrate_oblique_impact(const ObliqueContact& c, const Sphere& a, const Sphere& b,
                                        const Incidence& in, double steps_per_scale,
                                        std::vector<ContactSample>* history) {
  const bool stiff = c.hertz ? c.e_star > 0.0 && c.g_star > 0.0 : c.k_n > 0.0 && c.k_t > 0.0;
  const bool bodies = a.mass > 0.0 && a.radius > 0.0 && std::isfinite(a.mass) &&
                      std::isfinite(a.radius) && b.mass > 0.0 && b.radius > 0.0 &&
                      std::isfinite(b.mass) == std::isfinite(b.radius);
  if (!(in.v_n > 0.0) || !(steps_per_scale > 0.0) || !(c.e_n > 0.0 && c.e_n <= 1.0) ||
      !(c.mu >= 0.0) || !(c.tangential_damping >= 0.0) || !stiff || !bodies)
    throw std::invalid_argument(
        "integrate_oblique_impact: needs v_n > 0, steps_per_scale > 0, e_n in (0, 1], mu >= 0, "
        "eta_t >= 0, positive stiffnesses (k_n, k_t or E*, G*), and a sphere 1 of finite positive "
        "mass and radius against a sphere or a wall (both infinite)");
  const Model model(c, a, b);
  const bool clamp = model.clamp;
  const auto step = [&](const State& y, double h, bool sticking, int s) {
    const auto add = [](const State& u, const State& k, double f) {
      State out;
      for (std::size_t i = 0; i < u.size(); ++i)
        out[i] = u[i] + f * k[i];
      return out;
    };
    const State k1 = model.rate(y, sticking, s);
    const State k2 = model.rate(add(y, k1, 0.5 * h), sticking, s);
    const State k3 = model.rate(add(y, k2, 0.5 * h), sticking, s);
    const State k4 = model.rate(add(y, k3, h), sticking, s);
    State out;
    for (std::size_t i = 0; i < y.size(); ++i)
      out[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    if (!sticking)
      out[XI] = model.slip_spring(out, s);
    return out;
  };
  const auto ended = [&](const State& y) {
    return y[D] <= 0.0 || (clamp && y[DD] < 0.0 && model.unclamped(y[D], y[DD]) <= 0.0);
  };
  const auto exceeds = [&](const State& y) {
    return std::abs(model.spring_and_dashpot(y)) > c.mu * model.bound_force(y[D], y[DD]);
  };
  // The smallest h in (0, h_max] after which pred holds (it holds at h_max), to round-off.
  const auto locate = [&](const State& y, double h_max, bool sticking, int s, auto pred) {
    double lo = 0.0, hi = h_max;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi)
        break;
      (pred(step(y, mid, sticking, s)) ? hi : lo) = mid;
    }
    return hi;
  };

  const double t_scale = c.hertz ? hertz_impact(in.v_n, model.m, model.r_eff, c.e_star).contact_time
                                 : std::numbers::pi * std::sqrt(model.m / c.k_n);
  const double h_max = t_scale / steps_per_scale, h_min = 1e-9 * h_max;
  const double grade = 2.0 / steps_per_scale; // a step is at most this fraction of delta/|delta'|
  ObliqueOutcome out;
  State y{0.0, in.v_n, in.v_t, in.w1, model.spin2 ? in.w2 : 0.0, 0.0, 0.0};
  out.energy_in = model.kinetic(y);
  out.max_energy = model.energy(y);
  bool sticking = true, first_phase_seen = false;
  int s = 0;
  double t = 0.0;
  const auto record = [&](const State& u, double time) {
    out.max_energy = std::max(out.max_energy, model.energy(u));
    out.max_overlap = std::max(out.max_overlap, u[D]);
    if (history)
      history->push_back({time, u[D], model.normal(u[D], u[DD]),
                          c.mu * model.bound_force(u[D], u[DD]), model.tangential(u, sticking, s),
                          u[XI], u[DISP], sticking});
  };
  record(y, 0.0);
  while (out.steps < 100'000'000) {
    const double h =
        c.hertz ? (y[DD] == 0.0 ? h_max : std::clamp(grade * y[D] / std::abs(y[DD]), h_min, h_max))
                : h_max;
    const State next = step(y, h, sticking, s);
    ++out.steps;
    const bool end_hit = ended(next);
    const bool switch_hit = sticking ? exceeds(next) : model.slip_margin_rate(next, s) < 0.0;
    if (!end_hit && !switch_hit) {
      if (!first_phase_seen)
        out.sticks_first = sticking, first_phase_seen = true;
      y = next;
      t += h;
      record(y, t);
      continue;
    }
    const double h_end = end_hit ? locate(y, h, sticking, s, ended) : h + 1.0;
    const auto switches = [&](const State& u) {
      return sticking ? exceeds(u) : model.slip_margin_rate(u, s) < 0.0;
    };
    const double h_switch = switch_hit ? locate(y, h, sticking, s, switches) : h + 1.0;
    if (h_end <= h_switch) {
      const State e = step(y, h_end, sticking, s);
      if (!first_phase_seen)
        out.sticks_first = sticking;
      t += h_end;
      record(e, t);
      out.force_time = t;
      out.v_n = -e[DD];
      out.v_t = e[VT];
      out.w1 = e[W1];
      out.w2 = e[W2];
      out.slip = e[VT] - a.radius * e[W1] - (model.spin2 ? b.radius * e[W2] : 0.0);
      out.normal_impulse = model.m * (out.v_n + in.v_n);
      out.tangential_impulse = model.m * (e[VT] - in.v_t);
      out.centre_angle = std::atan2(out.v_t, out.v_n);
      out.contact_point_angle = std::atan2(out.slip, out.v_n);
      out.energy_out = model.kinetic(e);
      return out;
    }
    y = step(y, h_switch, sticking, s);
    if (!first_phase_seen && h_switch > 1e-12 * t_scale)
      out.sticks_first = sticking, first_phase_seen = true;
    t += h_switch;
    if (sticking) {
      const double f = model.spring_and_dashpot(y);
      s = f > 0.0 ? 1 : f < 0.0 ? -1 : (model.slip(y) >= 0.0 ? 1 : -1);
      y[XI] = model.slip_spring(y, s);
    }
    sticking = !sticking;
    if (++out.mode_changes > 100'000)
      throw std::runtime_error("integrate_oblique_impact: stick and slip chatter");
    record(y, t);
  }
  throw std::runtime_error("integrate_oblique_impact: the contact did not end within 1e8 steps");
}

} // namespace vdem::analytic
