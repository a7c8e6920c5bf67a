#include "usage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "saphari/core/edit_distance.hpp"
#include "saphari/core/exit_code.hpp"

namespace saphari::usage {
namespace {

// A number as strtod reads it, the whole text used, finite.
std::optional<double> read_number(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) return std::nullopt;
  return value;
}

bool is_whole(const std::string& text) {
  if (text.empty() || text.size() > 19) return false;  // 19 digits always fit in 64 bits
  for (char c : text)
    if (c < '0' || c > '9') return false;
  return true;
}

std::string number_check(const std::string& text, bool allow_zero) {
  const std::optional<double> value = read_number(text);
  if (!value || *value < 0 || (!allow_zero && *value == 0)) {
    return fmt::format("'{}' is not a number {}", text, allow_zero ? ">= 0" : "> 0");
  }
  return {};
}

std::string whole_check(const std::string& text, bool allow_zero) {
  if (!is_whole(text) || (!allow_zero && std::strtoull(text.c_str(), nullptr, 10) == 0)) {
    return fmt::format("'{}' is not a whole number {}", text, allow_zero ? ">= 0" : ">= 1");
  }
  return {};
}

// Every option name of the app and its subcommands, long ones with their dashes.
void collect_names(const CLI::App& app, std::vector<std::string>& names) {
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) collect_names(*sub, names);
}

// The closest other name within a third of the word's length, as " (did you mean 'X'?)", or "". The word itself
// is never suggested: when it is a name, it was refused where it was given, and the caller says why.
std::string nearest(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_distance = word.size() / 3 + 1;
  for (const std::string& name : names) {
    const std::size_t d = core::edit_distance(word, name);
    if (d > 0 && d < best_distance) best = name, best_distance = d;
  }
  return best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best);
}

bool has_option(const CLI::App& app, const std::string& name) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& long_name : option->get_lnames()) names.push_back("--" + long_name);
    for (const std::string& short_name : option->get_snames()) names.push_back("-" + short_name);
  }
  return std::find(names.begin(), names.end(), name) != names.end();
}

// An option that exists, given where it is not taken: before the subcommand that takes it, or to a subcommand
// that does not. Empty when no subcommand takes it.
std::string misplaced_option(const std::string& option, const CLI::App& app) {
  std::vector<std::string> owners;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (has_option(*sub, option)) owners.push_back(sub->get_name());
  if (owners.empty()) return {};
  const std::vector<CLI::App*> given = app.get_subcommands();
  if (given.empty()) return fmt::format("option '{}' of {} without its subcommand", option, fmt::join(owners, ", "));
  const std::string& subcommand = given.front()->get_name();
  if (std::find(owners.begin(), owners.end(), subcommand) != owners.end()) {
    return fmt::format("option '{}' before the subcommand: write it after '{}'", option, subcommand);
  }
  return fmt::format("{} takes no option '{}' (only {} {})", subcommand, option, fmt::join(owners, ", "),
                     owners.size() == 1 ? "does" : "do");
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

std::string after(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : std::string();
}

// CLI11's message, reworded as one line a user can act on.
std::string describe(const CLI::ParseError& error, const CLI::App& app, int argc, char** argv) {
  const std::string message = error.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&error)) {
    std::string words = after(message, "The following argument was not expected: ");
    if (words.empty()) words = after(message, "The following arguments were not expected: ");
    // CLI11 lists the extras last given first, and an option's value as an extra of its own: the mistake to
    // name is the option given first, else the first word.
    std::vector<std::string> extras;
    for (std::size_t start = 0; start < words.size();) {
      const std::size_t space = std::min(words.find(' ', start), words.size());
      extras.push_back(words.substr(start, space - start));
      start = space + 1;
    }
    std::string first = extras.empty() ? std::string() : extras.back();
    for (int i = argc - 1; i >= 1; --i) {
      const std::string word = argv[i];
      if (word.size() > 1 && word.front() == '-' && std::find(extras.begin(), extras.end(), word) != extras.end())
        first = word;
    }
    if (!first.empty() && first.front() == '-') {
      std::vector<std::string> names;
      collect_names(app, names);
      const std::string bare = first.substr(0, first.find('='));
      if (std::string misplaced = misplaced_option(bare, app); !misplaced.empty()) return misplaced;
      return fmt::format("unknown option '{}'{}", bare, nearest(bare, names));
    }
    return fmt::format("unexpected argument '{}'", first);
  }
  if (dynamic_cast<const CLI::RequiredError*>(&error)) {
    // A misspelt option is the likelier mistake than the argument CLI11 found missing: name it first.
    std::vector<std::string> names;
    collect_names(app, names);
    for (int i = 1; i < argc; ++i) {
      const std::string word = std::string(argv[i]).substr(0, std::string(argv[i]).find('='));
      const bool looks_like_option =
          word.rfind("--", 0) == 0 || (word.size() == 2 && std::isalpha(word[1]) && word[0] == '-');
      if (looks_like_option && word != "--" && std::find(names.begin(), names.end(), word) == names.end()) {
        return fmt::format("unknown option '{}'{}", word, nearest(word, names));
      }
    }
  }
  if (dynamic_cast<const CLI::RequiredError*>(&error) && message.find(" is required") != std::string::npos &&
      message.find("subcommand") == std::string::npos) {
    const std::string name = message.substr(0, message.find(" is required"));
    const CLI::Option* option = app.get_option_no_throw(name);
    for (const CLI::App* sub : app.get_subcommands())
      if (!option) option = sub->get_option_no_throw(name);
    if (option && !option->get_description().empty()) {
      return fmt::format("missing {} ({})", name, option->get_description());
    }
    return fmt::format("missing {}", name);
  }
  if (dynamic_cast<const CLI::RequiredError*>(&error) && message.find("subcommand") != std::string::npos) {
    const std::vector<std::string> names = subcommand_names(app);
    const std::string list = fmt::format("{}", fmt::join(names, ", "));
    for (int i = 1; i < argc; ++i) {
      const std::string word = argv[i];
      if (!word.empty() && word.front() != '-') {
        return fmt::format("unknown subcommand '{}'{}: one of {}", word, nearest(word, names), list);
      }
    }
    return fmt::format("a subcommand is required: one of {}", list);
  }
  if (dynamic_cast<const CLI::ConversionError*>(&error)) {
    const std::string rest = after(message, "Could not convert: ");
    const std::size_t equals = rest.find(" = ");
    if (equals != std::string::npos) {
      return fmt::format("{}: '{}' is not a value it takes", rest.substr(0, equals), rest.substr(equals + 3));
    }
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
    // "NAME: N required TYPE missing": an option without its value, or too few positional arguments.
    const std::size_t colon = message.find(": ");
    const std::size_t required = message.find(" required ");
    if (colon != std::string::npos && required != std::string::npos && message.find(" missing") != std::string::npos) {
      const std::string name = message.substr(0, colon);
      if (name.front() == '-') return fmt::format("{} needs a value", name);
      return fmt::format("{}: {} more expected", name, message.substr(colon + 2, required - colon - 2));
    }
    // "NAME: At least N required but received M" (or At Most).
    const std::size_t received = message.find(" required but received ");
    if (colon != std::string::npos && received != std::string::npos) {
      std::string count = message.substr(colon + 2, received - colon - 2);
      for (const char* word : {"At least ", "At Most "})
        if (count.rfind(word, 0) == 0) count = count.substr(std::string(word).size());
      return fmt::format("{}: {} expected, {} given", message.substr(0, colon), count,
                         message.substr(received + std::string(" required but received ").size()));
    }
  }
  if (dynamic_cast<const CLI::ValidationError*>(&error)) {
    // IsMember says "VALUE not in {a,b}".
    const std::size_t colon = message.find(": ");
    const std::size_t not_in = message.find(" not in {");
    if (colon != std::string::npos && not_in != std::string::npos && not_in > colon) {
      const std::string value = message.substr(colon + 2, not_in - colon - 2);
      std::string set = message.substr(not_in + 9);
      if (!set.empty() && set.back() == '}') set.pop_back();
      std::vector<std::string> members;
      for (std::size_t start = 0; start <= set.size();) {
        const std::size_t comma = std::min(set.find(',', start), set.size());
        members.push_back(set.substr(start, comma - start));
        start = comma + 1;
      }
      return fmt::format("{}: '{}' is not one of {}{}", message.substr(0, colon), value, fmt::join(members, ", "),
                         nearest(value, members));
    }
  }
  std::string text = message;
  if (!text.empty()) text.front() = static_cast<char>(std::tolower(static_cast<unsigned char>(text.front())));
  return text;
}

// The command a user asks for help: the tool, and the subcommand when one was named.
std::string help_command(const CLI::App& app, std::string_view tool) {
  for (const CLI::App* sub : app.get_subcommands()) return fmt::format("{} {} --help", tool, sub->get_name());
  return fmt::format("{} --help", tool);
}

}  // namespace

CLI::Validator non_negative_number() {
  return CLI::Validator([](std::string& text) { return number_check(text, true); }, "NONNEGATIVE");
}
CLI::Validator positive_number() {
  return CLI::Validator([](std::string& text) { return number_check(text, false); }, "POSITIVE");
}
CLI::Validator whole_number() {
  return CLI::Validator([](std::string& text) { return whole_check(text, true); }, "WHOLE");
}
CLI::Validator positive_whole_number() {
  return CLI::Validator([](std::string& text) { return whole_check(text, false); }, "WHOLE>=1");
}

std::optional<int> parse(CLI::App& app, int argc, char** argv, std::string_view tool, std::ostream& err) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::Success& help_or_version) {
    return app.exit(help_or_version);  // prints the help or the version on standard output
  } catch (const CLI::ParseError& error) {
    err << fmt::format("{}: error: {}; see {}\n", tool, describe(error, app, argc, argv), help_command(app, tool));
    return core::to_int(core::ExitCode::BadUsage);
  }
}

}  // namespace saphari::usage
