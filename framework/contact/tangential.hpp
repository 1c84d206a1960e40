#pragma once
// Tangential contact laws with a Coulomb limit and a history: the tangential displacement xi of
// the contact point, accumulated while the contact lasts (Cundall and Strack 1979). Conventions,
// each chosen among what peer codes do and tested against the alternative (doc/physics.md
// section 9):
// - The history is kept in the tangent plane as the normal turns: projected onto the current
//   plane and rescaled to its former length (as LAMMPS does), so a pair that turns as a rigid
//   body keeps its stored energy.
// - The Coulomb limit bounds the spring and the dashpot together: |F_t| <= mu F_b. At the limit
//   the history is reset to what the spring alone must hold for spring + dashpot to equal the
//   capped force, xi = -(F_t + eta_t v_t) / k_t, so the contact resumes sticking smoothly.
// - F_b is ContactModel::friction_bound: the normal force, or with `pull` its spring part.
// - The lever arm is the distance to the contact point in the middle of the overlap, r - delta/2.
#include "contact/contact_law.hpp"

#include <cmath>
#include <type_traits>

namespace vdem {

struct TangentialHistory {
  Vec3 xi = Vec3::Zero(); // m, tangential displacement of the contact point
};

// The spring-dashpot step shared by both laws: rotates the history into the tangent plane,
// advances it by the sliding velocity over dt, applies the Coulomb limit, and adds the force on i
// and the torques to out. Returns whether the contact slides (the limit acts).
template <bool kEnergies, class Out>
bool coulomb_spring_dashpot(const ContactGeometry& g, double k_t, double eta_t, double mu,
                            double bound, TangentialHistory& h, double dt, Out& out) {
  const Vec3& n = g.normal;
  const Vec3 vt = tangential_velocity(g);
  Vec3 xi = into_tangent_plane(h.xi, n);
  xi += vt * dt;
  Vec3 ft = -k_t * xi - eta_t * vt;
  const double cap = mu * bound;
  const double f2 = ft.squaredNorm();
  const bool slides = f2 > cap * cap;
  if (slides) {
    ft *= cap / std::sqrt(f2);
    xi = -(ft + eta_t * vt) / k_t;
  }
  h.xi = xi;
  out.force += ft;
  // Reported (ContactReport::sliding): at the limit to a relative kAtLimit. A report evaluates
  // the stored history with no step (dt = 0), where a contact that slid at the last step gives
  // back its capped force through xi's reset, -k_t xi - eta_t v_t, to a few ulps of the larger
  // of |F_t| and eta_t |v_t|, either side of the limit; kAtLimit leaves a margin of 1e6 over it.
  // A contact without friction (mu F_b = 0: mu = 0, or no normal force) is not reported sliding.
  if constexpr (std::is_same_v<Out, ContactReport>) {
    constexpr double kAtLimit = 1e-9;
    out.sliding = cap > 0.0 && (slides || f2 >= cap * cap * (1.0 - 2.0 * kAtLimit));
  }
  // The force acts at the contact point, -lever_i n from i's centre and +lever_j n from j's
  // (where j feels -F_t): both torques are -lever (n x F_t).
  const Vec3 nxf = n.cross(ft);
  out.torque_i -= g.lever_i * nxf;
  out.torque_j -= g.lever_j * nxf;
  if constexpr (kEnergies) {
    // Sticking, the bodies lose the dashpot's eta_t |v_t|^2 and feed the spring k_t xi . v_t;
    // sliding, the whole -F_t . v_t = mu F_b |v_t| goes to the spring and its slip. What of
    // that the spring does not hold is the slip: the engine subtracts the spring's change
    // (doc/physics.md section 15).
    const double stored = 0.5 * k_t * xi.squaredNorm();
    out.stored_energy += stored;
    out.stored_tangential += stored;
    if (slides) {
      out.dissipated.sliding -= ft.dot(vt);
    } else {
      out.dissipated.tangential += eta_t * vt.squaredNorm();
      out.dissipated.sliding += k_t * xi.dot(vt);
    }
  }
  return slides;
}

// Linear spring + dashpot with a Coulomb limit (Cundall-Strack; MFIX, LAMMPS linear_history).
// k_t is absolute, or MFIX's KT_FAC times k_n, resolved per pair of materials when built;
// eta_t = damping x eta_n (MFIX's DES_ETAT_FAC), kept as a factor of sqrt(m*) like eta_n's.
struct LinearTangential {
  using State = TangentialHistory;
  static constexpr bool has_state = true;
  static constexpr bool exerts_torque = true;
  static constexpr const char* name = "linear";
  double k_t = 0.0;          // N/m
  double eta_per_sqrt_m = 0; // eta_t / sqrt(m*), N s/m / sqrt(kg)
  double mu = 0.0;           // Coulomb friction coefficient
  double kt_over_kn = 0.0;   // for the step check

  bool operator==(const LinearTangential&) const = default;

  template <bool kEnergies, class Out>
  void add(const ContactGeometry& g, double bound, State& s, double dt, Out& out) const {
    coulomb_spring_dashpot<kEnergies>(g, k_t, eta_per_sqrt_m * std::sqrt(g.pair.m_eff), mu, bound,
                                      s, dt, out);
  }
  // The sticking contact is an oscillator of the tangential displacement: for solid spheres
  // (I = 2/5 m r^2, lever <= r) omega_t^2 = k_t (1/m* + r_i^2/I_i + r_j^2/I_j) <= 3.5 k_t / m*
  // for any two spheres and against a wall, so omega_t / omega_n <= sqrt(3.5 k_t / k_n).
  SpringDashpot springs(const ContactGeometry& g) const {
    return {k_t, eta_per_sqrt_m * std::sqrt(g.pair.m_eff), mu};
  }
  double frequency_ratio(const PairProperties&) const { return std::sqrt(3.5 * kt_over_kn); }
};
static_assert(TangentialContactLaw<LinearTangential>);

// Mindlin's no-slip stiffness for Hertz contacts, k_t = 8 G* a with a = sqrt(R* delta), with the
// same Coulomb limit; the force is -k_t(delta) xi - eta_t v_t on the whole displacement, and
// eta_t = 2 sqrt(5/6) |beta| sqrt(k_t m*), the normal dashpot's rule with k_t for S_n (as
// LIGGGHTS's hertz/mindlin). 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j, G = E / (2 (1 + nu)).
struct MindlinTangential {
  using State = TangentialHistory;
  static constexpr bool has_state = true;
  static constexpr bool exerts_torque = true;
  static constexpr const char* name = "mindlin";
  double gstar = 0.0;          // G*, Pa
  double damping_factor = 0.0; // 2 sqrt(5/6) |beta|, the Hertz law's
  double mu = 0.0;
  double kt_over_kn = 0.0; // 8 G* / (2 E*): the ratio of the tangent stiffnesses

  bool operator==(const MindlinTangential&) const = default;

  template <bool kEnergies, class Out>
  void add(const ContactGeometry& g, double bound, State& s, double dt, Out& out) const {
    const double k_t = 8.0 * gstar * std::sqrt(g.pair.r_eff * std::max(g.overlap, 0.0));
    if (!(k_t > 0.0)) { // no contact area: no tangential force, no history
      s.xi.setZero();
      return;
    }
    const double eta_t = damping_factor * std::sqrt(k_t * g.pair.m_eff);
    coulomb_spring_dashpot<kEnergies>(g, k_t, eta_t, mu, bound, s, dt, out);
    if constexpr (kEnergies) {
      // k_t grows as sqrt(delta): at fixed xi the spring's energy E_t changes at
      // (d k_t/dt / k_t) E_t = (rate / (2 delta)) E_t, work the law itself does, which the
      // spring holds as if the bodies had fed it.
      const double gain = 0.5 * k_t * s.xi.squaredNorm() * g.normal_rate() / (2.0 * g.overlap);
      out.dissipated.stiffness -= gain;
      out.dissipated.sliding += gain;
    }
  }
  // No contact area (overlap <= 0, a frozen contact continued past its end): no spring, no
  // dashpot, as add() has.
  SpringDashpot springs(const ContactGeometry& g) const {
    const double k_t = 8.0 * gstar * std::sqrt(g.pair.r_eff * std::max(g.overlap, 0.0));
    return {k_t, k_t > 0.0 ? damping_factor * std::sqrt(k_t * g.pair.m_eff) : 0.0, mu};
  }
  double frequency_ratio(const PairProperties&) const { return std::sqrt(3.5 * kt_over_kn); }
};
static_assert(TangentialContactLaw<MindlinTangential>);

// 1/G* for two bodies; a rigid partner (E = infinity) drops its term.
inline double effective_shear_modulus(double e1, double nu1, double e2, double nu2) {
  const auto term = [](double e, double nu) {
    return std::isinf(e) ? 0.0 : (2.0 - nu) * 2.0 * (1.0 + nu) / e;
  };
  return 1.0 / (term(e1, nu1) + term(e2, nu2));
}

// Rolling resistance (Ai, Chen, Rotter and Ooi 2011): a torque against the relative rolling
// of the two bodies, w_r = w_i - w_j without its twisting part along n, as a couple (i gets M,
// j gets -M: no force, angular momentum kept), bounded by mu_r R* F_b with F_b the Coulomb
// bound of the normal force (ContactModel::friction_bound).
// - ConstantTorque (their model A): M = -mu_r R* F_b w_r / |w_r|. A body at rest has no
//   direction to resist, and near rest the torque flips sign each step: it chatters (doc).
// - Epsd (elastic-plastic spring-dashpot, their model C): a spring on the accumulated rolling
//   rotation, M_k += -k_r w_r dt, kept in the tangent plane and capped at mu_r R* F_b; a
//   dashpot -eta_r w_r acts while the spring is below its cap. k_r = 2.25 mu_r^2 R*^2 k_n (their
//   choice, k_n the normal law's tangent stiffness), eta_r = damping x 2 sqrt(I_r k_r), I_r the
//   bodies' moments of inertia about the contact point in series (I + m r^2 for a sphere).
enum class RollingKind { ConstantTorque, Epsd };

struct RollingHistory {
  Vec3 m_k = Vec3::Zero(); // N m, the spring's torque on i (Epsd)
};

struct RollingResistance {
  using State = RollingHistory;
  static constexpr bool has_state = true;
  static constexpr bool exerts_torque = true;
  static constexpr const char* name = "rolling";
  RollingKind kind = RollingKind::ConstantTorque;
  double mu_r = 0.0;
  double damping = 0.0; // of the critical 2 sqrt(I_r k_r) (Epsd)
  double k_n = 0.0;     // N/m, a linear normal law's stiffness; or, for Hertz,
  double estar = 0.0;   // Pa: k_n = 2 E* sqrt(R* delta), its tangent stiffness

  bool operator==(const RollingResistance&) const = default;

  template <bool kEnergies, class Out>
  void add(const ContactGeometry& g, double bound, State& s, double dt, Out& out) const {
    const Vec3& n = g.normal;
    Vec3 wr = g.rolling_velocity;
    wr -= wr.dot(n) * n;
    const double cap = mu_r * g.pair.r_eff * bound;
    Vec3 m = Vec3::Zero();
    if (kind == RollingKind::ConstantTorque) {
      if (const double w = wr.norm(); w > 0.0)
        m = -cap / w * wr;
      if constexpr (kEnergies)
        out.dissipated.rolling += -m.dot(wr);
    } else {
      const double kr = rolling_stiffness(g);
      Vec3 mk = s.m_k - s.m_k.dot(n) * n; // keep it in the tangent plane
      if (const double before = s.m_k.norm(), now = mk.norm(); now > 0.0)
        mk *= before / now;
      mk -= kr * wr * dt;
      const double mk2 = mk.squaredNorm();
      const bool limit = mk2 > cap * cap;
      if (limit)
        mk *= cap / std::sqrt(mk2);
      s.m_k = mk;
      m = mk;
      if (!limit && damping > 0.0)
        m -= damping * 2.0 * std::sqrt(g.rolling_inertia * kr) * wr;
      if constexpr (kEnergies) {
        // As the tangential spring: the bodies feed the spring -M_k . w_r (i gets M, j -M, so
        // their rotational energy changes at M . w_r), the dashpot takes -(M - M_k) . w_r.
        if (kr > 0.0) {
          const double stored = 0.5 * mk.squaredNorm() / kr;
          out.stored_energy += stored;
          out.stored_rolling += stored;
          out.dissipated.rolling_slip -= mk.dot(wr);
          // Hertz: k_r follows sqrt(delta); at fixed M_k the energy M_k^2 / (2 k_r) changes at
          // -(rate / (2 delta)) E_r.
          if (estar > 0.0) {
            const double gain = -stored * g.normal_rate() / (2.0 * g.overlap);
            out.dissipated.stiffness -= gain;
            out.dissipated.rolling_slip += gain;
          }
        }
        out.dissipated.rolling += (m - mk).dot(-wr);
      }
    }
    out.torque_i += m;
    out.torque_j -= m;
  }
  // Whether the law keeps a spring (EPSD), whose mode event_rk4 follows; the constant torque
  // has no state.
  bool has_spring() const { return kind == RollingKind::Epsd; }
  // The relative rolling in the tangent plane (its twisting part along n removed).
  static Vec3 rolling_in_plane(const ContactGeometry& g) {
    return g.rolling_velocity - g.rolling_velocity.dot(g.normal) * g.normal;
  }
  // The torque of a frozen contact for event_rk4 (doc/physics.md section 3), with the bound of
  // the continued normal force. ConstantTorque: the law itself at this geometry (it has no
  // state; its jump where w_r passes zero is not located). Epsd: sticking, the spring m_k
  // (taken into the tangent plane at its length) and the dashpot, without the cap; sliding, the
  // cap along u (the dashpot off, as the law has it at its limit). mk_rate receives the
  // spring's rate, -k_r w_r, in either mode (sliding, the spring is reset at the write-back).
  Vec3 frozen_torque(const ContactGeometry& g, double bound, const Vec3& mk, const Vec3& u,
                     bool slides, Vec3& mk_rate) const {
    const Vec3 wr = rolling_in_plane(g);
    const double cap = mu_r * g.pair.r_eff * bound;
    if (kind == RollingKind::ConstantTorque) {
      mk_rate.setZero();
      const double w = wr.norm();
      return w > 0.0 ? Vec3(-cap / w * wr) : Vec3::Zero();
    }
    const double kr = rolling_stiffness(g);
    mk_rate = -kr * wr;
    if (slides)
      return cap * into_tangent_plane(u, g.normal);
    Vec3 m = into_tangent_plane(mk, g.normal);
    if (damping > 0.0)
      m -= damping * 2.0 * std::sqrt(g.rolling_inertia * kr) * wr;
    return m;
  }
  // k_r = 2.25 mu_r^2 R*^2 k_n, k_n the normal law's tangent stiffness at this overlap.
  double rolling_stiffness(const ContactGeometry& g) const {
    const double kn =
        estar > 0.0 ? 2.0 * estar * std::sqrt(g.pair.r_eff * std::max(g.overlap, 0.0)) : k_n;
    return 2.25 * mu_r * mu_r * g.pair.r_eff * g.pair.r_eff * kn;
  }
  // The rolling spring's mode, sqrt(k_r / I_r), against the normal sqrt(k_n / m*): for solid
  // spheres 1/I_r = 1/(1.4 m_i r_i^2) + 1/(1.4 m_j r_j^2) and R* < r_i, r_j, so
  // k_r / I_r <= (2.25 / 1.4) mu_r^2 k_n / m*; the constant torque has no mode.
  double frequency_ratio(const PairProperties&) const {
    return kind == RollingKind::Epsd ? 1.5 * mu_r / std::sqrt(1.4) : 0.0;
  }
};
static_assert(RollingContactLaw<RollingResistance>);

} // namespace vdem
