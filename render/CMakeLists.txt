# Off-screen renderer (surfaceless EGL or OSMesa), frames (PNG) and video (H.264 through libav*).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

# The GLSL sources live in render/shaders/ and are compiled into the library as strings.
file(GLOB SLUNGSIM_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag)
set(SLUNGSIM_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/render/ShaderSources.hpp)
add_custom_command(
  OUTPUT ${SLUNGSIM_SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -DOUTPUT=${SLUNGSIM_SHADER_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${SLUNGSIM_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding render/shaders/*.vert|frag")

file(GLOB SLUNGSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_render STATIC ${SLUNGSIM_RENDER_SOURCES} ${SLUNGSIM_SHADER_HEADER})
target_include_directories(slungsim_render PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# OSMesa before EGL: the gl* entry points resolve to libOSMesa's exports, which dispatch through
# Mesa's shared libglapi and so reach an EGL (Mesa) context as well (render/EglContext.hpp).
# nlohmann_json is PUBLIC: SceneBlock.hpp (the scene block of summary.json) hands out its JSON.
target_link_libraries(slungsim_render
  PUBLIC slungsim_engine Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::LIBAV PNG::PNG Freetype::Freetype
          Threads::Threads)
# The font the HUD uses by default (fonts-dejavu-core); overridable at run time.
set(SLUNGSIM_HUD_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for the render HUD")
target_compile_definitions(slungsim_render PRIVATE SLUNGSIM_HUD_FONT="${SLUNGSIM_HUD_FONT}")

# The render stack applied to a Scenario (render/scenario/): a live run's SceneInfo and its video
# recording, used by `slungsim-render` and the benches. A library of its own so that
# slungsim_render does not depend on the scenario loader (slungsim_worlds).
add_library(slungsim_render_scenario STATIC ${CMAKE_CURRENT_SOURCE_DIR}/scenario/ScenarioScene.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/scenario/VideoRecording.cpp)
target_include_directories(slungsim_render_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slungsim_render_scenario PUBLIC slungsim_render slungsim_worlds)
