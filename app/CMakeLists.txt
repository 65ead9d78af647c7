configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)

# The app's pieces as a library, so tests drive the same run loop the executable does.
add_library(glasssim_app STATIC
  cli_suggest.cpp
  cmd_bench.cpp
  cmd_compare.cpp
  cmd_info.cpp
  cmd_live.cpp
  cmd_render.cpp
  cmd_replay.cpp
  cmd_run.cpp
  cmd_sweep.cpp
  driven_command.cpp
  frame_writer.cpp
  interrupt.cpp
  openmp_wait.cpp
  progress.cpp
  run_loop.cpp
  scene_warnings.cpp
)
glasssim_export_headers(glasssim_app app)
target_include_directories(glasssim_app PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(glasssim_app PUBLIC glasssim_backends glasssim_io glasssim_analysis
  glasssim_sweep glasssim_render glasssim_falcon CLI11::CLI11 Threads::Threads
  PRIVATE glasssim_warnings)

add_executable(glasssim main.cpp)
target_link_libraries(glasssim PRIVATE glasssim_app glasssim_warnings)
