#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/rng.hpp"

namespace cganrrt::datagen {

// Map families. Each has its own parameters; sizes are in pixels.
enum class Family { kRectangles, kWalls, kMaze, kBugtraps, kBlobs, kRooms, kCaves };
constexpr std::array<std::pair<Family, std::string_view>, 7> enum_names(Family) {
  return {{{Family::kRectangles, "rectangles"},
           {Family::kWalls, "walls"},
           {Family::kMaze, "maze"},
           {Family::kBugtraps, "bugtraps"},
           {Family::kBlobs, "blobs"},
           {Family::kRooms, "rooms"},
           {Family::kCaves, "caves"}}};
}

// Axis-aligned rectangles of mixed sizes, placed uniformly (they may overlap).
struct RectanglesConfig {
  int count_min = 12;
  int count_max = 24;
  int side_min = 8;
  int side_max = 56;
  template <class A>
  void serialize(A& a) {
    a.visit("count_min", count_min, core::non_negative());
    a.visit("count_max", count_max, core::non_negative());
    a.visit("side_min", side_min, core::positive());
    a.visit("side_max", side_max, core::positive());
  }
};

// Straight walls across the whole map (vertical or horizontal), each with narrow gaps.
struct WallsConfig {
  int walls_min = 1;
  int walls_max = 3;
  int thickness = 6;
  int gaps_min = 1;
  int gaps_max = 2;
  int gap_min = 8;
  int gap_max = 18;
  template <class A>
  void serialize(A& a) {
    a.visit("walls_min", walls_min, core::positive());
    a.visit("walls_max", walls_max, core::positive());
    a.visit("thickness", thickness, core::positive());
    a.visit("gaps_min", gaps_min, core::positive());
    a.visit("gaps_max", gaps_max, core::positive());
    a.visit("gap_min", gap_min, core::positive());
    a.visit("gap_max", gap_max, core::positive());
  }
};

// A perfect maze on cells x cells rooms (random depth-first spanning tree) with walls of the given
// thickness on the room borders, plus a share of extra openings that make loops.
struct MazeConfig {
  int cells = 8;
  int wall = 4;
  double extra_openings = 0.1;
  template <class A>
  void serialize(A& a) {
    a.visit("cells", cells, core::between(2, 64));
    a.visit("wall", wall, core::positive());
    a.visit("extra_openings", extra_openings, core::between(0, 1));
  }
};

// U-shaped traps with one open side, in random orientations.
struct BugtrapsConfig {
  int count_min = 2;
  int count_max = 4;
  int side_min = 40;
  int side_max = 90;
  int thickness = 5;
  template <class A>
  void serialize(A& a) {
    a.visit("count_min", count_min, core::positive());
    a.visit("count_max", count_max, core::positive());
    a.visit("side_min", side_min, core::positive());
    a.visit("side_max", side_max, core::positive());
    a.visit("thickness", thickness, core::positive());
  }
};

// Irregular blobs: star-shaped regions whose radius varies smoothly with the angle.
struct BlobsConfig {
  int count_min = 10;
  int count_max = 22;
  int radius_min = 6;
  int radius_max = 22;
  double roughness = 0.35;  // relative amplitude of the radius variation
  template <class A>
  void serialize(A& a) {
    a.visit("count_min", count_min, core::positive());
    a.visit("count_max", count_max, core::positive());
    a.visit("radius_min", radius_min, core::positive());
    a.visit("radius_max", radius_max, core::positive());
    a.visit("roughness", roughness, core::between(0, 0.9));
  }
};

// Indoor floor plans: the map cut recursively across its longer side by walls (binary space
// partition) until every room is at most room_max a side, each wall with one door, so every room
// is reachable. Walls stay at least room_min from the room's ends.
struct RoomsConfig {
  int room_min = 32;
  int room_max = 96;
  int wall = 4;
  int door_min = 10;
  int door_max = 16;
  template <class A>
  void serialize(A& a) {
    a.visit("room_min", room_min, core::positive());
    a.visit("room_max", room_max, core::positive());
    a.visit("wall", wall, core::positive());
    a.visit("door_min", door_min, core::positive());
    a.visit("door_max", door_max, core::positive());
  }
};

// Natural caves (the look of game and outdoor terrain maps): cells of `cell` pixels filled at
// random with probability `fill`, then `steps` rounds of the cellular-automaton rule "a cell is
// rock when at least 5 of its 3x3 neighbourhood are" (cells beyond the map count as open).
struct CavesConfig {
  int cell = 4;
  double fill = 0.47;
  int steps = 5;
  template <class A>
  void serialize(A& a) {
    a.visit("cell", cell, core::positive());
    a.visit("fill", fill, core::between(0, 0.9));
    a.visit("steps", steps, core::between(0, 32));
  }
};

struct FamiliesConfig {
  RectanglesConfig rectangles;
  WallsConfig walls;
  MazeConfig maze;
  BugtrapsConfig bugtraps;
  BlobsConfig blobs;
  RoomsConfig rooms;
  CavesConfig caves;
  template <class A>
  void serialize(A& a) {
    a.visit("rectangles", rectangles);
    a.visit("walls", walls);
    a.visit("maze", maze);
    a.visit("bugtraps", bugtraps);
    a.visit("blobs", blobs);
    a.visit("rooms", rooms);
    a.visit("caves", caves);
  }
  // Throws core::ConfigError for settings no map can satisfy (min above max, a feature larger
  // than the map), naming the key.
  void validate(int map_size, const std::string& source) const;
};

core::OccupancyGrid generate_map(Family family, const FamiliesConfig& config, int size,
                                 core::Rng& rng);

}  // namespace cganrrt::datagen
