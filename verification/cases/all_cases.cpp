// The list of every verification case. A new case adds one line here (doc/adding-a-case.md).
#include "dem02_bouncing_particle/dem02.hpp"
#include "dem03_stacked_particles/dem03.hpp"
#include "harness/registry.hpp"
#include "head_on_collision/head_on_collision.hpp"
#include "sphere_plane_impact/sphere_plane_impact.hpp"
#include "stability_damped/stability_damped.hpp"
#include "stability_elastic/stability_elastic.hpp"
#include "stability_fast_impact/stability_fast_impact.hpp"
#include "stability_rest/stability_rest.hpp"
#include "stability_scale/stability_scale.hpp"
#include "stability_stiff/stability_stiff.hpp"

namespace vdem::verification {

Registry make_registry(const std::string& data_root) {
  Registry r;
  r.add(make_dem02_case(data_root));
  r.add(make_dem03_case(data_root));
  r.add(make_head_on_collision_case(data_root));
  r.add(make_sphere_plane_impact_case(data_root));
  r.add(make_stability_elastic_case(data_root));
  r.add(make_stability_damped_case(data_root));
  r.add(make_stability_stiff_case(data_root));
  r.add(make_stability_fast_impact_case(data_root));
  r.add(make_stability_rest_case(data_root));
  r.add(make_stability_scale_case(data_root));
  return r;
}

} // namespace vdem::verification
