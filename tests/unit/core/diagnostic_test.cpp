#include "saphari/core/diagnostic.hpp"

#include <gtest/gtest.h>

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

TEST(Diagnostic, InputErrorCarriesItsDiagnosticAndText) {
  InputError error({"x.toml", 1, 2}, "bad value");
  EXPECT_STREQ(error.what(), "x.toml:1:2: error: bad value");
  EXPECT_EQ(error.diagnostic().location.line, 1u);
}

}  // namespace
}  // namespace saphari::core
