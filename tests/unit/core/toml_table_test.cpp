#include "saphari/core/toml_table.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace saphari::core {
namespace {

// The diagnostic `read` throws, or "no error".
std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& error) {
    return format(error.diagnostic());
  }
  return "no error";
}

const char* const robot_file =
    "[robot]\n"         // 1
    "name = \"pr2\"\n"  // 2
    "speed = 0.5\n"     // 3
    "radius = 1\n"      // 4
    "ready = true\n"    // 5
    "tags = [\"a\", \"b\"]\n";

const TomlSchema robot_schema{"[robot]", {"name", "speed", "radius", "ready", "tags"}};

TomlTable robot_of(const TomlDocument& document) {
  return document.root({"the test file", {"robot"}}).table("robot", robot_schema);
}

TEST(TomlTable, ReadsNumbersFromIntegersAndFloats) {
  TomlDocument document(robot_file, "r.toml");
  TomlTable robot = robot_of(document);
  EXPECT_EQ(robot.number("speed"), 0.5);
  EXPECT_EQ(robot.number("radius"), 1.0);
  EXPECT_EQ(robot.optional_number("absent"), std::nullopt);
}

TEST(TomlTable, RefusesAValueOfAnotherTypeAtTheValue) {
  TomlDocument document(robot_file, "r.toml");
  TomlTable robot = robot_of(document);
  EXPECT_EQ(error_of([&] { robot.number("name"); }), "r.toml:2:8: error: 'name' must be a number, not a string");
  EXPECT_EQ(error_of([&] { robot.string("speed"); }),
            "r.toml:3:9: error: 'speed' must be a string, not a floating-point number");
  EXPECT_EQ(error_of([&] { robot.boolean("radius"); }),
            "r.toml:4:10: error: 'radius' must be a boolean, not an integer");
  EXPECT_EQ(error_of([&] { robot.strings("ready"); }),
            "r.toml:5:9: error: 'ready' must be an array of strings, not a boolean");
  EXPECT_EQ(error_of([&] {
              robot.table("tags", {"tags", {}});
            }),
            "r.toml:6:8: error: 'tags' must be a table, not an array");
  EXPECT_EQ(error_of([&] {
              robot.tables("name", {"[[name]]", {}});
            }),
            "r.toml:2:8: error: 'name' must be an array of tables ([[name]]), not a string");
  EXPECT_EQ(error_of([&] {
              robot.tables("tags", {"[[tags]]", {}});
            }),
            "r.toml:6:8: error: 'tags' must be an array of tables ([[tags]]), not an array of values");
}

TEST(TomlTable, TellsIntegersFromFloats) {
  TomlDocument document(robot_file, "r.toml");
  TomlTable robot = robot_of(document);
  EXPECT_EQ(robot.integer("radius"), 1);
  EXPECT_EQ(robot.optional_integer("absent"), std::nullopt);
  EXPECT_EQ(error_of([&] { robot.integer("speed"); }),
            "r.toml:3:9: error: 'speed' must be an integer, not a floating-point number");
}

TEST(TomlTable, RefusesNumbersThatAreNotFinite) {
  TomlDocument document("[map]\nwidth = inf\nheight = nan\n", "m.toml");
  TomlTable map = document.root({"the test file", {"map"}}).table("map", {"[map]", {"width", "height"}});
  EXPECT_EQ(error_of([&] { map.number("width"); }), "m.toml:2:9: error: 'width' must be a finite number");
  EXPECT_EQ(error_of([&] { map.optional_number("height"); }), "m.toml:3:10: error: 'height' must be a finite number");
}

TEST(TomlTable, ReadsStringsAndRefusesEmptyOnes) {
  TomlDocument document("[t]\nname = \"pr2\"\nempty = \"\"\n", "s.toml");
  TomlTable t = document.root({"the test file", {"t"}}).table("t", {"[t]", {"name", "empty"}});
  EXPECT_EQ(t.string("name"), "pr2");
  EXPECT_EQ(t.optional_string("absent"), std::nullopt);
  EXPECT_EQ(error_of([&] { t.optional_string("empty"); }), "s.toml:3:9: error: 'empty' must not be empty");
}

TEST(TomlTable, ReadsBooleans) {
  TomlDocument document(robot_file, "r.toml");
  TomlTable robot = robot_of(document);
  EXPECT_TRUE(robot.boolean("ready"));
  EXPECT_EQ(robot.optional_boolean("absent"), std::nullopt);
}

TEST(TomlTable, ReadsStringArraysWithTheLocationOfEachElement) {
  TomlDocument document(robot_file, "r.toml");
  std::vector<TomlString> tags = robot_of(document).strings("tags");
  ASSERT_EQ(tags.size(), 2u);
  EXPECT_EQ(tags[0].text, "a");
  EXPECT_EQ(format(Diagnostic{tags[0].where, "here", {}}), "r.toml:6:9: error: here");
  EXPECT_EQ(tags[1].text, "b");
  EXPECT_EQ(format(Diagnostic{tags[1].where, "here", {}}), "r.toml:6:14: error: here");
}

TEST(TomlTable, RefusesAnArrayElementThatIsNoStringOrEmptyAtTheElement) {
  TomlDocument document("[t]\nmixed = [\"a\", 2]\nblank = [\"a\", \"\"]\nnone = []\n", "a.toml");
  TomlTable t = document.root({"the test file", {"t"}}).table("t", {"[t]", {"mixed", "blank", "none"}});
  EXPECT_EQ(error_of([&] { t.strings("mixed"); }), "a.toml:2:15: error: 'mixed' must hold strings, not an integer");
  EXPECT_EQ(error_of([&] { t.optional_strings("blank"); }), "a.toml:3:15: error: 'blank' must not hold ''");
  EXPECT_EQ(error_of([&] { t.strings("none"); }), "a.toml:4:8: error: 'none' must not be empty");
  EXPECT_TRUE(t.optional_strings("none").empty());
  EXPECT_TRUE(t.optional_strings("absent").empty());
  EXPECT_EQ(error_of([&] { t.strings("absent"); }), "a.toml:1:1: error: missing key 'absent' in [t]");
}

TEST(TomlTable, ReportsAMissingKeyAtTheTable) {
  TomlDocument document("\n[robot]\nname = \"pr2\"\n", "r.toml");
  TomlTable robot = robot_of(document);
  EXPECT_EQ(error_of([&] { robot.number("speed"); }), "r.toml:2:1: error: missing key 'speed' in [robot]");
  EXPECT_EQ(error_of([&] { robot.boolean("ready"); }), "r.toml:2:1: error: missing key 'ready' in [robot]");
  EXPECT_EQ(error_of([&] { robot.integer("radius"); }), "r.toml:2:1: error: missing key 'radius' in [robot]");
  EXPECT_EQ(format(Diagnostic{robot.at("speed"), "here", {}}), "r.toml:2:1: error: here") << "at the table";
  EXPECT_EQ(format(Diagnostic{robot.at("name"), "here", {}}), "r.toml:3:8: error: here") << "at the value";
}

TEST(TomlTable, ReportsAMissingTopLevelTableAtTheFile) {
  TomlDocument document("[map]\n", "w.toml");
  TomlTable top = document.root({"the world file", {"map", "robot"}});
  EXPECT_EQ(error_of([&] { top.table("robot", robot_schema); }), "w.toml: error: missing table [robot]");
  EXPECT_EQ(top.optional_table("robot", robot_schema), std::nullopt);
  EXPECT_EQ(error_of([&] {
              top.table("map", {"[map]", {}}).table("grid", {"[map.grid]", {}});
            }),
            "w.toml:1:1: error: missing key 'grid' in [map]");
}

TEST(TomlTable, SaysHowToWriteATopLevelTableOfTheWrongType) {
  TomlDocument document("robot = 3\n", "w.toml");
  EXPECT_EQ(error_of([&] {
              document.root({"the world file", {"robot"}}).table("robot", robot_schema);
            }),
            "w.toml:1:9: error: 'robot' must be a table ([robot]), not an integer");
}

TEST(TomlTable, ReadsNestedTables) {
  TomlDocument document("[[intent]]\nname = \"glue\"\nexpect = { speech = \"glue\" }\n", "d.toml");
  std::vector<TomlTable> intents =
      document.root({"the dialogue file", {"intent"}}).tables("intent", {"[[intent]]", {"name", "expect"}});
  ASSERT_EQ(intents.size(), 1u);
  TomlTable expect = intents[0].table("expect", {"the expectations of intent 'glue'", {"speech"}});
  EXPECT_EQ(expect.string("speech"), "glue");
  EXPECT_EQ(format(Diagnostic{expect.where(), "here", {}}), "d.toml:3:10: error: here");
}

TEST(TomlTable, ReadsArraysOfTablesEachAtItsHeader) {
  TomlDocument document("[[object]]\nname = \"a\"\n\n[[object]]\nname = \"b\"\n", "w.toml");
  std::vector<TomlTable> objects =
      document.root({"the world file", {"object"}}).tables("object", {"[[object]]", {"name"}});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[1].string("name"), "b");
  EXPECT_EQ(objects[1].context(), "[[object]]");
  EXPECT_EQ(format(Diagnostic{objects[1].where(), "here", {}}), "w.toml:4:1: error: here");
  EXPECT_TRUE(document.root({"the world file", {"object"}}).tables("absent", {"[[absent]]", {}}).empty());
}

TEST(TomlTable, NamesTheNearestAllowedKeyOfAnUnknownKey) {
  TomlDocument document("[robot]\nsped = 1\n", "r.toml");
  EXPECT_EQ(error_of([&] { robot_of(document); }),
            "r.toml:2:1: error: unknown key 'sped' in [robot] (did you mean 'speed'?)");
}

TEST(TomlTable, NamesNoKeyWhenNoAllowedKeyIsNear) {
  TomlDocument document("[robot]\ncolour = \"red\"\n", "r.toml");
  EXPECT_EQ(error_of([&] { robot_of(document); }), "r.toml:2:1: error: unknown key 'colour' in [robot]");
}

TEST(TomlTable, NamesTheNearestTableOfAnUnknownTopLevelKey) {
  TomlDocument document("[robt]\nspeed = 1\n", "w.toml");
  EXPECT_EQ(error_of([&] {
              document.root({"the world file", {"map", "robot"}});
            }),
            "w.toml:1:2: error: unknown key 'robt' in the world file (did you mean 'robot'?)");
}

TEST(TomlTable, LeavesOtherKeysToOtherReadersUnlessNearAnAllowedOne) {
  TomlDocument document("[plotting]\ncolour = 1\n[executive]\nk_p = 1\n", "c.toml");
  EXPECT_NO_THROW(document.root({"the config file", {"executive"}, OtherKeys::RefusedWhenNear}));
  TomlDocument misspelt("[executve]\nk_p = 1\n", "c.toml");
  EXPECT_EQ(error_of([&] {
              misspelt.root({"the config file", {"executive"}, OtherKeys::RefusedWhenNear});
            }),
            "c.toml:1:2: error: unknown key 'executve' in the config file (did you mean 'executive'?)");
}

TEST(TomlTable, ListsTheKeysOfATableWhoseKeysTheFileChooses) {
  TomlDocument document("[confusion]\nglue = 0.9\nclean = \"x\"\n", "d.toml");
  TomlTable confusion =
      document.root({"the dialogue file", {"confusion"}}).table("confusion", {"the confusion", {}, OtherKeys::Allowed});
  std::vector<TomlString> keys = confusion.keys();
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[0].text, "clean") << "in the order of the names";
  EXPECT_EQ(format(Diagnostic{keys[0].where, "here", {}}), "d.toml:3:1: error: here");
  EXPECT_EQ(keys[1].text, "glue");
  EXPECT_EQ(confusion.number("glue"), 0.9);
  EXPECT_EQ(confusion.kind("clean"), TomlKind::String);
  EXPECT_EQ(confusion.kind("absent"), TomlKind::Nothing);
  EXPECT_EQ(describe(confusion.kind("glue")), "a floating-point number");
}

TEST(TomlTable, ReopensATableUnderANarrowerSchema) {
  TomlDocument document("[[move]]\nkind = \"wait\"\nintents = [\"glue\"]\n", "d.toml");
  std::vector<TomlTable> moves =
      document.root({"the dialogue file", {"move"}}).tables("move", {"a [[move]]", {"kind", "intents"}});
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].string("kind"), "wait");
  EXPECT_EQ(error_of([&] {
              moves[0].reopened({"a wait move", {"kind"}});
            }),
            "d.toml:3:1: error: unknown key 'intents' in a wait move");
}

TEST(TomlTable, FailsAtTheValueOfAKey) {
  TomlDocument document(robot_file, "r.toml");
  EXPECT_EQ(error_of([&] { robot_of(document).fail("speed", "too slow"); }), "r.toml:3:9: error: too slow");
}

TEST(TomlDocument, ReportsMalformedTomlAtToml) {
  EXPECT_EQ(error_of([] { TomlDocument("[map\n", "bad.toml"); }).rfind("bad.toml:1:", 0), 0u);
}

TEST(TomlDocument, KeepsItsTablesValidWhenMoved) {
  TomlDocument first(robot_file, "r.toml");
  TomlTable robot = robot_of(first);
  TomlDocument document(std::move(first));
  EXPECT_EQ(robot.string("name"), "pr2");
  EXPECT_EQ(robot.at("name").file, "r.toml");
  EXPECT_EQ(document.file(), "r.toml");
}

}  // namespace
}  // namespace saphari::core
