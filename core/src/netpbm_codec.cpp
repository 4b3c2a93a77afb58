// Netpbm (PBM, PGM, PPM; ASCII and binary): the format of ROS map_server maps, read without
// OpenCV. Values are scaled from 0..maxval to 0..255 as OpenCV scales them; in PBM, 1 is black.
#include <cctype>

#include "codecs.hpp"

namespace cganrrt::core::codecs {

namespace {

class Reader {
 public:
  explicit Reader(std::string_view bytes) : b_(bytes) {}

  // The next decimal number, after whitespace and # comments; -1 when there is none.
  long long number() {
    skip_space();
    long long n = 0;
    int digits = 0;
    while (at_ < b_.size() && std::isdigit(static_cast<unsigned char>(b_[at_])) && digits < 12) {
      n = n * 10 + (b_[at_++] - '0');
      ++digits;
    }
    return digits == 0 ? -1 : n;
  }
  // An ASCII PBM pixel: one 0 or 1, with or without spaces between them; -1 when there is none.
  int bit() {
    skip_space();
    if (at_ >= b_.size() || (b_[at_] != '0' && b_[at_] != '1')) return -1;
    return b_[at_++] - '0';
  }
  // The single whitespace byte that ends a binary header.
  bool end_header() {
    if (at_ >= b_.size() || !std::isspace(static_cast<unsigned char>(b_[at_]))) return false;
    ++at_;
    return true;
  }
  std::size_t left() const { return b_.size() - at_; }
  unsigned char byte() { return static_cast<unsigned char>(b_[at_++]); }

 private:
  void skip_space() {
    while (at_ < b_.size()) {
      if (b_[at_] == '#') {
        while (at_ < b_.size() && b_[at_] != '\n') ++at_;
      } else if (std::isspace(static_cast<unsigned char>(b_[at_]))) {
        ++at_;
      } else {
        break;
      }
    }
  }
  std::string_view b_;
  std::size_t at_ = 2;  // after the magic number
};

// 16-bit values as OpenCV and libpng cut them: to 0..65535, then the high byte.
std::uint8_t scaled(long long v, long long maxval) {
  if (maxval <= 255) return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
  return static_cast<std::uint8_t>((v * 65535 / maxval) >> 8);
}

}  // namespace

Decoded decode_netpbm(std::string_view bytes, Layout layout) {
  Decoded out;
  const char kind = bytes.size() >= 2 ? bytes[1] : '0';
  const bool bitmap = kind == '1' || kind == '4';
  const bool colour = kind == '3' || kind == '6';
  const bool binary = kind >= '4';
  Reader in(bytes);
  const long long w = in.number();
  const long long h = in.number();
  const long long maxval = bitmap ? 1 : in.number();
  if (w <= 0 || h <= 0 || maxval <= 0 || maxval > 65535) {
    out.error = "its Netpbm header is malformed";
    return out;
  }
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  out.bit_depth = maxval > 255 ? 16 : 8;
  const int stored = colour ? 3 : 1;
  out.channels = layout == Layout::kRgb ? 3 : stored;
  if (layout == Layout::kStored && (stored != 1 || out.bit_depth != 8)) return out;
  if (binary && !in.end_header()) {
    out.error = "its Netpbm header is malformed";
    return out;
  }
  const std::size_t count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const int value_bytes = maxval > 255 ? 2 : 1;
  const std::size_t row_bytes = (static_cast<std::size_t>(w) + 7) / 8;
  const std::size_t need = kind == '4' ? row_bytes * static_cast<std::size_t>(h)
                           : binary    ? count * stored * value_bytes
                                       : 0;
  if (in.left() < need) {
    out.error = "the file ends inside the image";
    return out;
  }
  out.pixels.resize(count * out.channels);
  std::size_t p = 0;
  const auto put = [&](std::uint8_t v) {
    out.pixels[p++] = v;
    if (out.channels == 3 && stored == 1) {
      out.pixels[p++] = v;
      out.pixels[p++] = v;
    }
  };
  for (long long y = 0; y < h; ++y) {
    unsigned char bits = 0;
    for (long long x = 0; x < w; ++x) {
      for (int c = 0; c < stored; ++c) {
        long long v = 0;
        if (kind == '4') {
          if (x % 8 == 0) bits = in.byte();
          v = (bits >> (7 - x % 8)) & 1;
        } else if (binary) {
          v = in.byte();
          if (value_bytes == 2) v = (v << 8) | in.byte();
        } else {
          v = bitmap ? in.bit() : in.number();
          if (v < 0) {
            out.error = "the file ends inside the image, or holds a value that is not a number";
            out.pixels.clear();
            return out;
          }
        }
        if (v > maxval) v = maxval;
        put(bitmap ? static_cast<std::uint8_t>(v != 0 ? 0 : 255) : scaled(v, maxval));
      }
    }
  }
  return out;
}

}  // namespace cganrrt::core::codecs
