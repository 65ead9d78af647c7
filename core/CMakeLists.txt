# glasssim_core: particle state, physics (GS_HD headers), neighbour grid, CPU backend; the CUDA
# backend is added when the build has CUDA.
add_library(glasssim_core STATIC
  tool_path.cpp
)
target_include_directories(glasssim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glasssim_core PUBLIC OpenMP::OpenMP_CXX PRIVATE glasssim_warnings)
