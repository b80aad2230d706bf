# libFuzzer harness for the .lfm reader; configure with clang and -DLFM_FUZZ=ON (scripts/fuzz.sh).
add_executable(fuzz_lfm_reader fuzz_lfm_reader.cpp)
target_link_libraries(fuzz_lfm_reader PRIVATE lfmformat lfm_warnings)
target_link_options(fuzz_lfm_reader PRIVATE -fsanitize=fuzzer)

# Writes the seed corpus (the reference files the tests use, in both harness modes).
add_executable(make_fuzz_corpus make_fuzz_corpus.cpp ../lfmformat/lfm_test_files.cpp)
target_link_libraries(make_fuzz_corpus PRIVATE lfmformat lfm_warnings GTest::gtest)
target_include_directories(make_fuzz_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests)
