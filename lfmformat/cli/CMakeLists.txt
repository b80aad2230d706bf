# The command-line conventions of the project's tools (lfmconvert, lfminfo, lfmsample, lfmsynth,
# lfmview): exit codes, --version, argument parsing on CLI11. Tools on both sides link it; the
# lfmformat library itself never sees CLI11.
find_package(CLI11 CONFIG REQUIRED)  # Debian libcli11-dev, header-only

add_library(lfm_cli STATIC args.cpp output_paths.cpp progress.cpp)
target_include_directories(lfm_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_cli PUBLIC lfmformat CLI11::CLI11 PRIVATE lfm_warnings)
target_compile_definitions(lfm_cli PRIVATE LFM_PROJECT_VERSION="${PROJECT_VERSION}")
