// What the oblique impacts share (oblique_runs.hpp).
#include "oblique/oblique_runs.hpp"

#include "harness/geometry.hpp"
#include "io/scene_yaml.hpp"

#include <fmt/format.h>

namespace vdem::verification::oblique {

bool read_hertz(const CaseConfig& c, const Point& point, const std::string& linear_name) {
  const std::string law = point.option("law");
  if (law != linear_name && law != "hertz")
    throw InputError(
        c.file(), point.origin + ".law",
        fmt::format("must be {} or hertz, got '{}' (point '{}')", linear_name, law, point.label));
  return law == "hertz";
}

double read_theta(const CaseConfig& c, const Point& point, bool head_on_allowed) {
  const double theta_deg = point.value("theta");
  if (!((head_on_allowed ? theta_deg >= 0.0 : theta_deg > 0.0) && theta_deg < 90.0))
    throw InputError(c.file(), point.origin + ".theta",
                     fmt::format("must be in {}0, 90) degrees, got {} (point '{}')",
                                 head_on_allowed ? "[" : "(", theta_deg, point.label));
  return theta_deg * kDeg;
}

PlaneTolerances read_plane_tolerances(const CaseConfig& c, const std::string& v) {
  using T = PlaneTolerances;
  const std::pair<double T::*, const char*> keys[] = {{&T::reference, "reference_convergence"},
                                                      {&T::angle, "rebound_angle_deg"},
                                                      {&T::spin, "spin_over_speed"},
                                                      {&T::ratio, "tangential_restitution"},
                                                      {&T::normal, "normal_restitution"},
                                                      {&T::rigid, "rigid_tangential_over_speed"},
                                                      {&T::energy, "energy_relative"}};
  T t;
  for (const auto& [member, key] : keys)
    t.*member = c.tolerance(v, key);
  return t;
}

Vec3 read_normal(const CaseConfig& c, const std::string& v) {
  const std::vector<double> normal = c.numbers(v, "normal");
  if (normal.size() != 3 || !(Vec3(normal[0], normal[1], normal[2]).norm() > 0.0) ||
      !std::isfinite(Vec3(normal[0], normal[1], normal[2]).norm()))
    throw InputError(c.file(), "settings.normal", "must be a finite nonzero vector [x, y, z]");
  return Vec3(normal[0], normal[1], normal[2]).normalized();
}

double framework_mass(const Scene& s, double radius, int material) {
  Scene one = s;
  one.particles = {{Vec3::Zero(), Vec3::Zero(), radius, material}};
  return make_particles(one).mass[0];
}

void sphere_on_plane(Impact& im, double radius) {
  im.partner = Partner::RigidPlane;
  im.r1 = radius;
  im.r2 = std::numeric_limits<double>::infinity();
  im.a = {framework_mass(im.scene, radius), radius};
  im.b = analytic::wall();
}

void set_contact(Scene& s, const analytic::ObliqueContact& c) {
  s.contact.law = c.hertz ? NormalLaw::Hertz : NormalLaw::LinearSpringDashpot;
  s.contact.e_n = s.contact.e_n_wall = c.e_n;
  s.contact.end_of_contact = c.end;
  TangentialSpec& ts = s.contact.tangential;
  ts.law = c.hertz ? TangentialLaw::Mindlin : TangentialLaw::Linear;
  ts.friction = c.mu;
  if (!c.hertz) {
    s.contact.k_n = s.contact.k_n_wall = c.k_n;
    ts.k_t = c.k_t;
  }
  s.threads = 1;
}

void place_on_plane(Impact& im, double speed, double theta, double gap, double tc) {
  Scene& s = im.scene;
  const double r = im.r1;
  im.in = {speed * std::cos(theta), speed * std::sin(theta), 0.0, 0.0};
  im.t = tangent_to(im.n);
  im.axis = im.n.cross(im.t);
  const Vec3 vel = speed * (std::sin(theta) * im.t - std::cos(theta) * im.n);
  s.walls = {{Vec3::Zero(), im.n, "wall"}};
  s.particles = {{(r + gap) * im.n, vel, r, 0}};
  const double v_n = speed * std::cos(theta);
  s.end_time = 2.0 * gap / v_n + 3.0 * tc * std::pow(speed / v_n, 0.2);
}

References integrate_references(const Impact& im, double steps,
                                std::vector<analytic::ContactSample>* history) {
  return {analytic::integrate_oblique_impact(im.contact, im.a, im.b, im.in, steps),
          analytic::integrate_oblique_impact(im.contact, im.a, im.b, im.in, 2.0 * steps, history)};
}

Check reference_change_over_speed(const References& refs, double speed, double radius,
                                  double tolerance) {
  const analytic::ObliqueOutcome &coarse = refs.coarse, &ref = refs.fine;
  const double v = speed, r = radius;
  const double change =
      std::max({std::abs(coarse.v_n - ref.v_n) / v, std::abs(coarse.v_t - ref.v_t) / v,
                std::abs(r * (coarse.w1 - ref.w1)) / v});
  return at_most("fine integration: change of v_n', v_t', r w' (/ v) from N to 2N steps", change,
                 tolerance, "its own error, far below the limits (README)");
}

} // namespace vdem::verification::oblique
