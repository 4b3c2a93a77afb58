#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cganrrt/core/grid.hpp"

namespace cganrrt::core {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(Rgb p, Rgb q) { return p.r == q.r && p.g == q.g && p.b == q.b; }
};

// 8-bit RGB image, row-major, 3 bytes per pixel. Kept free of OpenCV types so that only core's
// drawing sees OpenCV.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  RgbImage() = default;
  RgbImage(int w, int h, Rgb fill = {255, 255, 255});
  Rgb at(int x, int y) const {
    const std::uint8_t* p = &pixels[3 * (static_cast<std::size_t>(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb c) {
    std::uint8_t* p = &pixels[3 * (static_cast<std::size_t>(y) * width + x)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
};

// Largest map any loader accepts (pixels, 8192 x 8192); larger inputs are refused before decoding.
// At this size an image takes 192 MiB as RGB and planning structures about as much again.
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{8192} * 8192;

// Width and height from the first bytes of a PNG (at least 24); false when they are not a PNG
// header.
bool png_size(std::string_view bytes, std::int64_t& width, std::int64_t& height);

// Reads a PNG, Netpbm (PBM/PGM/PPM), JPEG or BMP image as RGB, as OpenCV's imread would (grey
// replicated, alpha dropped, 16-bit cut to its high byte). PNG and Netpbm are read here; JPEG and
// BMP through OpenCV, a plugin opened on first use. Throws InputError naming the file on any
// failure, with nothing printed.
RgbImage load_rgb_image(const std::string& path);
// Decodes image bytes held in memory; `source` names them in errors.
RgbImage decode_rgb_image(std::string_view bytes, const std::string& source);
// Reads an 8-bit one-channel image (a grayscale PNG or PGM) as is, value per pixel. Throws
// InputError naming the file for a 16-bit or colour image, or any failure of load_rgb_image.
Grid<std::uint8_t> load_gray8_image(const std::string& path);
// Encodes to PNG in memory (deterministic bytes for the same image).
std::vector<std::uint8_t> encode_png(const RgbImage& image, int compression = 3);
// Writes a PNG atomically (temporary file + rename). Throws InputError if it cannot be written.
void save_png(const std::string& path, const RgbImage& image, int compression = 3);
// 8-bit grayscale PNG from a buffer of width * height bytes, atomically.
void save_gray_png(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& gray);

}  // namespace cganrrt::core
