// trace-replay: reads wm-run traces. Parses flags and calls trace::run_command (see man/trace-replay.1).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <optional>

#include "saphari/core/budget.hpp"
#include "saphari/core/exit_code.hpp"
#include "saphari/core/file_header.hpp"
#include "saphari/trace/command.hpp"
#include "usage.hpp"

int main(int argc, char** argv) {
  using namespace saphari;
  std::ios::sync_with_stdio(false);  // traces of a batch are large; standard input is read line by line
  trace::CommandOptions options;
  CLI::App app{
      "trace-replay: checks and summarizes wm-run traces and computes their decision metrics (see man trace-replay)"};
  app.set_version_flag("--version", std::string("trace-replay ") + std::string(core::saphari_version()));
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "print errors only");

  CLI::App* metrics = app.add_subcommand("metrics", "the decision table of the seed's Figures 6-7 over the traces");
  metrics->add_option("traces", options.inputs, "trace files ('-': standard input)")->required();
  metrics->add_option("-o,--output", options.output_path, "table file to write ('-': standard output)");
  std::string format = "text";
  metrics->add_option("--format", format, "table format")->check(CLI::IsMember({"text", "tsv"}));
  metrics->add_flag("-q,--quiet", quiet, "print errors only");

  CLI::App* check = app.add_subcommand("check", "checks that traces are well formed and consistent");
  check->add_option("traces", options.inputs, "trace files ('-': standard input)")->required();
  check->add_flag("-q,--quiet", quiet, "print errors only");

  CLI::App* summary = app.add_subcommand("summary", "what the executive did, per trial, for a person to read");
  summary->add_option("traces", options.inputs, "trace files ('-': standard input)")->required();
  summary->add_option("-o,--output", options.output_path, "summary file to write ('-': standard output)");
  summary->add_option("--entries", options.max_entries, "entries shown per list (0: all)")
      ->check(usage::whole_number());
  summary->add_option("--format", format, "summary format")->check(CLI::IsMember({"text", "json"}));
  summary->add_flag("-q,--quiet", quiet, "print errors only");

  CLI::App* tree = app.add_subcommand("tree", "the WM tree of a trial at a moment, as Graphviz DOT (Figure 8)");
  std::string tree_trace;
  tree->add_option("trace", tree_trace, "trace file ('-': standard input)")->required();
  tree->add_option("--at", options.at, "the moment, virtual seconds")->required()->check(usage::non_negative_number());
  tree->add_option("--trial", options.trial, "the trial (default 0)")->check(usage::whole_number());
  tree->add_option("-o,--output", options.output_path, "DOT file to write ('-': standard output)");
  tree->add_flag("-q,--quiet", quiet, "print errors only");
  CLI::App* diff = app.add_subcommand("diff", "compares two traces event by event; exits 1 when they differ");
  diff->add_option("traces", options.inputs, "the two trace files ('-': standard input)")->required()->expected(2);
  diff->add_option("--tolerance", options.tolerance, "numbers closer than this (absolute or relative) are equal")
      ->check(usage::non_negative_number());
  diff->add_option("--max-differences", options.max_differences, "differences shown (0: all)")
      ->check(usage::whole_number());
  diff->add_flag("-q,--quiet", quiet, "print nothing: the exit status says whether they differ");
  CLI::App* replay = app.add_subcommand(
      "replay", "replays the world's holdings, slot flags and robot place from the actions; checks the recorded ones");
  replay->add_option("traces", options.inputs, "trace files ('-': standard input)")->required();
  replay->add_flag("-q,--quiet", quiet, "print errors only");

  CLI::App* plot = app.add_subcommand("plot", "1/e and mu of chosen nodes over time as an SVG chart (Figure 15)");
  plot->add_option("trace", options.inputs, "trace file ('-': standard input)")->required()->expected(1);
  plot->add_option("-o,--output", options.output_path, "SVG file to write ('-': standard output)");
  plot->add_option("--nodes", options.plot.nodes, "node ids to plot, comma-separated")
      ->delimiter(',')
      ->check(usage::whole_number());
  plot->add_option("--match", options.plot.patterns, "plot the nodes whose text matches (glob or substring)");
  std::uint64_t plot_trial = 0;
  CLI::Option* plot_trial_option =
      plot->add_option("--trial", plot_trial, "trial number (default: the first)")->check(usage::whole_number());
  std::string plot_value = "both";
  plot->add_option("--value", plot_value, "what to plot")->check(CLI::IsMember({"emphasis", "mu", "both"}));
  plot->add_flag("-q,--quiet", quiet, "print errors only");
  if (std::optional<int> status = usage::parse(app, argc, argv, "trace-replay", std::cerr)) return *status;
  options.subcommand = check->parsed()     ? trace::Subcommand::Check
                       : summary->parsed() ? trace::Subcommand::Summary
                       : tree->parsed()    ? trace::Subcommand::Tree
                       : plot->parsed()    ? trace::Subcommand::Plot
                       : replay->parsed()  ? trace::Subcommand::Replay
                                           : trace::Subcommand::Metrics;
  if (tree->parsed()) options.inputs = {tree_trace};
  options.summary_json = summary->parsed() && format == "json";
  if (diff->parsed()) options.subcommand = trace::Subcommand::Diff;
  options.format = format == "tsv" ? trace::TableFormat::Tsv : trace::TableFormat::Text;
  options.verbosity = quiet ? -1 : 0;
  if (plot_trial_option->count() > 0) options.plot.trial = plot_trial;
  options.plot.value = plot_value == "emphasis" ? trace::PlotValue::Emphasis
                       : plot_value == "mu"     ? trace::PlotValue::Mu
                                                : trace::PlotValue::Both;
  core::install_exit_signal_handlers();  // a signal ends it at once, leaving no temporary file behind
  try {
    return core::to_int(trace::run_command(options, std::cerr));
  } catch (const std::exception& error) {
    std::cerr << "trace-replay: internal error: " << error.what() << '\n';
    return core::to_int(core::ExitCode::InternalError);
  }
}
