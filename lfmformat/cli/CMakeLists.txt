# The command-line conventions of the project's tools (lfmconvert, lfminfo, lfmsample, lfmsynth,
# lfmview): exit codes, --version, argument parsing. Tools on both sides link it.
add_library(lfm_cli INTERFACE)
target_include_directories(lfm_cli INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_cli INTERFACE lfmformat)
