#include "saphari/vocabulary/vocabulary.hpp"

#include <fmt/format.h>

namespace saphari::vocabulary {

Rule rule_of(std::string_view predicate, std::size_t arity) {
  if (arity == 2 && predicate == "holding") return Rule::Holding;
  if (arity == 2 && predicate == "at") return Rule::At;
  return Rule::Plain;
}

Variable variable_of(std::string_view predicate, const std::vector<std::string>& arguments) {
  switch (rule_of(predicate, arguments.size())) {
    case Rule::Holding: return {arguments[1], arguments[0], {}};
    case Rule::At: return {arguments[0], "at", {arguments[1]}};
    case Rule::Plain: break;
  }
  return {"", std::string(predicate), arguments};
}

Variable variable_of(const htn::Domain& domain, const htn::Problem& problem, const htn::GroundAtom& atom) {
  std::vector<std::string> names;
  names.reserve(atom.arguments.size());
  for (htn::ObjectId o : atom.arguments) names.push_back(problem.objects[o].name);
  return variable_of(domain.predicates[atom.predicate].name, names);
}

std::optional<htn::GroundAtom> atom_of(const Variable& variable, const htn::Domain& domain,
                                       const htn::Problem& problem) {
  // The one predicate and argument order the variable's shape can spell.
  std::string predicate;
  std::vector<std::string> names;
  if (variable.subject.empty()) {
    predicate = variable.property;
    names = variable.arguments;
    if (rule_of(predicate, names.size()) != Rule::Plain) return std::nullopt;  // `at(x,l)` is no (at x l)
  } else if (variable.property == "at" && variable.arguments.size() == 1) {
    predicate = "at";
    names = {variable.subject, variable.arguments[0]};
  } else if (variable.arguments.empty()) {
    predicate = "holding";
    names = {variable.property, variable.subject};
  } else {
    return std::nullopt;
  }
  std::optional<htn::PredicateId> p = domain.find_predicate(predicate);
  if (!p || domain.predicates[*p].parameter_types.size() != names.size()) return std::nullopt;
  htn::GroundAtom atom{*p, {}};
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::optional<htn::ObjectId> o = problem.find_object(names[i]);
    if (!o || !htn::has_type(domain, problem, *o, domain.predicates[*p].parameter_types[i])) return std::nullopt;
    atom.arguments.push_back(*o);
  }
  return atom;
}

std::string plain_text(const Variable& variable) {
  std::string text = variable.subject.empty() ? variable.property : variable.subject + "." + variable.property;
  if (!variable.arguments.empty()) text += fmt::format("({})", fmt::join(variable.arguments, ","));
  return text;
}

}  // namespace saphari::vocabulary
