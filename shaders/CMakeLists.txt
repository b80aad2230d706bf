# GLSL sources compiled to SPIR-V by glslang at build time, into the build tree only (SPIR-V is
# never committed). Each shader becomes a header defining `const uint32_t <name>_<stage>[]`,
# included as "shaders/<name>_<stage>.h" by targets that link lfm_shaders.
find_package(glslang CONFIG REQUIRED)

set(LFM_SHADER_SOURCES
  lfm_triangle.vert
  lfm_diffuse.frag
  lfm_term.frag
  lfm_fused.frag
  lfm_fused_direct.frag
  lfm_resolve.vert
  lfm_resolve.frag
  lfm_overlay.vert
  lfm_overlay.frag
)
# Included by the sources above; any change recompiles every shader.
set(LFM_SHADER_INCLUDES
  ${CMAKE_CURRENT_SOURCE_DIR}/lfm_layout.h
  ${CMAKE_CURRENT_SOURCE_DIR}/lfm_scene.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/lfm_term.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/lfm_pair_atlases.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/lfm_all_atlases.glsl
)

set(generated_dir ${CMAKE_BINARY_DIR}/generated/shaders)
file(MAKE_DIRECTORY ${generated_dir})
set(outputs)
foreach(source IN LISTS LFM_SHADER_SOURCES)
  string(REPLACE "." "_" symbol ${source})
  set(output ${generated_dir}/${symbol}.h)
  add_custom_command(
    OUTPUT ${output}
    COMMAND glslang::glslangValidator -V --target-env vulkan1.3 -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn ${symbol} -o ${output} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${LFM_SHADER_INCLUDES}
    COMMENT "glslang: ${source} -> SPIR-V"
    VERBATIM)
  list(APPEND outputs ${output})
endforeach()

# The scene-pass shaders again with LFM_REFLECT=1, as `<name>_<stage>_reflect`: the build for
# files with a reflected term (lfm_scene.glsl). The plain build above is the other files'.
set(LFM_SCENE_SHADER_SOURCES
  lfm_triangle.vert
  lfm_diffuse.frag
  lfm_term.frag
  lfm_fused.frag
  lfm_fused_direct.frag
)
foreach(source IN LISTS LFM_SCENE_SHADER_SOURCES)
  string(REPLACE "." "_" symbol ${source})
  set(symbol ${symbol}_reflect)
  set(output ${generated_dir}/${symbol}.h)
  add_custom_command(
    OUTPUT ${output}
    COMMAND glslang::glslangValidator -V --target-env vulkan1.3 -DLFM_REFLECT=1 -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn ${symbol} -o ${output} ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${LFM_SHADER_INCLUDES}
    COMMENT "glslang: ${source} (LFM_REFLECT=1) -> SPIR-V"
    VERBATIM)
  list(APPEND outputs ${output})
endforeach()

add_custom_target(lfm_shaders_spirv DEPENDS ${outputs})
add_library(lfm_shaders INTERFACE)
# The C++ side includes the shared layout header as "shaders/lfm_layout.h".
target_include_directories(lfm_shaders INTERFACE ${CMAKE_BINARY_DIR}/generated ${PROJECT_SOURCE_DIR})
add_dependencies(lfm_shaders lfm_shaders_spirv)
