#include "cganrrt/guided/guided_planner.hpp"

#include <algorithm>
#include <chrono>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "support.hpp"

namespace cganrrt::guided {

PlannerKind parse_planner_kind(const std::string& text) {
  if (const auto k = core::parse_enum<PlannerKind>(text)) return *k;
  throw core::InputError("--planner: expected one of " + core::enum_choices<PlannerKind>() +
                         ", got '" + text + "'");
}

RegionShaping validated_shaping(GuidanceKind kind) {
  RegionShaping s;
  // The lattice's motions step over up to two pixels, so its corridor's pixels can leave gaps
  // that one pixel of growth closes.
  s.grow_px = kind == GuidanceKind::kCgan          ? kValidatedGrowPx
              : kind == GuidanceKind::kCorridorSe2 ? 1
                                                   : 0;
  s.turning_room = true;
  s.connect = true;
  return s;
}

GuidedConfig guided_config(PlannerKind kind, double guidance_share) {
  const PlannerSpec& spec = spec_of(kind);
  GuidedConfig c;
  c.planner.connection = spec.connection;
  c.sampling.heatmap_share = guidance_share;
  c.sampling.informed = spec.informed;
  c.shaping = validated_shaping(spec.guidance);
  c.search = spec.search;
  return c;
}

void add_guidance_time(planner::PlanResult& result, double seconds) {
  result.time_s += seconds;
  if (result.first_solution) result.first_solution->time_s += seconds;
  for (auto& m : result.improvements) m.time_s += seconds;
}

InferenceThread::InferenceThread(RegionSource& source) : thread_([this] { loop(); }) {
  submit([&source] { source.prepare_thread(); }).get();
}

InferenceThread::~InferenceThread() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

std::future<void> InferenceThread::submit(std::function<void()> job) {
  std::packaged_task<void()> task(std::move(job));
  std::future<void> done = task.get_future();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(task));
  }
  wake_.notify_one();
  return done;
}

void InferenceThread::loop() {
  for (;;) {
    std::packaged_task<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      task = std::move(jobs_.front());
      jobs_.pop_front();
    }
    task();
  }
}

GuidedPlanner::GuidedPlanner(GuidedConfig config, RegionSource* source)
    : config_(std::move(config)), source_(source) {
  config_.sampling.heatmap = nullptr;
  if (source_ != nullptr && config_.inference == InferenceMode::kOverlap) {
    worker_ = std::make_unique<InferenceThread>(*source_);
  }
}
GuidedPlanner::~GuidedPlanner() = default;

Region GuidedPlanner::region(const core::OccupancyGrid& map, const planner::Problem& problem) {
  CGANRRT_CHECK(source_ != nullptr, "GuidedPlanner::region: no region source");
  Region r = source_->region(map, problem);
  shape_region(r, map, problem, config_.shaping, config_.vehicle);
  return r;
}

std::unique_ptr<planner::HeadingSampler> GuidedPlanner::headings(const core::OccupancyGrid& map,
                                                                 const planner::Problem& problem,
                                                                 Region& r) const {
  if (!config_.vehicle.is_car()) return nullptr;  // a point has no heading
  const auto t0 = std::chrono::steady_clock::now();
  auto out = region_headings(
      r, [&] { return region_map(map, r.weight, problem, r.disc_radius); }, problem,
      config_.headings, config_.sampling.heatmap_share);
  r.guidance_s += detail::seconds_since(t0);
  return out;
}

const planner::TreePlanner& GuidedPlanner::last_planner() const {
  CGANRRT_CHECK(tree_planner_ != nullptr, "GuidedPlanner: no tree run yet");
  return *tree_planner_;
}

planner::PlanResult GuidedPlanner::solve(const planner::Problem& problem, planner::Sampler& sampler,
                                         core::Rng& rng, const planner::Termination& stop,
                                         planner::HeadingSampler* headings) {
  const auto grow = [&](const planner::Termination& s) {
    return tree_planner_->solve(problem, sampler, rng, s, headings);
  };
  if (search_ == nullptr) return grow(stop);
  planner::PlanResult first =
      search_->solve(problem.start, problem.goal, planner::seconds(stop.max_seconds()));
  // A proof that no tree can do better: a footprint in collision, or no way at all.
  if (first.status == planner::PlanStatus::kInvalidStart ||
      first.status == planner::PlanStatus::kInvalidGoal ||
      first.status == planner::PlanStatus::kUnreachable) {
    return first;
  }
  if (first.status == planner::PlanStatus::kSolved) tree_planner_->seed(first);
  planner::PlanResult refined =
      grow(stop | planner::seconds(std::max(1e-3, stop.max_seconds() - first.time_s)));
  add_guidance_time(refined, first.time_s);
  refined.search = first.search;
  return refined;
}

GuidedRun GuidedPlanner::plan(const core::OccupancyGrid& map, const planner::Problem& problem,
                              const planner::Termination& stop, double time_limit, core::Rng& rng) {
  tree_planner_.reset();
  search_.reset();
  // One clearance field for a car's search and tree.
  std::shared_ptr<const planner::ClearanceField> clearance;
  if (config_.vehicle.is_car()) {
    const bool shared = clearance_ != nullptr && &clearance_->map() == &map;
    clearance = planner::clearance_of(map, shared ? clearance_ : nullptr);
  }
  if (config_.search != SearchStage::kOnly) {
    tree_planner_ =
        std::make_unique<planner::TreePlanner>(map, config_.vehicle, config_.planner, clearance);
  }
  if (config_.search != SearchStage::kNone) {
    search_ = std::make_unique<planner::HybridAStar>(map, config_.vehicle, config_.search_config,
                                                     clearance);
  }
  GuidedRun run;
  // The region, shaped, as the sampler's heatmap or the search's; false when it has no mass.
  const auto make_region = [&] {
    run.region = region(map, problem);
    run.region_empty = !planner::HeatmapSampler::has_mass(run.region->weight);
    return !run.region_empty;
  };
  // The search alone: a region (and its headings) weigh its heuristic.
  if (tree_planner_ == nullptr) {
    planner::SearchGuidance guidance;
    if (source_ != nullptr && make_region()) {
      guidance.region = &run.region->weight;
      if (config_.headings == RegionHeadings::kOwn && run.region->heading_bins > 0) {
        guidance.heading_bins = run.region->heading_bins;
        guidance.heading_weight = &run.region->heading_weight;
        run.region_headings = true;
      }
      run.guided_from_iteration = 1;
    }
    const double region_s = run.region ? run.region->guidance_s : 0.0;
    run.result = search_->solve(
        problem.start, problem.goal,
        planner::seconds(std::max(1e-3, std::min(time_limit, stop.max_seconds()) - region_s)),
        guidance);
    add_guidance_time(run.result, region_s);
    return run;
  }
  planner::Guidance guidance = config_.sampling;
  if (source_ == nullptr || config_.inference == InferenceMode::kBefore) {
    std::unique_ptr<planner::HeadingSampler> headings;
    if (source_ != nullptr && make_region()) {
      guidance.heatmap = &run.region->weight;
      run.guided_from_iteration = 1;
      headings = this->headings(map, problem, *run.region);
      run.region_headings = headings != nullptr;
    }
    const double region_s = run.region ? run.region->guidance_s : 0.0;
    const auto sampler = planner::make_sampler(map, guidance);
    run.result =
        solve(problem, *sampler, rng,
              stop | planner::seconds(std::max(1e-3, time_limit - region_s)), headings.get());
    add_guidance_time(run.result, region_s);
    return run;
  }
  // The planner starts on the unguided sampler while the worker makes the region and hands the
  // guided sampler over. The time from queuing the job to the planner's start is added to the run.
  const auto t0 = std::chrono::steady_clock::now();
  planner::HandoverSampler sampler(planner::make_sampler(map, guidance));
  planner::HandoverHeading headings;
  std::future<void> done = worker_->submit([&] {
    if (!make_region()) return;
    // The headings first: a car's first region sample already takes the region's heading.
    if (auto h = this->headings(map, problem, *run.region)) headings.hand_over(std::move(h));
    planner::Guidance g = guidance;
    g.heatmap = &run.region->weight;
    sampler.hand_over(planner::make_sampler(map, g));
  });
  const double head_start = detail::seconds_since(t0);
  try {
    run.result = solve(problem, sampler, rng,
                       stop | planner::seconds(std::max(1e-3, time_limit - head_start)), &headings);
  } catch (...) {
    done.wait();
    throw;
  }
  done.get();  // the region (or what making it threw)
  add_guidance_time(run.result, head_start);
  run.guided_from_iteration = sampler.handover_iteration();
  run.region_headings = headings.served();
  return run;
}

}  // namespace cganrrt::guided
