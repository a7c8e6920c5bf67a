// The HDDL reader on the project's own domains (domains/, problems/), on small inline texts for the features
// those do not use, and on every IPC benchmark pair in ../shared/benchmarks/hddl.
//
// Formulas and effects are compared as text written back by the printers below, in HDDL syntax, so that a test
// reads like the file it checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/htn/hddl.hpp"
#include "test_paths.hpp"

namespace saphari::htn {
namespace {

namespace fs = std::filesystem;

// ---- helpers ------------------------------------------------------------------------------------------------

Domain project_domain(const std::string& name) {
  return read_domain_file(test::source_path("domains/" + name + "/domain.hddl"));
}

Problem project_problem(const std::string& name, const std::string& problem, const Domain& domain) {
  return read_problem_file(test::source_path("problems/" + name + "/" + problem + ".hddl"), domain);
}

// The value of a lookup that must succeed; a failed lookup ends the test with a readable message.
template <typename T>
T found(std::optional<T> value, const std::string& what) {
  if (!value) throw std::runtime_error("not found: " + what);
  return *value;
}

const Action& action(const Domain& domain, const std::string& name) {
  const Task& task = domain.tasks[found(domain.find_task(name), "action " + name)];
  if (!task.primitive) throw std::runtime_error(name + " is not an action");
  return domain.actions[task.action];
}

const Method& method(const Domain& domain, const std::string& name) {
  return domain.methods[found(domain.find_method(name), "method " + name)];
}

TypeId type(const Domain& domain, const std::string& name) { return found(domain.find_type(name), "type " + name); }

std::vector<std::string> type_names(const Domain& domain, const std::vector<TypeId>& types) {
  std::vector<std::string> names;
  for (TypeId t : types) names.push_back(domain.types[t].name);
  return names;
}

// Writes formulas back in HDDL syntax. Object terms are named from `objects`: the domain's constants in a
// domain, the problem's objects in a problem.
class Printer {
 public:
  Printer(const Domain& domain, const std::vector<Variable>& variables, const std::vector<Object>& objects)
      : domain_(domain), variables_(variables), objects_(objects) {}

  std::string term(const Term& t) const {
    return t.is_variable() ? variables_.at(t.index).name : objects_.at(t.index).name;
  }

  std::string atom(const Atom& a) const {
    std::string text = "(" + domain_.predicates.at(a.predicate).name;
    for (const Term& t : a.arguments) text += " " + term(t);
    return text + ")";
  }

  std::string bound(const std::vector<VariableIndex>& variables) const {
    std::string text = "(";
    for (std::size_t i = 0; i < variables.size(); ++i) {
      const Variable& v = variables_.at(variables[i]);
      text += (i == 0 ? "" : " ") + v.name + " - " + domain_.types.at(v.type).name;
    }
    return text + ")";
  }

  std::string formula(const Formula& f) const {
    switch (f.kind) {
      case Formula::Kind::True: return "()";
      case Formula::Kind::Atom: return atom(f.atom);
      case Formula::Kind::Equal: return "(= " + term(f.left) + " " + term(f.right) + ")";
      case Formula::Kind::Not: return "(not " + formula(f.children.at(0)) + ")";
      case Formula::Kind::And: return connective("and", f);
      case Formula::Kind::Or: return connective("or", f);
      case Formula::Kind::Imply: return connective("imply", f);
      case Formula::Kind::Forall: return "(forall " + bound(f.bound) + " " + formula(f.children.at(0)) + ")";
      case Formula::Kind::Exists: return "(exists " + bound(f.bound) + " " + formula(f.children.at(0)) + ")";
    }
    return "?";
  }

  std::string effect(const Effect& e) const {
    std::string text = e.negative ? "(not " + atom(e.atom) + ")" : atom(e.atom);
    if (e.condition.kind != Formula::Kind::True) text = "(when " + formula(e.condition) + " " + text + ")";
    if (!e.bound.empty()) text = "(forall " + bound(e.bound) + " " + text + ")";
    return text;
  }

  std::vector<std::string> effects(const std::vector<Effect>& list) const {
    std::vector<std::string> texts;
    for (const Effect& e : list) texts.push_back(effect(e));
    return texts;
  }

  std::string subtask(const Subtask& s) const {
    std::string text = "(" + domain_.tasks.at(s.task).name;
    for (const Term& t : s.arguments) text += " " + term(t);
    text += ")";
    return s.label.empty() ? text : "(" + s.label + " " + text + ")";
  }

  std::vector<std::string> subtasks(const TaskNetwork& network) const {
    std::vector<std::string> texts;
    for (const Subtask& s : network.subtasks) texts.push_back(subtask(s));
    return texts;
  }

 private:
  std::string connective(const std::string& name, const Formula& f) const {
    std::string text = "(" + name;
    for (const Formula& child : f.children) text += " " + formula(child);
    return text + ")";
  }

  const Domain& domain_;
  const std::vector<Variable>& variables_;
  const std::vector<Object>& objects_;
};

Printer printer(const Domain& domain, const Action& a) { return {domain, a.variables, domain.constants}; }
Printer printer(const Domain& domain, const Method& m) { return {domain, m.network.variables, domain.constants}; }

using Orderings = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// A small domain for the features the project's domains do not use: partial order, :constraints, sortof.
constexpr const char* features_domain = R"((define (domain features)
  (:requirements :typing :hierarchy :method-preconditions :negative-preconditions :equality
                 :universal-preconditions :conditional-effects)
  (:types crate - box
          box place)
  (:constants home - place)
  (:predicates (at ?b - box ?p - place) (open ?b - box) (sealed ?b - box))
  (:task stack :parameters (?x ?y - box))
  (:task move-all :parameters ())
  (:method stack-any-order
    :parameters (?x ?y - box ?z - box)
    :task (stack ?x ?y)
    :subtasks (and (a (seal ?x)) (b (seal ?y)) (c (seal ?z)))
    :ordering (and (< c a)))
  (:method stack-reversed
    :parameters (?x ?y - box)
    :task (stack ?x ?y)
    :precondition (open ?x)
    :subtasks (and (first (seal ?x)) (second (seal ?y)))
    :ordering (> first second)
    :constraints (not (= ?x ?y)))
  (:method stack-crates
    :parameters (?x ?y - box)
    :task (stack ?x ?y)
    :ordered-subtasks (and (seal ?x) (seal ?y))
    :constraints (and (sortof ?x - crate) (sortof ?y - object)))
  (:method move-all-home
    :parameters ()
    :task (move-all)
    :ordered-subtasks (gather))
  (:action seal
    :parameters (?b - box)
    :precondition (not (sealed ?b))
    :effect (sealed ?b))
  (:action gather
    :parameters ()
    :effect (forall (?b - box ?p - place)
              (when (at ?b ?p)
                (and (not (at ?b ?p)) (at ?b home)
                     (when (open ?b) (sealed ?b)))))))
)";

// ---- project domains and problems ---------------------------------------------------------------------------

TEST(HddlReader, ReadsEveryProjectProblemWithItsDomain) {
  std::size_t problems = 0;
  for (const char* name : {"airbus", "transport-mini"}) {
    Domain domain = project_domain(name);
    EXPECT_EQ(domain.name, name);
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(test::source_path(std::string("problems/") + name))) {
      if (entry.path().extension() == ".hddl") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      SCOPED_TRACE(file.string());
      Problem problem = read_problem_file(file.string(), domain);
      EXPECT_EQ(problem.domain_name, name);
      EXPECT_TRUE(problem.initial_network.has_value());
      EXPECT_NE(problem.goal.kind, Formula::Kind::True);
      ++problems;
    }
  }
  EXPECT_EQ(problems, 9u);
}

TEST(HddlReader, KeepsNamesExactlyAsDeclared) {
  Domain domain = project_domain("transport-mini");
  Problem problem = project_problem("transport-mini", "p03", domain);
  ObjectId toulouse = found(problem.find_object("Toulouse"), "Toulouse");
  EXPECT_EQ(problem.objects[toulouse].name, "Toulouse");
  EXPECT_FALSE(problem.find_object("toulouse"));
  EXPECT_FALSE(problem.find_object("TOULOUSE"));
  EXPECT_EQ(problem.name, "transport-mini-p03");
  EXPECT_TRUE(domain.find_task("get-to"));
  EXPECT_TRUE(domain.find_method("deliver-by-truck"));
  EXPECT_EQ(method(domain, "deliver-by-truck").network.variables[0].name, "?p");
}

TEST(HddlReader, MatchesKeywordsWithoutRegardToCase) {
  Domain domain = read_domain(R"((DEFINE (DOMAIN Mixed-Case)
      (:Requirements :TYPING :Hierarchy)
      (:TYPES Place)
      (:PREDICATES (At ?p - Place))
      (:ACTION Go :PARAMETERS (?p - Place) :EFFECT (AND (At ?p) (NOT (At ?p))))))",
                              "mixed.hddl");
  EXPECT_EQ(domain.name, "Mixed-Case");
  EXPECT_EQ(domain.requirements, (std::vector<std::string>{":typing", ":hierarchy"}));
  EXPECT_TRUE(domain.find_type("Place"));
  EXPECT_FALSE(domain.find_type("place"));
  EXPECT_EQ(printer(domain, action(domain, "Go")).effects(action(domain, "Go").effects),
            (std::vector<std::string>{"(At ?p)", "(not (At ?p))"}));
}

TEST(HddlReader, ReadsRequirementsInLowerCase) {
  Domain domain = project_domain("airbus");
  EXPECT_EQ(domain.requirements,
            (std::vector<std::string>{":hierarchy", ":typing", ":negative-preconditions", ":equality",
                                      ":universal-preconditions", ":existential-preconditions", ":conditional-effects",
                                      ":method-preconditions", ":action-costs"}));
}

TEST(HddlReader, BuildsTheTypeHierarchy) {
  Domain domain = project_domain("airbus");
  ASSERT_FALSE(domain.types.empty());
  EXPECT_EQ(domain.types[0].name, "object");
  EXPECT_TRUE(domain.types[0].parents.empty());
  EXPECT_EQ(type_names(domain, domain.types[type(domain, "robot")].parents), std::vector<std::string>{"agent"});
  EXPECT_EQ(type_names(domain, domain.types[type(domain, "agent")].parents), std::vector<std::string>{"locatable"});
  EXPECT_EQ(type_names(domain, domain.types[type(domain, "locatable")].parents), std::vector<std::string>{"object"});
  EXPECT_EQ(type_names(domain, domain.types[type(domain, "location")].parents), std::vector<std::string>{"object"});
  EXPECT_TRUE(domain.is_subtype(type(domain, "human"), type(domain, "locatable")));
  EXPECT_TRUE(domain.is_subtype(type(domain, "bracket"), type(domain, "item")));
  EXPECT_TRUE(domain.is_subtype(type(domain, "slot"), type(domain, "object")));
  EXPECT_FALSE(domain.is_subtype(type(domain, "robot"), type(domain, "human")));
  EXPECT_FALSE(domain.is_subtype(type(domain, "agent"), type(domain, "robot")));
  EXPECT_FALSE(domain.is_subtype(type(domain, "location"), type(domain, "locatable")));

  Problem problem = project_problem("airbus", "p3", domain);
  std::vector<std::string> agents;
  for (ObjectId o : objects_of_type(domain, problem, type(domain, "agent"))) agents.push_back(problem.objects[o].name);
  EXPECT_EQ(agents, (std::vector<std::string>{"robot1", "human1"}));
  EXPECT_TRUE(has_type(domain, problem, found(problem.find_object("bracket3"), "bracket3"), type(domain, "item")));
  EXPECT_FALSE(has_type(domain, problem, found(problem.find_object("shelf"), "shelf"), type(domain, "item")));
}

TEST(HddlReader, ReadsEitherTypesAsUnions) {
  Domain domain = project_domain("transport-mini");
  const Predicate& at = domain.predicates[found(domain.find_predicate("at"), "at")];
  ASSERT_EQ(at.parameter_types.size(), 2u);
  TypeId either = at.parameter_types[0];
  EXPECT_EQ(domain.types[either].name, "(either vehicle parcel)");
  EXPECT_TRUE(domain.is_subtype(type(domain, "vehicle"), either));
  EXPECT_TRUE(domain.is_subtype(type(domain, "truck"), either));
  EXPECT_TRUE(domain.is_subtype(type(domain, "parcel"), either));
  EXPECT_FALSE(domain.is_subtype(type(domain, "location"), either));
  EXPECT_FALSE(domain.is_subtype(either, type(domain, "vehicle")));

  Problem problem = project_problem("transport-mini", "p02", domain);
  std::vector<std::string> members;
  for (ObjectId o : objects_of_type(domain, problem, either)) members.push_back(problem.objects[o].name);
  EXPECT_EQ(members, (std::vector<std::string>{"truck1", "parcel1", "parcel2"}));

  // An object declared `- (either a b)` is of both types.
  Domain features = read_domain(features_domain, "features.hddl");
  Problem both = read_problem(R"((define (problem p) (:domain features)
      (:objects thing - (either box place))
      (:htn :ordered-subtasks (move-all))))",
                              "p.hddl", features);
  const Object& thing = both.objects[found(both.find_object("thing"), "thing")];
  EXPECT_EQ(type_names(features, thing.types), (std::vector<std::string>{"box", "place"}));
}

TEST(HddlReader, MakesEveryActionAPrimitiveTaskOfTheSameName) {
  Domain domain = project_domain("airbus");
  EXPECT_EQ(domain.actions.size(), 10u);
  EXPECT_EQ(domain.tasks.size(), 20u);
  for (ActionId a = 0; a < domain.actions.size(); ++a) {
    const Action& act = domain.actions[a];
    const Task& task = domain.tasks[act.task];
    EXPECT_TRUE(task.primitive) << act.name;
    EXPECT_EQ(task.name, act.name);
    EXPECT_EQ(task.action, a);
    ASSERT_EQ(task.parameter_types.size(), act.parameter_count) << act.name;
    for (std::uint32_t i = 0; i < act.parameter_count; ++i) {
      EXPECT_EQ(task.parameter_types[i], act.variables[i].type) << act.name;
    }
    // The HATP extensions read the actor from the first parameter.
    ASSERT_GE(act.parameter_count, 1u);
    EXPECT_TRUE(domain.is_subtype(act.variables[0].type, type(domain, "agent"))) << act.name;
  }
  const Task& get = domain.tasks[found(domain.find_task("get"), "get")];
  EXPECT_FALSE(get.primitive);
  EXPECT_EQ(get.action, none);
  EXPECT_EQ(type_names(domain, get.parameter_types), (std::vector<std::string>{"agent", "item"}));
}

TEST(HddlReader, PutsDomainConstantsFirstAmongProblemObjects) {
  Domain airbus = project_domain("airbus");
  ASSERT_EQ(airbus.constants.size(), 1u);
  EXPECT_EQ(airbus.constants[0].name, "table");
  Problem p1 = project_problem("airbus", "p1", airbus);
  ASSERT_EQ(p1.objects.size(), 7u);
  EXPECT_EQ(p1.objects[0].name, "table");
  EXPECT_EQ(p1.objects[1].name, "robot1");
  EXPECT_EQ(found(p1.find_object("table"), "table"), 0u);

  Domain transport = project_domain("transport-mini");
  Problem p01 = project_problem("transport-mini", "p01", transport);
  std::vector<std::string> first;
  for (std::size_t i = 0; i < 5; ++i) first.push_back(p01.objects.at(i).name);
  EXPECT_EQ(first, (std::vector<std::string>{"cap0", "cap1", "cap2", "cap3", "depot"}));

  // A constant declared again among the objects stays one object.
  Domain features = read_domain(features_domain, "features.hddl");
  Problem again = read_problem(R"((define (problem p) (:domain features)
      (:objects crate1 - crate home - place)
      (:htn :ordered-subtasks (move-all))))",
                               "p.hddl", features);
  EXPECT_EQ(again.objects.size(), 2u);
  EXPECT_EQ(found(again.find_object("home"), "home"), 0u);
}

TEST(HddlReader, ResolvesConstantsInDomainFormulas) {
  Domain domain = read_domain(features_domain, "features.hddl");
  const Action& gather = action(domain, "gather");
  std::vector<std::string> effects = printer(domain, gather).effects(gather.effects);
  ASSERT_EQ(effects.size(), 3u);
  EXPECT_EQ(effects[1], "(forall (?b - box ?p - place) (when (at ?b ?p) (at ?b home)))");
  EXPECT_EQ(gather.effects[1].atom.arguments[1], Term::object(0));
}

TEST(HddlReader, ReadsActionParametersPreconditionsAndEffects) {
  Domain domain = project_domain("airbus");
  const Action& move = action(domain, "move");
  EXPECT_EQ(move.parameter_count, 3u);
  ASSERT_EQ(move.variables.size(), 3u);
  EXPECT_EQ(move.variables[1].name, "?from");
  EXPECT_EQ(domain.types[move.variables[1].type].name, "location");
  Printer print = printer(domain, move);
  EXPECT_EQ(print.formula(move.precondition), "(and (at ?a ?from) (reachable ?a ?to) (not (= ?from ?to)))");
  EXPECT_EQ(print.effects(move.effects), (std::vector<std::string>{"(not (at ?a ?from))", "(at ?a ?to)"}));
}

TEST(HddlReader, ReadsQuantifiedPreconditions) {
  Domain domain = project_domain("airbus");
  const Action& give = action(domain, "handover");
  EXPECT_EQ(printer(domain, give).formula(give.precondition),
            "(and (holding ?a ?i) (hand-empty ?to) (not (= ?a ?to)) "
            "(exists (?l - location) (and (at ?a ?l) (at ?to ?l))))");
  // The quantified variable follows the parameters in the action's variable table.
  EXPECT_EQ(give.parameter_count, 3u);
  ASSERT_EQ(give.variables.size(), 4u);
  EXPECT_EQ(give.variables[3].name, "?l");

  const Action& attach = action(domain, "attach");
  EXPECT_EQ(printer(domain, attach).formula(attach.precondition),
            "(and (at ?a ?l) (at ?s ?l) (holding ?a ?b) (glued ?s) "
            "(forall (?other - bracket) (not (installed ?other ?s))))");

  Domain transport = project_domain("transport-mini");
  const Action& park = action(transport, "park");
  EXPECT_EQ(printer(transport, park).formula(park.precondition),
            "(and (at ?v ?l) (depot ?l) (forall (?p - parcel) (not (in ?p ?v))))");
}

TEST(HddlReader, NormalisesUniversalAndConditionalEffects) {
  Domain airbus = project_domain("airbus");
  const Action& look = action(airbus, "look");
  EXPECT_EQ(printer(airbus, look).effects(look.effects),
            (std::vector<std::string>{"(searched ?l)", "(forall (?i - item) (when (at ?i ?l) (located ?i)))"}));
  ASSERT_EQ(look.effects.size(), 2u);
  EXPECT_EQ(look.effects[1].bound, std::vector<VariableIndex>{2});
  EXPECT_TRUE(look.effects[0].bound.empty());
  EXPECT_EQ(look.effects[0].condition.kind, Formula::Kind::True);

  Domain transport = project_domain("transport-mini");
  const Action& drop = action(transport, "drop");
  std::vector<std::string> effects = printer(transport, drop).effects(drop.effects);
  ASSERT_EQ(effects.size(), 5u);
  EXPECT_EQ(effects.back(), "(when (destination ?p ?l) (delivered ?p))");

  // Nested and/forall/when become one literal each, with the quantified variables and the conditions joined.
  Domain features = read_domain(features_domain, "features.hddl");
  const Action& gather = action(features, "gather");
  EXPECT_EQ(printer(features, gather).effects(gather.effects),
            (std::vector<std::string>{
                "(forall (?b - box ?p - place) (when (at ?b ?p) (not (at ?b ?p))))",
                "(forall (?b - box ?p - place) (when (at ?b ?p) (at ?b home)))",
                "(forall (?b - box ?p - place) (when (and (at ?b ?p) (open ?b)) (sealed ?b)))",
            }));
}

TEST(HddlReader, ReadsMethodTasksAndParameters) {
  Domain domain = project_domain("airbus");
  const Method& receive = method(domain, "get-receive");
  EXPECT_EQ(domain.tasks[receive.task].name, "get");
  EXPECT_EQ(receive.task_arguments, (std::vector<Term>{Term::variable(0), Term::variable(1)}));
  EXPECT_EQ(receive.network.parameter_count, 3u);
  ASSERT_EQ(receive.network.variables.size(), 3u);
  EXPECT_EQ(receive.network.variables[2].name, "?other");
  Printer print = printer(domain, receive);
  EXPECT_EQ(print.formula(receive.precondition), "(and (not (= ?a ?other)) (not (holding ?a ?obj)))");
  EXPECT_EQ(print.subtasks(receive.network), (std::vector<std::string>{"(fetch ?other ?obj)", "(bring ?obj ?a)"}));
  // A method without :precondition has the true one.
  EXPECT_EQ(method(domain, "get-self").precondition.kind, Formula::Kind::True);
}

TEST(HddlReader, ReadsOrderedSubtasksAsAChain) {
  Domain domain = project_domain("airbus");
  const Method& steps = method(domain, "install-bracket-steps");
  EXPECT_EQ(printer(domain, steps).subtasks(steps.network),
            (std::vector<std::string>{"(clean-slot ?s)", "(glue-slot ?s)", "(fix-bracket ?b ?s)"}));
  EXPECT_EQ(steps.network.orderings, (Orderings{{0, 1}, {1, 2}}));
  EXPECT_EQ(steps.network.order, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(steps.network.totally_ordered);

  // `()` is an empty network, and a lone subtask needs no `and`.
  const Method& done = method(domain, "install-bracket-done");
  EXPECT_TRUE(done.network.subtasks.empty());
  EXPECT_TRUE(done.network.order.empty());
  EXPECT_TRUE(done.network.totally_ordered);
  const Method& self = method(domain, "get-self");
  EXPECT_EQ(printer(domain, self).subtasks(self.network), std::vector<std::string>{"(fetch ?a ?obj)"});
}

TEST(HddlReader, ReadsSubtasksWithOrderingConstraints) {
  Domain domain = project_domain("transport-mini");
  const Method& deliver = method(domain, "deliver-by-truck");
  EXPECT_EQ(printer(domain, deliver).subtasks(deliver.network),
            (std::vector<std::string>{"(drive-there (get-to ?v ?from))", "(pick (load ?v ?from ?p))",
                                      "(drive-back (get-to ?v ?to))", "(drop-off (unload ?v ?to ?p))"}));
  EXPECT_EQ(deliver.network.orderings, (Orderings{{0, 1}, {1, 2}, {2, 3}}));
  EXPECT_EQ(deliver.network.order, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_TRUE(deliver.network.totally_ordered);
}

TEST(HddlReader, RecognisesPartiallyOrderedNetworks) {
  Domain domain = read_domain(features_domain, "features.hddl");
  const Method& any = method(domain, "stack-any-order");
  EXPECT_EQ(any.network.orderings, (Orderings{{2, 0}}));
  // A topological order that takes the lowest ready subtask first.
  EXPECT_EQ(any.network.order, (std::vector<std::uint32_t>{1, 2, 0}));
  EXPECT_FALSE(any.network.totally_ordered);

  // `(> first second)` puts second before first.
  const Method& reversed = method(domain, "stack-reversed");
  EXPECT_EQ(reversed.network.orderings, (Orderings{{1, 0}}));
  EXPECT_EQ(reversed.network.order, (std::vector<std::uint32_t>{1, 0}));
  EXPECT_TRUE(reversed.network.totally_ordered);
}

TEST(HddlReader, FoldsConstraintsIntoTheMethodPrecondition) {
  Domain domain = read_domain(features_domain, "features.hddl");
  const Method& reversed = method(domain, "stack-reversed");
  EXPECT_EQ(printer(domain, reversed).formula(reversed.precondition), "(and (open ?x) (not (= ?x ?y)))");
  EXPECT_EQ(reversed.network.constraints.kind, Formula::Kind::True);

  // Without a :precondition the constraints are the precondition; `sortof` itself is true.
  const Method& crates = method(domain, "stack-crates");
  EXPECT_EQ(printer(domain, crates).formula(crates.precondition), "(and () ())");
  EXPECT_EQ(crates.network.constraints.kind, Formula::Kind::True);
}

TEST(HddlReader, NarrowsVariableTypesWithSortof) {
  Domain domain = read_domain(features_domain, "features.hddl");
  const Method& crates = method(domain, "stack-crates");
  // `(sortof ?x - crate)` narrows ?x from box to crate; `(sortof ?y - object)` would widen ?y and is ignored.
  EXPECT_EQ(domain.types[crates.network.variables[0].type].name, "crate");
  EXPECT_EQ(domain.types[crates.network.variables[1].type].name, "box");
}

TEST(HddlReader, ReadsTheInitialStateAndTaskNetwork) {
  Domain domain = project_domain("airbus");
  Problem problem = project_problem("airbus", "p2", domain);
  EXPECT_EQ(problem.init.size(), 17u);
  GroundAtom robot_at_table{
      found(domain.find_predicate("at"), "at"),
      {found(problem.find_object("robot1"), "robot1"), found(problem.find_object("table"), "table")}};
  EXPECT_NE(std::find(problem.init.begin(), problem.init.end(), robot_at_table), problem.init.end());

  ASSERT_TRUE(problem.initial_network.has_value());
  const TaskNetwork& network = *problem.initial_network;
  EXPECT_EQ(network.parameter_count, 0u);
  EXPECT_EQ(Printer(domain, network.variables, problem.objects).subtasks(network),
            (std::vector<std::string>{"(task0 (install-bracket bracket1 slot1))",
                                      "(task1 (install-bracket bracket2 slot2))"}));
  EXPECT_EQ(network.orderings, (Orderings{{0, 1}}));
  EXPECT_TRUE(network.totally_ordered);

  Domain transport = project_domain("transport-mini");
  Problem p02 = project_problem("transport-mini", "p02", transport);
  ASSERT_TRUE(p02.initial_network.has_value());
  EXPECT_EQ(Printer(transport, p02.initial_network->variables, p02.objects).subtasks(*p02.initial_network),
            (std::vector<std::string>{"(first (deliver parcel1 station))", "(second (deliver parcel2 depot))",
                                      "(home (return-to-depot truck1))"}));
  EXPECT_EQ(p02.initial_network->order, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(p02.initial_network->totally_ordered);
}

TEST(HddlReader, ReadsTheGoal) {
  Domain domain = project_domain("airbus");
  Problem p1 = project_problem("airbus", "p1", domain);
  EXPECT_EQ(Printer(domain, p1.goal_variables, p1.objects).formula(p1.goal), "(installed bracket1 slot1)");
  Problem p3 = project_problem("airbus", "p3", domain);
  EXPECT_EQ(Printer(domain, p3.goal_variables, p3.objects).formula(p3.goal),
            "(and (installed bracket1 slot1) (installed bracket2 slot2) (installed bracket3 slot3))");

  Domain features = read_domain(features_domain, "features.hddl");
  Problem quantified = read_problem(R"((define (problem p) (:domain features)
      (:objects crate1 - crate)
      (:goal (exists (?b - box) (sealed ?b)))))",
                                    "p.hddl", features);
  EXPECT_FALSE(quantified.initial_network.has_value());
  ASSERT_EQ(quantified.goal_variables.size(), 1u);
  EXPECT_EQ(Printer(features, quantified.goal_variables, quantified.objects).formula(quantified.goal),
            "(exists (?b - box) (sealed ?b))");

  Problem without = read_problem(R"((define (problem p) (:domain features) (:htn :ordered-subtasks (move-all))))",
                                 "p.hddl", features);
  EXPECT_EQ(without.goal.kind, Formula::Kind::True);
}

TEST(HddlReader, RecordsWhereEachDeclarationIs) {
  Domain domain = read_domain(features_domain, "features.hddl");
  const Predicate& open = domain.predicates[found(domain.find_predicate("open"), "open")];
  EXPECT_EQ(open.location.file, "features.hddl");
  EXPECT_EQ(open.location.line, 7u);
  EXPECT_EQ(open.location.column, 42u);
  const Method& any = method(domain, "stack-any-order");
  EXPECT_EQ(any.location.line, 10u);
  EXPECT_EQ(any.location.column, 12u);
  ASSERT_EQ(any.network.subtasks.size(), 3u);
  EXPECT_EQ(any.network.subtasks[1].location.line, 13u);
  EXPECT_EQ(any.network.subtasks[1].location.column, 37u);
  EXPECT_EQ(action(domain, "gather").location.line, 35u);
}

// ---- the HATP extensions ------------------------------------------------------------------------------------

Domain table_setting() { return read_domain_file(test::source_path("tests/data/htn/table-setting-domain.hddl")); }

// Writes an expression back in HDDL syntax, numbers as the shortest text that reads back the same.
std::string expression_text(const Domain& domain, const std::vector<Variable>& variables,
                            const std::vector<Object>& objects, const Expression& e) {
  auto operation = [&](const std::string& op) {
    std::string text = "(" + op;
    for (const Expression& child : e.children) text += " " + expression_text(domain, variables, objects, child);
    return text + ")";
  };
  switch (e.kind) {
    case Expression::Kind::Number: {
      std::ostringstream number;
      number << e.number;
      return number.str();
    }
    case Expression::Kind::Function: {
      std::string text = "(" + domain.functions.at(e.function).name;
      for (const Term& t : e.arguments) {
        text += " " + (t.is_variable() ? variables.at(t.index).name : objects.at(t.index).name);
      }
      return text + ")";
    }
    case Expression::Kind::Add: return operation("+");
    case Expression::Kind::Subtract: return operation("-");
    case Expression::Kind::Multiply: return operation("*");
    case Expression::Kind::Divide: return operation("/");
  }
  return "?";
}

std::string cost_text(const Domain& domain, const Action& a) {
  return a.cost ? expression_text(domain, a.variables, domain.constants, *a.cost) : "none";
}

std::string duration_text(const Domain& domain, const Action& a) {
  return a.duration ? expression_text(domain, a.variables, domain.constants, *a.duration) : "none";
}

std::vector<std::string> actor_names(const Action& a) {
  std::vector<std::string> names;
  for (VariableIndex v : a.actors) names.push_back(a.variables.at(v).name);
  return names;
}

TEST(HddlReader, ReadsAPlainDomainWithoutAnyHatpExtension) {
  Domain domain = read_domain(features_domain, "features.hddl");
  EXPECT_FALSE(domain.action_costs);
  EXPECT_FALSE(domain.agent_type);
  EXPECT_TRUE(domain.functions.empty());
  EXPECT_TRUE(domain.function_index.empty());
  EXPECT_TRUE(domain.rules.empty());
  for (const Action& a : domain.actions) {
    EXPECT_TRUE(a.actors.empty()) << a.name;
    EXPECT_FALSE(a.cost) << a.name;
    EXPECT_FALSE(a.duration) << a.name;
  }
  Domain transport = project_domain("transport-mini");
  EXPECT_TRUE(project_problem("transport-mini", "p01", transport).function_values.empty());
}

TEST(HddlReader, SetsActionCostsFromTheRequirement) {
  EXPECT_TRUE(table_setting().action_costs);
  EXPECT_FALSE(project_domain("transport-mini").action_costs);
}

TEST(HddlReader, DeclaresFunctionsWithTypedParametersButNotTotalCost) {
  Domain domain = table_setting();
  ASSERT_EQ(domain.functions.size(), 2u);
  EXPECT_EQ(domain.functions[0].name, "distance");
  EXPECT_EQ(type_names(domain, domain.functions[0].parameter_types), (std::vector<std::string>{"place", "place"}));
  EXPECT_EQ(domain.functions[0].location.line, 10u);
  EXPECT_EQ(domain.functions[0].location.column, 16u);
  EXPECT_EQ(domain.functions[1].name, "weight");  // `- number` may be left out
  EXPECT_EQ(type_names(domain, domain.functions[1].parameter_types), std::vector<std::string>{"item"});
  EXPECT_EQ(domain.find_function("weight"), FunctionId{1});
  EXPECT_FALSE(domain.find_function("total-cost"));
}

TEST(HddlReader, RecognisesTheAgentTypeAndItsSubtypes) {
  Domain domain = table_setting();
  EXPECT_EQ(domain.agent_type, type(domain, "agent"));
  EXPECT_TRUE(domain.is_subtype(type(domain, "human"), *domain.agent_type));
  Domain airbus = project_domain("airbus");
  EXPECT_EQ(airbus.agent_type, type(airbus, "agent"));
}

TEST(HddlReader, TakesTheFirstParameterOfAnAgentTypeAsTheActor) {
  Domain domain = table_setting();
  EXPECT_EQ(actor_names(action(domain, "move")), std::vector<std::string>{"?a"});
  EXPECT_EQ(action(domain, "move").actors, std::vector<VariableIndex>{0});
  EXPECT_EQ(action(domain, "wait").actors, std::vector<VariableIndex>{1});  // the first parameter is a place
  Domain airbus = project_domain("airbus");
  for (const Action& a : airbus.actions) {
    if (a.name == "handover" || a.communication) continue;  // joint actions
    EXPECT_EQ(actor_names(a), std::vector<std::string>{"?a"}) << a.name;
  }
}

TEST(HddlReader, ReadsTheActorsOfAJointAction) {
  Domain domain = table_setting();
  EXPECT_EQ(action(domain, "handover").actors, (std::vector<VariableIndex>{0, 2}));
  EXPECT_EQ(actor_names(action(domain, "handover")), (std::vector<std::string>{"?giver", "?receiver"}));
}

TEST(HddlReader, AcceptsActorsOfAnEitherTypeOfAgents) {
  Domain domain = read_domain(R"((define (domain either-actors)
      (:requirements :typing)
      (:types robot human - agent item)
      (:predicates (near ?x ?y - object))
      (:action greet :parameters (?i - item ?x - (either robot human) ?y - agent) :actors (?x ?y)
        :effect (near ?x ?y))))",
                              "either.hddl");
  EXPECT_EQ(action(domain, "greet").actors, (std::vector<VariableIndex>{1, 2}));
}

TEST(HddlReader, ReadsCostExpressionsAsTrees) {
  Domain domain = table_setting();
  EXPECT_EQ(cost_text(domain, action(domain, "move")), "(distance ?from ?to)");
  EXPECT_EQ(cost_text(domain, action(domain, "take")), "(+ 1 (* 2 (weight ?i)))");
  EXPECT_EQ(cost_text(domain, action(domain, "place")), "1");
  EXPECT_EQ(cost_text(domain, action(domain, "handover")), "(- 3 (/ (weight ?i) 2))");
  const Expression& take = *action(domain, "take").cost;
  ASSERT_EQ(take.kind, Expression::Kind::Add);
  ASSERT_EQ(take.children.size(), 2u);
  EXPECT_EQ(take.children[0].kind, Expression::Kind::Number);
  EXPECT_EQ(take.children[0].number, 1.0);
  const Expression& weight = take.children[1].children.at(1);
  EXPECT_EQ(weight.kind, Expression::Kind::Function);
  EXPECT_EQ(weight.function, found(domain.find_function("weight"), "weight"));
  EXPECT_EQ(weight.arguments, std::vector<Term>{Term::variable(1)});
  EXPECT_EQ(take.location.line, 43u);
  EXPECT_EQ(take.location.column, 41u);
  // The cost is not an effect on the state.
  EXPECT_EQ(printer(domain, action(domain, "place")).effects(action(domain, "place").effects),
            (std::vector<std::string>{"(not (holding ?a ?i))", "(hand-empty ?a)", "(at ?i ?p)"}));
}

TEST(HddlReader, LeavesTheCostOfAnActionWithoutIncreaseEmpty) {
  Domain domain = table_setting();
  EXPECT_EQ(cost_text(domain, action(domain, "wait")), "none");
  Domain plain = project_domain("transport-mini");
  for (const Action& a : plain.actions) EXPECT_FALSE(a.cost) << a.name;
}

TEST(HddlReader, ReadsDurations) {
  Domain domain = table_setting();
  EXPECT_EQ(duration_text(domain, action(domain, "move")), "(/ (distance ?from ?to) 2)");
  EXPECT_EQ(duration_text(domain, action(domain, "place")), "2.5");
  EXPECT_EQ(duration_text(domain, action(domain, "wait")), "(- (distance ?p table))");  // negation, a constant
  EXPECT_EQ(action(domain, "wait").duration->children.size(), 1u);
  EXPECT_EQ(duration_text(domain, action(domain, "take")), "none");
}

TEST(HddlReader, ReadsEveryArithmeticOperation) {
  Domain domain = read_domain(R"((define (domain arithmetic)
      (:requirements :typing :action-costs)
      (:types place)
      (:constants depot - place)
      (:predicates (at ?p - place))
      (:functions (distance ?a ?b - place) (toll) - number)
      (:action go :parameters (?from ?to - place)
        :effect (and (at ?to) (increase (total-cost) (+ (* (distance ?from depot) 1.5 2) (- (toll)) (/ 7 2) (- 3 1) 3.)))
        :duration 0)))",
                              "arithmetic.hddl");
  EXPECT_EQ(cost_text(domain, action(domain, "go")),
            "(+ (* (distance ?from depot) 1.5 2) (- (toll)) (/ 7 2) (- 3 1) 3)");
  EXPECT_EQ(duration_text(domain, action(domain, "go")), "0");
  EXPECT_TRUE(domain.functions.at(1).parameter_types.empty());
}

TEST(HddlReader, ReadsAnUndesiredSequenceRule) {
  Domain domain = table_setting();
  ASSERT_EQ(domain.rules.size(), 4u);
  const SocialRule& rule = domain.rules[0];  // declared first, before the actions it names
  EXPECT_EQ(rule.name, "robot-places-human-takes");
  EXPECT_EQ(rule.kind, SocialRule::Kind::UndesiredSequence);
  EXPECT_EQ(rule.penalty, 10.0);
  EXPECT_EQ(rule.location.line, 16u);
  EXPECT_EQ(rule.location.column, 17u);
  ASSERT_EQ(rule.parameter_count, 4u);
  ASSERT_EQ(rule.parameters.size(), 4u);
  std::vector<std::string> parameters;
  for (const Variable& v : rule.parameters) parameters.push_back(v.name + " - " + domain.types[v.type].name);
  EXPECT_EQ(parameters, (std::vector<std::string>{"?r - robot", "?h - human", "?i - item", "?p - place"}));
  ASSERT_EQ(rule.sequence.size(), 2u);
  EXPECT_EQ(domain.actions[rule.sequence[0].action].name, "place");
  EXPECT_EQ(rule.sequence[0].arguments, (std::vector<Term>{Term::variable(0), Term::variable(2), Term::variable(3)}));
  EXPECT_EQ(domain.actions[rule.sequence[1].action].name, "take");
  EXPECT_EQ(rule.sequence[1].arguments, (std::vector<Term>{Term::variable(1), Term::variable(2), Term::variable(3)}));
  EXPECT_EQ(rule.sequence[1].location.line, 20u);
  EXPECT_EQ(rule.sequence[1].location.column, 33u);
  EXPECT_EQ(Printer(domain, rule.parameters, domain.constants).formula(rule.condition), "(not (fragile ?i))");
  EXPECT_TRUE(rule.agent_types.empty());
}

TEST(HddlReader, KeepsQuantifiedVariablesOfARuleConditionAfterItsParameters) {
  Domain domain = read_domain(R"((define (domain quantified-rule)
      (:requirements :typing :existential-preconditions)
      (:types robot human - agent item)
      (:predicates (holding ?a - agent ?i - item) (watching ?h - human ?r - robot))
      (:action give :parameters (?a - agent ?i - item ?b - agent) :actors (?a ?b) :effect (holding ?b ?i))
      (:action drop :parameters (?a - agent ?i - item) :effect (not (holding ?a ?i)))
      (:social-rule drop-what-was-given
        :KIND Undesired-Sequence
        :penalty 3
        :parameters (?r - robot ?h - human ?i - item)
        :sequence ((give ?r ?i ?h) (drop ?h ?i))
        :condition (exists (?w - human) (watching ?w ?r)))))",
                              "quantified.hddl");
  const SocialRule& rule = domain.rules.at(0);
  EXPECT_EQ(rule.kind, SocialRule::Kind::UndesiredSequence);
  EXPECT_EQ(rule.parameter_count, 3u);
  ASSERT_EQ(rule.parameters.size(), 4u);
  EXPECT_EQ(rule.parameters[3].name, "?w");
  EXPECT_EQ(Printer(domain, rule.parameters, domain.constants).formula(rule.condition),
            "(exists (?w - human) (watching ?w ?r))");
}

TEST(HddlReader, ReadsWastedTimeEffortBalanceAndCrossedLinksRules) {
  Domain domain = table_setting();
  ASSERT_EQ(domain.rules.size(), 4u);
  const SocialRule& waits = domain.rules[1];
  EXPECT_EQ(waits.name, "human-waits");
  EXPECT_EQ(waits.kind, SocialRule::Kind::WastedTime);
  EXPECT_EQ(waits.penalty, 0.5);
  EXPECT_EQ(type_names(domain, waits.agent_types), std::vector<std::string>{"human"});
  const SocialRule& balance = domain.rules[2];
  EXPECT_EQ(balance.kind, SocialRule::Kind::EffortBalance);
  EXPECT_EQ(balance.penalty, 2.0);
  EXPECT_TRUE(balance.agent_types.empty());  // every agent
  const SocialRule& links = domain.rules[3];
  EXPECT_EQ(links.kind, SocialRule::Kind::CrossedLinks);
  EXPECT_EQ(links.penalty, 1.0);
  for (const SocialRule* rule : {&waits, &balance, &links}) {
    EXPECT_TRUE(rule->parameters.empty()) << rule->name;
    EXPECT_TRUE(rule->sequence.empty()) << rule->name;
    EXPECT_EQ(rule->condition.kind, Formula::Kind::True) << rule->name;
  }
}

TEST(HddlReader, ReadsFunctionValuesAndIgnoresTheInitialTotalCost) {
  Domain domain = table_setting();
  Problem problem = read_problem_file(test::source_path("tests/data/htn/table-setting-p1.hddl"), domain);
  FunctionId distance = found(domain.find_function("distance"), "distance");
  FunctionId weight = found(domain.find_function("weight"), "weight");
  ObjectId kitchen = found(problem.find_object("kitchen"), "kitchen");
  ObjectId table = found(problem.find_object("table"), "table");  // a domain constant
  ObjectId cup = found(problem.find_object("cup"), "cup");
  ObjectId plate = found(problem.find_object("plate"), "plate");
  ASSERT_EQ(problem.function_values.size(), 4u);
  auto value = [&](std::size_t i) {
    const FunctionValue& v = problem.function_values[i];
    return std::make_tuple(v.function, v.arguments, v.value);
  };
  using Value = std::tuple<FunctionId, std::vector<ObjectId>, double>;
  EXPECT_EQ(value(0), (Value{distance, {kitchen, table}, 4.5}));
  EXPECT_EQ(value(1), (Value{distance, {table, kitchen}, 4.5}));
  EXPECT_EQ(value(2), (Value{weight, {cup}, 0.25}));
  EXPECT_EQ(value(3), (Value{weight, {plate}, 1.0}));
  EXPECT_EQ(problem.function_values[2].location.line, 9u);
  EXPECT_EQ(problem.function_values[2].location.column, 10u);
  EXPECT_EQ(problem.init.size(), 7u);  // the values are not facts
}

// ---- the IPC benchmarks -------------------------------------------------------------------------------------

struct BenchmarkPair {
  fs::path domain;
  std::vector<fs::path> problems;
};

// Pairs every domain with its problems: `X-domain.hddl` with `X.hddl` (Entertainment, feature-tests), otherwise
// the `domain.hddl` of the folder or of a folder above it with every other file (Woodworking keeps some problems
// in a subfolder). `plans/` holds reference plans, not HDDL.
std::vector<BenchmarkPair> benchmark_pairs(const fs::path& root) {
  std::map<fs::path, BenchmarkPair> pairs;
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && it->path().filename() == "plans") {
      it.disable_recursion_pending();
    } else if (it->is_regular_file() && it->path().extension() == ".hddl") {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  auto ends_with = [](const std::string& text, const std::string& suffix) {
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  for (const fs::path& file : files) {
    std::string name = file.filename().string();
    if (name == "domain.hddl" || ends_with(name, "-domain.hddl")) pairs[file].domain = file;
  }
  for (const fs::path& file : files) {
    std::string name = file.filename().string();
    if (name == "domain.hddl" || ends_with(name, "-domain.hddl")) continue;
    fs::path own = file.parent_path() / (file.stem().string() + "-domain.hddl");
    if (pairs.contains(own)) {
      pairs[own].problems.push_back(file);
      continue;
    }
    for (fs::path folder = file.parent_path();; folder = folder.parent_path()) {
      if (pairs.contains(folder / "domain.hddl")) {
        pairs[folder / "domain.hddl"].problems.push_back(file);
        break;
      }
      if (folder == root || !folder.has_parent_path()) {
        ADD_FAILURE() << "no domain for " << file;
        break;
      }
    }
  }
  std::vector<BenchmarkPair> result;
  for (auto& [path, pair] : pairs) result.push_back(std::move(pair));
  return result;
}

TEST(HddlReader, ReadsEveryBenchmarkDomainWithItsProblems) {
  SAPHARI_REQUIRE_BENCHMARKS();
  std::string root = test::benchmark_path("hddl");
  ASSERT_FALSE(root.empty());
  std::map<std::string, std::size_t> problems_per_folder;
  std::size_t domains = 0;
  for (const BenchmarkPair& pair : benchmark_pairs(root)) {
    std::optional<Domain> domain;
    try {
      domain = read_domain_file(pair.domain.string());
    } catch (const core::InputError& error) {
      ADD_FAILURE() << core::format(error.diagnostic());
      continue;
    }
    ++domains;
    // These are the total-order competition domains: every network must come out totally ordered.
    for (const Method& m : domain->methods) EXPECT_TRUE(m.network.totally_ordered) << pair.domain << ": " << m.name;
    for (const fs::path& file : pair.problems) {
      try {
        Problem problem = read_problem_file(file.string(), *domain);
        ASSERT_TRUE(problem.initial_network.has_value()) << file;
        EXPECT_TRUE(problem.initial_network->totally_ordered) << file;
        ++problems_per_folder[fs::relative(file, root).begin()->string()];
      } catch (const core::InputError& error) {
        ADD_FAILURE() << core::format(error.diagnostic());
      }
    }
  }
  EXPECT_EQ(domains, 9u + 12u + 10u);  // one per folder, but one per problem in Entertainment, ten feature tests
  EXPECT_EQ(problems_per_folder, (std::map<std::string, std::size_t>{{"Barman-BDI", 20},
                                                                     {"Blocksworld-GTOHP", 30},
                                                                     {"Childsnack", 30},
                                                                     {"Depots", 30},
                                                                     {"Entertainment", 12},
                                                                     {"Logistics-Learned-ECAI-16", 80},
                                                                     {"Rover-GTOHP", 30},
                                                                     {"Satellite-GTOHP", 20},
                                                                     {"Transport", 40},
                                                                     {"Woodworking", 40},
                                                                     {"feature-tests", 9}}));
}

// ---- byte-order mark and unbalanced parentheses ---------------------------------------------------------------

constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";

std::string reported(const std::string& text, const std::string& file) {
  try {
    read_domain(text, file);
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "";
}

TEST(HddlReader, ReadsADomainAndAProblemThatStartWithAByteOrderMark) {
  std::string domain_text = core::read_text_file(test::source_path("domains/transport-mini/domain.hddl"));
  std::string problem_text = core::read_text_file(test::source_path("problems/transport-mini/p01.hddl"));
  Domain domain = read_domain(std::string(byte_order_mark) + domain_text, "domain.hddl");
  Problem problem = read_problem(std::string(byte_order_mark) + problem_text, "p01.hddl", domain);
  Domain plain = read_domain(domain_text, "domain.hddl");
  EXPECT_EQ(domain.name, plain.name);
  EXPECT_EQ(domain.actions.size(), plain.actions.size());
  EXPECT_EQ(problem.name, read_problem(problem_text, "p01.hddl", plain).name);
}

TEST(HddlReader, CountsColumnsOfTheFirstLineAfterTheByteOrderMark) {
  // The mark is not text: an editor shows the line without it, so columns are counted as if it were absent.
  std::string text = "(define (domain d) (:requirements :typing) (:nonsense))\n";
  EXPECT_EQ(reported(std::string(byte_order_mark) + text, "d.hddl"), reported(text, "d.hddl"));
  EXPECT_NE(reported(text, "d.hddl"), "");
}

// domains/airbus/domain.hddl with the ')' that closes the precondition of install-bracket-steps deleted (line 70,
// `:precondition (not (installed ?b ?s))`): matching alone leaves `(define` open, the indentation of line 71
// shows which list lacks its ')'.
TEST(HddlReader, BlamesTheListThatIndentationShowsUnclosedInARealDomain) {
  std::string text = core::read_text_file(test::source_path("domains/airbus/domain.hddl"));
  const std::string line = "    :precondition (not (installed ?b ?s))\n    :ordered-subtasks (and\n";
  std::size_t at = text.find(line);
  ASSERT_NE(at, std::string::npos);
  text.erase(at + line.find('\n') - 1, 1);
  EXPECT_EQ(reported(text, "domain.hddl"),
            "domain.hddl:70:19: error: unbalanced parenthesis: '(' is never closed\n"
            "domain.hddl:71:5: note: judging by the indentation, its ')' is missing before this line\n"
            "domain.hddl:17:1: note: matching the parentheses as written leaves this '(' open at the end of the file");
}

// Every ')' of the Airbus domain deleted in turn: the list blamed opens at or before the deleted ')' and the line
// that shows it comes after, so the place to mend lies between the two; only the ')' of `(define` itself and of
// its `(domain NAME)` leave nothing to judge by, and then `(define` is blamed, as matching alone does.
TEST(HddlReader, BlamesAListAroundEveryDeletedParenthesisOfTheAirbusDomain) {
  const std::string text = core::read_text_file(test::source_path("domains/airbus/domain.hddl"));
  std::size_t judged = 0;
  std::size_t deleted = 0;
  std::uint32_t line = 1;
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      comment = false;
    }
    if (comment || text[i] != ')') {
      comment = comment || text[i] == ';';
      continue;
    }
    ++deleted;
    std::string broken = text;
    broken.erase(i, 1);
    try {
      read_domain(broken, "domain.hddl");
      ADD_FAILURE() << "read with the ')' of line " << line << " deleted";
    } catch (const core::InputError& error) {
      const core::Diagnostic& d = error.diagnostic();
      if (d.notes.empty()) {
        EXPECT_EQ(d.location.line, 17u) << "the ')' of line " << line;  // `(define (domain airbus)`
        EXPECT_TRUE(line == 17 || i == text.rfind(')')) << "the ')' of line " << line << " left unjudged";
        continue;
      }
      ++judged;
      EXPECT_LE(d.location.line, line) << core::format(d);
      EXPECT_GE(d.notes[0].location.line, line) << core::format(d);
    }
  }
  EXPECT_GT(deleted, 300u);
  EXPECT_EQ(judged, deleted - 2);
}

// Judging by indentation must never blame anything in a file whose only fault is one '(' too many at its end,
// which leaves nothing to judge: no balanced file, of the project or of the competition, has a line that looks
// like a missing ')' that would also mend it.
TEST(HddlReader, JudgesNothingInBalancedFiles) {
  std::vector<std::string> files;
  for (const char* folder : {"domains", "problems", "tests/data"}) {
    for (const auto& entry : fs::recursive_directory_iterator(test::source_path(folder))) {
      if (entry.path().extension() == ".hddl") files.push_back(entry.path().string());
    }
  }
  if (std::string root = test::benchmark_path("hddl"); !root.empty() && fs::exists(root)) {
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (entry.path().extension() == ".hddl") files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  EXPECT_GT(files.size(), 30u);
  for (const std::string& file : files) {
    std::string text = core::read_text_file(file) + "\n(";
    std::string message = reported(text, "f.hddl");
    EXPECT_EQ(message.find("note:"), std::string::npos) << file << ":\n" << message;
  }
}

}  // namespace
}  // namespace saphari::htn
