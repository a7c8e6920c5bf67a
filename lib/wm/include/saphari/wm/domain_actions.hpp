#pragma once
/// A user's HDDL domain as the world performs it (issue 21): world::ActionModel built from the domain and its
/// problem, so that the robot and the scripted humans can do any primitive action of the domain, not a fixed
/// list. Preconditions are evaluated and effects spelled through the one mapping of saphari/vocabulary (an
/// atom's working-memory variable is the world's fact of the same name).
///
///     const world::DomainNames names = wm::domain_names(domain, problem);
///     world::World world = world::read_world_file("w.toml", &names);   // the script may pour
///     auto actions = std::make_shared<wm::DomainActions>(domain, problem, world);
///     world::Simulation sim(world, seed, settings, durations, 20000, actions);
///
/// A ground action's actor is its first HATP actor (the robot or a human of the world); its place is the
/// argument that is a location of the world, preferring the one its precondition or its effects put the actor
/// at (the actor must then stand there: `onto`); its duration is its `:duration` for these arguments. An
/// action whose name and arity are a behaviour of the table with a script motion (take, place, move, handover)
/// is done by a human by that motion, as the script's own take or place would.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "saphari/htn/expression.hpp"
#include "saphari/htn/model.hpp"
#include "saphari/world/actions.hpp"
#include "saphari/world/world.hpp"

namespace saphari::wm {

class DomainActions final : public world::ActionModel {
 public:
  /// Keeps the domain and problem alive; copies what it needs of the world (its names).
  DomainActions(std::shared_ptr<const htn::Domain> domain, std::shared_ptr<const htn::Problem> problem,
                const world::World& world);

  world::DomainAction resolve(const std::string& name, const std::vector<std::string>& arguments) const override;
  std::string refusal(const world::DomainAction& action, const world::FactTable& facts) const override;
  std::vector<world::Fact> effects(const world::DomainAction& action, const world::FactTable& facts) const override;
  std::vector<world::Fact> initial_facts() const override;

  /// The domain action of this name, if any.
  const htn::Action* find(const std::string& name) const;

  /// What shows that name(arguments) is done: its unconditional additions as facts (value 1), or, for an action
  /// that only deletes, its deletions (value 0). The executive's goal for a domain action the LTM gives none.
  /// Throws std::invalid_argument as resolve().
  std::vector<world::Fact> goal_facts(const std::string& name, const std::vector<std::string>& arguments) const;

 private:
  std::vector<htn::ObjectId> objects_of(const htn::Action& action, const std::vector<std::string>& arguments) const;
  bool holds(const htn::Formula& formula, std::vector<htn::ObjectId>& binding, const world::FactTable& facts,
             const std::vector<htn::Variable>& variables) const;
  std::string why_not(const htn::Formula& formula, std::vector<htn::ObjectId>& binding, const world::FactTable& facts,
                      const std::vector<htn::Variable>& variables) const;
  std::string text(const htn::Formula& formula, const std::vector<htn::ObjectId>& binding,
                   const std::vector<htn::Variable>& variables) const;
  bool atom_holds(const htn::Atom& atom, const std::vector<htn::ObjectId>& binding,
                  const world::FactTable& facts) const;

  std::shared_ptr<const htn::Domain> domain_;
  std::shared_ptr<const htn::Problem> problem_;
  htn::FunctionTable functions_;
  std::string robot_;
  std::vector<std::string> humans_, locations_, objects_;
};

/// Why name(arguments) is no ground action of the domain and problem, with the index of the argument at fault
/// when one is ("'cup9' (argument 2 of pour) is no object of problem p1 (did you mean 'cup1'?)"); empty when it
/// is one.
std::string check_domain_action(const htn::Domain& domain, const htn::Problem& problem, const std::string& name,
                                const std::vector<std::string>& arguments, std::optional<std::size_t>& argument);

/// What the world reader needs to read a script of the domain's actions and conditions on its facts.
world::DomainNames domain_names(std::shared_ptr<const htn::Domain> domain, std::shared_ptr<const htn::Problem> problem);

}  // namespace saphari::wm
