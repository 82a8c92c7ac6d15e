# Off-screen renderer (OSMesa), frames (PNG) and video (H.264 through libav*).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(Threads REQUIRED)

file(GLOB SLUNGSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_render STATIC ${SLUNGSIM_RENDER_SOURCES})
target_include_directories(slungsim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slungsim_render
  PUBLIC slungsim_engine Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PNG::PNG Freetype::Freetype Threads::Threads)
# The font the HUD uses by default (fonts-dejavu-core); overridable at run time.
set(SLUNGSIM_HUD_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "TrueType font for the render HUD")
target_compile_definitions(slungsim_render PRIVATE SLUNGSIM_HUD_FONT="${SLUNGSIM_HUD_FONT}")

