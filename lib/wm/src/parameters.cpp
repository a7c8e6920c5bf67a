#include "saphari/wm/parameters.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "saphari/core/diagnostic.hpp"
#include "saphari/core/edit_distance.hpp"
#include "saphari/core/toml_table.hpp"

namespace saphari::wm {

const std::vector<ParameterInfo>& parameter_table() {
  static const std::vector<ParameterInfo> table{
      {"stimulus_min", &Parameters::stimulus_min, "a_min: a stimulus at or below it gives lambda_min (m)", 0},
      {"stimulus_max", &Parameters::stimulus_max, "a_max: a stimulus at or above it gives lambda 1 (m)", 0},
      {"lambda_min", &Parameters::lambda_min, "the smallest lambda, for the strongest stimulus", 1e-6},
      {"k_g", &Parameters::k_g, "mu a task gains when one of its subgoals is accomplished", 0},
      {"k_p", &Parameters::k_p, "mu a plan's next step gains when it becomes next", 0},
      {"plan_decay", &Parameters::plan_decay, "k_p a waiting plan step loses per second", 0},
      {"plan_order", &Parameters::plan_order, "mu factor per step a plan step lies after its plan's next one", 0},
      {"plan_sequence", &Parameters::plan_sequence,
       "1: a plan step waits for its agents' earlier steps (0: attention orders them)", 0},
      {"supervision_period", &Parameters::supervision_period, "s between plan-guidance updates", 1e-6},
      {"period_min", &Parameters::period_min, "shortest clock period of a behaviour (s)", 1e-6},
      {"period_max", &Parameters::period_max, "longest clock period of a behaviour (s)", 1e-6},
      {"tick", &Parameters::tick, "virtual time of one executive cycle (s)", 1e-6},
      {"hold_cycles", &Parameters::hold_cycles, "cycles a contention winner holds before dispatch", 1},
      {"at_tolerance", &Parameters::at_tolerance, "distance within which a thing is at a location (m)", 0},
      {"near_distance", &Parameters::near_distance, "distance within which a thing is near the robot (m)", 0},
      {"reach", &Parameters::reach, "distance within which the robot picks, places and hands over (m)", 0},
      {"sensing_range", &Parameters::sensing_range, "the robot sees objects within this distance (m; 0: all)", 0},
      {"beliefs", &Parameters::beliefs,
       "1: the humans' beliefs are in the WM and replans plan with them (0: --no-beliefs)", 0},
      {"manipulation_time", &Parameters::manipulation_time, "s that pick and place take", 0},
      {"clean_time", &Parameters::clean_time, "s that cleaning a slot takes", 0},
      {"glue_time", &Parameters::glue_time, "s that gluing a slot takes", 0},
      {"attach_time", &Parameters::attach_time, "s that attaching a bracket takes", 0},
      {"inform_time", &Parameters::inform_time, "s that informing a human takes", 0},
      {"point_time", &Parameters::point_time, "s that pointing at an object for a human takes", 0},
      {"motion_iterations", &Parameters::motion_iterations, "RRTConnect iterations per move", 1},
      {"time_limit", &Parameters::time_limit, "virtual s before a trial ends time-limit", 1e-6},
      {"stuck_time", &Parameters::stuck_time, "virtual s with nothing to do before a trial ends stuck", 1e-6},
      {"max_replans", &Parameters::max_replans, "plan-level repairs allowed per trial before it ends failed", 0},
      {"replan_nodes", &Parameters::replan_nodes, "search nodes the planner may expand for one repair", 1},
      {"replan_timeout", &Parameters::replan_timeout, "wall s the planner may take for one repair (0: no limit)", 0},
  };
  return table;
}

namespace {

const ParameterInfo* find(std::string_view name) {
  for (const ParameterInfo& info : parameter_table()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

std::vector<std::string_view> names() {
  std::vector<std::string_view> names;
  for (const ParameterInfo& info : parameter_table()) names.push_back(info.name);
  return names;
}

std::string known_names() {
  std::string known;
  for (std::string_view name : names()) known += (known.empty() ? "" : ", ") + std::string(name);
  return known;
}

}  // namespace

void set_parameter(Parameters& parameters, std::string_view name, double value) {
  const ParameterInfo* info = find(name);
  if (info == nullptr) {
    // The nearest name is the one meant; the whole list only helps when no name is near.
    const std::string hint = core::did_you_mean(name, names());
    if (!hint.empty()) throw std::invalid_argument(fmt::format("unknown parameter '{}'{}", name, hint));
    throw std::invalid_argument(fmt::format("unknown parameter '{}' (known: {})", name, known_names()));
  }
  if (!(value >= info->minimum)) {
    throw std::invalid_argument(fmt::format("parameter '{}' must be at least {}, not {}", name, info->minimum, value));
  }
  parameters.*(info->member) = value;
}

void check_parameters(const Parameters& p) {
  if (!(p.stimulus_min < p.stimulus_max)) throw std::invalid_argument("stimulus_min must be below stimulus_max");
  if (!(p.plan_order <= 1)) throw std::invalid_argument("plan_order must be at most 1");
  if (p.plan_sequence != 0 && p.plan_sequence != 1) throw std::invalid_argument("plan_sequence must be 0 or 1");
  if (p.beliefs != 0 && p.beliefs != 1) throw std::invalid_argument("beliefs must be 0 or 1");
  if (!(p.lambda_min <= 1)) throw std::invalid_argument("lambda_min must be at most 1");
  if (!(p.period_min <= p.period_max)) throw std::invalid_argument("period_min must not exceed period_max");
}

void read_parameters(std::string_view text, const std::string& file, Parameters& parameters) {
  const core::TomlDocument document(text, file);
  // The file's other tables belong to other tools; one named a misspelling away from [executive] is meant for it.
  const core::TomlTable top = document.root({"the config file", {"executive"}, core::OtherKeys::RefusedWhenNear});
  const std::optional<core::TomlTable> executive = top.optional_table("executive", {"[executive]", names()});
  if (!executive) return;
  for (const core::TomlString& key : executive->keys()) {
    const double value = executive->number(key.text);
    try {
      set_parameter(parameters, key.text, value);
    } catch (const std::invalid_argument& error) {
      executive->fail(key.text, error.what());
    }
  }
  try {
    check_parameters(parameters);
  } catch (const std::invalid_argument& error) {
    throw core::InputError(executive->where(), error.what());
  }
}

void read_parameters_file(const std::string& path, Parameters& parameters) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(core::SourceLocation{path, 0, 0}, "cannot open the config file");
  std::ostringstream text;
  text << in.rdbuf();
  read_parameters(text.str(), path, parameters);
}

}  // namespace saphari::wm
