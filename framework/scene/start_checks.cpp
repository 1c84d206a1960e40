#include "scene/start_checks.hpp"

#include "base/errors.hpp"
#include "neighbor/neighbor_search.hpp"
#include "scene/properties.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace vdem {

namespace {

constexpr double kSmallest = std::numeric_limits<double>::min(); // the smallest normal double
constexpr double kLargest = std::numeric_limits<double>::max();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

[[noreturn]] void fail(const Scene& s, const std::string& key, const std::string& problem) {
  throw InputError(s.source, key, problem);
}

const char* const kAllowOverlap = "a scene that starts compressed says allow_initial_overlap: true";

} // namespace

void check_representable(const Scene& s) {
  for (std::size_t k = 0; k < s.materials.size(); ++k)
    if (!(s.materials[k].density >= kSmallest))
      fail(s, fmt::format("materials[{}].density", k),
           fmt::format("{} kg/m^3 is below the smallest normal double ({:.3g}): the masses "
                       "of its particles would lose their precision or underflow to 0",
                       s.materials[k].density, kSmallest));
  const Particles p = make_particles(s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParticleSpec& ps = s.particles[i];
    if (!(p.mass[i] >= kSmallest && p.mass[i] <= kLargest))
      fail(s, fmt::format("particles[{}].radius", i),
           fmt::format("{} m with materials[{}].density {} kg/m^3 gives a mass of {:.3g} kg, "
                       "which {} (doubles are normal from {:.3g} to {:.3g})",
                       ps.radius, ps.material, s.materials.at(ps.material).density, p.mass[i],
                       p.mass[i] > kLargest ? "overflows" : "underflows", kSmallest, kLargest));
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParticleSpec& ps = s.particles[i];
    const double far = ps.position.cwiseAbs().maxCoeff();
    if (far * kEpsilon > kPositionResolution * ps.radius)
      fail(s, fmt::format("particles[{}].position", i),
           fmt::format("a coordinate of {:.3g} m is too far from the origin for a radius of "
                       "{:.3g} m: doubles there are some {:.3g} m apart, more than {} of the "
                       "radius, so no contact could be resolved",
                       far, ps.radius, far * kEpsilon, kPositionResolution));
  }
}

void check_initial_overlaps(const Scene& s) {
  const bool allow = s.allow_initial_overlap;
  const TriangleWalls triangles(s.meshes);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const ParticleSpec& p = s.particles[i];
    const std::string key = fmt::format("particles[{}].position", i);
    for (const PlaneWall& w : s.walls) {
      const double d = w.distance(p.position);
      if (d < 0.0)
        fail(s, key, fmt::format("centre is outside the walls (behind wall '{}')", shown(w.name)));
      if (d < p.radius && !allow)
        fail(s, key,
             fmt::format("overlaps wall '{}' at start by {:.6g} m (distance {} < radius {}); {}",
                         shown(w.name), p.radius - d, d, p.radius, kAllowOverlap));
    }
    for (const CylinderWall& w : s.cylinders) {
      const double d = w.signed_distance(p.position);
      if (d < 0.0)
        fail(s, key,
             fmt::format("centre is {} the cylinder '{}' (distance {:.6g} m on the wrong side)",
                         w.inside ? "outside" : "inside", shown(w.name), -d));
      if (d < p.radius && !allow)
        fail(
            s, key,
            fmt::format("overlaps cylinder '{}' at start by {:.6g} m (distance {} < radius {}); {}",
                        shown(w.name), p.radius - d, d, p.radius, kAllowOverlap));
    }
    if (!allow && !triangles.empty())
      if (const auto [d, t] = triangles.nearest(p.position); d < p.radius)
        fail(s, key,
             fmt::format("overlaps mesh '{}' at start by {:.6g} m (distance {} < radius {} to its "
                         "triangle {}); {}",
                         shown(s.meshes[triangles.mesh_of(t)].name), p.radius - d, d, p.radius,
                         t - triangles.first_of_mesh(triangles.mesh_of(t)), kAllowOverlap));
  }
  if (allow || !scene_has_pair_contacts(s))
    return; // particles that never meet may start anywhere
  // The pairs closer than r_i + r_j, from the cell grid the searches use (no skin).
  const Particles p = make_particles(s);
  CellGrid grid;
  HalfList list;
  build_half_list(p, 0.0, grid, list, s.periodic);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::size_t j = list.neighbors[k];
      const Vec3 shift = list.shift.empty() ? Vec3::Zero() : list.shift[k];
      const double d = (p.position[i] - p.position[j] - shift).norm();
      const double reach = p.radius[i] + p.radius[j];
      fail(s, fmt::format("particles[{}].position", j),
           fmt::format("overlaps particles[{}] at start by {:.6g} m (centres {} m apart{}, radii "
                       "{} + {} m); {}",
                       i, reach - d, d, shift == Vec3::Zero() ? "" : " through a periodic face",
                       p.radius[i], p.radius[j], kAllowOverlap));
    }
}

void check_run_length(const Scene& s, double dt) {
  if (!(dt > 0.0)) {
    // Only a step derived from a collision time can get here (a given value is > 0).
    const CollisionTimes t = collision_times(s);
    const double collision = s.time_step.kind == TimeStepSpec::Kind::MfixRule
                                 ? t.particle_particle
                                 : std::min(t.particle_wall_natural, t.particle_particle_natural);
    fail(s, "time_step",
         fmt::format("the step underflows to {} s ({} of a collision time of {:.3g} s): no run "
                     "can advance",
                     dt,
                     s.time_step.kind == TimeStepSpec::Kind::MfixRule
                         ? "1/50"
                         : fmt::format("{:.3g}", s.time_step.value),
                     collision));
  }
  const double steps = s.end_time / dt;
  if (std::isinf(steps))
    fail(s, "time_step",
         fmt::format("end_time {:.6g} s at a step of {:.6g} s is more steps than a double can "
                     "count (at most {:.0e} are run)",
                     s.end_time, dt, kMaxSteps));
  if (steps > kMaxSteps)
    fail(s, "time_step",
         fmt::format("end_time {:.6g} s at a step of {:.6g} s is {:.3g} steps, more than the "
                     "{:.0e} a run may take",
                     s.end_time, dt, steps, kMaxSteps));
}

void check_output_cadences(const Scene& s) {
  const double resolution = s.end_time * kEpsilon;
  const auto check = [&](const Cadence& c, const char* key) {
    if (c.every_time > 0.0 && c.every_time < resolution)
      fail(s, key,
           fmt::format("{:.3g} s is below the resolution of the times the run reaches (near "
                       "end_time {:.6g} s doubles are some {:.3g} s apart), so its multiples "
                       "cannot be told apart",
                       c.every_time, s.end_time, resolution));
  };
  if (s.outputs.vtk)
    check(s.outputs.vtk->cadence, "outputs.vtk.every_time");
  if (s.outputs.trajectory_csv)
    check(s.outputs.trajectory_csv->cadence, "outputs.trajectory_csv.every_time");
  if (s.checkpoint)
    check(s.checkpoint->cadence, "checkpoint.every_time");
}

} // namespace vdem
