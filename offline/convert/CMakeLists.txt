# lfmconvert's pipeline as a library: the stages in order, their timing and the report.
add_library(lfm_convert STATIC
  convert.cpp
  convert_report.cpp
)
target_include_directories(lfm_convert PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_convert PUBLIC lfm_compress lfm_fit lfm_capture nlohmann_json::nlohmann_json lfm_warnings
                      PRIVATE Threads::Threads)
