#include "saphari/plan/writer.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "saphari/core/file_header.hpp"

namespace saphari::plan {
namespace {

std::string version() { return std::string(core::saphari_version()); }

// A small transport plan: two actions, one task decomposed into them, and root.
Plan small_plan() {
  Plan plan;
  plan.domain = "transport";
  plan.problem = "p01";
  plan.seed = 42;
  plan.actions = {{0, "drive", {"truck-0", "city-loc-1", "city-loc-0"}, {}},
                  {1, "noop", {"truck-0", "city-loc-0"}, {}}};
  plan.root = {2};
  plan.decompositions = {{2, "get-to", {"truck-0", "city-loc-0"}, "m-drive", {0, 1}, {}}};
  return plan;
}

TEST(PlanWriter, WritesTheNativeFormatLineByLine) {
  EXPECT_EQ(plan_to_string(small_plan(), PlanFormat::Native), ";; saphari-plan 2 hatp-plan " + version() +
                                                                  " seed=42\n"
                                                                  "domain transport\n"
                                                                  "problem p01\n"
                                                                  "length 2\n"
                                                                  "action 0 drive truck-0 city-loc-1 city-loc-0\n"
                                                                  "action 1 noop truck-0 city-loc-0\n"
                                                                  "root 2\n"
                                                                  "task 2 get-to truck-0 city-loc-0 -> m-drive 0 1\n");
}

TEST(PlanWriter, WritesTheIpcBlockAfterTheHeader) {
  EXPECT_EQ(plan_to_string(small_plan(), PlanFormat::Ipc), ";; saphari-plan 2 hatp-plan " + version() +
                                                               " seed=42\n"
                                                               "==>\n"
                                                               "0 drive truck-0 city-loc-1 city-loc-0\n"
                                                               "1 noop truck-0 city-loc-0\n"
                                                               "root 2\n"
                                                               "2 get-to truck-0 city-loc-0 -> m-drive 0 1\n"
                                                               "<==\n");
}

TEST(PlanWriter, WritesJsonWithTheHeaderFieldsFirstAndKeysInAFixedOrder) {
  EXPECT_EQ(plan_to_string(small_plan(), PlanFormat::Json),
            "{\n"
            "  \"format\": \"saphari-plan\",\n"
            "  \"version\": 2,\n"
            "  \"tool\": \"hatp-plan\",\n"
            "  \"tool_version\": \"" +
                version() +
                "\",\n"
                "  \"seed\": 42,\n"
                "  \"domain\": \"transport\",\n"
                "  \"problem\": \"p01\",\n"
                "  \"actions\": [\n"
                "    {\n"
                "      \"id\": 0,\n"
                "      \"name\": \"drive\",\n"
                "      \"arguments\": [\n"
                "        \"truck-0\",\n"
                "        \"city-loc-1\",\n"
                "        \"city-loc-0\"\n"
                "      ]\n"
                "    },\n"
                "    {\n"
                "      \"id\": 1,\n"
                "      \"name\": \"noop\",\n"
                "      \"arguments\": [\n"
                "        \"truck-0\",\n"
                "        \"city-loc-0\"\n"
                "      ]\n"
                "    }\n"
                "  ],\n"
                "  \"root\": [\n"
                "    2\n"
                "  ],\n"
                "  \"decompositions\": [\n"
                "    {\n"
                "      \"id\": 2,\n"
                "      \"task\": \"get-to\",\n"
                "      \"arguments\": [\n"
                "        \"truck-0\",\n"
                "        \"city-loc-0\"\n"
                "      ],\n"
                "      \"method\": \"m-drive\",\n"
                "      \"subtasks\": [\n"
                "        0,\n"
                "        1\n"
                "      ]\n"
                "    }\n"
                "  ]\n"
                "}\n");
}

TEST(PlanWriter, WritesAnEmptyPlanWithABareRootLine) {
  Plan plan;
  plan.root = {0};
  plan.decompositions = {{0, "task1", {}, "donothing", {}, {}}};
  EXPECT_EQ(plan_to_string(plan, PlanFormat::Native), ";; saphari-plan 2 hatp-plan " + version() +
                                                          " seed=0\n"
                                                          "length 0\n"
                                                          "root 0\n"
                                                          "task 0 task1 -> donothing\n");
  EXPECT_EQ(plan_to_string(Plan{}, PlanFormat::Ipc),
            ";; saphari-plan 2 hatp-plan " + version() + " seed=0\n==>\nroot\n<==\n");
}

TEST(PlanWriter, WritesEmptyNamesAndListsInJson) {
  std::string text = plan_to_string(Plan{}, PlanFormat::Json);
  EXPECT_NE(text.find("  \"domain\": \"\",\n  \"problem\": \"\",\n  \"actions\": [],\n  \"root\": [],\n"
                      "  \"decompositions\": []\n}\n"),
            std::string::npos)
      << text;
}

TEST(PlanWriter, GivesTheSameBytesForTheSamePlan) {
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json, PlanFormat::Ipc}) {
    std::ostringstream first, second;
    write_plan(first, small_plan(), format);
    write_plan(second, small_plan(), format);
    EXPECT_EQ(first.str(), second.str());
  }
}

TEST(PlanWriter, RefusesANameItCouldNotReadBackAndWritesNothing) {
  Plan plan = small_plan();
  plan.actions[1].arguments[0] = "truck 0";
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json, PlanFormat::Ipc}) {
    std::ostringstream out;
    try {
      write_plan(out, plan, format);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& error) {
      EXPECT_STREQ(error.what(), "cannot write a plan with argument 'truck 0': not a plan name");
    }
    EXPECT_EQ(out.str(), "");
  }
}

TEST(PlanWriter, RefusesNamesThatAreNotUtf8InJson) {
  Plan plan = small_plan();
  plan.actions[0].name = "dr\xff";
  EXPECT_THROW(plan_to_string(plan, PlanFormat::Json), std::invalid_argument);
  EXPECT_NO_THROW(plan_to_string(plan, PlanFormat::Native));
}

TEST(PlanName, AcceptsHddlNamesAndRefusesSeparators) {
  EXPECT_TRUE(is_plan_name("city_loc-0"));
  EXPECT_TRUE(is_plan_name("Truck.1"));
  EXPECT_FALSE(is_plan_name(""));
  EXPECT_FALSE(is_plan_name("a b"));
  EXPECT_FALSE(is_plan_name("a\tb"));
  EXPECT_FALSE(is_plan_name("cost=3"));
  EXPECT_FALSE(is_plan_name("a;b"));
  EXPECT_FALSE(is_plan_name("->"));
  EXPECT_FALSE(is_plan_name(std::string("a\0b", 3)));
}

TEST(PlanFormatFlag, ParsesTheThreeFormatNames) {
  EXPECT_EQ(parse_plan_format("native"), PlanFormat::Native);
  EXPECT_EQ(parse_plan_format("json"), PlanFormat::Json);
  EXPECT_EQ(parse_plan_format("ipc"), PlanFormat::Ipc);
  EXPECT_EQ(parse_plan_format("IPC"), std::nullopt);
  EXPECT_EQ(parse_plan_format("xml"), std::nullopt);
  EXPECT_EQ(parse_plan_format(""), std::nullopt);
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json, PlanFormat::Ipc}) {
    EXPECT_EQ(parse_plan_format(plan_format_name(format)), format);
  }
}

}  // namespace
}  // namespace saphari::plan
