#include "saphari/trace/command.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/plot/chart.hpp"
#include "saphari/trace/check.hpp"
#include "saphari/trace/diff.hpp"
#include "saphari/trace/replay.hpp"
#include "saphari/trace/summary.hpp"
#include "saphari/trace/tree.hpp"

namespace saphari::trace {
namespace {

core::ExitCode metrics_command(const CommandOptions& options) {
  // Opened first, so that an output that cannot be written fails before the inputs are read; committed only
  // once the table is whole.
  core::AtomicOutput output(options.output_path);
  Metrics m = metrics_of_files(options.inputs);
  write_metrics(output.stream(), m, options.format);
  output.commit();
  return core::ExitCode::Success;
}

core::ExitCode summary_command(const CommandOptions& options) {
  core::AtomicOutput output(options.output_path);
  Summary summary = summarize_files(options.inputs);
  if (options.summary_json) {
    write_summary_json(output.stream(), summary);
  } else {
    write_summary(output.stream(), summary,
                  SummaryOptions{.max_entries = options.max_entries, .show_files = options.inputs.size() > 1});
  }
  output.commit();
  return core::ExitCode::Success;
}

core::ExitCode tree_command(const CommandOptions& options) {
  core::AtomicOutput output(options.output_path);
  write_tree_dot(output.stream(), tree_at_file(options.inputs.at(0), {.trial = options.trial, .time = options.at}));
  output.commit();
  return core::ExitCode::Success;
}

core::ExitCode plot_command(const CommandOptions& options, std::ostream& err) {
  if (options.inputs.size() != 1) {
    err << "trace-replay: error: plot reads exactly one trace\n";
    return core::ExitCode::BadUsage;
  }
  core::AtomicOutput output(options.output_path);
  TracePlot plot = plot_trace_file(options.inputs.front(), options.plot);
  if (options.verbosity >= 0) {
    for (const std::string& note : plot.notes) err << "trace-replay: note: " << note << '\n';
  }
  plot::write_svg(output.stream(), plot.chart);
  output.commit();
  return core::ExitCode::Success;
}

core::ExitCode replay_command(const CommandOptions& options, std::ostream& err) {
  bool all_follow = true;
  for (const std::string& path : options.inputs) {
    ReplayReport report = replay_file(path);
    for (const core::Diagnostic& d : report.errors) core::report(err, d);
    all_follow = all_follow && report.consistent();
    if (options.verbosity >= 0)
      err << fmt::format("trace-replay: {}: {} ({} trial{}, {} actions replayed, {} recorded world facts compared)\n",
                         input_name(path), report.consistent() ? "the recorded world follows the actions" : "diverges",
                         report.trials, report.trials == 1 ? "" : "s", report.actions, report.checked);
  }
  return all_follow ? core::ExitCode::Success : core::ExitCode::BadInput;
}

core::ExitCode check_command(const CommandOptions& options, std::ostream& err) {
  bool all_consistent = true;
  for (const std::string& path : options.inputs) {
    std::string name = input_name(path);
    try {
      CheckReport report = check_file(path);
      for (const core::Diagnostic& diagnostic : report.errors) core::report(err, diagnostic);
      if (report.truncated) {
        err << fmt::format("trace-replay: {}: too many errors, the rest is not checked\n", name);
      }
      if (!report.consistent()) {
        all_consistent = false;
        if (options.verbosity >= 0) {
          err << fmt::format("trace-replay: {}: inconsistent ({}{} error{})\n", name,
                             report.truncated ? "more than " : "", report.errors.size(),
                             report.errors.size() == 1 ? "" : "s");
        }
      } else if (options.verbosity >= 0) {
        err << fmt::format("trace-replay: {}: well formed and consistent ({} trial{}, {} events)\n", name,
                           report.trials, report.trials == 1 ? "" : "s", report.events);
      }
    } catch (const core::InputError& error) {
      core::report(err, error.diagnostic());
      all_consistent = false;
    }
  }
  return all_consistent ? core::ExitCode::Success : core::ExitCode::BadInput;
}

core::ExitCode diff_command(const CommandOptions& options, std::ostream& err) {
  if (options.inputs.size() != 2) {
    err << fmt::format("trace-replay: error: diff compares two traces, not {}\n", options.inputs.size());
    return core::ExitCode::BadUsage;
  }
  DiffResult result =
      diff_trace_files(options.inputs[0], options.inputs[1],
                       DiffOptions{.tolerance = options.tolerance, .max_differences = options.max_differences});
  if (options.verbosity >= 0) {
    core::AtomicOutput output(options.output_path);
    write_diff(output.stream(), result);
    output.commit();
  }
  return result.identical() ? core::ExitCode::Success : core::ExitCode::Differ;
}

}  // namespace

core::ExitCode run_command(const CommandOptions& options, std::ostream& err) {
  if (std::count(options.inputs.begin(), options.inputs.end(), "-") > 1) {
    err << "trace-replay: error: standard input ('-') can be read once only\n";
    return core::ExitCode::BadUsage;
  }
  try {
    switch (options.subcommand) {
      case Subcommand::Metrics: return metrics_command(options);
      case Subcommand::Check: return check_command(options, err);
      case Subcommand::Summary: return summary_command(options);
      case Subcommand::Tree: return tree_command(options);
      case Subcommand::Diff: return diff_command(options, err);
      case Subcommand::Replay: return replay_command(options, err);
      case Subcommand::Plot: return plot_command(options, err);
    }
    return core::ExitCode::InternalError;
  } catch (const core::InputError& error) {
    core::report(err, error.diagnostic());
    return core::ExitCode::BadInput;
  } catch (const core::OutputError& error) {
    err << "trace-replay: error: " << error.what() << '\n';
    return core::ExitCode::BadUsage;
  } catch (const std::bad_alloc&) {
    err << "trace-replay: error: out of memory\n";
    return core::ExitCode::LimitReached;
  }
}

}  // namespace saphari::trace
