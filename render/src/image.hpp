// Image files for the tracer: write EXR/PNG with metadata, read height images, draw the labels of
// maps and contact sheets. The work is done by OpenImageIO in a module of its own
// (libisect_image.so, render/image/), loaded on first use: OpenImageIO brings ~260 shared libraries
// whose loading costs every process ~0.4 s of CPU, and most isect runs write no image.
#pragma once

#include <string>
#include <vector>

namespace isect::render::image {

// Pixels as float, row 0 at the top, channels interleaved.
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> px;
  std::vector<std::string> channel_names;  // empty: the format's defaults (R, G, B, ...)

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), px(std::size_t(w) * h * c, 0.f) {}
  float* at(int x, int y) { return &px[(std::size_t(y) * width + x) * channels]; }
  const float* at(int x, int y) const { return &px[(std::size_t(y) * width + x) * channels]; }
};

// One metadata entry (EXR attribute, PNG text chunk).
struct Attribute {
  enum class Kind { text, integer, real } kind = Kind::text;
  std::string name, text;
  int integer = 0;
  float real = 0;
};
struct Attributes {
  std::vector<Attribute> list;
  void set(const std::string& n, const std::string& v) { list.push_back({Attribute::Kind::text, n, v, 0, 0}); }
  void set(const std::string& n, const char* v) { set(n, std::string(v)); }
  void set(const std::string& n, int v) { list.push_back({Attribute::Kind::integer, n, "", v, 0}); }
  void set(const std::string& n, float v) { list.push_back({Attribute::Kind::real, n, "", 0, v}); }
};

enum class Pixel { f32, u8 };

// Writes `img` to `path` (the format from the extension) in the pixel type given; throws
// std::runtime_error naming the file.
void write(const std::string& path, const Image& img, Pixel type, const Attributes& attrs = {});
// The size of the image in `path` from its header only; throws std::runtime_error with the
// reader's message.
Image read_header(const std::string& path);
// The whole image as float; throws std::runtime_error with the reader's message.
Image read(const std::string& path);
// One channel to three through the "inferno" colour map (0 .. 1).
Image color_map_inferno(const Image& gray);
// Text with its baseline at (x, y), `size` pixels high, in DejaVu Sans; nothing when the font is not
// installed (fonts-dejavu-core).
void draw_text(Image& img, int x, int y, const std::string& text, int size, const float rgb[3]);

// The table the module exports (extern "C" isect_image_api); one compiler and standard library
// build both sides.
struct Api {
  int version;
  void (*write)(const std::string&, const Image&, Pixel, const Attributes&);
  Image (*read_header)(const std::string&);
  Image (*read)(const std::string&);
  Image (*color_map_inferno)(const Image&);
  void (*draw_text)(Image&, int, int, const std::string&, int, const float*);
};
constexpr int kApiVersion = 1;

}  // namespace isect::render::image
