# Ray casting against a triangle mesh (Embree), for visibility, the reference renderer and the
# ground-truth path tracer.
add_library(lfm_raytrace STATIC triangle_scene.cpp)
target_include_directories(lfm_raytrace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_raytrace PUBLIC lfmformat embree lfm_warnings PRIVATE Threads::Threads)
