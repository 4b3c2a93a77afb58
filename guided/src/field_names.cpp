#include "cganrrt/guided/field_names.hpp"

#include <array>
#include <cctype>

namespace cganrrt::guided {

namespace {

struct FieldName {
  const char* key;      // the key path
  const char* option;   // cganrrt plan's; null when it has none
  const char* keyword;  // cganrrt.plan's; null when it has none
};

// Every field of PlanRequest that a front end offers under another name.
constexpr std::array<FieldName, 38> kFields{{
    {"map", "--map", "map"},
    {"start", "--start", "start"},
    {"goal", "--goal", "goal"},
    {"planner", "--planner", "planner"},
    {"vehicle.motion", "--vehicle", "vehicle"},
    {"vehicle.turning_radius", "--turning-radius", "turning_radius"},
    {"vehicle.robot_radius", "--robot-radius", "robot_radius"},
    {"config.goal_radius", "--goal-radius", "goal_radius"},
    {"config.goal_yaw_tolerance", "--goal-yaw-tolerance", "goal_yaw_tolerance"},
    {"search.heading_bins", "--heading-bins", "heading_bins"},
    {"search.reverse_penalty", "--reverse-penalty", "reverse_penalty"},
    {"search.gear_change_penalty", "--gear-change-penalty", "gear_change_penalty"},
    {"search.heuristic_weight", "--heuristic-weight", "heuristic_weight"},
    {"search.region_weight", "--region-weight", "region_weight"},
    {"search.max_expansions", "--max-expansions", "max_expansions"},
    {"optimum_time_limit", "--optimum-time-limit", "optimum_time_limit"},
    {"time_limit", "--time-limit", "time_limit"},
    {"stop_within", "--stop-within", "stop_within"},
    {"goal_bias", "--goal-bias", "goal_bias"},
    {"guidance_share", "--guidance-share", "guidance_share"},
    {"region_grow", "--region-grow", "region_grow"},
    {"region_connect", "--region-connect", "region_connect"},
    {"region_threshold", "--region-threshold", "threshold"},
    {"region_headings", "--region-headings", "region_headings"},
    {"turning_room", "--turning-room", "turning_room"},
    {"corridor_slack", "--corridor-slack", "corridor_slack"},
    {"mirrored_samples", "--mirrored-samples", nullptr},
    {"model_view_mode", "--model-view", nullptr},
    {"iterations", "--iterations", "iterations"},
    {"samples", "--samples", "samples"},
    {"seed", "--seed", "seed"},
    {"model", "--model", "model"},
    {"device", "--device", nullptr},
    {"reduction", "--reduction", nullptr},
    {"inference", "--inference", nullptr},
    {"uniform", "--uniform", nullptr},
    {"frame", "--frame", nullptr},
    {"guidance", "--guidance", "guidance"},
}};

bool key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-';
}

// A key path names a field wherever it stands; a one-word key (samples, seed) only where the
// message opens with it ("seed: expected ..."), since elsewhere it is prose. "iterations" is
// both, and is named wherever it stands.
bool anywhere(const std::string& key) {
  return key.find_first_of("._") != std::string::npos || key == "iterations";
}

}  // namespace

std::string name_fields(const std::string& message, FieldNaming naming) {
  if (naming == FieldNaming::kKeyPath) return message;
  std::string out;
  out.reserve(message.size() + 16);
  std::size_t i = 0;
  while (i < message.size()) {
    if (!key_char(message[i]) || (i > 0 && key_char(message[i - 1]))) {
      out += message[i++];
      continue;
    }
    std::size_t end = i;
    while (end < message.size() && key_char(message[end])) ++end;
    // A token may end in a full stop that is not part of the key.
    std::string token = message.substr(i, end - i);
    while (!token.empty() && token.back() == '.') token.pop_back();
    if (token.empty()) {  // dots alone
      out.append(message, i, end - i);
      i = end;
      continue;
    }
    const char* name = nullptr;
    for (const FieldName& f : kFields) {
      if (token != f.key) continue;
      const bool here = anywhere(token) || (i == 0 && message.compare(token.size(), 1, ":") == 0);
      if (here) name = naming == FieldNaming::kCommandLine ? f.option : f.keyword;
      break;
    }
    out += name != nullptr ? std::string(name) : token;
    i += token.size();
  }
  return out;
}

}  // namespace cganrrt::guided
