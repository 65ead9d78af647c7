# glasssim_sweep: a scenario over a grid of overrides, its cases in turn or over MPI ranks, the
# tables of results (docs/sweep.md). The dispatch is dispatch_mpi.cpp where the build has MPI.
add_library(glasssim_sweep STATIC
  case_folder.cpp
  dispatch_common.cpp
  sweep_cases.cpp
  sweep_file.cpp
  sweep_run.cpp
  sweep_table.cpp
  tradeoff.cpp
)
if(GLASSSIM_HAVE_MPI)
  target_sources(glasssim_sweep PRIVATE dispatch_mpi.cpp)
  target_link_libraries(glasssim_sweep PRIVATE MPI::MPI_C)
  # The C API only: OpenMPI's mpi.h would pull in its deprecated C++ bindings.
  target_compile_definitions(glasssim_sweep PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
else()
  target_sources(glasssim_sweep PRIVATE dispatch_serial.cpp)
endif()
glasssim_export_headers(glasssim_sweep sweep)
target_link_libraries(glasssim_sweep PUBLIC glasssim_analysis glasssim_io Threads::Threads
  PRIVATE glasssim_warnings)
