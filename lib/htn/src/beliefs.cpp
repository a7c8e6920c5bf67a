#include "saphari/htn/beliefs.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "saphari/htn/expression.hpp"

namespace saphari::htn {
namespace {

struct AtomHash {
  std::size_t operator()(const GroundAtom& atom) const noexcept {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ atom.predicate;
    for (ObjectId o : atom.arguments) h = (h ^ o) * 0x100000001b3ULL + (h >> 29);
    return static_cast<std::size_t>(h);
  }
};

// A formula while it is built: a constant, or a node of GroundModel::formulas.
struct Node {
  enum class Kind : std::uint8_t { True, False, Formula };
  Kind kind = Kind::True;
  std::uint32_t index = 0;
  static Node constant(bool value) { return {value ? Kind::True : Kind::False, 0}; }
  bool is_true() const { return kind == Kind::True; }
  bool is_false() const { return kind == Kind::False; }
};

// Builds ground formulas in the model, folding constants away so that regressed conditions stay small.
class Formulas {
 public:
  explicit Formulas(GroundModel& model) : model_(model) {}

  Node fact(FactId f) {
    GroundFormula node;
    node.kind = GroundFormula::Kind::Fact;
    node.fact = f;
    return add(std::move(node));
  }

  Node negate(Node n) {
    if (n.kind != Node::Kind::Formula) return Node::constant(n.is_false());
    GroundFormula node;
    node.kind = GroundFormula::Kind::Not;
    node.children = {n.index};
    return add(std::move(node));
  }

  Node conjunction(const std::vector<Node>& parts) { return combine(parts, true); }
  Node disjunction(const std::vector<Node>& parts) { return combine(parts, false); }

  Node of_condition(const GroundCondition& condition) {
    std::vector<Node> parts;
    for (FactId f : condition.positive) parts.push_back(fact(f));
    for (FactId f : condition.negative) parts.push_back(negate(fact(f)));
    if (condition.residual != none) parts.push_back({Node::Kind::Formula, condition.residual});
    return conjunction(parts);
  }

  // The formula with each fact replaced by leaf(fact), keeping polarity: leaf(fact, positive) is what the
  // fact's occurrence becomes under an even (positive) or odd number of negations.
  Node rebuild(Node n, const std::function<Node(FactId, bool)>& leaf, bool positive = true) {
    if (n.kind != Node::Kind::Formula) return Node::constant(n.is_true() == positive);
    GroundFormula node = model_.formulas[n.index];  // a copy: adding nodes may move the vector
    switch (node.kind) {
      case GroundFormula::Kind::True: return Node::constant(positive);
      case GroundFormula::Kind::False: return Node::constant(!positive);
      case GroundFormula::Kind::Fact: return leaf(node.fact, positive);
      case GroundFormula::Kind::Not: return rebuild({Node::Kind::Formula, node.children[0]}, leaf, !positive);
      case GroundFormula::Kind::And:
      case GroundFormula::Kind::Or: {
        std::vector<Node> parts;
        for (std::uint32_t c : node.children) parts.push_back(rebuild({Node::Kind::Formula, c}, leaf, positive));
        bool conjunctive = (node.kind == GroundFormula::Kind::And) == positive;
        return conjunctive ? conjunction(parts) : disjunction(parts);
      }
    }
    return Node::constant(false);
  }

  // A condition holding exactly when `n` does (n is not false): literals where it is a conjunction of them.
  GroundCondition condition(Node n) {
    GroundCondition result;
    if (n.kind != Node::Kind::Formula) return result;
    auto literal = [&](std::uint32_t index) {
      const GroundFormula& node = model_.formulas[index];
      if (node.kind == GroundFormula::Kind::Fact) {
        result.positive.push_back(node.fact);
        return true;
      }
      if (node.kind == GroundFormula::Kind::Not &&
          model_.formulas[node.children[0]].kind == GroundFormula::Kind::Fact) {
        result.negative.push_back(model_.formulas[node.children[0]].fact);
        return true;
      }
      return false;
    };
    const GroundFormula& top = model_.formulas[n.index];
    if (top.kind == GroundFormula::Kind::And) {
      std::vector<std::uint32_t> complex;
      for (std::uint32_t c : top.children) {
        if (!literal(c)) complex.push_back(c);
      }
      if (complex.size() == 1) result.residual = complex[0];
      if (complex.size() > 1) {
        std::vector<Node> parts;
        for (std::uint32_t c : complex) parts.push_back({Node::Kind::Formula, c});
        result.residual = conjunction(parts).index;
      }
    } else if (!literal(n.index)) {
      result.residual = n.index;
    }
    return result;
  }

  template <typename Holds>
  bool evaluate(Node n, Holds&& holds) const {
    if (n.kind != Node::Kind::Formula) return n.is_true();
    return detail::evaluate_formula(model_, n.index, holds);
  }

 private:
  Node add(GroundFormula node) {
    model_.formulas.push_back(std::move(node));
    return {Node::Kind::Formula, static_cast<std::uint32_t>(model_.formulas.size() - 1)};
  }

  Node combine(const std::vector<Node>& parts, bool conjunctive) {
    std::vector<std::uint32_t> children;
    for (Node part : parts) {
      if (part.kind == Node::Kind::Formula) {
        children.push_back(part.index);
      } else if (part.is_true() != conjunctive) {
        return Node::constant(!conjunctive);  // false in a conjunction, true in a disjunction
      }
    }
    if (children.empty()) return Node::constant(conjunctive);
    if (children.size() == 1) return {Node::Kind::Formula, children[0]};
    GroundFormula node;
    node.kind = conjunctive ? GroundFormula::Kind::And : GroundFormula::Kind::Or;
    node.children = std::move(children);
    return add(std::move(node));
  }

  GroundModel& model_;
};

class BeliefCompiler {
 public:
  explicit BeliefCompiler(GroundModel& model)
      : model_(model),
        domain_(*model.domain),
        problem_(*model.problem),
        formulas_(model),
        functions_(domain_, problem_),
        fact_count_(static_cast<FactId>(model.facts.size())),
        action_count_(model.actions.size()),
        method_count_(model.methods.size()) {}

  BeliefStatistics run() {
    find_believers();
    for (FactId f = 0; f < fact_count_; ++f) fact_index_.emplace(model_.facts[f], f);
    for (const GroundAtom& atom : problem_.init) init_.insert(atom);
    add_misbelieved_static_facts();
    track_precondition_facts();
    add_belief_facts();
    ground_perception();
    initial_beliefs();
    for (GroundActionId a = 0; a < action_count_; ++a) compile_action(a);
    wrap_actions();
    statistics_.believers = believers_.size();
    statistics_.belief_facts = model_.belief_facts.size();
    return statistics_;
  }

 private:
  static constexpr std::uint32_t no_believer = none;

  void find_believers() {
    believer_of_.assign(problem_.objects.size(), no_believer);
    for (const BeliefState& state : problem_.beliefs) {
      believer_of_[state.agent] = static_cast<std::uint32_t>(believers_.size());
      believers_.push_back(state.agent);
    }
    tracked_.resize(believers_.size());
    believe_true_.resize(believers_.size());
    believe_false_.resize(believers_.size());
  }

  // The believers among an action's actors, as believer indices.
  std::vector<std::uint32_t> believer_actors(const GroundAction& action) const {
    std::vector<std::uint32_t> result;
    for (ObjectId agent : action_actors(domain_.actions[action.lifted], action.arguments)) {
      if (believer_of_[agent] != no_believer) result.push_back(believer_of_[agent]);
    }
    return result;
  }

  bool is_communication(const GroundAction& action) const {
    return domain_.actions[action.lifted].communication.has_value();
  }

  void formula_facts(std::uint32_t index, std::vector<FactId>& out) const {
    std::vector<std::uint32_t> stack{index};
    while (!stack.empty()) {
      const GroundFormula& node = model_.formulas[stack.back()];
      stack.pop_back();
      if (node.kind == GroundFormula::Kind::Fact && node.fact < fact_count_) out.push_back(node.fact);
      for (std::uint32_t c : node.children) stack.push_back(c);
    }
  }

  // The grounder decided the static atoms away; one that a believer believes wrongly must be read in its
  // beliefs all the same, so it becomes a fact of the model (which no action changes).
  void add_misbelieved_static_facts() {
    for (const BeliefState& state : problem_.beliefs) {
      for (const BeliefLiteral& literal : state.literals) {
        if (fact_index_.contains(literal.atom)) continue;
        bool holds = init_.contains(literal.atom);
        if (literal.value == (holds ? BeliefLiteral::Value::True : BeliefLiteral::Value::False)) continue;
        auto id = static_cast<FactId>(model_.facts.size());
        model_.facts.push_back(literal.atom);
        fact_index_.emplace(literal.atom, id);
        if (holds) model_.initial_state.push_back(id);
      }
    }
    fact_count_ = static_cast<FactId>(model_.facts.size());
    std::sort(model_.initial_state.begin(), model_.initial_state.end());
  }

  // The lifted precondition of a ground action or method, ground again: a misbelieved static atom is a fact now.
  Node precondition_of(const Formula& precondition, const std::vector<Variable>& variables,
                       const std::vector<ObjectId>& arguments) {
    std::vector<ObjectId> binding = arguments;
    binding.resize(variables.size(), none);
    return ground_formula(precondition, binding, variables);
  }

  // A believer's beliefs matter only for the facts its own actions read.
  void track_precondition_facts() {
    precondition_facts_.resize(action_count_);
    precondition_nodes_.resize(action_count_);
    for (GroundActionId a = 0; a < action_count_; ++a) {
      const GroundAction& action = model_.actions[a];
      if (is_communication(action)) continue;
      std::vector<std::uint32_t> actors = believer_actors(action);
      if (actors.empty()) continue;
      const Action& lifted = domain_.actions[action.lifted];
      Node precondition = precondition_of(lifted.precondition, lifted.variables, action.arguments);
      precondition_nodes_[a] = precondition;
      std::vector<FactId>& facts = precondition_facts_[a];
      if (precondition.kind == Node::Kind::Formula) formula_facts(precondition.index, facts);
      std::sort(facts.begin(), facts.end());
      facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
      for (std::uint32_t b : actors) tracked_[b].insert(facts.begin(), facts.end());
    }
    for (GroundMethodId m = 0; m < method_count_; ++m) {
      const GroundMethod& method = model_.methods[m];
      if (method.lifted == none || !domain_.methods[method.lifted].decider) continue;
      std::uint32_t b = believer_of_[method.arguments[*domain_.methods[method.lifted].decider]];
      if (b == no_believer) continue;
      const Method& lifted = domain_.methods[method.lifted];
      Node precondition = precondition_of(lifted.precondition, lifted.network.variables, method.arguments);
      std::vector<FactId> facts;
      if (precondition.kind == Node::Kind::Formula) formula_facts(precondition.index, facts);
      std::sort(facts.begin(), facts.end());
      facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
      tracked_[b].insert(facts.begin(), facts.end());
      decided_.push_back({m, b, std::move(facts), precondition});
    }
  }

  void add_belief_facts() {
    model_.first_belief_fact = fact_count_;
    for (std::uint32_t b = 0; b < believers_.size(); ++b) {
      std::vector<FactId> facts(tracked_[b].begin(), tracked_[b].end());
      std::sort(facts.begin(), facts.end());
      for (FactId f : facts) {
        for (bool value : {true, false}) {
          auto id = static_cast<FactId>(model_.facts.size());
          model_.facts.push_back(GroundAtom{none, {}});
          model_.belief_facts.push_back({believers_[b], f, value});
          (value ? believe_true_ : believe_false_)[b].emplace(f, id);
        }
      }
    }
  }

  FactId belief(std::uint32_t b, FactId f, bool value) const {
    const auto& table = value ? believe_true_[b] : believe_false_[b];
    return table.at(f);
  }

  bool tracked(std::uint32_t b, FactId f) const { return tracked_[b].contains(f); }

  // ---- lifted formulas of perception rules and communication actions, for one binding ----------------

  ObjectId value_of(const Term& term, const std::vector<ObjectId>& binding) const {
    return term.is_variable() ? binding[term.index] : term.index;
  }

  GroundAtom instantiate(const Atom& atom, const std::vector<ObjectId>& binding) const {
    GroundAtom result{atom.predicate, {}};
    for (const Term& t : atom.arguments) result.arguments.push_back(value_of(t, binding));
    return result;
  }

  // A fact the grounder left out of the model never changes: it keeps its value in :init.
  Node ground_atom(const Atom& atom, const std::vector<ObjectId>& binding) {
    GroundAtom ground = instantiate(atom, binding);
    auto found = fact_index_.find(ground);
    if (found != fact_index_.end()) return formulas_.fact(found->second);
    return Node::constant(init_.contains(ground));
  }

  Node ground_formula(const Formula& formula, std::vector<ObjectId>& binding, const std::vector<Variable>& variables) {
    switch (formula.kind) {
      case Formula::Kind::True: return Node::constant(true);
      case Formula::Kind::Atom: return ground_atom(formula.atom, binding);
      case Formula::Kind::Equal:
        return Node::constant(value_of(formula.left, binding) == value_of(formula.right, binding));
      case Formula::Kind::Not: return formulas_.negate(ground_formula(formula.children[0], binding, variables));
      case Formula::Kind::And:
      case Formula::Kind::Or: {
        std::vector<Node> parts;
        for (const Formula& child : formula.children) parts.push_back(ground_formula(child, binding, variables));
        return formula.kind == Formula::Kind::And ? formulas_.conjunction(parts) : formulas_.disjunction(parts);
      }
      case Formula::Kind::Imply:
        return formulas_.disjunction({formulas_.negate(ground_formula(formula.children[0], binding, variables)),
                                      ground_formula(formula.children[1], binding, variables)});
      case Formula::Kind::Forall:
      case Formula::Kind::Exists: {
        std::vector<Node> parts;
        for_each_binding(variables, formula.bound, 0, binding,
                         [&] { parts.push_back(ground_formula(formula.children[0], binding, variables)); });
        return formula.kind == Formula::Kind::Forall ? formulas_.conjunction(parts) : formulas_.disjunction(parts);
      }
    }
    return Node::constant(false);
  }

  void for_each_binding(const std::vector<Variable>& variables, const std::vector<VariableIndex>& bound, std::size_t i,
                        std::vector<ObjectId>& binding, const std::function<void()>& visit) {
    if (i == bound.size()) {
      visit();
      return;
    }
    for (ObjectId o : objects(variables[bound[i]].type)) {
      binding[bound[i]] = o;
      for_each_binding(variables, bound, i + 1, binding, visit);
    }
    binding[bound[i]] = none;
  }

  const std::vector<ObjectId>& objects(TypeId type) {
    auto [found, is_new] = objects_of_type_.try_emplace(type);
    if (is_new) found->second = objects_of_type(domain_, problem_, type);
    return found->second;
  }

  // ---- perception ----------------------------------------------------------------------------------

  struct Perception {
    std::uint32_t believer = 0;
    FactId fact = 0;
    Node condition;
  };

  void ground_perception() {
    instances_of_fact_.resize(fact_count_);
    for (const ObservationRule& rule : domain_.observations) {
      std::vector<ObjectId> binding(rule.variables.size(), none);
      std::vector<VariableIndex> others;
      for (VariableIndex v = 0; v < rule.parameter_count; ++v) {
        if (v != rule.observer) others.push_back(v);
      }
      for (std::uint32_t b = 0; b < believers_.size(); ++b) {
        if (!has_type(domain_, problem_, believers_[b], rule.variables[rule.observer].type)) continue;
        binding[rule.observer] = believers_[b];
        for_each_binding(rule.variables, others, 0, binding, [&] {
          auto fact = fact_index_.find(instantiate(rule.fact, binding));
          if (fact == fact_index_.end() || !tracked(b, fact->second)) return;
          Node condition = ground_formula(rule.condition, binding, rule.variables);
          if (condition.is_false()) return;
          auto id = static_cast<std::uint32_t>(perceptions_.size());
          perceptions_.push_back({b, fact->second, condition});
          std::vector<FactId> facts{fact->second};
          if (condition.kind == Node::Kind::Formula) formula_facts(condition.index, facts);
          std::sort(facts.begin(), facts.end());
          facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
          for (FactId f : facts) instances_of_fact_[f].push_back(id);
        });
      }
    }
    statistics_.perception_instances = perceptions_.size();
  }

  // The true initial state, but for the belief states' literals; then what each believer perceives in it.
  void initial_beliefs() {
    std::vector<char> truth(fact_count_, 0);
    for (FactId f : model_.initial_state) truth[f] = 1;
    enum class Value : std::uint8_t { False, True, Unknown };
    std::vector<std::unordered_map<FactId, Value>> value(believers_.size());
    for (std::uint32_t b = 0; b < believers_.size(); ++b) {
      for (FactId f : tracked_[b]) value[b][f] = truth[f] ? Value::True : Value::False;
    }
    for (const BeliefState& state : problem_.beliefs) {
      std::uint32_t b = believer_of_[state.agent];
      for (const BeliefLiteral& literal : state.literals) {
        auto fact = fact_index_.find(literal.atom);
        if (fact == fact_index_.end() || !tracked(b, fact->second)) continue;  // no action of b reads it
        value[b][fact->second] = literal.value == BeliefLiteral::Value::True    ? Value::True
                                 : literal.value == BeliefLiteral::Value::False ? Value::False
                                                                                : Value::Unknown;
      }
    }
    auto holds = [&](FactId f) { return truth[f] != 0; };
    for (const Perception& p : perceptions_) {
      if (formulas_.evaluate(p.condition, holds))
        value[p.believer][p.fact] = truth[p.fact] ? Value::True : Value::False;
    }
    for (std::uint32_t b = 0; b < believers_.size(); ++b) {
      for (const auto& [f, v] : value[b]) {
        if (v != Value::Unknown) model_.initial_state.push_back(belief(b, f, v == Value::True));
      }
    }
    std::sort(model_.initial_state.begin(), model_.initial_state.end());
  }

  // ---- actions -------------------------------------------------------------------------------------

  // What fact f is after `action`, as a condition on the state before it (deletes come before adds).
  class Regression {
   public:
    Regression(Formulas& formulas, const GroundAction& action) : formulas_(formulas), action_(action) {}

    Node after(FactId f) {
      auto [found, is_new] = cache_.try_emplace(f);
      if (!is_new) return found->second;
      if (std::binary_search(action_.add.begin(), action_.add.end(), f)) return found->second = Node::constant(true);
      std::vector<Node> adds, dels;  // formula nodes built only for a fact the action may change conditionally
      for (const ConditionalEffect& effect : action_.conditional) {
        if (effect.fact == f) (effect.add ? adds : dels).push_back(formulas_.of_condition(effect.condition));
      }
      Node value;
      if (std::binary_search(action_.del.begin(), action_.del.end(), f)) {
        value = formulas_.disjunction(adds);
      } else if (adds.empty() && dels.empty()) {
        value = formulas_.fact(f);
      } else {
        value = formulas_.disjunction(
            {formulas_.disjunction(adds),
             formulas_.conjunction({formulas_.fact(f), formulas_.negate(formulas_.disjunction(dels))})});
      }
      return found->second = value;
    }

   private:
    Formulas& formulas_;
    const GroundAction& action_;
    std::unordered_map<FactId, Node> cache_;
  };

  // Effects making b's belief of f the value `value` has after the action, when `when` holds (before it).
  void update(GroundAction& action, std::uint32_t b, FactId f, Node when, Node value) {
    for (bool believed : {true, false}) {
      Node condition = formulas_.conjunction({when, believed ? value : formulas_.negate(value)});
      if (condition.is_false()) continue;
      FactId gained = belief(b, f, believed);
      FactId lost = belief(b, f, !believed);
      if (condition.is_true()) {
        action.add.push_back(gained);
        action.del.push_back(lost);
        continue;
      }
      GroundCondition ground = formulas_.condition(condition);
      action.conditional.push_back({ground, lost, false});
      action.conditional.push_back({std::move(ground), gained, true});
      statistics_.perception_effects += 2;
    }
  }

  void compile_action(GroundActionId a) {
    // A copy: update() adds effects to the action while the regression reads the original ones.
    const GroundAction original = model_.actions[a];
    GroundAction& action = model_.actions[a];
    std::vector<FactId> touched(original.add.begin(), original.add.end());
    touched.insert(touched.end(), original.del.begin(), original.del.end());
    for (const ConditionalEffect& effect : original.conditional) touched.push_back(effect.fact);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    std::vector<std::uint32_t> actors =
        is_communication(original) ? std::vector<std::uint32_t>{} : believer_actors(original);
    Regression regression(formulas_, original);
    // An agent perceives what its own action does.
    for (std::uint32_t b : actors) {
      for (FactId f : touched) {
        if (tracked(b, f)) update(action, b, f, Node::constant(true), regression.after(f));
      }
    }
    // The perception rules whose fact or condition the action may change.
    std::vector<std::uint32_t> instances;
    for (FactId f : touched)
      instances.insert(instances.end(), instances_of_fact_[f].begin(), instances_of_fact_[f].end());
    std::sort(instances.begin(), instances.end());
    instances.erase(std::unique(instances.begin(), instances.end()), instances.end());
    for (std::uint32_t i : instances) {
      const Perception& p = perceptions_[i];
      bool own = std::find(actors.begin(), actors.end(), p.believer) != actors.end();
      if (own && std::binary_search(touched.begin(), touched.end(), p.fact)) continue;  // done above
      Node condition = formulas_.rebuild(p.condition, [&](FactId f, bool positive) {
        Node after = regression.after(f);
        return positive ? after : formulas_.negate(after);
      });
      if (condition.is_false()) continue;
      update(action, p.believer, p.fact, condition, regression.after(p.fact));
    }
    for (auto* list : {&action.add, &action.del}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    // A communication action a method of the domain uses tells as the inserted ones do.
    if (is_communication(original)) tell(action);
    if (actors.empty()) return;
    // The actors do it only when they believe they can: the precondition, read in each one's beliefs.
    std::vector<Node> believed;
    for (std::uint32_t b : actors) believed.push_back(believed_formula(precondition_nodes_[a], b));
    Node belief_precondition = formulas_.conjunction(believed);
    if (belief_precondition.is_false()) return;  // can never be believed: the action stays out of reach
    GroundCondition belief_part = formulas_.condition(belief_precondition);
    action.precondition.positive.insert(action.precondition.positive.end(), belief_part.positive.begin(),
                                        belief_part.positive.end());
    action.precondition.negative.insert(action.precondition.negative.end(), belief_part.negative.begin(),
                                        belief_part.negative.end());
    if (belief_part.residual != none) {
      action.precondition.residual = action.precondition.residual == none
                                         ? belief_part.residual
                                         : formulas_
                                               .conjunction({{Node::Kind::Formula, action.precondition.residual},
                                                             {Node::Kind::Formula, belief_part.residual}})
                                               .index;
    }
    wrapped_.push_back({a, std::move(belief_part), std::move(actors), precondition_facts_[a]});
  }

  // The condition read in b's beliefs: a fact that must hold must be believed, one that must not hold must be
  // believed not to.
  Node believed_formula(Node formula, std::uint32_t b) {
    return formulas_.rebuild(formula, [&](FactId f, bool positive) { return formulas_.fact(belief(b, f, positive)); });
  }

  // ---- communication and the wrappers ----------------------------------------------------------------

  struct Wrapped {
    GroundActionId action = 0;
    GroundCondition believed;  ///< the belief part of its precondition
    std::vector<std::uint32_t> actors;
    std::vector<FactId> facts;  ///< the true facts its precondition reads, sorted
  };

  struct Decided {
    GroundMethodId method = 0;
    std::uint32_t believer = 0;
    std::vector<FactId> facts;  ///< the true facts its precondition reads, sorted
    Node precondition;          ///< its precondition, ground again (precondition_of)
  };

  // What a communication action does: the hearer's belief of every fact it tracks that names the object
  // becomes the truth. Nothing when the hearer has no belief state.
  void tell(GroundAction& action) {
    const Action& schema = domain_.actions[action.lifted];
    std::uint32_t b = believer_of_[action.arguments[schema.communication->hearer]];
    if (b == no_believer) return;
    ObjectId about = action.arguments[schema.communication->about];
    std::vector<FactId> facts(tracked_[b].begin(), tracked_[b].end());
    std::sort(facts.begin(), facts.end());
    for (FactId f : facts) {
      const std::vector<ObjectId>& named = model_.facts[f].arguments;
      if (std::find(named.begin(), named.end(), about) == named.end()) continue;
      action.conditional.push_back({GroundCondition{{f}, {}, none}, belief(b, f, false), false});
      action.conditional.push_back({GroundCondition{{f}, {}, none}, belief(b, f, true), true});
      action.conditional.push_back({GroundCondition{{}, {f}, none}, belief(b, f, true), false});
      action.conditional.push_back({GroundCondition{{}, {f}, none}, belief(b, f, false), true});
    }
  }

  // The ground communication action of `lifted` with these arguments, made once; none when its
  // precondition can never hold.
  GroundActionId communication_action(ActionId lifted, const std::vector<ObjectId>& arguments) {
    auto key = std::make_pair(lifted, arguments);
    auto [found, is_new] = communication_actions_.try_emplace(key, none);
    if (!is_new) return found->second;
    const Action& schema = domain_.actions[lifted];
    std::vector<ObjectId> binding = arguments;
    binding.resize(schema.variables.size(), none);
    Node precondition = ground_formula(schema.precondition, binding, schema.variables);
    if (precondition.is_false()) return none;
    GroundAction action;
    action.lifted = lifted;
    action.arguments = arguments;
    action.precondition = formulas_.condition(precondition);
    tell(action);
    auto id = static_cast<GroundActionId>(model_.actions.size());
    auto task = static_cast<GroundTaskId>(model_.tasks.size());
    action.task = task;
    model_.tasks.push_back({schema.task, arguments, true, id, {}});
    model_.actions.push_back(std::move(action));
    if (!model_.action_costs.empty()) model_.action_costs.push_back(action_cost(functions_, schema, arguments));
    action_duration(functions_, schema, arguments);  // bad input (a missing value) fails here, as for the others
    ++statistics_.communication_actions;
    found->second = id;
    return id;
  }

  // A check task: done at once when `believed` holds, else by a communication action telling one of the
  // believers about an object the facts name and of which it has a fact wrong, then the check again.
  GroundTaskId check_task(TaskId lifted, const std::vector<ObjectId>& arguments, GroundCondition believed,
                          const std::vector<std::uint32_t>& believers, const std::vector<FactId>& facts) {
    auto check = static_cast<GroundTaskId>(model_.tasks.size());
    model_.tasks.push_back({lifted, arguments, false, none, {}});
    add_method(check, std::move(believed), {}, BeliefRole::Check);
    std::vector<ObjectId> named;
    for (FactId f : facts) {
      for (ObjectId o : model_.facts[f].arguments) named.push_back(o);
    }
    std::sort(named.begin(), named.end());
    named.erase(std::unique(named.begin(), named.end()), named.end());
    for (std::uint32_t b : believers) {
      for (ObjectId about : named) {
        if (about == believers_[b]) continue;
        Node wrong = belief_differs(b, about, facts);
        if (wrong.is_false()) continue;
        GroundCondition when_wrong = formulas_.condition(wrong);
        for (ActionId c = 0; c < domain_.actions.size(); ++c) {
          const Action& schema = domain_.actions[c];
          if (!schema.communication) continue;
          if (!has_type(domain_, problem_, believers_[b], schema.variables[schema.communication->hearer].type) ||
              !has_type(domain_, problem_, about, schema.variables[schema.communication->about].type)) {
            continue;
          }
          std::vector<ObjectId> binding(schema.variables.size(), none);
          binding[schema.communication->hearer] = believers_[b];
          binding[schema.communication->about] = about;
          std::vector<VariableIndex> open;
          for (VariableIndex v = 0; v < schema.parameter_count; ++v) {
            if (binding[v] == none) open.push_back(v);
          }
          for_each_binding(schema.variables, open, 0, binding, [&] {
            std::vector<ObjectId> told(binding.begin(), binding.begin() + schema.parameter_count);
            GroundActionId communication = communication_action(c, told);
            if (communication == none) return;
            add_method(check, when_wrong, {model_.actions[communication].task, check}, BeliefRole::Check);
          });
        }
      }
    }
    return check;
  }

  void wrap_actions() {
    std::vector<GroundTaskId> wrapper_of(model_.tasks.size(), none);
    for (Wrapped& wrapped : wrapped_) {
      const GroundAction action = model_.actions[wrapped.action];
      TaskId lifted = model_.tasks[action.task].lifted;
      auto wrapper = static_cast<GroundTaskId>(model_.tasks.size());
      model_.tasks.push_back({lifted, action.arguments, false, none, {}});
      wrapper_of[action.task] = wrapper;
      GroundTaskId check =
          check_task(lifted, action.arguments, std::move(wrapped.believed), wrapped.actors, wrapped.facts);
      add_method(wrapper, {}, {check, action.task}, BeliefRole::Wrapper);
      ++statistics_.wrapped_actions;
    }
    for (std::size_t m = 0; m < method_count_; ++m) {
      for (GroundTaskId& subtask : model_.methods[m].subtasks) {
        if (subtask < wrapper_of.size() && wrapper_of[subtask] != none) subtask = wrapper_of[subtask];
      }
    }
    // A believer's own choice of method: its precondition read in its beliefs, right after the choice.
    for (const Decided& decided : decided_) {
      const GroundMethod method = model_.methods[decided.method];
      Node believed = believed_formula(decided.precondition, decided.believer);
      if (believed.is_true() || believed.is_false()) continue;  // nothing in it an agent could get wrong
      const GroundTask& task = model_.tasks[method.task];
      GroundTaskId check =
          check_task(task.lifted, task.arguments, formulas_.condition(believed), {decided.believer}, decided.facts);
      GroundMethod& checked = model_.methods[decided.method];
      checked.subtasks.insert(checked.subtasks.begin(), check);
      checked.belief_role = BeliefRole::Checked;
      ++statistics_.checked_methods;
    }
  }

  // Whether b's belief of some fact naming `about`, among `facts`, is not the truth.
  Node belief_differs(std::uint32_t b, ObjectId about, const std::vector<FactId>& facts) {
    std::vector<Node> wrong;
    for (FactId f : facts) {
      const std::vector<ObjectId>& named = model_.facts[f].arguments;
      if (std::find(named.begin(), named.end(), about) == named.end()) continue;
      wrong.push_back(formulas_.conjunction({formulas_.fact(f), formulas_.negate(formulas_.fact(belief(b, f, true)))}));
      wrong.push_back(formulas_.conjunction(
          {formulas_.negate(formulas_.fact(f)), formulas_.negate(formulas_.fact(belief(b, f, false)))}));
    }
    return formulas_.disjunction(wrong);
  }

  void add_method(GroundTaskId task, GroundCondition precondition, std::vector<GroundTaskId> subtasks,
                  BeliefRole role) {
    GroundMethod method;
    method.lifted = none;
    method.task = task;
    method.precondition = std::move(precondition);
    method.subtasks = std::move(subtasks);
    method.belief_role = role;
    model_.tasks[task].methods.push_back(static_cast<GroundMethodId>(model_.methods.size()));
    model_.methods.push_back(std::move(method));
  }

  GroundModel& model_;
  const Domain& domain_;
  const Problem& problem_;
  Formulas formulas_;
  FunctionTable functions_;
  FactId fact_count_;  // the model's true facts, misbelieved static ones included
  const std::size_t action_count_;
  const std::size_t method_count_;
  BeliefStatistics statistics_;

  std::vector<ObjectId> believers_;
  std::vector<std::uint32_t> believer_of_;  // per object
  std::vector<std::unordered_set<FactId>> tracked_;
  std::vector<std::unordered_map<FactId, FactId>> believe_true_, believe_false_;
  std::unordered_map<GroundAtom, FactId, AtomHash> fact_index_;
  std::unordered_set<GroundAtom, AtomHash> init_;
  std::unordered_map<TypeId, std::vector<ObjectId>> objects_of_type_;
  std::vector<std::vector<FactId>> precondition_facts_;  // per action of a believer, sorted
  std::vector<Node> precondition_nodes_;                 // per action of a believer (precondition_of)
  std::vector<Perception> perceptions_;
  std::vector<std::vector<std::uint32_t>> instances_of_fact_;
  std::vector<Wrapped> wrapped_;
  std::vector<Decided> decided_;
  std::map<std::pair<ActionId, std::vector<ObjectId>>, GroundActionId> communication_actions_;
};

}  // namespace

BeliefStatistics compile_beliefs(GroundModel& model) {
  if (model.problem->beliefs.empty()) return {};
  return BeliefCompiler(model).run();
}

}  // namespace saphari::htn
