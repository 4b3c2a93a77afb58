// The cganrrt_opencv_codecs plugin: JPEG and BMP images through OpenCV's imgcodecs,
// opened by image.cpp when one of those formats is first read (see codecs.hpp).
#include <cstring>
#include <exception>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "codecs.hpp"

using cganrrt::core::codecs::Decoded;
using cganrrt::core::codecs::Layout;

extern "C" __attribute__((visibility("default"))) void cganrrt_opencv_decode_v1(const char* data,
                                                                                std::size_t size,
                                                                                Layout layout,
                                                                                Decoded* out) {
  try {
    const cv::Mat raw(1, static_cast<int>(size), CV_8UC1, const_cast<char*>(data));
    const cv::Mat image =
        cv::imdecode(raw, layout == Layout::kRgb ? cv::IMREAD_COLOR : cv::IMREAD_UNCHANGED);
    if (image.empty()) {
      out->error = "OpenCV cannot decode it";
      return;
    }
    out->width = image.cols;
    out->height = image.rows;
    out->channels = image.channels();
    out->bit_depth = static_cast<int>(8 * image.elemSize1());
    if (layout == Layout::kStored && (out->channels != 1 || out->bit_depth != 8)) return;
    cv::Mat pixels;
    if (layout == Layout::kRgb) {
      cv::cvtColor(image, pixels, cv::COLOR_BGR2RGB);
    } else {
      pixels = image;
    }
    const std::size_t stride = static_cast<std::size_t>(image.cols) * out->channels;
    out->pixels.resize(stride * static_cast<std::size_t>(image.rows));
    for (int y = 0; y < image.rows; ++y) {
      std::memcpy(out->pixels.data() + stride * y, pixels.ptr<std::uint8_t>(y), stride);
    }
  } catch (const std::exception& e) {
    out->pixels.clear();
    out->error = e.what();
  }
}
