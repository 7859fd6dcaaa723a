# aeos: the headless command-line tool. A thin shell over aeos_core and aeos_render (offscreen
# OpenGL through OSMesa or EGL).
add_executable(aeos
  main.cpp
  command_line.cpp
  cmd_generate.cpp
  cmd_inspect.cpp
  cmd_schedule.cpp
  cmd_evaluate.cpp
  cmd_train.cpp
  cmd_render.cpp
  cmd_demo.cpp
)
find_package(OpenMP REQUIRED)
target_link_libraries(aeos PRIVATE aeos_core aeos_learn aeos_render_offscreen CLI11::CLI11 OpenMP::OpenMP_CXX)
set_target_properties(aeos PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
