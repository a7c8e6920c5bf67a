#include "saphari/core/diagnostic.hpp"

#include <gtest/gtest.h>

#include <string>

namespace saphari::core {
namespace {

TEST(Diagnostic, FormatsFileLineColumnAndMessage) {
  EXPECT_EQ(format(Diagnostic{{"problems/airbus/p1.hddl", 42, 7}, "unknown task 'pick-part'", {}}),
            "problems/airbus/p1.hddl:42:7: error: unknown task 'pick-part'");
}

TEST(Diagnostic, LeavesOutUnknownPartsOfTheLocation) {
  EXPECT_EQ(format(Diagnostic{{"a.hddl", 0, 0}, "empty", {}}), "a.hddl: error: empty");
  EXPECT_EQ(format(Diagnostic{{"a.hddl", 3, 0}, "bad", {}}), "a.hddl:3: error: bad");
  EXPECT_EQ(format(Diagnostic{{}, "no file", {}}), "error: no file");
}

TEST(Diagnostic, PrintsNotesOnLinesOfTheirOwn) {
  Diagnostic d{{"d.hddl", 9, 3}, "task 'move' is declared twice", {{{"d.hddl", 2, 9}, "first declared here"}}};
  EXPECT_EQ(format(d), "d.hddl:9:3: error: task 'move' is declared twice\nd.hddl:2:9: note: first declared here");
}

// A hostile file's megabyte-long name must not make a megabyte-long message: its beginning and end are kept.
TEST(Diagnostic, CutsAVeryLongWordToItsBeginningAndEnd) {
  std::string name = "'" + std::string(1'000'000, 'w') + "'";
  EXPECT_EQ(format(Diagnostic{{"t.pomdp", 6, 4}, "unknown action " + name + " here", {{{}, "see " + name}}}),
            "t.pomdp:6:4: error: unknown action '" + std::string(99, 'w') + "..." + std::string(19, 'w') +
                "' here\nnote: see '" + std::string(99, 'w') + "..." + std::string(19, 'w') + "'");
  std::string short_enough(200, 'x');
  EXPECT_EQ(format(Diagnostic{{}, short_enough, {}}), "error: " + short_enough);
}

// Cutting inside a UTF-8 character would leave an invalid byte sequence in the message.
TEST(Diagnostic, CutsALongWordBetweenUtf8Characters) {
  std::string word = "a";
  for (int i = 0; i < 101; ++i) word += "\xc3\xa9";  // é, two bytes each: byte 100 is the second byte of one
  EXPECT_EQ(format(Diagnostic{{}, word, {}}), "error: " + word.substr(0, 99) + "..." + word.substr(183));
}

TEST(Diagnostic, InputErrorCarriesItsDiagnosticAndText) {
  InputError error({"x.toml", 1, 2}, "bad value");
  EXPECT_STREQ(error.what(), "x.toml:1:2: error: bad value");
  EXPECT_EQ(error.diagnostic().location.line, 1u);
}

}  // namespace
}  // namespace saphari::core
