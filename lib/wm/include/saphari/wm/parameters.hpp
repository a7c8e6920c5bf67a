#pragma once
/// Every constant of the executive (DESIGN §4), with its default, settable by a flag of wm-run
/// (`--set k_p=6`) and by a TOML config (`--config run.toml`, keys of an `[executive]` table), and recorded in
/// the trace's header.
///
///     wm::Parameters parameters;                       // the defaults below
///     wm::read_parameters_file("run.toml", parameters);  // then the file's values
///     wm::set_parameter(parameters, "k_p", 6.0);          // then the flags'

#include <string>
#include <string_view>
#include <vector>

namespace saphari::wm {

struct Parameters {
  // Bottom-up: lambda = 0.1 + 0.9 (a - a_min) / (a_max - a_min), clipped to [lambda_min, 1].
  double stimulus_min = 0.2;  ///< a_min, m (SAPHARI's value)
  double stimulus_max = 2.0;  ///< a_max, m (SAPHARI's value)
  double lambda_min = 0.1;
  // Top-down.
  double k_g = 1.0;                 ///< added to a task's mu when one of its subgoals is accomplished
  double k_p = 4.0;                 ///< added to the mu of a plan's next step when it becomes next
  double plan_decay = 5.0;          ///< k_p lost per second while the step waits (SAPHARI: 1 per 0.2 s)
  double supervision_period = 0.2;  ///< s between two plan-guidance updates (the decay's steps)
  double plan_order = 1.0;          ///< a plan step k steps after its plan's next one has mu times plan_order^k
  double plan_sequence = 0;         ///< 1: a plan step is released only once its agents' earlier steps are done
  // Clocks.
  double period_min = 0.01;  ///< s
  double period_max = 1.0;   ///< s
  double tick = 0.01;        ///< s of virtual time per executive cycle
  // Contention.
  double hold_cycles = 3;  ///< cycles a winner must hold before it is dispatched
  // Situation assessment (m).
  double at_tolerance = 0.05;
  double near_distance = 0.6;
  double reach = 0.6;
  double sensing_range = 0;  ///< the robot sees objects within it (m); 0: everything
  /// Perspective taking, 1 (on) or 0 (`wm-run --no-beliefs`): the humans' beliefs that situation assessment
  /// keeps (`H.knows(O.at(L))`, `H.diverges(O)`) are working-memory variables, and a replan plans with them.
  double beliefs = 1;
  // Behaviours.
  double manipulation_time = 1.0;    ///< s that pick and place take
  double clean_time = 3.0;           ///< s that cleaning a slot takes (the robot's or a human's)
  double glue_time = 3.0;            ///< s that gluing a slot takes
  double attach_time = 4.0;          ///< s that attaching a bracket takes
  double inform_time = 2.0;          ///< s that telling a human where an object is takes (inform)
  double point_time = 1.0;           ///< s that pointing at an object for a human takes (point)
  double motion_iterations = 20000;  ///< RRTConnect's bound per move
  // Runs.
  double time_limit = 600;  ///< s of virtual time before a trial ends "time-limit"
  double stuck_time = 20;   ///< s with nothing released, running or to expand before a trial ends "stuck"
  double max_replans = 3;   ///< plan-level repairs allowed in a trial before it ends "failed"
  // A repair's search is bounded by nodes, which every machine counts alike; a wall-clock bound would make the
  // trace of a trial whose repair reaches it depend on the machine, so it is off unless asked for.
  double replan_nodes = 200000;  ///< search nodes the planner may expand for one repair
  double replan_timeout = 0;     ///< wall s the planner may take for one repair; 0: no limit
};

struct ParameterInfo {
  std::string_view name;
  double Parameters::*member;
  std::string_view meaning;
  double minimum;  ///< values below are refused
};

/// Every parameter, in the order the trace header lists them: the names the flags, the config and the trace use.
const std::vector<ParameterInfo>& parameter_table();

/// Sets one parameter by name. Throws std::invalid_argument naming the parameter when the name is unknown (with
/// the nearest name, `unknown parameter 'plan_ordr' (did you mean 'plan_order'?)`, or the list of names when none is
/// near) or the value below its minimum (the caller turns it into a usage or input error).
void set_parameter(Parameters& parameters, std::string_view name, double value);

/// Reads the `[executive]` table of a TOML file (other tables are left to their owners, but one whose name is
/// near `executive` is taken for a misspelling of it). Throws core::InputError, as core::TomlTable words it: at the
/// key for an unknown key (`unknown key 'plan_ordr' in [executive] (did you mean 'plan_order'?)`), at the value for one
/// that is no number or out of range, at the table for parameters that contradict each other, and at toml++'s location
/// for malformed TOML.
void read_parameters_file(const std::string& path, Parameters& parameters);
/// The same for the text of a file read from `file` (the name the locations carry).
void read_parameters(std::string_view text, const std::string& file, Parameters& parameters);

/// Checks relations between parameters (stimulus_min < stimulus_max, period_min <= period_max, ...). Throws
/// std::invalid_argument.
void check_parameters(const Parameters& parameters);

}  // namespace saphari::wm
