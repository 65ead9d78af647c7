# glasssim_io: scenario YAML, HDF5 dumps + XDMF, PNG, run report. Sources are picked up by glob so
# that each file owner adds files without editing this list.
file(GLOB GLASSSIM_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glasssim_io STATIC ${GLASSSIM_IO_SOURCES})
glasssim_export_headers(glasssim_io io)
target_link_libraries(glasssim_io PUBLIC glasssim_core yaml-cpp hdf5::hdf5 PNG::PNG
  PRIVATE glasssim_warnings)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/falcon/CMakeLists.txt)
  add_subdirectory(falcon)
endif()
