# The renderer's suites. renderer_tests needs no Vulkan device (label cpu, also run under ASan);
# renderer_vulkan_tests renders on a device (lavapipe in CI) with the validation layer on, and
# is labelled vulkan because lavapipe under ASan is too slow for the cpu run.
lfm_add_test_suite(renderer_tests
  SOURCES
    renderer/cull_clusters_test.cpp
    renderer/direct_atlases_test.cpp
    renderer/frame_targets_test.cpp
    renderer/render_test_scenes.cpp
    renderer/scene_tables_test.cpp
    renderer/shader_library_test.cpp
    renderer/term_lod_test.cpp
    renderer/view_camera_test.cpp
  LIBS renderer lfm_convert lfm_synth
  LABELS cpu)

lfm_add_test_suite(renderer_vulkan_tests
  SOURCES
    renderer/backface_culling_test.cpp
    renderer/converted_scene_test.cpp
    renderer/culling_compare.cpp
    renderer/frame_test.cpp
    renderer/golden_test.cpp
    renderer/render_compare.cpp
    renderer/render_test_scenes.cpp
    renderer/renderer_test.cpp
    renderer/term_lod_render_test.cpp
    renderer/vulkan_test_env.cpp
  LIBS renderer lfm_cli lfm_convert lfm_synth
  LABELS vulkan)

# Hand-run frame timing (not a test): renderer_bench [device name].
add_executable(renderer_bench renderer/renderer_bench.cpp renderer/render_test_scenes.cpp)
target_link_libraries(renderer_bench PRIVATE renderer lfm_cli lfm_convert lfm_synth lfm_warnings)
target_include_directories(renderer_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Hand-run culling timing in interleaved pairs (not a test): culling_bench FILE.lfm [options].
add_executable(culling_bench renderer/culling_bench.cpp)
target_link_libraries(culling_bench PRIVATE lfmview_lib renderer lfmformat lfm_warnings)
