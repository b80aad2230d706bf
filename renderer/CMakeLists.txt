# Vulkan rendering of a loaded .lfm (no window code). For now it only exposes the SPIR-V the
# build compiles; the Vulkan passes arrive with the renderer issue.
add_library(renderer STATIC shader_library.cpp)
target_include_directories(renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(renderer PUBLIC lfmformat lfm_warnings PRIVATE lfm_shaders)
