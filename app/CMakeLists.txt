configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/version.h @ONLY)

# The app's pieces as a library, so tests drive the same run loop the executable does.
add_library(glasssim_app STATIC
  bash_completion.cpp
  case_process.cpp
  cli.cpp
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
  dump_queue.cpp
  frame_writer.cpp
  interrupt.cpp
  openmp_wait.cpp
  output_schedule.cpp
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

# Generated from the command-line definition at build time, so they cannot drift from it: the bash
# completion (app/bash_completion.h) and the man pages (help2man, tools/make-man-pages).
add_executable(glasssim_make_completion make_bash_completion.cpp)
target_link_libraries(glasssim_make_completion PRIVATE glasssim_app glasssim_warnings)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/completion/glasssim
  COMMAND glasssim_make_completion ${CMAKE_CURRENT_BINARY_DIR}/completion/glasssim
  DEPENDS glasssim_make_completion
  COMMENT "Writing the bash completion of glasssim")
add_custom_target(glasssim_completion ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/completion/glasssim)

include(GNUInstallDirs)
install(TARGETS glasssim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/completion/glasssim
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${PROJECT_SOURCE_DIR}/docs/scenario.schema.json
  DESTINATION ${CMAKE_INSTALL_DATADIR}/glasssim)

option(GLASSSIM_MAN_PAGES "Generate man pages from --help with help2man" ON)
if(GLASSSIM_MAN_PAGES)
  find_program(GLASSSIM_HELP2MAN help2man)
  if(NOT GLASSSIM_HELP2MAN)
    message(FATAL_ERROR "help2man not found: run tools/install-deps, or configure with "
                        "-DGLASSSIM_MAN_PAGES=OFF")
  endif()
  set(man_dir ${CMAKE_CURRENT_BINARY_DIR}/man)
  add_custom_command(OUTPUT ${man_dir}/glasssim.1
    COMMAND ${PROJECT_SOURCE_DIR}/tools/make-man-pages $<TARGET_FILE:glasssim>
            ${PROJECT_VERSION} ${man_dir}
    DEPENDS glasssim ${PROJECT_SOURCE_DIR}/tools/make-man-pages
    COMMENT "Writing the man pages of glasssim (help2man)")
  add_custom_target(glasssim_man ALL DEPENDS ${man_dir}/glasssim.1)
  install(DIRECTORY ${man_dir}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 FILES_MATCHING PATTERN "*.1")
endif()
