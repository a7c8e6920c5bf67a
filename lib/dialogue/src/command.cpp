#include "saphari/dialogue/command.hpp"

#include <fmt/format.h>

#include <sstream>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/budget.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/core/file_header.hpp"
#include "saphari/dialogue/dialogue.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/pomdp/cassandra.hpp"
#include "saphari/pomdp/policy.hpp"
#include "saphari/pomdp/solver.hpp"

namespace saphari::dialogue {
namespace {

constexpr std::string_view tool = "dialogue-solve";

bool is_dialogue_file(const std::string& path) { return path.size() > 5 && path.ends_with(".toml"); }

std::vector<TaskSignature> tasks_of_domain(const std::string& path) {
  const htn::Domain domain = htn::read_domain_file(path);
  std::vector<TaskSignature> tasks;
  for (const htn::Task& task : domain.tasks)
    if (!task.auxiliary) tasks.push_back({task.name, task.parameter_types.size()});
  return tasks;
}

// The model to work on: a dialogue graph compiled, or a Cassandra file read; warnings reported. With a horizon,
// the time-unrolled model (pomdp::unroll_horizon), whose discount may be 1.
pomdp::Model load_model(const CommandOptions& options, std::ostream& err) {
  pomdp::Model model;
  std::vector<core::Diagnostic> warnings;
  if (is_dialogue_file(options.model_path)) {
    Options dialogue_options;
    if (!options.domain_path.empty()) dialogue_options.known_tasks = tasks_of_domain(options.domain_path);
    Model dialogue = read_dialogue_file(options.model_path, dialogue_options);
    model = std::move(dialogue.pomdp);
    warnings = std::move(dialogue.warnings);
    if (model.discount >= 1 && options.horizon == 0)
      throw core::InputError(model.discount_location.file.empty() ? model.source : model.discount_location,
                             "discount 1 needs a finite horizon (--horizon N)");
  } else {
    pomdp::CassandraResult result =
        pomdp::read_cassandra_file(options.model_path, {.finite_horizon = options.horizon > 0});
    model = std::move(result.model);
    warnings = std::move(result.warnings);
  }
  if (options.verbosity >= 0)
    for (const core::Diagnostic& warning : warnings) core::report(err, warning);
  if (options.horizon > 0) model = pomdp::unroll_horizon(model, options.horizon);
  return model;
}

std::string header(const CommandOptions& options, std::string_view format) {
  return core::header_line(
      {std::string(format), 1, std::string(tool), std::string(core::saphari_version()), options.seed}, "#");
}

std::string progress_line(const pomdp::Progress& p) {
  return fmt::format("{:7.1f} s  lower {:.6g}  upper {:.6g}  gap {:.3g}  vectors {}  points {}  trials {}", p.seconds,
                     p.lower, p.upper, p.upper - p.lower, p.vectors, p.points, p.trials);
}

core::ExitCode solve_command(const CommandOptions& options, std::ostream& err) {
  core::AtomicOutput output(options.output_path);
  const pomdp::Model model = load_model(options, err);
  pomdp::SolverOptions solver{.precision = options.precision,
                              .timeout_seconds = options.timeout_seconds,
                              .memory_bytes = options.memory_megabytes * 1024 * 1024,
                              .max_vectors = options.max_vectors,
                              .max_trials = options.max_trials,
                              .progress_interval_seconds = 1,
                              .horizon = options.horizon};
  bool line_open = false;
  pomdp::ProgressCallback progress;
  if (options.verbosity > 0 || (options.verbosity == 0 && options.progress_on_terminal)) {
    progress = [&](const pomdp::Progress& p) {
      if (options.verbosity > 0) {
        err << progress_line(p) << '\n';
      } else {
        err << '\r' << progress_line(p) << std::flush;
        line_open = true;
      }
    };
  }
  core::install_stop_signal_handlers();
  core::Budget clock;
  pomdp::Solution solution = pomdp::solve(model, solver, progress);
  const double seconds = clock.elapsed_seconds();
  if (line_open) err << '\n';
  const pomdp::SolveStatus status = solution.status;
  const std::size_t trials = solution.trials;
  pomdp::Policy policy = pomdp::make_policy(model, std::move(solution));
  if (options.format == PolicyFormat::Alpha) {
    pomdp::write_alpha(output.stream(), policy);
  } else {
    pomdp::write_policy(output.stream(), policy, header(options, "saphari-policy"));
  }
  output.commit();
  if (options.verbosity >= 0)
    err << fmt::format("{}: {}: lower {:.6g}, upper {:.6g} at b0 (gap {:.3g}); {} vector{}, {} trial{}, {:.2f} s\n",
                       tool, pomdp::describe(status), policy.lower, policy.upper, policy.upper - policy.lower,
                       policy.vectors.size(), policy.vectors.size() == 1 ? "" : "s", trials, trials == 1 ? "" : "s",
                       seconds);
  return status == pomdp::SolveStatus::Converged ? core::ExitCode::Success : core::ExitCode::LimitReached;
}

core::ExitCode compile_command(const CommandOptions& options, std::ostream& err) {
  core::AtomicOutput output(options.output_path);
  if (!is_dialogue_file(options.model_path))
    throw core::InputError({options.model_path, 0, 0}, "compile reads a dialogue graph (a .toml file)");
  CommandOptions untimed = options;
  untimed.horizon = 0;  // compile writes the model as written, not unrolled
  const pomdp::Model model = load_model(untimed, err);
  pomdp::write_cassandra(output.stream(), model);
  output.commit();
  if (options.verbosity >= 0)
    err << fmt::format("{}: {} states, {} actions, {} observations\n", tool, model.state_count(), model.action_count(),
                       model.observation_count());
  return core::ExitCode::Success;
}

pomdp::Policy load_policy(const CommandOptions& options, const pomdp::Model& model) {
  pomdp::Policy policy = pomdp::read_policy_file(options.policy_path);
  pomdp::check_policy_matches(policy, model, options.policy_path);
  return policy;
}

core::ExitCode simulate_command(const CommandOptions& options, std::ostream& err) {
  core::AtomicOutput output(options.output_path);
  const pomdp::Model model = load_model(options, err);
  const pomdp::Policy policy = load_policy(options, model);
  std::size_t steps = options.steps;
  if (steps == 0 && options.horizon > 0) steps = options.horizon;
  core::install_stop_signal_handlers();
  const pomdp::SimulationResult result = pomdp::simulate(
      model, policy,
      {.runs = options.runs,
       .steps = steps,
       .seed = options.seed,
       .limits = {.timeout_seconds = options.timeout_seconds, .memory_bytes = options.memory_megabytes * 1024 * 1024}});
  if (result.runs == 0) {
    err << fmt::format("{}: stopped ({}) before the first run ended: nothing written\n", tool,
                       core::describe(result.stopped));
    return core::ExitCode::LimitReached;
  }
  std::ostream& out = output.stream();
  out << header(options, "saphari-simulation") << '\n';
  out << fmt::format("runs {}\nsteps {}\nmean {:.6f}\nstandard-error {:.6f}\nconfidence-95 {:.6f} {:.6f}\n",
                     result.runs, result.steps, result.mean, result.standard_error, result.confidence_low,
                     result.confidence_high);
  out << fmt::format("policy-bounds {:.6f} {:.6f}\n", policy.lower, policy.upper);
  output.commit();
  if (options.verbosity >= 0)
    err << fmt::format("{}: mean discounted reward {:.4f} (95% interval {:.4f} to {:.4f}) over {} runs of {} steps\n",
                       tool, result.mean, result.confidence_low, result.confidence_high, result.runs, result.steps);
  if (result.stopped != core::StopReason::None) {
    err << fmt::format("{}: stopped ({}) after {} of {} runs\n", tool, core::describe(result.stopped), result.runs,
                       options.runs);
    return core::ExitCode::LimitReached;
  }
  return core::ExitCode::Success;
}

core::ExitCode graph_command(const CommandOptions& options, std::ostream& err) {
  core::AtomicOutput output(options.output_path);
  const pomdp::Model model = load_model(options, err);
  const pomdp::Policy policy = load_policy(options, model);
  pomdp::write_policy_graph(output.stream(), model, policy, {.max_nodes = options.max_nodes});
  output.commit();
  return core::ExitCode::Success;
}

}  // namespace

core::ExitCode run_command(const CommandOptions& options, std::ostream& err) {
  try {
    switch (options.subcommand) {
      case Subcommand::Solve: return solve_command(options, err);
      case Subcommand::Compile: return compile_command(options, err);
      case Subcommand::Simulate: return simulate_command(options, err);
      case Subcommand::Graph: return graph_command(options, err);
    }
    return core::ExitCode::InternalError;
  } catch (const core::InputError& error) {
    core::report(err, error.diagnostic());
    return core::ExitCode::BadInput;
  } catch (const core::OutputError& error) {
    err << tool << ": error: " << error.what() << '\n';
    return core::ExitCode::BadUsage;
  } catch (const std::bad_alloc&) {
    err << tool << ": error: out of memory\n";
    return core::ExitCode::LimitReached;
  }
}

}  // namespace saphari::dialogue
