# The .lfm container. Depends on Draco, zstd (1.1's compact tables) and the standard library only:
# no Vulkan, no image I/O.
add_library(lfmformat STATIC
  atlas_texels.cpp
  atomic_file.cpp
  bc1_decode.cpp
  byte_cursor.cpp
  check.cpp
  crc32.cpp
  chunk_codecs.cpp
  chunk_describe.cpp
  frame_codec.cpp
  geometry_codec.cpp
  half_float.cpp
  mesh_closure.cpp
  model.cpp
  sample_file.cpp
  reader.cpp
  status.cpp
  tile_ref_codec.cpp
  validate.cpp
  view_mapping.cpp
  writer.cpp
  zstd_frame.cpp
)
target_include_directories(lfmformat PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfmformat PUBLIC lfm_warnings PRIVATE draco::draco PkgConfig::zstd)

# What every command-line tool shares (exit codes, version, argument conventions). A separate
# target so that the container library itself stays Draco and the standard library only.
add_subdirectory(cli)
