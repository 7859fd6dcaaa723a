#include "render/frame_writer.hpp"

#include <stb_image.h>
#include <stb_image_write.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/errors.hpp"
#include "core/io/files.hpp"

namespace aeos::render {

namespace fs = std::filesystem;

std::vector<uint8_t> encode_png(const Image& img) {
  std::vector<uint8_t> out;
  auto sink = [](void* ctx, void* data, int size) {
    auto* v = static_cast<std::vector<uint8_t>*>(ctx);
    v->insert(v->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  stbi_write_png_compression_level = 6;
  if (!stbi_write_png_to_func(sink, &out, img.width, img.height, 4, img.rgba.data(), img.width * 4))
    throw OutputError("PNG encoding failed");
  return out;
}

void write_png(const std::string& path, const Image& img) {
  const std::vector<uint8_t> bytes = encode_png(img);
  write_file_atomic(path, std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (data == nullptr) throw InputError(path + ": cannot read as PNG (" + stbi_failure_reason() + ")");
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  stbi_image_free(data);
  return img;
}

std::optional<std::string> find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / "ffmpeg";
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p.string();
  }
  return std::nullopt;
}

namespace {
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height) {
  if (width % 2 != 0 || height % 2 != 0)
    throw InputError("--mp4 needs an even width and height (H.264 in yuv420p), got " + std::to_string(width) + "x" +
                     std::to_string(height));
  const auto ffmpeg = find_ffmpeg();
  if (!ffmpeg) throw OutputError("--mp4 " + path + ": ffmpeg is not on the PATH (install it, e.g. apt-get install ffmpeg)");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir)) throw OutputError(path + ": folder " + dir.string() + " does not exist");
  tmp_ = path + ".tmp-" + std::to_string(::getpid()) + ".mp4";
  log_ = tmp_ + ".log";
  const std::string cmd = shell_quote(*ffmpeg) + " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                          std::to_string(width) + "x" + std::to_string(height) + " -r " + std::to_string(fps) +
                          " -i - -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p -movflags +faststart " +
                          shell_quote(tmp_) + " 2> " + shell_quote(log_);
  std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must give an error, not kill us
  pipe_ = ::popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) throw OutputError("--mp4 " + path + ": cannot start ffmpeg");
}

Mp4Writer::~Mp4Writer() {
  if (pipe_ != nullptr) {
    ::pclose(pipe_);
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
  std::error_code ec;
  fs::remove(log_, ec);
}

void Mp4Writer::add(const Image& img) {
  if (img.width != width_ || img.height != height_) throw OutputError("frame size changed while writing " + path_);
  if (std::fwrite(img.rgba.data(), 1, img.rgba.size(), pipe_) != img.rgba.size())
    throw OutputError(path_ + ": ffmpeg stopped reading frames");
}

void Mp4Writer::finish() {
  const int rc = ::pclose(pipe_);
  pipe_ = nullptr;
  std::error_code ec;
  if (rc != 0) {
    std::ifstream in(log_);
    std::string msg, line;
    while (std::getline(in, line))
      if (!line.empty()) msg = line;
    fs::remove(tmp_, ec);
    throw OutputError(path_ + ": ffmpeg failed" + (msg.empty() ? std::string() : " (" + msg + ")"));
  }
  fs::rename(tmp_, path_, ec);
  if (ec) throw OutputError(path_ + ": cannot move the video into place (" + ec.message() + ")");
}

}  // namespace aeos::render
