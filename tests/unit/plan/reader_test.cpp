#include "saphari/plan/reader.hpp"

#include <gtest/gtest.h>

#include <random>

#include "saphari/core/file_header.hpp"
#include "test_paths.hpp"

namespace saphari::plan {
namespace {

std::string header() { return ";; saphari-plan 1 hatp-plan " + std::string(core::saphari_version()) + " seed=7\n"; }

// The diagnostic read_plan throws for `text`, as printed.
std::string error_of(std::string_view text, const std::string& file = "p.plan") {
  try {
    read_plan(text, file);
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "(no error)";
}

// Compares what the formats carry; locations depend on the format and are checked separately.
void expect_same_content(const Plan& expected, const Plan& actual) {
  EXPECT_EQ(actual.domain, expected.domain);
  EXPECT_EQ(actual.problem, expected.problem);
  EXPECT_EQ(actual.seed, expected.seed);
  EXPECT_EQ(actual.root, expected.root);
  ASSERT_EQ(actual.actions.size(), expected.actions.size());
  for (std::size_t i = 0; i < expected.actions.size(); ++i) {
    EXPECT_EQ(actual.actions[i].id, expected.actions[i].id);
    EXPECT_EQ(actual.actions[i].name, expected.actions[i].name);
    EXPECT_EQ(actual.actions[i].arguments, expected.actions[i].arguments);
  }
  ASSERT_EQ(actual.decompositions.size(), expected.decompositions.size());
  for (std::size_t i = 0; i < expected.decompositions.size(); ++i) {
    EXPECT_EQ(actual.decompositions[i].id, expected.decompositions[i].id);
    EXPECT_EQ(actual.decompositions[i].task, expected.decompositions[i].task);
    EXPECT_EQ(actual.decompositions[i].arguments, expected.decompositions[i].arguments);
    EXPECT_EQ(actual.decompositions[i].method, expected.decompositions[i].method);
    EXPECT_EQ(actual.decompositions[i].subtasks, expected.decompositions[i].subtasks);
  }
}

Plan sample_plan() {
  Plan plan;
  plan.domain = "transport";
  plan.problem = "p01";
  plan.seed = 123456789012345ull;
  plan.actions = {{3, "drive", {"truck-0", "city-loc-1", "city-loc-0"}, {}},
                  {1, "pick-up", {"truck-0", "city-loc-0", "package-0", "capacity-0", "capacity-1"}, {}},
                  {2, "noop", {}, {}}};
  plan.root = {9, 10};
  plan.decompositions = {{9, "deliver", {"package-0", "city-loc-0"}, "m-deliver", {3, 1, 11}, {}},
                         {11, "nothing", {}, "m-nothing", {}, {}},
                         {10, "wait", {}, "m-wait", {2}, {}}};
  return plan;
}

TEST(PlanReader, ReadsBackWhatEachFormatWrites) {
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json, PlanFormat::Ipc}) {
    SCOPED_TRACE(std::string(plan_format_name(format)));
    std::string text = plan_to_string(sample_plan(), format);
    EXPECT_EQ(detect_plan_format(text), format);
    Plan read = read_plan(text, "p.plan");
    Plan expected = sample_plan();
    if (format == PlanFormat::Ipc) expected.domain = expected.problem = "";  // IPC does not carry them
    expect_same_content(expected, read);
    EXPECT_EQ(plan_to_string(read, format), text);
  }
}

TEST(PlanReader, RecordsWhereEachActionTaskAndRootIs) {
  Plan native = read_plan(plan_to_string(sample_plan(), PlanFormat::Native), "p.plan");
  EXPECT_EQ(native.file, "p.plan");
  EXPECT_EQ(native.actions[1].location.line, 6u);
  EXPECT_EQ(native.actions[1].location.column, 1u);
  EXPECT_EQ(native.root_location.line, 8u);
  EXPECT_EQ(native.decompositions[2].location.line, 11u);
  Plan json = read_plan(plan_to_string(sample_plan(), PlanFormat::Json), "p.json");
  EXPECT_EQ(json.actions[1].location.file, "p.json");
  EXPECT_EQ(json.actions[1].location.line, 19u);
  EXPECT_EQ(json.actions[1].location.column, 5u);
  EXPECT_EQ(json.root_location.line, 36u);
  EXPECT_EQ(json.root_location.column, 11u);
}

TEST(PlanReader, ReadsAnIpcBlockInsideAPlannersLog) {
  Plan plan = read_plan(
      "Parsing done.\n"
      "Found a plan after 3 steps\n"
      "==>\n"
      "1 noop a\r\n"
      "\n"
      "root 0\n"
      "0 task1 -> donothing 1\n"
      "<==\n"
      "Total time 0.01s\n",
      "log.txt");
  ASSERT_EQ(plan.actions.size(), 1u);
  EXPECT_EQ(plan.actions[0].id, 1u);
  EXPECT_EQ(plan.actions[0].arguments, std::vector<std::string>{"a"});
  EXPECT_EQ(plan.actions[0].location.line, 4u);
  EXPECT_EQ(plan.root, std::vector<StepId>{0});
  ASSERT_EQ(plan.decompositions.size(), 1u);
  EXPECT_EQ(plan.decompositions[0].method, "donothing");
  EXPECT_EQ(plan.decompositions[0].subtasks, std::vector<StepId>{1});
  EXPECT_EQ(plan.seed, 0u);
  EXPECT_EQ(plan.domain, "");
}

TEST(PlanReader, ReadsTheSeedFromAHeaderBeforeAnIpcBlock) {
  Plan plan = read_plan(header() + ";; a comment\n\n==>\nroot\n<==\n", "p.plan");
  EXPECT_EQ(plan.seed, 7u);
  EXPECT_TRUE(plan.root.empty());
}

TEST(PlanReader, SkipsCommentsAndBlankLinesInTheNativeFormat) {
  Plan plan = read_plan(header() + ";; comment\n\n   ;; indented comment\naction 0 noop\nroot 0\n", "p.plan");
  ASSERT_EQ(plan.actions.size(), 1u);
  EXPECT_EQ(plan.actions[0].location.line, 5u);
  EXPECT_EQ(plan.domain, "");
}

TEST(PlanReader, ReadsTheReferencePlansOfTheFeatureTests) {
  SAPHARI_REQUIRE_BENCHMARKS();
  Plan forall = read_plan_file(test::benchmark_path("hddl/feature-tests/plans/forall.plan"));
  ASSERT_EQ(forall.actions.size(), 1u);
  EXPECT_EQ(forall.actions[0].name, "noop");
  EXPECT_EQ(forall.decompositions[0].subtasks, std::vector<StepId>{1});
  Plan empty = read_plan_file(test::benchmark_path("hddl/feature-tests/plans/empty-methods-empty-plan.plan"));
  EXPECT_TRUE(empty.actions.empty());
  EXPECT_TRUE(empty.decompositions[0].subtasks.empty());
  Plan primitive = read_plan_file(test::benchmark_path("hddl/feature-tests/plans/only-primitive.plan"));
  EXPECT_EQ(primitive.root, std::vector<StepId>{0});
  EXPECT_TRUE(primitive.decompositions.empty());
  Plan sortof = read_plan_file(test::benchmark_path("hddl/feature-tests/plans/sortof.hddl"));
  EXPECT_EQ(sortof.actions[0].arguments, std::vector<std::string>{"a"});
}

TEST(PlanReader, ReadsItsOwnFixtureFromDisk) {
  Plan plan = read_plan_file(test::source_path("tests/data/plans/courier-p1.plan"));
  EXPECT_EQ(plan.domain, "courier");
  EXPECT_EQ(plan.actions.size(), 7u);
  EXPECT_EQ(plan.decompositions.size(), 7u);
  EXPECT_EQ(plan.actions[0].location.file, test::source_path("tests/data/plans/courier-p1.plan"));
}

TEST(PlanReader, DetectsTheFormat) {
  EXPECT_EQ(detect_plan_format(header() + "root\n"), PlanFormat::Native);
  EXPECT_EQ(detect_plan_format(header() + "\n==>\nroot\n<==\n"), PlanFormat::Ipc);
  EXPECT_EQ(detect_plan_format("log\n==>\nroot\n<==\n"), PlanFormat::Ipc);
  EXPECT_EQ(detect_plan_format("  \n{\"format\": 1}"), PlanFormat::Json);
  EXPECT_EQ(detect_plan_format("(define (domain x))"), std::nullopt);
  EXPECT_EQ(detect_plan_format(""), std::nullopt);
}

// ---- native errors ---------------------------------------------------------------------------------------

TEST(PlanReader, ReportsLineAndColumnOfAnUnknownSubtaskId) {
  EXPECT_EQ(error_of(header() + "action 0 noop\nroot 1\ntask 1 t -> m 0 17\n"),
            "p.plan:4:17: error: unknown subtask id 17");
}

TEST(PlanReader, ReportsAnUnknownIdInRoot) {
  EXPECT_EQ(error_of(header() + "action 0 noop\nroot 0 5\n"), "p.plan:3:8: error: unknown id 5 in root");
}

TEST(PlanReader, ReportsADuplicateIdWithTheFirstUse) {
  EXPECT_EQ(error_of(header() + "action 0 noop\naction 1 noop\nroot 2\ntask 1 t -> m 0\n"),
            "p.plan:5:6: error: id 1 is used twice\np.plan:3:8: note: first used here");
}

TEST(PlanReader, ReportsAnIdThatIsNotANumber) {
  EXPECT_EQ(error_of(header() + "action x noop\nroot\n"),
            "p.plan:2:8: error: expected an id (a number from 0 to 4294967295), found 'x'");
  EXPECT_EQ(error_of(header() + "root 4294967296\n"),
            "p.plan:2:6: error: expected an id (a number from 0 to 4294967295), found '4294967296'");
  EXPECT_EQ(error_of(header() + "root -1\n"),
            "p.plan:2:6: error: expected an id (a number from 0 to 4294967295), found '-1'");
}

TEST(PlanReader, ReportsALineThatIsNoRecord) {
  EXPECT_EQ(error_of(header() + "action 0 noop\nstep 1 noop\nroot 0\n"),
            "p.plan:3:1: error: expected 'action', 'task' or 'root' (or 'domain', 'problem', 'length'), found "
            "'step'");
}

TEST(PlanReader, RefusesActionAttributesInVersionOne) {
  EXPECT_EQ(error_of(header() + "action 0 drive t a b cost=3\nroot 0\n"),
            "p.plan:2:22: error: unknown action attribute 'cost': a version 1 plan has no attributes");
}

TEST(PlanReader, RefusesANewerVersionAndAnotherFormat) {
  EXPECT_EQ(error_of(";; saphari-plan 3 hatp-plan 9.0.0 seed=0\nroot\n"),
            "p.plan:1:1: error: unsupported saphari-plan format version 3 (this saphari " +
                std::string(core::saphari_version()) + " reads versions 1 to 2)");
  EXPECT_EQ(error_of(";; saphari-trace 1 wm-run 0.1.0 seed=0\n"),
            "p.plan:1:1: error: this is a 'saphari-trace' file, expected 'saphari-plan'");
}

TEST(PlanReader, ReportsALengthThatDoesNotMatchTheActions) {
  EXPECT_EQ(error_of(header() + "length 2\naction 0 noop\nroot 0\n"),
            "p.plan:2:8: error: length 2 does not match the 1 action line");
}

TEST(PlanReader, ReportsAMissingRootAndASecondOne) {
  EXPECT_EQ(error_of(header() + "action 0 noop\n"), "p.plan:2:14: error: the plan has no 'root' line");
  EXPECT_EQ(error_of(header() + "root\nroot\n"),
            "p.plan:3:1: error: a second 'root' line\np.plan:2:1: note: the "
            "first is here");
}

TEST(PlanReader, ReportsATaskLineWithoutMethod) {
  EXPECT_EQ(error_of(header() + "root 0\ntask 0 t a\n"),
            "p.plan:3:11: error: expected '->' and a method after the task");
  EXPECT_EQ(error_of(header() + "root 0\ntask 0 t ->\n"), "p.plan:3:10: error: expected a method name after '->'");
  EXPECT_EQ(error_of(header() + "root 0\ntask 0 -> m\n"),
            "p.plan:3:8: error: expected a decomposition 'ID TASK ARGUMENTS... -> METHOD SUBTASK-IDS...'");
}

TEST(PlanReader, ReportsTextThatHoldsNoPlan) {
  EXPECT_EQ(error_of("(define (problem p))\n"),
            "p.plan:1:1: error: no plan found: expected a 'saphari-plan' header line or an IPC plan block ('==>' ... "
            "'<==')");
  EXPECT_EQ(error_of(""),
            "p.plan:1:1: error: no plan found: expected a 'saphari-plan' header line or an IPC plan block ('==>' ... "
            "'<==')");
}

// ---- IPC errors ------------------------------------------------------------------------------------------

TEST(PlanReader, ReportsAnIpcBlockWithoutItsEnd) {
  EXPECT_EQ(error_of("log\n==>\n0 noop\nroot 0\n"), "p.plan:2:1: error: the plan block has no closing '<=='");
}

TEST(PlanReader, ReportsAnIpcBlockWithoutRoot) {
  EXPECT_EQ(error_of("==>\n0 noop\n<==\n"), "p.plan:3:1: error: the plan block has no 'root' line");
}

TEST(PlanReader, ReportsAnIpcLineThatIsNoRecord) {
  EXPECT_EQ(error_of("==>\nnoop 0\nroot\n<==\n"),
            "p.plan:2:1: error: expected an action 'ID NAME ARGUMENTS...', 'root IDS...' or a decomposition 'ID TASK "
            "ARGUMENTS... -> METHOD SUBTASK-IDS...', found 'noop'");
  EXPECT_EQ(error_of("==>\nroot 0\n0 noop\n<==\n"),
            "p.plan:3:1: error: an action after 'root': expected a decomposition 'ID TASK ARGUMENTS... -> METHOD "
            "SUBTASK-IDS...'");
  EXPECT_EQ(error_of("==>\n0 a=b\nroot 0\n<==\n"), "p.plan:2:3: error: expected a name, found 'a=b'");
}

TEST(PlanReader, ReportsASecondBlockOpenerInsideABlock) {
  EXPECT_EQ(error_of("==>\n==>\nroot\n<==\n"),
            "p.plan:2:1: error: '==>' inside a plan block\np.plan:1:1: note: the block opened here is not closed");
}

// ---- JSON errors ------------------------------------------------------------------------------------------

std::string json_plan(std::string_view actions, std::string_view root = "[]", std::string_view decompositions = "[]") {
  return "{\n  \"format\": \"saphari-plan\",\n  \"version\": 1,\n  \"tool\": \"hatp-plan\",\n  \"tool_version\": "
         "\"0.1.0\",\n  \"seed\": 0,\n  \"domain\": \"d\",\n  \"problem\": \"p\",\n  \"actions\": " +
         std::string(actions) + ",\n  \"root\": " + std::string(root) +
         ",\n  \"decompositions\": " + std::string(decompositions) + "\n}\n";
}

TEST(PlanReader, ReadsAHandWrittenJsonPlan) {
  Plan plan = read_plan(json_plan(R"([{"id": 4, "name": "noop", "arguments": []}])", "[4]"), "p.json");
  ASSERT_EQ(plan.actions.size(), 1u);
  EXPECT_EQ(plan.actions[0].id, 4u);
  EXPECT_EQ(plan.root, std::vector<StepId>{4});
  EXPECT_EQ(plan.domain, "d");
}

TEST(PlanReader, ReportsTheLineAndColumnOfAJsonSyntaxError) {
  EXPECT_EQ(error_of("{\n  \"format\": saphari\n}", "p.json"),
            "p.json:2:13: error: invalid JSON: syntax error while parsing value - invalid literal; last read: "
            "'\"format\": s'");
  EXPECT_EQ(error_of("{\"format\": \"saphari-plan\"", "p.json"),
            "p.json:1:26: error: invalid JSON: syntax error while parsing object - unexpected end of input; "
            "expected '}'");
}

TEST(PlanReader, ReportsTheLineAndColumnOfAnUnknownSubtaskIdInJson) {
  EXPECT_EQ(error_of(json_plan(R"([{"id": 0, "name": "noop", "arguments": []}])", "[1]",
                               "[{\"id\": 1, \"task\": \"t\", \"arguments\": [],\n    \"method\": \"m\", "
                               "\"subtasks\": [0, 17]}]"),
                     "p.json"),
            "p.json:12:36: error: unknown subtask id 17");
}

TEST(PlanReader, ReportsJsonKeysThatAreMissingUnknownOrTwice) {
  EXPECT_EQ(error_of(json_plan(R"([{"id": 0, "name": "noop"}])"), "p.json"),
            "p.json:9:15: error: missing key 'arguments'");
  EXPECT_EQ(error_of(json_plan(R"([{"id": 0, "name": "noop", "arguments": [], "price": 3}])"), "p.json"),
            "p.json:9:58: error: unknown key 'price'");
  EXPECT_EQ(error_of(json_plan(R"([{"id": 0, "name": "noop", "name": "x", "arguments": []}])"), "p.json"),
            "p.json:9:41: error: duplicate key 'name'\np.json:9:25: note: first given here");
}

TEST(PlanReader, ReportsJsonValuesOfTheWrongKind) {
  EXPECT_EQ(error_of(json_plan(R"([{"id": "0", "name": "noop", "arguments": []}])"), "p.json"),
            "p.json:9:22: error: expected an id (a number from 0 to 4294967295)");
  EXPECT_EQ(error_of(json_plan(R"([{"id": 0, "name": "no op", "arguments": []}])"), "p.json"),
            "p.json:9:33: error: expected a name (a non-empty string without spaces, control characters, '=' or ';')");
  EXPECT_EQ(error_of(json_plan("{}"), "p.json"), "p.json:9:14: error: 'actions' must be an array");
  EXPECT_EQ(error_of(json_plan("[]", "[-1]"), "p.json"),
            "p.json:10:12: error: expected an id (a number from 0 to 4294967295)");
  EXPECT_EQ(error_of("[1, 2]", "p.json"), "p.json:1:1: error: expected a JSON object (a saphari-plan)");
}

TEST(PlanReader, RefusesAJsonPlanOfANewerVersion) {
  std::string text = json_plan("[]");
  text.replace(text.find("\"version\": 1"), 12, "\"version\": 3");
  EXPECT_EQ(error_of(text, "p.json"), "p.json:3:14: error: unsupported saphari-plan format version 3 (this saphari " +
                                          std::string(core::saphari_version()) + " reads versions 1 to 2)");
}

TEST(PlanReader, RefusesJsonOfAnotherFormat) {
  EXPECT_EQ(error_of("{\"format\": \"saphari-trace\", \"version\": 1}", "p.json"),
            "p.json:1:12: error: this is a 'saphari-trace' file, expected 'saphari-plan'");
}

// ---- robustness ---------------------------------------------------------------------------------------------

// Reading must end in a plan or an InputError, never in a crash or another exception.
void expect_plan_or_input_error(const std::string& text) {
  try {
    read_plan(text, "fuzz.plan");
  } catch (const core::InputError&) {
  } catch (const std::exception& other) {
    ADD_FAILURE() << "unexpected exception " << other.what() << " for " << testing::PrintToString(text);
  }
}

TEST(PlanReader, NeverFailsOtherwiseThanWithAnInputErrorOnMutatedPlans) {
  std::mt19937 random(20240611);  // fixed: the same cases on every run
  const std::string alphabet = "0123456789 \n\t-=>{}[]\":,;#a\xff\x01";
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json, PlanFormat::Ipc}) {
    const std::string original = plan_to_string(sample_plan(), format);
    for (int round = 0; round < 1500; ++round) {
      std::string text = original;
      int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        std::size_t at = random() % text.size();
        switch (random() % 3) {
          case 0: text[at] = alphabet[random() % alphabet.size()]; break;
          case 1: text.erase(at, 1 + random() % 8); break;
          default: text.insert(at, 1, alphabet[random() % alphabet.size()]); break;
        }
      }
      expect_plan_or_input_error(text);
    }
  }
}

TEST(PlanReader, NeverFailsOtherwiseThanWithAnInputErrorOnRandomBytes) {
  std::mt19937 random(7);
  for (int round = 0; round < 500; ++round) {
    std::string text(random() % 200, '\0');
    for (char& c : text) c = static_cast<char>(random() % 256);
    if (round % 3 == 0) text = "==>\n" + text;
    if (round % 3 == 1) text = "{" + text;
    expect_plan_or_input_error(text);
  }
}

// Found by fuzz/plan_fuzz.cpp: the native reader kept a name that is not UTF-8, and writing that plan as JSON
// threw std::invalid_argument (an internal error in a tool).
TEST(PlanReader, RefusesTextThatIsNotUtf8) {
  EXPECT_EQ(error_of(";; saphari-plan 1 hatp-plan 0.1.0 seed=0\naction 0 dr\xe9ve truck1 a b\nroot 0\n"),
            "p.plan:2:12: error: not UTF-8 text: byte 0xe9 where a character was expected");
}

// Found by fuzz/trace_fuzz.cpp in the trace reader, and in this one too: nlohmann throws out_of_range, not
// parse_error, for a number beyond a double, which escaped as an internal error (exit 40).
TEST(PlanReader, RefusesAJsonNumberBeyondADoubleAtIt) {
  EXPECT_EQ(error_of("{\"format\": 1e400}", "p.json"),
            "p.json:1:12: error: invalid JSON: number 1e400 is out of range");
}

TEST(PlanReader, SurvivesDeeplyNestedJson) {
  std::string deep = std::string(200000, '[') + std::string(200000, ']');
  EXPECT_EQ(error_of(deep, "p.json"), "p.json:1:65: error: JSON nested more than 64 levels deep");
  std::string nested = json_plan(std::string(100000, '{') + std::string(100000, '}'));
  EXPECT_EQ(error_of(nested, "p.json"), "p.json:9:77: error: JSON nested more than 64 levels deep");
  std::string shallow = json_plan("[[[]]]");
  EXPECT_EQ(error_of(shallow, "p.json"),
            "p.json:9:15: error: an action must be an object {\"id\", \"name\", "
            "\"arguments\"}");
}

TEST(PlanReader, ReportsAFileThatCannotBeOpened) {
  EXPECT_THROW(read_plan_file(test::binary_path("no/such/file.plan")), core::InputError);
}

}  // namespace
}  // namespace saphari::plan
