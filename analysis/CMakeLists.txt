# glasssim_analysis: error metrics between two runs (shape, temperature, events, frames) read from
# their dumps and PNG frames (docs/accuracy.md). Sources by glob, like io/.
file(GLOB GLASSSIM_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(glasssim_analysis STATIC ${GLASSSIM_ANALYSIS_SOURCES})
glasssim_export_headers(glasssim_analysis analysis)
target_link_libraries(glasssim_analysis PUBLIC glasssim_io PRIVATE glasssim_warnings)
