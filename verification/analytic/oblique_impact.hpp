#pragma once
// Oblique impact of a solid sphere on a flat wall or on another sphere, with Coulomb friction
// (doc/physics.md section 10): the rigid-body closed forms (Maw, Barber and Fawcett 1976; Thornton,
// Cummins and Cleary 2011) and an independent fine integration of one compliant contact
// (linear spring-dashpot with a Cundall-Strack tangential spring, or damped Hertz with Mindlin's
// no-slip stiffness). Nothing here calls the framework's contact laws or integrators.
//
// Frame and signs. n is the unit normal from the partner (sphere 2, or the wall) to sphere 1; t
// the tangent along which the incident relative velocity of the centres lies. v_n > 0 is the
// approach speed, v_t the tangential velocity of sphere 1 relative to 2. A spin w is the
// component of the angular velocity along n x t, the same axis for both spheres: w > 0 rolls
// sphere 1 along +t on the partner. The contact point is r_i - delta/2 from each centre; sphere
// 1's slip over the partner there is
//     v_s = v_t - (r1 - delta/2) w1 - (r2 - delta/2) w2      (a wall: v_s = v_t - (r - delta/2) w)
// and a tangential force F_t on sphere 1 (-F_t on 2) changes I_i dw_i/dt = -(r_i - delta/2) F_t.
#include "contact/linear_spring_dashpot.hpp" // EndOfContact only

#include <cmath>
#include <limits>
#include <vector>

namespace vdem::analytic {

// A solid sphere, I = 2/5 m r^2. wall() is the partner of infinite mass and radius.
struct Sphere {
  double mass = 0.0;   // kg
  double radius = 0.0; // m
};
inline Sphere wall() {
  return {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
}
// r^2 / I = 5 / (2 m): 0 for a wall, written so that no infinity meets a zero.
inline double radius_squared_over_inertia(const Sphere& s) {
  return 2.5 / s.mass;
}
inline double effective_mass(const Sphere& a, const Sphere& b) {
  return 1.0 / (1.0 / a.mass + 1.0 / b.mass);
}
inline double effective_radius(const Sphere& a, const Sphere& b) {
  return 1.0 / (1.0 / a.radius + 1.0 / b.radius);
}

// The incident relative motion (frame above).
struct Incidence {
  double v_n = 0.0; // approach speed of the centres, > 0, m/s
  double v_t = 0.0; // tangential velocity of sphere 1 relative to 2, m/s
  double w1 = 0.0;  // rad/s
  double w2 = 0.0;  // rad/s (ignored against a wall)
};
// The incident slip with the full radii (at first touch delta = 0).
inline double incident_slip(const Sphere& a, const Sphere& b, const Incidence& in) {
  const double s2 = std::isfinite(b.radius) ? b.radius * in.w2 : 0.0;
  return in.v_t - a.radius * in.w1 - s2;
}

// Rigid-body impact: normal impulse P_n = m* (1 + e) v_n, tangential impulse at most mu P_n
// against the slip. The slip changes by kappa / m* per unit tangential impulse, kappa =
// 1 + m* (r1^2/I1 + r2^2/I2), which is 7/2 for any two solid spheres (and a sphere on a wall).
struct RigidOblique {
  bool slides_throughout = false; // |v_s| >= kappa mu (1 + e) v_n: slip never stops
  double kappa = 0.0;
  double slip_in = 0.0;            // m/s
  double normal_impulse = 0.0;     // on sphere 1 along n, N s
  double tangential_impulse = 0.0; // on sphere 1 along t, N s
  double v_n = 0.0;                // separation speed e v_n
  double v_t = 0.0, w1 = 0.0, w2 = 0.0;
  double slip = 0.0; // after; 0 when the slip stops (rigid theory then rolls)
};

inline RigidOblique rigid_oblique_impact(const Sphere& a, const Sphere& b, const Incidence& in,
                                         double mu, double e) {
  RigidOblique r;
  const double m = effective_mass(a, b);
  r.kappa = 1.0 + m * (radius_squared_over_inertia(a) + radius_squared_over_inertia(b));
  r.slip_in = incident_slip(a, b, in);
  r.normal_impulse = m * (1.0 + e) * in.v_n;
  const double stop = -m * r.slip_in / r.kappa; // the impulse that brings the slip to zero
  r.slides_throughout = std::abs(stop) >= mu * r.normal_impulse;
  r.tangential_impulse = r.slides_throughout ? std::copysign(mu * r.normal_impulse, stop) : stop;
  r.v_n = e * in.v_n;
  r.v_t = in.v_t + r.tangential_impulse / m;
  // dw_i = -r_i P_t / I_i = -(5 / (2 m_i r_i)) P_t: zero for a wall.
  r.w1 = in.w1 - 2.5 / (a.mass * a.radius) * r.tangential_impulse;
  r.w2 = in.w2 - 2.5 / (b.mass * b.radius) * r.tangential_impulse;
  r.slip = r.slides_throughout ? r.slip_in + r.kappa * r.tangential_impulse / m : 0.0;
  return r;
}

// Maw, Barber and Fawcett's normalised variables as Thornton et al. write them, for an impact
// with normal speed v_n, incident slip v_s (v_s / v_n = tan theta without initial spin),
// rebound slip v_s' and rebound spin w' of a sphere of radius r:
//     psi1 = 2 v_s / (mu (1 + e) v_n),  psi2 = 2 v_s' / (mu (1 + e) v_n),
//     Omega = 2 r w' / (mu (1 + e) v_n).
// On a wall without initial spin, sliding throughout is psi1 >= 7 and gives psi2 = psi1 - 7,
// Omega = 5.
struct MbfVariables {
  double psi1 = 0.0, psi2 = 0.0, omega = 0.0;
};
inline MbfVariables mbf_variables(double v_n, double slip_in, double slip_out, double radius,
                                  double w_out, double mu, double e) {
  const double scale = mu * (1.0 + e) * v_n;
  return {2.0 * slip_in / scale, 2.0 * slip_out / scale, 2.0 * radius * w_out / scale};
}

// The compliant contact: its laws, as vdem adopts them (doc/physics.md sections 9 and 10).
//   normal, linear:  F_n = k_n delta + eta_n delta',        eta_n = 2 zeta sqrt(m* k_n)
//   normal, Hertz:   F_n = K delta^(3/2) + c delta^(1/4) delta',  K = 4/3 E* sqrt(R*),
//                    c = 2 sqrt(5/6) zeta sqrt(2 E* sqrt(R*) m*)   (zeta from e_n, section 1)
//   clamp: F_n = max(F_n, 0); pull: F_n as is while delta > 0.
//   tangential: trial F_t = -k_t xi - eta_t v_s, xi' = v_s; linear: k_t, eta_t constant;
//               Mindlin: k_t = 8 G* sqrt(R* delta), eta_t = tangential_damping delta^(1/4).
//   Coulomb: |F_t| <= mu F_b; when the trial exceeds it, F_t = mu F_b F_t/|F_t| and
//               xi = -(F_t + eta_t v_s) / k_t.
//   F_b: vdem's convention is the clamped normal force with clamp, the elastic part
//        (k_n delta or K delta^(3/2)) with pull. The other two choices (|F_n|, max(F_n, 0);
//        with clamp they equal the convention) exist only to show that they break the impulse
//        bound |P_t| <= mu P_n with pull.
enum class FrictionBound { Convention, AbsoluteForce, PositiveForce };

struct ObliqueContact {
  bool hertz = false;                // false: linear spring-dashpot and a linear spring
  double k_n = 0.0, k_t = 0.0;       // N/m (linear)
  double e_star = 0.0, g_star = 0.0; // Pa (Hertz, Mindlin)
  double e_n = 1.0;                  // restitution the normal dashpot is set from, (0, 1]
  double tangential_damping = 0.0;   // eta_t, N s/m (linear) or N s/m^(5/4) (Mindlin)
  double mu = 0.0;                   // Coulomb friction coefficient
  EndOfContact end = EndOfContact::Pull;
  FrictionBound bound = FrictionBound::Convention;
};

// Whether the contact sticks at first touch (delta = 0, xi = 0, both forces 0): it does when the
// trial tangential force grows no faster than mu F_b. Leading terms as t -> 0 (delta = v_n t,
// xi = v_s t): the dashpots (order 1 for the linear law, t^(1/4) for Hertz; the normal one only
// with clamp, since with pull F_b has no dashpot), else the springs (order t, or t^(3/2)):
//     linear:  k_t |v_s| <= mu k_n v_n,     Mindlin: 8 G* |v_s| <= mu (4/3) E* v_n,
// i.e. tan(theta) <= mu k_n / k_t with k_n the secant normal stiffness F_n / delta (Hertz:
// (4/3) E* sqrt(R* delta), with k_t = 8 G* sqrt(R* delta)).
bool sticks_at_first_touch(const ObliqueContact& c, const Sphere& a, const Sphere& b,
                           const Incidence& in);

// One sample of the contact's history (every accepted step).
struct ContactSample {
  double time = 0.0;             // s
  double overlap = 0.0;          // m
  double normal_force = 0.0;     // N, clamped if the contact clamps
  double bound = 0.0;            // mu F_b, N
  double tangential_force = 0.0; // on sphere 1 along t, N
  double spring = 0.0;           // xi, m
  double displacement = 0.0;     // integral of v_s since first touch, m
  bool sticking = false;
};

struct ObliqueOutcome {
  double v_n = 0.0; // separation speed of the centres, m/s
  double v_t = 0.0; // tangential velocity of sphere 1 relative to 2 after, m/s
  double w1 = 0.0, w2 = 0.0;
  double slip =
      0.0; // v_t - r1 w1 - r2 w2 after, with the full radii (the surfaces part at delta 0)
  double normal_impulse = 0.0, tangential_impulse = 0.0; // on sphere 1, N s
  // Rebound angles from the normal: of the centres' relative velocity, atan2(v_t, v_n), and of
  // the contact point's (the surfaces' relative velocity there), atan2(slip, v_n). rad.
  double centre_angle = 0.0, contact_point_angle = 0.0;
  double energy_in = 0.0, energy_out = 0.0; // kinetic energy in the centre-of-mass frame, J
  double max_energy = 0.0;                  // of kinetic + normal + tangential spring energy, J
  double force_time = 0.0;                  // s, until the forces stop (clamp: may be before
                                            // the overlap is zero; the flight after is free)
  double max_overlap = 0.0;                 // m
  bool sticks_first = false;                // the mode of the first phase
  int mode_changes = 0;                     // stick <-> slip switches
  long steps = 0;
};

// Fine RK4 of one contact from first touch until the forces stop, with at most
// t_scale / steps_per_scale a step (t_scale: the undamped linear half period pi sqrt(m*/k_n),
// or the elastic Hertz duration at v_n). Stick and slip are two smooth systems: in stick the
// state is (delta, delta', v_t, w1, w2, xi); in slip F_t = -s mu F_b and xi follows from the
// reset rule. Each switch is located inside its step by bisection (stick -> slip: the trial force
// reaches mu F_b; slip -> stick: the trial force, moved as in stick, would fall below the bound),
// so no step straddles one and the scheme keeps its order. For Hertz the steps near zero overlap
// shrink with delta / |delta'| (its delta^(1/4) and sqrt(delta) are not smooth there).
// history, if given, receives every step.
ObliqueOutcome integrate_oblique_impact(const ObliqueContact& c, const Sphere& a, const Sphere& b,
                                        const Incidence& in, double steps_per_scale,
                                        std::vector<ContactSample>* history = nullptr);

} // namespace vdem::analytic
