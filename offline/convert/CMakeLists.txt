# lfmconvert's pipeline as a library: the stages in order, their timing and the report, and the
# whole job (load, convert, write) behind lfmconvert's main.
add_library(lfm_convert STATIC
  capture_sanity.cpp
  convert.cpp
  quality_auto.cpp
  convert_report.cpp
  resource_estimate.cpp
  run_conversion.cpp
  stage_clock.cpp
)
target_include_directories(lfm_convert PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lfm_convert PUBLIC lfm_compress lfm_distribute lfm_fit lfm_capture lfmformat lfm_cli nlohmann_json::nlohmann_json lfm_warnings
                      PRIVATE lfm_raytrace Threads::Threads)
