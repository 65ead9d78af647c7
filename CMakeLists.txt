cmake_minimum_required(VERSION 3.25)
project(glasssim VERSION 0.1.0 LANGUAGES C CXX)

set(GLASSSIM_CUDA AUTO CACHE STRING "Build the CUDA backend: AUTO (when nvcc is found), ON or OFF")
set_property(CACHE GLASSSIM_CUDA PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(CheckLanguage)
set(GLASSSIM_HAVE_CUDA OFF)
if(GLASSSIM_CUDA STREQUAL "ON" OR GLASSSIM_CUDA STREQUAL "AUTO")
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    enable_language(CUDA)
    # CMake 3.25 does not know nvcc's C++20 flag (added in CMake 3.26), so CUDA_STANDARD 20 fails
    # at generate time; nvcc 12+ takes -std=c++20.
    if(NOT DEFINED CMAKE_CUDA20_STANDARD_COMPILE_OPTION)
      set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "-std=c++20")
      set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "-std=c++20")
    endif()
    set(CMAKE_CUDA_STANDARD 20)
    set(CMAKE_CUDA_STANDARD_REQUIRED ON)
    find_package(CUDAToolkit REQUIRED)
    set(GLASSSIM_HAVE_CUDA ON)
  elseif(GLASSSIM_CUDA STREQUAL "ON")
    message(FATAL_ERROR "GLASSSIM_CUDA=ON but no CUDA compiler (nvcc) was found")
  endif()
elseif(NOT GLASSSIM_CUDA STREQUAL "OFF")
  message(FATAL_ERROR "GLASSSIM_CUDA must be AUTO, ON or OFF, not '${GLASSSIM_CUDA}'")
endif()
message(STATUS "glasssim: CUDA backend ${GLASSSIM_HAVE_CUDA}")

# MPI spreads a sweep's cases over ranks (docs/sweep.md); Debian's OpenMPI (libopenmpi-dev).
set(GLASSSIM_MPI AUTO CACHE STRING "Sweeps over MPI ranks: AUTO (when MPI is found), ON or OFF")
set_property(CACHE GLASSSIM_MPI PROPERTY STRINGS AUTO ON OFF)
set(GLASSSIM_HAVE_MPI OFF)
if(GLASSSIM_MPI STREQUAL "ON" OR GLASSSIM_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(GLASSSIM_HAVE_MPI ON)
  elseif(GLASSSIM_MPI STREQUAL "ON")
    message(FATAL_ERROR "GLASSSIM_MPI=ON but no MPI was found (Debian: apt-get install "
                        "libopenmpi-dev openmpi-bin)")
  endif()
elseif(NOT GLASSSIM_MPI STREQUAL "OFF")
  message(FATAL_ERROR "GLASSSIM_MPI must be AUTO, ON or OFF, not '${GLASSSIM_MPI}'")
endif()
message(STATUS "glasssim: MPI sweeps ${GLASSSIM_HAVE_MPI}")

# x86-64-v3 (AVX2, FMA, BMI2): the CPU backend's SIMD lanes (core/cpu/openmp_executor.h) take 8
# floats instead of 4. On by default when the build host runs such code: each machine builds its
# own binary, and one built with it needs x86-64-v3 where it runs (docs/physics.md). All host code
# gets it, nvcc's host side too (not the device code), so the copies of an inline function that
# the linker merges across objects were compiled alike. No FMA contraction anywhere on the host:
# lanes and scalar loops must round alike (bit identity); without -march there is no FMA to fuse.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
check_cxx_source_runs([[
int main() { __builtin_cpu_init(); return __builtin_cpu_supports("x86-64-v3") ? 0 : 1; }
]] GLASSSIM_BUILD_HOST_RUNS_X86_64_V3)
unset(CMAKE_REQUIRED_FLAGS)
option(GLASSSIM_X86_64_V3 "Compile host code for x86-64-v3 (AVX2): 8-float SIMD lanes"
       ${GLASSSIM_BUILD_HOST_RUNS_X86_64_V3})
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
if(GLASSSIM_X86_64_V3)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=x86-64-v3>
                      $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-march=x86-64-v3,-ffp-contract=off>)
endif()
message(STATUS "glasssim: x86-64-v3 host code ${GLASSSIM_X86_64_V3}")

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# Warnings are errors-in-spirit: the tree builds with zero of them.
add_library(glasssim_warnings INTERFACE)
target_compile_options(glasssim_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra>
  $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-Wall,-Wextra>)

# Each library exports only its own headers: its include root (in the build tree) holds one link,
# named after the library's source folder, to that folder. A target sees the headers of the
# libraries it links and no others, so a render/ source that includes "io/..." does not compile.
# The layering itself (which folder may include which, core/cuda and render/cuda included) is
# checked by tools/check-layers.cmake (tests Layers.*, docs/architecture.md).
function(glasssim_export_headers target folder)
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  # Relative, so that the source and build trees can move together.
  file(RELATIVE_PATH target_folder ${parent} ${PROJECT_SOURCE_DIR}/${folder})
  file(CREATE_LINK ${target_folder} ${root}/${folder} SYMBOLIC)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${root})
  else()
    target_include_directories(${target} PUBLIC ${root})
  endif()
endfunction()

enable_testing()
include(GoogleTest)

# Dependency direction: app -> {sweep -> analysis, backends, render} -> io -> core
# (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(backends)
add_subdirectory(io)
add_subdirectory(analysis)
add_subdirectory(sweep)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(tests)
