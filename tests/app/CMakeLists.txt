# End-to-end tests of the glasssim executable (exit codes, outputs, resume) and of the app's parts.
add_executable(glasssim_app_tests
  bash_completion_test.cpp
  cli_test.cpp
  compare_test.cpp
  damaged_dump_test.cpp
  dump_queue_test.cpp
  extremes_test.cpp
  extremes_state_test.cpp
  frame_writer_test.cpp
  hostile_cli_test.cpp
  live_pacing_test.cpp
  output_schedule_test.cpp
  resume_test.cpp
  shipped_scenes_test.cpp
  sweep_test.cpp
  tradeoff_test.cpp
)
target_link_libraries(glasssim_app_tests PRIVATE glasssim_app glasssim_test_headers GTest::gtest_main
  glasssim_warnings)
target_compile_definitions(glasssim_app_tests PRIVATE
  GS_GLASSSIM_EXE="$<TARGET_FILE:glasssim>"
  GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(glasssim_app_tests glasssim)
# With MPI built, the sweep test also runs two ranks (root may run OpenMPI only when told so).
if(GLASSSIM_HAVE_MPI)
  target_compile_definitions(glasssim_app_tests PRIVATE
    GS_MPIRUN="OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ${MPIEXEC_EXECUTABLE}")
endif()
gtest_discover_tests(glasssim_app_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Runs of the executable under a full disk and kill -9 (issue 17): tens of seconds, labelled slow.
add_executable(glasssim_app_slow_tests disk_full_test.cpp extremes_slow_test.cpp
  kill_resume_test.cpp)
target_link_libraries(glasssim_app_slow_tests PRIVATE glasssim_app glasssim_test_headers
  GTest::gtest_main glasssim_warnings)
target_compile_definitions(glasssim_app_slow_tests PRIVATE
  GS_GLASSSIM_EXE="$<TARGET_FILE:glasssim>"
  GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(glasssim_app_slow_tests glasssim)
gtest_discover_tests(glasssim_app_slow_tests PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)

# `cmake --install` into a scratch DESTDIR: binary, man pages, bash completion, JSON Schema.
if(GLASSSIM_MAN_PAGES)
  add_test(NAME install.files_man_completion
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/install_test.py ${CMAKE_COMMAND}
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set_tests_properties(install.files_man_completion PROPERTIES LABELS unit TIMEOUT 120)
endif()
