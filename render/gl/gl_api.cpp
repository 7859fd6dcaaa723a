// The GL function table and its loader.
#include "render/gl/gl_api.hpp"

#include "render/gl/gl_api_load.hpp"

AeosGlApi aeos_gl;

namespace aeos::render {

std::string load_gl_functions(GlGetProc get_proc) {
  AeosGlApi api;
#define AEOS_GL_LOAD(type, name)                                                    \
  api.name = reinterpret_cast<type>(get_proc("gl" #name));                          \
  if (api.name == nullptr) return "gl" #name;
  AEOS_GL_FUNCTIONS(AEOS_GL_LOAD)
#undef AEOS_GL_LOAD
  aeos_gl = api;
  return {};
}

}  // namespace aeos::render
