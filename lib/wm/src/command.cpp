#include "saphari/wm/command.hpp"

#include <fmt/format.h>

#include <charconv>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "saphari/behaviour/table.hpp"
#include "saphari/core/atomic_file.hpp"
#include "saphari/core/budget.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/core/file_header.hpp"
#include "saphari/core/sha256.hpp"
#include "saphari/trace/metrics.hpp"
#include "saphari/trace/writer.hpp"
#include "saphari/wm/check.hpp"

namespace saphari::wm {
using behaviour::write_behaviour_list;

std::pair<std::uint64_t, std::uint64_t> parse_trial_range(const std::string& text) {
  auto colon = text.find(':');
  auto number = [&](std::string_view part) {
    std::uint64_t value = 0;
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (error != std::errc() || end != part.data() + part.size() || part.empty()) {
      throw std::invalid_argument(fmt::format("--trial-range wants A:B with whole numbers, not '{}'", text));
    }
    return value;
  };
  if (colon == std::string::npos) throw std::invalid_argument(fmt::format("--trial-range wants A:B, not '{}'", text));
  std::uint64_t a = number(std::string_view(text).substr(0, colon));
  std::uint64_t b = number(std::string_view(text).substr(colon + 1));
  if (b <= a) throw std::invalid_argument(fmt::format("--trial-range {}: B must exceed A", text));
  return {a, b};
}

std::pair<std::string, double> parse_setting(const std::string& text) {
  auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw std::invalid_argument(fmt::format("--set wants NAME=VALUE, not '{}'", text));
  }
  std::string value = text.substr(equals + 1);
  double number = 0;
  auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (error != std::errc() || end != value.data() + value.size() || value.empty()) {
    throw std::invalid_argument(fmt::format("--set {}: '{}' is not a number", text, value));
  }
  return {text.substr(0, equals), number};
}

namespace {

// Writes each trial's events to the trace once the trial is over, and keeps what the metrics need. A trial is
// held until it ends so that one a stop request cut into (its replanning stopped early) can be left out whole.
class TraceObserver : public Observer {
 public:
  TraceObserver(std::ostream& out, bool details, bool keep_metrics)
      : out_(out), trial_writer_(trial_text_), details_(details), keep_(keep_metrics) {}
  void event(const trace::Event& event) override {
    trial_writer_.write(event);
    if (keep_ && (std::holds_alternative<trace::TrialBegin>(event) || std::holds_alternative<trace::Decision>(event) ||
                  std::holds_alternative<trace::TrialEnd>(event))) {
      trial_decisions_.push_back(event);
    }
  }
  bool wants_details() const override { return details_; }
  void commit_trial() {
    out_ << trial_text_.view();
    for (const trace::Event& event : trial_decisions_) metrics_.add(event, "wm-run", ++line_);
    discard_trial();
  }
  void discard_trial() {
    trial_text_.str({});
    trial_decisions_.clear();
  }
  trace::Metrics metrics() const { return metrics_.result(); }

 private:
  std::ostream& out_;
  std::ostringstream trial_text_;
  trace::Writer trial_writer_;
  bool details_;
  bool keep_;
  std::vector<trace::Event> trial_decisions_;
  trace::MetricsBuilder metrics_;
  std::uint32_t line_ = 0;
};

// A limit or a signal stopped the batch after `done` trials: the trace keeps those, its header saying so, and the
// message says how to run the rest.
core::ExitCode stop_early(const CommandOptions& options, trace::Header header, std::uint64_t done,
                          core::StopReason reason, core::AtomicOutput& output, std::ostream& err) {
  const std::string why(core::describe(reason));
  if (done == 0) {
    err << fmt::format("wm-run: stopped ({}) before the first trial ended: no trace written\n", why);
    return core::ExitCode::LimitReached;
  }
  header.trial_count = done;
  const std::uint64_t end = options.first_trial + options.trial_count;
  const bool rewritten = output.commit_with_first_line(trace::to_line(header));
  err << fmt::format("wm-run: stopped ({}) after {} of {} trials: the trace holds trials {} to {}", why, done,
                     options.trial_count, options.first_trial, options.first_trial + done - 1);
  err << (rewritten ? "" : " (its header, already written, still announces them all)");
  err << fmt::format("; --trial-range {}:{} runs the rest\n", options.first_trial + done, end);
  return core::ExitCode::LimitReached;
}

trace::Header header_of(const CommandOptions& options, const Parameters& parameters) {
  trace::Header header;
  header.tool_version = std::string(core::saphari_version());
  header.seed = options.seed;
  header.first_trial = options.first_trial;
  header.trial_count = options.trial_count;
  auto add = [&](const std::string& role, const std::string& file) {
    header.inputs.push_back({role, file, core::sha256_file_hex(file)});
  };
  for (const std::string& f : options.files.ltm) add("ltm", f);
  for (const std::string& f : options.files.plans) add("plan", f);
  add("world", options.files.world);
  if (!options.files.domain.empty()) add("domain", options.files.domain);
  if (!options.files.problem.empty()) add("problem", options.files.problem);
  if (!options.config_path.empty()) add("config", options.config_path);
  if (!options.files.dialogue.empty()) add("dialogue", options.files.dialogue);
  if (!options.files.policy.empty()) add("policy", options.files.policy);
  for (const ParameterInfo& info : parameter_table()) {
    header.parameters.push_back({std::string(info.name), parameters.*(info.member)});
  }
  return header;
}

}  // namespace

core::ExitCode run_command(const CommandOptions& options, std::ostream& out, std::ostream& err) {
  if (options.list_behaviours) {
    write_behaviour_list(out);
    return core::ExitCode::Success;
  }
  Parameters parameters;
  try {
    if (!options.config_path.empty()) read_parameters_file(options.config_path, parameters);
    for (const auto& [name, value] : options.settings) set_parameter(parameters, name, value);
    check_parameters(parameters);
  } catch (const core::InputError& error) {
    core::report(err, error.diagnostic());
    return core::ExitCode::BadInput;
  } catch (const std::invalid_argument& error) {
    err << "wm-run: " << error.what() << '\n';
    return core::ExitCode::BadUsage;
  }
  if (options.files.dialogue.empty() != options.files.policy.empty()) {
    err << "wm-run: error: --dialogue and --policy go together: the policy must be the dialogue's\n";
    return core::ExitCode::BadUsage;
  }
  core::ExitCode status = core::ExitCode::Success;
  try {
    for (const std::string& f : options.files.ltm) {
      if (f == "-") throw core::InputError({"-", 0, 0}, "inputs must be files (their hashes go in the trace)");
    }
    Scenario scenario = load_scenario(options.files, options.trust_ltm ? ltm::Trust::Trusted : ltm::Trust::Sandboxed);
    if (options.list_variables) {
      write_variables(out, scenario, options.seed);
      return core::ExitCode::Success;
    }
    if (options.check) {
      const std::vector<core::Diagnostic> found = check_variables(scenario);
      for (const core::Diagnostic& d : found) core::report(err, d);
      if (!found.empty()) return core::ExitCode::BadInput;
      if (options.verbosity >= 0) {
        err << fmt::format("wm-run: the files read and agree: {} LTM file{}, {} plan{}, world {}{}\n",
                           options.files.ltm.size(), options.files.ltm.size() == 1 ? "" : "s",
                           options.files.plans.size(), options.files.plans.size() == 1 ? "" : "s", options.files.world,
                           scenario.domain ? ", domain " + scenario.domain->name : "");
      }
      return core::ExitCode::Success;
    }
    trace::Header header = header_of(options, parameters);
    core::AtomicOutput output(options.output_path);
    trace::Writer(output.stream()).write(header);
    TraceObserver observer(output.stream(), options.details, options.metrics);
    // The limits are looked at between trials: a trial is short, and one cut off would not be the trial a run
    // of its seed gives.
    core::Budget budget({options.timeout_seconds, options.memory_bytes});
    std::uint64_t done = 0;
    for (std::uint64_t k = 0; k < options.trial_count && !budget.exhausted_now(); ++k) {
      std::uint64_t trial = options.first_trial + k;
      if (options.progress) err << fmt::format("\rwm-run: trial {} of {}", k + 1, options.trial_count) << std::flush;
      TrialResult r = run_trial(scenario, parameters, {trial, options.seed + trial}, &observer);
      if (core::stop_requested()) {
        observer.discard_trial();  // a signal came during the trial: its replanning may have stopped early
        budget.exhausted_now();
        break;
      }
      observer.commit_trial();
      ++done;
      if (r.outcome == "time-limit") {
        status = core::ExitCode::LimitReached;
      } else if (r.outcome != "achieved" && status == core::ExitCode::Success) {
        status = core::ExitCode::NoResult;
      }
      // Without -v too: a trial that did not achieve says what it waited for, which the trace holds only in bulk.
      if (r.outcome != "achieved" && options.verbosity >= 0) {
        if (options.progress) err << '\n';
        err << fmt::format("wm-run: trial {} ended {} at t={:.2f} s{}\n", trial, r.outcome, r.time,
                           r.waiting_for.empty() ? std::string() : "; it waited for " + r.waiting_for);
      }
      if (options.verbosity > 0) {
        err << fmt::format(
            "wm-run: trial {}: {} at t={:.2f} s, {} dispatches, {:.2f} m; prolog {:.1f} ms, world "
            "{:.1f} ms, executive {:.1f} ms (replanning {:.1f} ms)\n",
            trial, r.outcome, r.time, r.dispatches, r.path, 1e3 * r.prolog_seconds, 1e3 * r.world_seconds,
            1e3 * r.executive_seconds, 1e3 * r.planning_seconds);
      }
    }
    if (options.progress) err << '\n';
    if (done < options.trial_count) return stop_early(options, header, done, budget.stop_reason(), output, err);
    output.commit();
    if (options.metrics) {
      std::ostream& table = output.is_stdout() ? err : out;
      trace::write_metrics(table, observer.metrics(), trace::TableFormat::Text);
    }
  } catch (const core::InputError& error) {
    if (options.progress) err << '\n';
    core::report(err, error.diagnostic());
    return core::ExitCode::BadInput;
  } catch (const core::OutputError& error) {
    err << "wm-run: " << error.what() << '\n';
    return core::ExitCode::BadUsage;
  }
  return status;
}

}  // namespace saphari::wm
