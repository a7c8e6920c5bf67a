#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "saphari/core/diagnostic.hpp"
#include "saphari/dialogue/dialogue.hpp"
#include "test_paths.hpp"
#include "two_intents.hpp"

namespace saphari::dialogue {
namespace {

// The two-intent sample with `from` (which must occur once) replaced by `to`.
std::string with(const std::string& from, const std::string& to, std::string text = samples::two_intents) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The exact diagnostic of compiling `text` as bad.toml, or "" when it compiles.
std::string diagnostic_of(const std::string& text, const Options& options = {}) {
  try {
    read_dialogue(text, "bad.toml", options);
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "";
}

TEST(DialogueBadInput, TheSampleItselfCompiles) { EXPECT_EQ(diagnostic_of(samples::two_intents), ""); }

TEST(DialogueBadInput, ReportsTomlSyntaxAtItsPlace) {
  EXPECT_EQ(diagnostic_of(with("discount = 0.9", "discount = ")),
            "bad.toml:3:12: error: Error while parsing key-value pair: expected value, saw '\\n'");
}

TEST(DialogueBadInput, ReportsAFileThatCannotBeRead) {
  try {
    read_dialogue_file("tests/bad-input/dialogue/absent.toml");
    FAIL() << "read an absent file";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "tests/bad-input/dialogue/absent.toml: error: cannot open the dialogue file");
  }
}

TEST(DialogueBadInput, ReportsMissingTablesAndKeys) {
  EXPECT_EQ(diagnostic_of(with("[rewards]", "[scores]")),
            "bad.toml:6:2: error: unknown key 'scores' in the dialogue file");
  EXPECT_EQ(diagnostic_of(with("prior = 0.4\n", "")), "bad.toml:22:1: error: missing key 'prior' in [[intent]]");
  EXPECT_EQ(diagnostic_of(with("start = \"idle\"\n", "")), "bad.toml:1:1: error: missing key 'start' in [dialogue]");
  EXPECT_EQ(diagnostic_of(with("[reply]", "[replies]")),
            "bad.toml:13:2: error: unknown key 'replies' in the dialogue file");
  EXPECT_EQ(diagnostic_of(with("[reply]\nyes_if_right = 0.9\nyes_if_wrong = 0.2\n", "")),
            "bad.toml:49:1: error: missing table [reply]: a confirm move needs the user's yes/no error rates");
  EXPECT_EQ(diagnostic_of(with("kind = \"wait\"\n", "")),
            "bad.toml:48:1: error: missing key 'kind' in a [[flow.move]] of flow 'command'");
  EXPECT_EQ(diagnostic_of(with("edges = [\"heard -> heard\"]", "edges = []")),
            "bad.toml:54:9: error: 'edges' must not be empty");
}

TEST(DialogueBadInput, ReportsUnknownKeysAndWrongTypes) {
  EXPECT_EQ(diagnostic_of(with("name = \"glue\"", "name = \"glue\"\ncolour = \"red\"")),
            "bad.toml:19:1: error: unknown key 'colour' in [[intent]]");
  EXPECT_EQ(diagnostic_of(with("kind = \"execute\"", "kind = \"execute\"\nreward = 3")),
            "bad.toml:58:1: error: unknown key 'reward' in an execute move of flow 'command'");
  EXPECT_EQ(diagnostic_of(with("prior = 0.6", "prior = \"high\"")),
            "bad.toml:19:9: error: 'prior' must be a number, not a string");
  EXPECT_EQ(diagnostic_of(with("kind = \"confirm\"", "kind = \"check\"")),
            "bad.toml:53:8: error: unknown move kind 'check' (a move is ask, confirm, execute or wait)");
}

// Every key of a real dialogue, misspelt, is named with the key meant: here the discount of the Airbus dialogue.
TEST(DialogueBadInput, NamesTheKeyMeantForAMisspeltKeyOfTheAirbusDialogue) {
  std::ifstream in(test::source_path("domains/airbus/dialogue.toml"));
  std::ostringstream text;
  text << in.rdbuf();
  std::string dialogue = text.str();
  ASSERT_NE(dialogue.find("\ndiscount = 0.95\n"), std::string::npos);
  dialogue.replace(dialogue.find("\ndiscount = 0.95\n"), 9, "\ndiscont");
  EXPECT_EQ(diagnostic_of(dialogue),
            "bad.toml:12:1: error: unknown key 'discont' in [dialogue] (did you mean 'discount'?)");
}

TEST(DialogueBadInput, RefusesAnotherFormatVersion) {
  EXPECT_EQ(diagnostic_of(with("version = 1", "version = 2")),
            "bad.toml:2:11: error: unsupported dialogue format version 2 (this reader knows version 1)");
}

TEST(DialogueBadInput, ReportsUnknownIntentsNodesChannelsAndValues) {
  EXPECT_EQ(diagnostic_of(with("kind = \"execute\"", "kind = \"execute\"\nintents = [\"glue\", \"clen\"]")),
            "bad.toml:58:20: error: unknown intent 'clen' (did you mean 'clean'?)");
  EXPECT_EQ(diagnostic_of(with("edges = [\"heard -> done\"]", "edges = [\"heard -> don\"]")),
            "bad.toml:58:10: error: unknown node 'don' in flow 'command' (did you mean 'done'?)");
  EXPECT_EQ(diagnostic_of(with("start = \"idle\"", "start = \"idel\"")),
            "bad.toml:4:9: error: unknown start node 'idel' (did you mean 'idle'?)");
  EXPECT_EQ(diagnostic_of(with("task = \"bring(glue,operator)\"",
                               "task = \"bring(glue,operator)\"\nexpect = { gaze = \"glue\" }")),
            "bad.toml:21:12: error: unknown channel 'gaze'");
  EXPECT_EQ(diagnostic_of(with("task = \"bring(glue,operator)\"",
                               "task = \"bring(glue,operator)\"\nexpect = { speech = \"glu\" }")),
            "bad.toml:21:21: error: 'glu' is not a value of channel 'speech' (did you mean 'glue'?)");
  EXPECT_EQ(diagnostic_of(with("accuracy = 0.7", "accuracy = 0.7\nnone = \"silence\"")),
            "bad.toml:31:8: error: 'silence' is not a value of channel 'speech'");
}

TEST(DialogueBadInput, ReportsAnUnreachableNodeByName) {
  EXPECT_EQ(diagnostic_of(
                with("nodes = [\"idle\", \"heard\", \"done\"]", "nodes = [\"idle\", \"heard\", \"done\", \"lost\"]")),
            "bad.toml:45:35: error: node 'lost' cannot be reached from the start node 'idle'");
  EXPECT_EQ(diagnostic_of(with("edges = [\"heard -> done\"]", "edges = [\"heard -> heard\"]")),
            "bad.toml:45:27: error: node 'done' cannot be reached from the start node 'idle'");
}

TEST(DialogueBadInput, ReportsAMalformedTask) {
  EXPECT_EQ(diagnostic_of(with("task = \"bring(glue,operator)\"", "task = \"bring(glue,\"")),
            "bad.toml:20:8: error: malformed task \"bring(glue,\": expected an argument at its end");
  EXPECT_EQ(diagnostic_of(with("task = \"'clean-slot'(slot2)\"", "task = \"clean-slot(slot2)\"")),
            "bad.toml:25:8: error: malformed task \"clean-slot(slot2)\": expected the end of the task at character 6");
}

TEST(DialogueBadInput, ReportsProbabilitiesOutsideTheUnitInterval) {
  EXPECT_EQ(diagnostic_of(with("prior = 0.6", "prior = 1.6")),
            "bad.toml:19:9: error: 'prior' must be a probability in [0, 1], not 1.6");
  EXPECT_EQ(diagnostic_of(with("accuracy = 0.7", "accuracy = -0.1")),
            "bad.toml:30:12: error: 'accuracy' must be a probability in [0, 1], not -0.1");
  EXPECT_EQ(diagnostic_of(with("yes_if_wrong = 0.2", "yes_if_wrong = 2")),
            "bad.toml:15:16: error: 'yes_if_wrong' must be a probability in [0, 1], not 2");
  EXPECT_EQ(diagnostic_of(with("accuracy = 0.7", "accuracy = 0.7\n[channel.confusion]\nglue = { glue = 1.2 }")),
            "bad.toml:32:17: error: 'glue' must be a probability in [0, 1], not 1.2");
}

TEST(DialogueBadInput, ReportsRowsThatDoNotSumToOne) {
  EXPECT_EQ(diagnostic_of(with("prior = 0.4", "prior = 0.3")),
            "bad.toml:17:1: error: the intents' priors sum to 0.9, not 1 (tolerance 1e-05)");
  EXPECT_EQ(
      diagnostic_of(with("accuracy = 0.7", "accuracy = 0.7\n[channel.confusion]\nglue = { glue = 0.7, clean = 0.2 }")),
      "bad.toml:32:8: error: the probabilities of confusion row 'glue' of channel 'speech' sum to 0.9, not 1 "
      "(tolerance 1e-05)");
  EXPECT_EQ(diagnostic_of(with("right = 0.25\nwrong = 0.75", "right = 0.2\nwrong = 0.75")),
            "bad.toml:32:1: error: the bins' 'right' probabilities of channel 'speech' sum to 0.95, not 1 (tolerance "
            "1e-05)");
  // Within the tolerance the row is accepted and the warning says it was renormalised.
  EXPECT_EQ(diagnostic_of(with("prior = 0.4", "prior = 0.400001")), "");
  Model model = read_dialogue(with("prior = 0.4", "prior = 0.400001"), "bad.toml");
  std::string warnings;
  for (const core::Diagnostic& warning : model.warnings) warnings += core::format(warning) + "\n";
  EXPECT_EQ(warnings,
            "bad.toml:17:1: warning: the intents' priors sum to 1.000001, 1 within the tolerance; renormalised\n");
  EXPECT_NEAR(model.pomdp.start[1], 0.400001 / 1.000001, 1e-15);
}

TEST(DialogueBadInput, ReportsDuplicateNamesWithTheFirst) {
  EXPECT_EQ(diagnostic_of(with("name = \"clean\"", "name = \"glue\"")),
            "bad.toml:23:8: error: duplicate intent 'glue'\nbad.toml:18:8: note: the first is here");
  EXPECT_EQ(
      diagnostic_of(
          with("values = [\"glue\", \"clean\", \"none\"]", "values = [\"glue\", \"clean\", \"glue\", \"none\"]")),
      "bad.toml:29:28: error: duplicate value of channel 'speech' 'glue'\nbad.toml:29:11: note: the first is here");
  EXPECT_EQ(diagnostic_of(with("name = \"low\"", "name = \"high\"")),
            "bad.toml:39:8: error: duplicate bin of channel 'speech' 'high'\nbad.toml:32:1: note: the first is here");
  EXPECT_EQ(diagnostic_of(with("nodes = [\"idle\", \"heard\", \"done\"]", "nodes = [\"idle\", \"heard\", \"idle\"]")),
            "bad.toml:45:27: error: duplicate node in flow 'command' 'idle'\nbad.toml:45:10: note: the first is here");
  EXPECT_EQ(diagnostic_of(samples::two_intents + "\n[[flow]]\nname = \"command\"\nnodes = [\"heard\"]\n[[flow.move]]\n"
                                                 "kind = \"ask\"\nedges = [\"heard -> heard\"]\n"),
            "bad.toml:61:8: error: duplicate flow 'command'\nbad.toml:44:8: note: the first is here");
}

TEST(DialogueBadInput, ReportsTwoEdgesOfOneActionFromOneNode) {
  EXPECT_EQ(diagnostic_of(samples::two_intents + "\n[[flow.move]]\nkind = \"execute\"\nintents = [\"clean\"]\n"
                                                 "edges = [\"heard -> idle\"]\n"),
            "bad.toml:63:10: error: 'execute/clean' already leaves node 'heard'\nbad.toml:58:10: note: the first edge "
            "is here");
}

TEST(DialogueBadInput, ReportsAMalformedEdge) {
  EXPECT_EQ(diagnostic_of(with("edges = [\"heard -> done\"]", "edges = [\"heard => done\"]")),
            "bad.toml:58:10: error: an edge is written \"from -> to\", not \"heard => done\"");
}

TEST(DialogueBadInput, ReportsANodeOfAnotherFlowThatIsNotListed) {
  EXPECT_EQ(diagnostic_of(samples::two_intents + "\n[[flow]]\nname = \"clarification\"\nnodes = [\"asking\"]\n"
                                                 "[[flow.move]]\nkind = \"ask\"\nedges = [\"heard -> asking\"]\n"),
            "bad.toml:65:10: error: unknown node 'heard' in flow 'clarification'\nbad.toml:45:18: note: a node of "
            "another flow: list it in the nodes of flow 'clarification' to connect the flows");
}

TEST(DialogueBadInput, ReportsExecutingAnIntentWithoutTask) {
  std::string idle = with("task = \"'clean-slot'(slot2)\"\n", "");
  EXPECT_EQ(diagnostic_of(with("kind = \"execute\"", "kind = \"execute\"\nintents = [\"clean\"]", idle)),
            "bad.toml:57:12: error: intent 'clean' has no task to execute");
}

TEST(DialogueBadInput, ReportsBinsOutOfOrderOrLeavingConfidencesOut) {
  EXPECT_EQ(diagnostic_of(with("name = \"low\"", "name = \"low\"\nmin = 0.2")),
            "bad.toml:40:7: error: the last bin of channel 'speech' must have min = 0, so that every confidence has a "
            "bin");
  EXPECT_EQ(diagnostic_of(with("name = \"low\"", "name = \"low\"\nmin = 0.7")),
            "bad.toml:40:7: error: bin 'low' of channel 'speech' must have a smaller 'min' than the bin before it "
            "(0.5)");
}

TEST(DialogueBadInput, ReportsAnEdgeOutOfAFinalNode) {
  EXPECT_EQ(diagnostic_of(with("edges = [\"heard -> done\"]", "edges = [\"heard -> done\", \"done -> idle\"]")),
            "bad.toml:58:27: error: the edge leaves the final node 'done'");
}

TEST(DialogueBadInput, ReportsAWaitNamedLikeAnAsk) {
  EXPECT_EQ(diagnostic_of(samples::two_intents +
                          "\n[[flow.move]]\nkind = \"ask\"\nedges = [\"heard -> heard\"]\n"
                          "\n[[flow.move]]\nkind = \"wait\"\nname = \"ask\"\nedges = [\"idle -> idle\"]\n"),
            "bad.toml:64:1: error: 'ask' names both an ask and a wait move");
}

TEST(DialogueBadInput, ReportsAFinalStartNode) {
  EXPECT_EQ(diagnostic_of(with("start = \"idle\"", "start = \"done\"")),
            "bad.toml:4:9: error: the start node 'done' is final");
}

TEST(DialogueBadInput, ReportsNamesThatWouldBreakStateAndObservationNames) {
  EXPECT_EQ(diagnostic_of(with("name = \"glue\"", "name = \"glue/pot\"")),
            "bad.toml:18:8: error: intent name 'glue/pot' must not contain '/', ',', '=' or spaces");
  EXPECT_EQ(diagnostic_of(with("name = \"speech\"", "name = \"reply\"")),
            "bad.toml:28:8: error: the channel name 'reply' is reserved for what confirm and execute moves hear");
}

TEST(DialogueBadInput, ReportsTooManyObservations) {
  Options options;
  options.observation_limit = 8;
  EXPECT_EQ(diagnostic_of(samples::two_intents, options),
            "bad.toml:27:1: error: the channels make 9 observations (speech 3 x conf 2 + 3), more than the limit of 8; "
            "use fewer values or bins");
}

// The task signatures of an LTM: read from domains/airbus/ltm.pl by its schema heads.
TEST(DialogueBadInput, ReportsAnUnknownTaskWithTheNearestKnownOnes) {
  Options options;
  options.known_tasks = {{"install-bracket", 2}, {"clean-slot", 1}, {"glue-slot", 1}, {"bring", 2}, {"get", 2}};
  EXPECT_EQ(diagnostic_of(samples::two_intents, options), "");
  EXPECT_EQ(diagnostic_of(with("task = \"'clean-slot'(slot2)\"", "task = \"'clean-slots'(slot2)\""), options),
            "bad.toml:25:8: error: unknown task 'clean-slots'/1\nbad.toml:25:8: note: the nearest known tasks are "
            "'clean-slot'/1, 'glue-slot'/1, get/2");
  EXPECT_EQ(diagnostic_of(with("task = \"bring(glue,operator)\"", "task = \"bring(glue)\""), options),
            "bad.toml:20:8: error: unknown task bring/1\nbad.toml:20:8: note: the nearest known tasks are bring/2, "
            "get/2, 'clean-slot'/1");
  // The built-in stop is always known.
  EXPECT_EQ(diagnostic_of(with("task = \"bring(glue,operator)\"", "task = \"stop\""), options), "");
}

}  // namespace
}  // namespace saphari::dialogue
