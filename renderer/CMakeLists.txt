# Vulkan rendering of a loaded .lfm (no window code): offscreen frames for tests and tools, and
# later a swapchain image the viewer hands in.
find_package(Vulkan REQUIRED)

add_library(renderer STATIC
  atlas_textures.cpp
  device.cpp
  direct_atlases.cpp
  frame_commands.cpp
  frame_targets.cpp
  gpu_memory.cpp
  graphics_pipeline.cpp
  gpu_scene.cpp
  instance.cpp
  pipelines.cpp
  present_target.cpp
  vk_status.cpp
  renderer.cpp
  scene_tables.cpp
  shader_library.cpp
  term_lod.cpp
  term_stats.cpp
  view_camera.cpp
)
target_include_directories(renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(renderer PUBLIC lfmformat lfm_shaders Vulkan::Vulkan lfm_warnings)
