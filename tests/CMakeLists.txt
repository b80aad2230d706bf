find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # reference CRC-32 for crc32_test
include(GoogleTest)

# Test suites mirror modules. Label "cpu" marks suites that need no Vulkan device; CI runs
# those under ASan/UBSan as well.
function(lfm_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} lfm_warnings GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE LFM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

lfm_add_test_suite(lfmformat_tests
  SOURCES
    lfmformat/atomic_file_test.cpp
    lfmformat/bc1_decode_test.cpp
    lfmformat/byte_cursor_test.cpp
    lfmformat/check_test.cpp
    lfmformat/cli_validators_test.cpp
    lfmformat/output_paths_test.cpp
    lfmformat/progress_test.cpp
    lfmformat/crc32_test.cpp
    lfmformat/exit_codes_test.cpp
    lfmformat/frame_codec_test.cpp
    lfmformat/geometry_codec_test.cpp
    lfmformat/geometry_flags_test.cpp
    lfmformat/mesh_closure_test.cpp
    lfmformat/tile_ref_codec_test.cpp
    lfmformat/half_float_test.cpp
    lfmformat/hostile_input_test.cpp
    lfmformat/round_trip_test.cpp
    lfmformat/validate_test.cpp
    lfmformat/versioning_test.cpp
    lfmformat/view_mapping_test.cpp
    lfmformat/lfm_test_files.cpp
    fuzz/fuzz_lfm_reader.cpp
    fuzz/fuzz_regressions_test.cpp
  LIBS lfmformat lfm_cli ZLIB::ZLIB Eigen3::Eigen
  LABELS cpu)

# The renderer's suites (Vulkan on lavapipe) live in their own list.
include(renderer/tests.cmake)
# lfmview's suites.
include(app/tests.cmake)

lfm_add_test_suite(offline_tests
  SOURCES
    offline/camera_layouts_test.cpp
    offline/camera_test.cpp
    offline/cameras_colmap_binary_test.cpp
    offline/cameras_colmap_test.cpp
    offline/colmap_folder_test.cpp
    offline/file_cursor_test.cpp
    offline/cameras_nerf_test.cpp
    offline/mask_folder_test.cpp
    offline/image_error_test.cpp
    offline/image_test.cpp
    offline/image_resize_test.cpp
    offline/capture_views_test.cpp
    offline/json_limits_test.cpp
    offline/lfminfo_test.cpp
    offline/mesh_cleanup_test.cpp
    offline/mesh_gltf_test.cpp
    offline/mesh_loader_test.cpp
    offline/synth_capture_test.cpp
    offline/synth_dataset_test.cpp
    offline/synth_materials_test.cpp
    offline/synth_raytracer_test.cpp
    offline/triangle_scene_test.cpp
    offline/up_axis_test.cpp
  LIBS lfm_capture lfm_raytrace lfm_synth lfm_tools nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
  LABELS cpu)
target_compile_definitions(offline_tests PRIVATE
  LFMINFO_PATH="$<TARGET_FILE:lfminfo>" LFMSAMPLE_PATH="$<TARGET_FILE:lfmsample>"
  LFMSYNTH_PATH="$<TARGET_FILE:lfmsynth>" LFM_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(offline_tests lfminfo lfmsample lfmsynth)

lfm_add_test_suite(factor_tests
  SOURCES
    offline/factor_nmf_test.cpp
    offline/factor_pca_test.cpp
    offline/randomized_svd_test.cpp
  LIBS lfm_fit
  LABELS cpu)

lfm_add_test_suite(view_interp_tests
  SOURCES offline/view_interpolation_test.cpp
  LIBS lfm_fit
  LABELS cpu)

lfm_add_test_suite(compress_tests
  SOURCES
    offline/bc1_encode_test.cpp
    offline/segmentation_test.cpp
    offline/vector_quantizer_test.cpp
  LIBS lfm_compress
  LABELS cpu)

lfm_add_test_suite(maps_tests
  SOURCES
    offline/compress_maps_test.cpp
    offline/map_atlas_test.cpp
    offline/rate_distortion_test.cpp
    offline/reference_decoder_test.cpp
    offline/reference_render_test.cpp
  LIBS lfm_compress lfm_decode lfm_synth
  LABELS cpu)

lfm_add_test_suite(convert_tests
  SOURCES
    offline/capture_sanity_test.cpp
    offline/conversion_mesh_test.cpp
    offline/convert_test.cpp
    offline/colmap_model_converter_test.cpp
    offline/lfmconvert_cli_test.cpp
    offline/quality_auto_test.cpp
    offline/resample_test.cpp
    offline/run_conversion_test.cpp
    offline/term_allocation_test.cpp
    offline/vertex_fit_test.cpp
    offline/vertex_fit_codec_test.cpp
    offline/visibility_test.cpp
  LIBS lfm_convert lfm_synth nlohmann_json::nlohmann_json
  LABELS cpu)
target_compile_definitions(convert_tests PRIVATE
  LFMCONVERT_PATH="$<TARGET_FILE:lfmconvert>" LFMSYNTH_PATH="$<TARGET_FILE:lfmsynth>"
  LFM_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(convert_tests lfmconvert lfmsynth)

# The capture readers' fuzz harnesses over their stored inputs (tests/fuzz/fuzz_stored_inputs.h).
# Each harness defines libFuzzer's LLVMFuzzerTestOneInput; here they are renamed apart so that
# one executable holds all four. Source properties hold in this directory only, so the fuzz
# executables built in fuzz/ keep libFuzzer's name.
set_source_files_properties(fuzz/fuzz_nerf_transforms.cpp PROPERTIES COMPILE_DEFINITIONS
  LLVMFuzzerTestOneInput=fuzzNerfTransforms)
set_source_files_properties(fuzz/fuzz_colmap_text.cpp PROPERTIES COMPILE_DEFINITIONS
  LLVMFuzzerTestOneInput=fuzzColmapText)
set_source_files_properties(fuzz/fuzz_colmap_binary.cpp PROPERTIES COMPILE_DEFINITIONS
  LLVMFuzzerTestOneInput=fuzzColmapBinary)
set_source_files_properties(fuzz/fuzz_mesh_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  LLVMFuzzerTestOneInput=fuzzMeshLoader)
lfm_add_test_suite(capture_fuzz_tests
  SOURCES
    fuzz/capture_fuzz_regressions_test.cpp
    fuzz/fuzz_colmap_binary.cpp
    fuzz/fuzz_colmap_text.cpp
    fuzz/fuzz_mesh_loader.cpp
    fuzz/fuzz_nerf_transforms.cpp
    fuzz/fuzz_scratch_folder.cpp
  LIBS lfm_capture
  LABELS cpu)

if(LFM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Hand-run benchmark of the container code (not a test).
add_executable(lfm_io_bench bench/lfm_io_bench.cpp)
target_link_libraries(lfm_io_bench PRIVATE lfmformat lfm_warnings)

# The hostile-CLI suite: careless and hostile invocations of the tools, each in its own process.
lfm_add_test_suite(hostile_cli_tests
  SOURCES hostile/hostile_cli_test.cpp hostile/tool_run.cpp
  LIBS lfmformat lfm_capture
  LABELS cpu)
target_compile_definitions(hostile_cli_tests PRIVATE
  LFMCONVERT_PATH="$<TARGET_FILE:lfmconvert>" LFMSYNTH_PATH="$<TARGET_FILE:lfmsynth>"
  LFMINFO_PATH="$<TARGET_FILE:lfminfo>" LFMVIEW_PATH="$<TARGET_FILE:lfmview>" LFMSAMPLE_PATH="$<TARGET_FILE:lfmsample>")
add_dependencies(hostile_cli_tests lfmconvert lfmsynth lfminfo lfmview lfmsample)

# Distributed conversion: mpirun -np 2 lfmconvert against one process. Only with MPI in the build
# and a launcher to run it (Debian: libopenmpi-dev and openmpi-bin, scripts/install-deps.sh).
if(LFM_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  lfm_add_test_suite(mpi_tests
    SOURCES offline/mpi_conversion_test.cpp hostile/tool_run.cpp
    LIBS lfmformat
    LABELS mpi)  # not "cpu": under ASan its conversions take minutes; the gather's code runs under
                 # ASan in convert_tests (VertexFitCodec.*, Convert.FitSharesGatheredEqualTheWholeFit)
  target_compile_definitions(mpi_tests PRIVATE
    LFMCONVERT_PATH="$<TARGET_FILE:lfmconvert>" LFMSYNTH_PATH="$<TARGET_FILE:lfmsynth>"
    MPIRUN_PATH="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_tests lfmconvert lfmsynth)
endif()

# lfminfo's exports (glTF, DDS/EXR atlases): read back with tinygltf and OpenImageIO. TinyGLTF
# comes first on the link line (offline/capture/CMakeLists.txt says why).
lfm_add_test_suite(export_tests
  SOURCES
    offline/atlas_export_test.cpp
    offline/gltf_export_test.cpp
    offline/lfminfo_export_test.cpp
  LIBS TinyGLTF::TinyGLTF lfm_export lfm_decode lfm_tools OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
  LABELS cpu)
target_compile_definitions(export_tests PRIVATE LFMINFO_PATH="$<TARGET_FILE:lfminfo>")
add_dependencies(export_tests lfminfo)
