// libisect_image.so: render/src/image.hpp's functions on OpenImageIO (loaded by image.cpp).
#include <filesystem>
#include <stdexcept>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "image.hpp"

namespace {
using namespace isect::render::image;

const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

OIIO::ImageSpec spec_of(const Image& img, OIIO::TypeDesc t) {
  OIIO::ImageSpec s(img.width, img.height, img.channels, t);
  if (!img.channel_names.empty()) s.channelnames = img.channel_names;
  return s;
}

Image from_buf(const OIIO::ImageBuf& b) {
  const OIIO::ImageSpec& s = b.spec();
  Image img(s.width, s.height, s.nchannels);
  img.channel_names = s.channelnames;
  if (!b.get_pixels(OIIO::ROI(0, s.width, 0, s.height, 0, 1, 0, s.nchannels), OIIO::TypeDesc::FLOAT, img.px.data()))
    throw std::runtime_error(b.geterror());
  return img;
}

void write(const std::string& path, const Image& img, Pixel type, const Attributes& attrs) {
  const OIIO::TypeDesc t = type == Pixel::f32 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec = spec_of(img, t);
  for (const Attribute& a : attrs.list) switch (a.kind) {
      case Attribute::Kind::text: spec.attribute(a.name, a.text); break;
      case Attribute::Kind::integer: spec.attribute(a.name, a.integer); break;
      case Attribute::Kind::real: spec.attribute(a.name, a.real); break;
    }
  auto out = OIIO::ImageOutput::create(path);
  if (!out || !out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, img.px.data()) || !out->close())
    throw std::runtime_error("cannot write '" + path + "': " + (out ? out->geterror() : OIIO::geterror()));
}

Image read_header(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(OIIO::geterror());
  Image img;
  img.width = in->spec().width;
  img.height = in->spec().height;
  img.channels = in->spec().nchannels;
  return img;
}

Image read(const std::string& path) {
  OIIO::ImageBuf buf(path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw std::runtime_error(buf.geterror());
  return from_buf(buf);
}

Image color_map_inferno(const Image& gray) {
  OIIO::ImageBuf g(spec_of(gray, OIIO::TypeDesc::FLOAT), const_cast<float*>(gray.px.data()));
  return from_buf(OIIO::ImageBufAlgo::color_map(g, 0, "inferno"));
}

void draw_text(Image& img, int x, int y, const std::string& text, int size, const float* rgb) {
  static const bool have = std::filesystem::exists(kFont);
  if (!have) return;
  // The buffer wraps img's pixels: render_text draws into them in place.
  OIIO::ImageBuf b(spec_of(img, OIIO::TypeDesc::FLOAT), img.px.data());
  OIIO::ImageBufAlgo::render_text(b, x, y, text, size, kFont, OIIO::cspan<float>(rgb, 3));
}

const Api kApi = {kApiVersion, write, read_header, read, color_map_inferno, draw_text};
}  // namespace

extern "C" __attribute__((visibility("default"))) const Api* isect_image_api() { return &kApi; }
