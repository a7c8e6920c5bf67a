#include "saphari/core/interner.hpp"

#include <gtest/gtest.h>

namespace saphari::core {
namespace {

TEST(Interner, GivesDenseIdsInOrderOfFirstAppearance) {
  Interner names;
  EXPECT_EQ(names.intern("truck"), 0u);
  EXPECT_EQ(names.intern("city"), 1u);
  EXPECT_EQ(names.intern("truck"), 0u);
  EXPECT_EQ(names.size(), 2u);
}

TEST(Interner, KeepsNamesExactlyAsWritten) {
  Interner names;
  Symbol upper = names.intern("Truck-0");
  Symbol lower = names.intern("truck-0");
  EXPECT_NE(upper, lower);
  EXPECT_EQ(names.name(upper), "Truck-0");
}

TEST(Interner, NamesStayValidAsTheTableGrows) {
  Interner names;
  Symbol first = names.intern("first");
  for (int i = 0; i < 10000; ++i) names.intern("name" + std::to_string(i));
  EXPECT_EQ(names.name(first), "first");
  EXPECT_EQ(names.find("name9999"), std::optional<Symbol>(10000));
  EXPECT_FALSE(names.find("missing"));
}

}  // namespace
}  // namespace saphari::core
