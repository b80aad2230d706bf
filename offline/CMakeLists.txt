# Conversion stages and command-line tools. Capture inputs: mesh_*, cameras_*, image;
# ground-truth capture generator: synth_*, camera_layouts; the built-in sample .lfm.
# Factorisation of vertex light fields (Eigen only, so its tests build fast).
add_library(lfm_factor STATIC
  factor_nmf.cpp
  factor_pca.cpp
  light_field.cpp
  map_precision.cpp
  randomized_svd.cpp
)
target_include_directories(lfm_factor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_factor PUBLIC Eigen3::Eigen lfm_warnings)

# Compression of light-field maps: segmentation, vector quantisation, BC1 (libsquish, stb_dxt).
find_library(SQUISH_LIBRARY squish REQUIRED)
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_path(STB_INCLUDE_DIR stb_dxt.h PATH_SUFFIXES stb REQUIRED)
add_library(lfm_compress STATIC
  bc1_encode.cpp
  segmentation.cpp
  vector_quantizer.cpp
)
target_include_directories(lfm_compress PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(lfm_compress SYSTEM PRIVATE ${SQUISH_INCLUDE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(lfm_compress PUBLIC lfmformat Eigen3::Eigen lfm_warnings PRIVATE ${SQUISH_LIBRARY} Threads::Threads)

# View interpolation onto the view-map grid (CGAL's 2D Delaunay triangulation).
add_library(lfm_view_interp STATIC view_interpolation.cpp)
target_link_libraries(lfm_view_interp PUBLIC lfm_factor PRIVATE CGAL::CGAL lfm_warnings)

add_library(offline STATIC
  atlas_texels.cpp
  camera.cpp
  camera_layouts.cpp
  cameras_colmap.cpp
  cameras_nerf.cpp
  capture_views.cpp
  conversion_mesh.cpp
  convert.cpp
  convert_report.cpp
  image.cpp
  image_metrics.cpp
  lfminfo_report.cpp
  map_atlas.cpp
  compress_maps.cpp
  map_error.cpp
  map_quantization.cpp
  mesh_cleanup.cpp
  mesh_gltf.cpp
  mesh_gltf_write.cpp
  mesh_loader.cpp
  mesh_obj.cpp
  mesh_ply.cpp
  progress.cpp
  reference_decoder.cpp
  reference_render.cpp
  resample.cpp
  sample_lfm.cpp
  segment_maps.cpp
  synth_dataset.cpp
  synth_environment.cpp
  synth_materials.cpp
  synth_raytracer.cpp
  synth_scenes.cpp
  visibility.cpp
)
target_include_directories(offline PUBLIC ${PROJECT_SOURCE_DIR})
# Order matters: Debian's libdraco.so.7 exports its own copy of tinygltf (117 symbols), so
# TinyGLTF must come before draco on every link line or tinygltf calls bind to Draco's copy
# (which crashes on corrupt .glb files). tests: MeshGltf.TinygltfSymbolsComeFromLibtinygltf.
target_link_libraries(offline
  PUBLIC lfmformat lfm_factor lfm_view_interp lfm_compress lfm_warnings
  PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO embree draco::draco
          Threads::Threads)

add_executable(lfminfo lfminfo_main.cpp)
target_link_libraries(lfminfo PRIVATE offline lfm_warnings)

add_executable(lfmsample lfmsample_main.cpp)
target_link_libraries(lfmsample PRIVATE offline lfm_warnings)

add_executable(lfmconvert lfmconvert_main.cpp)
target_link_libraries(lfmconvert PRIVATE offline nlohmann_json::nlohmann_json lfm_warnings)

add_executable(lfmsynth lfmsynth_main.cpp)
target_link_libraries(lfmsynth PRIVATE offline lfm_warnings)
