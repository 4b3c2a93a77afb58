#include "cganrrt/core/map_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/render.hpp"

namespace cganrrt::core {
namespace fs = std::filesystem;

namespace {
std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
}  // namespace

MapFormat detect_map_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".yaml" || ext == ".yml") return MapFormat::kRos;
  if (ext == ".map") return MapFormat::kMovingAi;
  return MapFormat::kImage;
}

OccupancyGrid load_map(const std::string& path) {
  switch (detect_map_format(path)) {
    case MapFormat::kRos:
      return load_ros_map(path);
    case MapFormat::kMovingAi:
      return load_movingai_map(path);
    case MapFormat::kImage:
      break;
  }
  return load_image_map(path);
}

OccupancyGrid occupancy_from_image(const RgbImage& image) {
  OccupancyGrid map(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      if (c.r < 128 && c.g < 128 && c.b < 128) map.set_occupied(x, y, true);
    }
  }
  map.update_clearance();
  return map;
}

OccupancyGrid load_image_map(const std::string& path) {
  return occupancy_from_image(load_rgb_image(path));
}

RosMapInfo parse_ros_map_yaml(const std::string& text, const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": line " + std::to_string(e.mark.line + 1) +
                     ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(yaml_path + ": expected a ROS map_server YAML mapping");
  const std::vector<std::string> known{"image",           "resolution",  "origin", "negate",
                                       "occupied_thresh", "free_thresh", "mode"};
  for (const auto& item : root) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : std::string("?");
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw InputError(yaml_path + ": " + key + ": " + unknown_key_message(key, known));
    }
  }
  const auto scalar = [&](const char* key, double fallback) {
    const YAML::Node n = root[key];
    if (!n.IsDefined()) return fallback;
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(yaml_path + ": " + key + ": expected a number, got '" +
                       (n.IsScalar() ? n.Scalar() : std::string("a list or mapping")) + "'");
    }
  };
  if (!root["image"].IsDefined() || !root["image"].IsScalar()) {
    throw InputError(yaml_path + ": image: missing; a ROS map YAML names its image file");
  }
  RosMapInfo info;
  info.image = root["image"].Scalar();
  const double negate = scalar("negate", 0.0);
  info.occupied_thresh = scalar("occupied_thresh", 0.65);
  info.free_thresh = scalar("free_thresh", 0.196);
  if (root["resolution"].IsDefined()) {
    const double r = scalar("resolution", 0.0);
    if (!(std::isfinite(r) && r > 0)) {
      throw InputError(yaml_path +
                       ": resolution: expected a finite number > 0 (metres per pixel), got " +
                       root["resolution"].Scalar());
    }
    info.resolution = r;
  }
  if (const YAML::Node origin = root["origin"]; origin.IsDefined()) {
    std::array<double, 3> o{};
    bool ok = origin.IsSequence() && origin.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      try {
        o[i] = origin[i].as<double>();
        ok = std::isfinite(o[i]);
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) {
      throw InputError(yaml_path +
                       ": origin: expected [x, y, yaw], exactly three finite numbers (the pose of "
                       "the image's lower-left corner), got " +
                       YAML::Dump(origin));
    }
    info.origin = o;
  }
  if (!(info.occupied_thresh >= 0 && info.occupied_thresh <= 1) ||
      !(info.free_thresh >= 0 && info.free_thresh <= 1) ||
      info.free_thresh > info.occupied_thresh) {
    throw InputError(yaml_path + ": expected 0 <= free_thresh <= occupied_thresh <= 1, got " +
                     std::to_string(info.free_thresh) + " and " +
                     std::to_string(info.occupied_thresh));
  }
  if (negate != 0 && negate != 1) {
    throw InputError(yaml_path + ": negate: expected 0 or 1, got " + std::to_string(negate));
  }
  info.negate = negate != 0;
  if (const YAML::Node mode = root["mode"]; mode.IsDefined()) {
    const std::string m = mode.IsScalar() ? mode.Scalar() : std::string("a list or mapping");
    if (m == "raw") {
      throw InputError(yaml_path +
                       ": mode: 'raw' is not supported (raw takes pixel values as occupancy "
                       "without thresholds); use trinary or scale (unknown cells are obstacles)");
    }
    if (m != "trinary" && m != "scale") {
      throw InputError(yaml_path + ": mode: '" + m +
                       "' is not a map_server mode; use trinary or scale (unknown cells are "
                       "obstacles)");
    }
  }
  return info;
}

OccupancyGrid ros_occupancy(const RgbImage& image, const RosMapInfo& info) {
  OccupancyGrid map(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.at(x, y);
      const double v = (c.r + c.g + c.b) / 3.0;
      const double p = info.negate ? v / 255.0 : (255.0 - v) / 255.0;
      if (!(p < info.free_thresh)) map.set_occupied(x, y, true);  // occupied or unknown
    }
  }
  map.update_clearance();
  return map;
}

Point2 WorldFrame::to_world(Point2 pixel) const {
  const double lx = pixel.x * resolution;
  const double ly = (height_px - pixel.y) * resolution;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {origin_x + c * lx - s * ly, origin_y + s * lx + c * ly};
}

Point2 WorldFrame::to_pixel(Point2 world) const {
  const double dx = world.x - origin_x;
  const double dy = world.y - origin_y;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double lx = c * dx + s * dy;
  const double ly = -s * dx + c * dy;
  return {lx / resolution, height_px - ly / resolution};
}

WorldFrame load_world_frame(const std::string& map_path, int height_px) {
  if (detect_map_format(map_path) != MapFormat::kRos) {
    throw InputError("--frame world: " + map_path +
                     " is not a ROS map_server YAML (.yaml); world coordinates need its "
                     "resolution and origin (use --frame pixel)");
  }
  const RosMapInfo info = parse_ros_map_yaml(read_file(map_path), map_path);
  if (!info.resolution || !info.origin) {
    throw InputError("--frame world: " + map_path + " has no " +
                     std::string(!info.resolution ? "resolution" : "origin") +
                     "; world coordinates need both");
  }
  WorldFrame f;
  f.resolution = *info.resolution;
  f.origin_x = (*info.origin)[0];
  f.origin_y = (*info.origin)[1];
  f.yaw = (*info.origin)[2];
  f.height_px = height_px;
  return f;
}

OccupancyGrid load_ros_map(const std::string& yaml_path) {
  const RosMapInfo info = parse_ros_map_yaml(read_file(yaml_path), yaml_path);
  fs::path image_path = info.image;
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  return ros_occupancy(load_rgb_image(image_path.string()), info);
}

OccupancyGrid parse_movingai_map(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  const auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  const auto fail = [&](const std::string& why) -> void {
    throw InputError(source + ": line " + std::to_string(line_no) + ": " + why);
  };
  long width = -1;
  long height = -1;
  bool saw_type = false;
  for (;;) {
    if (!next_line()) fail("ended before the 'map' line (expected a MovingAI .map header)");
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key.empty()) continue;
    if (key == "map") break;
    if (key == "type") {
      std::string type;
      words >> type;
      if (type != "octile") fail("type '" + type + "' is not supported (expected octile)");
      saw_type = true;
    } else if (key == "height" || key == "width") {
      long v = -1;
      if (!(words >> v) || v <= 0 || v > 8192) {
        fail(key + ": expected a size between 1 and 8192");
      }
      (key == "height" ? height : width) = v;
    } else {
      fail("unexpected header line '" + line + "' (expected type, height, width, map)");
    }
  }
  if (!saw_type) fail("missing 'type octile' header line");
  if (width <= 0 || height <= 0) fail("missing width or height header line");
  OccupancyGrid map(static_cast<int>(width), static_cast<int>(height));
  for (int y = 0; y < height; ++y) {
    if (!next_line()) {
      fail("expected " + std::to_string(height) + " map rows, found " + std::to_string(y));
    }
    if (static_cast<long>(line.size()) != width) {
      fail("row " + std::to_string(y) + " has " + std::to_string(line.size()) +
           " characters, expected " + std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      const char c = line[static_cast<std::size_t>(x)];
      switch (c) {
        case '.':
        case 'G':
        case 'S':
          break;
        case '@':
        case 'O':
        case 'T':
        case 'W':
          map.set_occupied(x, y, true);
          break;
        default:
          fail("column " + std::to_string(x + 1) + ": unknown terrain character '" +
               std::string(1, c) + "' (expected . G S @ O T W)");
      }
    }
  }
  map.update_clearance();
  return map;
}

OccupancyGrid load_movingai_map(const std::string& path) {
  return parse_movingai_map(read_file(path), path);
}

void save_map_png(const std::string& path, const OccupancyGrid& map) {
  save_png(path, render_map(map));
}

}  // namespace cganrrt::core
