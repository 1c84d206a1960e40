cmake_minimum_required(VERSION 3.25)
project(vdem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
enable_language(C) # FindHDF5 checks its C library with the C compiler
find_package(HDF5 REQUIRED COMPONENTS C CXX) # checkpoints (framework/io/checkpoint.*)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(ParaViewVTK REQUIRED) # VTK as Debian's ParaView ships it

enable_testing()

# The source tree's data, compiled into the unit tests and the benchmark (they test the sources).
# The vdem program itself compiles in no path: it finds its data relative to its executable,
# in <bin>/../share/vdem (apps/data_root.hpp), with --data-root and $VDEM_DATA_ROOT to override.
set(VDEM_DATA_ROOT "${PROJECT_SOURCE_DIR}")

# The same rule in the build tree: build/apps/vdem reads build/share/vdem, whose data/ and
# verification/ are links to the source tree's folders, so an edited case.yaml or scene counts
# at once, without configuring again.
set(VDEM_BUILD_DATA_ROOT "${PROJECT_BINARY_DIR}/share/vdem")
file(MAKE_DIRECTORY "${VDEM_BUILD_DATA_ROOT}")
foreach(folder data verification)
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${VDEM_BUILD_DATA_ROOT}/${folder}" SYMBOLIC)
endforeach()

# Installed: PREFIX/bin/vdem and PREFIX/share/vdem with what vdem reads at run time: data/
# (scenes, reference tables) and each case folder's YAML files (case.yaml, and a scene a case
# keeps beside it) and README.md. The share folder must stay at ../share/vdem from bin, the rule
# the program follows.
install(DIRECTORY data/ DESTINATION share/vdem/data
  PATTERN "*.xyzr" EXCLUDE) # generated particle files (bench/settling/gen_scene.py), not sources
file(GLOB vdem_case_files CONFIGURE_DEPENDS
  RELATIVE "${PROJECT_SOURCE_DIR}/verification/cases"
  "${PROJECT_SOURCE_DIR}/verification/cases/*/*.yaml"
  "${PROJECT_SOURCE_DIR}/verification/cases/*/README.md")
foreach(file IN LISTS vdem_case_files)
  get_filename_component(folder "${file}" DIRECTORY)
  install(FILES "verification/cases/${file}" DESTINATION "share/vdem/verification/cases/${folder}")
endforeach()

add_subdirectory(framework)
add_subdirectory(verification)
add_subdirectory(apps)
add_subdirectory(tests)
add_subdirectory(bench)

# libFuzzer targets (fuzz/, doc/reliability.md): clang only, through the `fuzz` preset.
option(VDEM_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(VDEM_FUZZ)
  add_subdirectory(fuzz)
endif()
