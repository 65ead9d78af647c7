# glasssim_core: particle state, physics (GS_HD headers), neighbour grid, step recipe, CPU backend.
# The CUDA backend (core/cuda) is its own library on top of this one; backends/ chooses between them.
add_library(glasssim_core STATIC
  cpu/openmp_executor.cpp
  cpu/simulation_cpu.cpp
  body_rows.cpp
  body_shapes.cpp
  initial_state.cpp
  particle_state.cpp
  stability_limits.cpp
  state_io.cpp
  step_params.cpp
  time_step.cpp
  thesis_scenes.cpp
  tool_path.cpp
  viscosity_solve_stats.cpp
)
glasssim_export_headers(glasssim_core core)
target_link_libraries(glasssim_core PUBLIC OpenMP::OpenMP_CXX PRIVATE glasssim_warnings)
# -O3 for the per-particle loops. No -march=native (CI and the GPU host are other machines): the
# top-level GLASSSIM_X86_64_V3 picks x86-64-v3 by what the build host runs.
target_compile_options(glasssim_core PRIVATE $<$<AND:$<CONFIG:Release>,$<COMPILE_LANGUAGE:CXX>>:-O3>
  # sqrt without errno: same results, lets the kernel loops vectorise.
  $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>)

if(GLASSSIM_HAVE_CUDA)
  add_subdirectory(cuda)
endif()
