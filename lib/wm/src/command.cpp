#include "saphari/wm/command.hpp"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>

#include "saphari/behaviour/table.hpp"
#include "saphari/core/atomic_file.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/core/file_header.hpp"
#include "saphari/core/sha256.hpp"
#include "saphari/trace/metrics.hpp"
#include "saphari/trace/writer.hpp"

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

// Writes every event to the trace and keeps what the metrics need.
class TraceObserver : public Observer {
 public:
  TraceObserver(trace::Writer& writer, bool details, bool keep_metrics)
      : writer_(writer), details_(details), keep_(keep_metrics) {}
  void event(const trace::Event& event) override {
    writer_.write(event);
    if (keep_ && (std::holds_alternative<trace::TrialBegin>(event) || std::holds_alternative<trace::Decision>(event) ||
                  std::holds_alternative<trace::TrialEnd>(event))) {
      metrics_.add(event, "wm-run", ++line_);
    }
  }
  bool wants_details() const override { return details_; }
  trace::Metrics metrics() const { return metrics_.result(); }

 private:
  trace::Writer& writer_;
  bool details_;
  bool keep_;
  trace::MetricsBuilder metrics_;
  std::uint32_t line_ = 0;
};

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
    Scenario scenario = load_scenario(options.files);
    trace::Header header = header_of(options, parameters);
    core::AtomicOutput output(options.output_path);
    trace::Writer writer(output.stream());
    writer.write(header);
    TraceObserver observer(writer, options.details, options.metrics);
    TrialResult total;
    for (std::uint64_t k = 0; k < options.trial_count; ++k) {
      std::uint64_t trial = options.first_trial + k;
      if (options.progress) err << fmt::format("\rwm-run: trial {} of {}", k + 1, options.trial_count) << std::flush;
      TrialResult r = run_trial(scenario, parameters, {trial, options.seed + trial}, &observer);
      if (r.outcome == "time-limit") {
        status = core::ExitCode::LimitReached;
      } else if (r.outcome != "achieved" && status == core::ExitCode::Success) {
        status = core::ExitCode::NoResult;
      }
      total.prolog_seconds += r.prolog_seconds;
      total.world_seconds += r.world_seconds;
      total.executive_seconds += r.executive_seconds;
      if (options.verbosity > 0) {
        err << fmt::format(
            "wm-run: trial {}: {} at t={:.2f} s, {} dispatches, {:.2f} m; prolog {:.1f} ms, world "
            "{:.1f} ms, executive {:.1f} ms (replanning {:.1f} ms)\n",
            trial, r.outcome, r.time, r.dispatches, r.path, 1e3 * r.prolog_seconds, 1e3 * r.world_seconds,
            1e3 * r.executive_seconds, 1e3 * r.planning_seconds);
      }
    }
    if (options.progress) err << '\n';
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
