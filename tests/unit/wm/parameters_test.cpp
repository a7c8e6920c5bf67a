#include "saphari/wm/parameters.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "saphari/core/diagnostic.hpp"
#include "test_paths.hpp"

namespace saphari::wm {
namespace {

// The located diagnostic of `read`, or "no error".
std::string diagnostic_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "no error";
}

// The message of the std::invalid_argument `set` throws, or "no error".
std::string usage_error_of(const std::function<void()>& set) {
  try {
    set();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no error";
}

// The text of domains/airbus/executive.toml with `from` (found once) replaced by `to`.
std::string airbus_executive_with(const std::string& from, const std::string& to) {
  std::ifstream in(test::source_path("domains/airbus/executive.toml"));
  std::ostringstream text;
  text << in.rdbuf();
  std::string config = text.str();
  const std::size_t at = config.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) config.replace(at, from.size(), to);
  return config;
}

TEST(Parameters, ConfigErrorsAreLocatedAndUnknownNamesRefused) {
  Parameters p;
  EXPECT_THROW(set_parameter(p, "k_q", 1), std::invalid_argument);
  EXPECT_THROW(set_parameter(p, "tick", 0), std::invalid_argument);
  set_parameter(p, "k_p", 6);
  EXPECT_EQ(p.k_p, 6);
  EXPECT_EQ(diagnostic_of([&] { read_parameters_file(test::source_path("tests/data/wm/bad-config.toml"), p); }),
            test::source_path("tests/data/wm/bad-config.toml") + ":3:7: error: 'k_p' must be a number, not a string");
}

TEST(Parameters, NamesTheNearestParameterOfAnUnknownSetName) {
  Parameters p;
  EXPECT_EQ(usage_error_of([&] { set_parameter(p, "plan_ordr", 1); }),
            "unknown parameter 'plan_ordr' (did you mean 'plan_order'?)");
  EXPECT_EQ(usage_error_of([&] { set_parameter(p, "k_q", 1); }), "unknown parameter 'k_q' (did you mean 'k_g'?)")
      << "of names as near, the first in the table";
  EXPECT_EQ(usage_error_of([&] {
              set_parameter(p, "sensing", 1);
            }).rfind("unknown parameter 'sensing' (known: stimulus_min, stimulus_max, lambda_min, ", 0),
            0u)
      << "no name is near: all are listed";
}

TEST(Parameters, ReadsTheAirbusExecutive) {
  Parameters p;
  read_parameters(airbus_executive_with("", ""), "executive.toml", p);
  EXPECT_EQ(p.plan_order, 0.25);
  EXPECT_EQ(p.plan_sequence, 1);
  EXPECT_EQ(p.sensing_range, 2.0);
}

// Every key of a real config, misspelt, is named with the key meant.
TEST(Parameters, NamesTheKeyMeantForAMisspeltKeyOfTheAirbusExecutive) {
  Parameters p;
  EXPECT_EQ(diagnostic_of([&] {
              read_parameters(airbus_executive_with("\nsensing_range = 2.0", "\nsensing_rang = 2.0"), "executive.toml",
                              p);
            }),
            "executive.toml:12:1: error: unknown key 'sensing_rang' in [executive] (did you mean 'sensing_range'?)");
}

TEST(Parameters, TakesATableNamedNearExecutiveForAMisspellingOfIt) {
  Parameters p;
  EXPECT_EQ(
      diagnostic_of([&] { read_parameters(airbus_executive_with("[executive]", "[executiv]"), "executive.toml", p); }),
      "executive.toml:3:2: error: unknown key 'executiv' in the config file (did you mean 'executive'?)");
}

TEST(Parameters, LeavesTheOtherTablesOfTheFileToTheirOwners) {
  Parameters p;
  read_parameters("[plot]\nwidth = 3\n\n[executive]\nk_p = 6\n", "run.toml", p);
  EXPECT_EQ(p.k_p, 6);
}

TEST(Parameters, ReportsAValueBelowItsMinimumAtTheValue) {
  Parameters p;
  EXPECT_EQ(diagnostic_of([&] { read_parameters("[executive]\ntick = 0\n", "run.toml", p); }),
            "run.toml:2:8: error: parameter 'tick' must be at least 1e-06, not 0");
}

TEST(Parameters, ReportsContradictingParametersAtTheTable) {
  Parameters p;
  EXPECT_EQ(diagnostic_of([&] { read_parameters("\n[executive]\nperiod_min = 2\n", "run.toml", p); }),
            "run.toml:2:1: error: period_min must not exceed period_max");
}

TEST(Parameters, ReportsAnExecutiveThatIsNoTable) {
  Parameters p;
  EXPECT_EQ(diagnostic_of([&] { read_parameters("executive = 3\n", "run.toml", p); }),
            "run.toml:1:13: error: 'executive' must be a table ([executive]), not an integer");
}

TEST(Parameters, ReportsAFileThatCannotBeOpened) {
  Parameters p;
  EXPECT_EQ(diagnostic_of([&] { read_parameters_file("tests/data/wm/absent.toml", p); }),
            "tests/data/wm/absent.toml: error: cannot open the config file");
}

}  // namespace
}  // namespace saphari::wm
