#pragma once
// What the oblique impacts share: DEM05, THORNTON and the oblique shape (CHUNG_OOI_4 to 8).
// One impact of sphere 1 on a rigid plane or on sphere 2, without gravity, with Coulomb
// friction, described once for the framework (its scene) and once for the fine integration
// (analytic/oblique_impact.hpp) from the same contact description; run and observed the same
// way; and a study's errors taken as the envelope over the phase of the first touch in a step.
// Each case keeps its own set-up of the incidence, its table and its checks.
#include "analytic/oblique_impact.hpp"
#include "harness/case_config.hpp"
#include "harness/sums.hpp" // kinetic_energy, rotational_energy
#include "harness/timed_run.hpp"
#include "simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace vdem::verification::oblique {

constexpr double kDeg = std::numbers::pi / 180.0;

enum class Partner { RigidPlane, Sphere };

// One impact ready to run: the framework's scene and the fine integration's description of it.
struct Impact {
  Partner partner = Partner::RigidPlane;
  Scene scene;
  Vec3 n, t, axis; // the contact's normal (partner to sphere 1), tangent, n x t
  analytic::ObliqueContact contact;
  analytic::Sphere a, b;
  analytic::Incidence in;
  double r1 = 0, r2 = 0; // m (r2 infinite for the plane)
};

// What a run of the framework gives, in the contact's frame.
struct Observed {
  double v_n = 0, v_t = 0, w1 = 0, w2 = 0, slip = 0; // after; slip with the full radii
  double energy_in = 0, energy_out = 0;              // J
  double max_normal = 0, max_tangential = 0;         // of the contact force on sphere 1, N
  double spin_change = 0;                            // max over the spheres |w' - w0|, rad/s
  bool separated = false;
};

// A point's `law`: true for hertz, false for the linear law (named `linear_name` in the case's
// YAML); anything else is refused.
bool read_hertz(const CaseConfig& c, const Point& point, const std::string& linear_name);

// A point's `theta` in degrees, in [0, 90) (head on allowed) or else (0, 90); in radians.
double read_theta(const CaseConfig& c, const Point& point, bool head_on_allowed);

// The limits DEM05 and THORNTON both check a sphere on the plane against (each case's README
// says where they come from): tolerances.reference_convergence, rebound_angle_deg,
// spin_over_speed, tangential_restitution, normal_restitution, rigid_tangential_over_speed and
// energy_relative of variant v, read in that order.
struct PlaneTolerances {
  double reference = 0, angle = 0, spin = 0, ratio = 0, normal = 0, rigid = 0, energy = 0;
};
PlaneTolerances read_plane_tolerances(const CaseConfig& c, const std::string& v);

// settings.normal of variant v: a finite nonzero vector [x, y, z], normalised.
Vec3 read_normal(const CaseConfig& c, const std::string& v);

// The mass the framework gives a sphere of this radius and material of s (kg).
double framework_mass(const Scene& s, double radius, int material = 0);

// Sphere 1, of this radius and the framework's mass for material 0 of im.scene, against the
// rigid plane (DEM05, THORNTON).
void sphere_on_plane(Impact& im, double radius);

// The scene's contact as c describes it: Hertz with Mindlin's tangential law, or the linear
// law (c.k_n, also on walls) with a linear tangential spring c.k_t; restitution c.e_n (the
// framework derives its dashpots from it), friction c.mu, and a contact that pulls until the
// overlap ends (c.end); one thread.
void set_contact(Scene& s, const analytic::ObliqueContact& c);

// Sphere 1 (im.r1, no spin) on the plane through the origin of normal n, at `speed` and `theta`
// (rad) from the normal, `gap` from the plane; the run lasts the approach, the contact (tc head
// on, longer at the smaller normal speed as v_n^(-1/5), Hertz's rule) and as long again apart.
// Given im.n and im.r1, fills im.t, axis, in, and the scene's wall, particle and end time
// (DEM05, THORNTON).
void place_on_plane(Impact& im, double speed, double theta, double gap, double tc);

// The fine integration at `steps` and 2 `steps` per scale: the change from the coarse to the
// fine bounds the fine one's own error. history: the fine one's samples, if asked for.
struct References {
  analytic::ObliqueOutcome coarse, fine;
};
References integrate_references(const Impact& im, double steps,
                                std::vector<analytic::ContactSample>* history = nullptr);

// DEM05's and THORNTON's check of the references: their change of v_n', v_t' and r w' in units
// of the speed, at most `tolerance`.
Check reference_change_over_speed(const References& refs, double speed, double radius,
                                  double tolerance);

// Runs the impact, following the contact force on sphere 1 at every step (its largest normal
// and tangential parts) and calling watch(engine) after each step as well.
template <class Watch> Observed simulate(const Impact& im, RunStats& stats, Watch&& watch) {
  Observed o;
  const Scene& s = im.scene;
  const bool plane = im.partner == Partner::RigidPlane;
  run_timed(s, stats, [&](auto& engine) {
    const Particles& p0 = engine.particles();
    o.energy_in = kinetic_energy(p0) + rotational_energy(p0);
    const std::vector<Vec3> w_in = p0.angular_velocity;
    engine.run(s.end_time, [&](const auto& en) {
      const Particles& p = en.particles();
      // The contact force on sphere 1 (its only force), split along the current normal.
      const Vec3 nn = plane ? im.n : Vec3((p.position[0] - p.position[1]).normalized());
      const Vec3 f = p.force[0];
      const double fn = f.dot(nn);
      o.max_normal = std::max(o.max_normal, std::abs(fn));
      o.max_tangential = std::max(o.max_tangential, (f - fn * nn).norm());
      watch(en);
      return true;
    });
    const Particles& p = engine.particles();
    const Vec3 rel = plane ? p.velocity[0] : Vec3(p.velocity[0] - p.velocity[1]);
    o.v_n = rel.dot(im.n);
    o.v_t = rel.dot(im.t);
    o.w1 = p.angular_velocity[0].dot(im.axis);
    o.w2 = plane ? 0.0 : p.angular_velocity[1].dot(im.axis);
    for (std::size_t i = 0; i < p.size(); ++i)
      o.spin_change = std::max(o.spin_change, (p.angular_velocity[i] - w_in[i]).norm());
    o.energy_out = kinetic_energy(p) + rotational_energy(p);
    const double gap = plane ? p.position[0].dot(im.n) - im.r1
                             : (p.position[0] - p.position[1]).norm() - im.r1 - im.r2;
    o.separated = gap > 0.0 && o.v_n > 0.0;
  });
  o.slip = o.v_t - im.r1 * o.w1 - (plane ? 0.0 : im.r2 * o.w2);
  return o;
}

inline Observed simulate(const Impact& im, RunStats& stats) {
  return simulate(im, stats, [](const auto&) {});
}

// A study's run at one step: where in a step the sphere first touches decides much of a
// classic scheme's error (the force's slope jumps there), so one run's error swings by 100x
// between neighbouring steps. run(kind, phase) runs the point with the first touch `phase` of a
// step later, for 4 phases; the errors |simulated - reference| of the table's rows from
// `first_error_row` on are the worst over them (the envelope the order is fitted to).
template <class Run>
StudyRun phase_envelope(const std::string& integrator, double fraction, double first_error_row,
                        Run&& run) {
  const auto kind = integrator_from_string(integrator);
  if (!kind)
    throw std::invalid_argument("unknown integrator '" + integrator + "'");
  StudyRun out{integrator, fraction, 0.0, 0, 0, 0.0, 0.0, 0.0};
  constexpr int kPhases = 4;
  for (int k = 0; k < kPhases; ++k) {
    const PointResult r = run(*kind, double(k) / kPhases);
    out.dt = r.stats.dt;
    out.steps += r.stats.steps;
    out.force_evaluations += r.stats.force_evaluations;
    out.wall_seconds += r.stats.wall_seconds;
    double sum2 = 0;
    int count = 0;
    for (const auto& row : r.table.rows)
      if (row[0] >= first_error_row) {
        const double e = std::abs(row[1] - row[2]);
        out.max_error = std::max(out.max_error, e);
        sum2 += e * e;
        ++count;
      }
    out.rms_error = std::max(out.rms_error, count ? std::sqrt(sum2 / count) : 0.0);
  }
  return out;
}

} // namespace vdem::verification::oblique
