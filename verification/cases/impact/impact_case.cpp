// A normal impact without gravity, of two identical spheres (HEADON) or of a sphere on a rigid
// plane (SPHERE_PLANE), against the analytic solutions of the normal law.
#include "impact/impact_case.hpp"

#include "analytic/impact.hpp"
#include "contact/hertz.hpp"
#include "harness/case_config.hpp"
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

class Impact final : public Case {
public:
  Impact(CaseConfig c, ImpactPartner partner) : c_(std::move(c)), partner_(partner) {
    const YamlReader r(c_.file);
    const YAML::Node s = r.child(c_.root, "", "sphere");
    radius_ = positive(r, r.child(s, "sphere", "radius"), "sphere.radius");
    density_ = positive(r, r.child(s, "sphere", "density"), "sphere.density");
    youngs_ = positive(r, r.child(s, "sphere", "youngs_modulus"), "sphere.youngs_modulus");
    poisson_ = r.number(r.child(s, "sphere", "poisson_ratio"), "sphere.poisson_ratio");
    speed_ = positive(r, r.child(s, "sphere", "speed"), "sphere.speed");
    k_lsd_ = positive(r, r.child(c_.root, "", "lsd_stiffness"), "lsd_stiffness");
    const std::string integ = r.text(r.child(c_.root, "", "integrator"), "integrator");
    if (!integrator_from_string(integ))
      r.fail("integrator", fmt::format("unknown integrator '{}'", integ), c_.root["integrator"]);
    integrator_ = *integrator_from_string(integ);
    steps_ = positive(r, r.child(c_.root, "", "steps_per_contact"), "steps_per_contact");
    if (const YAML::Node pub = c_.root["published"])
      published_ = {
          {positive(r, r.child(pub, "published", "max_overlap"), "published.max_overlap"),
           positive(r, r.child(pub, "published", "max_force"), "published.max_force"),
           positive(r, r.child(pub, "published", "contact_time"), "published.contact_time")}};
  }

  std::string name() const override { return c_.name; }
  std::string requirement() const override { return c_.requirement; }
  std::string source() const override { return c_.source; }
  std::string tolerances() const override {
    std::string t =
        fmt::format("|restitution error| <= {}; relative error <= {} for contact time, "
                    "overlap and force",
                    c_.tolerance("restitution_absolute"), c_.tolerance("relative_error"));
    if (partner_ == ImpactPartner::IdenticalSphere)
      t += fmt::format("; momentum to {} of its scale", c_.tolerance("momentum_relative"));
    return t + " (README.md beside case.yaml)";
  }
  std::vector<Point> points(const std::string&) const override { return c_.points; }

  PointResult run(const Point& point, const std::string&) const override {
    const bool hertz = point.options.at("law") == "hertz";
    const double e = point.values.at("e_n");
    Scene s;
    s.source = c_.file;
    s.materials = {{"glass", density_, youngs_, poisson_}};
    s.contact.law = hertz ? NormalLaw::Hertz : NormalLaw::LinearSpringDashpot;
    s.contact.k_n = s.contact.k_n_wall = hertz ? 0.0 : k_lsd_;
    s.contact.e_n = s.contact.e_n_wall = e;
    const double gap = 0.05 * radius_; // start just apart
    const bool plane = partner_ == ImpactPartner::RigidPlane;
    if (plane) {
      s.walls = {{Vec3::Zero(), Vec3::UnitZ(), "plane"}}; // rigid: E_wall infinite by default
      s.particles = {{Vec3(0, 0, radius_ + gap), Vec3(0, 0, -speed_), radius_, 0}};
    } else {
      s.particles = {{Vec3(-radius_ - gap, 0, 0), Vec3(speed_, 0, 0), radius_, 0},
                     {Vec3(radius_ + gap, 0, 0), Vec3(-speed_, 0, 0), radius_, 0}};
      s.neighbor_search.method = NeighborMethod::AllPairs;
    }
    s.threads = 1;
    s.integrator = integrator_;

    const Particles initial = make_particles(s);
    // Pair: m* = m/2, R* = R/2, relative speed 2v; rigid plane: m* = m, R* = R, speed v.
    const double m_eff = plane ? initial.mass[0] : 0.5 * initial.mass[0];
    const double r_eff = plane ? radius_ : 0.5 * radius_;
    const double v = plane ? speed_ : 2.0 * speed_;
    const double e_star =
        plane ? effective_modulus(youngs_, poisson_, std::numeric_limits<double>::infinity(), 0.0)
              : effective_modulus(youngs_, poisson_, youngs_, poisson_);
    const analytic::HertzImpact hz = analytic::hertz_impact(v, m_eff, r_eff, e_star);
    const analytic::LsdImpact lsd =
        analytic::lsd_impact(v, m_eff, k_lsd_, damping_from_restitution(e, m_eff, k_lsd_));
    const double tc = hertz ? hz.contact_time : lsd.contact_time;
    s.time_step = {TimeStepSpec::Kind::Value, tc / steps_};
    s.end_time = 2.0 * gap / speed_ + 3.0 * tc;
    validate_scene(s);

    PointResult result;
    result.point = point;
    // Normal from particle 0 to particle 1, or out of the plane.
    ContactProbe probe = plane ? ContactProbe::wall(0, s.walls[0]) : ContactProbe::pair(1, 0);
    Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
    Simulation sim = compose(s);
    const auto start = std::chrono::steady_clock::now();
    std::visit(
        [&](auto& engine) {
          const auto momentum = [](const Particles& p) {
            Vec3 sum = Vec3::Zero();
            for (std::size_t i = 0; i < p.size(); ++i)
              sum += p.mass[i] * p.velocity[i];
            return sum;
          };
          p0 = momentum(engine.particles());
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
      throw std::runtime_error(fmt::format("{} {}: the contact did not end", c_.name, point.label));

    const double tol = c_.tolerance("relative_error");
    const double momentum_scale = 2.0 * initial.mass[0] * speed_;
    result.table.columns = {"quantity", "simulated", "analytic", "relative_error"};
    const auto row = [&](double id, const std::string& what, double sim_v, double ref) {
      result.table.rows.push_back({id, sim_v, ref, rel(sim_v, ref)});
      result.checks.push_back({fmt::format("{}: |simulated - analytic| / analytic", what),
                               rel(sim_v, ref), tol, rel(sim_v, ref) <= tol,
                               "row " + std::to_string(static_cast<int>(id))});
    };
    // quantity ids: 1 restitution, 2 contact time, 3 max overlap, 4 max force
    // Restitution: an absolute bound, as Chrono's contact tests state it.
    const double e_ref = hertz ? e : lsd.restitution;
    const double de = std::abs(probe.restitution() - e_ref);
    result.table.rows.push_back({1, probe.restitution(), e_ref, rel(probe.restitution(), e_ref)});
    result.checks.push_back({"restitution: |simulated - analytic|", de,
                             c_.tolerance("restitution_absolute"),
                             de <= c_.tolerance("restitution_absolute"), "row 1"});
    if (!hertz || e == 1.0) { // damped Hertz has no closed-form duration or overlap
      row(2, "contact time (s)", probe.contact_time(), tc);
      row(3, "max overlap (m)", probe.max_overlap(), hertz ? hz.max_overlap : lsd.max_overlap);
    }
    if (hertz && e == 1.0)
      row(4, "max force (N)", probe.max_force(), hz.max_force);
    if (hertz && e == 1.0 && published_) {
      const double pr = c_.tolerance("published_rounding");
      for (const auto& [what, ours, theirs] :
           {std::tuple{"max overlap", hz.max_overlap, (*published_)[0]},
            std::tuple{"max force", hz.max_force, (*published_)[1]},
            std::tuple{"contact time", hz.contact_time, (*published_)[2]}})
        result.checks.push_back({fmt::format("Hertz formula vs Chung and Ooi's printed {}", what),
                                 rel(ours, theirs), pr, rel(ours, theirs) <= pr,
                                 "the formulas reproduce the published table"});
    }
    const double dp = (p1 - p0).norm() / momentum_scale;
    if (!plane) // a wall takes momentum; a pair must keep it
      result.checks.push_back({"momentum change / (2 m v)", dp, c_.tolerance("momentum_relative"),
                               dp <= c_.tolerance("momentum_relative"),
                               "one force per pair, applied to both (Newton's third law)"});
    return result;
  }

private:
  CaseConfig c_;
  ImpactPartner partner_;
  double radius_, density_, youngs_, poisson_, speed_, k_lsd_, steps_;
  IntegratorKind integrator_;
  std::optional<std::array<double, 3>> published_;
};

} // namespace

std::unique_ptr<Case> make_impact_case(const std::string& case_yaml, ImpactPartner partner) {
  return std::make_unique<Impact>(
      read_case_config(case_yaml,
                       {"sphere", "lsd_stiffness", "integrator", "steps_per_contact", "published"}),
      partner);
}

} // namespace vdem::verification
