#include "saphari/htn/expression.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "saphari/core/rng.hpp"

namespace saphari::htn {

std::size_t FunctionTable::KeyHash::operator()(const std::vector<std::uint32_t>& key) const noexcept {
  std::uint64_t h = key.size();
  for (std::uint32_t v : key) h = core::splitmix64(h ^ v);
  return static_cast<std::size_t>(h);
}

FunctionTable::FunctionTable(const Domain& domain, const Problem& problem) : domain_(domain), problem_(problem) {
  for (const FunctionValue& v : problem.function_values) {
    std::vector<std::uint32_t> key{v.function};
    key.insert(key.end(), v.arguments.begin(), v.arguments.end());
    values_[key] = v.value;
  }
}

std::optional<double> FunctionTable::value(FunctionId function, const std::vector<ObjectId>& arguments) const {
  std::vector<std::uint32_t> key{function};
  key.insert(key.end(), arguments.begin(), arguments.end());
  auto found = values_.find(key);
  if (found == values_.end()) return std::nullopt;
  return found->second;
}

double evaluate(const Expression& e, const std::vector<Variable>& variables, const std::vector<ObjectId>& binding,
                const FunctionTable& functions, const std::string& what) {
  switch (e.kind) {
    case Expression::Kind::Number: return e.number;
    case Expression::Kind::Function: {
      std::vector<ObjectId> arguments;
      for (const Term& t : e.arguments) arguments.push_back(t.is_variable() ? binding[t.index] : t.index);
      if (auto v = functions.value(e.function, arguments)) return *v;
      // The value is missing from the problem, not the term from the domain: the error is where it goes.
      const std::string& name = functions.domain().functions[e.function].name;
      std::string ground = "(" + name;
      std::string lifted = "(" + name;
      for (std::size_t i = 0; i < e.arguments.size(); ++i) {
        const Term& t = e.arguments[i];
        ground += " " + functions.problem().objects[arguments[i]].name;
        lifted += " " + (t.is_variable() ? variables[t.index].name : functions.problem().objects[t.index].name);
      }
      throw core::InputError(
          core::Diagnostic{functions.problem().init_location,
                           fmt::format("':init' gives no value for {}), which {} needs", ground, what),
                           {{e.location, fmt::format("the domain uses {}) here", lifted)}}});
    }
    case Expression::Kind::Add:
    case Expression::Kind::Multiply: {
      bool add = e.kind == Expression::Kind::Add;
      double result = add ? 0 : 1;
      for (const Expression& c : e.children) {
        double v = evaluate(c, variables, binding, functions, what);
        result = add ? result + v : result * v;
      }
      return result;
    }
    case Expression::Kind::Subtract: {
      double first = evaluate(e.children[0], variables, binding, functions, what);
      if (e.children.size() == 1) return -first;
      return first - evaluate(e.children[1], variables, binding, functions, what);
    }
    case Expression::Kind::Divide: {
      double numerator = evaluate(e.children[0], variables, binding, functions, what);
      double denominator = evaluate(e.children[1], variables, binding, functions, what);
      if (denominator == 0) throw core::InputError(e.location, fmt::format("{}: division by zero", what));
      return numerator / denominator;
    }
  }
  return 0;
}

namespace {

std::string instance_name(const FunctionTable& functions, const Action& action, const std::vector<ObjectId>& args) {
  std::string text = "(" + action.name;
  for (ObjectId o : args) text += " " + functions.problem().objects[o].name;
  return text + ")";
}

double non_negative(const FunctionTable& functions, const Action& action, const std::vector<ObjectId>& arguments,
                    const Expression& expression, const char* quantity) {
  std::string what = fmt::format("the {} of {}", quantity, instance_name(functions, action, arguments));
  double v = evaluate(expression, action.variables, arguments, functions, what);
  if (!(v >= 0) || !std::isfinite(v)) {
    throw core::InputError(expression.location, fmt::format("{} is {}: it must not be negative", what, v));
  }
  return v;
}

}  // namespace

double action_cost(const FunctionTable& functions, const Action& action, const std::vector<ObjectId>& arguments) {
  if (!action.cost) return functions.domain().action_costs ? 0 : 1;
  return non_negative(functions, action, arguments, *action.cost, "cost");
}

double action_duration(const FunctionTable& functions, const Action& action, const std::vector<ObjectId>& arguments) {
  if (!action.duration) return 1;
  return non_negative(functions, action, arguments, *action.duration, "duration");
}

namespace {

bool reads_functions(const Expression& e) {
  if (e.kind == Expression::Kind::Function) return true;
  return std::any_of(e.children.begin(), e.children.end(), reads_functions);
}

}  // namespace

bool reads_function_values(const Domain& domain) {
  return std::any_of(domain.actions.begin(), domain.actions.end(), [](const Action& a) {
    return (a.cost && reads_functions(*a.cost)) || (a.duration && reads_functions(*a.duration));
  });
}

std::vector<ObjectId> action_actors(const Action& action, const std::vector<ObjectId>& arguments) {
  std::vector<ObjectId> actors;
  for (VariableIndex v : action.actors) actors.push_back(arguments[v]);
  return actors;
}

std::vector<ObjectId> agents_of(const Domain& domain, const Problem& problem) {
  if (!domain.agent_type) return {};
  return objects_of_type(domain, problem, *domain.agent_type);
}

}  // namespace saphari::htn
