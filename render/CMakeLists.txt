# aeos_render: projection, palette, scenes, charts, frame writers. Draws into whatever OpenGL 3.3
# context is current through a function table (gl/gl_api.hpp) and links no GL library, so the
# same library serves the headless CLI and a windowed studio.
# aeos_render_offscreen: the OSMesa and EGL contexts (links libOSMesa and libEGL; never link it
# into an executable that also links libGL).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_library(STB_LIBRARY stb REQUIRED)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

set(AEOS_IMGUI_GL3_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp
    CACHE FILEPATH "Debian's ImGui OpenGL 3 backend source, compiled here with our GL loader")
if(NOT EXISTS ${AEOS_IMGUI_GL3_SOURCE})
  message(FATAL_ERROR "ImGui OpenGL 3 backend source not found at ${AEOS_IMGUI_GL3_SOURCE} (apt-get install libimgui-dev)")
endif()

add_library(aeos_render STATIC
  gl/gl_api.cpp
  ${AEOS_IMGUI_GL3_SOURCE}
  assets.cpp
  canvas.cpp
  charts.cpp
  coastline.cpp
  frame_writer.cpp
  offscreen.cpp
  projection.cpp
  scene.cpp
  scene_draw.cpp
  readback.cpp
)
# The backend sees our table instead of a GL header or its own dlopen loader.
set_source_files_properties(${AEOS_IMGUI_GL3_SOURCE} PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;${CMAKE_CURRENT_SOURCE_DIR}/gl/gl_api.hpp;-w")
set_source_files_properties(assets.cpp PROPERTIES
  COMPILE_DEFINITIONS AEOS_ASSETS_DIR=${PROJECT_SOURCE_DIR}/assets
  OBJECT_DEPENDS "${PROJECT_SOURCE_DIR}/assets/fonts/DejaVuSans.ttf;${PROJECT_SOURCE_DIR}/assets/coastlines/land-50m.json")
target_include_directories(aeos_render PUBLIC ${PROJECT_SOURCE_DIR} ${STB_INCLUDE_DIR} /usr/include/imgui/backends)
find_package(Threads REQUIRED)
target_link_libraries(aeos_render PUBLIC aeos_core PkgConfig::IMGUI ${STB_LIBRARY} Threads::Threads)

add_library(aeos_render_offscreen STATIC
  offscreen_osmesa.cpp
  offscreen_egl.cpp
  offscreen_factory.cpp
  charts_write.cpp
  video.cpp
  eval_charts.cpp
)
target_link_libraries(aeos_render_offscreen PUBLIC aeos_render PkgConfig::OSMESA PkgConfig::EGL)
