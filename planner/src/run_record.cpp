#include "cganrrt/planner/run_record.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <thread>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/planner/vehicle_json.hpp"

namespace cganrrt::planner {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

nlohmann::json milestone(const Milestone& m) {
  return {number(m.time_s), number(m.length), m.nodes, m.iteration};
}

}  // namespace

Machine Machine::now() {
  Machine m;
  m.cores = std::thread::hardware_concurrency();
  double load[1];
  m.load = getloadavg(load, 1) == 1 ? load[0] : std::numeric_limits<double>::quiet_NaN();
  return m;
}

nlohmann::json Machine::json() const { return {{"cores", cores}, {"load", number(load)}}; }

PlanResult result_of_trace(const std::vector<core::TracePoint>& trace, TraceCount count,
                           double time_s) {
  PlanResult r;
  r.time_s = time_s;
  for (const core::TracePoint& p : trace) {
    Milestone m;
    m.time_s = p.time_s;
    m.length = p.cost;
    const std::size_t n = std::isfinite(p.count) ? static_cast<std::size_t>(p.count) : 0;
    (count == TraceCount::kNodes ? m.nodes : m.iteration) = n;
    if (!r.first_solution) {
      r.first_solution = m;
    } else {
      r.improvements.push_back(m);
    }
    r.length = p.cost;
  }
  if (r.first_solution) r.status = PlanStatus::kSolved;
  return r;
}

nlohmann::json to_json(const RunRecord& r) {
  using nlohmann::json;
  const RecordProblem& p = r.problem;
  const bool car = p.vehicle.is_car();
  json trace = json::array();
  if (r.result.first_solution) trace.push_back(milestone(*r.result.first_solution));
  for (const Milestone& m : r.result.improvements) trace.push_back(milestone(m));
  json problem = {{"map", p.map},
                  {"start", pose_json(p.problem.start, car)},
                  {"goal", pose_json(p.problem.goal, car)},
                  {"vehicle", vehicle_json(p.vehicle)}};
  if (!p.family.empty()) problem["family"] = p.family;
  if (p.index >= 0) problem["index"] = p.index;
  return {{"schema", kRunRecordSchema},
          {"command", r.command},
          {"problem", problem},
          {"planner", r.planner},
          {"options", r.options},
          {"seed", r.seed},
          {"machine", r.machine.json()},
          {"status", std::string(core::enum_name(r.result.status))},
          {"length", number(r.result.length)},
          {"time_s", number(r.result.time_s)},
          {"iterations", r.result.iterations},
          {"nodes", r.result.nodes},
          {"trace", trace},
          {"guidance_s", number(r.guidance_s)},
          {"reference", {{"cost", number(r.reference.cost)}, {"source", r.reference.source}}}};
}

void write_records(const std::string& path, const std::vector<RunRecord>& records) {
  std::string text;
  for (const RunRecord& r : records) text += to_json(r).dump() + "\n";
  if (path == "-") {
    std::fputs(text.c_str(), stdout);
    return;
  }
  core::write_file_atomic(path, text);
}

void write_json_lines(const std::string& path, const std::vector<nlohmann::ordered_json>& records) {
  std::string text;
  for (const nlohmann::ordered_json& r : records) text += r.dump() + "\n";
  core::write_file_atomic(path, text);
}

nlohmann::ordered_json timing_record(const std::string& command, const std::string& row,
                                     const nlohmann::ordered_json& fields,
                                     nlohmann::ordered_json stage_ms,
                                     nlohmann::ordered_json counts) {
  nlohmann::ordered_json r = {{"schema", kTimingRecordSchema}, {"command", command}, {"row", row}};
  for (const auto& [key, value] : fields.items()) r[key] = value;
  r["stage_ms"] = std::move(stage_ms);
  r["counts"] = std::move(counts);
  r["machine"] = nlohmann::ordered_json(Machine::now().json());
  return r;
}

}  // namespace cganrrt::planner
