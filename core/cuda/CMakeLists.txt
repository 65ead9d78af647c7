# glasssim_core_cuda: the CUDA backend. It runs the same GS_HD physics headers and step recipe as
# the CPU backend, instantiated with a CUDA executor (cuda_executor.h). core/CMakeLists.txt adds
# this directory when the build has CUDA; backends/ links it. Its headers are core's (core/cuda/).

# Real sm_XX code for every requested architecture plus PTX of the newest one, so a newer GPU can
# still JIT the kernels: CMAKE_CUDA_ARCHITECTURES=90 gives 90-real;90-virtual.
set(glasssim_cuda_architectures "")
set(glasssim_cuda_newest "")
foreach(arch IN LISTS CMAKE_CUDA_ARCHITECTURES)
  if(arch MATCHES "^[0-9]+[a-z]?$")
    list(APPEND glasssim_cuda_architectures ${arch}-real)
    set(glasssim_cuda_newest ${arch})
  else()
    list(APPEND glasssim_cuda_architectures ${arch})
  endif()
endforeach()
if(glasssim_cuda_newest)
  list(APPEND glasssim_cuda_architectures ${glasssim_cuda_newest}-virtual)
endif()

set(glasssim_cuda_flags --extended-lambda --expt-relaxed-constexpr)

add_library(glasssim_core_cuda STATIC
  cuda_check.cpp
  device.cpp
  pass_timer.cpp
  cell_sort.cu
  pair_sort.cu
  cuda_executor.cu
  simulation_cuda.cu
)
set_target_properties(glasssim_core_cuda PROPERTIES
  CUDA_ARCHITECTURES "${glasssim_cuda_architectures}"
  POSITION_INDEPENDENT_CODE ON)
# GS_HD lambdas (`[=] GS_HD (int i)`) are nvcc extended lambdas; the physics headers call constexpr
# std:: helpers (std::min, std::numeric_limits) from device code. PUBLIC: CUDA sources that use the
# executor (tests/cuda) need the same flags.
target_compile_options(glasssim_core_cuda PUBLIC $<$<COMPILE_LANGUAGE:CUDA>:${glasssim_cuda_flags}>)
# The static runtime keeps libcudart out of the bundle that goes to a GPU host; the driver is there.
target_link_libraries(glasssim_core_cuda
  PUBLIC CUDA::cudart_static glasssim_core
  PRIVATE glasssim_warnings)
