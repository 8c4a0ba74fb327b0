cmake_minimum_required(VERSION 3.18)
project(seiche VERSION 0.1.0 LANGUAGES CXX)

# seiche: SPH water coupled to a deal.II plate through node-to-line contact.
# One library per folder; deal.II is found and included only by solid_dealii.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SEICHE_WITH_DEALII "Build the deal.II plate solver (solid_dealii) and the seiche application" ON)
option(SEICHE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SEICHE_BUILD_BENCHMARKS "Build the speed benchmarks" ON)
# Off by default: the binaries run on any x86-64. On, every target is built for
# the building machine's instruction set (AVX2 / AVX-512 where it has them):
# faster force passes, results equal to rounding only, and binaries that may
# not run on another machine (docs/performance.md, "The build").
option(SEICHE_NATIVE "Build for this machine's CPU (-march=native)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SEICHE_NATIVE)
  add_compile_options(-march=native)
endif()

# The linker. deal.II's link line names about 250 shared libraries: GNU ld
# takes about 30 s for each executable that links it, gold under 2 s
# (docs/performance.md, "The build"). gold ships with Debian's binutils; a
# toolchain without it keeps its default linker.
set(SEICHE_LINKER "gold" CACHE STRING
    "Linker passed as -fuse-ld=<name> when the compiler accepts it (gold, lld, bfd); empty: the compiler's default")
if(SEICHE_LINKER)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=${SEICHE_LINKER}" SEICHE_LINKER_${SEICHE_LINKER}_WORKS)
  if(SEICHE_LINKER_${SEICHE_LINKER}_WORKS)
    add_link_options(-fuse-ld=${SEICHE_LINKER})
  else()
    message(STATUS "seiche: -fuse-ld=${SEICHE_LINKER} is not available; the default linker is used")
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# Git revision for /meta, taken at every build (not at configure time).
set(SEICHE_GIT_REVISION_HEADER ${PROJECT_BINARY_DIR}/generated/seiche_git_revision.h)
add_custom_target(seiche_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${SEICHE_GIT_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${SEICHE_GIT_REVISION_HEADER}
  COMMENT "git revision for /meta")

add_subdirectory(core)
add_subdirectory(fluid_sph)
add_subdirectory(coupler)
if(SEICHE_WITH_DEALII)
  add_subdirectory(solid_dealii)
  add_subdirectory(app)
endif()

if(SEICHE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(SEICHE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
