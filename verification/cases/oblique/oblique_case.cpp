// The oblique shape (Chung and Ooi 2011, tests 4 to 8): a Hertz-Mindlin sphere striking a rigid
// plane or another sphere without gravity, with Coulomb friction, at an incidence given by an
// angle at constant speed (test 4), a tangential velocity at constant normal speed (test 5) or an
// initial spin (tests 6 to 8). Each point is checked against an independent fine integration of
// the same contact (analytic/oblique_impact.hpp) and, where the contact slides throughout,
// against rigid-body impact theory; the results are reported in Maw, Barber and Fawcett's
// normalised variables. Two counter-rotating spheres with no relative surface velocity (test 7)
// must feel no tangential force at all; a sphere on a much larger and heavier sphere (test 8)
// is also run against the rigid plane and must give the same normalised rebound. A case folder
// names this shape (`shape: oblique`) and holds only its case.yaml and README.md
// (doc/adding-a-case.md; chung_ooi_4 ... chung_ooi_8).
#include "analytic/impact.hpp"
#include "analytic/oblique_impact.hpp"
#include "contact/hertz.hpp"
#include "contact/tangential.hpp"
#include "harness/case_config.hpp"
#include "harness/geometry.hpp"
#include "io/scene_yaml.hpp"
#include "oblique/oblique_runs.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace vdem::verification {

namespace {

using oblique::Impact;
using oblique::kDeg;
using oblique::Observed;
using oblique::Partner;

// Quantity ids of a point's table (each case's README lists them).
enum Row {
  kPsi1 = 1,           // 2 v_s / (mu (1 + e) v_n), the incidence (simulated = reference)
  kPsi2,               // 2 v_s' / (mu (1 + e) v_n), the rebound slip at the contact point
  kOmega,              // 2 r1 w1' / (mu (1 + e) v_n), sphere 1's rebound spin
  kContactAngle,       // rebound angle of the contact point, atan(v_s' / v_n'), deg
  kCentreAngle,        // rebound angle of the centres' relative velocity, atan(v_t' / v_n'), deg
  kNormalRatio,        // v_n' / v_n, the realised restitution
  kEnergy,             // E' / E - 1
  kRigidPsi2,          // psi2 against rigid-body theory, psi1 - 7 s (sliding throughout only)
  kRigidTangential,    // v_t' / v_n against v_t - s mu (v_n + v_n') (sliding throughout only)
  kRigidReference,     // the reference's v_t' / v_n against the same with its v_n'
  kMaxTangential,      // max |F_t| / max |F_n| over the run (no-friction points: reference 0)
  kSpinChange,         // max over both spheres |w' - w0| / |w0| (no-friction points: reference 0)
  kWallPsi2,           // psi2 on the large sphere (simulated) against the rigid plane (simulated)
  kWallOmega,          // Omega likewise
  kWallPsi2Reference,  // psi2 of the two fine integrations (large sphere, rigid plane)
  kWallOmegaReference, // Omega likewise
  kWallBounds,      // the derived bounds on |d psi2| (simulated column) and |d Omega| (reference)
  kModes,           // the reference's stick <-> slip switches (simulated = reference)
  kImpulseRatio,    // |P_t| / (mu P_n)
  kLever,           // r1 |w1' - w1| / ((5/2) |P_t| / m1): the mean lever over r1
  kStudyNormal,     // v_n' / v_n, a study's error rows
  kStudyTangential, // v_t' / v_n
  kStudySpin,       // r1 w1' / v_n
};

// A body's material as the case's settings give it.
struct MaterialValues {
  double density = 0, youngs = 0, poisson = 0;
};

struct Setup {
  Impact main;
  std::optional<Impact> wall_twin; // test 8: the same sphere and incidence on the rigid plane
  bool no_friction = false;        // zero incident slip: no tangential force may arise
  bool exactly_zero = false;       // ... and with the line of centres along an axis, none at all
  double mu = 0;
  double reference_steps = 0;
  double tol_reference = 0, tol_psi = 0, tol_omega = 0, tol_angle = 0, tol_normal = 0,
         tol_energy = 0, tol_rigid = 0, tol_lever = 0, tol_coulomb = 0, tol_centre_angle = 0,
         tol_no_friction = 0, tol_wall_psi = 0, tol_wall_omega = 0;
};

class Oblique final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    const Setup u = setup(point, v, c_.integrator(v, "integrator"), std::nullopt, 0.0);
    return [this, point, u] { return execute(point, u, false); };
  }

  StudyRun study_run(const Point& point, const std::string& v, const std::string& integrator,
                     double fraction) const override {
    // The worst over 4 phases of the first touch (oblique_runs.hpp) of the study's error rows.
    return oblique::phase_envelope(
        integrator, fraction, double(kStudyNormal), [&](IntegratorKind kind, double phase) {
          return execute(point, setup(point, v, kind, fraction, phase), true);
        });
  }

private:
  MaterialValues material(const std::string& v, const std::string& name) const {
    const std::string m = "materials." + name;
    return {c_.positive(v, m + ".density"), c_.positive(v, m + ".youngs_modulus"),
            c_.number(v, m + ".poisson_ratio")};
  }

  // fraction: a study's step as a fraction of the contact time (else steps_per_contact);
  // phase: the first touch comes this fraction of a step later.
  Setup setup(const Point& point, const std::string& v, IntegratorKind integrator,
              std::optional<double> fraction, double phase) const {
    Setup u;
    const std::string partner = c_.text(v, "partner");
    if (partner != "rigid_plane" && partner != "sphere")
      throw InputError(c_.file(), "settings.partner",
                       "must be rigid_plane or sphere, got '" + partner + "'");
    const MaterialValues mat = material(v, point.option("material"));
    const double r1 = c_.positive(v, "sphere.radius");
    u.mu = c_.positive(v, "friction");
    const double e = c_.positive(v, "restitution");
    if (!(e <= 1.0))
      throw InputError(c_.file(), "settings.restitution", "must be in (0, 1]");
    const Vec3 n = oblique::read_normal(c_, v);

    // The incidence: an angle at a constant speed, or a normal speed with a tangential velocity
    // or a spin.
    double v_n = 0, v_t = 0, w0 = 0;
    if (point.has("theta")) {
      const double theta = point.value("theta");
      if (!(theta >= 0.0 && theta < 90.0))
        throw InputError(c_.file(), point.origin + ".theta",
                         fmt::format("must be in [0, 90) degrees (point '{}')", point.label));
      const double speed = c_.positive(v, "speed");
      v_n = speed * std::cos(theta * kDeg);
      v_t = speed * std::sin(theta * kDeg);
    } else if (point.has("v_t")) {
      v_n = c_.positive(v, "normal_speed");
      v_t = point.value("v_t");
    } else if (point.has("w0")) {
      v_n = c_.positive(v, "normal_speed");
      w0 = point.value("w0");
    } else {
      throw InputError(c_.file(), point.origin,
                       fmt::format("point '{}' needs one of theta, v_t, w0", point.label));
    }
    if (!std::isfinite(v_t) || !std::isfinite(w0))
      throw InputError(c_.file(), point.origin, "v_t and w0 must be finite");

    u.reference_steps = c_.positive(v, "reference_steps_per_scale");
    const double steps = fraction ? 1.0 / *fraction : c_.positive(v, "steps_per_contact");
    u.tol_reference = c_.tolerance(v, "reference_convergence");
    u.tol_psi = c_.tolerance(v, "psi2");
    u.tol_omega = c_.tolerance(v, "omega");
    u.tol_angle = c_.tolerance(v, "rebound_angle_deg");
    u.tol_normal = c_.tolerance(v, "normal_restitution");
    u.tol_energy = c_.tolerance(v, "energy_relative");
    u.tol_centre_angle = c_.tolerance(v, "centre_angle_deg");

    if (partner == "rigid_plane") {
      u.main = make_impact(Partner::RigidPlane, mat, mat, r1, 0.0, n, {v_n, v_t, w0, 0.0}, u.mu, e,
                           integrator, steps, phase);
    } else {
      const double radius_ratio = c_.positive(v, "partner_sphere.radius_ratio");
      const double density_ratio = c_.positive(v, "partner_sphere.density_ratio");
      const std::string spin = c_.text(v, "partner_sphere.spin");
      if (spin != "opposite" && spin != "none")
        throw InputError(c_.file(), "settings.partner_sphere.spin",
                         "must be opposite (w2 = -w1) or none, got '" + spin + "'");
      MaterialValues big = mat;
      big.density *= density_ratio;
      const double w2 = spin == "opposite" ? -w0 : 0.0;
      u.main = make_impact(Partner::Sphere, mat, big, r1, radius_ratio * r1, n, {v_n, v_t, w0, w2},
                           u.mu, e, integrator, steps, phase);
      if (c_.has(v, "wall_twin")) {
        if (c_.text(v, "wall_twin") != "rigid_plane")
          throw InputError(c_.file(), "settings.wall_twin", "must be rigid_plane");
        u.wall_twin = make_impact(Partner::RigidPlane, mat, mat, r1, 0.0, n, {v_n, v_t, w0, 0.0},
                                  u.mu, e, integrator, steps, phase);
        u.tol_wall_psi = c_.tolerance(v, "wall_agreement_psi2");
        u.tol_wall_omega = c_.tolerance(v, "wall_agreement_omega");
      }
    }
    u.no_friction = analytic::incident_slip(u.main.a, u.main.b, u.main.in) == 0.0;
    if (!u.no_friction) { // what friction's impulse must satisfy
      u.tol_rigid = c_.tolerance(v, "rigid_tangential_over_normal_speed");
      u.tol_lever = c_.tolerance(v, "lever");
      u.tol_coulomb = c_.tolerance(v, "coulomb_impulse");
    } else {
      const std::string check = c_.text(v, "no_friction_check");
      if (check != "exact" && check != "round_off")
        throw InputError(c_.file(), "no_friction_check (variant " + v + ")",
                         "must be exact or round_off, got '" + check + "'");
      u.exactly_zero = check == "exact";
      if (!u.exactly_zero)
        u.tol_no_friction = c_.tolerance(v, "no_friction");
    }
    return u;
  }

  // The scene and the reference of one impact: sphere 1 (material m1, radius r1) on the rigid
  // plane or on sphere 2 (m2, r2), approaching at in.v_n along -n with in.v_t along t, spins
  // in.w1 and in.w2 along n x t, seen from the centre of mass.
  Impact make_impact(Partner partner, const MaterialValues& m1, const MaterialValues& m2, double r1,
                     double r2, const Vec3& n, const analytic::Incidence& in, double mu, double e,
                     IntegratorKind integrator, double steps, double phase) const {
    Impact im;
    im.partner = partner;
    im.n = n;
    im.t = tangent_to(n);
    im.axis = n.cross(im.t);
    im.in = in;
    im.r1 = r1;
    const bool plane = partner == Partner::RigidPlane;
    Scene s;
    s.source = c_.file();
    s.materials = {{"sphere", m1.density, m1.youngs, m1.poisson, std::nullopt, std::nullopt},
                   {"partner", m2.density, m2.youngs, m2.poisson, std::nullopt, std::nullopt}};
    // The rigid plane: infinite modulus (ContactSpec's default), so E* = E / (1 - nu^2).
    s.integrator = integrator;
    im.a = {oblique::framework_mass(s, r1, 0), r1};
    double e_star = 0, g_star = 0;
    if (plane) {
      im.b = analytic::wall();
      im.r2 = std::numeric_limits<double>::infinity();
      e_star = effective_modulus(m1.youngs, m1.poisson, s.contact.wall_youngs_modulus, 0.0);
      g_star = effective_shear_modulus(m1.youngs, m1.poisson, s.contact.wall_youngs_modulus, 0.0);
    } else {
      im.b = {oblique::framework_mass(s, r2, 1), r2};
      im.r2 = r2;
      e_star = effective_modulus(m1.youngs, m1.poisson, m2.youngs, m2.poisson);
      g_star = effective_shear_modulus(m1.youngs, m1.poisson, m2.youngs, m2.poisson);
    }
    const double m_eff = analytic::effective_mass(im.a, im.b);
    const double r_eff = analytic::effective_radius(im.a, im.b);
    im.contact.hertz = true;
    im.contact.e_star = e_star;
    im.contact.g_star = g_star;
    im.contact.e_n = e;
    im.contact.mu = mu;
    im.contact.end = EndOfContact::Pull;
    oblique::set_contact(s, im.contact);
    // Mindlin's dashpot as the framework sets it (contact/tangential.hpp): 2 sqrt(5/6) |beta|
    // sqrt(k_t m*), k_t = 8 G* sqrt(R* delta), i.e. this times delta^(1/4).
    im.contact.tangential_damping = Hertz::damping_factor_from_restitution(e) *
                                    std::sqrt(8.0 * g_star * std::sqrt(r_eff) * m_eff);

    // The step: the elastic Hertz duration at the normal speed, over steps.
    const double tc = analytic::hertz_impact(in.v_n, m_eff, r_eff, e_star).contact_time;
    const double dt = tc / steps;
    s.time_step = {TimeStepSpec::Kind::Value, dt};
    const double gap = 0.01 * r1 + phase * in.v_n * dt;
    const Vec3 v_rel = in.v_t * im.t - in.v_n * n; // of sphere 1 relative to its partner
    if (plane) {
      s.walls = {{Vec3::Zero(), n, "wall"}};
      s.particles = {{(r1 + gap) * n, v_rel, r1, 0, in.w1 * im.axis}};
    } else {
      // The centre of mass at rest: sphere 1 takes m2 / (m1 + m2) of the relative velocity.
      const double f1 = im.b.mass / (im.a.mass + im.b.mass),
                   f2 = im.a.mass / (im.a.mass + im.b.mass);
      s.particles = {{(r1 + r2 + gap) * n, f1 * v_rel, r1, 0, in.w1 * im.axis},
                     {Vec3::Zero(), -f2 * v_rel, r2, 1, in.w2 * im.axis}};
    }
    // The approach, the contact, and as long again apart (damped, the contact ends sooner).
    s.end_time = 2.0 * gap / in.v_n + 3.0 * tc;
    validate_scene(s);
    im.scene = std::move(s);
    return im;
  }

  PointResult execute(const Point& point, const Setup& u, bool study) const {
    PointResult result;
    result.point = point;
    result.table.columns = comparison_columns();
    const ComparisonRows row{result.table};
    const Impact& im = u.main;
    const Observed o = oblique::simulate(im, result.stats);
    result.checks.push_back(is_true("the impact has ended: apart and separating", o.separated,
                                    "the run lasts the approach, 3 contact times and more"));

    // The reference at N and 2N steps per scale; its change bounds its own error.
    const oblique::References refs = oblique::integrate_references(im, u.reference_steps);
    const auto& coarse = refs.coarse;
    const auto& ref = refs.fine;
    const double vn = im.in.v_n, r = im.r1;
    // The normalised variables' scale mu (1 + e) v_n, with the reference's realised e.
    const double e_ref = ref.v_n / vn;
    const double scale = 0.5 * u.mu * (1.0 + e_ref) * vn;
    const double slip_in = analytic::incident_slip(im.a, im.b, im.in);
    const double change =
        std::max({std::abs(coarse.slip - ref.slip) / scale,
                  std::abs(r * (coarse.w1 - ref.w1)) / scale, std::abs(coarse.v_n - ref.v_n) / vn});
    result.checks.push_back(
        at_most("fine integration: change of psi2, Omega and v_n'/v_n from N to 2N steps", change,
                u.tol_reference, "its own error, far below the limits (README)"));

    const double psi2 = o.slip / scale, psi2_ref = ref.slip / scale;
    const double omega = r * o.w1 / scale, omega_ref = r * ref.w1 / scale;
    const double angle = std::atan2(o.slip, o.v_n) / kDeg;
    const double angle_ref = ref.contact_point_angle / kDeg;
    const double centre = std::atan2(o.v_t, o.v_n) / kDeg, centre_ref = ref.centre_angle / kDeg;
    const double energy = o.energy_out / o.energy_in - 1.0;
    const double energy_ref = ref.energy_out / ref.energy_in - 1.0;
    row(kPsi1, slip_in / scale, slip_in / scale);
    row(kPsi2, psi2, psi2_ref);
    row(kOmega, omega, omega_ref);
    row(kContactAngle, angle, angle_ref);
    row(kCentreAngle, centre, centre_ref);
    row(kNormalRatio, o.v_n / vn, e_ref);
    row(kEnergy, energy, energy_ref);
    row(kModes, double(ref.mode_changes) + (ref.sticks_first ? 0.5 : 0.0),
        double(ref.mode_changes) + (ref.sticks_first ? 0.5 : 0.0));

    if (study) { // the study's error rows only, in units of the normal speed
      row(kStudyNormal, o.v_n / vn, ref.v_n / vn);
      row(kStudyTangential, o.v_t / vn, ref.v_t / vn);
      row(kStudySpin, r * o.w1 / vn, r * ref.w1 / vn);
      return result;
    }

    result.checks.push_back(within("psi2 (rebound slip at the contact point) vs the integration",
                                   psi2, psi2_ref, u.tol_psi, "row 2"));
    result.checks.push_back(
        within("Omega (rebound spin) vs the integration", omega, omega_ref, u.tol_omega, "row 3"));
    result.checks.push_back(within("rebound angle of the contact point (deg) vs the integration",
                                   angle, angle_ref, u.tol_angle, "row 4"));
    result.checks.push_back(within("rebound angle of the centres (deg) vs the integration", centre,
                                   centre_ref, u.tol_centre_angle, "row 5"));
    result.checks.push_back(within("normal restitution v_n' / v_n vs the integration", o.v_n / vn,
                                   e_ref, u.tol_normal, "row 6"));
    result.checks.push_back(within("energy after / before - 1 vs the integration", energy,
                                   energy_ref, u.tol_energy, "row 7"));

    // Where rigid theory slides throughout: the bound's impulse is the normal impulse (the
    // dashpot's integrates to zero, doc/physics.md section 9), so a contact that slid throughout
    // would give v_t' = v_t - s mu (v_n + v_n') and psi2 = psi1 - 7 s. With e < 1 Mindlin's
    // dashpot makes it stick for a while early in the loading (section 13): the shortfall, which
    // the reference shows too, is what tol_rigid allows (README).
    const double m_eff = analytic::effective_mass(im.a, im.b);
    const double p_t = m_eff * (o.v_t - im.in.v_t), p_n = m_eff * (vn + o.v_n);
    const auto rigid = analytic::rigid_oblique_impact(im.a, im.b, im.in, u.mu, e_ref);
    if (rigid.slides_throughout && !u.no_friction) {
      // The normal impulses are each run's own: m* (v_n + v_n').
      const double s = slip_in > 0.0 ? 1.0 : -1.0;
      const double vt_rigid = im.in.v_t - s * u.mu * (vn + o.v_n);
      const double vt_rigid_ref = im.in.v_t - s * u.mu * (vn + ref.v_n);
      row(kRigidPsi2, psi2, rigid.slip / scale);
      row(kRigidTangential, o.v_t / vn, vt_rigid / vn);
      row(kRigidReference, ref.v_t / vn, vt_rigid_ref / vn);
      result.checks.push_back(within("rigid theory slides throughout: v_t' / v_n vs its v_t'",
                                     o.v_t / vn, vt_rigid / vn, u.tol_rigid, "row 9"));
      result.checks.push_back(
          within("rigid theory slides throughout: the reference's v_t' / v_n vs its v_t'",
                 ref.v_t / vn, vt_rigid_ref / vn, u.tol_rigid,
                 "row 10: what the compliant contact's stick phases take (README)"));
      // There F_t keeps its sign (the stick phases do not reverse it), so the mean lever
      // r1 - delta/2 lies between r1 - delta_max / 2 and r1.
      {
        const double turn = r * std::abs(o.w1 - im.in.w1) / (2.5 * std::abs(p_t) / im.a.mass);
        row(kLever, turn, 1.0);
        result.checks.push_back(at_most("lever: r1 |w1' - w1| / ((5/2) |P_t| / m1) - 1", turn - 1.0,
                                        u.tol_lever,
                                        "row 20: the lever r1 - delta/2 is at most r1"));
        result.checks.push_back(
            at_least("lever: r1 |w1' - w1| / ((5/2) |P_t| / m1) - (1 - d_max / (2 r1))",
                     turn - (1.0 - ref.max_overlap / (2.0 * r)), -u.tol_lever,
                     "row 20: the lever is at least r1 - delta_max / 2"));
      }
    }

    // Whatever the regime: the tangential impulse P_t = m* (v_t' - v_t) is at most mu P_n.
    if (!u.no_friction) {
      row(kImpulseRatio, std::abs(p_t) / (u.mu * p_n),
          std::abs(ref.tangential_impulse) / (u.mu * ref.normal_impulse));
      result.checks.push_back(at_most("Coulomb: |P_t| / (mu P_n) - 1",
                                      std::abs(p_t) / (u.mu * p_n) - 1.0, u.tol_coulomb,
                                      "row 19: the bound's impulse is the normal impulse"));
    }

    if (u.no_friction) {
      // No relative surface velocity: no tangential force, no torque, spins as they came.
      const double w_ref = std::max(std::abs(im.in.w1), std::abs(im.in.w2));
      row(kMaxTangential, o.max_tangential / o.max_normal, 0.0);
      row(kSpinChange, w_ref > 0 ? o.spin_change / w_ref : o.spin_change, 0.0);
      const double spin = w_ref > 0 ? o.spin_change / w_ref : o.spin_change;
      if (u.exactly_zero) {
        // Along an axis every product that could leave a tangential component is an exact zero.
        result.checks.push_back(
            is_true("no slip: F_t is exactly 0 at every step", o.max_tangential == 0.0, "row 11"));
        result.checks.push_back(
            is_true("no slip: both spins exactly as they came", o.spin_change == 0.0, "row 12"));
        result.checks.push_back(is_true("no slip: v_t' exactly 0", o.v_t == 0.0, "no friction"));
      } else {
        result.checks.push_back(at_most("no slip: max |F_t| / max |F_n| over the run",
                                        o.max_tangential / o.max_normal, u.tol_no_friction,
                                        "row 11: round-off only"));
        result.checks.push_back(at_most("no slip: max |w' - w0| / |w0| over both spheres", spin,
                                        u.tol_no_friction, "row 12: round-off only"));
        result.checks.push_back(at_most("no slip: |v_t'| / v_n", std::abs(o.v_t) / vn,
                                        u.tol_no_friction, "round-off only"));
      }
    }

    if (u.wall_twin) {
      // The same sphere and incidence on the rigid plane. In units of delta_max and
      // delta_max / v_n the two contacts obey the same equations, which depend only on psi1, nu,
      // e and kappa = 7/2 (doc/physics.md section 13), except for two small terms: the levers
      // r_i - delta/2, which lower kappa by at most (5/7) delta / r1 relatively, and sphere 1's
      // share m* / m1 = m2 / (m1 + m2) of the spin change. So the normalised rebound may differ by
      //     |d psi2|  <= (5/7) (d_pair + d_wall) / r1 |psi2 - psi1|,
      //     |d Omega| <= ((d_pair + d_wall) / (2 r1) + m1 / (m1 + m2)) |Omega - Omega0|,
      // checked between the two fine integrations, and between the two simulations with the
      // step's allowance (and the line of centres' turn, which the integrations leave out).
      const Impact& wi = *u.wall_twin;
      PointResult twin;
      const Observed w = oblique::simulate(wi, twin.stats);
      result.stats.wall_seconds += twin.stats.wall_seconds;
      result.checks.push_back(is_true("the rigid-plane twin has ended", w.separated, "as above"));
      const auto wref = analytic::integrate_oblique_impact(wi.contact, wi.a, wi.b, wi.in,
                                                           2.0 * u.reference_steps);
      const double w_scale = 0.5 * u.mu * (1.0 + wref.v_n / vn) * vn;
      const double psi2_wall = w.slip / w_scale, omega_wall = r * w.w1 / w_scale;
      const double psi2_wall_ref = wref.slip / w_scale, omega_wall_ref = r * wref.w1 / w_scale;
      const double levers = (ref.max_overlap + wref.max_overlap) / r;
      const double share = im.a.mass / (im.a.mass + im.b.mass);
      const double bound_psi = 5.0 / 7.0 * levers * std::abs(psi2_wall_ref - slip_in / scale);
      const double bound_omega =
          (0.5 * levers + share) * std::abs(omega_wall_ref - r * im.in.w1 / scale);
      row(kWallPsi2, psi2, psi2_wall);
      row(kWallOmega, omega, omega_wall);
      row(kWallPsi2Reference, psi2_ref, psi2_wall_ref);
      row(kWallOmegaReference, omega_ref, omega_wall_ref);
      row(kWallBounds, bound_psi, bound_omega);
      result.checks.push_back(at_most("integrations: |psi2 on the large sphere - on the plane|",
                                      std::abs(psi2_ref - psi2_wall_ref), bound_psi,
                                      "row 15; the derived bound (row 17, simulated column)"));
      result.checks.push_back(at_most("integrations: |Omega on the large sphere - on the plane|",
                                      std::abs(omega_ref - omega_wall_ref), bound_omega,
                                      "row 16; the derived bound (row 17, reference column)"));
      result.checks.push_back(
          at_most("simulations: |psi2 on the large sphere - on the plane| - derived bound",
                  std::abs(psi2 - psi2_wall) - bound_psi, u.tol_wall_psi,
                  "row 13: the step's allowance and the line of centres' turn (README)"));
      result.checks.push_back(
          at_most("simulations: |Omega on the large sphere - on the plane| - derived bound",
                  std::abs(omega - omega_wall) - bound_omega, u.tol_wall_omega,
                  "row 14: the step's allowance and the line of centres' turn (README)"));
    }
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_case_shape_oblique(CaseConfig config) {
  return std::make_unique<Oblique>(std::move(config));
}

} // namespace vdem::verification
