# Writes OUTPUT, a header with every GLSL file in SHADER_DIR as a string constant:
# render/shaders/sky.frag -> slungsim::shaders::sky_frag. Run at build time (render/CMakeLists.txt),
# so editing a .vert/.frag file rebuilds the renderer and the program carries its shaders.
file(GLOB shader_files ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag)
list(SORT shader_files)
set(text "#pragma once\n// Generated from render/shaders/ by cmake/EmbedShaders.cmake: do not edit.\n")
string(APPEND text "namespace slungsim::shaders {\n")
foreach(file ${shader_files})
  get_filename_component(name ${file} NAME)
  string(REPLACE "." "_" symbol ${name})
  file(READ ${file} body)
  string(APPEND text "inline constexpr const char* ${symbol} = R\"glsl(${body})glsl\";\n")
endforeach()
string(APPEND text "}  // namespace slungsim::shaders\n")
# Only touch the header when it changes (no needless rebuilds).
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
