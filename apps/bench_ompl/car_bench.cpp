#include "car_bench.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/corridor.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "cganrrt/ompl_adaptor/car_space.hpp"
#include "cganrrt/ompl_adaptor/ompl_adaptor.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/path_check.hpp"
#include "cganrrt/planner/run_record.hpp"
#include "cganrrt/planner/sampler.hpp"

namespace cganrrt::bench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using planner::Pose2;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 6.0;                // the paper's step: our extension, OMPL's range
constexpr double kGoalBias = 0.05;           // OMPL's default, for every row
constexpr double kValidationSpacing = 0.05;  // px of arc between the checked poses of our paths
// The paper preset's families: three seen in training, two unseen.
const std::vector<datagen::Family> kFamilies{datagen::Family::kRectangles, datagen::Family::kWalls,
                                             datagen::Family::kMaze, datagen::Family::kBugtraps,
                                             datagen::Family::kBlobs};

struct CarProblem {
  std::string family;
  int index = 0;
  core::OccupancyGrid map;
  Pose2 start;
  Pose2 goal;
  double lower_bound_2d = 0;  // the point robot's exact optimum
};

// One run: every solution it reported.
struct Run {
  std::string planner;
  std::size_t problem = 0;  // its index in the radius's problems
  int seed = 0;
  std::vector<core::TracePoint> trace;  // seconds, cost, nodes (ours) or iterations (OMPL's)
  std::size_t iterations = 0;           // a tree planner's; 0 for a search
  double guidance_s = 0;                // the region's time, in every time of the trace
  double iterations_per_s = 0;
  double expansions = 0;      // a search's; 0 for none
  std::optional<bool> valid;  // ours: the final path passed planner::check_car_path
  double best() const { return trace.empty() ? kInf : trace.back().cost; }
};

std::vector<CarProblem> make_problems(const CarBenchOptions& o, const planner::Vehicle& vehicle) {
  std::vector<CarProblem> out;
  for (const datagen::Family family : kFamilies) {
    core::Rng rng = core::Rng::for_stream(o.seed, static_cast<std::uint64_t>(family));
    for (int i = 0; i < o.problems; ++i) {
      for (int attempt = 0;; ++attempt) {
        CGANRRT_CHECK(attempt < 50,
                      "no car problem found on " << core::enum_name(family) << " maps in 50 maps");
        CarProblem p;
        p.family = std::string(core::enum_name(family));
        p.index = i;
        p.map = datagen::generate_map(family, datagen::FamiliesConfig{}, o.map_size, rng);
        const planner::FootprintChecker checker(p.map, vehicle.robot_radius);
        const auto pose = [&] {
          for (int k = 0; k < 2000; ++k) {
            const Pose2 q{o.map_size * rng.uniform(), o.map_size * rng.uniform(),
                          (2 * rng.uniform() - 1) * kPi};
            if (checker.margin(q.point()) > 1.0) return q;
          }
          return Pose2{-1, -1, 0};
        };
        p.start = pose();
        p.goal = pose();
        if (p.start.x < 0 || p.goal.x < 0) continue;
        if (core::distance(p.start.point(), p.goal.point()) < o.map_size / 2.0) continue;
        const planner::OptimalPath opt =
            planner::shortest_path(p.map, p.start.point(), p.goal.point());
        if (!opt.exists || opt.over_budget) continue;
        p.lower_bound_2d = opt.length;
        out.push_back(std::move(p));
        break;
      }
    }
  }
  return out;
}

// Ours, through the guided planner: uniform, informed, or the 2-D corridor as its region.
Run run_ours(const CarProblem& p, const planner::Vehicle& vehicle, guided::PlannerKind kind,
             int seed, double seconds, const planner::SearchConfig& search = {}) {
  guided::GuidedConfig config = guided::guided_config(kind);
  config.vehicle = vehicle;
  config.search_config = search;
  config.planner.step_size = kStep;
  config.sampling.goal_bias = kGoalBias;
  guided::CorridorSource corridor;
  guided::CorridorSe2Options se2;
  se2.vehicle = vehicle;
  guided::CorridorSe2Source corridor_se2(se2);
  const guided::GuidanceKind guidance = guided::spec_of(kind).guidance;
  guided::RegionSource* source = nullptr;
  if (guidance == guided::GuidanceKind::kCorridor) source = &corridor;
  if (guidance == guided::GuidanceKind::kCorridorSe2) source = &corridor_se2;
  guided::GuidedPlanner gp(config, source);
  core::Rng rng = core::Rng::for_stream(static_cast<std::uint64_t>(seed), p.index * 131 + 7);
  const planner::Problem problem{p.start, p.goal};
  const guided::GuidedRun r =
      gp.plan(p.map, problem, planner::iterations(std::size_t{1} << 40), seconds, rng);
  Run run;
  run.trace = planner::trace_of(r.result, planner::TraceCount::kNodes);
  run.guidance_s = r.region ? r.region->guidance_s : 0.0;
  if (config.search != guided::SearchStage::kOnly) {
    run.iterations = r.result.iterations;
    run.iterations_per_s =
        static_cast<double>(r.result.iterations) / std::max(1e-9, r.result.time_s);
  }
  if (r.result.search) run.expansions = static_cast<double>(r.result.search->expansions);
  if (r.result.status == planner::PlanStatus::kSolved) {
    // The path as a user would check it before driving it, independently of the planner.
    const planner::CarSteering steering(vehicle.motion(), vehicle.turning_radius);
    const std::string why = planner::check_car_path(
        planner::dense_path(steering, r.result, kValidationSpacing), planner::ClearanceField(p.map),
        vehicle, p.start, p.goal, kValidationSpacing + 1e-9);
    run.valid = why.empty();
    if (!why.empty()) spdlog::warn("{} {}: an invalid path: {}", p.family, p.index, why);
  }
  return run;
}

// The reference search (planner::reference_search) within `seconds`: its best path's length,
// +inf without one.
double fine_search(const CarProblem& p, const planner::Vehicle& vehicle, double seconds) {
  planner::HybridAStar search(p.map, vehicle, planner::reference_search(vehicle));
  const planner::PlanResult r = search.solve(p.start, p.goal, planner::seconds(seconds));
  return r.status == planner::PlanStatus::kSolved ? r.length : kInf;
}

// nav2 Smac's reverse penalty (its default reverse_penalty, 2.0), for the row that shows what
// penalties cost in length.
planner::SearchConfig smac_penalties(planner::SearchConfig c) {
  c.reverse_penalty = 2.0;
  return c;
}

enum class OmplRow { kRrtStar, kBitStar };

// A region for OMPL's samplers (RegionObjective): shaped as our planner of `kind` shapes its own,
// with its headings; its time, the headings' included, counts in the run. `weight` has no mass
// when the region came out empty: the run is then OMPL's own.
struct OmplGuidance {
  guided::Region region;
  std::shared_ptr<planner::HeadingSampler> headings;
  bool has_mass = false;
};

OmplGuidance ompl_guidance(const CarProblem& p, const planner::Vehicle& vehicle,
                           guided::PlannerKind kind, guided::RegionSource& source, double share) {
  guided::GuidedConfig config = guided::guided_config(kind, share);
  config.vehicle = vehicle;
  guided::GuidedPlanner shaper(config, &source);
  const planner::Problem problem{p.start, p.goal};
  OmplGuidance g;
  g.region = shaper.region(p.map, problem);
  g.has_mass = planner::HeatmapSampler::has_mass(g.region.weight);
  if (g.has_mass) g.headings = shaper.headings(p.map, problem, g.region);
  return g;
}

// OMPL seeds its generator once per process (run_car_bench), so its runs are not repeatable one by
// one and take no seed. With `guidance`, the objective hands out region samplers and the run's
// times include the region's.
Run run_ompl(const CarProblem& p, const planner::Vehicle& vehicle, OmplRow row, double seconds,
             const OmplGuidance* guidance = nullptr, double share = 0.5) {
  const bool guided = guidance != nullptr && guidance->has_mass;
  const double guidance_s = guidance != nullptr ? guidance->region.guidance_s : 0.0;
  // OMPL's rows check the same footprint with a field of their own, as ours build one.
  const ob::SpaceInformationPtr si = ompl_adaptor::make_car_space_information(p.map, vehicle);
  const ob::StateSpacePtr space = si->getStateSpace();
  ob::ScopedState<> start(space);
  ob::ScopedState<> goal(space);
  ompl_adaptor::set_pose(start.get(), p.start);
  ompl_adaptor::set_pose(goal.get(), p.goal);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  // A goal reached to a thousandth of a pixel of curve: the exact goal pose, as ours.
  pdef->setStartAndGoalStates(start, goal, 1e-3);
  std::shared_ptr<ob::PathLengthOptimizationObjective> objective;
  if (guided) {
    objective = std::make_shared<ompl_adaptor::RegionObjective>(si, guidance->region.weight, share,
                                                                guidance->headings);
  } else {
    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  }
  objective->setCostThreshold(ob::Cost(0.0));  // never satisfied: run the whole budget
  pdef->setOptimizationObjective(objective);

  Run run;
  run.guidance_s = guidance_s;
  using Clock = std::chrono::steady_clock;
  Clock::time_point t0;
  og::RRTstar* rrt_star = nullptr;
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost&) {
        // The path's own length, start to the exact goal (states come goal side first).
        std::vector<const ob::State*> chain(states.rbegin(), states.rend());
        chain.insert(chain.begin(), start.get());
        chain.push_back(goal.get());
        double cost = 0;
        for (std::size_t i = 1; i < chain.size(); ++i)
          cost += space->distance(chain[i - 1], chain[i]);
        const double t = guidance_s + std::chrono::duration<double>(Clock::now() - t0).count();
        const double iterations = rrt_star != nullptr ? rrt_star->numIterations() : 0;
        if (run.trace.empty() || cost < run.trace.back().cost)
          run.trace.push_back({t, cost, iterations});
      });
  std::shared_ptr<ob::Planner> planner;
  if (row == OmplRow::kRrtStar) {
    auto r = std::make_shared<og::RRTstar>(si);
    r->setRange(kStep);
    r->setGoalBias(kGoalBias);
    rrt_star = r.get();
    planner = r;
  } else {
    planner = std::make_shared<og::BITstar>(si);
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  t0 = Clock::now();
  planner->solve(ob::timedPlannerTerminationCondition(std::max(1e-3, seconds - guidance_s)));
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  if (rrt_star != nullptr) {
    run.iterations = rrt_star->numIterations();
    run.iterations_per_s = static_cast<double>(run.iterations) / elapsed;
  }
  return run;
}

std::string fmt(double v, const char* f) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

int run_car_bench(const CarBenchOptions& o) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(static_cast<std::uint32_t>(o.seed));
  if (!o.json.empty()) core::check_writable(o.json);
  if (!o.records.empty()) core::check_writable(o.records);
  const std::vector<std::string> rows{"cganrrt RRT*",
                                      "cganrrt informed RRT*",
                                      "cganrrt corridor-RRT* (2-D corridor)",
                                      "cganrrt corridor-se2-RRT* (heading-aware corridor)",
                                      "OMPL RRT*",
                                      "OMPL BIT*",
                                      "OMPL BIT* + 2-D corridor region",
                                      "OMPL BIT* + CGAN region",
                                      "cganrrt hybrid-astar",
                                      "cganrrt hybrid-astar (reverse penalty 2)",
                                      "cganrrt hybrid-astar-rrtstar"};
  const auto wanted = [&](const std::string& name) {
    if (o.planners.empty()) return true;
    return std::any_of(o.planners.begin(), o.planners.end(),
                       [&](const std::string& p) { return name.find(p) != std::string::npos; });
  };
  nlohmann::json records = nlohmann::json::array();
  std::vector<planner::RunRecord> run_records;  // --records
  const planner::Machine machine = planner::Machine::now();
  std::string table =
      "| radius | family | planner | runs | reached 10% | time to 10% (s) | time to 5% (s) | "
      "nodes at 10% | initial / ref | iterations/s |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const double radius : o.turning_radii) {
    planner::Vehicle vehicle;
    vehicle.kind = o.vehicle;
    vehicle.turning_radius = radius;
    vehicle.robot_radius = o.robot_radius;
    const std::vector<CarProblem> problems = make_problems(o, vehicle);
    // The region rows' sources: the 2-D corridor, and the car model (loaded once per radius; its
    // first prediction, which sets LibTorch up, is not in a timed run).
    guided::CorridorSource corridor;
    std::unique_ptr<guided::CganSource> cgan;
    if (wanted(rows[7]) && !problems.empty()) {
      guided::CganOptions cgan_options;
      cgan_options.model = o.model;
      cgan = std::make_unique<guided::CganSource>(cgan_options, vehicle);
      ompl_guidance(problems.front(), vehicle, guided::PlannerKind::kCganRrtStar, *cgan,
                    o.guidance_share);
    }
    std::vector<Run> runs;
    std::vector<double> reference(problems.size(), kInf);
    std::vector<std::string> reference_source(problems.size(), "none: no run found a path");
    for (std::size_t i = 0; i < problems.size(); ++i) {
      const CarProblem& p = problems[i];
      // The reference: the best of a fine search to its optimum, long runs of RRT* and of the
      // search refined by RRT*, and every run here; the record says which set it.
      const auto lower = [&](double cost, const std::string& source) {
        if (cost < reference[i]) {
          reference[i] = cost;
          reference_source[i] = source;
        }
      };
      lower(fine_search(p, vehicle, o.reference_seconds / 3),
            "the reference search (planner::reference_search)");
      lower(run_ours(p, vehicle, guided::PlannerKind::kRrtStar, 1000, o.reference_seconds).best(),
            "a " + fmt(o.reference_seconds, "%.0f") + " s cganrrt RRT* run");
      lower(run_ours(p, vehicle, guided::PlannerKind::kHybridAStarRrtStar, 1000,
                     o.reference_seconds, o.search)
                .best(),
            "a " + fmt(o.reference_seconds, "%.0f") + " s cganrrt hybrid-astar-rrtstar run");
      for (int seed = 1; seed <= o.seeds; ++seed) {
        const auto keep = [&](Run r, const std::string& name) {
          r.planner = name;
          r.problem = i;
          r.seed = seed;
          lower(r.best(), "a benchmark run (" + name + ")");
          runs.push_back(std::move(r));
        };
        if (wanted(rows[0]))
          keep(run_ours(p, vehicle, guided::PlannerKind::kRrtStar, seed, o.seconds), rows[0]);
        if (wanted(rows[1]))
          keep(run_ours(p, vehicle, guided::PlannerKind::kInformedRrtStar, seed, o.seconds),
               rows[1]);
        if (wanted(rows[2]))
          keep(run_ours(p, vehicle, guided::PlannerKind::kCorridorRrtStar, seed, o.seconds),
               rows[2]);
        if (wanted(rows[3]))
          keep(run_ours(p, vehicle, guided::PlannerKind::kCorridorSe2RrtStar, seed, o.seconds),
               rows[3]);
        if (wanted(rows[4])) keep(run_ompl(p, vehicle, OmplRow::kRrtStar, o.seconds), rows[4]);
        if (wanted(rows[5])) keep(run_ompl(p, vehicle, OmplRow::kBitStar, o.seconds), rows[5]);
        if (wanted(rows[6])) {
          const OmplGuidance g = ompl_guidance(p, vehicle, guided::PlannerKind::kCorridorRrtStar,
                                               corridor, o.guidance_share);
          keep(run_ompl(p, vehicle, OmplRow::kBitStar, o.seconds, &g, o.guidance_share), rows[6]);
        }
        // The search is deterministic: one run per problem.
        if (wanted(rows[8]) && seed == 1)
          keep(run_ours(p, vehicle, guided::PlannerKind::kHybridAStar, seed, o.seconds, o.search),
               rows[8]);
        if (wanted(rows[9]) && seed == 1 && vehicle.kind == planner::VehicleKind::kReedsShepp)
          keep(run_ours(p, vehicle, guided::PlannerKind::kHybridAStar, seed, o.seconds,
                        smac_penalties(o.search)),
               rows[9]);
        if (wanted(rows[10]))
          keep(run_ours(p, vehicle, guided::PlannerKind::kHybridAStarRrtStar, seed, o.seconds,
                        o.search),
               rows[10]);
        if (wanted(rows[7])) {
          cgan->seed(static_cast<std::uint64_t>(seed));
          const OmplGuidance g =
              ompl_guidance(p, vehicle, guided::PlannerKind::kCganRrtStar, *cgan, o.guidance_share);
          keep(run_ompl(p, vehicle, OmplRow::kBitStar, o.seconds, &g, o.guidance_share), rows[7]);
        }
      }
      spdlog::info("radius {} {} {}: reference {:.1f} px (2-D lower bound {:.1f})", radius,
                   p.family, p.index, reference[i], p.lower_bound_2d);
    }
    for (const Run& r : runs) {
      const double ref = reference[r.problem];
      const CarProblem& p = problems[r.problem];
      nlohmann::json trace = nlohmann::json::array();
      for (const auto& t : r.trace) trace.push_back({t.time_s, t.cost, t.count});
      records.push_back(
          {{"vehicle", std::string(core::enum_name(o.vehicle))},
           {"turning_radius", radius},
           {"robot_radius", o.robot_radius},
           {"family", p.family},
           {"problem", p.index},
           {"planner", r.planner},
           {"seed", r.seed},
           {"seconds", o.seconds},
           {"reference_cost", ref},
           {"reference_source", reference_source[r.problem]},
           {"lower_bound_2d", p.lower_bound_2d},
           {"iterations_per_s", r.iterations_per_s},
           {"expansions", r.expansions},
           {"valid", r.valid ? nlohmann::json(*r.valid) : nlohmann::json()},
           // The regions' shaping is guided::validated_shaping's (ompl_guidance, the planners).
           {"turning_room",
            guided::validated_shaping(guided::GuidanceKind::kCgan).turning_room ? "on" : "off"},
           {"trace", trace}});
      planner::RunRecord rec;
      rec.command = "bench-ompl";
      rec.problem = {p.family + " " + std::to_string(p.index) + " (generated, problem seed " +
                         std::to_string(o.seed) + ")",
                     p.family,
                     p.index,
                     {p.start, p.goal},
                     vehicle};
      rec.planner = r.planner;
      rec.options = {{"seconds", o.seconds}, {"map_size", o.map_size}};
      rec.seed = static_cast<std::uint64_t>(r.seed);
      rec.machine = machine;
      const bool ours = r.planner.rfind("cganrrt", 0) == 0;
      rec.result = planner::result_of_trace(
          r.trace, ours ? planner::TraceCount::kNodes : planner::TraceCount::kIterations,
          o.seconds);
      rec.result.iterations = r.iterations;
      rec.guidance_s = r.guidance_s;
      rec.reference = {ref, reference_source[r.problem]};
      run_records.push_back(std::move(rec));
    }
    for (const datagen::Family family : kFamilies) {
      const std::string f(core::enum_name(family));
      for (const std::string& name : rows) {
        std::vector<double> t10, t5, n10, init, ips;
        int reached = 0;
        for (const Run& r : runs) {
          if (problems[r.problem].family != f || r.planner != name) continue;
          const double ref = reference[r.problem];
          const auto a = core::first_within(r.trace, ref, 1.10);
          const auto b = core::first_within(r.trace, ref, 1.05);
          t10.push_back(a ? a->time_s : kInf);
          n10.push_back(a ? a->count : kInf);
          t5.push_back(b ? b->time_s : kInf);
          init.push_back(r.trace.empty() ? kInf : r.trace.front().cost / ref);
          if (r.iterations_per_s > 0) ips.push_back(r.iterations_per_s);
          reached += a.has_value();
        }
        if (t10.empty()) continue;
        const bool ours = name.rfind("cganrrt", 0) == 0;
        table += "| " + fmt(radius, "%.0f") + " | " + f + " | " + name + " | " +
                 std::to_string(t10.size()) + " | " +
                 fmt(100.0 * reached / static_cast<double>(t10.size()), "%.0f%%") + " | " +
                 fmt(core::median(t10), "%.3f") + " | " + fmt(core::median(t5), "%.3f") + " | " +
                 (ours ? fmt(core::median(n10), "%.0f") : std::string("n/a")) + " | " +
                 fmt(core::median(init), "%.3f") + " | " + fmt(core::median(ips), "%.0f") + " |\n";
      }
    }
  }
  std::printf("%s", table.c_str());
  if (!o.json.empty()) {
    const nlohmann::json j = {{"kind", "car_bench"}, {"records", records}};
    core::write_file_atomic(o.json, j.dump(1) + "\n");
  }
  if (!o.records.empty()) planner::write_records(o.records, run_records);
  return 0;
}

}  // namespace cganrrt::bench
