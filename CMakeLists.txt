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
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(ParaViewVTK REQUIRED) # VTK as Debian's ParaView ships it

enable_testing()

# Where the cases and scenes live; the vdem program reads them from here unless told otherwise.
set(VDEM_DATA_ROOT "${PROJECT_SOURCE_DIR}")

add_subdirectory(framework)
add_subdirectory(verification)
add_subdirectory(apps)
add_subdirectory(tests)
add_subdirectory(bench)
