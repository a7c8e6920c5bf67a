#include "saphari/htn/grounding.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "saphari/htn/factoring.hpp"
#include "saphari/htn/hddl.hpp"
#include "test_paths.hpp"

namespace saphari::htn {
namespace {

struct Grounded {
  Domain domain;
  Problem problem;
  GroundModel model;
};

// Held by pointer: the model points into the domain and problem, which must not move.
std::unique_ptr<Grounded> ground_files(const std::string& domain, const std::string& problem) {
  auto g = std::make_unique<Grounded>();
  g->domain = read_domain_file(test::source_path(domain));
  g->problem = read_problem_file(test::source_path(problem), g->domain);
  g->model = ground(g->domain, g->problem);
  return g;
}

std::set<std::string> fact_names(const GroundModel& model) {
  std::set<std::string> names;
  for (FactId f = 0; f < model.facts.size(); ++f) names.insert(model.fact_name(f));
  return names;
}

std::set<std::string> action_names(const GroundModel& model) {
  std::set<std::string> names;
  for (const GroundAction& action : model.actions) names.insert(model.task_name(action.task));
  return names;
}

TEST(Grounding, DecidesStaticPredicatesAtGroundingTime) {
  auto g = ground_files("domains/transport-mini/domain.hddl", "problems/transport-mini/p01.hddl");
  for (const std::string& fact : fact_names(g->model)) {
    EXPECT_EQ(fact.rfind("(road ", 0), std::string::npos) << "road never changes, so it is no fact of the state";
  }
  EXPECT_TRUE(fact_names(g->model).contains("(at truck1 depot)"));
}

TEST(Grounding, KeepsOnlyActionsReachableInTheDeleteRelaxation) {
  auto g = ground_files("domains/transport-mini/domain.hddl", "problems/transport-mini/p01.hddl");
  std::set<std::string> actions = action_names(g->model);
  EXPECT_TRUE(actions.contains("drive truck1 depot market"));
  EXPECT_FALSE(actions.contains("drive truck1 depot harbour")) << "there is no road from the depot to the harbour";
}

TEST(Grounding, ProvesAnUnreachableDestinationByLeavingTheRootWithoutMethods) {
  auto g = ground_files("domains/transport-mini/domain.hddl", "tests/data/hatp/island.hddl");
  EXPECT_TRUE(g->model.tasks[g->model.root].methods.empty());
}

TEST(Grounding, KeepsEveryTaskReachableFromTheRootAndNothingElse) {
  auto g = ground_files("domains/airbus/domain.hddl", "problems/airbus/p2.hddl");
  const GroundModel& model = g->model;
  std::vector<char> reached(model.tasks.size(), 0);
  std::vector<GroundTaskId> stack{model.root};
  reached[model.root] = 1;
  while (!stack.empty()) {
    GroundTaskId t = stack.back();
    stack.pop_back();
    for (GroundMethodId m : model.tasks[t].methods) {
      EXPECT_EQ(model.methods[m].task, t);
      for (GroundTaskId s : model.methods[m].subtasks) {
        if (!reached[s]) {
          reached[s] = 1;
          stack.push_back(s);
        }
      }
    }
  }
  EXPECT_TRUE(std::all_of(reached.begin(), reached.end(), [](char r) { return r != 0; }));
  for (const GroundTask& task : model.tasks) {
    if (task.primitive) {
      EXPECT_NE(task.action, none);
    } else if (task.lifted != none) {
      EXPECT_FALSE(task.methods.empty()) << "a compound task without methods can never be refined";
    }
  }
}

TEST(Grounding, ExpandsAUniversalPreconditionOverTheObjectsOfItsType) {
  auto g = ground_files("domains/transport-mini/domain.hddl", "problems/transport-mini/p01.hddl");
  const GroundModel& model = g->model;
  auto park = std::find_if(model.actions.begin(), model.actions.end(),
                           [&](const GroundAction& a) { return model.task_name(a.task) == "park truck1 depot"; });
  ASSERT_NE(park, model.actions.end());
  std::set<std::string> negative;
  for (FactId f : park->precondition.negative) negative.insert(model.fact_name(f));
  EXPECT_TRUE(negative.contains("(in parcel1 truck1)"));
  std::set<std::string> positive;
  for (FactId f : park->precondition.positive) positive.insert(model.fact_name(f));
  EXPECT_TRUE(positive.contains("(at truck1 depot)"));
  EXPECT_FALSE(positive.contains("(depot depot)")) << "a static fact that holds is dropped from the condition";
}

TEST(Grounding, TurnsAConditionalEffectIntoAConditionOnTheFact) {
  auto g = ground_files("domains/transport-mini/domain.hddl", "problems/transport-mini/p01.hddl");
  const GroundModel& model = g->model;
  bool found = false;
  for (const GroundAction& action : model.actions) {
    for (const ConditionalEffect& effect : action.conditional) {
      found = found || model.fact_name(effect.fact) == "(delivered parcel1)";
    }
    for (FactId f : action.add) {
      // (destination ?p ?l) is static: where it holds the effect is unconditional, where not it is gone.
      if (model.fact_name(f) == "(delivered parcel1)") found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(Grounding, GroundsAMethodOnlyWhereItsCompoundSubtasksCanBeRefined) {
  auto g = ground_files("tests/data/hatp/workshop-domain.hddl", "tests/data/hatp/workshop-p1.hddl");
  const GroundModel& model = g->model;
  std::set<std::string> polished;
  for (const GroundMethod& method : model.methods) {
    if (method.lifted == none || g->domain.methods[method.lifted].name != "finish-and-polish-another") continue;
    polished.insert(model.task_name(method.subtasks[1]));
  }
  EXPECT_EQ(polished, (std::set<std::string>{"polish p2 m2", "polish p3 m3"}))
      << "only the parts that fit a machine can be polished, so only they make a finishing method";
  EXPECT_EQ(model.statistics.methods_before_pruning, model.methods.size())
      << "none of the nine (part, machine) choices that cannot be refined is ever grounded";
}

TEST(Grounding, GroundsAnActionParameterNoPreconditionBindsOnlyAsMethodsUseIt) {
  auto g = ground_files("tests/data/hatp/workshop-domain.hddl", "tests/data/hatp/workshop-p1.hddl");
  EXPECT_EQ(action_names(g->model), (std::set<std::string>{"spray p1 red m1", "rub p2 m2 m2", "rub p3 m3 m3"}));
  EXPECT_EQ(g->model.statistics.actions_before_pruning, 3U)
      << "rub's tool and spray's part are open in the relaxation; a ground action exists only as a subtask";
}

TEST(Factoring, MovesTheParametersOnlyOneSubtaskNamesIntoAnAuxiliaryMethod) {
  Domain domain = read_domain_file(test::source_path("tests/data/hatp/workshop-domain.hddl"));
  Problem problem = read_problem_file(test::source_path("tests/data/hatp/workshop-p1.hddl"), domain);
  FactoredModel factored = factor_private_parameters(domain, problem);
  // finish-and-polish-another's ?other and ?m appear only in (polish ?other ?m). paint-on-a-machine's ?m
  // appears only in its one subtask, which names every other parameter too: no fewer instances factored.
  ASSERT_EQ(factored.auxiliary_methods, 1U);
  const Method& finish = factored.domain.methods[*factored.domain.find_method("finish-and-polish-another")];
  EXPECT_EQ(finish.network.parameter_count, 2U) << "?p and ?c are left";
  const Task& auxiliary = factored.domain.tasks[finish.network.subtasks[1].task];
  EXPECT_TRUE(auxiliary.auxiliary);
  EXPECT_TRUE(auxiliary.parameter_types.empty());
  const Method& bind = factored.domain.methods.back();
  EXPECT_TRUE(bind.auxiliary);
  EXPECT_EQ(bind.network.parameter_count, 2U) << "?other and ?m, bound when the polishing comes first";
  EXPECT_EQ(factored.domain.tasks[bind.network.subtasks[0].task].name, "polish");
  EXPECT_EQ(domain.methods.size() + 1, factored.domain.methods.size()) << "the original domain is unchanged";
}

TEST(Grounding, RefusesAProblemWithoutAnInitialTaskNetwork) {
  Domain domain = read_domain_file(test::source_path("domains/transport-mini/domain.hddl"));
  Problem problem = read_problem(
      "(define (problem goal-only) (:domain transport-mini) (:objects t - truck) (:init) (:goal (parked t)))",
      "goal-only.hddl", domain);
  try {
    ground(domain, problem);
    FAIL() << "a problem without :htn cannot be grounded for an HTN planner";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "goal-only.hddl:1:1: error: the problem has no ':htn' section: hatp-plan needs an initial task network");
  }
}

TEST(Grounding, StopsWhenItsBudgetIsExhausted) {
  Domain domain = read_domain_file(test::source_path("domains/airbus/domain.hddl"));
  Problem problem = read_problem_file(test::source_path("problems/airbus/p3.hddl"), domain);
  core::request_stop();
  core::Budget budget;
  EXPECT_THROW(
      {
        for (int i = 0; i < 2000; ++i) ground(domain, problem, &budget);
      },
      GroundingStopped);
  core::clear_stop_request();
}

}  // namespace
}  // namespace saphari::htn
