#pragma once

// The image codecs behind image.cpp. PNG goes through libpng, linked in: it is what maps, datasets
// and outputs use, and it loads in milliseconds. JPEG, BMP and Netpbm go through OpenCV's
// imgcodecs, which takes about 0.1 s to load with its dependencies, so it sits in a plugin of its
// own (cganrrt_opencv_codecs) that is opened when one of those formats is first read.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cganrrt::core::codecs {

enum class Layout : int {
  kRgb = 0,     // as 8-bit RGB: grey replicated, alpha dropped, 16-bit cut to its high byte
  kStored = 1,  // as stored; the pixels only for 8-bit one-channel images
};

struct Decoded {
  int width = 0;
  int height = 0;
  int channels = 0;                  // of `pixels` (kRgb: 3), or as stored (kStored)
  int bit_depth = 0;                 // per channel, as stored
  std::vector<std::uint8_t> pixels;  // row-major, `channels` bytes per pixel
  std::string error;                 // empty when decoded
};

Decoded decode_png(std::string_view bytes, Layout layout);
// P1-P6; 16-bit values (maxval > 255) are cut to 8 bits for kRgb.
Decoded decode_netpbm(std::string_view bytes, Layout layout);
// 8-bit PNG of `channels` 1 (grey) or 3 (RGB) per pixel at zlib level `compression` (0-9); the
// same pixels always give the same bytes.
std::vector<std::uint8_t> encode_png(const std::uint8_t* pixels, int width, int height,
                                     int channels, int compression);

// The OpenCV plugin's decoder: `size` bytes at `data` into `out`.
using DecodeFunction = void (*)(const char* data, std::size_t size, Layout layout, Decoded* out);
inline constexpr const char* kOpencvPlugin = "cganrrt_opencv_codecs";
inline constexpr const char* kOpencvDecodeSymbol = "cganrrt_opencv_decode_v1";

}  // namespace cganrrt::core::codecs
