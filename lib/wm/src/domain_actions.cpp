#include "saphari/wm/domain_actions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "saphari/behaviour/table.hpp"
#include "saphari/core/edit_distance.hpp"
#include "saphari/vocabulary/vocabulary.hpp"

namespace saphari::wm {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The world fact of a ground atom: the vocabulary's variable with a value.
world::Fact fact_of(const vocabulary::Variable& v, double value) { return {v.subject, v.property, v.arguments, value}; }

}  // namespace

DomainActions::DomainActions(std::shared_ptr<const htn::Domain> domain, std::shared_ptr<const htn::Problem> problem,
                             const world::World& world)
    : domain_(std::move(domain)), problem_(std::move(problem)), functions_(*domain_, *problem_) {
  robot_ = world.robot.name;
  for (const world::Human& h : world.humans) humans_.push_back(h.name);
  for (const world::Location& l : world.locations) locations_.push_back(l.name);
  for (const world::Object& o : world.objects) objects_.push_back(o.name);
}

world::DomainNames domain_names(std::shared_ptr<const htn::Domain> domain,
                                std::shared_ptr<const htn::Problem> problem) {
  world::DomainNames names;
  names.domain = domain->name;
  for (const htn::Action& a : domain->actions) names.actions.push_back(a.name);
  for (const htn::Predicate& p : domain->predicates) names.words.push_back(p.name);
  for (const htn::Object& o : problem->objects) names.words.push_back(o.name);
  names.check_action = [domain, problem](const std::string& name, const std::vector<std::string>& arguments,
                                         std::optional<std::size_t>& argument) {
    return check_domain_action(*domain, *problem, name, arguments, argument);
  };
  return names;
}

const htn::Action* DomainActions::find(const std::string& name) const {
  for (const htn::Action& a : domain_->actions) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

std::string check_domain_action(const htn::Domain& domain, const htn::Problem& problem, const std::string& name,
                                const std::vector<std::string>& arguments, std::optional<std::size_t>& argument) {
  const htn::Action* action = nullptr;
  std::vector<std::string> actions;
  for (const htn::Action& a : domain.actions) {
    actions.push_back(a.name);
    if (a.name == name) action = &a;
  }
  if (action == nullptr) {
    return fmt::format("no action '{}' in domain {}{}", name, domain.name, core::did_you_mean(name, actions));
  }
  if (arguments.size() != action->parameter_count) {
    std::vector<std::string> parameters;
    for (htn::VariableIndex v = 0; v < action->parameter_count; ++v) {
      parameters.push_back(
          fmt::format("{} - {}", action->variables[v].name, domain.types[action->variables[v].type].name));
    }
    return fmt::format("{} takes {} argument{} ({}), not {}", name, action->parameter_count,
                       action->parameter_count == 1 ? "" : "s", fmt::join(parameters, " "), arguments.size());
  }
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const htn::TypeId type = action->variables[i].type;
    std::optional<htn::ObjectId> o = problem.find_object(arguments[i]);
    if (!o) {
      argument = i;
      std::vector<std::string> objects;
      for (const htn::Object& object : problem.objects) objects.push_back(object.name);
      return fmt::format("'{}' (argument {} of {}) is no object of problem {}{}", arguments[i], i + 1, name,
                         problem.name, core::did_you_mean(arguments[i], objects));
    }
    if (!htn::has_type(domain, problem, *o, type)) {
      argument = i;
      return fmt::format("'{}' (argument {} of {}) is no {}", arguments[i], i + 1, name, domain.types[type].name);
    }
  }
  return "";
}

std::vector<htn::ObjectId> DomainActions::objects_of(const htn::Action& action,
                                                     const std::vector<std::string>& arguments) const {
  std::vector<htn::ObjectId> binding(action.variables.size(), htn::none);
  for (std::size_t i = 0; i < arguments.size(); ++i) binding[i] = *problem_->find_object(arguments[i]);
  return binding;
}

world::DomainAction DomainActions::resolve(const std::string& name, const std::vector<std::string>& arguments) const {
  std::optional<std::size_t> argument;
  if (std::string why = check_domain_action(*domain_, *problem_, name, arguments, argument); !why.empty()) {
    throw std::invalid_argument(why);
  }
  const htn::Action& action = *find(name);
  const std::vector<htn::ObjectId> binding = objects_of(action, arguments);
  world::DomainAction result;
  result.name = name;
  result.arguments = arguments;
  // Who does it: its HATP actors that are agents of the world; a domain without agent types, the first
  // argument that is the robot or a human.
  std::vector<std::string> actors;
  for (htn::VariableIndex v : action.actors) actors.push_back(arguments[v]);
  if (actors.empty()) {
    for (const std::string& a : arguments) {
      if (a == robot_ || contains(humans_, a)) {
        actors.push_back(a);
        break;
      }
    }
  }
  if (actors.empty()) throw std::invalid_argument(fmt::format("{} names no agent of the world to do it", name));
  result.actors = actors;
  result.actor = actors[0];
  // Its place: a location of the world among its arguments, the one its precondition or its effects put the
  // actor at first (it must then stand there), else the last.
  auto puts_actor_at = [&](const htn::Atom& atom, bool negative) {
    return !negative && domain_->predicates[atom.predicate].name == "at" && atom.arguments.size() == 2 &&
           atom.arguments[0].is_variable() && atom.arguments[1].is_variable() &&
           atom.arguments[0].index < arguments.size() && atom.arguments[1].index < arguments.size() &&
           contains(actors, arguments[atom.arguments[0].index]) &&
           contains(locations_, arguments[atom.arguments[1].index]);
  };
  std::optional<std::size_t> onto;
  std::vector<const htn::Formula*> pending{&action.precondition};
  while (!pending.empty() && !onto) {
    const htn::Formula* f = pending.back();
    pending.pop_back();
    if (f->kind == htn::Formula::Kind::Atom && puts_actor_at(f->atom, false)) onto = f->atom.arguments[1].index;
    if (f->kind == htn::Formula::Kind::And) {
      for (auto it = f->children.rbegin(); it != f->children.rend(); ++it) pending.push_back(&*it);
    }
  }
  for (const htn::Effect& e : action.effects) {
    if (!onto && e.bound.empty() && e.condition.kind == htn::Formula::Kind::True && puts_actor_at(e.atom, e.negative)) {
      onto = e.atom.arguments[1].index;
    }
  }
  if (onto) {
    result.place = arguments[*onto];
    result.onto = true;
  } else {
    for (const std::string& a : arguments) {
      if (contains(locations_, a)) result.place = a;
    }
  }
  result.duration = htn::action_duration(
      functions_, action, std::vector<htn::ObjectId>(binding.begin(), binding.begin() + action.parameter_count));
  // A human does a take, place, move or hand-over of the domain by the script's own motion.
  if (const behaviour::BehaviourSpec* spec = behaviour::find_behaviour(name, arguments.size())) {
    std::string object, location;
    for (std::size_t i = 0; i < spec->parameters.size(); ++i) {
      if (spec->parameters[i] == behaviour::Role::Object && contains(objects_, arguments[i])) object = arguments[i];
      if (spec->parameters[i] == behaviour::Role::Location && contains(locations_, arguments[i])) {
        location = arguments[i];
      }
    }
    using behaviour::BehaviourKind;
    switch (spec->kind) {
      case BehaviourKind::Pick:
        if (!object.empty()) result.motion = world::HumanAction::Take, result.motion_arguments = {object};
        break;
      case BehaviourKind::Place:
        if (!object.empty() && !location.empty()) {
          result.motion = world::HumanAction::Place;
          result.motion_arguments = {object, location};
        }
        break;
      case BehaviourKind::Go:
        if (!location.empty()) result.motion = world::HumanAction::Move, result.motion_arguments = {location};
        break;
      case BehaviourKind::Handover:
        // handover(Giver, Object, Receiver): a human giver gives, a human receiver from the robot receives.
        if (!object.empty() && contains(humans_, arguments[0])) {
          result.motion = world::HumanAction::Give, result.motion_arguments = {object};
        } else if (!object.empty() && contains(humans_, arguments[2])) {
          result.motion = world::HumanAction::Receive, result.motion_arguments = {object};
        }
        break;
      default: break;
    }
  }
  return result;
}

bool DomainActions::atom_holds(const htn::Atom& atom, const std::vector<htn::ObjectId>& binding,
                               const world::FactTable& facts) const {
  std::vector<std::string> names;
  names.reserve(atom.arguments.size());
  for (const htn::Term& t : atom.arguments) {
    names.push_back(problem_->objects[t.is_variable() ? binding[t.index] : t.index].name);
  }
  const vocabulary::Variable v = vocabulary::variable_of(domain_->predicates[atom.predicate].name, names);
  return facts.holds(v.subject, v.property, v.arguments);
}

bool DomainActions::holds(const htn::Formula& f, std::vector<htn::ObjectId>& binding, const world::FactTable& facts,
                          const std::vector<htn::Variable>& variables) const {
  using Kind = htn::Formula::Kind;
  auto object_of = [&](const htn::Term& t) { return t.is_variable() ? binding[t.index] : t.index; };
  switch (f.kind) {
    case Kind::True: return true;
    case Kind::Atom: return atom_holds(f.atom, binding, facts);
    case Kind::Equal: return object_of(f.left) == object_of(f.right);
    case Kind::Not: return !holds(f.children[0], binding, facts, variables);
    case Kind::And:
      return std::all_of(f.children.begin(), f.children.end(),
                         [&](const htn::Formula& c) { return holds(c, binding, facts, variables); });
    case Kind::Or:
      return std::any_of(f.children.begin(), f.children.end(),
                         [&](const htn::Formula& c) { return holds(c, binding, facts, variables); });
    case Kind::Imply:
      return !holds(f.children[0], binding, facts, variables) || holds(f.children[1], binding, facts, variables);
    case Kind::Forall:
    case Kind::Exists: {
      const bool all = f.kind == Kind::Forall;
      // Every binding of the quantified variables, in object order, until one decides.
      std::function<bool(std::size_t)> over = [&](std::size_t k) -> bool {
        if (k == f.bound.size()) return holds(f.children[0], binding, facts, variables);
        const htn::VariableIndex v = f.bound[k];
        for (htn::ObjectId o : htn::objects_of_type(*domain_, *problem_, variables[v].type)) {
          binding[v] = o;
          if (over(k + 1) != all) return !all;
        }
        return all;
      };
      return over(0);
    }
  }
  return false;
}

std::string DomainActions::refusal(const world::DomainAction& a, const world::FactTable& facts) const {
  const htn::Action& action = *find(a.name);
  std::vector<htn::ObjectId> binding = objects_of(action, a.arguments);
  if (holds(action.precondition, binding, facts, action.variables)) return "";
  return why_not(action.precondition, binding, facts, action.variables);
}

std::string DomainActions::why_not(const htn::Formula& f, std::vector<htn::ObjectId>& binding,
                                   const world::FactTable& facts, const std::vector<htn::Variable>& variables) const {
  if (f.kind == htn::Formula::Kind::And) {
    for (const htn::Formula& c : f.children) {
      if (!holds(c, binding, facts, variables)) return why_not(c, binding, facts, variables);
    }
  }
  return text(f, binding, variables) + " does not hold";
}

// A formula as HDDL with the binding's objects for its variables (a quantified one as its name).
std::string DomainActions::text(const htn::Formula& f, const std::vector<htn::ObjectId>& binding,
                                const std::vector<htn::Variable>& variables) const {
  auto name = [&](const htn::Term& t) {
    const htn::ObjectId o = t.is_variable() ? binding[t.index] : t.index;
    return o != htn::none ? problem_->objects[o].name : t.index < variables.size() ? variables[t.index].name : "?";
  };
  using Kind = htn::Formula::Kind;
  auto children = [&](std::string_view head) {
    // Appended piece by piece: GCC 12 at -O3 warns of a false overlap in " " + std::string&& (bug 105329).
    std::string s = "(";
    s += head;
    for (const htn::Formula& c : f.children) {
      s += ' ';
      s += text(c, binding, variables);
    }
    return s + ")";
  };
  switch (f.kind) {
    case Kind::True: return "()";
    case Kind::Atom: {
      std::string s = "(" + domain_->predicates[f.atom.predicate].name;
      for (const htn::Term& t : f.atom.arguments) {
        s += ' ';
        s += name(t);
      }
      return s + ")";
    }
    case Kind::Equal: return fmt::format("(= {} {})", name(f.left), name(f.right));
    case Kind::Not: return children("not");
    case Kind::And: return children("and");
    case Kind::Or: return children("or");
    case Kind::Imply: return children("imply");
    case Kind::Forall: return children("forall");
    case Kind::Exists: return children("exists");
  }
  return "()";
}

std::vector<world::Fact> DomainActions::effects(const world::DomainAction& a, const world::FactTable& facts) const {
  const htn::Action& action = *find(a.name);
  std::vector<htn::ObjectId> binding = objects_of(action, a.arguments);
  std::vector<world::Fact> result;
  for (const htn::Effect& e : action.effects) {
    auto emit = [&] {
      if (!holds(e.condition, binding, facts, action.variables)) return;
      htn::GroundAtom atom{e.atom.predicate, {}};
      for (const htn::Term& t : e.atom.arguments)
        atom.arguments.push_back(t.is_variable() ? binding[t.index] : t.index);
      result.push_back(fact_of(vocabulary::variable_of(*domain_, *problem_, atom), e.negative ? 0.0 : 1.0));
    };
    // A universal effect: every binding of its variables, in object order.
    std::function<void(std::size_t)> over = [&](std::size_t k) {
      if (k == e.bound.size()) {
        emit();
        return;
      }
      const htn::VariableIndex v = e.bound[k];
      for (htn::ObjectId o : htn::objects_of_type(*domain_, *problem_, action.variables[v].type)) {
        binding[v] = o;
        over(k + 1);
      }
    };
    over(0);
  }
  return result;
}

std::vector<world::Fact> DomainActions::goal_facts(const std::string& name,
                                                   const std::vector<std::string>& arguments) const {
  std::optional<std::size_t> argument;
  if (std::string why = check_domain_action(*domain_, *problem_, name, arguments, argument); !why.empty()) {
    throw std::invalid_argument(why);
  }
  const htn::Action& action = *find(name);
  const std::vector<htn::ObjectId> binding = objects_of(action, arguments);
  std::vector<world::Fact> adds, deletes;
  for (const htn::Effect& e : action.effects) {
    if (!e.bound.empty() || e.condition.kind != htn::Formula::Kind::True) continue;
    htn::GroundAtom atom{e.atom.predicate, {}};
    for (const htn::Term& t : e.atom.arguments) atom.arguments.push_back(t.is_variable() ? binding[t.index] : t.index);
    (e.negative ? deletes : adds)
        .push_back(fact_of(vocabulary::variable_of(*domain_, *problem_, atom), e.negative ? 0.0 : 1.0));
  }
  return adds.empty() ? deletes : adds;
}

std::vector<world::Fact> DomainActions::initial_facts() const {
  std::vector<world::Fact> facts;
  facts.reserve(problem_->init.size());
  for (const htn::GroundAtom& atom : problem_->init) {
    facts.push_back(fact_of(vocabulary::variable_of(*domain_, *problem_, atom), 1.0));
  }
  return facts;
}

}  // namespace saphari::wm
