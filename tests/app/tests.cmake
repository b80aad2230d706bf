# lfmview's suites. app_tests needs no Vulkan device (label cpu). app_vulkan_tests runs lfmview's
# benchmark and screenshot offscreen on lavapipe; app_window_tests opens windows (on an Xvfb
# display it starts itself when DISPLAY is unset) and includes the soak test.
lfm_add_test_suite(app_tests
  SOURCES
    app/bench_orbit_test.cpp
    app/bench_output_test.cpp
    app/bench_plot_test.cpp
    app/capture_cameras_test.cpp
    app/cli_args_test.cpp
    app/orbit_axes_test.cpp
    app/orbit_camera_test.cpp
    app/overlay_text_test.cpp
    app/png_io_test.cpp
  LIBS lfmview_lib lfm_convert lfm_synth
  LABELS cpu)

lfm_add_test_suite(app_vulkan_tests
  SOURCES
    app/app_test_capture.cpp
    app/benchmark_test.cpp
    app/lfmview_cli_test.cpp
    app/screenshot_test.cpp
  LIBS lfmview_lib lfm_convert lfm_synth
  LABELS vulkan)
target_compile_definitions(app_vulkan_tests PRIVATE LFMVIEW_PATH="$<TARGET_FILE:lfmview>"
  LFMSYNTH_PATH="$<TARGET_FILE:lfmsynth>" LFMCONVERT_PATH="$<TARGET_FILE:lfmconvert>")
add_dependencies(app_vulkan_tests lfmview lfmsynth lfmconvert)

lfm_add_test_suite(app_window_tests
  SOURCES
    app/app_test_capture.cpp
    app/xvfb_environment.cpp
    app/viewer_test.cpp
    app/soak_test.cpp
  LIBS lfmview_lib lfm_convert lfm_synth
  LABELS vulkan)
target_compile_definitions(app_window_tests PRIVATE LFMVIEW_PATH="$<TARGET_FILE:lfmview>"
  LFMSYNTH_PATH="$<TARGET_FILE:lfmsynth>" LFMCONVERT_PATH="$<TARGET_FILE:lfmconvert>")
add_dependencies(app_window_tests lfmview lfmsynth lfmconvert)
