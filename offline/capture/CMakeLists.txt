# Capture inputs: meshes (glTF, OBJ, PLY), cameras (transforms.json, COLMAP), images (OpenImageIO).
# The lowest room of offline/: it depends on lfmformat and file-format libraries only, so the
# viewer can link it for the one camera reader (architecture: app → offline's capture library).
add_library(lfm_capture STATIC
  camera.cpp
  cameras_colmap.cpp
  cameras_colmap_binary.cpp
  colmap_folder.cpp
  colmap_model.cpp
  file_cursor.cpp
  cameras_nerf.cpp
  capture_views.cpp
  image.cpp
  image_resize.cpp
  image_error.cpp
  gltf_buffers.cpp
  json_limits.cpp
  mask_folder.cpp
  mesh_cleanup.cpp
  mesh_gltf.cpp
  mesh_gltf_write.cpp
  mesh_loader.cpp
  mesh_obj.cpp
  mesh_ply.cpp
  up_axis.cpp
)
target_include_directories(lfm_capture PUBLIC ${PROJECT_SOURCE_DIR})
# Order matters: Debian's libdraco.so.7 exports its own copy of tinygltf (117 symbols), so
# TinyGLTF must come before draco on every link line or tinygltf calls bind to Draco's copy
# (which crashes on corrupt .glb files). tests: MeshGltf.TinygltfSymbolsComeFromLibtinygltf.
target_link_libraries(lfm_capture
  PUBLIC lfmformat lfm_warnings Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO draco::draco)
