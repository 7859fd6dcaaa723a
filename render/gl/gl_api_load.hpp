// Filling the GL function table (gl_api.hpp) from a context provider's get-proc-address. Kept apart
// from gl_api.hpp so that provider files (which include <GL/osmesa.h> or <EGL/egl.h>) can call it
// without seeing the macros.
#pragma once
#include <string>

namespace aeos::render {

using GlProc = void (*)();
using GlGetProc = GlProc (*)(const char* name);

/// Loads every function of the table through get_proc (e.g. OSMesaGetProcAddress). Returns the
/// name of the first function that could not be found, or an empty string on success.
std::string load_gl_functions(GlGetProc get_proc);

}  // namespace aeos::render
