# Compression of light-field maps: segmentation, atlases, vector quantisation, BC1 (libsquish,
# stb_dxt), and the errors each step leaves.
find_library(SQUISH_LIBRARY squish REQUIRED)
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
find_path(STB_INCLUDE_DIR stb_dxt.h PATH_SUFFIXES stb REQUIRED)
add_library(lfm_compress STATIC
  bc1_encode.cpp
  compress_maps.cpp
  map_atlas.cpp
  map_error.cpp
  map_quantization.cpp
  rate_distortion.cpp
  rgba8_encode.cpp
  segment_maps.cpp
  segmentation.cpp
  vector_quantizer.cpp
  vq_projection.cpp
)
target_include_directories(lfm_compress PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(lfm_compress SYSTEM PRIVATE ${SQUISH_INCLUDE_DIR} ${STB_INCLUDE_DIR})
target_link_libraries(lfm_compress PUBLIC lfm_fit lfm_decode lfm_capture Eigen3::Eigen lfm_warnings
                      PRIVATE ${SQUISH_LIBRARY} Threads::Threads)
