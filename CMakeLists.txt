cmake_minimum_required(VERSION 3.25)
project(plunge VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compile

# Plunge: explicit ALE code for water and soft-soil impacts. One library target per
# folder (see ../shared/DESIGN.md "Layout"); a folder links only the folders above it.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PLUNGE_WERROR "Treat warnings as errors" ON)
option(PLUNGE_NATIVE "Tune for this CPU (bench builds only)" OFF)
option(PLUNGE_TESTS "Build the tests" ON)
option(PLUNGE_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(SUNDIALS REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
if(PLUNGE_TESTS)
  find_package(GTest REQUIRED)
endif()

# Common flags for every Plunge target. -ffp-contract=off keeps results bitwise
# identical across builds and thread counts (no silent fused multiply-adds).
add_library(plunge_flags INTERFACE)
target_compile_options(plunge_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -ffp-contract=off)
if(PLUNGE_WERROR)
  target_compile_options(plunge_flags INTERFACE -Werror)
endif()
if(PLUNGE_NATIVE)
  # GCC 12 flags the deliberately undefined registers of its own AVX-512 intrinsics
  # (_mm256_undefined_pd, reached through Eigen) as maybe-uninitialized (GCC bug 105593): kept
  # as a warning, not an error, so the tests build under -march=native too.
  target_compile_options(plunge_flags INTERFACE -march=native -Wno-error=maybe-uninitialized)
endif()
target_include_directories(plunge_flags INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(plunge_flags INTERFACE OpenMP::OpenMP_CXX)

# Version and source paths known to the code (the executable reports them).
configure_file(core/version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/version.hpp @ONLY)
target_include_directories(plunge_flags INTERFACE ${PROJECT_BINARY_DIR}/generated)

foreach(folder core io eos materials euler lagrange coupling post app)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

if(PLUNGE_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLUNGE_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
