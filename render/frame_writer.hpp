// Writing frames: PNG files through stb_image_write (atomically: temp file + rename), and an H.264
// MP4 through an ffmpeg pipe (raw RGBA on stdin, yuv420p out, written to a temp file and renamed
// when ffmpeg succeeds, so a failed run leaves no half video).
#pragma once
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "render/offscreen.hpp"

namespace aeos::render {

/// Encodes an image as PNG bytes.
std::vector<uint8_t> encode_png(const Image& img);
/// Writes a PNG via temp + rename; throws OutputError.
void write_png(const std::string& path, const Image& img);
/// Reads a PNG as RGBA (for tests and the report); throws InputError.
Image read_png(const std::string& path);

/// The full path of ffmpeg found on PATH, or nothing.
std::optional<std::string> find_ffmpeg();

class Mp4Writer {
 public:
  /// Starts ffmpeg writing `path` (even width and height required by yuv420p: throws InputError
  /// otherwise; OutputError when ffmpeg is missing or cannot start).
  Mp4Writer(const std::string& path, int width, int height, int fps);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;
  void add(const Image& img);
  /// Closes the pipe, waits for ffmpeg, and renames the file into place; throws OutputError if
  /// ffmpeg failed (its last message is included).
  void finish();

 private:
  std::string path_, tmp_, log_;
  int width_, height_;
  FILE* pipe_ = nullptr;
};

}  // namespace aeos::render
