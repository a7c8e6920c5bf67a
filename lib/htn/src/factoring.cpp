#include "saphari/htn/factoring.hpp"

#include <algorithm>
#include <string>

namespace saphari::htn {
namespace {

void mark_formula_variables(const Formula& formula, std::uint32_t parameter_count, std::vector<char>& marked) {
  auto mark = [&](const Term& t) {
    if (t.is_variable() && t.index < parameter_count) marked[t.index] = 1;
  };
  if (formula.kind == Formula::Kind::Atom) {
    for (const Term& t : formula.atom.arguments) mark(t);
  } else if (formula.kind == Formula::Kind::Equal) {
    mark(formula.left);
    mark(formula.right);
  }
  for (const Formula& child : formula.children) mark_formula_variables(child, parameter_count, marked);
}

Term remapped(const Term& t, const std::vector<VariableIndex>& new_index) {
  return t.is_variable() ? Term::variable(new_index[t.index]) : t;
}

void remap_formula(Formula& formula, const std::vector<VariableIndex>& new_index) {
  for (Term& t : formula.atom.arguments) t = remapped(t, new_index);
  formula.left = remapped(formula.left, new_index);
  formula.right = remapped(formula.right, new_index);
  for (VariableIndex& v : formula.bound) v = new_index[v];
  for (Formula& child : formula.children) remap_formula(child, new_index);
}

class Factoring {
 public:
  explicit Factoring(FactoredModel& model) : model_(model) {}

  // Factors the network in place: `anchored` marks the parameters that the task or the precondition name.
  // Returns whether anything changed.
  bool factor(TaskNetwork& network, std::vector<char> anchored, const std::string& owner,
              std::vector<Term>* task_arguments, Formula* precondition) {
    const std::uint32_t parameters = network.parameter_count;
    std::vector<std::uint32_t> subtasks_naming(parameters, 0);
    for (const Subtask& subtask : network.subtasks) {
      std::vector<char> named(parameters, 0);
      for (const Term& t : subtask.arguments) {
        if (t.is_variable() && t.index < parameters) named[t.index] = 1;
      }
      for (VariableIndex v = 0; v < parameters; ++v) subtasks_naming[v] += named[v];
    }
    for (VariableIndex v = 0; v < parameters; ++v) {
      if (subtasks_naming[v] > 1) anchored[v] = 1;
    }
    // Per subtask, the anchored parameters it names (shared) and its private ones (own).
    std::vector<std::vector<VariableIndex>> shared(network.subtasks.size());
    std::vector<std::vector<VariableIndex>> own(network.subtasks.size());
    std::size_t with_private = 0;
    for (std::size_t s = 0; s < network.subtasks.size(); ++s) {
      for (const Term& t : network.subtasks[s].arguments) {
        if (!t.is_variable() || t.index >= parameters) continue;
        std::vector<VariableIndex>& into = anchored[t.index] ? shared[s] : own[s];
        if (std::find(into.begin(), into.end(), t.index) == into.end()) into.push_back(t.index);
      }
      with_private += own[s].empty() ? 0 : 1;
    }
    const auto anchored_count = static_cast<std::size_t>(std::count(anchored.begin(), anchored.end(), 1));
    std::vector<char> removed(parameters, 0);
    bool changed = false;
    for (std::size_t s = 0; s < network.subtasks.size(); ++s) {
      Subtask& subtask = network.subtasks[s];
      if (own[s].empty()) continue;
      // The only subtask with private parameters, naming every anchored one: the instances are as many
      // either way, and the auxiliary would only add a step.
      if (with_private == 1 && shared[s].size() == anchored_count) continue;
      changed = true;
      TaskId auxiliary_task = add_auxiliary(network, subtask, shared[s], own[s], owner + "_" + std::to_string(s));
      subtask.task = auxiliary_task;
      subtask.arguments.clear();
      for (VariableIndex v : shared[s]) subtask.arguments.push_back(Term::variable(v));
      for (VariableIndex v : own[s]) removed[v] = 1;
    }
    if (!changed) return false;
    // The private parameters are gone from the network: renumber the rest, quantified variables included.
    std::vector<VariableIndex> new_index(network.variables.size(), none);
    std::vector<Variable> kept;
    for (VariableIndex v = 0; v < network.variables.size(); ++v) {
      if (v < parameters && removed[v]) continue;
      new_index[v] = static_cast<VariableIndex>(kept.size());
      kept.push_back(network.variables[v]);
    }
    network.parameter_count -= static_cast<std::uint32_t>(std::count(removed.begin(), removed.end(), 1));
    network.variables = std::move(kept);
    for (Subtask& subtask : network.subtasks) {
      for (Term& t : subtask.arguments) t = remapped(t, new_index);
    }
    remap_formula(network.constraints, new_index);
    if (task_arguments != nullptr) {
      for (Term& t : *task_arguments) t = remapped(t, new_index);
    }
    if (precondition != nullptr) remap_formula(*precondition, new_index);
    return true;
  }

 private:
  TaskId add_auxiliary(const TaskNetwork& network, const Subtask& subtask, const std::vector<VariableIndex>& shared,
                       const std::vector<VariableIndex>& own, const std::string& name) {
    Domain& domain = model_.domain;
    Task task;
    task.name = "__" + name;
    for (VariableIndex v : shared) task.parameter_types.push_back(network.variables[v].type);
    task.auxiliary = true;
    task.location = subtask.location;
    auto task_id = static_cast<TaskId>(domain.tasks.size());
    domain.tasks.push_back(std::move(task));

    Method method;
    method.name = "__" + name + "_bind";
    method.task = task_id;
    method.auxiliary = true;
    method.location = subtask.location;
    std::vector<VariableIndex> new_index(network.variables.size(), none);
    for (VariableIndex v : shared) {
      new_index[v] = static_cast<VariableIndex>(method.network.variables.size());
      method.network.variables.push_back(network.variables[v]);
      method.task_arguments.push_back(Term::variable(new_index[v]));
    }
    for (VariableIndex v : own) {
      new_index[v] = static_cast<VariableIndex>(method.network.variables.size());
      method.network.variables.push_back(network.variables[v]);
    }
    method.network.parameter_count = static_cast<std::uint32_t>(method.network.variables.size());
    Subtask inner = subtask;
    for (Term& t : inner.arguments) t = remapped(t, new_index);
    method.network.subtasks.push_back(std::move(inner));
    method.network.order = {0};
    domain.method_index.emplace(method.name, static_cast<MethodId>(domain.methods.size()));
    domain.task_index.emplace(domain.tasks[task_id].name, task_id);
    domain.methods.push_back(std::move(method));
    ++model_.auxiliary_methods;
    return task_id;
  }

  FactoredModel& model_;
};

}  // namespace

FactoredModel factor_private_parameters(const Domain& domain, const Problem& problem) {
  FactoredModel model{domain, problem, 0};
  Factoring factoring(model);
  // Only the original methods: an auxiliary method has no private parameter left to factor.
  const std::size_t original_methods = model.domain.methods.size();
  for (MethodId m = 0; m < original_methods; ++m) {
    // Copied out and back: adding auxiliaries grows the vector the method lives in.
    Method method = model.domain.methods[m];
    const std::uint32_t parameters = method.network.parameter_count;
    std::vector<char> anchored(parameters, 0);
    for (const Term& t : method.task_arguments) {
      if (t.is_variable() && t.index < parameters) anchored[t.index] = 1;
    }
    mark_formula_variables(method.precondition, parameters, anchored);
    mark_formula_variables(method.network.constraints, parameters, anchored);
    if (factoring.factor(method.network, std::move(anchored), method.name, &method.task_arguments,
                         &method.precondition)) {
      model.domain.methods[m] = std::move(method);
    }
  }
  if (model.problem.initial_network) {
    TaskNetwork& network = *model.problem.initial_network;
    std::vector<char> anchored(network.parameter_count, 0);
    mark_formula_variables(network.constraints, network.parameter_count, anchored);
    factoring.factor(network, std::move(anchored), "root", nullptr, nullptr);
  }
  return model;
}

}  // namespace saphari::htn
