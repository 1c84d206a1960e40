// DEM05, MFIX's oblique impact (Kharaz, Gorham and Salman 2001): an alumina sphere strikes a
// wall at 3.9 m/s and angles of 0 to 65 degrees from
// the normal, with Coulomb friction, without gravity. The rebound angle, the spin and the
// tangential restitution are checked against an independent fine integration of the same contact
// at every angle and against rigid-body theory where the contact slides throughout; MFIX's table
// and Kharaz et al.'s measurements are reported beside them (validation, no verdict). README.md
// beside this file says why each limit is what it is.
#include "analytic/impact.hpp"
#include "analytic/oblique_impact.hpp"
#include "contact/hertz.hpp"
#include "contact/tangential.hpp"
#include "harness/case_config.hpp"
#include "harness/mfix_table.hpp"
#include "io/scene_yaml.hpp"
#include "oblique/oblique_runs.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace vdem::verification {

namespace {

using oblique::kDeg;

// Quantity ids of a point's table (README.md lists them).
enum Row {
  kCentreAngle = 1, // rebound angle of the centre, deg
  kContactAngle,    // rebound angle of the contact point, deg
  kSpin,            // r w' / v
  kTangentialRatio, // v_t' / v_t
  kNormalRatio,     // v_n' / v_n
  kMfixCentreAngle, // MFIX's published rebound angle (reference column), deg
  kExperimentAngle, // Kharaz et al., interpolated to this angle, deg
  kRigidTangential, // v_t' / v against rigid-body theory (sliding throughout only)
  kStudyNormal,     // v_n' / v, a study's error rows (9-11)
  kStudyTangential, // v_t' / v
  kStudySpin,       // r w' / v
};

struct Setup {
  bool hertz = false;
  double theta = 0;  // rad
  double speed = 0;  // of sphere 1 relative to its partner, m/s
  double radius = 0; // m
  // The sphere on the wall (oblique_runs.hpp): n the wall's normal, t along the incident
  // tangential velocity, spins along n x t.
  oblique::Impact impact;
  double reference_steps = 0;
  std::optional<double> mfix_angle;       // deg
  std::optional<double> experiment_angle; // deg, interpolated
  oblique::PlaneTolerances tol;
};

class Dem05 final : public ConfiguredCase {
public:
  using ConfiguredCase::ConfiguredCase;

  PointRun prepare(const Point& point, const std::string& v) const override {
    return prepare_with(point, v, c_.integrator(v, "integrator"), std::nullopt);
  }

  StudyRun study_run(const Point& point, const std::string& v, const std::string& integrator,
                     double fraction) const override {
    // The worst over 4 phases of the first touch (oblique_runs.hpp) of the errors of v_n', v_t'
    // and r w' against the fine integration, in units of the speed (the table's rows 9-11,
    // which only a study fills).
    return oblique::phase_envelope(integrator, fraction, double(kStudyNormal),
                                   [&](IntegratorKind kind, double phase) {
                                     return prepare_with(point, v, kind, fraction, phase)();
                                   });
  }

private:
  // fraction: the step as a fraction of the collision time (a study), else the variant's
  // steps_per_contact.
  // phase: the first touch is this fraction of a step later than with the set-up's gap.
  PointRun prepare_with(const Point& point, const std::string& v, IntegratorKind integrator,
                        std::optional<double> fraction, double phase = 0.0) const {
    Setup u;
    u.hertz = oblique::read_hertz(c_, point, "lsd");
    u.theta = oblique::read_theta(c_, point, true);
    const double theta_deg = point.value("theta");

    u.radius = c_.positive(v, "sphere.radius");
    const double density = c_.positive(v, "sphere.density");
    const double youngs = c_.positive(v, "sphere.youngs_modulus");
    const double poisson = c_.number(v, "sphere.poisson_ratio");
    u.speed = c_.positive(v, "sphere.speed");
    const double wall_youngs = c_.positive(v, "wall.youngs_modulus");
    const double wall_poisson = c_.number(v, "wall.poisson_ratio");
    oblique::Impact& im = u.impact;
    im.n = oblique::read_normal(c_, v);
    const double mu = c_.positive(v, "friction");
    const double k_n = c_.positive(v, "lsd.k_n"), k_t = c_.positive(v, "lsd.k_t");
    // The step: a study's fraction of the contact time, MFIX's rule (its particle-particle
    // collision time / 50), or the contact time over steps_per_contact.
    bool mfix_rule = false;
    double steps = 0;
    if (fraction) {
      steps = 1.0 / *fraction;
    } else if (c_.has(v, "time_step.rule")) {
      if (c_.text(v, "time_step.rule") != "mfix")
        throw InputError(c_.file(), "time_step.rule (variant " + v + ")",
                         "must be mfix, or give time_step.steps_per_contact instead");
      mfix_rule = true;
    } else {
      steps = c_.positive(v, "time_step.steps_per_contact");
    }
    u.reference_steps = c_.positive(v, "reference_steps_per_scale");
    u.tol = oblique::read_plane_tolerances(c_, v);
    read_published(v, u, theta_deg);

    Scene& s = im.scene;
    s.source = c_.file();
    s.materials = {{"alumina", density, youngs, poisson, std::nullopt, std::nullopt}};
    oblique::sphere_on_plane(im, u.radius);
    const double mass = im.a.mass;
    const double m_eff = analytic::effective_mass(im.a, im.b);
    const double r_eff = analytic::effective_radius(im.a, im.b);
    const double e_star = effective_modulus(youngs, poisson, wall_youngs, wall_poisson);
    const double g_star = effective_shear_modulus(youngs, poisson, wall_youngs, wall_poisson);
    im.contact.hertz = u.hertz;
    im.contact.k_n = k_n;
    im.contact.k_t = k_t;
    im.contact.e_star = e_star;
    im.contact.g_star = g_star;
    im.contact.e_n = 1.0; // MFIX: no damping
    im.contact.mu = mu;
    im.contact.end = EndOfContact::Pull;
    oblique::set_contact(s, im.contact);
    s.contact.wall_youngs_modulus = wall_youngs;
    s.contact.wall_poisson_ratio = wall_poisson;
    s.integrator = integrator;

    // The step: the contact time at the full speed (head on, the shortest), over steps.
    const double tc = u.hertz ? analytic::hertz_impact(u.speed, m_eff, r_eff, e_star).contact_time
                              : std::numbers::pi * std::sqrt(m_eff / k_n);
    // MFIX's rule for the linear law is the framework's; Hertz has no fixed collision time, so
    // there the stand-in is the elastic duration of two such spheres at the speed, over 50.
    const double tc_pair =
        analytic::hertz_impact(u.speed, 0.5 * mass, 0.5 * u.radius,
                               effective_modulus(youngs, poisson, youngs, poisson))
            .contact_time;
    s.time_step = !mfix_rule ? TimeStepSpec{TimeStepSpec::Kind::Value, tc / steps}
                  : u.hertz  ? TimeStepSpec{TimeStepSpec::Kind::Value, tc_pair / 50.0}
                             : TimeStepSpec{TimeStepSpec::Kind::MfixRule, 0.0};

    const double shift = phase > 0.0 ? phase * u.speed * std::cos(u.theta) * tc / steps : 0.0;
    oblique::place_on_plane(im, u.speed, u.theta, 0.01 * u.radius + shift, tc);
    validate_scene(s);
    const bool study = fraction.has_value();
    return [this, point, u, study] { return execute(point, u, study); };
  }

  // MFIX's rebound angle at this angle (the part-wall column of the law's block) and Kharaz
  // et al.'s measurement interpolated linearly to it (inside the measured range only).
  void read_published(const std::string& v, Setup& u, double theta_deg) const {
    const std::string path = c_.data_file(v, "mfix_table");
    const std::vector<MfixBlock> blocks = read_mfix_table(path);
    // The file holds three blocks in order: the experiment (2 columns), LSD and Hertz (angle,
    // part-part, part-wall).
    if (blocks.size() != 3 || blocks[0].rows.empty() || blocks[0].rows[0].size() != 2 ||
        blocks[1].rows.size() != blocks[2].rows.size() || blocks[1].rows.empty() ||
        blocks[1].rows[0].size() != 3)
      throw InputError(path, "(document)",
                       "expected DEM05's three blocks: experiment (2 columns), then the linear "
                       "and the Hertz model (3 columns each)");
    const MfixBlock& model = blocks[u.hertz ? 2 : 1];
    for (const auto& row : model.rows)
      if (row.size() == 3 && std::abs(row[0] - theta_deg) < 1e-9)
        u.mfix_angle = row[2];
    const auto& exp = blocks[0].rows;
    for (std::size_t i = 0; i + 1 < exp.size(); ++i)
      if (theta_deg >= exp[i][0] && theta_deg <= exp[i + 1][0]) {
        const double f = (theta_deg - exp[i][0]) / (exp[i + 1][0] - exp[i][0]);
        u.experiment_angle = exp[i][1] + f * (exp[i + 1][1] - exp[i][1]);
      }
  }

  PointResult execute(const Point& point, const Setup& u, bool study) const {
    PointResult result;
    result.point = point;
    result.table.columns = comparison_columns();
    const oblique::Impact& im = u.impact;
    const oblique::Observed o = oblique::simulate(im, result.stats);
    const double centre_angle = std::atan2(o.v_t, o.v_n) / kDeg;
    const double contact_point_angle = std::atan2(o.slip, o.v_n) / kDeg;
    const ComparisonRows row{result.table};
    result.checks.push_back(is_true("the impact has ended: apart and separating", o.separated,
                                    "the run lasts the approach, 3 contact times and more"));

    // The reference: the fine integration at N and 2N steps per scale, its change bounding its
    // own error.
    const oblique::References refs = oblique::integrate_references(im, u.reference_steps);
    const auto& ref = refs.fine;
    const double v = u.speed, r = u.radius;
    result.checks.push_back(oblique::reference_change_over_speed(refs, v, r, u.tol.reference));

    const double ref_centre = ref.centre_angle / kDeg, ref_contact = ref.contact_point_angle / kDeg;
    row(kCentreAngle, centre_angle, ref_centre);
    row(kContactAngle, contact_point_angle, ref_contact);
    row(kSpin, r * o.w1 / v, r * ref.w1 / v);
    const bool has_vt = im.in.v_t > 0.0;
    if (has_vt)
      row(kTangentialRatio, o.v_t / im.in.v_t, ref.v_t / im.in.v_t);
    row(kNormalRatio, o.v_n / im.in.v_n, ref.v_n / im.in.v_n);
    if (u.mfix_angle)
      row(kMfixCentreAngle, centre_angle, *u.mfix_angle);
    if (u.experiment_angle)
      row(kExperimentAngle, centre_angle, *u.experiment_angle);

    if (study) { // the study's error rows only; no verdicts
      row(kStudyNormal, o.v_n / v, ref.v_n / v);
      row(kStudyTangential, o.v_t / v, ref.v_t / v);
      row(kStudySpin, r * o.w1 / v, r * ref.w1 / v);
      return result;
    }

    result.checks.push_back(within("rebound angle of the centre (deg) vs the fine integration",
                                   centre_angle, ref_centre, u.tol.angle, "row 1"));
    result.checks.push_back(within("rebound angle of the contact point (deg) vs the integration",
                                   contact_point_angle, ref_contact, u.tol.angle, "row 2"));
    result.checks.push_back(within("spin r w' / v vs the fine integration", r * o.w1 / v,
                                   r * ref.w1 / v, u.tol.spin, "row 3"));
    if (has_vt)
      result.checks.push_back(within("tangential restitution v_t' / v_t vs the fine integration",
                                     o.v_t / im.in.v_t, ref.v_t / im.in.v_t, u.tol.ratio, "row 4"));
    else // head on: no tangential force may arise
      result.checks.push_back(at_most("head on: |v_t'| / v", std::abs(o.v_t) / v, u.tol.ratio,
                                      "row 4: no friction without slip"));
    result.checks.push_back(within("normal restitution v_n' / v_n vs the fine integration (e = 1)",
                                   o.v_n / im.in.v_n, ref.v_n / im.in.v_n, u.tol.normal, "row 5"));
    // Mindlin's stiffness on the whole displacement gains energy while loading (doc/physics.md
    // section 10), so the loss is compared with the integration's, not with zero.
    result.checks.push_back(within(
        "energy after / before - 1 vs the fine integration", o.energy_out / o.energy_in - 1.0,
        ref.energy_out / ref.energy_in - 1.0, u.tol.energy, "the same contact, the same loss"));

    // Sliding throughout: rigid-body theory is exact for v_t' (the bound's impulse is the whole
    // normal impulse, doc/physics.md section 10), and bounds the spin (the lever is r - delta/2).
    const auto rigid = analytic::rigid_oblique_impact(im.a, im.b, im.in, im.contact.mu, 1.0);
    if (rigid.slides_throughout) {
      // The normal impulse is the simulated one: m* (v_n + v_n').
      const double vt_rigid = im.in.v_t - im.contact.mu * (im.in.v_n + o.v_n);
      result.table.rows.push_back(
          {double(kRigidTangential), o.v_t / v, vt_rigid / v, (o.v_t - vt_rigid) / v});
      result.checks.push_back(within("sliding throughout: v_t' / v vs rigid-body theory", o.v_t / v,
                                     vt_rigid / v, u.tol.rigid, "row 8"));
      result.checks.push_back(within("sliding throughout: the reference's v_t' vs rigid theory",
                                     ref.v_t / v, rigid.v_t / v, u.tol.reference,
                                     "the two references agree"));
      // Spin between rigid (1 - delta_max / (2 r)) and rigid, with the integrator's allowance.
      const double w_rigid = rigid.w1 * r / v;
      const double w_low = w_rigid * (1.0 - ref.max_overlap / (2.0 * r));
      result.checks.push_back(at_most("sliding throughout: r w' / v below rigid theory",
                                      r * o.w1 / v - w_rigid, u.tol.spin,
                                      "the lever r - delta/2 is shorter than r"));
      result.checks.push_back(at_least("sliding throughout: r w' / v above rigid (1 - d_max/2r)",
                                       r * o.w1 / v - w_low, -u.tol.spin,
                                       "the lever is at least r - delta_max / 2"));
    }
    return result;
  }
};

} // namespace

std::unique_ptr<Case> make_case_dem05_oblique_impact(CaseConfig config) {
  return std::make_unique<Dem05>(std::move(config));
}

} // namespace vdem::verification
