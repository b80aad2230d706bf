# The CPU reference decoder and renderer of .lfm files: what every GPU reader is checked against.
add_library(lfm_decode STATIC
  reference_decoder.cpp
  reference_render.cpp
)
target_include_directories(lfm_decode PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_decode PUBLIC lfm_capture lfm_warnings PRIVATE lfm_raytrace Threads::Threads)
