#pragma once
/// A solved policy: the alpha vectors of the lower bound with the action each starts, the bounds reached at b0,
/// and the entity names of the model it was solved for, so that a reader can refuse a policy for another model.
///
/// The file (`saphari-policy 1`, see saphari-formats(5)):
///
///     # saphari-policy 1 dialogue-solve 0.1.0 seed=0
///     states 2 tiger-left tiger-right
///     actions 3 listen open-left open-right
///     observations 2 tiger-left tiger-right
///     discount 0.95
///     bounds 19.3713 19.3715 converged
///     vectors 5
///     vector listen 19.1 19.6
///     ...
///
/// Also written: pomdp-solve's `.alpha` format (an action index line, then the vector) and the policy graph as
/// Graphviz DOT. Acting with a policy is choosing the action of the vector best at the current belief.
/// Deliberately not here: finite-state controllers solved as such, per-step (non-stationary) policies.

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "saphari/core/budget.hpp"
#include "saphari/pomdp/model.hpp"
#include "saphari/pomdp/solver.hpp"

namespace saphari::pomdp {

struct Policy {
  std::vector<std::string> states, actions, observations;
  double discount = 0;
  double lower = 0;
  double upper = 0;
  std::string status;  ///< what stopped the solver (describe(SolveStatus))
  std::vector<AlphaVector> vectors;
  /// Where the reader found the states, actions and observations lines (for "solved for another model").
  core::SourceLocation states_at, actions_at, observations_at;

  /// The action to take at belief: that of the best vector (ties: the first).
  std::size_t action(const Vector& belief) const { return vectors[best_vector(vectors, belief)].action; }
};

Policy make_policy(const Model& model, Solution solution);

/// Writes the policy, opened by the header line `header` (core::header_line with "#").
void write_policy(std::ostream& out, const Policy& policy, const std::string& header);
/// pomdp-solve's format: per vector, the action's index on a line, the values on the next, a blank line.
void write_alpha(std::ostream& out, const Policy& policy);

/// Reads a policy file; throws core::InputError at the offending token.
Policy read_policy(std::istream& in, const std::string& file_name);
Policy read_policy_file(const std::string& path);

/// Throws core::InputError (at the policy's names line, or `policy_file`) when the policy was not solved for this
/// model: other names or counts.
void check_policy_matches(const Policy& policy, const Model& model, const std::string& policy_file);

struct GraphOptions {
  std::size_t max_nodes = 200;    ///< a larger graph is cut there, with a note in the DOT file
  double min_probability = 1e-9;  ///< observations less likely than this are left out
};

/// The policy graph from b0: a node per vector reached (labelled with its action), an edge per observation
/// to the node best at the successor belief. Each node is expanded from the first belief that reached it.
void write_policy_graph(std::ostream& out, const Model& model, const Policy& policy, const GraphOptions& options);

struct SimulationOptions {
  std::size_t runs = 1000;
  std::size_t steps = 0;  ///< per run; 0: until discount^t falls below 1e-6 (or the horizon)
  std::uint64_t seed = 0;
  core::BudgetLimits limits{};  ///< time and memory, looked at between runs (SIGINT/SIGTERM too)
};

struct SimulationResult {
  std::size_t runs = 0;
  std::size_t steps = 0;
  double mean = 0;  ///< mean discounted reward from b0
  double standard_error = 0;
  double confidence_low = 0, confidence_high = 0;     ///< 95%, normal approximation
  core::StopReason stopped = core::StopReason::None;  ///< a limit or a signal ended it before options.runs
};

/// Runs the policy in the model: the state drawn from b0, then each step the policy's action at the belief,
/// the next state and the observation drawn, the belief updated. Deterministic for a seed. A limit or a signal
/// ends it after the runs done (`runs` says how many; none when it came before the first ended).
SimulationResult simulate(const Model& model, const Policy& policy, const SimulationOptions& options);

}  // namespace saphari::pomdp
