# The processes a conversion runs on (process_group.h): MPI when the build has it, else one.
# LFM_MPI (top-level CMakeLists.txt) decides which implementation is compiled.
add_library(lfm_distribute STATIC launcher_environment.cpp)
target_include_directories(lfm_distribute PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_distribute PUBLIC lfmformat PRIVATE lfm_warnings)
if(LFM_HAVE_MPI)
  target_sources(lfm_distribute PRIVATE process_group_mpi.cpp)
  target_link_libraries(lfm_distribute PRIVATE MPI::MPI_C)
  # The C API only: mpi.h would otherwise pull in the removed C++ bindings, which need their own library.
  target_compile_definitions(lfm_distribute PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
else()
  target_sources(lfm_distribute PRIVATE process_group_single.cpp)
endif()
