lfm_add_test_suite(renderer_tests
  SOURCES renderer/shader_library_test.cpp
  LIBS renderer
  LABELS cpu)
