#pragma once
// The contact-law interface. A contact model is composed of a normal, a tangential and a rolling
// part (as LAMMPS's pair granular composes sub-models), each a small value type checked by a
// concept. The contact loops (contact/contact_forces.hpp) are written once for any model: they
// build the contact's geometry, pass it with the contact's persistent state, and get back the
// force and torques on both bodies and the energy stored and dissipated.
//
// Conventions. Body i is a particle; its partner j is a particle or a wall. The unit normal
// points from j to i, so a repulsive normal force on i is +F n. The relative velocity is i's
// minus j's at the contact point. A wall is a rigid partner of infinite mass and radius: m* = m_i,
// R* = r_i.
#include "base/particles.hpp"

#include <algorithm>
#include <cmath>
#include <concepts>
#include <type_traits>

namespace vdem {

// What a law may read of the two bodies in contact.
struct PairProperties {
  double m_eff = 0.0; // m_i m_j / (m_i + m_j), kg; m_i against a wall
  double r_eff = 0.0; // r_i r_j / (r_i + r_j), m; r_i against a wall
  int material_i = 0; // index into the scene's materials
  int material_j = 0; // the partner's material; 0 for a wall (walls have their own law)
};

// The contact of body i with its partner j at one instant.
struct ContactGeometry {
  Vec3 normal = Vec3::UnitZ();           // unit, from j to i
  double overlap = 0.0;                  // m, > 0 while touching
  Vec3 relative_velocity = Vec3::Zero(); // v_i - v_j at the contact point, m/s
  double lever_i = 0.0;                  // distance from i's centre to the contact point, m
  double lever_j = 0.0;                  // the same for j (0 for a wall)
  PairProperties pair;
  // Set only for a model with rolling resistance (ContactModel::has_rolling):
  Vec3 rolling_velocity = Vec3::Zero(); // w_i - w_j, rad/s
  double rolling_inertia = 0.0; // the bodies' moments about the contact point in series, kg m^2
  // d(overlap)/dt. Always inlined: in simulation.cpp's twelve instantiations of the contact
  // loops GCC 12 once left it a call in the loops once the contact-network report used it too.
  [[gnu::always_inline]] double normal_rate() const { return -normal.dot(relative_velocity); }
};

// What a contact takes out of the bodies' mechanical energy at one evaluation, by part
// (doc/physics.md section 15): powers, W, at the evaluated state, which the engine integrates over
// the step with the weights its integrator gives the accelerations. The two history springs'
// parts are what the bodies feed each spring (plus what a stiffening law adds to it): the
// engine subtracts the spring's change of energy, so that what is left is its slip.
struct ContactDissipation {
  double normal = 0.0; // W: the normal dashpot (and a clamped spring's release), (F_n - F_el) rate
  double tangential = 0.0;   // W: the tangential dashpot, eta_t |v_t|^2, sticking or sliding
  double rolling = 0.0;      // W: the rolling dashpot (epsd), or the constant torque's -M . w_r
  double stiffness = 0.0;    // W: minus the rate at which a stiffness that follows the overlap
                             // (Mindlin's k_t, Hertz's k_r) changes the springs' energy at fixed
                             // history; negative while the contact loads (the model's own work)
  double sliding = 0.0;      // W: into the tangential spring, k_t xi . v_t (+ the stiffening)
  double rolling_slip = 0.0; // W: into the rolling spring, -M_k . w_r (+ the stiffening)
};

// What a contact does over its bodies at one instant.
struct ContactResult {
  Vec3 force = Vec3::Zero();    // on i, N; j gets -force
  Vec3 torque_i = Vec3::Zero(); // N m about i's centre
  Vec3 torque_j = Vec3::Zero(); // N m about j's centre (unused for a wall)
  // Filled only by evaluate<true>:
  double stored_energy = 0.0;     // J, held by the contact's springs (normal, tangential, rolling)
  double stored_tangential = 0.0; // J, the tangential spring's part of it
  double stored_rolling = 0.0;    // J, the rolling spring's part of it
  ContactDissipation dissipated;
};

// A contact's result with what a report of the network needs besides (ForceField::
// contact_network). Only the report asks for it (ContactModel::evaluate<..., ContactReport>):
// the contact loops' ContactResult is the one they always had, so their code is unchanged.
struct ContactReport : ContactResult {
  double normal_force = 0.0; // N, the normal law's signed force on i along the normal
  bool sliding = false;      // the tangential law is at its Coulomb limit (tangential.hpp)
};

// A linear(ised) contact as the step check sees it: x'' = -omega0^2 x - 2 zeta omega0 x'.
struct LinearFrequency {
  double omega0 = 0.0; // rad/s
  double zeta = 0.0;   // damping ratio
};

// Normal laws. `impact_speed` is the largest normal approach speed the scene can produce for
// this contact (m/s): a law whose stiffness grows with overlap (Hertz) needs it to state its
// stiffest linearisation and its collision time; a linear law ignores it.
template <class L>
concept NormalContactLaw = requires(const L& law, double overlap, double rate,
                                    const PairProperties& pp, double impact_speed) {
  // Normal force magnitude, positive = repulsive, for overlap > 0.
  { law.normal_force(overlap, rate, pp) } -> std::convertible_to<double>;
  // The same before any clamp at zero, and whether the law clamps: where a clamped force
  // reaches zero inside a contact its slope jumps, an event that event_rk4 locates.
  { law.unclamped_force(overlap, rate, pp) } -> std::convertible_to<double>;
  { law.clamps() } -> std::convertible_to<bool>;
  // The elastic part of the force (the spring's, no dashpot), N: what a Coulomb limit sees
  // while a pulling dashpot makes the whole force attractive (ContactModel::friction_bound).
  { law.elastic_force(overlap, pp) } -> std::convertible_to<double>;
  // Energy held by the spring at this overlap, J.
  { law.stored_energy(overlap, pp) } -> std::convertible_to<double>;
  // Dashpot power at this overlap and rate, W.
  { law.dissipation(overlap, rate, pp) } -> std::convertible_to<double>;
  // The stiffest linear oscillation the contact can show, for the pre-run step check.
  { law.linear_frequency(pp, impact_speed) } -> std::same_as<LinearFrequency>;
  // Duration of an undamped impact at impact_speed, s (what fraction_of_collision_time uses).
  { law.collision_time(pp, impact_speed) } -> std::convertible_to<double>;
  // Whether the force continues smoothly below zero overlap (event-locating integrators act
  // with a frozen contact slightly past its end).
  { L::continues_below_zero } -> std::convertible_to<bool>;
};

// Tangential and rolling laws. `State` is the per-contact history they keep (an empty struct
// for a law without history); `has_state` says whether there is any, so that a model without
// history keeps no table at all; `exerts_torque` says whether particles must rotate.
template <class L>
concept TangentialContactLaw = std::default_initializable<typename L::State> &&
    requires(const L& law, const ContactGeometry& g, double bound, typename L::State& state,
             double dt, ContactResult& out, const PairProperties& pp) {
  { L::has_state } -> std::convertible_to<bool>;
  { L::exerts_torque } -> std::convertible_to<bool>;
  // Adds its force and torques (with kEnergies, its energies too) to out, updating state over
  // the step dt. `bound` is the normal force a Coulomb limit sees (>= 0; friction_bound).
  law.template add<true>(g, bound, state, dt, out);
  law.template add<false>(g, bound, state, dt, out);
  // The fastest tangential mode of this contact relative to the normal one, omega_t / omega_n
  // (0: none), for the pre-run step check.
  { law.frequency_ratio(pp) } -> std::convertible_to<double>;
};

template <class L>
concept RollingContactLaw = TangentialContactLaw<L>;

// No tangential or rolling resistance: frictionless contacts, no history, no torque.
struct NoTangential {
  struct State {};
  static constexpr bool has_state = false;
  static constexpr bool exerts_torque = false;
  static constexpr const char* name = "none";
  bool operator==(const NoTangential&) const = default;
  template <bool kEnergies, class Out>
  void add(const ContactGeometry&, double, State&, double, Out&) const {}
  double frequency_ratio(const PairProperties&) const { return 0.0; }
};
using NoRolling = NoTangential;

// A tangential law at one contact geometry: its spring and dashpot, and its friction coefficient.
struct SpringDashpot {
  double k_t = 0.0;   // N/m
  double eta_t = 0.0; // N s/m
  double mu = 0.0;
};

// The relative velocity at the contact point in the tangent plane.
inline Vec3 tangential_velocity(const ContactGeometry& g) {
  return g.relative_velocity - g.relative_velocity.dot(g.normal) * g.normal;
}
// The history carried into the current tangent plane: projected, and rescaled to its length.
inline Vec3 into_tangent_plane(Vec3 xi, const Vec3& n) {
  if (const double len2 = xi.squaredNorm(); len2 > 0.0) {
    xi -= xi.dot(n) * n;
    if (const double in_plane2 = xi.squaredNorm(); in_plane2 > 0.0)
      xi *= std::sqrt(len2 / in_plane2);
  }
  return xi;
}

// What event_rk4 integrates of a frozen contact (doc/physics.md section 3): the displacement xi
// is a state whose rate is the tangential velocity, and the contact keeps its mode (stick or
// slide) between events. Sticking, the force is the spring and dashpot without the Coulomb
// limit (continued past it until the event is located); sliding, it is the limit along the
// direction u (unit, in the tangent plane) the slide started with.
struct FrozenTangential {
  Vec3 xi = Vec3::Zero();
  Vec3 u = Vec3::Zero();
  bool slides = false;
};

// The torques of a tangential force ft at the contact point: both -lever (n x F_t).
inline void add_tangential_force(const ContactGeometry& g, const Vec3& ft, ContactResult& out) {
  out.force += ft;
  const Vec3 nxf = g.normal.cross(ft);
  out.torque_i -= g.lever_i * nxf;
  out.torque_j -= g.lever_j * nxf;
}

// The trial force -k_t xi - eta_t v_t of a history xi (already in the tangent plane).
inline Vec3 trial_force(const SpringDashpot& s, const Vec3& xi, const Vec3& vt) {
  return -s.k_t * xi - s.eta_t * vt;
}
// The history that makes spring + dashpot equal the force ft (the reset at the Coulomb limit).
inline Vec3 history_holding(const SpringDashpot& s, const Vec3& ft, const Vec3& vt) {
  return s.k_t > 0.0 ? Vec3(-(ft + s.eta_t * vt) / s.k_t) : Vec3::Zero();
}

// A contact model: one normal, one tangential and one rolling law. Its State is the history of
// one contact; a frictionless model's is empty and carries no table.
template <NormalContactLaw Normal, TangentialContactLaw Tangential = NoTangential,
          RollingContactLaw Rolling = NoRolling>
struct ContactModel {
  Normal normal;
  Tangential tangential{};
  Rolling rolling{};

  struct State {
    [[no_unique_address]] typename Tangential::State tangential;
    [[no_unique_address]] typename Rolling::State rolling;
  };
  static constexpr bool has_state = Tangential::has_state || Rolling::has_state;
  static constexpr bool exerts_torque = Tangential::exerts_torque || Rolling::exerts_torque;
  static constexpr bool has_rolling = !std::is_same_v<Rolling, NoRolling>;
  static constexpr bool continues_below_zero = Normal::continues_below_zero;

  bool operator==(const ContactModel&) const = default;

  // The normal force a Coulomb limit sees, >= 0. With a clamped law, the force itself. With
  // `pull`, the spring's part only: the dashpot's c(delta) d(delta)/dt integrates to zero over a
  // contact that starts and ends at zero overlap, so the bound's impulse equals the normal
  // impulse m (1 + e) v_n and a contact that slides throughout changes the tangential velocity
  // by exactly mu (1 + e) v_n, as rigid-body impact theory says; bounding by the whole force
  // clipped at zero would add mu times the attractive tail's impulse (doc/physics.md).
  double friction_bound(const ContactGeometry& g, double fn) const {
    return normal.clamps() ? std::max(fn, 0.0)
                           : std::max(normal.elastic_force(g.overlap, g.pair), 0.0);
  }

  // The contact's force, torques and (with kEnergies) energies; a law with history advances
  // `state` over the step dt. The contact loops ask for no energies, so they cost nothing there.
  // Whether the normal force acts at this state: always, unless the law clamps it and its
  // expression is not positive (the contact still touches, with zero force).
  bool normal_acts(const ContactGeometry& g) const {
    return !normal.clamps() || normal.unclamped_force(g.overlap, g.normal_rate(), g.pair) > 0.0;
  }

  // kContinued: the normal force without its clamp, continued smoothly, as a frozen contact
  // that acts (normal_acts) uses it between the events that event_rk4 locates.
  // Out: ContactResult, or ContactReport for a report of the network (also its normal force and
  // the tangential law's sliding flag).
  template <bool kEnergies = true, bool kContinued = false, class Out = ContactResult>
  Out evaluate(const ContactGeometry& g, State& state, double dt) const {
    Out out;
    const double rate = g.normal_rate();
    const double fn = kContinued ? normal.unclamped_force(g.overlap, rate, g.pair)
                                 : normal.normal_force(g.overlap, rate, g.pair);
    out.force = fn * g.normal;
    if constexpr (std::is_same_v<Out, ContactReport>)
      out.normal_force = fn;
    if constexpr (kEnergies) {
      // Hertz's delta^(5/2) has no value below zero; a frozen contact acts there at delta 0.
      const double d = std::max(g.overlap, 0.0);
      out.stored_energy =
          normal.stored_energy(Normal::continues_below_zero ? g.overlap : d, g.pair);
      // What the bodies lose to the normal force less what its spring stores, for the force
      // that acts (clamped or continued).
      out.dissipated.normal = (fn - normal.elastic_force(g.overlap, g.pair)) * rate;
    }
    if constexpr (!std::is_same_v<Tangential, NoTangential> ||
                  !std::is_same_v<Rolling, NoRolling>) {
      const double bound = friction_bound(g, fn);
      if constexpr (!std::is_same_v<Tangential, NoTangential>)
        tangential.template add<kEnergies>(g, bound, state.tangential, dt, out);
      if constexpr (!std::is_same_v<Rolling, NoRolling>)
        rolling.template add<kEnergies>(g, bound, state.rolling, dt, out);
    }
    (void)state, (void)dt;
    return out;
  }

  // What event_rk4 carries of a contact's history: a tangential law with a state that says its
  // spring and dashpot (springs()), and with it a rolling law that gives its frozen torque
  // (RollingResistance::frozen_torque), or none.
  static constexpr bool carries_rolling_history =
      has_rolling && requires(const Rolling& r, const ContactGeometry& g, const Vec3& v, Vec3& o) {
    { r.frozen_torque(g, 0.0, v, v, false, o) } -> std::same_as<Vec3>;
  };
  static constexpr bool carries_tangential_history =
      Tangential::has_state && (!has_rolling || carries_rolling_history) &&
      requires(const Tangential& t, const ContactGeometry& g) {
    { t.springs(g) } -> std::same_as<SpringDashpot>;
  };

  // The Coulomb limit and the trial force of a frozen contact at geometry g with history xi,
  // the normal force continued as a frozen contact that acts has it.
  struct Trial {
    Vec3 force; // -k_t xi - eta_t v_t, xi taken into the tangent plane
    double cap; // mu F_b, N
    Vec3 xi;    // xi in the tangent plane
    Vec3 vt;    // the tangential velocity
    SpringDashpot springs;
  };
  Trial trial(const ContactGeometry& g, const Vec3& xi) const requires carries_tangential_history {
    const double fn = normal.unclamped_force(g.overlap, g.normal_rate(), g.pair);
    const SpringDashpot s = tangential.springs(g);
    const Vec3 in_plane = into_tangent_plane(xi, g.normal);
    const Vec3 vt = tangential_velocity(g);
    return {trial_force(s, in_plane, vt), s.mu * friction_bound(g, fn), in_plane, vt, s};
  }

  // A frozen contact that acts, for event_rk4: the normal force continued (kContinued), and the
  // tangential force of its mode (FrozenTangential); xi_rate receives the rate of its history.
  ContactResult evaluate_frozen(const ContactGeometry& g, const FrozenTangential& f,
                                Vec3& xi_rate) const requires carries_tangential_history {
    ContactResult out;
    const double fn = normal.unclamped_force(g.overlap, g.normal_rate(), g.pair);
    out.force = fn * g.normal;
    const SpringDashpot s = tangential.springs(g);
    const Vec3 vt = tangential_velocity(g);
    xi_rate = vt;
    Vec3 ft;
    if (f.slides) {
      const Vec3 u = into_tangent_plane(f.u, g.normal);
      ft = s.mu * friction_bound(g, fn) * u;
    } else {
      ft = trial_force(s, into_tangent_plane(f.xi, g.normal), vt);
    }
    add_tangential_force(g, ft, out);
    return out;
  }

  // The rolling spring of a frozen contact (EPSD) at geometry g with history mk, the normal
  // force continued: mk in the tangent plane at its length, the cap mu_r R* F_b and the rate
  // -k_r w_r.
  struct RollingTrial {
    Vec3 m_k;   // N m
    double cap; // N m
    Vec3 rate;  // N m / s
  };
  RollingTrial rolling_trial(const ContactGeometry& g,
                             const Vec3& mk) const requires carries_rolling_history {
    const double fn = normal.unclamped_force(g.overlap, g.normal_rate(), g.pair);
    const Vec3 in_plane = into_tangent_plane(mk, g.normal);
    return {in_plane, rolling.mu_r * g.pair.r_eff * friction_bound(g, fn),
            -rolling.rolling_stiffness(g) * Rolling::rolling_in_plane(g)};
  }
  // Adds the frozen rolling torque of its mode (f: the spring m_k, the slide's direction u) to
  // out as a couple; mk_rate receives the spring's rate.
  void add_frozen_rolling(const ContactGeometry& g, const FrozenTangential& f, Vec3& mk_rate,
                          ContactResult& out) const requires carries_rolling_history {
    const double fn = normal.unclamped_force(g.overlap, g.normal_rate(), g.pair);
    const Vec3 m = rolling.frozen_torque(g, friction_bound(g, fn), f.xi, f.u, f.slides, mk_rate);
    out.torque_i += m;
    out.torque_j -= m;
  }

  // The stiffest linear mode of this contact: the normal one, or a faster tangential one.
  LinearFrequency linear_frequency(const PairProperties& pp, double impact_speed) const {
    LinearFrequency f = normal.linear_frequency(pp, impact_speed);
    const double ratio = std::max(tangential.frequency_ratio(pp), rolling.frequency_ratio(pp));
    if (ratio > 1.0)
      f.omega0 *= ratio;
    return f;
  }
  double collision_time(const PairProperties& pp, double impact_speed) const {
    return normal.collision_time(pp, impact_speed);
  }
};

} // namespace vdem
