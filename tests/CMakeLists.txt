# One test binary per area, so each can be run on its own (and on the GPU host, directly).
# Labels: unit, golden, gpu, slow. Tests include their helpers as "tests/<area>/...".
add_library(glasssim_test_headers INTERFACE)
glasssim_export_headers(glasssim_test_headers tests)
foreach(area core io analysis render falcon app cuda layers clients fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
