#include "cganrrt/gan/input_channels.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/gan/targets.hpp"

namespace cganrrt::gan {

namespace {

// Each pixel centre's Euclidean distance to the nearest obstacle pixel's (0 on obstacles; huge
// on a map without any).
cv::Mat obstacle_distance(const core::OccupancyGrid& map) {
  cv::Mat free(map.height(), map.width(), CV_8U);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) free.at<std::uint8_t>(y, x) = map.occupied(x, y) ? 0 : 1;
  }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return distance;
}

// The free space with every obstacle grown by `radius` pixels (a pixel stays free when its centre
// is farther than `radius` from every obstacle pixel's centre).
core::OccupancyGrid grown(const core::OccupancyGrid& map, double radius) {
  const int w = map.width();
  const int h = map.height();
  const cv::Mat distance = obstacle_distance(map);
  core::OccupancyGrid out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) out.set_occupied(x, y, distance.at<float>(y, x) <= radius);
  }
  return out;
}

// input_route_fields's two channels on `map`, or none when no way joins the ends.
std::vector<core::Grid<float>> route_fields(const core::OccupancyGrid& map, core::Pixel start,
                                            core::Pixel goal) {
  const int w = map.width();
  const int h = map.height();
  if (map.occupied(start.first, start.second) || map.occupied(goal.first, goal.second)) return {};
  const std::vector<float> from_start = core::grid_distances(map, start.first, start.second);
  const float length = from_start[static_cast<std::size_t>(goal.second) * w + goal.first];
  if (!std::isfinite(length) || !(length > 0)) return {};
  std::vector<core::Grid<float>> out;
  for (const std::vector<float>& d :
       {from_start, core::grid_distances(map, goal.first, goal.second)}) {
    core::Grid<float> c(w, h, 1.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float v = d[static_cast<std::size_t>(y) * w + x];
        if (std::isfinite(v)) c(x, y) = std::min(v / length, 2.0f) - 1.0f;
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::vector<core::Grid<float>> extra_input_channels(const core::RgbImage& input,
                                                    const ModelConfig& config,
                                                    const std::string& source,
                                                    double footprint_radius) {
  const int w = input.width;
  const int h = input.height;
  std::vector<core::Grid<float>> out;
  if (config.input_start_goal) {
    const auto [start, goal] = disc_centres(input, source);
    const double diagonal = std::hypot(w, h);
    for (const core::Pixel& p : {start, goal}) {
      core::Grid<float> c(w, h, 0.0f);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const double d = std::hypot(x - p.first, y - p.second);
          c(x, y) = static_cast<float>(2.0 * d / diagonal - 1.0);
        }
      }
      out.push_back(std::move(c));
    }
  }
  if (config.input_clearance) {
    const cv::Mat distance = obstacle_distance(core::occupancy_from_image(input));
    core::Grid<float> c(w, h, 0.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        // Without any obstacle OpenCV returns a huge distance; the cap takes care of it.
        const float d = std::min(distance.at<float>(y, x), kClearanceCapPx);
        c(x, y) = 2.0f * d / kClearanceCapPx - 1.0f;
      }
    }
    out.push_back(std::move(c));
  }
  if (config.input_coords) {
    core::Grid<float> cx(w, h, 0.0f);
    core::Grid<float> cy(w, h, 0.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        cx(x, y) = static_cast<float>(2.0 * (x + 0.5) / w - 1.0);
        cy(x, y) = static_cast<float>(2.0 * (y + 0.5) / h - 1.0);
      }
    }
    out.push_back(std::move(cx));
    out.push_back(std::move(cy));
  }
  if (config.input_route_fields) {
    const auto [start, goal] = disc_centres(input, source);
    const core::OccupancyGrid map = core::occupancy_from_image(input);
    std::vector<core::Grid<float>> fields;
    if (footprint_radius > 0) fields = route_fields(grown(map, footprint_radius), start, goal);
    if (fields.empty()) fields = route_fields(map, start, goal);
    if (fields.empty()) fields.assign(2, core::Grid<float>(w, h, 1.0f));
    for (core::Grid<float>& f : fields) out.push_back(std::move(f));
  }
  return out;
}

void check_vehicle(const VehicleInputs& model, const VehicleCondition& car,
                   const std::string& source) {
  std::ostringstream asked;
  asked << car.motion << " car of turning radius " << car.turning_radius << " px";
  if (!model.car()) {
    throw core::InputError(source + ": a point-robot model cannot guide a " + asked.str() +
                           "; use a car model");
  }
  const bool motion_ok =
      std::find(model.motions.begin(), model.motions.end(), car.motion) != model.motions.end();
  const double lo = model.turning_radius_min;
  const double hi = model.turning_radius_max;
  if (!motion_ok || !(car.turning_radius >= lo * (1 - 1e-9)) ||
      !(car.turning_radius <= hi * (1 + 1e-9))) {
    std::ostringstream serves;
    for (std::size_t i = 0; i < model.motions.size(); ++i) {
      serves << (i ? " and " : "") << model.motions[i];
    }
    serves << " cars of turning radius " << lo << "-" << hi << " px (model pixels)";
    throw core::InputError(source + ": the model serves " + serves.str() + ", not a " +
                           asked.str());
  }
  if (!(car.robot_radius <= model.robot_radius * (1 + 1e-9) + 1e-9)) {
    std::ostringstream out;
    out << source << ": the model was trained for cars of footprint radius at most "
        << model.robot_radius << " px (model pixels), not " << car.robot_radius << " px";
    throw core::InputError(out.str());
  }
}

std::vector<core::Grid<float>> vehicle_planes(const VehicleInputs& model,
                                              const VehicleCondition& car, int width, int height,
                                              const std::string& source) {
  check_vehicle(model, car, source);
  const double span = model.turning_radius_max - model.turning_radius_min;
  const double radius =
      span > 0 ? 2.0 * (car.turning_radius - model.turning_radius_min) / span - 1.0 : 0.0;
  const float motion = car.motion == "reeds-shepp" ? 1.0f : -1.0f;
  std::vector<core::Grid<float>> out;
  out.emplace_back(width, height, static_cast<float>(std::clamp(radius, -1.0, 1.0)));
  out.emplace_back(width, height, motion);
  if (model.heading_planes) {
    for (const double yaw : {car.start_yaw, car.goal_yaw}) {
      out.emplace_back(width, height, static_cast<float>(std::cos(yaw)));
      out.emplace_back(width, height, static_cast<float>(std::sin(yaw)));
    }
  }
  return out;
}

VehicleCondition mirrored(VehicleCondition car, bool x, bool y, bool transpose) {
  for (double* yaw : {&car.start_yaw, &car.goal_yaw}) {
    if (x) *yaw = M_PI - *yaw;              // (cos, sin) -> (-cos, sin)
    if (y) *yaw = -*yaw;                    // (cos, sin) -> (cos, -sin)
    if (transpose) *yaw = M_PI / 2 - *yaw;  // (cos, sin) -> (sin, cos)
  }
  return car;
}

}  // namespace cganrrt::gan
