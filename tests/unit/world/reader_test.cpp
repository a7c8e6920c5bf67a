#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "saphari/core/diagnostic.hpp"
#include "saphari/world/world.hpp"
#include "test_paths.hpp"

namespace saphari::world {
namespace {

constexpr const char* sample = "tests/data/world/sample.world.toml";

// A valid world to which each bad-input case adds or changes a few lines.
const std::string minimal = R"([map]
width = 10
height = 8

[[obstacle]]
name = "shelf"
x = 2
y = 1
width = 1
height = 3

[[location]]
name = "table"
x = 1
y = 6.5

[robot]
speed = 0.5
radius = 0.25
x = 1
y = 1
)";

// The exact text of the diagnostic that reading `text` as bad.world.toml reports, or "" when it reads.
std::string diagnostic_of(const std::string& text) {
  try {
    read_world(text, "bad.world.toml");
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "";
}

TEST(WorldReader, ReadsEveryTableOfTheSample) {
  World world = read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/" + sample);
  EXPECT_EQ(world.width, 10.0);
  EXPECT_EQ(world.height, 8.0);
  ASSERT_EQ(world.obstacles.size(), 2u);
  EXPECT_EQ(world.obstacles[0].name, "shelf");
  EXPECT_EQ(world.obstacles[0].box, (Rectangle{2, 1, 1, 3}));
  EXPECT_EQ(world.obstacles[1].name, "");
  ASSERT_EQ(world.locations.size(), 3u);
  EXPECT_EQ(world.locations[1].name, "workbench");
  EXPECT_EQ(world.locations[1].position, (Point{9, 1}));
  EXPECT_TRUE(world.locations[2].random);
  ASSERT_EQ(world.objects.size(), 3u);
  EXPECT_EQ(world.objects[0].colour, "red");
  EXPECT_EQ(world.objects[0].location, "table");
  EXPECT_EQ(world.objects[0].position, (Point{1, 6.5}));
  EXPECT_FALSE(world.objects[1].location.has_value());
  EXPECT_EQ(world.objects[1].position, (Point{4.5, 2}));
  EXPECT_TRUE(world.objects[2].random);
  EXPECT_EQ(world.robot.name, "robot");
  EXPECT_EQ(world.robot.speed, 0.5);
  EXPECT_EQ(world.robot.radius, 0.25);
  EXPECT_EQ(world.robot.start, (Point{1, 1}));
  ASSERT_EQ(world.humans.size(), 1u);
  EXPECT_EQ(world.humans[0].position, (Point{8, 6.5}));
  EXPECT_EQ(world.humans[0].speed, 1.2);
  ASSERT_EQ(world.observations.size(), 2u);
  EXPECT_EQ(world.observations[0].time, 0.5);
  EXPECT_EQ(world.observations[0].channel, "speech");
  EXPECT_EQ(world.observations[0].value, "bring-red");
  EXPECT_EQ(world.observations[0].confidence, 0.8);
  EXPECT_EQ(world.observations[1].time, 0.5) << "the same time: one dialogue turn";
  EXPECT_EQ(world.observations[1].channel, "point");
  EXPECT_EQ(world.observations[1].value, "red-cube");
}

// minimal, then one [[observation]] table (at line 23) holding `keys`.
std::string with_observation(const std::string& keys) { return minimal + "\n[[observation]]\n" + keys; }

TEST(WorldReader, ReadsAnObservationsChannelAndValueWithConfidenceOneByDefault) {
  World world = read_world(with_observation("time = 2\nchannel = \"reply\"\nvalue = \"yes\"\n"), "w.world.toml");
  ASSERT_EQ(world.observations.size(), 1u);
  EXPECT_EQ(world.observations[0].time, 2.0);
  EXPECT_EQ(world.observations[0].channel, "reply");
  EXPECT_EQ(world.observations[0].value, "yes");
  EXPECT_EQ(world.observations[0].confidence, 1.0);
}

TEST(WorldReader, KeepsTheLocationOfEachObservationsTable) {
  World world = read_world(with_observation("time = 2\nchannel = \"speech\"\nvalue = \"bring-glue\"\n\n"
                                            "[[observation]]\ntime = 1\nchannel = \"point\"\nvalue = \"glue\"\n"),
                           "w.world.toml");
  ASSERT_EQ(world.observations.size(), 2u);
  // Sorted by time: the second table (line 28) comes first.
  const core::SourceLocation& first = world.observations[0].location;
  EXPECT_EQ(first.file, "w.world.toml");
  EXPECT_EQ(first.line, 28u);
  EXPECT_EQ(first.column, 1u);
  EXPECT_EQ(world.observations[0].value, "glue");
  EXPECT_EQ(world.observations[1].location.line, 23u);
  EXPECT_EQ(world.observations[1].location.column, 1u);
}

TEST(WorldReader, ReportsAnObservationWithoutChannelAtItsTable) {
  EXPECT_EQ(diagnostic_of(with_observation("time = 1\nvalue = \"yes\"\n")),
            "bad.world.toml:23:1: error: missing key 'channel' in [[observation]]");
}

TEST(WorldReader, ReportsAnObservationWithoutValueAtItsTable) {
  EXPECT_EQ(diagnostic_of(with_observation("time = 1\nchannel = \"reply\"\n")),
            "bad.world.toml:23:1: error: missing key 'value' in [[observation]]");
}

TEST(WorldReader, ReportsTheOldObservationKeyAsUnknown) {
  EXPECT_EQ(diagnostic_of(with_observation("time = 1\nobservation = \"say-red\"\n")),
            "bad.world.toml:25:1: error: unknown key 'observation' in [[observation]]");
}

TEST(WorldReader, ReportsAnObservationsNegativeTimeAtTheValue) {
  EXPECT_EQ(diagnostic_of(with_observation("time = -1\nchannel = \"reply\"\nvalue = \"yes\"\n")),
            "bad.world.toml:24:8: error: an observation's time must not be negative");
}

TEST(WorldReader, SortsTheScriptByTimeAndDefaultsToTheOnlyHuman) {
  World world = read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/" + sample);
  ASSERT_EQ(world.script.size(), 2u);
  EXPECT_EQ(world.script[0].time, 1.5);
  EXPECT_EQ(world.script[0].action, HumanAction::Idle);
  EXPECT_TRUE(world.script[0].arguments.empty());
  EXPECT_EQ(world.script[1].time, 5.0);
  EXPECT_EQ(world.script[1].human, "human");
  EXPECT_EQ(world.script[1].action, HumanAction::Move);
  EXPECT_EQ(world.script[1].arguments, std::vector<std::string>{"workbench"});
}

TEST(WorldReader, SpellsEveryHumanActionBothWays) {
  for (std::string_view name :
       {"idle", "move", "take", "give", "receive", "place", "leave", "clean", "glue", "attach"}) {
    std::optional<HumanAction> action = parse_human_action(name);
    ASSERT_TRUE(action.has_value()) << name;
    EXPECT_EQ(to_string(*action), name);
  }
  EXPECT_FALSE(parse_human_action("dance").has_value());
}

TEST(WorldReader, ReadsTheMinimalWorld) { EXPECT_EQ(diagnostic_of(minimal), ""); }

TEST(WorldReader, ReportsLineAndColumnOfMalformedToml) {
  EXPECT_EQ(
      diagnostic_of(minimal + "[[object]]\nname = \"red\nx = 1\n"),
      "bad.world.toml:23:12: error: Error while parsing string: unescaped control characters other than TAB (U+0009) "
      "are explicitly prohibited");
}

TEST(WorldReader, ReportsAnUnknownKeyAtTheKey) {
  EXPECT_EQ(diagnostic_of(minimal + "colour = \"purple\"\n"),
            "bad.world.toml:22:1: error: unknown key 'colour' in [robot]");
}

TEST(WorldReader, ReportsAnUnknownTable) {
  EXPECT_EQ(diagnostic_of(minimal + "[[obstacles]]\nx = 1\n"),
            "bad.world.toml:22:3: error: unknown key 'obstacles' in the world file (did you mean 'obstacle'?)");
}

// Every key of a real world, misspelt, is named with the key meant: here the robot's radius.
TEST(WorldReader, NamesTheKeyMeantForAMisspeltKeyOfARealWorld) {
  std::ifstream in(test::source_path("domains/pick-carry-place/world.toml"));
  std::ostringstream text;
  text << in.rdbuf();
  std::string world = text.str();
  ASSERT_NE(world.find("\nradius = 0.25\n"), std::string::npos);
  world.replace(world.find("\nradius = 0.25\n"), 7, "\nradus");
  EXPECT_EQ(diagnostic_of(world),
            "bad.world.toml:75:1: error: unknown key 'radus' in [robot] (did you mean 'radius'?)");
}

TEST(WorldReader, RefusesAnEmptyName) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[human]]\nname = \"\"\nx = 8\ny = 1\n"),
            "bad.world.toml:24:8: error: 'name' must not be empty");
}

TEST(WorldReader, ReportsAMissingFieldAtItsTable) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[human]]\nname = \"human\"\nx = 8\n"),
            "bad.world.toml:23:1: error: missing key 'y' in [[human]]");
}

TEST(WorldReader, ReportsAMissingTable) {
  EXPECT_EQ(diagnostic_of("[map]\nwidth = 10\nheight = 8\n"), "bad.world.toml: error: missing table [robot]");
}

TEST(WorldReader, ReportsAWrongTypeAtTheValue) {
  std::string text = minimal;
  text.replace(text.find("speed = 0.5"), 11, "speed = \"fast\"");
  EXPECT_EQ(diagnostic_of(text), "bad.world.toml:18:9: error: 'speed' must be a number, not a string");
}

TEST(WorldReader, ReportsAnObjectOutsideTheMap) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[object]]\nname = \"red-cube\"\ncolour = \"red\"\nx = 12\ny = 3\n"),
            "bad.world.toml:26:5: error: object 'red-cube' at (12, 3) lies outside the 10 x 8 map");
}

TEST(WorldReader, ReportsAnObjectInsideAnObstacle) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[object]]\nname = \"red-cube\"\ncolour = \"red\"\nx = 2.5\ny = 2\n"),
            "bad.world.toml:26:5: error: object 'red-cube' at (2.5, 2) lies inside obstacle 'shelf'");
}

TEST(WorldReader, ReportsALocationInsideAnUnnamedObstacle) {
  std::string text = minimal;
  text.replace(text.find("name = \"shelf\"\n"), 15, "");
  text.replace(text.find("x = 1\ny = 6.5"), 13, "x = 2.5\ny = 2");
  EXPECT_EQ(diagnostic_of(text), "bad.world.toml:13:5: error: location 'table' at (2.5, 2) lies inside obstacle 1");
}

TEST(WorldReader, ReportsAnUnknownLocationName) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[object]]\nname = \"red-cube\"\ncolour = \"red\"\nlocation = \"tabel\"\n"),
            "bad.world.toml:26:12: error: unknown location 'tabel' (did you mean 'table'?)");
  EXPECT_EQ(diagnostic_of(minimal + "\n[[object]]\nname = \"red-cube\"\ncolour = \"red\"\nlocation = \"kitchen\"\n"),
            "bad.world.toml:26:12: error: unknown location 'kitchen'")
      << "no location is near";
}

TEST(WorldReader, ReportsAnObjectPlacedTwice) {
  EXPECT_EQ(
      diagnostic_of(minimal +
                    "\n[[object]]\nname = \"red-cube\"\ncolour = \"red\"\nlocation = \"table\"\nrandom = true\n"),
      "bad.world.toml:23:1: error: object 'red-cube' needs exactly one of 'location', 'x' and 'y', or 'random = true'");
}

TEST(WorldReader, ReportsAnUnknownScriptAction) {
  EXPECT_EQ(
      diagnostic_of(minimal + "\n[[human]]\nname = \"human\"\nx = 8\ny = 6\n\n[[script]]\ntime = 1\naction = "
                              "\"dance\"\n"),
      "bad.world.toml:30:10: error: unknown action 'dance' (idle, move, take, give, receive, place, leave, clean, "
      "glue or attach)");
}

TEST(WorldReader, ReportsADuplicateLocation) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[location]]\nname = \"table\"\nx = 3\ny = 6\n"),
            "bad.world.toml:24:8: error: duplicate location 'table'");
}

TEST(WorldReader, ReportsAConfidenceOutsideZeroToOneAtTheValue) {
  EXPECT_EQ(diagnostic_of(with_observation("time = 1\nchannel = \"speech\"\nvalue = \"yes\"\nconfidence = 1.5\n")),
            "bad.world.toml:27:14: error: an observation's confidence must lie in [0, 1]");
  EXPECT_EQ(diagnostic_of(with_observation("time = 1\nchannel = \"speech\"\nvalue = \"yes\"\nconfidence = -0.1\n")),
            "bad.world.toml:27:14: error: an observation's confidence must lie in [0, 1]");
  EXPECT_EQ(diagnostic_of(with_observation("time = 1\nchannel = \"speech\"\nvalue = \"yes\"\nconfidence = 0\n")), "");
}

TEST(WorldReader, ReportsARobotWhoseDiscOverlapsAnObstacle) {
  std::string text = minimal;
  text.replace(text.find("x = 1\ny = 1\n"), 12, "x = 1.9\ny = 2\n");
  EXPECT_EQ(diagnostic_of(text),
            "bad.world.toml:20:5: error: robot 'robot' at (1.9, 2) overlaps obstacle 'shelf' (radius 0.25)");
}

TEST(WorldReader, ReportsATableGivenWhereAnArrayOfTablesIsExpected) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[human]\nname = \"human\"\n"),
            "bad.world.toml:23:1: error: 'human' must be an array of tables ([[human]]), not a table");
}

TEST(WorldReader, ReportsAnArgumentThatIsNotAString) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[human]]\nname = \"human\"\nx = 8\ny = 6\n\n[[script]]\ntime = 1\naction = "
                                    "\"move\"\narguments = [\"table\", 3]\n"),
            "bad.world.toml:31:23: error: 'arguments' must hold strings, not an integer");
}

TEST(WorldReader, ReportsAScriptWithoutItsHumanWhenThereAreSeveral) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[human]]\nname = \"ann\"\nx = 8\ny = 6\n\n[[human]]\nname = \"bob\"\nx = 8\ny "
                                    "= 5\n\n[[script]]\ntime = 1\naction = \"idle\"\n"),
            "bad.world.toml:33:1: error: missing key 'human' in [[script]]: the world has 2 humans");
}

// The minimal world with one human, the objects red-cube (at the table) and blue-cube (at 4, 2), and `script`.
std::string with_script(const std::string& script) {
  return minimal +
         "\n[[object]]\nname = \"red-cube\"\ncolour = \"red\"\nlocation = \"table\"\n"
         "\n[[object]]\nname = \"blue-cube\"\ncolour = \"blue\"\nx = 4\ny = 2\n"
         "\n[[human]]\nname = \"human\"\nx = 8\ny = 6\n"
         "\n[[script]]\ntime = 1\n" +
         script;
}

TEST(WorldReader, ReadsEveryScriptActionWithItsArguments) {
  World world = read_world(with_script("action = \"move\"\narguments = [\"table\"]\n"
                                       "\n[[script]]\ntime = 2\naction = \"take\"\narguments = [\"red-cube\"]\n"
                                       "\n[[script]]\ntime = 3\naction = \"give\"\narguments = [\"red-cube\"]\n"
                                       "\n[[script]]\ntime = 4\naction = \"receive\"\narguments = [\"blue-cube\"]\n"
                                       "\n[[script]]\ntime = 5\naction = \"place\"\narguments = [\"blue-cube\", "
                                       "\"table\"]\n"
                                       "\n[[script]]\ntime = 6\naction = \"idle\"\n"
                                       "\n[[script]]\ntime = 7\naction = \"leave\"\narguments = []\n"),
                           "good.world.toml");
  ASSERT_EQ(world.script.size(), 7u);
  EXPECT_EQ(world.script[4].action, HumanAction::Place);
  EXPECT_EQ(world.script[4].arguments, (std::vector<std::string>{"blue-cube", "table"}));
  EXPECT_EQ(world.script[6].action, HumanAction::Leave);
}

TEST(WorldReader, ReportsAnUnknownLocationInTheScriptAtTheArgument) {
  EXPECT_EQ(diagnostic_of(with_script("action = \"move\"\narguments = [\"tabel\"]\n")),
            "bad.world.toml:42:14: error: unknown location 'tabel' (did you mean 'table'?)");
}

TEST(WorldReader, ReportsAnUnknownObjectInTheScriptAtTheArgument) {
  EXPECT_EQ(diagnostic_of(with_script("action = \"place\"\narguments = [\"green-cube\", \"table\"]\n")),
            "bad.world.toml:42:14: error: unknown object 'green-cube' (did you mean 'red-cube'?)");
  EXPECT_EQ(diagnostic_of(with_script("action = \"place\"\narguments = [\"red-cube\", \"shelf\"]\n")),
            "bad.world.toml:42:26: error: unknown location 'shelf'");
}

TEST(WorldReader, ReportsAnObjectWhereTheScriptWantsALocation) {
  EXPECT_EQ(diagnostic_of(with_script("action = \"place\"\narguments = [\"table\", \"red-cube\"]\n")),
            "bad.world.toml:42:14: error: unknown object 'table'");
}

TEST(WorldReader, ReportsTheWrongNumberOfScriptArguments) {
  EXPECT_EQ(diagnostic_of(with_script("action = \"place\"\narguments = [\"red-cube\"]\n")),
            "bad.world.toml:42:13: error: 'place' takes 2 arguments (an object and a location), not 1");
  EXPECT_EQ(diagnostic_of(with_script("action = \"leave\"\narguments = [\"table\"]\n")),
            "bad.world.toml:42:13: error: 'leave' takes no arguments, not 1");
  EXPECT_EQ(diagnostic_of(with_script("action = \"take\"\n")),
            "bad.world.toml:39:1: error: 'take' takes 1 argument (an object), not 0");
}

// with_script's world with slot1 at the table and slot2 at (5, 5), and `script` as the entry at 1 s.
std::string with_slots(const std::string& script) {
  return with_script(script) +
         "\n[[slot]]\nname = \"slot1\"\nlocation = \"table\"\n"
         "\n[[slot]]\nname = \"slot2\"\nx = 5\ny = 5\n";
}

TEST(WorldReader, ReadsSlotsAtALocationOrAPoint) {
  World world = read_world(with_slots("action = \"idle\"\n"), "good.world.toml");
  ASSERT_EQ(world.slots.size(), 2u);
  EXPECT_EQ(world.slots[0].name, "slot1");
  EXPECT_EQ(world.slots[0].location, "table");
  EXPECT_EQ(world.slots[0].position, (Point{1, 6.5}));
  EXPECT_EQ(world.slots[0].source.line, 43u);
  EXPECT_FALSE(world.slots[1].location.has_value());
  EXPECT_EQ(world.slots[1].position, (Point{5, 5}));
  EXPECT_EQ(world.find_slot("slot2"), &world.slots[1]);
  EXPECT_EQ(world.find_slot("table"), nullptr);
}

TEST(WorldReader, ReadsTheWorkActionsWithTheirArguments) {
  World world = read_world(with_slots("action = \"clean\"\narguments = [\"slot1\"]\n"
                                      "\n[[script]]\ntime = 2\naction = \"glue\"\narguments = [\"slot1\"]\n"
                                      "\n[[script]]\ntime = 3\naction = \"attach\"\narguments = [\"red-cube\", "
                                      "\"slot1\"]\n"),
                           "good.world.toml");
  ASSERT_EQ(world.script.size(), 3u);
  EXPECT_EQ(world.script[0].action, HumanAction::Clean);
  EXPECT_EQ(world.script[1].action, HumanAction::Glue);
  EXPECT_EQ(world.script[2].action, HumanAction::Attach);
  EXPECT_EQ(world.script[2].arguments, (std::vector<std::string>{"red-cube", "slot1"}));
}

TEST(WorldReader, ReportsAnUnknownSlotInTheScriptAtTheArgument) {
  EXPECT_EQ(diagnostic_of(with_slots("action = \"clean\"\narguments = [\"slot3\"]\n")),
            "bad.world.toml:42:14: error: unknown slot 'slot3' (did you mean 'slot1'?)");
  EXPECT_EQ(diagnostic_of(with_slots("action = \"attach\"\narguments = [\"red-cube\", \"table\"]\n")),
            "bad.world.toml:42:26: error: unknown slot 'table'");
}

TEST(WorldReader, ReportsTheWrongNumberOfWorkArguments) {
  EXPECT_EQ(diagnostic_of(with_slots("action = \"glue\"\narguments = [\"slot1\", \"slot2\"]\n")),
            "bad.world.toml:42:13: error: 'glue' takes 1 argument (a slot), not 2");
  EXPECT_EQ(diagnostic_of(with_slots("action = \"attach\"\narguments = [\"slot1\"]\n")),
            "bad.world.toml:42:13: error: 'attach' takes 2 arguments (an object and a slot), not 1");
}

TEST(WorldReader, ReportsASlotWithBothOrNeitherPlace) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[slot]]\nname = \"slot1\"\nlocation = \"table\"\nx = 3\n"),
            "bad.world.toml:23:1: error: slot 'slot1' needs either 'location' or 'x' and 'y'");
  EXPECT_EQ(diagnostic_of(minimal + "\n[[slot]]\nname = \"slot1\"\n"),
            "bad.world.toml:23:1: error: slot 'slot1' needs either 'location' or 'x' and 'y'");
}

TEST(WorldReader, ReportsASlotAtAnUnknownLocationOrInsideAnObstacle) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[slot]]\nname = \"slot1\"\nlocation = \"tabel\"\n"),
            "bad.world.toml:25:12: error: unknown location 'tabel' (did you mean 'table'?)");
  EXPECT_EQ(diagnostic_of(minimal + "\n[[slot]]\nname = \"slot1\"\nx = 2.5\ny = 2\n"),
            "bad.world.toml:25:5: error: slot 'slot1' at (2.5, 2) lies inside obstacle 'shelf'");
}

TEST(WorldReader, ReportsASlotNamedLikeAnotherThing) {
  EXPECT_EQ(diagnostic_of(with_slots("action = \"idle\"\n") + "\n[[slot]]\nname = \"slot1\"\nx = 5\ny = 6\n"),
            "bad.world.toml:53:8: error: duplicate slot 'slot1'");
  EXPECT_EQ(diagnostic_of(minimal + "\n[[slot]]\nname = \"table\"\nx = 5\ny = 6\n"),
            "bad.world.toml:24:8: error: slot 'table' has the name of a location");
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\n") + "\n[[slot]]\nname = \"red-cube\"\nx = 5\ny = 6\n"),
            "bad.world.toml:44:8: error: slot 'red-cube' has the name of an object");
  EXPECT_EQ(diagnostic_of(minimal + "\n[[slot]]\nname = \"robot\"\nx = 5\ny = 6\n"),
            "bad.world.toml:24:8: error: slot 'robot' has the robot's name");
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\n") + "\n[[slot]]\nname = \"human\"\nx = 5\ny = 6\n"),
            "bad.world.toml:44:8: error: slot 'human' has the name of a human");
}

TEST(WorldReader, ReportsABadSlotInAFileAtItsPath) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("saphari-world-slot-" + std::to_string(::getpid()) + ".world.toml");
  {
    std::ofstream out(path);
    out << minimal << "\n[[slot]]\nname = \"slot1\"\nlocation = \"table\"\ncolour = \"red\"\n";
  }
  std::string diagnostic;
  try {
    read_world_file(path.string());
  } catch (const core::InputError& error) {
    diagnostic = core::format(error.diagnostic());
  }
  std::filesystem::remove(path);
  EXPECT_EQ(diagnostic, path.string() + ":26:1: error: unknown key 'colour' in [[slot]]");
}

TEST(WorldReader, ReadsTheConditionsOfAScriptEntryAsWritten) {
  World world = read_world(with_slots("action = \"glue\"\narguments = [\"slot1\"]\nwhen = [\"human.near\", "
                                      "\"-robot.moving\", \"robot.at(table)\", \"dist(robot,human)\", "
                                      "\"red-cube.human\", \"hand.blue-cube\", \"slot1.pasted\"]\n"),
                           "good.world.toml");
  ASSERT_EQ(world.script.size(), 1u);
  EXPECT_EQ(world.script[0].when,
            (std::vector<std::string>{"human.near", "-robot.moving", "robot.at(table)", "dist(robot,human)",
                                      "red-cube.human", "hand.blue-cube", "slot1.pasted"}));
  EXPECT_TRUE(read_world(with_script("action = \"idle\"\n"), "good.world.toml").script[0].when.empty());
}

TEST(WorldReader, ReportsAMalformedConditionAtTheString) {
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\nwhen = [\"robot.at(table\"]\n")),
            "bad.world.toml:42:9: error: malformed condition 'robot.at(table': missing ')'");
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\nwhen = [\"human.near\", \"human. near\"]\n")),
            "bad.world.toml:42:23: error: malformed condition 'human. near': unexpected white space");
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\nwhen = [3]\n")),
            "bad.world.toml:42:9: error: 'when' must hold strings, not an integer");
}

TEST(WorldReader, ReportsAnUnknownNameInAConditionAtTheString) {
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\nwhen = [\"robot.at(tabel)\"]\n")),
            "bad.world.toml:42:9: error: unknown name 'tabel' in condition 'robot.at(tabel)'");
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\nwhen = [\"-human.close\"]\n")),
            "bad.world.toml:42:9: error: unknown name 'close' in condition '-human.close'");
}

TEST(WorldReader, ReportsABadConditionInAFileAtItsPath) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("saphari-world-when-" + std::to_string(::getpid()) + ".world.toml");
  {
    std::ofstream out(path);
    out << with_script("action = \"idle\"\nwhen = [\"hmuan.near\"]\n");
  }
  std::string diagnostic;
  try {
    read_world_file(path.string());
  } catch (const core::InputError& error) {
    diagnostic = core::format(error.diagnostic());
  }
  std::filesystem::remove(path);
  EXPECT_EQ(diagnostic, path.string() + ":42:9: error: unknown name 'hmuan' in condition 'hmuan.near'");
}

// The reason parse_condition() gives for `text`, or "" when it reads.
std::string condition_error(const std::string& text) {
  try {
    parse_condition(text);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(Condition, ReadsSubjectPropertyArgumentsAndNegation) {
  EXPECT_EQ(parse_condition("glue-bottle.human1"), (Condition{false, "glue-bottle", "human1", {}}));
  EXPECT_EQ(parse_condition("robot1.at(work1)"), (Condition{false, "robot1", "at", {"work1"}}));
  EXPECT_EQ(parse_condition("dist(robot1,human1)"), (Condition{false, "", "dist", {"robot1", "human1"}}));
  EXPECT_EQ(parse_condition("-robot1.moving"), (Condition{true, "robot1", "moving", {}}));
  EXPECT_EQ(parse_condition("present"), (Condition{false, "", "present", {}}));
  for (const char* text : {"glue-bottle.human1", "robot1.at(work1)", "dist(robot1,human1)", "-robot1.moving"}) {
    EXPECT_EQ(to_string(parse_condition(text)), text);
  }
}

TEST(Condition, SaysWhatIsMalformed) {
  EXPECT_EQ(condition_error(""), "malformed condition '': no fact");
  EXPECT_EQ(condition_error("-"), "malformed condition '-': no fact");
  EXPECT_EQ(condition_error(".near"), "malformed condition '.near': a name is missing before '.'");
  EXPECT_EQ(condition_error("human1."), "malformed condition 'human1.': a name is missing at the end");
  EXPECT_EQ(condition_error("a.b.c"), "malformed condition 'a.b.c': unexpected '.'");
  EXPECT_EQ(condition_error("at(x,)"), "malformed condition 'at(x,)': a name is missing before ')'");
  EXPECT_EQ(condition_error("at(x))"), "malformed condition 'at(x))': unexpected ')'");
  EXPECT_EQ(condition_error("at(x.y(z.w))"), "malformed condition 'at(x.y(z.w))': unexpected '.'");  // one level
  EXPECT_EQ(condition_error("at(x.y(z(w)))"), "malformed condition 'at(x.y(z(w)))': unexpected '('");
  EXPECT_EQ(condition_error("at(x)y"), "malformed condition 'at(x)y': unexpected 'y'");
  EXPECT_EQ(condition_error(" x"), "malformed condition ' x': unexpected white space");
}

TEST(Condition, NamesTheFirstNameThatIsNeitherAThingNorAFactWord) {
  const World world = read_world(with_slots("action = \"idle\"\n"), "good.world.toml");
  EXPECT_EQ(unknown_name(world, parse_condition("robot.at(table)")), std::nullopt);
  EXPECT_EQ(unknown_name(world, parse_condition("table.red-cube")), std::nullopt);
  EXPECT_EQ(unknown_name(world, parse_condition("slot2.installed")), std::nullopt);
  EXPECT_EQ(unknown_name(world, parse_condition("robot.at(shelf)")), "shelf");  // an obstacle is no thing
  EXPECT_EQ(unknown_name(world, parse_condition("roboter.at(x)")), "roboter");
}

TEST(Condition, ReadsAFactAsAnArgumentOneLevelDeepAsOneString) {
  EXPECT_EQ(parse_condition("human1.knows(glue-bottle.at(table))"),
            (Condition{false, "human1", "knows", {"glue-bottle.at(table)"}}));
  EXPECT_EQ(parse_condition("-human1.diverges(glue-bottle)"), (Condition{true, "human1", "diverges", {"glue-bottle"}}));
  EXPECT_EQ(parse_condition("p(a.b,c,dist(x,y),-d.e)"), (Condition{false, "", "p", {"a.b", "c", "dist(x,y)", "-d.e"}}));
  EXPECT_EQ(to_string(parse_condition("-human1.knows(glue-bottle.at(table))")), "-human1.knows(glue-bottle.at(table))");
  EXPECT_EQ(condition_error("h.knows(o.at(l)"), "malformed condition 'h.knows(o.at(l)': missing ')'");
  EXPECT_EQ(condition_error("h.knows(o.)"), "malformed condition 'h.knows(o.)': a name is missing before ')'");
}

TEST(Condition, KnowsTheBeliefWordsAndChecksTheNamesOfAnArgumentsFact) {
  const World world = read_world(with_slots("action = \"idle\"\n"), "good.world.toml");
  EXPECT_EQ(unknown_name(world, parse_condition("human.knows(red-cube.at(table))")), std::nullopt);
  EXPECT_EQ(unknown_name(world, parse_condition("-human.diverges(red-cube)")), std::nullopt);
  EXPECT_EQ(unknown_name(world, parse_condition("human.knows(red-cube.at(tabel))")), "tabel");
  EXPECT_EQ(unknown_name(world, parse_condition("human.knows(red-cub.at(table))")), "red-cub");
  EXPECT_EQ(unknown_name(world, parse_condition("human.knows(red-cube.lies(table))")), "lies");
  EXPECT_EQ(unknown_name(world, parse_condition("human.knows(-red-cube.at(table))")), "-red-cube")
      << "a '-' inside an argument is part of the name";
  EXPECT_EQ(unknown_name(world, Condition{false, "human", "knows", {"red-cube.("}}), "red-cube.(")
      << "a malformed argument built by hand is unknown as a whole";
}

TEST(WorldReader, ReadsABeliefConditionAndReportsAnUnknownNameInItsFact) {
  const World world = read_world(
      with_script("action = \"take\"\narguments = [\"red-cube\"]\nwhen = [\"human.knows(red-cube.at(table))\"]\n"),
      "good.world.toml");
  EXPECT_EQ(world.script[0].when, (std::vector<std::string>{"human.knows(red-cube.at(table))"}));
  EXPECT_EQ(diagnostic_of(with_script("action = \"idle\"\nwhen = [\"human.knows(red-cube.at(shelf))\"]\n")),
            "bad.world.toml:42:9: error: unknown name 'shelf' in condition 'human.knows(red-cube.at(shelf))'");
}

TEST(WorldReader, ReadsARandomLocationAndAHumansSpeed) {
  World world = read_world(minimal +
                               "\n[[location]]\nname = \"spot\"\nrandom = true\n"
                               "\n[[object]]\nname = \"cube\"\ncolour = \"red\"\nlocation = \"spot\"\n"
                               "\n[[human]]\nname = \"ann\"\nx = 8\ny = 6\nspeed = 1.4\n"
                               "\n[[human]]\nname = \"bob\"\nx = 8\ny = 5\n",
                           "good.world.toml");
  ASSERT_EQ(world.locations.size(), 2u);
  EXPECT_TRUE(world.locations[1].random);
  EXPECT_EQ(world.locations[1].source.line, 23u);
  EXPECT_EQ(world.objects[0].location, "spot");
  EXPECT_EQ(world.humans[0].speed, 1.4);
  EXPECT_EQ(world.humans[1].speed, 1.0);
}

TEST(WorldReader, ReportsALocationBothRandomAndPlaced) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[location]]\nname = \"spot\"\nrandom = true\nx = 3\n"),
            "bad.world.toml:23:1: error: location 'spot' needs exactly one of 'x' and 'y', or 'random = true'");
}

TEST(WorldReader, ReportsAHumanWhoDoesNotMove) {
  EXPECT_EQ(diagnostic_of(minimal + "\n[[human]]\nname = \"ann\"\nx = 8\ny = 6\nspeed = 0\n"),
            "bad.world.toml:27:9: error: a human's speed must be positive");
}

TEST(WorldReader, ReportsAFileThatCannotBeOpened) {
  try {
    read_world_file("tests/data/world/absent.world.toml");
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "tests/data/world/absent.world.toml: error: cannot open the world file");
  }
}

TEST(WorldReader, ReadsASlotThatStartsCleanedAndGlued) {
  World world = read_world(with_script("action = \"idle\"\n") +
                               "\n[[slot]]\nname = \"slot1\"\nlocation = \"table\"\ncleaned = true\nglued = true\n",
                           "good.world.toml");
  ASSERT_EQ(world.slots.size(), 1u);
  EXPECT_TRUE(world.slots[0].cleaned);
  EXPECT_TRUE(world.slots[0].glued);
  std::string glued_only = diagnostic_of(with_script("action = \"idle\"\n") +
                                         "\n[[slot]]\nname = \"slot1\"\nlocation = \"table\"\nglued = true\n");
  EXPECT_NE(glued_only.find("error: slot 'slot1' is glued but not cleaned"), std::string::npos) << glued_only;
}

// minimal with the object red-cube at the table and the human `human`, then `beliefs` from line 33 on.
std::string with_beliefs(const std::string& beliefs) {
  return minimal +
         "\n[[object]]\nname = \"red-cube\"\ncolour = \"red\"\nlocation = \"table\"\n"
         "\n[[human]]\nname = \"human\"\nx = 8\ny = 6\n\n" +
         beliefs;
}

TEST(WorldReader, AWorldWithoutBeliefTablesHasNoPerspectiveTaking) {
  const World world = read_world(with_beliefs(""), "good.world.toml");
  EXPECT_FALSE(world.perspective_taking);
  EXPECT_EQ(world.view_range, 0.0);
  EXPECT_TRUE(world.beliefs.empty());
  EXPECT_FALSE(read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/" + sample).perspective_taking);
}

TEST(WorldReader, ReadsTheViewRangeOfTheBeliefsTable) {
  const World world = read_world(with_beliefs("[beliefs]\nview_range = 4.5\n"), "good.world.toml");
  EXPECT_TRUE(world.perspective_taking);
  EXPECT_EQ(world.view_range, 4.5);
  const World unlimited = read_world(with_beliefs("[beliefs]\n"), "good.world.toml");
  EXPECT_TRUE(unlimited.perspective_taking);
  EXPECT_EQ(unlimited.view_range, 0.0);
}

TEST(WorldReader, ReadsInitialBeliefsAtALocationAPointOrUnknownAndTurnsPerspectiveTakingOn) {
  const World world = read_world(with_beliefs("[[belief]]\nhuman = \"human\"\nobject = \"red-cube\"\nx = 4\ny = 5\n"
                                              "\n[[human]]\nname = \"ann\"\nx = 7\ny = 6\n"
                                              "\n[[belief]]\nhuman = \"ann\"\nobject = \"red-cube\"\nunknown = true\n"),
                                 "good.world.toml");
  EXPECT_TRUE(world.perspective_taking);
  EXPECT_EQ(world.view_range, 0.0);
  ASSERT_EQ(world.beliefs.size(), 2u);
  EXPECT_EQ(world.beliefs[0].human, "human");
  EXPECT_EQ(world.beliefs[0].object, "red-cube");
  EXPECT_EQ(world.beliefs[0].position, (Point{4, 5}));
  EXPECT_FALSE(world.beliefs[0].location.has_value());
  EXPECT_EQ(world.beliefs[0].source.line, 33u);
  EXPECT_EQ(world.beliefs[1].human, "ann");
  EXPECT_FALSE(world.beliefs[1].position.has_value()) << "unknown";
  const World at_table =
      read_world(with_beliefs("[[belief]]\nobject = \"red-cube\"\nlocation = \"table\"\n"), "good.world.toml");
  ASSERT_EQ(at_table.beliefs.size(), 1u);
  EXPECT_EQ(at_table.beliefs[0].human, "human") << "the only human";
  EXPECT_EQ(at_table.beliefs[0].location, "table");
  EXPECT_EQ(at_table.beliefs[0].position, (Point{1, 6.5}));
}

TEST(WorldReader, ReportsANegativeViewRangeAtTheValue) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[beliefs]\nview_range = -1\n")),
            "bad.world.toml:34:14: error: the view range must not be negative");
  EXPECT_EQ(diagnostic_of(with_beliefs("[beliefs]\nrange = 3\n")),
            "bad.world.toml:34:1: error: unknown key 'range' in [beliefs]");
}

TEST(WorldReader, ReportsABeliefAboutAnUnknownHumanOrObjectAtTheValue) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nhuman = \"bob\"\nobject = \"red-cube\"\nunknown = true\n")),
            "bad.world.toml:34:9: error: unknown human 'bob'");
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"blue-cube\"\nunknown = true\n")),
            "bad.world.toml:34:10: error: unknown object 'blue-cube'");
}

TEST(WorldReader, NamesTheHumanOrObjectMeantByAMisspeltBelief) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nhuman = \"humna\"\nobject = \"red-cube\"\nunknown = true\n")),
            "bad.world.toml:34:9: error: unknown human 'humna' (did you mean 'human'?)");
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cub\"\nunknown = true\n")),
            "bad.world.toml:34:10: error: unknown object 'red-cub' (did you mean 'red-cube'?)");
}

TEST(WorldReader, ReportsABeliefWithoutItsHumanWhenThereAreSeveral) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[[human]]\nname = \"ann\"\nx = 7\ny = 6\n"
                                       "\n[[belief]]\nobject = \"red-cube\"\nunknown = true\n")),
            "bad.world.toml:38:1: error: missing key 'human' in [[belief]]: the world has 2 humans");
}

TEST(WorldReader, ReportsABeliefAtAnUnknownLocationAtTheValue) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nlocation = \"shelf\"\n")),
            "bad.world.toml:35:12: error: unknown location 'shelf'");
}

TEST(WorldReader, ReportsASecondBeliefOfAHumanAboutAnObjectWithTheFirst) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nunknown = true\n"
                                       "\n[[belief]]\nobject = \"red-cube\"\nlocation = \"table\"\n")),
            "bad.world.toml:38:10: error: a second belief of human 'human' about object 'red-cube'\n"
            "bad.world.toml:33:1: note: the first is here");
}

TEST(WorldReader, ReportsABeliefAtAPointOutsideTheMapOrInsideAnObstacle) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nx = 11\ny = 5\n")),
            "bad.world.toml:35:5: error: the belief of human 'human' about object 'red-cube' at (11, 5) lies outside "
            "the 10 x 8 map");
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nx = 2.5\ny = 2\n")),
            "bad.world.toml:35:5: error: the belief of human 'human' about object 'red-cube' at (2.5, 2) lies inside "
            "obstacle 'shelf'");
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nx = 4\n")),
            "bad.world.toml:33:1: error: missing key 'y' in [[belief]]");
}

TEST(WorldReader, ReportsABeliefWithBothOrNoneOfItsForms) {
  const std::string message =
      "bad.world.toml:33:1: error: the belief of human 'human' about object 'red-cube' needs exactly one of "
      "'location', 'x' and 'y', or 'unknown = true'";
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\n")), message);
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nlocation = \"table\"\nx = 4\ny = 5\n")),
            message);
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nlocation = \"table\"\nunknown = true\n")),
            message);
}

TEST(WorldReader, ReportsUnknownFalseAtTheValue) {
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nunknown = false\n")),
            "bad.world.toml:35:11: error: the belief of human 'human' about object 'red-cube' may only say 'unknown = "
            "true'");
  EXPECT_EQ(diagnostic_of(with_beliefs("[[belief]]\nobject = \"red-cube\"\nunknown = 1\n")),
            "bad.world.toml:35:11: error: 'unknown' must be a boolean, not an integer");
}

}  // namespace
}  // namespace saphari::world
