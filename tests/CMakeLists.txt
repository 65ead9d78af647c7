# One test binary per area, so each can be run on its own (and on the GPU host, directly).
# Labels: unit, golden, gpu, slow.
foreach(area core io render falcon app cuda fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
