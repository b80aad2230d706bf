# lfmview: the desktop viewer (GLFW window, orbit camera, overlay), the offscreen benchmark and
# screenshots. Links renderer, lfmformat and offline's capture library (architecture: app →
# renderer → lfmformat, app → lfm_capture), whose camera reader and image metric it shares with
# the converter.
find_package(glfw3 3.3 REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)  # Debian libstb-dev

add_library(lfmview_lib STATIC
  # command line, captures, benchmark, screenshots
  cli_args.cpp
  capture_cameras.cpp
  png_io.cpp
  orbit_axes.cpp
  bench_orbit.cpp
  benchmark.cpp
  bench_output.cpp
  bench_plot.cpp
  bench_references.cpp
  screenshot.cpp
  # the window
  orbit_camera.cpp
  overlay_text.cpp
  window_surface.cpp
  viewer.cpp
)
target_include_directories(lfmview_lib PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(lfmview_lib PUBLIC renderer lfmformat lfm_cli lfm_capture glfw nlohmann_json::nlohmann_json Threads::Threads
                      lfm_warnings)

add_executable(lfmview lfmview_main.cpp)
target_link_libraries(lfmview PRIVATE lfmview_lib lfm_warnings)
