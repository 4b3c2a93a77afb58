#include "cganrrt/gan/metrics.hpp"

#include <opencv2/imgproc.hpp>

#include <cstdint>

#include "cganrrt/core/error.hpp"

namespace cganrrt::gan {

core::Grid<std::uint8_t> green_mask(const core::RgbImage& image) {
  core::Grid<std::uint8_t> mask(image.width, image.height, 0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) mask(x, y) = is_green(image.at(x, y)) ? 1 : 0;
  }
  return mask;
}

core::Grid<std::uint8_t> positive_mask(const core::Grid<float>& weight) {
  core::Grid<std::uint8_t> mask(weight.width(), weight.height(), 0);
  for (std::size_t i = 0; i < weight.size(); ++i) mask.cells()[i] = weight.cells()[i] > 0;
  return mask;
}

core::Grid<float> probability_region(const core::Grid<float>& probability, double threshold) {
  const auto t = static_cast<float>(threshold);
  core::Grid<float> region(probability.width(), probability.height(), 0.0f);
  for (std::size_t i = 0; i < probability.size(); ++i) {
    region.cells()[i] = probability.cells()[i] >= t ? 1.0f : 0.0f;
  }
  return region;
}

core::Grid<float> region_weights(const core::RgbImage& output, const core::OccupancyGrid& map) {
  CGANRRT_CHECK(output.width == map.width() && output.height == map.height(),
                "generator output " << output.width << "x" << output.height
                                    << " does not match the map " << map.width() << "x"
                                    << map.height());
  core::Grid<float> w(map.width(), map.height(), 0.0f);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.occupied(x, y) && is_green(output.at(x, y))) w(x, y) = 1.0f;
    }
  }
  return w;
}

void grow_region(core::Grid<float>& region, const core::OccupancyGrid& map, int px) {
  CGANRRT_CHECK(px >= 0, "region growth must be non-negative, got " << px);
  CGANRRT_CHECK(region.width() == map.width() && region.height() == map.height(),
                "region " << region.width() << "x" << region.height() << " does not match the map "
                          << map.width() << "x" << map.height());
  if (px == 0) return;
  cv::Mat in(map.height(), map.width(), CV_8U);
  cv::Mat free(map.height(), map.width(), CV_8U);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      in.at<std::uint8_t>(y, x) = region(x, y) > 0 ? 255 : 0;
      free.at<std::uint8_t>(y, x) = map.occupied(x, y) ? 0 : 255;
    }
  }
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  const cv::Mat diamond = cv::getStructuringElement(cv::MORPH_CROSS, {3, 3});
  cv::Mat grown;
  for (int round = 0; round < px; ++round) {
    cv::dilate(in, grown, round % 2 == 0 ? square : diamond);
    cv::bitwise_and(grown, free, in);
  }
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (in.at<std::uint8_t>(y, x) != 0 && !(region(x, y) > 0)) region(x, y) = 1.0f;
    }
  }
}

RegionScores region_scores(const core::Grid<std::uint8_t>& predicted,
                           const core::Grid<std::uint8_t>& truth) {
  CGANRRT_CHECK(predicted.width() == truth.width() && predicted.height() == truth.height(),
                "masks of different sizes");
  std::size_t both = 0;
  std::size_t p = 0;
  std::size_t t = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool a = predicted.cells()[i] != 0;
    const bool b = truth.cells()[i] != 0;
    both += a && b;
    p += a;
    t += b;
  }
  if (p + t == 0) return {1.0, 1.0};
  const double inter = static_cast<double>(both);
  return {inter / static_cast<double>(p + t - both), 2 * inter / static_cast<double>(p + t)};
}

}  // namespace cganrrt::gan
