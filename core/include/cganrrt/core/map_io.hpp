#pragma once

#include <array>
#include <optional>
#include <string>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::core {

enum class MapFormat { kImage, kRos, kMovingAi };

// .yaml/.yml = ROS map_server, .map = MovingAI, anything else = an image.
MapFormat detect_map_format(const std::string& path);

// Loads a map by its detected format. Every failure is an InputError naming the file.
OccupancyGrid load_map(const std::string& path);

// Image maps: a pixel is an obstacle when all its channels are below 128 (dark); coloured marks
// such as the red start and blue goal discs of a dataset image stay free.
OccupancyGrid load_image_map(const std::string& path);
OccupancyGrid occupancy_from_image(const struct RgbImage& image);

// ROS map_server YAML (image, resolution, origin, negate, occupied_thresh, free_thresh, mode
// trinary|scale). Occupancy probability p = (255 - v) / 255, or v / 255 with negate: 1;
// p > occupied_thresh is occupied, p < free_thresh is free, and unknown cells count as obstacles.
// Checked as map_server checks it: resolution finite and > 0, origin exactly three finite numbers,
// thresholds in [0, 1] with free below occupied, negate 0 or 1, mode trinary or scale (raw is
// refused), and no other keys (an unknown one is refused with a did-you-mean).
OccupancyGrid load_ros_map(const std::string& yaml_path);
struct RosMapInfo {
  std::string image;  // as written in the YAML (relative to the YAML's directory)
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  std::optional<double> resolution;             // metres per pixel
  std::optional<std::array<double, 3>> origin;  // x, y (metres), yaw (radians)
};
// The two halves of load_ros_map: the checked YAML, and the occupancy of its decoded image.
RosMapInfo parse_ros_map_yaml(const std::string& text, const std::string& yaml_path);
OccupancyGrid ros_occupancy(const struct RgbImage& image, const RosMapInfo& info);

// The map frame of a ROS map, map_server's convention: `origin` is the pose of the image's
// lower-left corner in the map frame and `resolution` metres per pixel, so that with yaw 0 pixel
// (px, py) (x right, y down from the top-left corner) is (ox + px res, oy + (H - py) res) in
// metres. A non-zero yaw rotates the image about that corner. Both directions are exact inverses
// up to rounding; lengths scale by `resolution`.
struct WorldFrame {
  double resolution = 1.0;
  double origin_x = 0.0;
  double origin_y = 0.0;
  double yaw = 0.0;
  int height_px = 0;
  Point2 to_world(Point2 pixel) const;
  Point2 to_pixel(Point2 world) const;
  // Headings (radians): the world's counterclockwise yaw against the pixel frame's, which turns
  // from +x toward +y with the rows running down.
  double to_pixel_yaw(double world_yaw) const { return yaw - world_yaw; }
  double to_world_yaw(double pixel_yaw) const { return yaw - pixel_yaw; }
};
// The world frame of a map file: a ROS map_server YAML with resolution and origin. InputError for
// another format or a YAML without them.
WorldFrame load_world_frame(const std::string& map_path, int height_px);

// MovingAI .map: "type octile", "height H", "width W", "map", then H rows; '.', 'G', 'S' are
// passable and '@', 'O', 'T', 'W' blocked. LF or CRLF line ends.
OccupancyGrid load_movingai_map(const std::string& path);
OccupancyGrid parse_movingai_map(const std::string& text, const std::string& source);

// Writes a map as a black/white PNG (obstacles black).
void save_map_png(const std::string& path, const OccupancyGrid& map);

}  // namespace cganrrt::core
