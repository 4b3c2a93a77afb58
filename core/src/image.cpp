#include "cganrrt/core/image.hpp"

#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"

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
// Width and height from a PNG header, so that absurd sizes are refused before decoding.
bool png_header_size(const std::string& bytes, std::int64_t& w, std::int64_t& h) {
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 24 || std::memcmp(bytes.data(), kSig, 8) != 0) return false;
  const auto be32 = [&](std::size_t at) {
    std::int64_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  w = be32(16);
  h = be32(20);
  return true;
}
}  // namespace

RgbImage load_rgb_image(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.empty()) throw InputError(path + ": the file is empty, expected an image");
  std::int64_t w = 0;
  std::int64_t h = 0;
  if (png_header_size(bytes, w, h) && (w <= 0 || h <= 0 || w * h > kMaxImagePixels)) {
    throw InputError(path + ": image of " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels is larger than the limit of " + std::to_string(kMaxImagePixels) +
                     " pixels");
  }
  cv::Mat decoded;
  try {
    const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
    decoded = cv::imdecode(raw, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot decode the image: " + e.what());
  }
  if (decoded.empty()) {
    throw InputError(path + ": not a readable image (expected PNG, JPEG, BMP or PGM)");
  }
  if (static_cast<std::int64_t>(decoded.cols) * decoded.rows > kMaxImagePixels) {
    throw InputError(path + ": image is larger than the limit of " +
                     std::to_string(kMaxImagePixels) + " pixels");
  }
  RgbImage out(decoded.cols, decoded.rows);
  cv::Mat rgb(decoded.rows, decoded.cols, CV_8UC3, out.pixels.data());
  cv::cvtColor(decoded, rgb, cv::COLOR_BGR2RGB);
  return out;
}

std::vector<std::uint8_t> encode_png(const RgbImage& image, int compression) {
  CGANRRT_CHECK(image.width > 0 && image.height > 0, "cannot encode an empty image");
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> out;
  cv::imencode(".png", bgr, out, {cv::IMWRITE_PNG_COMPRESSION, compression});
  return out;
}

void save_png(const std::string& path, const RgbImage& image, int compression) {
  const auto bytes = encode_png(image, compression);
  write_file_atomic(path,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void save_gray_png(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& gray) {
  CGANRRT_CHECK(
      gray.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
      "gray buffer of " << gray.size() << " bytes does not match " << width << "x" << height);
  const cv::Mat m(height, width, CV_8UC1, const_cast<std::uint8_t*>(gray.data()));
  std::vector<std::uint8_t> out;
  cv::imencode(".png", m, out);
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(out.data()), out.size()));
}

}  // namespace cganrrt::core
