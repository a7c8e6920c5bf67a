#pragma once
/// A domain's own actions as the world performs them (issue 21): any primitive action of the user's HDDL
/// domain, by the robot or in a human's script, not a fixed list. The world stays free of HDDL: it asks an
/// ActionModel, which lib/wm builds from the domain and problem, what an action needs and does, in facts.
///
/// Performing a domain action: the actor goes to the action's place (the location it names, when it names one:
/// onto it when the action needs its actor there, within reach of it otherwise), works there for the action's
/// duration, and then, when its precondition holds in the facts of the moment, its effects become facts of
/// the world; otherwise it fails (the robot) or is `blocked` (a human). An effect that is geometry changes the
/// geometry: (holding A O) gives O to A, its deletion puts O down where A stands, (at O L) puts O down at L;
/// (at A L) of an agent changes nothing, since the actor walked there. Every other effect is a fact the world
/// keeps and situation assessment gives (Simulation::assess()), as are the problem's initial atoms that are
/// not geometry.
///
///     auto model = std::make_shared<wm::DomainActions>(domain, problem, world);   // lib/wm
///     world::Simulation sim(world, seed, settings, durations, 20000, model);
///     world::ActionId pour = sim.perform("pour", {"robot1", "cup1", "teabag", "counter"});

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "saphari/world/world.hpp"

namespace saphari::world {

/// One fact of situation assessment. Its working-memory name is built by lib/wm in the LTM's syntax:
/// subject and property joined by '.' when subject is not empty (`red-cube.present`, `hand.red-cube`,
/// `robot1.at(spot-red)`), else the property alone (`dist(robot1,human1)`); arguments go in parentheses after
/// the property. value is 1/0 for truths, metres for distances.
struct Fact {
  std::string subject;
  std::string property;
  std::vector<std::string> arguments;
  double value = 0;
  friend bool operator==(const Fact&, const Fact&) = default;
};

/// The facts of one moment, looked up by name: what a precondition or a conditional effect is evaluated on.
class FactTable {
 public:
  explicit FactTable(const std::vector<Fact>& facts);
  /// The fact's value, nullopt when the world gives no such fact.
  std::optional<double> value(const std::string& subject, const std::string& property,
                              const std::vector<std::string>& arguments) const;
  /// True when the fact is given and not 0.
  bool holds(const std::string& subject, const std::string& property, const std::vector<std::string>& arguments) const;

 private:
  std::unordered_map<std::string, double> values_;
};

/// The key FactTable files a fact under: `subject.property(a,b)`, names unquoted.
std::string fact_key(const std::string& subject, const std::string& property,
                     const std::vector<std::string>& arguments);

/// One ground domain action, ready to perform.
struct DomainAction {
  std::string name;
  std::vector<std::string> arguments;
  std::string actor;                 ///< who does it: the robot or a human of the world (its first actor)
  std::vector<std::string> actors;   ///< all who do it (a hand-over has two); `actor` first
  std::optional<std::string> place;  ///< the location of the world it is done at, if it names one
  bool onto = false;                 ///< the actor must stand at the place, not only within reach of it
  double duration = 0;               ///< s, >= 0
  /// A human does it by one of the script's own motions (a take walks towards the object, a hand-over waits for
  /// the robot), with these arguments, and its effects follow once that motion succeeds; none: as above.
  std::optional<HumanAction> motion;
  std::vector<std::string> motion_arguments;
};

class ActionModel {
 public:
  virtual ~ActionModel() = default;
  /// The action name(arguments); throws std::invalid_argument with the reason when the domain has no such
  /// action ("no action 'pur' in domain kitchen (did you mean 'pour'?)"), its arity differs, or an argument is
  /// no object of its parameter's type.
  virtual DomainAction resolve(const std::string& name, const std::vector<std::string>& arguments) const = 0;
  /// Why the action's precondition does not hold in `facts` ("(holding robot1 cup1) does not hold"); empty
  /// when it holds.
  virtual std::string refusal(const DomainAction& action, const FactTable& facts) const = 0;
  /// What the action does when done in `facts`: each fact it changes with its new value (1: added, 0: deleted),
  /// conditional and universal effects evaluated in `facts`; a fact both deleted and added is added.
  virtual std::vector<Fact> effects(const DomainAction& action, const FactTable& facts) const = 0;
  /// The problem's initial atoms as facts, in the problem's order.
  virtual std::vector<Fact> initial_facts() const = 0;
};

}  // namespace saphari::world
