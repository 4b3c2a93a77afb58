#pragma once

#include <string>
#include <vector>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

// Clearance channel: distances are capped at this many model pixels.
inline constexpr float kClearanceCapPx = 32.0f;

// The channels a generator sees beside its RGB input, in this order, for the switches of `config`
// that are on (the experiment d), each W x H in [-1, 1] and a function of the RGB input
// alone, so that planners keep handing the model an RGB image:
// - input_start_goal: the Euclidean distance of each pixel centre to the start, then to the goal
//   (the disc centres, gan::disc_centres), over the image diagonal, as 2 d / diagonal - 1;
// - input_clearance: the Euclidean distance to the nearest obstacle pixel (-1 on obstacles),
//   capped at kClearanceCapPx, as 2 min(d, cap) / cap - 1;
// - input_coords: x and y of each pixel centre, as 2 (x + 0.5) / W - 1 and 2 (y + 0.5) / H - 1;
// - input_route_fields: the grid distance (core::grid_distances) from the start's pixel, then
//   from the goal's, over the free space with every obstacle grown by `footprint_radius` model
//   pixels (a car's disc; 0 for the point robot), divided by the start-goal distance L there and
//   capped at 2, as min(d / L, 2) - 1: -1 at its own end, 0 at the other, a pixel on a shortest
//   route has d_start + d_goal = L. Where the footprint closes every way (a grown obstacle covers
//   an end), the fields are those of the ungrown map; where no way joins the ends at all, +1
//   everywhere.
// Throws core::InputError naming `source` when start and goal channels are on and a disc is
// missing.
std::vector<core::Grid<float>> extra_input_channels(const core::RgbImage& input,
                                                    const ModelConfig& config,
                                                    const std::string& source,
                                                    double footprint_radius = 0.0);

// A car model's constant planes (model.planes()), W x H each: the turning radius mapped from the
// model's [turning_radius_min, turning_radius_max] to [-1, 1] (0 for a range of one radius), then
// the motion, -1 for Dubins (forward only) and +1 for Reeds-Shepp; with model.heading_planes
// then cos and sin of the start's yaw and of the goal's. Calls check_vehicle first.
std::vector<core::Grid<float>> vehicle_planes(const VehicleInputs& model,
                                              const VehicleCondition& car, int width, int height,
                                              const std::string& source);

// `car` for the input mirrored left-right (x), upside down (y), then transposed, in that order
// (core::mirrored, core::transposed): its yaws turned as the heading strokes are.
VehicleCondition mirrored(VehicleCondition car, bool x, bool y, bool transpose);

// Throws core::InputError naming `source`, the car asked for and the cars the model serves
// when the model is not a car model, the car is outside its motions or radius range, or its
// footprint is wider than the training paths' (a region drawn for a thinner car can lead
// through gaps a wider one cannot pass; a thinner car is served).
void check_vehicle(const VehicleInputs& model, const VehicleCondition& car,
                   const std::string& source);

}  // namespace cganrrt::gan
