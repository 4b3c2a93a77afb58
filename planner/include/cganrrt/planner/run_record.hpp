#pragma once

// One planning run as a benchmark record: a line of JSON Lines in the versioned schema of
// docs/records.md (kRunRecordSchema). The benchmark commands write one record per run; the
// renderer (scripts/report.py) turns them into tables and plots. Records hold data only: no
// table, no prose.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

inline constexpr const char* kRunRecordSchema = "cganrrt.run/1";
// One timed run of a benchmark that times stages rather than plans (docs/records.md).
inline constexpr const char* kTimingRecordSchema = "cganrrt.timing/1";

// The machine a run ran on: its cores and the 1-minute load average when the command started
// (NaN where the system does not say).
struct Machine {
  unsigned cores = 0;
  double load = 0.0;
  static Machine now();
  nlohmann::json json() const;  // {"cores", "load"}; an unknown load is null
};

// What a run planned: the map (a file, or a benchmark map's name), its family and index in a
// dataset where it has one, the problem in pixels and the robot.
struct RecordProblem {
  std::string map;
  std::string family;
  std::int64_t index = -1;  // -1: not a dataset's
  Problem problem;
  Vehicle vehicle;
};

// The cost a run is measured against and where it comes from ("exact optimum", "best of the
// runs", "reference search", ...); NaN when there is none.
struct RecordReference {
  double cost = 0.0;
  std::string source;
};

struct RunRecord {
  std::string command;  // the command that ran it: "bench", "bench-ompl", ...
  RecordProblem problem;
  std::string planner;
  nlohmann::json options = nlohmann::json::object();  // the planner's settings for this run
  std::uint64_t seed = 0;
  Machine machine;
  PlanResult result;
  double guidance_s = 0.0;  // the region's time (inference, corridor searches), in time_s
  RecordReference reference;
};

// A run known by its trace alone (OMPL's planners report solutions as they find them): the trace's
// points as the result's first solution and improvements (`count` says what their count is; NaN
// counts as 0), solved when there is any, ending at `time_s`.
PlanResult result_of_trace(const std::vector<core::TracePoint>& trace, TraceCount count,
                           double time_s);

// The record as one JSON object; infinite or NaN numbers are null.
nlohmann::json to_json(const RunRecord& record);

// A timing record: the command, the `row` it timed, `fields` of its own (a map's family and
// size, a config), each stage's wall time in ms in the order timed (`stage_ms`), what the stages
// made as numbers (`counts`) and the machine now.
nlohmann::ordered_json timing_record(const std::string& command, const std::string& row,
                                     const nlohmann::ordered_json& fields,
                                     nlohmann::ordered_json stage_ms,
                                     nlohmann::ordered_json counts);

// Writes records to a JSON Lines file whole: a temporary file renamed over `path` (never half
// written). `path` "-" writes to standard output.
void write_records(const std::string& path, const std::vector<RunRecord>& records);
// Writes JSON records of any schema (timing, sample records), one a line, to `path` whole, the
// same way.
void write_json_lines(const std::string& path, const std::vector<nlohmann::ordered_json>& records);

}  // namespace cganrrt::planner
