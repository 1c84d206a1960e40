// A normal impact without gravity, of two identical spheres (HEADON) or of a sphere on a rigid
// plane (SPHERE_PLANE), against the analytic solutions of the normal law.
#include "impact/impact_case.hpp"

#include "analytic/impact.hpp"
#include "contact/hertz.hpp"
#include "harness/case_config.hpp"
#include "harness/sums.hpp"
#include "io/scene_yaml.hpp"
#include "probes/contact_probe.hpp"
#include "simulation/simulation.hpp"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <limits>
#include <optional>
#include <tuple>

namespace vdem::verification {

namespace {

double rel(double value, double reference) {
  return std::abs(value - reference) / reference;
}

class Impact final : public ConfiguredCase {
public:
  Impact(CaseConfig c, ImpactPartner partner) : ConfiguredCase(std::move(c)), partner_(partner) {}

  PointRun prepare(const Point& point, const std::string& v) const override {
    Setup u;
    u.hertz = point.option("law") == "hertz";
    u.e = point.value("e_n");
    const double radius = c_.positive(v, "sphere.radius"), speed = c_.positive(v, "sphere.speed");
    const double youngs = c_.positive(v, "sphere.youngs_modulus");
    const double poisson = c_.number(v, "sphere.poisson_ratio");
    const double k_lsd = c_.positive(v, "lsd_stiffness");
    const double steps = c_.positive(v, "steps_per_contact");
    u.tol = c_.tolerance(v, "relative_error");
    u.tol_e = c_.tolerance(v, "restitution_absolute");
    u.plane = partner_ == ImpactPartner::RigidPlane;
    if (!u.plane)
      u.tol_momentum = c_.tolerance(v, "momentum_relative");
    if (c_.has(v, "published")) {
      u.published = {c_.positive(v, "published.max_overlap"), c_.positive(v, "published.max_force"),
                     c_.positive(v, "published.contact_time")};
      u.tol_published = c_.tolerance(v, "published_rounding");
    }
    u.speed = speed;

    Scene& s = u.scene;
    s.source = c_.file();
    s.materials = {{"glass", c_.positive(v, "sphere.density"), youngs, poisson}};
    s.contact.law = u.hertz ? NormalLaw::Hertz : NormalLaw::LinearSpringDashpot;
    s.contact.k_n = s.contact.k_n_wall = u.hertz ? 0.0 : k_lsd;
    s.contact.e_n = s.contact.e_n_wall = u.e;
    const double gap = 0.05 * radius; // start just apart
    if (u.plane) {
      s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "plane"}}; // rigid: E_wall infinite by default
      s.particles = {{Vec3(0, 0, radius + gap), Vec3(0, 0, -speed), radius, 0}};
    } else {
      s.particles = {{Vec3(-radius - gap, 0, 0), Vec3(speed, 0, 0), radius, 0},
                     {Vec3(radius + gap, 0, 0), Vec3(-speed, 0, 0), radius, 0}};
      s.neighbor_search.method = NeighborMethod::AllPairs;
    }
    s.threads = 1;
    s.integrator = c_.integrator(v, "integrator");

    const Particles initial = make_particles(s);
    // Pair: m* = m/2, R* = R/2, relative speed 2v; rigid plane: m* = m, R* = R, speed v.
    const double m_eff = u.plane ? initial.mass[0] : 0.5 * initial.mass[0];
    const double r_eff = u.plane ? radius : 0.5 * radius;
    const double v_rel = u.plane ? speed : 2.0 * speed;
    const double e_star =
        u.plane ? effective_modulus(youngs, poisson, std::numeric_limits<double>::infinity(), 0.0)
                : effective_modulus(youngs, poisson, youngs, poisson);
    u.hz = analytic::hertz_impact(v_rel, m_eff, r_eff, e_star);
    u.lsd = analytic::lsd_impact(v_rel, m_eff, k_lsd, damping_from_restitution(u.e, m_eff, k_lsd));
    const double tc = u.hertz ? u.hz.contact_time : u.lsd.contact_time;
    s.time_step = {TimeStepSpec::Kind::Value, tc / steps};
    s.end_time = 2.0 * gap / speed + 3.0 * tc;
    validate_scene(s);
    return [this, point, u] { return execute(point, u); };
  }

private:
  struct Setup {
    Scene scene;
    bool hertz = false, plane = false;
    double e = 0, speed = 0, tol = 0, tol_e = 0, tol_momentum = 0, tol_published = 0;
    analytic::HertzImpact hz{};
    analytic::LsdImpact lsd{};
    std::optional<std::array<double, 3>> published; // max overlap, max force, contact time
  };

  PointResult execute(const Point& point, const Setup& u) const {
    const Scene& s = u.scene;
    PointResult result;
    result.point = point;
    // Normal from particle 0 to particle 1, or out of the plane.
    ContactProbe probe = u.plane ? ContactProbe::wall(0, s.walls[0]) : ContactProbe::pair(1, 0);
    Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
    double m0 = 0.0;
    Simulation sim = compose(s);
    const auto start = std::chrono::steady_clock::now();
    std::visit(
        [&](auto& engine) {
          p0 = momentum(engine.particles());
          m0 = engine.particles().mass[0];
          probe.observe(engine.time(), engine.particles());
          engine.run(s.end_time, [&](const auto& en) {
            probe.observe(en.time(), en.particles());
            return !probe.finished();
          });
          p1 = momentum(engine.particles());
          result.stats = {engine.dt(), engine.steps(), 0.0, engine.integrator_name()};
        },
        sim);
    result.stats.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!probe.finished())
      throw std::runtime_error(
          fmt::format("{} {}: the contact did not end", c_.name(), point.label));

    const double tc = u.hertz ? u.hz.contact_time : u.lsd.contact_time;
    result.table.columns = {"quantity", "simulated", "analytic", "relative_error"};
    const auto row = [&](double id, const std::string& what, double sim_v, double ref) {
      result.table.rows.push_back({id, sim_v, ref, rel(sim_v, ref)});
      result.checks.push_back(at_most(fmt::format("{}: |simulated - analytic| / analytic", what),
                                      rel(sim_v, ref), u.tol,
                                      "row " + std::to_string(static_cast<int>(id))));
    };
    // quantity ids: 1 restitution, 2 contact time, 3 max overlap, 4 max force
    // Restitution: an absolute bound, as Chrono's contact tests state it.
    const double e_ref = u.hertz ? u.e : u.lsd.restitution;
    result.table.rows.push_back({1, probe.restitution(), e_ref, rel(probe.restitution(), e_ref)});
    result.checks.push_back(within("restitution: |simulated - analytic|", probe.restitution(),
                                   e_ref, u.tol_e, "row 1"));
    if (!u.hertz || u.e == 1.0) { // damped Hertz has no closed-form duration or overlap
      row(2, "contact time (s)", probe.contact_time(), tc);
      row(3, "max overlap (m)", probe.max_overlap(),
          u.hertz ? u.hz.max_overlap : u.lsd.max_overlap);
    }
    if (u.hertz && u.e == 1.0)
      row(4, "max force (N)", probe.max_force(), u.hz.max_force);
    if (u.hertz && u.e == 1.0 && u.published)
      for (const auto& [what, ours, theirs] :
           {std::tuple{"max overlap", u.hz.max_overlap, (*u.published)[0]},
            std::tuple{"max force", u.hz.max_force, (*u.published)[1]},
            std::tuple{"contact time", u.hz.contact_time, (*u.published)[2]}})
        result.checks.push_back(at_most(
            fmt::format("Hertz formula vs Chung and Ooi's printed {}", what), rel(ours, theirs),
            u.tol_published, "the formulas reproduce the published table"));
    if (!u.plane) // a wall takes momentum; a pair must keep it
      result.checks.push_back(at_most("momentum change / (2 m v)",
                                      (p1 - p0).norm() / (2.0 * m0 * u.speed), u.tol_momentum,
                                      "one force per pair, applied to both (Newton's third law)"));
    return result;
  }

  ImpactPartner partner_;
};

} // namespace

std::unique_ptr<Case> make_impact_case(CaseConfig config, ImpactPartner partner) {
  return std::make_unique<Impact>(std::move(config), partner);
}

// The shape `impact`: a case folder of only case.yaml and README.md, whose settings.partner
// says what the sphere strikes.
std::unique_ptr<Case> make_case_shape_impact(CaseConfig config) {
  const std::string partner = config.text("default", "partner");
  if (partner == "identical_sphere")
    return make_impact_case(std::move(config), ImpactPartner::IdenticalSphere);
  if (partner == "rigid_plane")
    return make_impact_case(std::move(config), ImpactPartner::RigidPlane);
  throw InputError(config.file(), "settings.partner",
                   fmt::format("must be identical_sphere or rigid_plane, got '{}'", partner));
}

} // namespace vdem::verification
