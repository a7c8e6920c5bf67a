#include "saphari/wm/releaser.hpp"

#include <gtest/gtest.h>

#include "saphari/core/diagnostic.hpp"

namespace saphari::wm {
namespace {

// A releaser as an LTM clause writes it, e.g. `[red.present, -blue.near]` (comparisons in canonical form,
// `<(dist(robot,human),1.5)`, as ltm::parse_term reads no other operators; Prolog gives the same terms).
Releaser releaser(const std::string& list) {
  return Releaser::from_terms(*ltm::parse_term(list).list_elements(), "ltm.pl");
}

TEST(Releaser, AlwaysHoldsForTrue) {
  Variables wmv;
  EXPECT_TRUE(releaser("[\"TRUE\"]").holds(wmv));
  EXPECT_EQ(releaser("[\"TRUE\"]").text(), "TRUE");
  EXPECT_TRUE(releaser("[]").holds(wmv));
}

TEST(Releaser, HoldsWhenEveryVariableIsTrueAndAnUnknownOneIsFalse) {
  Variables wmv;
  Releaser r = releaser("[red.present, gotoxy(1,2).arrived]");
  EXPECT_FALSE(r.holds(wmv)) << "unknown variables are false";
  wmv.set("red.present", 1);
  EXPECT_FALSE(r.holds(wmv));
  wmv.set("gotoxy(1,2).arrived", 1);
  EXPECT_TRUE(r.holds(wmv));
  wmv.set("red.present", 0);
  EXPECT_FALSE(r.holds(wmv)) << "zero is false";
  EXPECT_EQ(r.text(), "red.present, gotoxy(1,2).arrived");
}

TEST(Releaser, NegatesALiteralWrittenWithAMinus) {
  Variables wmv;
  Releaser r = releaser("[-red.present]");
  EXPECT_TRUE(r.holds(wmv)) << "an unknown variable is false, so its negation holds";
  wmv.set("red.present", 1);
  EXPECT_FALSE(r.holds(wmv));
  EXPECT_EQ(r.text(), "-red.present");
}

TEST(Releaser, NamesTheVariableAStringSpells) {
  Variables wmv;
  wmv.set("red.near", 1);
  EXPECT_TRUE(releaser("[\"red.near\"]").holds(wmv));
}

TEST(Releaser, ComparesAVariableWithAConstant) {
  Variables wmv;
  Releaser near = releaser("[<(dist(robot,human),1.5)]");
  EXPECT_FALSE(near.holds(wmv)) << "an unknown variable fails a comparison";
  wmv.set("dist(robot,human)", 1.2);
  EXPECT_TRUE(near.holds(wmv));
  wmv.set("dist(robot,human)", 1.5);
  EXPECT_FALSE(near.holds(wmv));
  EXPECT_TRUE(releaser("[=<(dist(robot,human),1.5)]").holds(wmv));
  EXPECT_TRUE(releaser("[>=(dist(robot,human),1.5)]").holds(wmv));
  EXPECT_TRUE(releaser("[==(dist(robot,human),1.5)]").holds(wmv));
  EXPECT_FALSE(releaser("[>(dist(robot,human),1.5)]").holds(wmv));
  EXPECT_EQ(near.text(), "dist(robot,human)<1.5");
}

TEST(Releaser, RefusesATermThatIsNoLiteral) {
  EXPECT_THROW(releaser("[3]"), core::InputError);
  EXPECT_THROW(releaser("[<(dist(robot,human),far)]"), core::InputError);
  EXPECT_THROW(releaser("[-\"TRUE\"]"), core::InputError);
  try {
    releaser("[X.present]");
    FAIL() << "an unbound variable must be refused";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "ltm.pl: error: malformed releaser literal X.present: an unbound variable (the schema's bindings did "
              "not reach it)");
  }
}

}  // namespace
}  // namespace saphari::wm
