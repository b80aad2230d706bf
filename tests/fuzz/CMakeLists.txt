# libFuzzer harnesses; configure with clang and -DLFM_FUZZ=ON (scripts/fuzz.sh TARGET runs fuzz_TARGET).
add_executable(fuzz_lfm_reader fuzz_lfm_reader.cpp)
target_link_libraries(fuzz_lfm_reader PRIVATE lfmformat lfm_warnings)
target_link_options(fuzz_lfm_reader PRIVATE -fsanitize=fuzzer)

# The capture readers take paths: their harnesses write each input into a scratch folder.
foreach(target nerf_transforms colmap_text colmap_binary mesh_loader)
  add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_scratch_folder.cpp)
  target_link_libraries(fuzz_${target} PRIVATE lfm_capture lfm_warnings)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Write the seed corpora: the reference .lfm files the tests use (in both harness modes), and the
# binary mesh files (the capture readers' text seeds are committed in tests/fuzz/corpus/).
add_executable(make_fuzz_corpus make_fuzz_corpus.cpp ../lfmformat/lfm_test_files.cpp)
target_link_libraries(make_fuzz_corpus PRIVATE lfmformat lfm_warnings GTest::gtest)
target_include_directories(make_fuzz_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_executable(make_capture_corpus make_capture_corpus.cpp)
target_link_libraries(make_capture_corpus PRIVATE lfm_capture lfm_warnings draco::draco)
