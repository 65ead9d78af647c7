# glasssim_cuda_tests: the CUDA backend against the CPU reference (label gpu). Every test skips
# with "no CUDA device" where none is usable, except the one that checks that very error.
# glasssim_cuda_bench: the CUDA benchmark table tools/gpu-check prints.
if(NOT GLASSSIM_HAVE_CUDA)
  return()
endif()

add_executable(glasssim_cuda_tests
  crash_backtrace.cpp
  cell_sort_test.cu
  cuda_graph_test.cu
  parallel_reduce_test.cu
  cuda_device_test.cpp
  grip_reaction_parity_test.cpp
  rigid_pieces_carlson2004_parity_test.cpp
  rigid_pieces_gpu.cu
  simulation_cuda_parity_test.cpp
  viscosity_weiler2018_parity_test.cpp
  cuda_test_support.cpp
  cuda_volume_test.cpp
  ../render/frame_compare.cpp
  ../render/golden_file.cpp
)
# The same sm_90 + compute_90 PTX list as the backend library.
get_target_property(glasssim_cuda_architectures glasssim_core_cuda CUDA_ARCHITECTURES)
set_target_properties(glasssim_cuda_tests PROPERTIES CUDA_ARCHITECTURES "${glasssim_cuda_architectures}")
target_link_libraries(glasssim_cuda_tests PRIVATE glasssim_backends glasssim_core_cuda glasssim_render
  glasssim_io glasssim_analysis glasssim_test_headers GTest::gmock GTest::gtest_main glasssim_warnings)
target_compile_definitions(glasssim_cuda_tests PRIVATE
  GLASSSIM_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(glasssim_cuda_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)
# No GPU needed: a __host__ __device__ lambda defined in two objects of one binary crashes it
# (core/cuda/compiled_once.h).
add_test(NAME CudaLambdas.NoneIsDefinedInTwoObjectsOfTheTestBinary
  COMMAND ${PROJECT_SOURCE_DIR}/tools/check-cuda-lambdas $<TARGET_OBJECTS:glasssim_cuda_tests>
    $<TARGET_OBJECTS:glasssim_core_cuda>)
set_tests_properties(CudaLambdas.NoneIsDefinedInTwoObjectsOfTheTestBinary PROPERTIES LABELS unit)

add_executable(glasssim_cuda_bench cuda_bench_main.cpp cuda_test_support.cpp)
target_link_libraries(glasssim_cuda_bench PRIVATE glasssim_backends glasssim_core_cuda
  glasssim_test_headers glasssim_warnings)
