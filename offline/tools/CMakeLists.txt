# The command-line tools. Each main parses its arguments, calls into the rooms below and prints.
add_library(lfm_tools STATIC
  lfminfo_export.cpp
  lfminfo_report.cpp
)
target_include_directories(lfm_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_tools PUBLIC lfmformat lfm_cli PRIVATE lfm_capture lfm_export lfm_warnings PRIVATE nlohmann_json::nlohmann_json)

add_executable(lfminfo lfminfo_main.cpp)
target_link_libraries(lfminfo PRIVATE lfm_cli lfm_tools lfm_warnings)

add_executable(lfmsample lfmsample_main.cpp)
target_link_libraries(lfmsample PRIVATE lfm_cli lfmformat lfm_warnings)

add_executable(lfmconvert lfmconvert_main.cpp lfmconvert_args.cpp)
target_link_libraries(lfmconvert PRIVATE lfm_cli lfm_convert lfm_tools nlohmann_json::nlohmann_json lfm_warnings)

add_executable(lfmsynth lfmsynth_main.cpp)
target_link_libraries(lfmsynth PRIVATE lfm_cli lfm_synth lfm_tools lfm_warnings)

# The tools stay where the README, the scripts and users' own scripts have always run them from.
set_target_properties(lfminfo lfmsample lfmconvert lfmsynth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/offline)
