
# Conversion stages (later issues) and the built-in sample model.
add_library(offline STATIC
  lfminfo_report.cpp
  sample_lfm.cpp
)
target_include_directories(offline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(offline PUBLIC lfmformat lfm_warnings PRIVATE nlohmann_json::nlohmann_json)

add_executable(lfminfo lfminfo_main.cpp)
target_link_libraries(lfminfo PRIVATE offline lfm_warnings)

add_executable(lfmsample lfmsample_main.cpp)
target_link_libraries(lfmsample PRIVATE offline lfm_warnings)
