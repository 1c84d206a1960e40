add_library(vdem_verification
  analytic/bounce.cpp
  analytic/stacked_particles.cpp
  harness/case_config.cpp
  harness/registry.cpp
  harness/runner.cpp
  harness/study.cpp
  cases/all_cases.cpp
  cases/dem02_bouncing_particle/dem02.cpp
  cases/head_on_collision/head_on_collision.cpp
  cases/impact/impact_case.cpp
  cases/sphere_plane_impact/sphere_plane_impact.cpp
  cases/dem03_stacked_particles/dem03.cpp
  cases/stability_elastic/stability_elastic.cpp
  cases/stability_damped/stability_damped.cpp
  cases/stability_stiff/stability_stiff.cpp
  cases/stability_fast_impact/stability_fast_impact.cpp
  cases/stability_rest/stability_rest.cpp
  cases/stability_scale/stability_scale.cpp
  cases/stability/stability_map.cpp)
add_library(vdem::verification ALIAS vdem_verification)
target_include_directories(vdem_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cases)
target_link_libraries(vdem_verification PUBLIC vdem::framework)
