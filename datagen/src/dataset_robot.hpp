#pragma once

// What a dataset does differently for the point robot and for a car (not installed), behind one
// interface that the sample's steps call without asking which robot they serve: the settings each
// can use, the problem's robot and headings, a truth run's path, when a problem is drawn again,
// the pictures' start and goal, and the manifest's fields. dataset_robot() picks the
// implementation.
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <string_view>

#include "cganrrt/core/image.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/datagen/dataset.hpp"

namespace cganrrt::datagen::detail {

// Throws core::ConfigError for a config key and its message.
using ConfigFail = std::function<void(const std::string& key, const std::string& message)>;

class DatasetRobot {
 public:
  virtual ~DatasetRobot() = default;

  // Refuses settings this robot cannot use, through `fail`.
  virtual void validate(const DatagenConfig& config, const ConfigFail& fail) const = 0;
  // This map's robot; a car's start and goal headings are drawn into `problem`.
  virtual planner::Vehicle draw(const VehicleConfig& config, planner::Problem& problem,
                                core::Rng& rng) const = 0;
  // Whether the truth runs stop after `runs_made` runs of which none solved the problem (a car's
  // start or goal pose it cannot leave or reach: the problem is drawn again).
  virtual bool gives_up(int runs_made, bool any_solved) const = 0;
  // Whether a problem that got no truth is drawn again; the point robot keeps every problem.
  virtual bool redraws_without_truth() const = 0;
  // A solved truth run's path in pixels: the point robot's vertices, a car's curves at 1 px.
  virtual core::Path truth_path(const planner::TreePlanner& rrt,
                                const planner::PlanResult& result) const = 0;
  // What to change when no map of a family had a problem, after the settings every robot shares.
  virtual std::string_view redraw_hint() const = 0;
  // The start and goal in a sample's pictures: discs, and a car's heading strokes.
  virtual void draw_problem(core::RgbImage& image, const planner::Problem& problem,
                            const RenderConfig& render) const = 0;
  // The manifest line's fields of this robot alone.
  virtual void add_manifest_fields(const Sample& sample, nlohmann::json& line) const = 0;
};

// The robot of a dataset's config, and of one of its samples.
const DatasetRobot& dataset_robot(const VehicleConfig& config);
const DatasetRobot& dataset_robot(const planner::Vehicle& vehicle);

}  // namespace cganrrt::datagen::detail
