#include "cganrrt/planner/tree_planner.hpp"

#include <algorithm>
#include <cmath>

#include "cganrrt/core/error.hpp"
#include "tree_loop.hpp"

namespace cganrrt::planner {

core::Path PlanResult::points() const {
  core::Path out;
  out.reserve(path.size());
  for (const Pose2& p : path) out.push_back(p.point());
  return out;
}

// The loop of one robot, behind one interface: TreePlanner is the same class for every space.
class TreePlanner::Loop {
 public:
  virtual ~Loop() = default;
  virtual PlanResult solve(const Problem& problem, Sampler& sampler, HeadingSampler& headings,
                           core::Rng& rng, const Termination& stop) = 0;
  virtual void seed(PlanResult path) = 0;
  virtual const Tree& tree() const = 0;
  virtual std::vector<core::Segment> tree_edges(double spacing) const = 0;
  virtual const CarSteering* steering() const = 0;
  virtual const ClearanceField* clearance() const = 0;
};

template <class Space, class Checker, class Nodes>
class TreePlanner::LoopOf final : public TreePlanner::Loop {
 public:
  LoopOf(const core::OccupancyGrid& map, Space space, Checker checker, const PlannerConfig& config)
      : loop_(map, std::move(space), std::move(checker), config) {}

  PlanResult solve(const Problem& problem, Sampler& sampler, HeadingSampler& headings,
                   core::Rng& rng, const Termination& stop) override {
    return loop_.solve(Space::state_of(problem.start), Space::state_of(problem.goal), sampler,
                       headings, rng, stop);
  }
  void seed(PlanResult path) override { loop_.seed(std::move(path)); }
  const Tree& tree() const override { return loop_.nodes().tree(); }
  std::vector<core::Segment> tree_edges(double spacing) const override {
    const Tree& tree = loop_.nodes().tree();
    std::vector<core::Segment> edges;
    edges.reserve(tree.size());
    for (NodeId v = 1; v < tree.size(); ++v) {
      const auto from = loop_.nodes().state(tree.parent(v));
      const auto edge = loop_.nodes().edge_to(v);
      const int pieces =
          Space::kExactBound ? 1 : std::max(1, static_cast<int>(std::ceil(edge.length / spacing)));
      core::Point2 a = Space::point(from);
      for (int k = 1; k <= pieces; ++k) {
        const core::Point2 b =
            Space::point(loop_.space().interpolate(from, edge, edge.length * k / pieces));
        edges.emplace_back(a, b);
        a = b;
      }
    }
    return edges;
  }
  const CarSteering* steering() const override {
    if constexpr (Space::kDimension == 2) {
      return nullptr;
    } else {
      return &loop_.space().steering();
    }
  }
  const ClearanceField* clearance() const override {
    if constexpr (Space::kDimension == 2) {
      return nullptr;
    } else {
      return &loop_.checker().footprint().clearance();
    }
  }

 private:
  detail::TreeLoop<Space, Checker, Nodes> loop_;
};

std::vector<core::TracePoint> trace_of(const PlanResult& result, TraceCount count) {
  std::vector<core::TracePoint> trace;
  const auto add = [&](const Milestone& m) {
    trace.push_back({m.time_s, m.length,
                     static_cast<double>(count == TraceCount::kNodes ? m.nodes : m.iteration)});
  };
  if (result.first_solution) add(*result.first_solution);
  for (const Milestone& m : result.improvements) add(m);
  return trace;
}

TreePlanner::TreePlanner(const core::OccupancyGrid& map, const PlannerConfig& config)
    : TreePlanner(map, Vehicle{}, config) {}

TreePlanner::TreePlanner(const core::OccupancyGrid& map, const Vehicle& vehicle,
                         const PlannerConfig& config,
                         std::shared_ptr<const ClearanceField> clearance)
    : vehicle_(vehicle), config_(config) {
  if (!vehicle.is_car()) {
    loop_ = std::make_unique<LoopOf<PointSpace, SegmentChecker, PointTree>>(
        map, PointSpace{}, SegmentChecker(map), config);
    return;
  }
  const CarSteering steering(vehicle.motion(), vehicle.turning_radius);
  loop_ = std::make_unique<LoopOf<CarSpace, CurveChecker, CarTree>>(
      map, CarSpace(steering),
      CurveChecker(steering,
                   FootprintChecker(clearance_of(map, std::move(clearance)), vehicle.robot_radius)),
      config);
}

TreePlanner::~TreePlanner() = default;

PlanResult TreePlanner::solve(const Problem& problem, Sampler& sampler, core::Rng& rng,
                              const Termination& stop, HeadingSampler* headings) {
  UniformHeading uniform;
  return loop_->solve(problem, sampler, headings != nullptr ? *headings : uniform, rng, stop);
}

void TreePlanner::seed(PlanResult path) { loop_->seed(std::move(path)); }

const Tree& TreePlanner::tree() const { return loop_->tree(); }

std::vector<core::Segment> TreePlanner::tree_edges(double spacing) const {
  return loop_->tree_edges(spacing);
}

const CarSteering& TreePlanner::steering() const {
  const CarSteering* s = loop_->steering();
  CGANRRT_CHECK(s != nullptr, "TreePlanner::steering: the point robot has no steering");
  return *s;
}

const ClearanceField& TreePlanner::clearance() const {
  const ClearanceField* c = loop_->clearance();
  CGANRRT_CHECK(c != nullptr, "TreePlanner::clearance: the point robot has no footprint");
  return *c;
}

}  // namespace cganrrt::planner
