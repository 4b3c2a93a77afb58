#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::core {

// The paper's colours.
namespace colors {
inline constexpr Rgb kFree{255, 255, 255};
inline constexpr Rgb kObstacle{0, 0, 0};
inline constexpr Rgb kStart{255, 0, 0};
inline constexpr Rgb kGoal{0, 0, 255};
// A car's start and goal headings (draw_problem with yaws): neither an obstacle nor a disc colour.
inline constexpr Rgb kStartHeading{255, 160, 0};
inline constexpr Rgb kGoalHeading{0, 170, 255};
inline constexpr Rgb kPath{0, 255, 0};
inline constexpr Rgb kRegion{173, 255, 47};   // green-yellow: predicted region
inline constexpr Rgb kOptimal{186, 85, 211};  // medium orchid: optimal or planned path
inline constexpr Rgb kTree{190, 190, 190};
}  // namespace colors

using Segment = std::pair<Point2, Point2>;

RgbImage render_map(const OccupancyGrid& map);

// Drawing in map coordinates (pixel (x, y) covers [x, x+1] x [y, y+1]). `antialias` off gives
// hard, exactly reproducible strokes (used for datasets); on is for pictures.
void draw_disc(RgbImage& image, Point2 center, double radius, Rgb color);
void draw_polyline(RgbImage& image, const Path& path, Rgb color, int thickness,
                   bool antialias = false);
void draw_segments(RgbImage& image, const std::vector<Segment>& segments, Rgb color,
                   int thickness = 1, bool antialias = false);
// Paints `color` over every pixel whose weight is above `threshold`, blended by `alpha`.
void overlay_mask(RgbImage& image, const Grid<float>& weight, Rgb color, float threshold = 0.0f,
                  double alpha = 1.0);

// The start (red) and goal (blue) discs a dataset input and the generator's input carry.
void draw_problem(RgbImage& image, Point2 start, Point2 goal, double disc_radius);
// A car's problem: the same discs over heading strokes, a line 2 px wide from each disc's centre
// along its yaw (radians from +x toward +y) to `heading_length` px beyond the rim, in
// colors::kStartHeading and colors::kGoalHeading. The discs cover the strokes' inner part, so
// their centroids stay the centres, and a stroke paints no obstacle pixel, so the image still
// reads back as the same map.
void draw_problem(RgbImage& image, Point2 start, double start_yaw, Point2 goal, double goal_yaw,
                  double disc_radius, double heading_length);
// Start and goal read back from such an image: the centroids of its pure colors::kStart and
// colors::kGoal pixels (each pixel counted at its centre); empty where a colour is absent.
struct ProblemDiscs {
  std::optional<Point2> start;
  std::optional<Point2> goal;
};
ProblemDiscs problem_discs(const RgbImage& image);

// Text with its baseline starting at `origin` (Hershey simplex font, ~10 px tall per unit scale).
void draw_text(RgbImage& image, const std::string& text, Point2 origin, double scale, Rgb color);

// Side-by-side concatenation (same heights).
RgbImage hconcat(const RgbImage& left, const RgbImage& right);
// Images stacked top to bottom (same widths), e.g. rows of a picture grid.
RgbImage vstack(const std::vector<RgbImage>& rows);
// The image mirrored left-right (`x`) and/or upside down (`y`); its own inverse.
RgbImage mirrored(const RgbImage& image, bool x, bool y);
// The image mirrored about its main diagonal (pixel (x, y) moves to (y, x)); its own inverse.
RgbImage transposed(const RgbImage& image);

}  // namespace cganrrt::core
