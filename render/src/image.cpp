// image.hpp's functions: the OpenImageIO module loaded on first use.
#include "image.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#ifndef ISECT_IMAGE_LIBDIR
#define ISECT_IMAGE_LIBDIR "lib"
#endif

namespace isect::render::image {
namespace {

constexpr const char* kModule = "libisect_image.so";

// Where to look: $ISECT_IMAGE_MODULE, then beside the program (the build tree), then the install
// tree's <prefix>/<libdir>/isect.
std::vector<std::string> candidates() {
  std::vector<std::string> c;
  if (const char* e = std::getenv("ISECT_IMAGE_MODULE"); e && *e) c.push_back(e);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path dir = exe.parent_path();
    c.push_back((dir / kModule).string());
    c.push_back((dir.parent_path() / ISECT_IMAGE_LIBDIR / "isect" / kModule).string());
  }
  return c;
}

const Api& api() {
  static const Api* table = nullptr;
  static std::string error;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string tried;
    for (const std::string& path : candidates()) {
      void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!h) {
        tried += "\n  " + path + ": " + ::dlerror();
        continue;
      }
      using Get = const Api* (*)();
      auto get = reinterpret_cast<Get>(::dlsym(h, "isect_image_api"));
      if (get && get()->version == kApiVersion) {
        table = get();
        return;
      }
      tried += "\n  " + path + ": not an isect image module of this version";
    }
    error = std::string("cannot load the image module ") + kModule + " (OpenImageIO); tried:" + tried;
  });
  if (!table) throw std::runtime_error(error);
  return *table;
}

}  // namespace

void write(const std::string& path, const Image& img, Pixel type, const Attributes& attrs) {
  api().write(path, img, type, attrs);
}
Image read_header(const std::string& path) { return api().read_header(path); }
Image read(const std::string& path) { return api().read(path); }
Image color_map_inferno(const Image& gray) { return api().color_map_inferno(gray); }
void draw_text(Image& img, int x, int y, const std::string& text, int size, const float rgb[3]) {
  api().draw_text(img, x, y, text, size, rgb);
}

}  // namespace isect::render::image
