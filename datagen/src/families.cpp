#include "cganrrt/datagen/families.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "cganrrt/core/error.hpp"

namespace cganrrt::datagen {
namespace {

constexpr double kPi = 3.14159265358979323846;

int uniform_int(core::Rng& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi - lo + 1)));
}

core::OccupancyGrid rectangles(const RectanglesConfig& c, int size, core::Rng& rng) {
  core::OccupancyGrid map(size, size);
  const int count = uniform_int(rng, c.count_min, c.count_max);
  for (int i = 0; i < count; ++i) {
    const int w = uniform_int(rng, c.side_min, c.side_max);
    const int h = uniform_int(rng, c.side_min, c.side_max);
    const int x = uniform_int(rng, -w / 2, size - w / 2);
    const int y = uniform_int(rng, -h / 2, size - h / 2);
    map.fill_rect(x, y, x + w, y + h, true);
  }
  return map;
}

core::OccupancyGrid walls(const WallsConfig& c, int size, core::Rng& rng) {
  core::OccupancyGrid map(size, size);
  const int count = uniform_int(rng, c.walls_min, c.walls_max);
  // Walls of one map share an orientation and are spread out, so the map stays connected.
  const bool vertical = rng.below(2) == 0;
  for (int i = 0; i < count; ++i) {
    const int band = size / count;
    const int lo = i * band + band / 4;
    const int hi = std::max(lo, (i + 1) * band - band / 4 - c.thickness);
    const int at = uniform_int(rng, lo, hi);
    if (vertical) {
      map.fill_rect(at, 0, at + c.thickness, size, true);
    } else {
      map.fill_rect(0, at, size, at + c.thickness, true);
    }
    const int gaps = uniform_int(rng, c.gaps_min, c.gaps_max);
    for (int g = 0; g < gaps; ++g) {
      const int width = uniform_int(rng, c.gap_min, c.gap_max);
      const int start = uniform_int(rng, 0, size - width);
      if (vertical) {
        map.fill_rect(at, start, at + c.thickness, start + width, false);
      } else {
        map.fill_rect(start, at, start + width, at + c.thickness, false);
      }
    }
  }
  return map;
}

core::OccupancyGrid maze(const MazeConfig& c, int size, core::Rng& rng) {
  core::OccupancyGrid map(size, size);
  const int n = c.cells;
  const double room = static_cast<double>(size) / n;
  // open_right[r][k]: passage between room (k, r) and (k + 1, r); open_down likewise.
  std::vector<std::uint8_t> open_right(static_cast<std::size_t>(n * n), 0);
  std::vector<std::uint8_t> open_down(static_cast<std::size_t>(n * n), 0);
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(n * n), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int cell = stack.back();
    const int cx = cell % n;
    const int cy = cell / n;
    int options[4];
    int count = 0;
    if (cx > 0 && !seen[cell - 1]) options[count++] = cell - 1;
    if (cx + 1 < n && !seen[cell + 1]) options[count++] = cell + 1;
    if (cy > 0 && !seen[cell - n]) options[count++] = cell - n;
    if (cy + 1 < n && !seen[cell + n]) options[count++] = cell + n;
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int next = options[rng.below(static_cast<std::uint64_t>(count))];
    if (next == cell + 1) open_right[cell] = 1;
    if (next == cell - 1) open_right[next] = 1;
    if (next == cell + n) open_down[cell] = 1;
    if (next == cell - n) open_down[next] = 1;
    seen[next] = 1;
    stack.push_back(next);
  }
  for (int i = 0; i < n * n; ++i) {
    if (rng.uniform() < c.extra_openings) open_right[i] = 1;
    if (rng.uniform() < c.extra_openings) open_down[i] = 1;
  }
  const auto line = [&](int k) { return static_cast<int>(std::lround(k * room)); };
  const int half = c.wall / 2;
  for (int cy = 0; cy < n; ++cy) {
    for (int cx = 0; cx < n; ++cx) {
      const int cell = cy * n + cx;
      if (cx + 1 < n && !open_right[cell]) {
        const int x = line(cx + 1);
        map.fill_rect(x - half, line(cy) - half, x - half + c.wall, line(cy + 1) - half + c.wall,
                      true);
      }
      if (cy + 1 < n && !open_down[cell]) {
        const int y = line(cy + 1);
        map.fill_rect(line(cx) - half, y - half, line(cx + 1) - half + c.wall, y - half + c.wall,
                      true);
      }
    }
  }
  return map;
}

core::OccupancyGrid bugtraps(const BugtrapsConfig& c, int size, core::Rng& rng) {
  core::OccupancyGrid map(size, size);
  const int count = uniform_int(rng, c.count_min, c.count_max);
  const int t = c.thickness;
  for (int i = 0; i < count; ++i) {
    const int s = uniform_int(rng, c.side_min, c.side_max);
    const int x = uniform_int(rng, 0, size - s);
    const int y = uniform_int(rng, 0, size - s);
    const int open = static_cast<int>(rng.below(4));  // 0 left, 1 right, 2 top, 3 bottom
    if (open != 0) map.fill_rect(x, y, x + t, y + s, true);
    if (open != 1) map.fill_rect(x + s - t, y, x + s, y + s, true);
    if (open != 2) map.fill_rect(x, y, x + s, y + t, true);
    if (open != 3) map.fill_rect(x, y + s - t, x + s, y + s, true);
  }
  return map;
}

core::OccupancyGrid blobs(const BlobsConfig& c, int size, core::Rng& rng) {
  core::OccupancyGrid map(size, size);
  const int count = uniform_int(rng, c.count_min, c.count_max);
  constexpr int kHarmonics = 4;
  for (int i = 0; i < count; ++i) {
    const double r = uniform_int(rng, c.radius_min, c.radius_max);
    const double cx = rng.uniform(0, size);
    const double cy = rng.uniform(0, size);
    double amp[kHarmonics];
    double phase[kHarmonics];
    for (int k = 0; k < kHarmonics; ++k) {
      amp[k] = rng.uniform(0, c.roughness / kHarmonics * 2);
      phase[k] = rng.uniform(0, 2 * kPi);
    }
    const double r_max = r * (1 + 2 * c.roughness);
    const int x0 = std::max(0, static_cast<int>(cx - r_max));
    const int x1 = std::min(size - 1, static_cast<int>(cx + r_max));
    const int y0 = std::max(0, static_cast<int>(cy - r_max));
    const int y1 = std::min(size - 1, static_cast<int>(cy + r_max));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double dx = x + 0.5 - cx;
        const double dy = y + 0.5 - cy;
        const double angle = std::atan2(dy, dx);
        double radius = r;
        for (int k = 0; k < kHarmonics; ++k) {
          radius += r * amp[k] * std::sin((k + 2) * angle + phase[k]);
        }
        if (dx * dx + dy * dy <= radius * radius) map.set_occupied(x, y, true);
      }
    }
  }
  return map;
}

core::OccupancyGrid rooms(const RoomsConfig& c, int size, core::Rng& rng) {
  core::OccupancyGrid map(size, size);
  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> open{{0, 0, size, size}};
  while (!open.empty()) {
    const Box b = open.back();
    open.pop_back();
    const bool across_x = b.x1 - b.x0 >= b.y1 - b.y0;  // the wall cuts the longer side
    const int lo = across_x ? b.x0 : b.y0;
    const int hi = across_x ? b.x1 : b.y1;
    if (hi - lo <= c.room_max) continue;  // a room
    const int at = uniform_int(rng, lo + c.room_min, hi - c.room_min - c.wall);
    const int span_lo = across_x ? b.y0 : b.x0;
    const int span_hi = across_x ? b.y1 : b.x1;
    const int door = std::min(uniform_int(rng, c.door_min, c.door_max), span_hi - span_lo);
    const int d = uniform_int(rng, span_lo, span_hi - door);
    if (across_x) {
      map.fill_rect(at, b.y0, at + c.wall, b.y1, true);
      map.fill_rect(at, d, at + c.wall, d + door, false);
      open.push_back({b.x0, b.y0, at, b.y1});
      open.push_back({at + c.wall, b.y0, b.x1, b.y1});
    } else {
      map.fill_rect(b.x0, at, b.x1, at + c.wall, true);
      map.fill_rect(d, at, d + door, at + c.wall, false);
      open.push_back({b.x0, b.y0, b.x1, at});
      open.push_back({b.x0, at + c.wall, b.x1, b.y1});
    }
  }
  return map;
}

core::OccupancyGrid caves(const CavesConfig& c, int size, core::Rng& rng) {
  const int n = (size + c.cell - 1) / c.cell;
  std::vector<std::uint8_t> rock(static_cast<std::size_t>(n) * n);
  for (auto& r : rock) r = rng.uniform() < c.fill ? 1 : 0;
  std::vector<std::uint8_t> next(rock.size());
  for (int step = 0; step < c.steps; ++step) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        int count = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = x + dx;
            const int v = y + dy;
            if (u >= 0 && v >= 0 && u < n && v < n) {
              count += rock[static_cast<std::size_t>(v) * n + u];
            }
          }
        }
        next[static_cast<std::size_t>(y) * n + x] = count >= 5 ? 1 : 0;
      }
    }
    rock.swap(next);
  }
  core::OccupancyGrid map(size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      if (rock[static_cast<std::size_t>(y / c.cell) * n + x / c.cell]) {
        map.set_occupied(x, y, true);
      }
    }
  }
  return map;
}

void require(bool ok, const std::string& source, const std::string& key,
             const std::string& message) {
  if (!ok) throw core::ConfigError(source + ": families." + key + ": " + message);
}

}  // namespace

void FamiliesConfig::validate(int size, const std::string& source) const {
  require(rectangles.count_min <= rectangles.count_max, source, "rectangles.count_min",
          "must not exceed count_max");
  require(rectangles.side_min <= rectangles.side_max && rectangles.side_max <= size, source,
          "rectangles.side_max", "expected side_min <= side_max <= map size");
  require(walls.walls_min <= walls.walls_max && walls.walls_max * (walls.thickness + 4) <= size,
          source, "walls.walls_max", "expected walls_min <= walls_max and room for every wall");
  require(walls.gaps_min <= walls.gaps_max, source, "walls.gaps_min", "must not exceed gaps_max");
  require(walls.gap_min <= walls.gap_max && walls.gap_max <= size, source, "walls.gap_max",
          "expected gap_min <= gap_max <= map size");
  require(maze.wall * 2 < size / maze.cells, source, "maze.wall",
          "walls leave no corridor: need wall < map size / cells / 2");
  require(bugtraps.count_min <= bugtraps.count_max, source, "bugtraps.count_min",
          "must not exceed count_max");
  require(bugtraps.side_min <= bugtraps.side_max && bugtraps.side_max <= size &&
              bugtraps.thickness * 3 <= bugtraps.side_min,
          source, "bugtraps.side_min",
          "expected 3 * thickness <= side_min <= side_max <= map size");
  require(blobs.count_min <= blobs.count_max, source, "blobs.count_min",
          "must not exceed count_max");
  require(blobs.radius_min <= blobs.radius_max && blobs.radius_max * 2 <= size, source,
          "blobs.radius_max", "expected radius_min <= radius_max <= map size / 2");
  require(2 * rooms.room_min + rooms.wall <= rooms.room_max, source, "rooms.room_max",
          "expected 2 * room_min + wall <= room_max (a room too large must be cut in two)");
  require(rooms.door_min <= rooms.door_max && rooms.door_max <= rooms.room_min, source,
          "rooms.door_max", "expected door_min <= door_max <= room_min");
  require(caves.cell <= size / 8, source, "caves.cell", "expected cell <= map size / 8");
}

namespace {
core::OccupancyGrid draw_family(Family family, const FamiliesConfig& config, int size,
                                core::Rng& rng) {
  switch (family) {
    case Family::kRectangles:
      return rectangles(config.rectangles, size, rng);
    case Family::kWalls:
      return walls(config.walls, size, rng);
    case Family::kMaze:
      return maze(config.maze, size, rng);
    case Family::kBugtraps:
      return bugtraps(config.bugtraps, size, rng);
    case Family::kBlobs:
      return blobs(config.blobs, size, rng);
    case Family::kRooms:
      return rooms(config.rooms, size, rng);
    case Family::kCaves:
      return caves(config.caves, size, rng);
  }
  throw core::Error("unknown map family");
}
}  // namespace

core::OccupancyGrid generate_map(Family family, const FamiliesConfig& config, int size,
                                 core::Rng& rng) {
  core::OccupancyGrid map = draw_family(family, config, size, rng);
  map.update_clearance();
  return map;
}

}  // namespace cganrrt::datagen
