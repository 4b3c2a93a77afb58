#include "cganrrt/core/render.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace cganrrt::core {
namespace {
constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kScale = 1 << kShift;

cv::Mat view(RgbImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, image.pixels.data());
}
// Map coordinates (pixel x covers [x, x+1]) to OpenCV's fixed-point pixel-centre coordinates.
cv::Point fixed_point(Point2 p) {
  return {static_cast<int>(std::lround((p.x - 0.5) * kScale)),
          static_cast<int>(std::lround((p.y - 0.5) * kScale))};
}
cv::Scalar scalar(Rgb c) { return cv::Scalar(c.r, c.g, c.b); }
}  // namespace

RgbImage render_map(const OccupancyGrid& map) {
  RgbImage image(map.width(), map.height(), colors::kFree);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.occupied(x, y)) image.set(x, y, colors::kObstacle);
    }
  }
  return image;
}

void draw_disc(RgbImage& image, Point2 center, double radius, Rgb color) {
  cv::Mat m = view(image);
  cv::circle(m, fixed_point(center), static_cast<int>(std::lround(radius * kScale)), scalar(color),
             cv::FILLED, cv::LINE_8, kShift);
}

void draw_polyline(RgbImage& image, const Path& path, Rgb color, int thickness, bool antialias) {
  if (path.size() < 2) return;
  cv::Mat m = view(image);
  for (std::size_t i = 1; i < path.size(); ++i) {
    cv::line(m, fixed_point(path[i - 1]), fixed_point(path[i]), scalar(color), thickness,
             antialias ? cv::LINE_AA : cv::LINE_8, kShift);
  }
}

void draw_segments(RgbImage& image, const std::vector<Segment>& segments, Rgb color, int thickness,
                   bool antialias) {
  cv::Mat m = view(image);
  for (const auto& [a, b] : segments) {
    cv::line(m, fixed_point(a), fixed_point(b), scalar(color), thickness,
             antialias ? cv::LINE_AA : cv::LINE_8, kShift);
  }
}

void overlay_mask(RgbImage& image, const Grid<float>& weight, Rgb color, float threshold,
                  double alpha) {
  CGANRRT_CHECK(weight.width() == image.width && weight.height() == image.height,
                "mask " << weight.width() << "x" << weight.height() << " does not match image "
                        << image.width << "x" << image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!(weight(x, y) > threshold)) continue;
      const Rgb old = image.at(x, y);
      const auto mix = [&](std::uint8_t a, std::uint8_t b) {
        return static_cast<std::uint8_t>(std::lround(a * (1.0 - alpha) + b * alpha));
      };
      image.set(x, y, {mix(old.r, color.r), mix(old.g, color.g), mix(old.b, color.b)});
    }
  }
}

void draw_problem(RgbImage& image, Point2 start, Point2 goal, double disc_radius) {
  draw_disc(image, start, disc_radius, colors::kStart);
  draw_disc(image, goal, disc_radius, colors::kGoal);
}

void draw_problem(RgbImage& image, Point2 start, double start_yaw, Point2 goal, double goal_yaw,
                  double disc_radius, double heading_length) {
  RgbImage strokes = image;
  const double reach = disc_radius + heading_length;
  const auto stroke = [&](Point2 at, double yaw, Rgb color) {
    draw_polyline(strokes, {at, at + reach * Point2{std::cos(yaw), std::sin(yaw)}}, color, 2);
  };
  stroke(start, start_yaw, colors::kStartHeading);
  stroke(goal, goal_yaw, colors::kGoalHeading);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      const bool obstacle = c.r < 128 && c.g < 128 && c.b < 128;  // as occupancy_from_image
      if (!obstacle) image.set(x, y, strokes.at(x, y));
    }
  }
  draw_problem(image, start, goal, disc_radius);
}

ProblemDiscs problem_discs(const RgbImage& image) {
  double sx = 0, sy = 0, gx = 0, gy = 0;
  int ns = 0, ng = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      if (c == colors::kStart) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++ns;
      } else if (c == colors::kGoal) {
        gx += x + 0.5;
        gy += y + 0.5;
        ++ng;
      }
    }
  }
  ProblemDiscs discs;
  if (ns > 0) discs.start = Point2{sx / ns, sy / ns};
  if (ng > 0) discs.goal = Point2{gx / ng, gy / ng};
  return discs;
}

void draw_text(RgbImage& image, const std::string& text, Point2 origin, double scale, Rgb color) {
  cv::Mat m = view(image);
  cv::putText(m, text, {static_cast<int>(origin.x), static_cast<int>(origin.y)},
              cv::FONT_HERSHEY_SIMPLEX, 0.4 * scale, scalar(color), 1, cv::LINE_AA);
}

RgbImage hconcat(const RgbImage& left, const RgbImage& right) {
  CGANRRT_CHECK(left.height == right.height,
                "cannot join images of heights " << left.height << " and " << right.height);
  RgbImage out(left.width + right.width, left.height);
  const std::size_t lrow = 3 * static_cast<std::size_t>(left.width);
  const std::size_t rrow = 3 * static_cast<std::size_t>(right.width);
  for (int y = 0; y < left.height; ++y) {
    std::uint8_t* dst = &out.pixels[static_cast<std::size_t>(y) * (lrow + rrow)];
    std::copy_n(&left.pixels[static_cast<std::size_t>(y) * lrow], lrow, dst);
    std::copy_n(&right.pixels[static_cast<std::size_t>(y) * rrow], rrow, dst + lrow);
  }
  return out;
}

RgbImage mirrored(const RgbImage& image, bool x, bool y) {
  RgbImage out(image.width, image.height);
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      out.set(x ? image.width - 1 - c : c, y ? image.height - 1 - r : r, image.at(c, r));
    }
  }
  return out;
}

RgbImage transposed(const RgbImage& image) {
  RgbImage out(image.height, image.width);
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) out.set(r, c, image.at(c, r));
  }
  return out;
}

RgbImage vstack(const std::vector<RgbImage>& rows) {
  CGANRRT_CHECK(!rows.empty(), "nothing to stack");
  int height = 0;
  for (const auto& r : rows) {
    CGANRRT_CHECK(r.width == rows[0].width,
                  "cannot stack images of widths " << rows[0].width << " and " << r.width);
    height += r.height;
  }
  RgbImage out(rows[0].width, height);
  auto dst = out.pixels.begin();
  for (const auto& r : rows) dst = std::copy(r.pixels.begin(), r.pixels.end(), dst);
  return out;
}

}  // namespace cganrrt::core
