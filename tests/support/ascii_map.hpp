#pragma once

#include <string>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::testing {

// A map drawn as text: '#' is an obstacle, anything else free. 'S' and 'G' mark the start and goal
// (at their pixel centres) when present.
struct AsciiMap {
  core::OccupancyGrid map;
  core::Point2 start{-1, -1};
  core::Point2 goal{-1, -1};
};

inline AsciiMap ascii_map(const std::vector<std::string>& rows) {
  CGANRRT_CHECK(!rows.empty(), "empty ascii map");
  AsciiMap out;
  out.map = core::OccupancyGrid(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < static_cast<int>(rows.size()); ++y) {
    CGANRRT_CHECK(rows[y].size() == rows[0].size(), "ragged ascii map row " << y);
    for (int x = 0; x < static_cast<int>(rows[y].size()); ++x) {
      const char c = rows[y][static_cast<std::size_t>(x)];
      if (c == '#') out.map.set_occupied(x, y, true);
      if (c == 'S') out.start = {x + 0.5, y + 0.5};
      if (c == 'G') out.goal = {x + 0.5, y + 0.5};
    }
  }
  out.map.update_clearance();
  return out;
}

// The named fixtures of the test suites.
inline AsciiMap fixture_empty() {
  return ascii_map({
      "S...............",
      "................",
      "................",
      "................",
      "................",
      "................",
      "................",
      "...............G",
  });
}
inline AsciiMap fixture_single_wall() {
  return ascii_map({
      "................",
      "........#.......",
      "........#.......",
      "..S.....#.....G.",
      "........#.......",
      "........#.......",
      "........#.......",
      "................",
  });
}
inline AsciiMap fixture_narrow_passage() {
  return ascii_map({
      "........#.......",
      "........#.......",
      "........#.......",
      "..S.....#.....G.",
      "........#.......",
      "................",
      "........#.......",
      "........#.......",
  });
}
inline AsciiMap fixture_bugtrap() {
  return ascii_map({
      "..................",
      "..######..........",
      "..#.....#.........",
      "..#..S..#.........",
      "..#.....#......G..",
      "..#...............",
      "..#######.........",
      "..................",
  });
}
inline AsciiMap fixture_enclosed_goal() {
  return ascii_map({
      "................",
      "..S.......#####.",
      "..........#...#.",
      "..........#.G.#.",
      "..........#...#.",
      "..........#####.",
      "................",
  });
}
inline AsciiMap fixture_start_in_obstacle() {
  AsciiMap m = ascii_map({
      "........",
      "..###...",
      "..###..G",
      "..###...",
  });
  m.start = {3.5, 2.5};
  return m;
}

}  // namespace cganrrt::testing
