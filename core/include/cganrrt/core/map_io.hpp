#pragma once

#include <string>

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
OccupancyGrid load_ros_map(const std::string& yaml_path);
struct RosMapInfo {
  std::string image;  // as written in the YAML (relative to the YAML's directory)
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};
// The two halves of load_ros_map: the checked YAML, and the occupancy of its decoded image.
RosMapInfo parse_ros_map_yaml(const std::string& text, const std::string& yaml_path);
OccupancyGrid ros_occupancy(const struct RgbImage& image, const RosMapInfo& info);

// MovingAI .map: "type octile", "height H", "width W", "map", then H rows; '.', 'G', 'S' are
// passable and '@', 'O', 'T', 'W' blocked. LF or CRLF line ends.
OccupancyGrid load_movingai_map(const std::string& path);
OccupancyGrid parse_movingai_map(const std::string& text, const std::string& source);

// Writes a map as a black/white PNG (obstacles black).
void save_map_png(const std::string& path, const OccupancyGrid& map);

}  // namespace cganrrt::core
