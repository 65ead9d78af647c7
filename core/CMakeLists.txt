# glasssim_core: particle state, physics (GS_HD headers), neighbour grid, step recipe, CPU backend;
# the CUDA backend (core/cuda, its own library) is linked in when the build has CUDA.
add_library(glasssim_core STATIC
  bench.cpp
  cpu/openmp_executor.cpp
  cpu/simulation_cpu.cpp
  initial_state.cpp
  particle_state.cpp
  simulation.cpp
  stability_limits.cpp
  state_io.cpp
  step_params.cpp
  thesis_scenes.cpp
  tool_path.cpp
  viscosity_solve_stats.cpp
)
target_include_directories(glasssim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glasssim_core PUBLIC OpenMP::OpenMP_CXX PRIVATE glasssim_warnings)
# -O3 for the per-particle loops. No -march=native (CI and the GPU host are other machines): the
# top-level GLASSSIM_X86_64_V3 picks x86-64-v3 by what the build host runs.
target_compile_options(glasssim_core PRIVATE $<$<AND:$<CONFIG:Release>,$<COMPILE_LANGUAGE:CXX>>:-O3>
  # sqrt without errno: same results, lets the kernel loops vectorise.
  $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>)

if(GLASSSIM_HAVE_CUDA)
  target_compile_definitions(glasssim_core PUBLIC GLASSSIM_HAVE_CUDA=1)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cuda/CMakeLists.txt)
    add_subdirectory(cuda)
    target_link_libraries(glasssim_core PUBLIC glasssim_core_cuda)
  endif()
endif()
