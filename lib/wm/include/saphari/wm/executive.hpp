#pragma once
/// The attentional executive (DESIGN §4): the working memory (WM) tree grown from the LTM and the plans, the
/// behaviours regulated by emphasis, contention for the robot, dispatch to the scripted world, on a virtual
/// clock. One trial is one call of run_trial(); everything it does goes to one Observer (the trace writer,
/// the tests), so the same scenario, parameters and seed give the same events.
///
///     wm::Scenario scenario = wm::load_scenario({.ltm = {"ltm.pl"}, .plans = {"red.plan", "blue.plan"},
///                                                .world = "world.toml"});
///     wm::TrialResult result = wm::run_trial(scenario, parameters, {.trial = 0, .seed = 1}, &observer);
///
/// The cycle, every `tick` of virtual time: the world steps; situation assessment writes WMV; the alive
/// process expands one node (depth first) from the LTM or, for a plan's task, from the plan's method; plan
/// guidance decays the waiting next steps' k_p every supervision period; the behaviours whose clock is due
/// sample their stimulus and release (and are scheduled again one period later), so a cycle costs the due
/// behaviours only; contention picks the most emphasised released candidate for the robot; a winner that held
/// `hold_cycles` cycles is dispatched; finished actions accomplish their nodes.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "saphari/dialogue/dialogue.hpp"
#include "saphari/htn/model.hpp"
#include "saphari/ltm/memory.hpp"
#include "saphari/ltm/term.hpp"
#include "saphari/plan/plan.hpp"
#include "saphari/pomdp/policy.hpp"
#include "saphari/trace/events.hpp"
#include "saphari/wm/domain_actions.hpp"
#include "saphari/wm/parameters.hpp"
#include "saphari/world/world.hpp"

namespace saphari::wm {

/// Receives every event of a trial, in order.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void event(const trace::Event& event) = 0;
  /// False to skip the high-volume events (activation, contention, wmv), which are then not even built.
  virtual bool wants_details() const { return true; }
};

/// One plan to execute: the plan and its name in plan steps ("red:1"), by default its file's stem.
struct PlanInput {
  std::string name;
  plan::Plan plan;
};

/// What wm-run reads once for a batch.
struct ScenarioFiles {
  std::vector<std::string> ltm;
  std::vector<std::string> plans;
  std::string world;
  std::vector<std::string> tasks;  ///< schema instances to achieve besides the plans, in the LTM's syntax
  /// The HDDL domain and problem the plans solve, optional: given, the plans must be theirs and the world may
  /// name only the problem's objects.
  std::string domain{};
  std::string problem{};
  /// A dialogue graph (lib/dialogue) and its policy (dialogue-solve), optional, both or neither: the executive
  /// then hears the world's [[observation]] turns, keeps a belief over the dialogue and allocates the task of
  /// every execute move the policy makes.
  std::string dialogue{};
  std::string policy{};
};

struct Scenario {
  std::shared_ptr<ltm::Memory> ltm;
  std::shared_ptr<const htn::Domain> domain;    ///< when ScenarioFiles::domain was given
  std::shared_ptr<const htn::Problem> problem;  ///< when ScenarioFiles::problem was given
  /// The domain's own actions as the world does them, with both a domain and a problem (domain_actions.hpp).
  std::shared_ptr<const DomainActions> actions;
  std::vector<PlanInput> plans;
  std::vector<ltm::Term> tasks;
  world::World world;                               ///< random positions not yet drawn
  std::shared_ptr<const dialogue::Model> dialogue;  ///< when ScenarioFiles::dialogue was given
  std::shared_ptr<const pomdp::Policy> policy;
  std::string policy_file;
  /// The world's observations grouped into turns (same time), each turn's observation index in the dialogue.
  std::vector<std::pair<double, std::size_t>> dialogue_turns;
};

/// Reads and cross-checks the files: every plan action must be a concrete behaviour (saphari/behaviour/table.hpp),
/// naming things the world has where the behaviour needs them, or, with a domain and a problem, an action of the
/// domain with objects of the problem for its arguments; every task must
/// have a schema; with a domain and a problem, each plan must name them in its header and every thing of the
/// world (location, object, slot, robot, human) must be an object of the problem. Throws core::InputError at
/// the file and line at fault, with a note at the other file. With a dialogue: the policy must be solved for it,
/// every intent's task must have a schema (or be a behaviour, or `stop`), and every world observation must name
/// a channel and value of the dialogue.
/// The LTM files load sandboxed unless `trust` says otherwise (ltm::Memory).
Scenario load_scenario(const ScenarioFiles& files, ltm::Trust trust = ltm::Trust::Sandboxed);

struct TrialSpec {
  std::uint64_t trial = 0;
  std::uint64_t seed = 0;  ///< the trial's own seed (wm-run: batch seed + trial)
};

struct TrialResult {
  std::string outcome;  ///< "achieved", "stuck", "time-limit", "failed"
  /// For a trial that did not achieve: the plan step it waited for and what held it ("plan step p1:3
  /// take(robot1,cup1,shelf): its releaser does not hold: free(robot1) (free(robot1) = 0)"); empty otherwise, or
  /// when no plan step was left.
  std::string waiting_for;
  double time = 0;
  std::uint64_t dispatches = 0;
  std::uint64_t cycles = 0;
  std::uint64_t activations = 0;  ///< behaviour samplings (clocks that fired)
  double path = 0;
  std::uint64_t decisions = 0;
  /// Wall-clock seconds spent in Prolog (LTM queries), in the world (motion planning and stepping) and in the
  /// rest of the executive, for the benchmark's split.
  double prolog_seconds = 0;
  double world_seconds = 0;
  double executive_seconds = 0;
  double planning_seconds = 0;  ///< wall seconds the replans took (part of executive_seconds)
};

/// Runs one trial. Throws core::InputError for LTM content that turns out bad while running (a malformed
/// releaser in a sub-schema, a Prolog exception in a schema's body).
TrialResult run_trial(const Scenario& scenario, const Parameters& parameters, const TrialSpec& spec,
                      Observer* observer);

/// The working-memory name of a situation-assessment fact or a behaviour's variable: subject.property(args)
/// in the LTM's syntax, as a releaser term prints (`'red-cube'.at(base)`, `hand.'red-cube'`).
std::string variable_name(const std::string& subject, const std::string& property,
                          const std::vector<std::string>& arguments = {});

}  // namespace saphari::wm
