#include "saphari/htn/model.hpp"

namespace saphari::htn {
namespace {

template <typename Map>
auto find_in(const Map& index, std::string_view name) -> std::optional<typename Map::mapped_type> {
  auto found = index.find(std::string(name));
  if (found == index.end()) return std::nullopt;
  return found->second;
}

}  // namespace

std::optional<TypeId> Domain::find_type(std::string_view wanted) const { return find_in(type_index, wanted); }
std::optional<PredicateId> Domain::find_predicate(std::string_view wanted) const {
  return find_in(predicate_index, wanted);
}
std::optional<TaskId> Domain::find_task(std::string_view wanted) const { return find_in(task_index, wanted); }
std::optional<MethodId> Domain::find_method(std::string_view wanted) const { return find_in(method_index, wanted); }
std::optional<FunctionId> Domain::find_function(std::string_view wanted) const {
  return find_in(function_index, wanted);
}
std::optional<ObjectId> Problem::find_object(std::string_view wanted) const { return find_in(object_index, wanted); }

bool Domain::is_subtype(TypeId type, TypeId ancestor) const {
  if (type == ancestor || ancestor == 0) return true;
  // Hierarchies are shallow and acyclic (the reader checks); a walk up is cheaper than a closure table.
  for (TypeId parent : types[type].parents) {
    if (is_subtype(parent, ancestor)) return true;
  }
  return false;
}

const TaskNetwork& require_initial_network(const Problem& problem) {
  if (!problem.initial_network) {
    throw core::InputError(problem.location,
                           "the problem has no ':htn' section: hatp-plan needs an initial task network");
  }
  return *problem.initial_network;
}

bool has_type(const Domain& domain, const Problem& problem, ObjectId o, TypeId t) {
  for (TypeId declared : problem.objects[o].types) {
    if (domain.is_subtype(declared, t)) return true;
  }
  return false;
}

std::vector<ObjectId> objects_of_type(const Domain& domain, const Problem& problem, TypeId t) {
  std::vector<ObjectId> result;
  for (ObjectId o = 0; o < problem.objects.size(); ++o) {
    if (has_type(domain, problem, o, t)) result.push_back(o);
  }
  return result;
}

}  // namespace saphari::htn
