#include "cganrrt/core/image.hpp"

#include <cctype>
#include <cstring>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/plugin.hpp"
#include "codecs.hpp"

namespace cganrrt::core {

RgbImage::RgbImage(int w, int h, Rgb fill) : width(w), height(h) {
  CGANRRT_CHECK(w > 0 && h > 0, "image size must be positive, got " << w << "x" << h);
  pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (std::size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill.r;
    pixels[i + 1] = fill.g;
    pixels[i + 2] = fill.b;
  }
}

namespace {
std::int64_t be(std::string_view b, std::size_t at, int n) {
  std::int64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}
std::int64_t le(std::string_view b, std::size_t at, int n) {
  std::int64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// Netpbm (P1-P6): magic, then width and height as decimal text with # comments between.
bool pnm_size(std::string_view b, std::int64_t& w, std::int64_t& h) {
  std::size_t i = 2;
  std::int64_t v[2] = {-1, -1};
  for (std::int64_t& out : v) {
    while (i < b.size() && (std::isspace(static_cast<unsigned char>(b[i])) || b[i] == '#')) {
      if (b[i] == '#') {
        while (i < b.size() && b[i] != '\n') ++i;
      } else {
        ++i;
      }
    }
    std::int64_t n = 0;
    int digits = 0;
    for (; i < b.size() && std::isdigit(static_cast<unsigned char>(b[i])) && digits < 12; ++i) {
      n = n * 10 + (b[i] - '0');
      ++digits;
    }
    if (digits == 0) return false;
    out = n;
  }
  w = v[0];
  h = v[1];
  return true;
}

// JPEG: the size is in the first start-of-frame segment.
bool jpeg_size(std::string_view b, std::int64_t& w, std::int64_t& h) {
  std::size_t i = 2;
  while (i + 4 <= b.size()) {
    if (static_cast<unsigned char>(b[i]) != 0xFF) return false;
    const auto marker = static_cast<unsigned char>(b[i + 1]);
    if (marker == 0xFF) {
      ++i;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD9)) {
      i += 2;
      continue;
    }
    const std::int64_t length = be(b, i + 2, 2);
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (i + 9 > b.size()) return false;
      h = be(b, i + 5, 2);
      w = be(b, i + 7, 2);
      return true;
    }
    i += 2 + static_cast<std::size_t>(length);
  }
  return false;
}

constexpr char kPngSignature[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};

enum class Header { kUnknownFormat, kNoSize, kSize };

// The formats map images come in, with their size read from the header so that absurd sizes are
// refused before any decoder allocates. Other formats OpenCV could decode, and headers whose size
// cannot be read (decoders are more lenient than the format), are refused outright.
Header image_header_size(std::string_view b, std::int64_t& w, std::int64_t& h) {
  if (b.size() >= 8 && std::memcmp(b.data(), kPngSignature, 8) == 0) {
    return png_size(b, w, h) ? Header::kSize : Header::kNoSize;
  }
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF &&
      static_cast<unsigned char>(b[1]) == 0xD8) {
    return jpeg_size(b, w, h) ? Header::kSize : Header::kNoSize;
  }
  if (b.size() >= 2 && b[0] == 'B' && b[1] == 'M') {
    if (b.size() < 26) return Header::kNoSize;
    if (le(b, 14, 4) == 12) {
      w = le(b, 18, 2);
      h = le(b, 20, 2);
    } else {
      w = le(b, 18, 4);
      h = le(b, 22, 4);
      if (h >= (std::int64_t{1} << 31)) h = (std::int64_t{1} << 32) - h;  // top-down rows
      if (w >= (std::int64_t{1} << 31)) w = -1;
    }
    return Header::kSize;
  }
  if (b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') {
    return pnm_size(b, w, h) ? Header::kSize : Header::kNoSize;
  }
  return Header::kUnknownFormat;
}
}  // namespace

bool png_size(std::string_view b, std::int64_t& width, std::int64_t& height) {
  if (b.size() < 24 || std::memcmp(b.data(), kPngSignature, 8) != 0) return false;
  width = be(b, 16, 4);
  height = be(b, 20, 4);
  return true;
}

RgbImage load_rgb_image(const std::string& path) { return decode_rgb_image(read_file(path), path); }

namespace {
// Any object of this library: plugin_symbol finds the OpenCV plugin beside the file holding it.
const int kAnchor = 0;

codecs::DecodeFunction opencv_decoder() {
  static const auto decode = reinterpret_cast<codecs::DecodeFunction>(plugin_symbol(
      &kAnchor, codecs::kOpencvPlugin, codecs::kOpencvDecodeSymbol,
      "JPEG and BMP images are read through it (PNG and Netpbm images are not): reinstall cganrrt "
      "or convert the image to PNG"));
  return decode;
}

// The checks every image reader makes before decoding (empty, oversized, unknown format, a
// header that promises more pixels than the limit), then the format's decoder.
codecs::Decoded checked_decode(std::string_view bytes, const std::string& path,
                               codecs::Layout layout) {
  if (bytes.empty()) throw InputError(path + ": the file is empty, expected an image");
  if (bytes.size() > std::size_t{1} << 30) {
    throw InputError(path + ": " + std::to_string(bytes.size()) +
                     " bytes is larger than any map image this tool reads (1 GiB)");
  }
  std::int64_t w = 0;
  std::int64_t h = 0;
  const Header header = image_header_size(bytes, w, h);
  if (header == Header::kUnknownFormat) {
    throw InputError(path + ": not a readable image (expected PNG, JPEG, BMP or PGM/PPM/PBM)");
  }
  if (header == Header::kNoSize) {
    throw InputError(path + ": not a readable image: its header is truncated or malformed");
  }
  if (w <= 0 || h <= 0 || w > kMaxImagePixels || h > kMaxImagePixels || w * h > kMaxImagePixels) {
    throw InputError(path + ": image of " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels is larger than the limit of " + std::to_string(kMaxImagePixels) +
                     " pixels");
  }
  codecs::Decoded decoded;
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSignature, 8) == 0) {
    decoded = codecs::decode_png(bytes, layout);
  } else if (bytes[0] == 'P') {
    decoded = codecs::decode_netpbm(bytes, layout);
  } else {
    opencv_decoder()(bytes.data(), bytes.size(), layout, &decoded);
  }
  if (!decoded.error.empty()) {
    throw InputError(path + ": not a readable image: " + decoded.error);
  }
  if (static_cast<std::int64_t>(decoded.width) * decoded.height > kMaxImagePixels) {
    throw InputError(path + ": image is larger than the limit of " +
                     std::to_string(kMaxImagePixels) + " pixels");
  }
  return decoded;
}
}  // namespace

RgbImage decode_rgb_image(std::string_view bytes, const std::string& path) {
  codecs::Decoded decoded = checked_decode(bytes, path, codecs::Layout::kRgb);
  RgbImage out;
  out.width = decoded.width;
  out.height = decoded.height;
  out.pixels = std::move(decoded.pixels);
  return out;
}

Grid<std::uint8_t> load_gray8_image(const std::string& path) {
  const codecs::Decoded decoded = checked_decode(read_file(path), path, codecs::Layout::kStored);
  if (decoded.bit_depth != 8) {
    throw InputError(path + ": a " + std::to_string(decoded.bit_depth) +
                     "-bit image; expected 8-bit grayscale");
  }
  if (decoded.channels != 1) {
    throw InputError(path + ": a colour image (" + std::to_string(decoded.channels) +
                     " channels); expected 8-bit grayscale (one channel)");
  }
  Grid<std::uint8_t> out(decoded.width, decoded.height);
  std::memcpy(out.data(), decoded.pixels.data(), decoded.pixels.size());
  return out;
}

namespace {
std::vector<std::uint8_t> checked_encode(const std::uint8_t* pixels, int width, int height,
                                         int channels, int compression) {
  CGANRRT_CHECK(compression >= 0 && compression <= 9,
                "PNG compression must be 0-9, got " << compression);
  std::vector<std::uint8_t> out = codecs::encode_png(pixels, width, height, channels, compression);
  CGANRRT_CHECK(!out.empty(), "libpng could not encode a " << width << "x" << height << " image");
  return out;
}
void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  write_file_atomic(path,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}
}  // namespace

std::vector<std::uint8_t> encode_png(const RgbImage& image, int compression) {
  CGANRRT_CHECK(image.width > 0 && image.height > 0, "cannot encode an empty image");
  return checked_encode(image.pixels.data(), image.width, image.height, 3, compression);
}

void save_png(const std::string& path, const RgbImage& image, int compression) {
  write_bytes(path, encode_png(image, compression));
}

void save_gray_png(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& gray) {
  CGANRRT_CHECK(
      gray.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
      "gray buffer of " << gray.size() << " bytes does not match " << width << "x" << height);
  write_bytes(path, checked_encode(gray.data(), width, height, 1, 3));
}

}  // namespace cganrrt::core
