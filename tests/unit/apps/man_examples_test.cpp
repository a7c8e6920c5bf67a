// The examples of man/saphari-formats.5 are files a user copies to start their own: each is read out of the page
// (between `.\" example: KIND FILE` and `.\" end example`, roff escapes undone), written to a scratch folder and
// used as the page says. Together they make one small scenario: the world and the LTM run a task with the
// executive file, and the dialogue drives the same task through its policy. The page's table of the executive's
// parameters is checked against the executive's own, and the excerpt of what `hatp-plan --emit-ltm` writes
// against what it writes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_test.hpp"
#include "saphari/wm/executive.hpp"
#include "saphari/wm/parameters.hpp"
#include "saphari/world/geometry.hpp"
#include "saphari/world/simulation.hpp"
#include "saphari/world/world.hpp"

namespace saphari {
namespace {

const std::string page_path = std::string(SAPHARI_SOURCE_DIR) + "/man/saphari-formats.5";

// One block of the page between two marker comments.
struct Block {
  std::string kind;  // world, variables, ltm, executive, dialogue; emit-ltm for an excerpt; parameters
  std::string name;  // the file name the page gives it
  std::size_t line = 0;
  std::string section;  // the .SH it lies in
  std::vector<std::string> lines;
};

// The text roff shows for a line of a no-fill block: the escapes the page's examples use, undone. Any other
// escape would show something the test does not know, so it fails the test rather than being guessed at.
std::string unescape(const std::string& line, std::size_t at) {
  static const std::map<std::string, std::string> named{{"aq", "'"}, {"dq", "\""}, {"ga", "`"}};
  std::string out;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] != '\\') {
      out += line[i];
      continue;
    }
    const char next = i + 1 < line.size() ? line[i + 1] : '\0';
    if (next == '-' || next == '\\') {
      out += next == '-' ? "-" : "\\";
      ++i;
    } else if (next == 'e') {
      out += '\\';
      ++i;
    } else if (next == '&') {
      ++i;
    } else if (next == '(' && i + 3 < line.size() && named.count(line.substr(i + 2, 2)) != 0) {
      out += named.at(line.substr(i + 2, 2));
      i += 3;
    } else {
      ADD_FAILURE() << "man/saphari-formats.5:" << at << ": an escape the examples may not use: " << line;
      return out;
    }
  }
  return out;
}

std::vector<Block> blocks() {
  std::ifstream in(page_path);
  std::vector<Block> found;
  std::string section;
  std::optional<Block> open;
  std::size_t number = 0;
  const std::string example = ".\\\" example: ";
  const std::string excerpt = ".\\\" excerpt: ";
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.rfind(".SH ", 0) == 0) section = line.substr(4);
    if (!open) {
      const bool is_example = line.rfind(example, 0) == 0;
      const bool is_excerpt = line.rfind(excerpt, 0) == 0;
      if (is_example || is_excerpt || line == ".\\\" parameters") {
        Block b;
        b.line = number;
        b.section = section;
        std::istringstream words(line.substr(is_example ? example.size() : is_excerpt ? excerpt.size() : 3));
        words >> b.kind >> b.name;
        open = b;
      }
      continue;
    }
    if (line == ".\\\" end example" || line == ".\\\" end excerpt" || line == ".\\\" end parameters") {
      found.push_back(*open);
      open.reset();
      continue;
    }
    // The block's own requests: indentation and the example's font; any other would change what shows.
    if (line == ".RS 2" || line == ".RE" || line == ".EX" || line == ".EE") continue;
    if (!line.empty() && (line[0] == '.' || line[0] == '\'')) {
      ADD_FAILURE() << "man/saphari-formats.5:" << number << ": a request inside an example: " << line;
      continue;
    }
    open->lines.push_back(unescape(line, number));
  }
  EXPECT_FALSE(open) << "man/saphari-formats.5:" << open->line << ": an example without its end marker";
  return found;
}

const Block& block(const std::vector<Block>& all, const std::string& kind) {
  auto it = std::find_if(all.begin(), all.end(), [&](const Block& b) { return b.kind == kind; });
  if (it == all.end()) throw std::runtime_error("man/saphari-formats.5 has no block " + kind);
  return *it;
}

class ManExamples : public test::CliTest {
 protected:
  void SetUp() override {
    test::CliTest::SetUp();
    all_ = blocks();
  }

  // Writes the example of `kind` to the scratch folder under the name the page gives it; returns its path.
  std::string write(const std::string& kind) const {
    const Block& b = block(all_, kind);
    const std::string path = scratch(b.name);
    std::ofstream out(path, std::ios::binary);
    for (const std::string& line : b.lines) out << line << '\n';
    return path;
  }

  // The scenario's files, written.
  std::string files() const {
    return "--ltm '" + write("ltm") + "' --world '" + write("world") + "' --config '" + write("executive") + "'";
  }

  std::vector<Block> all_;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string end_event(const std::string& trace) {
  for (const std::string& line : lines_of(trace))
    if (line.rfind("{\"event\":\"end\"", 0) == 0) return line;
  return "";
}

TEST_F(ManExamples, EachSectionOfUserFilesEndsWithItsExample) {
  const std::map<std::string, std::string> section_of{{"world", "WORLD FILES"},
                                                      {"variables", "WORKING-MEMORY VARIABLES"},
                                                      {"ltm", "LTM FILES"},
                                                      {"executive", "EXECUTIVE FILES"},
                                                      {"dialogue", "DIALOGUE FILES"}};
  std::set<std::string> seen;
  for (const Block& b : all_) {
    if (b.kind == "parameters" || b.kind == "emit-ltm") continue;
    ASSERT_TRUE(section_of.count(b.kind)) << "man/saphari-formats.5:" << b.line << ": unknown example kind " << b.kind;
    EXPECT_EQ(b.section, section_of.at(b.kind)) << "man/saphari-formats.5:" << b.line;
    EXPECT_TRUE(seen.insert(b.kind).second) << "man/saphari-formats.5:" << b.line << ": a second " << b.kind;
    EXPECT_FALSE(b.lines.empty()) << "man/saphari-formats.5:" << b.line;
  }
  EXPECT_EQ(seen.size(), section_of.size());
}

TEST_F(ManExamples, TheWorldLoads) {
  world::World w = world::read_world_file(write("world"));
  EXPECT_EQ(w.robot.name, "robot1");
  ASSERT_NE(w.find_object("cup"), nullptr);
  EXPECT_EQ(w.find_object("cup")->location, "table");
  ASSERT_EQ(w.script.size(), 1u);
  EXPECT_EQ(w.script[0].when, std::vector<std::string>{"cup.robot1"});
}

// The page's list is what situation assessment gives at the start, names spelt as the executive spells them.
TEST_F(ManExamples, TheVariablesAreWhatSituationAssessmentWritesForTheWorld) {
  world::World w = world::read_world_file(write("world"));
  world::place_randomly(w, 0);
  const world::Simulation sim(w, 0);
  std::vector<std::pair<std::string, double>> written;
  for (const world::Fact& f : sim.assess())
    written.emplace_back(wm::variable_name(f.subject, f.property, f.arguments), f.value);
  const Block& listed = block(all_, "variables");
  ASSERT_EQ(listed.lines.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    std::istringstream words(listed.lines[i]);
    std::string name;
    double value = -1;
    words >> name >> value;
    EXPECT_EQ(name, written[i].first) << "line " << i + 1 << " of the list";
    // The page rounds distances to 4 decimals.
    EXPECT_NEAR(value, written[i].second, 5e-5) << written[i].first;
  }
}

TEST_F(ManExamples, TheLtmDoesItsTaskInTheWorldWithTheExecutiveFile) {
  const std::string trace = scratch("run.trace");
  const test::ToolRun wm_run = run(WM_RUN_EXECUTABLE, files() + " --task 'fetch(cup)' -o '" + trace + "'");
  ASSERT_EQ(wm_run.status, 0) << wm_run.err;
  const std::string text = test::read_file(trace);
  EXPECT_NE(end_event(text).find("\"outcome\":\"achieved\""), std::string::npos) << end_event(text);
  EXPECT_NE(text.find("{\"name\":\"hold_cycles\",\"value\":2}"), std::string::npos) << "the executive file's value";
  EXPECT_NE(text.find("\"behaviour\":\"pick(cup)\""), std::string::npos) << "the LTM's pick ran";
  const test::ToolRun check = run(TRACE_REPLAY_EXECUTABLE, "check '" + trace + "'");
  EXPECT_EQ(check.status, 0) << check.out << check.err;
}

TEST_F(ManExamples, TheDialogueCompilesAndItsPolicyAsksForTheTask) {
  const std::string dialogue = write("dialogue");
  const test::ToolRun compile =
      run(DIALOGUE_SOLVE_EXECUTABLE, "compile '" + dialogue + "' -o '" + scratch("d.pomdp") + "'");
  ASSERT_EQ(compile.status, 0) << compile.err;
  const std::string policy = scratch("minimal.policy");
  const test::ToolRun solve = run(DIALOGUE_SOLVE_EXECUTABLE, "solve '" + dialogue + "' -o '" + policy + "'");
  ASSERT_EQ(solve.status, 0) << solve.err;
  const std::string trace = scratch("dialogue.trace");
  const test::ToolRun executed =
      run(WM_RUN_EXECUTABLE, files() + " --dialogue '" + dialogue + "' --policy '" + policy + "' -o '" + trace + "'");
  ASSERT_EQ(executed.status, 0) << executed.err;
  const std::string text = test::read_file(trace);
  EXPECT_NE(text.find("\"move\":\"execute/fetch-cup\",\"task\":\"fetch(cup)\""), std::string::npos) << text;
  EXPECT_NE(end_event(text).find("\"outcome\":\"achieved\""), std::string::npos) << end_event(text);
}

TEST_F(ManExamples, TheParameterTableIsTheExecutives) {
  const Block& table = block(all_, "parameters");
  ASSERT_FALSE(table.lines.empty());
  std::vector<std::string> names;
  const wm::Parameters defaults;
  for (std::size_t i = 1; i < table.lines.size(); ++i) {  // after the heading
    std::istringstream words(table.lines[i]);
    std::string name;
    double value = -1;
    double minimum = -1;
    words >> name >> value >> minimum;
    names.push_back(name);
    const auto& known = wm::parameter_table();
    auto info = std::find_if(known.begin(), known.end(), [&](const wm::ParameterInfo& p) { return p.name == name; });
    ASSERT_NE(info, known.end()) << "man/saphari-formats.5 lists " << name << ", which is no parameter";
    EXPECT_EQ(value, defaults.*(info->member)) << name << "'s default";
    EXPECT_EQ(minimum, info->minimum) << name << "'s minimum";
  }
  std::vector<std::string> expected;
  for (const wm::ParameterInfo& p : wm::parameter_table()) expected.emplace_back(p.name);
  EXPECT_EQ(names, expected) << "every parameter, in the order of wm-run's trace header";
}

TEST_F(ManExamples, TheEmittedLtmExcerptIsWhatHatpPlanWrites) {
  const Block& excerpt = block(all_, "emit-ltm");
  const test::ToolRun emit =
      run(HATP_PLAN_EXECUTABLE, "tests/data/kitchen/domain.hddl tests/data/kitchen/p1.hddl --emit-ltm");
  ASSERT_EQ(emit.status, 0) << emit.err;
  const std::vector<std::string> written = lines_of(emit.out);
  for (const std::string& line : excerpt.lines) {
    if (line.find("...") != std::string::npos) continue;  // the page leaves lines out there
    EXPECT_NE(std::find(written.begin(), written.end(), line), written.end())
        << "hatp-plan --emit-ltm writes no line\n  " << line;
  }
}

// What the test runs is what a reader sees: every line of every block is a line of the page as man shows it.
TEST_F(ManExamples, ReadAsTheyRender) {
  if (std::system("command -v man > /dev/null 2>&1 && command -v groff > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "man or groff is not installed";
  const test::ToolRun man = run("env", "-u MAN_KEEP_FORMATTING LC_ALL=C MANWIDTH=160 man -l man/saphari-formats.5");
  ASSERT_EQ(man.status, 0) << man.err;
  std::set<std::string> shown;
  for (std::string line : lines_of(man.out)) {
    line.erase(0, line.find_first_not_of(' '));
    shown.insert(line);
  }
  for (const Block& b : all_) {
    for (std::string line : b.lines) {
      line.erase(0, line.find_first_not_of(' '));
      if (line.empty()) continue;
      EXPECT_TRUE(shown.count(line)) << "man/saphari-formats.5:" << b.line << ": the page does not show\n  " << line;
    }
  }
}

}  // namespace
}  // namespace saphari
