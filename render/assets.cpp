// Embeds the asset files with the assembler's .incbin (no multi-megabyte generated source to
// compile). AEOS_ASSETS_DIR is set by render/CMakeLists.txt.
#include "render/assets.hpp"

#define AEOS_STR2(x) #x
#define AEOS_STR(x) AEOS_STR2(x)

#define AEOS_INCBIN(sym, file)                                              \
  __asm__(".section .rodata\n.global " #sym "_begin\n.balign 16\n" #sym    \
          "_begin:\n.incbin \"" AEOS_STR(AEOS_ASSETS_DIR) "/" file "\"\n"   \
          ".global " #sym "_end\n" #sym "_end:\n.byte 0\n.previous\n");      \
  extern "C" const char sym##_begin[];                                      \
  extern "C" const char sym##_end[];

AEOS_INCBIN(aeos_font_ttf, "fonts/DejaVuSans.ttf")
AEOS_INCBIN(aeos_land_json, "coastlines/land-50m.json")

namespace aeos::render {

std::string_view font_ttf() { return {aeos_font_ttf_begin, static_cast<size_t>(aeos_font_ttf_end - aeos_font_ttf_begin)}; }
std::string_view land_topojson() {
  return {aeos_land_json_begin, static_cast<size_t>(aeos_land_json_end - aeos_land_json_begin)};
}

}  // namespace aeos::render
