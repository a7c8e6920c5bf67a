// Every tool's command line, read from its own --help: each unknown option, each bad number and each choice
// outside its set ends with exit 31 and one line naming the mistake and the help to read.

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test.hpp"

namespace saphari {
namespace {

struct Tool {
  std::string name;
  std::string executable;
  std::vector<std::string> subcommands;  // empty: none
};

const std::vector<Tool>& tools() {
  static const std::vector<Tool> all{
      {"hatp-plan", HATP_PLAN_EXECUTABLE, {}},
      {"wm-run", WM_RUN_EXECUTABLE, {}},
      {"dialogue-solve", DIALOGUE_SOLVE_EXECUTABLE, {"solve", "compile", "simulate", "graph"}},
      {"trace-replay", TRACE_REPLAY_EXECUTABLE, {"metrics", "check", "summary", "tree", "diff", "replay", "plot"}},
  };
  return all;
}

// An option as --help lists it: its long name, its type (FLOAT:NONNEGATIVE, UINT:WHOLE, TEXT:{a,b}, or empty for
// a flag) and whether it is required.
struct ListedOption {
  std::string name;
  std::string type;
  bool required = false;
};

struct Listing {
  std::vector<ListedOption> options;
  std::vector<std::string> positional_fillers;  // one "x" per required positional value
};

Listing read_help(const std::string& help) {
  Listing listing;
  std::istringstream in(help);
  std::string section;
  const std::regex entry(R"(^  (\S+)(?: (\S+))?(.*)$)");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == ':' && line[0] != ' ') {
      section = line;
      continue;
    }
    std::smatch m;
    if (!std::regex_match(line, m, entry) || line.rfind("   ", 0) == 0) continue;
    const std::string rest = m[3];
    if (section == "Positionals:") {
      if (rest.find("REQUIRED") == std::string::npos) continue;
      std::smatch count;
      const int n = std::regex_search(rest, count, std::regex(R"( x (\d+))")) ? std::stoi(count[1]) : 1;
      for (int i = 0; i < n; ++i) listing.positional_fillers.push_back("x");
    } else if (section == "Options:") {
      std::string names = m[1];
      std::string name = names.substr(names.rfind(',') == std::string::npos ? 0 : names.rfind(',') + 1);
      std::string type = m[2];
      if (type.empty() || !std::isupper(static_cast<unsigned char>(type[0]))) type.clear();
      listing.options.push_back({name, type, rest.find("REQUIRED") != std::string::npos});
    }
  }
  return listing;
}

class UsageCli : public test::CliTest {
 protected:
  // Every (tool, subcommand) with its --help read.
  struct Command {
    const Tool* tool;
    std::string subcommand;
    Listing listing;
    std::string prefix() const { return subcommand.empty() ? "" : subcommand + " "; }
  };

  std::vector<Command> commands() const {
    std::vector<Command> all;
    for (const Tool& tool : tools()) {
      std::vector<std::string> subs = tool.subcommands;
      if (subs.empty()) subs.push_back("");
      for (const std::string& sub : subs) {
        const test::ToolRun help = run(tool.executable, sub + " --help");
        EXPECT_EQ(help.status, 0) << tool.name << " " << sub;
        all.push_back({&tool, sub, read_help(help.out)});
      }
    }
    return all;
  }

  // The arguments that satisfy the command's requirements, but `except`: filler positionals, 1 for required options.
  static std::string required_arguments(const Command& command, const std::string& except) {
    std::string arguments;
    for (const ListedOption& option : command.listing.options)
      if (option.required && option.name != except) arguments += " " + option.name + " 1";
    for (const std::string& filler : command.listing.positional_fillers) arguments += " " + filler;
    return arguments;
  }

  void expect_one_line_usage_error(const test::ToolRun& result, const Command& command, const std::string& what,
                                   const std::string& context) const {
    EXPECT_EQ(result.status, 31) << context << "\n" << result.err;
    const std::string help = command.tool->name + " " + command.prefix() + "--help";
    EXPECT_EQ(result.err.rfind(command.tool->name + ": error: ", 0), 0u) << context << "\n" << result.err;
    EXPECT_NE(result.err.find(what), std::string::npos) << context << "\n" << result.err;
    EXPECT_TRUE(result.err.size() > help.size() + 1 &&
                result.err.compare(result.err.size() - help.size() - 1, help.size() + 1, help + "\n") == 0)
        << context << "\n"
        << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << context << "\n" << result.err;
    EXPECT_EQ(result.out, "") << context;
  }
};

TEST_F(UsageCli, EveryCommandRefusesAnUnknownOptionOnOneLine) {
  for (const Command& command : commands()) {
    const std::string arguments = command.prefix() + "--no-such-option" + required_arguments(command, "");
    expect_one_line_usage_error(run(command.tool->executable, arguments), command, "unknown option '--no-such-option'",
                                command.tool->name + " " + arguments);
  }
}

TEST_F(UsageCli, EveryNumberAndChoiceOptionRefusesABadValueOnOneLine) {
  std::size_t tried = 0;
  for (const Command& command : commands()) {
    for (const ListedOption& option : command.listing.options) {
      const bool number = option.type.rfind("FLOAT", 0) == 0 || option.type.rfind("UINT", 0) == 0 ||
                          option.type.rfind("INT", 0) == 0 || option.type.rfind("NUMBER", 0) == 0;
      const bool choice = option.type.find(":{") != std::string::npos;
      if (!number && !choice) continue;
      std::vector<std::string> bad{"nope"};
      if (number) bad.push_back("-1");
      if (option.type.rfind("UINT", 0) == 0) bad.push_back("2.5");
      for (const std::string& value : bad) {
        const std::string arguments =
            command.prefix() + option.name + " " + value + required_arguments(command, option.name);
        expect_one_line_usage_error(run(command.tool->executable, arguments), command,
                                    option.name + ": '" + value + "'", command.tool->name + " " + arguments);
        ++tried;
      }
    }
  }
  EXPECT_GE(tried, 50u) << "the --help listings were not read";
}

TEST_F(UsageCli, AMisspeltOptionOrSubcommandIsGivenTheNearestName) {
  const test::ToolRun option = run(HATP_PLAN_EXECUTABLE, "--verbsoe a b");
  EXPECT_EQ(option.status, 31);
  EXPECT_EQ(option.err,
            "hatp-plan: error: unknown option '--verbsoe' (did you mean '--verbose'?); see hatp-plan --help\n");
  const test::ToolRun subcommand = run(TRACE_REPLAY_EXECUTABLE, "chek x.trace");
  EXPECT_EQ(subcommand.status, 31);
  EXPECT_EQ(subcommand.err,
            "trace-replay: error: unknown subcommand 'chek' (did you mean 'check'?): one of metrics, check, summary, "
            "tree, diff, replay, plot; see trace-replay --help\n");
}

// An option one subcommand takes, given to another, is named as what it is, never "did you mean" itself.
TEST_F(UsageCli, EveryCommandRefusesAnotherCommandsOptionSayingWhichTakeIt) {
  std::size_t tried = 0;
  const std::vector<Command> all = commands();
  for (const Command& command : all) {
    if (command.subcommand.empty()) continue;
    for (const Command& other : all) {
      if (other.tool != command.tool || other.subcommand == command.subcommand) continue;
      for (const ListedOption& option : other.listing.options) {
        const auto& own = command.listing.options;
        if (std::any_of(own.begin(), own.end(), [&](const ListedOption& o) { return o.name == option.name; })) continue;
        const std::string arguments = command.prefix() + option.name + required_arguments(command, "");
        const test::ToolRun result = run(command.tool->executable, arguments);
        expect_one_line_usage_error(result, command, command.subcommand + " takes no option '" + option.name + "'",
                                    command.tool->name + " " + arguments);
        EXPECT_EQ(result.err.find("did you mean '" + option.name + "'"), std::string::npos) << result.err;
        ++tried;
      }
    }
  }
  EXPECT_GE(tried, 20u) << "the --help listings were not read";
}

TEST_F(UsageCli, ASubcommandsOptionGivenBeforeItIsToldToGoAfter) {
  const test::ToolRun before = run(DIALOGUE_SOLVE_EXECUTABLE, "-v solve domains/airbus/dialogue.toml");
  EXPECT_EQ(before.status, 31);
  EXPECT_EQ(before.err,
            "dialogue-solve: error: option '-v' before the subcommand: write it after 'solve'; see dialogue-solve "
            "solve --help\n");
  const test::ToolRun elsewhere = run(DIALOGUE_SOLVE_EXECUTABLE, "compile domains/airbus/dialogue.toml --horizon 3");
  EXPECT_EQ(elsewhere.status, 31);
  EXPECT_EQ(elsewhere.err,
            "dialogue-solve: error: compile takes no option '--horizon' (only solve, simulate, graph do); see "
            "dialogue-solve compile --help\n");
}

TEST_F(UsageCli, AGlobalFlagIsTakenBeforeTheSubcommand) {
  const std::string out = "-o " + scratch("airbus.pomdp");
  const test::ToolRun loud = run(DIALOGUE_SOLVE_EXECUTABLE, "compile domains/airbus/dialogue.toml " + out);
  EXPECT_EQ(loud.status, 0) << loud.err;
  EXPECT_NE(loud.err, "") << "compile says what it wrote unless -q";
  for (const std::string& arguments :
       {"-q compile domains/airbus/dialogue.toml " + out, "compile -q domains/airbus/dialogue.toml " + out}) {
    const test::ToolRun quiet = run(DIALOGUE_SOLVE_EXECUTABLE, arguments);
    EXPECT_EQ(quiet.status, 0) << arguments << "\n" << quiet.err;
    EXPECT_EQ(quiet.err, "") << arguments;
  }
  const test::ToolRun trace = run(TRACE_REPLAY_EXECUTABLE, "-q check traces/airbus/p1-nominal.trace");
  EXPECT_EQ(trace.status, 0) << trace.err;
  EXPECT_EQ(trace.err, "");
}

TEST_F(UsageCli, AMissingArgumentIsNamedWithWhatItIs) {
  const test::ToolRun run_result = run(HATP_PLAN_EXECUTABLE, "domains/airbus/domain.hddl");
  EXPECT_EQ(run_result.status, 31);
  EXPECT_EQ(run_result.err, "hatp-plan: error: missing problem (HDDL problem file); see hatp-plan --help\n");
}

TEST_F(UsageCli, HelpAndVersionExitZeroOnStandardOutput) {
  for (const Tool& tool : tools()) {
    for (const char* flag : {"--help", "--version"}) {
      const test::ToolRun result = run(tool.executable, std::string(flag));
      EXPECT_EQ(result.status, 0) << tool.name << " " << flag;
      EXPECT_NE(result.out, "") << tool.name << " " << flag;
      EXPECT_EQ(result.err, "") << tool.name << " " << flag;
    }
  }
}

}  // namespace
}  // namespace saphari
