# Ways out of .lfm: the diffuse layer as a glTF binary, the atlases as DDS/EXR with a JSON index.
add_library(lfm_export STATIC
  atlas_export.cpp
  dds_bc1.cpp
  diffuse_texture.cpp
  gltf_export.cpp
)
target_include_directories(lfm_export PUBLIC ${PROJECT_SOURCE_DIR})
# TinyGLTF before Draco on the link line (offline/capture/CMakeLists.txt says why).
target_link_libraries(lfm_export
  PUBLIC lfmformat lfm_capture lfm_warnings
  PRIVATE TinyGLTF::TinyGLTF lfm_decode nlohmann_json::nlohmann_json)
