# glasssim_backends: builds the simulation backend a setup asks for (CPU, or CUDA where the build
# has it) and times any of them (bench.h). The one library that links both backends, so neither
# core library depends on the other.
add_library(glasssim_backends STATIC
  backends.cpp
  bench.cpp
)
glasssim_export_headers(glasssim_backends backends)
target_link_libraries(glasssim_backends PUBLIC glasssim_core PRIVATE glasssim_warnings)
if(GLASSSIM_HAVE_CUDA)
  # Only this library's sources see GLASSSIM_HAVE_CUDA: no one else branches on the build.
  target_compile_definitions(glasssim_backends PRIVATE GLASSSIM_HAVE_CUDA=1)
  target_link_libraries(glasssim_backends PRIVATE glasssim_core_cuda)
endif()
