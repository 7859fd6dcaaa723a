# aeos-studio: the interactive studio (GLFW window, Dear ImGui panels). Draws with aeos_render, the
# same scene code as the headless frames; links no OSMesa (NOTES.md: never libGL and libOSMesa in
# one executable). GL functions come from glfwGetProcAddress into render/'s table.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
add_executable(aeos-studio
  main.cpp
  studio.cpp
  map_view.cpp
  job.cpp
  script.cpp
  settings.cpp
)
target_link_libraries(aeos-studio PRIVATE aeos_render aeos_core aeos_learn PkgConfig::GLFW CLI11::CLI11)
set_target_properties(aeos-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
