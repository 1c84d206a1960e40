# The DEM library, in layers that include one way only (doc/architecture.md):
#   base/ -> contact/, walls/, neighbor/, integrators/, forces/ -> scene/ -> simulation/ -> io/, probes/
add_library(vdem_framework
  contact/linear_spring_dashpot.cpp
  forces/uniform_gas.cpp
  integrators/integrators.cpp
  neighbor/neighbor_search.cpp
  scene/insertion.cpp
  walls/triangle_mesh.cpp
  scene/material_pairs.cpp
  scene/properties.cpp
  scene/stability.cpp
  scene/start_checks.cpp
  simulation/simulation.cpp
  io/atomic_file.cpp
  io/checkpoint.cpp
  io/end_state.cpp
  io/scene_yaml.cpp
  io/stl_reader.cpp
  io/trajectory_csv.cpp
  io/yaml_reader.cpp
  io/scene_outputs.cpp
  io/vtk_output.cpp)
add_library(vdem::framework ALIAS vdem_framework)
target_include_directories(vdem_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vdem_framework PUBLIC Eigen3::Eigen fmt::fmt yaml-cpp PRIVATE ParaViewVTK::IO)
# Checkpoints (io/checkpoint.*) through HDF5's C++ API; nothing else sees HDF5.
target_include_directories(vdem_framework PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(vdem_framework PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_compile_definitions(vdem_framework PRIVATE ${HDF5_DEFINITIONS})
# What a checkpoint records of the program that wrote it: the version, and the commit the build
# was configured at (informative; a resume refuses another version).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE VDEM_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT VDEM_COMMIT)
  set(VDEM_COMMIT unknown)
endif()
set_source_files_properties(io/checkpoint.cpp PROPERTIES COMPILE_DEFINITIONS
  "VDEM_VERSION=\"${PROJECT_VERSION}\";VDEM_COMMIT=\"${VDEM_COMMIT}\"")
find_package(OpenMP REQUIRED)
target_link_libraries(vdem_framework PUBLIC OpenMP::OpenMP_CXX)
# GCC leaves some of Eigen's small fixed-size expressions (v += c * a on a 3-vector) as calls;
# in a one-particle step those calls cost more than the arithmetic. Eigen lets a project say
# how strongly its internals are inlined.
target_compile_definitions(vdem_framework PUBLIC "EIGEN_STRONG_INLINE=inline __attribute__((always_inline))")
