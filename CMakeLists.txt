cmake_minimum_required(VERSION 3.25)
project(lightfieldmapping VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LFM_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(LFM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LFM_FUZZ "Build libFuzzer harnesses (needs clang)" OFF)
option(LFM_BUILD_TESTS "Build the GoogleTest suites" ON)

# Every project target links this for its warning policy; third-party code is not affected.
add_library(lfm_warnings INTERFACE)
target_compile_options(lfm_warnings INTERFACE -Wall -Wextra -Wshadow $<$<BOOL:${LFM_WERROR}>:-Werror>)

if(LFM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(LFM_FUZZ)
  # Coverage instrumentation for our code; the harness itself links -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(draco CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(zstd REQUIRED IMPORTED_TARGET libzstd)  # .lfm 1.1 compact tables
find_package(nlohmann_json CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 although nothing we use needs OpenCV;
# drop include folders that do not exist rather than install OpenCV's headers.
get_target_property(oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(oiio_existing_includes)
foreach(dir IN LISTS oiio_includes)
  if(EXISTS "${dir}")
    list(APPEND oiio_existing_includes "${dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${oiio_existing_includes}")
find_package(embree 3 CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL CONFIG REQUIRED)  # header-only: 2D Delaunay triangulation for view interpolation
find_package(Threads REQUIRED)
# Distributed conversion (mpirun -np N lfmconvert, offline/distribute/): auto = when Open MPI (or
# another MPI) is found, on = required, off = never; without it lfmconvert is one process.
set(LFM_MPI "auto" CACHE STRING "Distributed conversion on MPI: auto, on or off")
set_property(CACHE LFM_MPI PROPERTY STRINGS auto on off)
set(LFM_HAVE_MPI OFF)
if(LFM_MPI STREQUAL "on")
  find_package(MPI REQUIRED COMPONENTS C)
  set(LFM_HAVE_MPI ON)
elseif(LFM_MPI STREQUAL "auto")
  find_package(MPI COMPONENTS C)
  set(LFM_HAVE_MPI ${MPI_C_FOUND})
elseif(NOT LFM_MPI STREQUAL "off")
  message(FATAL_ERROR "LFM_MPI is '${LFM_MPI}', expected auto, on or off")
endif()
message(STATUS "lfmconvert on MPI: ${LFM_HAVE_MPI}")

add_subdirectory(lfmformat)
add_subdirectory(shaders)
add_subdirectory(renderer)
add_subdirectory(offline)
add_subdirectory(app)

if(LFM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
