#include "cganrrt/datagen/dataset.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/planner/car_planner.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::datagen {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

constexpr int kMaxMapAttempts = 100;
// A car problem whose first this many truth runs all fail is redrawn: a start or goal pose the
// car cannot leave or reach (facing a wall closer than its turning circle) within the budget.
constexpr int kCarProbeRuns = 3;

template <class Splits>  // SplitsConfig, const or not
auto& split_config(Splits& s, Split split) {
  switch (split) {
    case Split::kTrain:
      return s.train;
    case Split::kVal:
      return s.val;
    case Split::kTestSeen:
      return s.test_seen;
    case Split::kTestUnseen:
      break;
  }
  return s.test_unseen;
}

std::string split_name(Split split) { return std::string(core::enum_name(split)); }

Family family_named(const std::string& name) {
  const auto f = core::parse_enum<Family>(name);
  CGANRRT_CHECK(f.has_value(), "unknown family '" << name << "'");
  return *f;
}

std::string sample_file(std::size_t index, Split split) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.png", index);
  return split_name(split) + "/" + name;
}

planner::VehicleKind vehicle_named(const std::string& name) {
  const auto v = core::parse_enum<planner::VehicleKind>(name);
  CGANRRT_CHECK(v.has_value(), "unknown vehicle motion '" << name << "'");
  return *v;
}

// This map's robot: a motion of `config.motions` and a turning radius in its range.
planner::Vehicle draw_vehicle(const VehicleConfig& config, core::Rng& rng) {
  planner::Vehicle v;
  v.kind = vehicle_named(config.motions[rng.below(config.motions.size())]);
  v.turning_radius = rng.uniform(config.turning_radius_min, config.turning_radius_max);
  v.robot_radius = config.robot_radius;
  return v;
}

// The ground truth's RRT paths for one problem (for a car, its paths at 1 px of arc), their
// lengths appended to `lengths`. A car problem whose first kCarProbeRuns runs all fail gets
// none: the caller redraws it.
std::vector<core::Path> truth_paths(const core::OccupancyGrid& map, const planner::Problem& problem,
                                    const planner::Vehicle& vehicle,
                                    const GroundTruthConfig& config, std::uint64_t seed,
                                    std::vector<double>& lengths) {
  planner::PlannerConfig pc;
  pc.connection = planner::Connection::kRrt;
  pc.step_size = config.step_size;
  pc.goal_radius = config.goal_radius;
  planner::UniformSampler uniform(map);
  planner::GoalBiasSampler biased(config.goal_bias, std::make_shared<planner::UniformSampler>(map));
  planner::Sampler& sampler =
      config.goal_bias > 0 ? static_cast<planner::Sampler&>(biased) : uniform;
  const planner::Termination stop =
      planner::first_solution() |
      planner::iterations(static_cast<std::size_t>(config.max_iterations));
  std::vector<core::Path> paths;
  lengths.clear();
  if (!vehicle.is_car()) {
    planner::TreePlanner rrt(map, pc);
    for (int r = 0; r < config.rrt_runs; ++r) {
      core::Rng run_rng = core::Rng::for_stream(seed, static_cast<std::uint64_t>(r) + 1);
      planner::PlanResult result = rrt.solve(problem, sampler, run_rng, stop);
      if (result.status != planner::PlanStatus::kSolved) continue;
      lengths.push_back(result.length);
      paths.push_back(std::move(result.path));
    }
    return paths;
  }
  planner::CarPlanner car(map, vehicle, pc);
  planner::UniformHeading headings;
  const planner::Pose2 start{problem.start.x, problem.start.y, problem.start_yaw};
  const planner::Pose2 goal{problem.goal.x, problem.goal.y, problem.goal_yaw};
  for (int r = 0; r < config.rrt_runs; ++r) {
    if (r == kCarProbeRuns && paths.empty()) return {};
    core::Rng run_rng = core::Rng::for_stream(seed, static_cast<std::uint64_t>(r) + 1);
    const planner::PlanResult result = car.solve(start, goal, sampler, headings, run_rng, stop);
    if (result.status != planner::PlanStatus::kSolved) continue;
    lengths.push_back(result.length);
    core::Path dense;
    for (const planner::DensePose& d : planner::dense_path(car.steering(), result, 1.0)) {
      dense.push_back({d.pose.x, d.pose.y});
    }
    paths.push_back(std::move(dense));
  }
  return paths;
}

}  // namespace

bool VehicleConfig::is_car() const {
  return !(motions.size() == 1 && motions.front() == "holonomic");
}

void DatagenConfig::validate(const std::string& source) const {
  const auto fail = [&](const std::string& key, const std::string& message) {
    throw core::ConfigError(source + ": " + key + ": " + message);
  };
  std::set<std::string> train_families;
  for (const Split s : kSplits) {
    const SplitConfig& split = split_config(splits, s);
    const std::string key = "splits." + split_name(s) + ".families";
    if (split.maps > 0 && split.families.empty()) fail(key, "a split with maps needs families");
    for (const auto& name : split.families) {
      if (!core::parse_enum<Family>(name)) {
        fail(key, "unknown family '" + name + "'; expected one of " + core::enum_choices<Family>());
      }
      if (s == Split::kTrain) train_families.insert(name);
    }
  }
  for (const auto& name : splits.test_unseen.families) {
    if (train_families.count(name)) {
      fail("splits.test_unseen.families",
           "'" + name + "' is also a training family; unseen families must not be trained on");
    }
  }
  if (problem.min_distance >= size * std::sqrt(2.0) - 2 * problem.clearance) {
    fail("problem.min_distance", "no two points of a " + std::to_string(size) + "x" +
                                     std::to_string(size) + " map are " +
                                     std::to_string(problem.min_distance) + " px apart");
  }
  if (problem.clearance * 4 >= size) fail("problem.clearance", "must be below a quarter of size");
  if (render.disc_radius * 4 >= size) fail("render.disc_radius", "must be below a quarter of size");
  if (vehicle.motions.empty()) fail("vehicle.motions", "needs at least one motion");
  for (const auto& name : vehicle.motions) {
    if (!core::parse_enum<planner::VehicleKind>(name)) {
      fail("vehicle.motions", "unknown motion '" + name + "'; expected one of " +
                                  core::enum_choices<planner::VehicleKind>());
    }
    if (name == "holonomic" && vehicle.motions.size() > 1) {
      fail("vehicle.motions", "holonomic (the point robot) cannot be mixed with cars");
    }
  }
  if (vehicle.turning_radius_min > vehicle.turning_radius_max) {
    fail("vehicle.turning_radius_min", "must be at most turning_radius_max");
  }
  if (vehicle.is_car() && vehicle.turning_radius_max * 2 > size) {
    fail("vehicle.turning_radius_max",
         "a car that turns no tighter than " + std::to_string(vehicle.turning_radius_max) +
             " px cannot turn around on a " + std::to_string(size) + " px map; at most size / 2");
  }
  if (vehicle.is_car() && vehicle.robot_radius + 1 > problem.clearance) {
    fail("vehicle.robot_radius",
         "must be at most problem.clearance - 1, so that the footprint is free at start and goal");
  }
  families.validate(size, source);
}

void DatagenConfig::scale_to(int train_maps) {
  const double base = std::max(1, splits.train.maps);
  for (const Split s : kSplits) {
    if (s == Split::kTrain) continue;
    SplitConfig& split = split_config(splits, s);
    if (split.maps == 0) continue;
    split.maps = std::max(1, static_cast<int>(std::lround(split.maps * train_maps / base)));
  }
  splits.train.maps = train_maps;
}

void DatagenConfig::resize_to(int new_size) {
  const double k = static_cast<double>(new_size) / size;
  const auto px = [k](int& v) { v = std::max(1, static_cast<int>(std::lround(v * k))); };
  px(families.rectangles.side_min);
  px(families.rectangles.side_max);
  px(families.walls.thickness);
  px(families.walls.gap_min);
  px(families.walls.gap_max);
  px(families.maze.wall);
  px(families.bugtraps.side_min);
  px(families.bugtraps.side_max);
  px(families.bugtraps.thickness);
  px(families.blobs.radius_min);
  px(families.blobs.radius_max);
  px(families.rooms.room_min);
  px(families.rooms.room_max);
  px(families.rooms.wall);
  px(families.rooms.door_min);
  px(families.rooms.door_max);
  px(families.caves.cell);
  problem.min_distance *= k;
  px(problem.clearance);
  ground_truth.step_size *= k;
  ground_truth.goal_radius *= k;
  px(ground_truth.stroke);
  render.disc_radius *= k;
  render.heading_length *= k;
  vehicle.turning_radius_min *= k;
  vehicle.turning_radius_max *= k;
  vehicle.robot_radius *= k;
  size = new_size;
}

std::size_t total_samples(const DatagenConfig& config) {
  std::size_t n = 0;
  for (const Split s : kSplits) {
    n += static_cast<std::size_t>(split_config(config.splits, s).maps);
  }
  return n;
}

SplitSlot split_of(const DatagenConfig& config, std::size_t index) {
  std::size_t begin = 0;
  for (const Split s : kSplits) {
    const auto n = static_cast<std::size_t>(split_config(config.splits, s).maps);
    if (index < begin + n) return {s, index - begin};
    begin += n;
  }
  CGANRRT_CHECK(false, "sample index " << index << " is beyond the dataset's " << begin);
  return {};
}

Sample make_sample(const DatagenConfig& config, std::size_t index, StageTimes* times) {
  auto t = Clock::now();
  Sample s;
  s.index = index;
  const SplitSlot slot = split_of(config, index);
  s.split = slot.split;
  const SplitConfig& split = split_config(config.splits, slot.split);
  s.family = family_named(split.families[slot.offset % split.families.size()]);
  s.seed = core::Rng::for_stream(config.seed, index)();

  core::Rng rng(s.seed);
  core::OccupancyGrid map;
  std::optional<SampledProblem> problem;
  std::vector<core::Path> paths;
  for (s.map_attempts = 1; s.map_attempts <= kMaxMapAttempts; ++s.map_attempts) {
    t = Clock::now();
    map = generate_map(s.family, config.families, config.size, rng);
    if (times) times->map += since(t);
    t = Clock::now();
    problem = sample_problem(map, config.problem, rng);
    if (problem && config.vehicle.is_car()) {
      s.vehicle = draw_vehicle(config.vehicle, rng);
      problem->problem.start_yaw = rng.uniform(0.0, 2 * M_PI);
      problem->problem.goal_yaw = rng.uniform(0.0, 2 * M_PI);
    }
    if (times) times->problem += since(t);
    if (!problem) continue;
    t = Clock::now();
    paths =
        truth_paths(map, problem->problem, s.vehicle, config.ground_truth, s.seed, s.rrt_lengths);
    if (times) {
      times->rrt += since(t);
      times->rrt_runs += static_cast<std::size_t>(config.ground_truth.rrt_runs);
    }
    if (!paths.empty() || !config.vehicle.is_car()) break;
    problem.reset();
  }
  if (!problem) {
    throw core::ConfigError("family " + std::string(core::enum_name(s.family)) + ": no map of " +
                            std::to_string(kMaxMapAttempts) +
                            " had a valid start and goal; lower problem.min_distance or "
                            "problem.clearance, or thin the family's obstacles" +
                            (config.vehicle.is_car() ? ", or lower the turning radii" : ""));
  }
  s.problem = problem->problem;
  s.optimal_length = problem->optimum.length;

  t = Clock::now();
  const core::RgbImage base = core::render_map(map);
  s.input = base;
  s.target = base;
  for (const auto& path : paths) {
    core::draw_polyline(s.target, path, core::colors::kPath, config.ground_truth.stroke);
  }
  for (core::RgbImage* image : {&s.input, &s.target}) {
    if (s.vehicle.is_car()) {
      core::draw_problem(*image, s.problem.start, s.problem.start_yaw, s.problem.goal,
                         s.problem.goal_yaw, config.render.disc_radius,
                         config.render.heading_length);
    } else {
      core::draw_problem(*image, s.problem.start, s.problem.goal, config.render.disc_radius);
    }
  }
  if (times) times->render += since(t);
  return s;
}

std::string manifest_line(const Sample& s, std::size_t image_bytes) {
  nlohmann::json j = {{"index", s.index},
                      {"split", split_name(s.split)},
                      {"family", std::string(core::enum_name(s.family))},
                      {"seed", s.seed},
                      {"file", sample_file(s.index, s.split)},
                      {"start", {s.problem.start.x, s.problem.start.y}},
                      {"goal", {s.problem.goal.x, s.problem.goal.y}},
                      {"optimal_length", s.optimal_length},
                      {"rrt_lengths", s.rrt_lengths},
                      {"map_attempts", s.map_attempts},
                      {"bytes", image_bytes}};
  if (s.vehicle.is_car()) {
    j["vehicle"] = {{"motion", std::string(core::enum_name(s.vehicle.kind))},
                    {"turning_radius", s.vehicle.turning_radius},
                    {"robot_radius", s.vehicle.robot_radius}};
    j["start_yaw"] = s.problem.start_yaw * 180.0 / M_PI;
    j["goal_yaw"] = s.problem.goal_yaw * 180.0 / M_PI;
  }
  return j.dump();
}

std::string manifest_name(int shard_index, int shard_count) {
  if (shard_count == 1) return "manifest.jsonl";
  return "manifest-" + std::to_string(shard_index) + "-of-" + std::to_string(shard_count) +
         ".jsonl";
}

namespace {

// Lines of a manifest that parse and whose image exists with the size the line records, by index.
// A torn last line (a killed run) or a line whose image is gone or of another size is dropped, so
// that sample is made again.
std::map<std::size_t, std::string> read_manifest(const fs::path& file, const fs::path& dir) {
  std::map<std::size_t, std::string> lines;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("index") || !j.contains("file")) {
      continue;
    }
    const fs::path image = dir / j["file"].get<std::string>();
    std::error_code ec;
    if (!fs::is_regular_file(image, ec)) continue;
    const std::uintmax_t size = fs::file_size(image, ec);
    if (ec || size == 0) continue;
    if (j.contains("bytes") && (!j["bytes"].is_number_unsigned() || j["bytes"] != size)) continue;
    lines[j["index"].get<std::size_t>()] = line;
  }
  return lines;
}

void write_manifest(const fs::path& file, const std::map<std::size_t, std::string>& lines) {
  std::string text;
  for (const auto& [index, line] : lines) text += line + "\n";
  core::write_file_atomic(file.string(), text);
}

void prepare_directory(const DatagenConfig& config, const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    throw core::InputError(out.string() + ": cannot create the output directory: " + ec.message());
  }
  for (const Split split : kSplits) {
    fs::create_directories(out / split_name(split), ec);
    if (ec) {
      throw core::InputError((out / split_name(split)).string() +
                             ": cannot create: " + ec.message());
    }
  }
  core::check_writable((out / "datagen.yaml").string());
  DatagenConfig copy = config;
  const std::string yaml = core::ConfigWriter::to_yaml(copy);
  const fs::path resolved = out / "datagen.yaml";
  if (fs::exists(resolved)) {
    if (core::read_file(resolved.string()) != yaml) {
      throw core::InputError(out.string() +
                             ": holds a dataset made with a different configuration "
                             "(see its datagen.yaml); use a new --out or the same settings");
    }
  } else {
    core::write_file_atomic(resolved.string(), yaml);
  }
  // Temporary files of a killed run are never read; remove them.
  core::remove_stale_temporaries(out.string());
  for (const Split split : kSplits) {
    core::remove_stale_temporaries((out / split_name(split)).string());
  }
}

class Appender {
 public:
  explicit Appender(const fs::path& file) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      throw core::InputError(file.string() +
                             ": cannot open for appending: " + std::strerror(errno));
    }
  }
  ~Appender() {
    if (fd_ >= 0) ::close(fd_);
  }
  Appender(const Appender&) = delete;
  Appender& operator=(const Appender&) = delete;
  // One write per line, so a kill leaves at most one torn last line.
  void append(const std::string& line) {
    const std::string text = line + "\n";
    const ssize_t n = ::write(fd_, text.data(), text.size());
    if (n != static_cast<ssize_t>(text.size())) {
      throw core::InputError(std::string("manifest write failed: ") + std::strerror(errno));
    }
  }

 private:
  int fd_ = -1;
};

}  // namespace

RunReport run_datagen(const DatagenConfig& config, const RunOptions& options) {
  const auto t0 = Clock::now();
  config.validate("datagen config");
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw core::InputError("--shard: expected I/K with 0 <= I < K, got " +
                           std::to_string(options.shard_index) + "/" +
                           std::to_string(options.shard_count));
  }
  if (options.threads < 1) throw core::InputError("--threads: expected at least 1");
  const fs::path out(options.out);
  prepare_directory(config, out);

  const fs::path manifest = out / manifest_name(options.shard_index, options.shard_count);
  std::map<std::size_t, std::string> done = read_manifest(manifest, out);
  write_manifest(manifest, done);  // drops torn or orphaned lines before appending

  RunReport report;
  std::vector<std::size_t> todo;
  const std::size_t total = total_samples(config);
  for (std::size_t i = static_cast<std::size_t>(options.shard_index); i < total;
       i += static_cast<std::size_t>(options.shard_count)) {
    ++report.total;
    if (!done.count(i)) todo.push_back(i);
  }
  report.skipped = report.total - todo.size();

  Appender appender(manifest);
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::size_t finished = report.skipped;
  const auto worker = [&] {
    try {
      for (;;) {
        if (failed || (options.should_stop && options.should_stop())) return;
        const std::size_t k = next++;
        if (k >= todo.size()) return;
        StageTimes times;
        const Sample s = make_sample(config, todo[k], &times);
        const auto te = Clock::now();
        const auto png =
            core::encode_png(core::hconcat(s.input, s.target), config.render.png_compression);
        const double encode = since(te);
        core::write_file_atomic(
            (out / sample_file(s.index, s.split)).string(),
            std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
        const std::string line = manifest_line(s, png.size());
        std::lock_guard<std::mutex> lock(mutex);
        appender.append(line);
        done[s.index] = line;
        ++report.written;
        report.times.add(times);
        report.encode_seconds += encode;
        ++finished;
        if (options.progress) options.progress(finished, report.total);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < options.threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);

  report.complete = done.size() == report.total;
  if (report.complete) write_manifest(manifest, done);  // sorted: the same bytes every time
  report.seconds = since(t0);
  return report;
}

std::size_t merge_shards(const std::string& out_dir) {
  const fs::path out(out_dir);
  const fs::path resolved = out / "datagen.yaml";
  if (!fs::exists(resolved)) {
    throw core::InputError(out_dir + ": no datagen.yaml; is this a dataset directory?");
  }
  const DatagenConfig config = core::ConfigReader::read_file<DatagenConfig>(resolved.string());
  std::map<std::size_t, std::string> all;
  int shards = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(out, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("manifest-", 0) != 0) continue;
    ++shards;
    for (auto& [index, line] : read_manifest(entry.path(), out)) {
      if (!all.emplace(index, line).second) {
        throw core::InputError(out_dir + ": sample " + std::to_string(index) +
                               " appears in two shard manifests");
      }
    }
  }
  if (shards == 0) throw core::InputError(out_dir + ": no shard manifests (manifest-I-of-K.jsonl)");
  const std::size_t total = total_samples(config);
  if (all.size() != total) {
    throw core::InputError(out_dir + ": the shards hold " + std::to_string(all.size()) + " of " +
                           std::to_string(total) +
                           " samples; finish every shard (rerun it with the same --shard) first");
  }
  write_manifest(out / "manifest.jsonl", all);
  return all.size();
}

}  // namespace cganrrt::datagen
