// The portfolio's memory rule, on searches that only report sizes: which one makes way, in which order, and
// when the limit is reached.
#include "portfolio.hpp"

#include <gtest/gtest.h>

namespace saphari::hatp::detail {
namespace {

// A search whose counted memory the test sets; a restarted copy holds nothing yet.
class SizedSearch : public Engine {
 public:
  SizedSearch(const char* name, bool complete, std::size_t held) : name_(name), complete_(complete), held_(held) {}
  StepResult run(std::uint64_t) override { return StepResult::Continue; }
  plan::Plan solution() const override { return {}; }
  const char* name() const override { return name_; }
  bool complete() const override { return complete_; }
  MemoryUse memory_use() const override {
    MemoryUse use;
    use.add_vector(held_);
    return use;
  }
  std::unique_ptr<Engine> restarted() const override { return std::make_unique<SizedSearch>(name_, complete_, 0); }
  void grow_to(std::size_t held) { held_ = held; }

 private:
  const char* name_;
  bool complete_;
  std::size_t held_;
};

constexpr std::size_t MiB = std::size_t{1} << 20;

struct Portfolio {
  std::vector<std::unique_ptr<Engine>> engines;
  SizedSearch& add(const char* name, bool complete, std::size_t held) {
    engines.push_back(std::make_unique<SizedSearch>(name, complete, held));
    return static_cast<SizedSearch&>(*engines.back());
  }
  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const auto& e : engines) result.emplace_back(e->name());
    return result;
  }
};

// A vector counts twice its size while it grows (the old buffer and the new one): held h peaks at 2h.

TEST(MemoryShedding, KeepsEverySearchWhileTheyFit) {
  Portfolio p;
  p.add("lifted", false, 10 * MiB);
  p.add("depth-first", false, 10 * MiB);
  p.add("best-first", true, 20 * MiB);
  MemoryShedding shedding(100 * MiB);
  std::vector<std::string> shed;
  EXPECT_TRUE(shedding.fit(p.engines, shed));
  EXPECT_TRUE(shed.empty());
  EXPECT_EQ(p.engines.size(), 3u);
}

TEST(MemoryShedding, DropsTheLargestIncompleteSearchFirstAndKeepsTheCompleteOne) {
  Portfolio p;
  p.add("lifted", false, 10 * MiB);
  p.add("depth-first", false, 30 * MiB);
  p.add("best-first", true, 40 * MiB);  // the largest, but complete
  MemoryShedding shedding(100 * MiB);   // 80 MiB held peaks at 120
  std::vector<std::string> shed;
  EXPECT_TRUE(shedding.fit(p.engines, shed));
  EXPECT_EQ(shed, (std::vector<std::string>{"depth-first"}));  // 50 MiB held peaks at 90
  EXPECT_EQ(p.names(), (std::vector<std::string>{"lifted", "best-first"}));
}

TEST(MemoryShedding, RestartsTheDroppedSearchesWhenTheCompleteOneOutgrowsTheLimitAlone) {
  Portfolio p;
  p.add("lifted", false, 20 * MiB);
  p.add("depth-first", false, 30 * MiB);
  SizedSearch& best_first = p.add("best-first", true, 10 * MiB);
  MemoryShedding shedding(100 * MiB);
  std::vector<std::string> shed;
  ASSERT_TRUE(shedding.fit(p.engines, shed));
  ASSERT_TRUE(shed.empty());

  best_first.grow_to(45 * MiB);  // 95 MiB held: both incomplete searches make way
  ASSERT_TRUE(shedding.fit(p.engines, shed));
  EXPECT_EQ(shed, (std::vector<std::string>{"depth-first", "lifted"}));
  EXPECT_EQ(p.names(), (std::vector<std::string>{"best-first"}));

  best_first.grow_to(60 * MiB);  // alone past the limit: it goes, the others start again from nothing
  ASSERT_TRUE(shedding.fit(p.engines, shed));
  EXPECT_EQ(shed, (std::vector<std::string>{"depth-first", "lifted", "best-first"}));
  EXPECT_EQ(p.names(), (std::vector<std::string>{"depth-first", "lifted"}));
  for (const auto& e : p.engines) EXPECT_EQ(e->memory_use().held, 0u) << e->name() << " restarted from scratch";
}

TEST(MemoryShedding, ReachesTheLimitWhenASearchAloneOutgrowsItWithNoneWaiting) {
  Portfolio p;
  SizedSearch& depth_first = p.add("depth-first", false, 10 * MiB);
  MemoryShedding shedding(100 * MiB);
  std::vector<std::string> shed;
  ASSERT_TRUE(shedding.fit(p.engines, shed));
  depth_first.grow_to(51 * MiB);  // peaks at 102 MiB
  EXPECT_FALSE(shedding.fit(p.engines, shed));
  EXPECT_TRUE(shed.empty());
  EXPECT_EQ(p.engines.size(), 1u) << "left as it was, for the caller to report";
}

TEST(MemoryShedding, HasNoLimitWhenTheAllowanceIsZero) {
  Portfolio p;
  p.add("best-first", true, 1024 * MiB);
  MemoryShedding shedding(0);
  std::vector<std::string> shed;
  EXPECT_TRUE(shedding.fit(p.engines, shed));
  EXPECT_EQ(p.engines.size(), 1u);
}

}  // namespace
}  // namespace saphari::hatp::detail
