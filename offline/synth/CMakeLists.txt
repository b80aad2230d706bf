# The ground-truth capture generator behind lfmsynth: built-in scenes and materials, camera
# layouts, an Embree path tracer, and the capture files it writes.
add_library(lfm_synth STATIC
  camera_layouts.cpp
  synth_dataset.cpp
  synth_environment.cpp
  synth_materials.cpp
  synth_raytracer.cpp
  synth_scenes.cpp
)
target_include_directories(lfm_synth PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_synth PUBLIC lfm_capture lfm_warnings PRIVATE lfm_raytrace Threads::Threads)
