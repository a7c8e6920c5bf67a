#include "saphari/wm/executive.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <queue>
#include <set>

#include "arguments.hpp"
#include "candidate_heap.hpp"
#include "saphari/behaviour/table.hpp"
#include "saphari/core/budget.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/core/rng.hpp"
#include "saphari/dialogue/manager.hpp"
#include "saphari/hatp/planner.hpp"
#include "saphari/plan/streams.hpp"
#include "saphari/vocabulary/vocabulary.hpp"
#include "saphari/wm/oracle.hpp"
#include "saphari/wm/releaser.hpp"
#include "saphari/world/geometry.hpp"
#include "saphari/world/simulation.hpp"
#include "terms.hpp"

namespace saphari::wm {
using behaviour::BehaviourKind;
using behaviour::BehaviourSpec;
using behaviour::find_behaviour;

namespace {

ltm::Term fact_term(const std::string& subject, const std::string& property, std::vector<ltm::Term> arguments) {
  ltm::Term predicate = ltm::Term::compound(property, std::move(arguments));
  if (subject.empty()) return predicate;
  return ltm::Term::compound(".", {ltm::Term::atom(subject), std::move(predicate)});
}

// An argument of a fact is a name, or a fact about names (`glue-bottle.at(table)`, the argument of
// `human1.knows`), spelled as the world's conditions are.
ltm::Term argument_term(const std::string& text) {
  if (text.find_first_of(".(") == std::string::npos) return ltm::Term::atom(text);
  const world::Condition fact = world::parse_condition(text);
  std::vector<ltm::Term> arguments;
  for (const std::string& a : fact.arguments) arguments.push_back(argument_term(a));
  return fact_term(fact.subject, fact.property, std::move(arguments));
}

}  // namespace

std::string variable_name(const std::string& subject, const std::string& property,
                          const std::vector<std::string>& arguments) {
  std::vector<ltm::Term> args;
  for (const std::string& a : arguments) args.push_back(argument_term(a));
  return fact_term(subject, property, std::move(args)).to_text();
}

namespace {

using Clock = std::chrono::steady_clock;

double lambda_of(std::optional<double> a, const Parameters& p) {
  if (!a) return 1.0;
  double lambda = 0.1 + 0.9 * (*a - p.stimulus_min) / (p.stimulus_max - p.stimulus_min);
  return std::clamp(lambda, p.lambda_min, 1.0);
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// --- The executive of one trial --------------------------------------------------------------------------------

constexpr std::uint32_t none = 0xffffffffu;

struct Node {
  std::uint64_t id = 0;
  std::uint32_t parent = none;
  std::vector<std::uint32_t> children;
  ltm::Term instance;
  std::string text;
  double emphasis = 1;
  Releaser releaser;
  std::optional<Releaser> goal;
  bool concrete = false;
  bool counts = true;                  // its completion is needed for its parent's (reflexes such as avoid are not)
  std::uint32_t counted_children = 0;  // alive children that count
  bool watching = false;               // another agent's action, observed by its goal
  bool armed = false;                  // watched, not a plan step, and its releaser has held
  bool expanded = false;
  bool alive = true;
  double bonus_g = 0;
  double mu = 1;
  std::uint64_t mu_epoch = 0;  // mu is valid while it equals the executive's epoch
  std::uint32_t instance_index = none;
  const plan::Decomposition* decomposition = nullptr;  // the plan's refinement of this task
  int plan = -1;                                       // the plan whose subtree holds it
  int step = -1;                                       // the plan step it carries, if any
  double plan_bonus = 0;
  std::uint64_t release_stamp = 0;
  bool release_value = false;
};

struct Instance {
  std::string text;
  ltm::Term term;
  Resolved args;
  std::vector<std::uint32_t> nodes;
  double lambda = 1, mu = 1, e = 1, period = 1;
  std::optional<double> stimulus;
  bool released = false;
  bool in_contention = false;
  std::uint32_t best_node = none;
  std::uint64_t generation = 0;
  bool alive = true;
};

struct Due {
  double time;
  std::uint64_t order;
  std::uint32_t instance;
  std::uint64_t generation;
  bool operator>(const Due& o) const { return time != o.time ? time > o.time : order > o.order; }
};

struct PlanStep {
  const plan::Action* action = nullptr;
  std::uint32_t node = none;
  bool done = false;
  bool robot = true;                // in the robot's stream (a plan without streams is all the robot's)
  bool others_move = false;         // another agent's walk to a location (see its_turn)
  std::vector<std::size_t> before;  // the step just before it in each of its agents' streams
};

struct PlanState {
  const PlanInput* input = nullptr;
  bool retired = false;  // replaced by a replan: its nodes are gone, its steps no longer count
  bool announced_done = false;
  std::vector<PlanStep> steps;
  std::map<plan::StepId, std::size_t> step_of_action;
  std::map<plan::StepId, const plan::Decomposition*> decomposition_of;
  std::size_t next = 0;
};

// A dispatched behaviour.
struct Running {
  std::uint32_t instance = none;
  std::uint64_t node = 0;  // the id of the node it was dispatched for
  std::uint32_t node_index = none;
  world::ActionId action = 0;  // 0: timed or internal
  double ends_at = -1;         // timed actions
  int phase = 0;               // search: the location visited
  bool approaching = false;    // pick, place, give, receive: driving within reach first
  double since = 0;            // when it was dispatched
};

class Executive {
 public:
  Executive(const Scenario& scenario, const Parameters& parameters, const TrialSpec& spec, Observer* observer)
      : scenario_(scenario),
        p_(parameters),
        spec_(spec),
        observer_(observer),
        details_(observer != nullptr && observer->wants_details()),
        world_(placed_world(scenario.world, spec.seed)),
        sim_(world_, spec.seed,
             {parameters.at_tolerance, parameters.near_distance, parameters.reach, parameters.sensing_range},
             {parameters.clean_time, parameters.glue_time, parameters.attach_time, parameters.inform_time,
              parameters.point_time},
             static_cast<unsigned>(parameters.motion_iterations), scenario.actions),
        oracle_(world_, parameters.at_tolerance),
        wander_(core::RandomStreams(spec.seed).stream("wm.wander")) {}

  TrialResult run() {
    Clock::time_point started = Clock::now();
    emit(trace::TrialBegin{0, spec_.trial, spec_.seed});
    emit_placements();
    assess();
    allocate_root();
    start_dialogue();
    std::uint64_t supervision_every =
        std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(p_.supervision_period / p_.tick)));
    double idle = 0;
    while (true) {
      ++cycle_;
      now_ = static_cast<double>(cycle_) * p_.tick;
      step_world();
      assess();
      hear_dialogue();
      alive_process();
      observe_others();
      if (cycle_ % supervision_every == 0) decay_plan_bonuses();
      sample_due();
      contend();
      poll_running();
      // With a dialogue the trial lasts until its last turn was heard and what it asked for is done.
      if (root_done() && dialogue_over()) {
        result_.outcome = "achieved";
        break;
      }
      bool idle_now = !running_ && contention_.empty() && !has_unexpanded() && watched_.empty() && dialogue_over();
      idle = idle_now ? idle + p_.tick : 0;
      // The plan is invalidated when a step of it failed, or when nothing has moved it on for stuck_time
      // (a step that can no longer be released, another agent who does not do their part): replan.
      // Driving or working is progress; waiting (a hand-over the other does not take) is not.
      if (running_ && !instances_[running_->instance].args.spec->interruptible) last_progress_ = now_;
      bool plan_stalled = now_ - last_progress_ >= p_.stuck_time - 1e-9 || idle >= p_.stuck_time - 1e-9;
      if (plans_left() && (plan_failed_ || plan_stalled)) {
        if (!replan(plan_failed_ ? "a plan step failed" : "the plan made no progress")) break;
        idle = 0;
        continue;
      }
      if (idle >= p_.stuck_time) {
        result_.outcome = "stuck";
        break;
      }
      if (now_ >= p_.time_limit) {
        result_.outcome = "time-limit";
        break;
      }
    }
    if (result_.outcome != "achieved") result_.waiting_for = waiting_for();
    result_.time = now_;
    result_.cycles = cycle_;
    result_.path = sim_.distance_driven();
    emit(trace::TrialEnd{now_, spec_.trial, result_.outcome, result_.dispatches, sim_.distance_driven(), cycle_});
    result_.executive_seconds = seconds_since(started) - result_.prolog_seconds - result_.world_seconds;
    return result_;
  }

 private:
  static world::World placed_world(world::World world, std::uint64_t seed) {
    world::place_randomly(world, seed);
    return world;
  }

  template <typename E>
  void emit(E&& event) {
    if (observer_ != nullptr) observer_->event(trace::Event(std::forward<E>(event)));
  }

  void emit_placements() {
    for (const world::Location& l : world_.locations) {
      emit(trace::Placement{0, l.name, "location", l.position.x, l.position.y});
    }
    for (const world::Object& o : world_.objects)
      emit(trace::Placement{0, o.name, "object", o.position.x, o.position.y});
    emit(trace::Placement{0, world_.robot.name, "robot", world_.robot.start.x, world_.robot.start.y});
    for (const world::Human& h : world_.humans) emit(trace::Placement{0, h.name, "human", h.position.x, h.position.y});
  }

  // --- the world and situation assessment ---

  void step_world() {
    Clock::time_point start = Clock::now();
    std::vector<world::HumanEvent> events = sim_.step(p_.tick);
    result_.world_seconds += seconds_since(start);
    for (world::HumanEvent& e : events) emit(trace::WorldEvent{now_, e.human, e.what, std::move(e.arguments)});
  }

  void assess() {
    Clock::time_point start = Clock::now();
    std::vector<world::Fact> facts = sim_.assess();
    result_.world_seconds += seconds_since(start);
    if (fact_ids_.size() < facts.size()) fact_ids_.resize(facts.size());
    bool reshaped = facts.size() != assessed_count_;
    for (std::size_t i = 0; i < facts.size(); ++i) {
      auto& [cached, id] = fact_ids_[i];
      const world::Fact& f = facts[i];
      if (!assessed(f)) continue;
      if (cached.property != f.property || cached.subject != f.subject || cached.arguments != f.arguments) {
        cached = f;
        id = wmv_.intern(variable_name(f.subject, f.property, f.arguments));
        reshaped = true;
      }
      bool changed = wmv_.set(id, f.value);
      if (changed) ++wmv_version_;
      if (changed && details_ && f.property != "dist") emit(trace::WmvChange{now_, wmv_.name(id), f.value});
    }
    if (reshaped) forget_unassessed(facts);
  }

  // Without perspective taking the executive assumes the humans know what it knows: their beliefs stay out.
  bool assessed(const world::Fact& f) const {
    return p_.beliefs != 0 || (f.property != "knows" && f.property != "diverges");
  }

  // A fact situation assessment no longer gives (the distance to an object out of sight) is no longer known:
  // its variable becomes unknown, not stuck at its last value. Only when the facts' list changed shape.
  void forget_unassessed(const std::vector<world::Fact>& facts) {
    std::vector<VariableId> now;
    for (std::size_t i = 0; i < facts.size(); ++i) {
      if (assessed(facts[i])) now.push_back(fact_ids_[i].second);
    }
    std::sort(now.begin(), now.end());
    for (VariableId id : assessed_) {
      if (!std::binary_search(now.begin(), now.end(), id)) {
        wmv_.erase(id);
        ++wmv_version_;
      }
    }
    assessed_ = std::move(now);
    assessed_count_ = facts.size();
  }

  void write_variable(const std::string& name, double value) {
    VariableId id = wmv_.intern(name);
    const bool changed = wmv_.set(id, value);
    if (changed) ++wmv_version_;
    if (changed && details_) emit(trace::WmvChange{now_, name, value});
  }

  // --- the WM tree ---

  template <typename F>
  auto timed_prolog(F&& query) {
    Clock::time_point start = Clock::now();
    auto result = query();
    result_.prolog_seconds += seconds_since(start);
    return result;
  }

  std::uint32_t new_node(std::uint32_t parent, ltm::Term instance, double emphasis, Releaser releaser, int plan) {
    Node n;
    n.id = next_id_++;
    n.parent = parent;
    n.instance = std::move(instance);
    n.text = n.instance.to_text();
    n.emphasis = emphasis;
    n.releaser = std::move(releaser);
    n.releaser.bind(wmv_);
    n.plan = plan;
    n.mu = parent == none ? emphasis : nodes_[parent].mu * emphasis;
    core::SourceLocation goal_clause;
    std::optional<std::vector<ltm::Term>> goal =
        timed_prolog([&] { return scenario_.ltm->goal(n.instance, goal_clause); });
    if (!goal) goal = domain_goal(n.instance);
    if (goal && !goal->empty()) {
      n.goal = Releaser::from_terms(*goal, goal_clause, "the goal of " + n.text);
      n.goal->bind(wmv_);
    }
    std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(std::move(n));
    if (parent != none) nodes_[parent].children.push_back(index);
    return index;
  }

  // The goal of a domain action that the LTM gives none: its effects, as working-memory variables (the world
  // writes them when the action is done, by whoever does it).
  std::optional<std::vector<ltm::Term>> domain_goal(const ltm::Term& instance) const {
    const std::size_t arity = instance.kind == ltm::Term::Kind::Compound ? instance.args.size() : 0;
    if (!is_domain_action(instance.name, arity) || !is_ground(instance)) return std::nullopt;
    std::vector<world::Fact> facts;
    try {
      facts = scenario_.actions->goal_facts(instance.name, argument_names(instance));
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
    std::vector<ltm::Term> goal;
    for (const world::Fact& f : facts) {
      std::vector<ltm::Term> arguments;
      for (const std::string& a : f.arguments) arguments.push_back(argument_term(a));
      ltm::Term term = fact_term(f.subject, f.property, std::move(arguments));
      goal.push_back(f.value != 0 ? std::move(term) : ltm::Term::compound("-", {std::move(term)}));
    }
    return goal;
  }

  void emit_node(const std::string& op, std::uint32_t index, const std::string& detail) {
    if (observer_ == nullptr) return;
    const Node& n = nodes_[index];
    emit(trace::NodeEvent{now_, op, n.id, n.parent == none ? 0 : nodes_[n.parent].id, n.text,
                          n.concrete ? "concrete" : "abstract", n.emphasis, n.releaser.text(), detail});
  }

  // A plan's steps, their streams and decompositions, as the supervisor follows them.
  void add_plan(const PlanInput& input) {
    PlanState state;
    state.input = &input;
    const plan::Plan& plan = input.plan;
    for (const plan::Action& a : plan.actions) {
      state.step_of_action[a.id] = state.steps.size();
      bool robot = a.actors.empty() || std::find(a.actors.begin(), a.actors.end(), world_.robot.name) != a.actors.end();
      const BehaviourSpec* spec = find_behaviour(a.name, a.arguments.size());
      const bool others_move = !robot && spec != nullptr && spec->kind == BehaviourKind::Go;
      state.steps.push_back({&a, none, false, robot, others_move, {}});
    }
    for (const plan::Decomposition& d : plan.decompositions) state.decomposition_of[d.id] = &d;
    if (plan.streams.empty()) {
      for (std::size_t k = 1; k < state.steps.size(); ++k) state.steps[k].before.push_back(k - 1);
    }
    for (const plan::Stream& stream : plan.streams) {
      for (std::size_t k = 1; k < stream.actions.size(); ++k) {
        state.steps[state.step_of_action.at(stream.actions[k])].before.push_back(
            state.step_of_action.at(stream.actions[k - 1]));
      }
    }
    plans_.push_back(std::move(state));
    plan_roots_.emplace_back();
  }

  // Allocates plan p's root tasks under the WM's root.
  void allocate_plan(std::size_t p) {
    const plan::Plan& plan = plans_[p].input->plan;
    emit(trace::Supervision{now_, "goal",
                            fmt::format("plan {} ({} steps)", plans_[p].input->name, plans_[p].steps.size())});
    for (plan::StepId id : plan.root) {
      plan_roots_[p].push_back(allocate_plan_task(root_, id, static_cast<int>(p), 1, Releaser()));
    }
    // The actions no task refines into are the communication that planning with beliefs inserts (HATP's inform
    // and point): plan steps of their own under the root, ordered by their agents' streams like the others.
    std::set<plan::StepId> refined(plan.root.begin(), plan.root.end());
    for (const plan::Decomposition& d : plan.decompositions) refined.insert(d.subtasks.begin(), d.subtasks.end());
    for (const plan::Action& a : plan.actions) {
      if (refined.count(a.id) == 0) {
        plan_roots_[p].push_back(allocate_plan_task(root_, a.id, static_cast<int>(p), 1, Releaser()));
      }
    }
  }

  void allocate_root() {
    root_ = new_node(none, ltm::Term::atom("alive"), 1, Releaser(), -1);
    nodes_[root_].expanded = true;
    emit_node("allocated", root_, "");
    for (const PlanInput& input : scenario_.plans) add_plan(input);
    for (std::size_t p = 0; p < plans_.size(); ++p) allocate_plan(p);
    for (const ltm::Term& task : scenario_.tasks) {
      std::uint32_t n = new_node(root_, task, 1, Releaser(), -1);
      emit(trace::Supervision{now_, "goal", nodes_[n].text});
      attach(n, "");
    }
    queue_children_depth_first(root_);
    // The supervisor allocates the tasks and plans whole before the clock starts (the seed's section 3: the
    // plans are "already loaded in the WM and ready for the execution"); the alive process then expands
    // what later cycles add, one node per cycle.
    while (has_unexpanded()) alive_process();
    for (std::size_t p = 0; p < plans_.size(); ++p) advance_plan(p);
  }

  // The dialogue manager (lib/dialogue): its first move before the clock starts, then one turn per time the
  // world's observations give; an execute move's task is allocated under the root like a --task, and `stop`
  // removes what the dialogue allocated and is not done yet.
  void start_dialogue() {
    if (!scenario_.dialogue) return;
    dialogue_.emplace(*scenario_.dialogue, *scenario_.policy, scenario_.policy_file);
    act(dialogue_->start());
  }

  void hear_dialogue() {
    if (!dialogue_) return;
    while (next_turn_ < scenario_.dialogue_turns.size() && scenario_.dialogue_turns[next_turn_].first <= now_ + 1e-9) {
      act(dialogue_->hear(scenario_.dialogue_turns[next_turn_].second));
      ++next_turn_;
    }
  }

  bool dialogue_over() const { return !dialogue_ || next_turn_ >= scenario_.dialogue_turns.size(); }

  void act(const std::vector<dialogue::Turn>& turns) {
    for (const dialogue::Turn& turn : turns) {
      emit(trace::DialogueMove{now_, turn.heard, turn.belief, turn.probability, turn.move,
                               turn.task ? turn.task->to_text() : "", turn.surprise});
      if (!turn.task) continue;
      if (turn.task->is_stop()) {
        for (std::uint32_t n : dialogue_nodes_)
          if (nodes_[n].alive) remove(n, "stopped by the dialogue");
        dialogue_nodes_.clear();
        continue;
      }
      const std::uint32_t n = new_node(root_, ltm::parse_term(turn.task->to_text(), "dialogue"), 1, Releaser(), -1);
      emit(trace::Supervision{now_, "goal", nodes_[n].text});
      dialogue_nodes_.push_back(n);
      attach(n, "");
    }
  }

  bool plans_left() const {
    for (const PlanState& state : plans_) {
      if (state.retired) continue;
      for (const PlanStep& step : state.steps) {
        if (!step.done) return true;
      }
    }
    return false;
  }

  // --- plan-level repair ---

  // The planner's state now: the LTM's holds/1 over what the executive tells it (wmv/1: every true
  // working-memory variable; object/2: the problem's objects and their types; init/1: the problem's initial
  // atoms, for what does not change), plus the atoms of the predicates no action changes.
  // Tells the LTM what its rules read (schema bodies, holds/1, believes/2): wmv/1, every true working-memory
  // variable; and, with a problem, object/2, the problem's objects with their types and supertypes, and init/1,
  // its initial atoms. Only when the variables changed since the LTM was last told.
  void tell_ltm() {
    if (told_version_ == wmv_version_) return;
    told_version_ = wmv_version_;
    std::vector<ltm::Term> wmv;
    for (VariableId id = 0; id < wmv_.count(); ++id) {
      if (!wmv_.truth(id)) continue;
      try {
        wmv.push_back(ltm::Term::compound("wmv", {ltm::parse_term(wmv_.name(id))}));
      } catch (const core::InputError&) {
        // A behaviour's variable the LTM's syntax cannot read back is no fact the LTM can use.
      }
    }
    Clock::time_point started = Clock::now();
    scenario_.ltm->set_facts("wmv", 1, wmv);
    if (!told_problem_ && scenario_.domain && scenario_.problem) {
      told_problem_ = true;
      const htn::Domain& domain = *scenario_.domain;
      const htn::Problem& problem = *scenario_.problem;
      std::vector<ltm::Term> objects;
      for (const htn::Object& o : problem.objects) {
        std::vector<htn::TypeId> types = o.types;
        for (std::size_t k = 0; k < types.size(); ++k) {
          for (htn::TypeId parent : domain.types[types[k]].parents) {
            if (std::find(types.begin(), types.end(), parent) == types.end()) types.push_back(parent);
          }
        }
        for (htn::TypeId t : types) {
          objects.push_back(
              ltm::Term::compound("object", {ltm::Term::atom(o.name), ltm::Term::atom(domain.types[t].name)}));
        }
      }
      std::vector<ltm::Term> init;
      for (const htn::GroundAtom& a : problem.init) init.push_back(ltm::Term::compound("init", {atom_term(a)}));
      scenario_.ltm->set_facts("object", 2, objects);
      scenario_.ltm->set_facts("init", 1, init);
    }
    result_.prolog_seconds += seconds_since(started);
  }

  ltm::Term atom_term(const htn::GroundAtom& a) const {
    std::vector<std::string> args;
    for (htn::ObjectId o : a.arguments) args.push_back(scenario_.problem->objects[o].name);
    return action_term(scenario_.domain->predicates[a.predicate].name, args);
  }

  bool ltm_defines(const char* name, int arity) const {
    const ltm::Term defined = ltm::Term::compound(
        "current_predicate", {ltm::Term::compound("/", {ltm::Term::atom(name), ltm::Term::integer_term(arity)})});
    return !scenario_.ltm->find_all(defined).empty();
  }

  // The planner's state now: the LTM's holds/1 over what tell_ltm() told it, or, for an LTM without holds/1,
  // every working-memory variable that spells an atom of the domain (saphari/vocabulary); plus the atoms of
  // the predicates no action changes, from the problem.
  std::vector<htn::GroundAtom> current_state() {
    const htn::Domain& domain = *scenario_.domain;
    const htn::Problem& problem = *scenario_.problem;
    told_version_ = wmv_version_ - 1;  // a replan reads the state of now, whatever was told before
    tell_ltm();
    std::vector<htn::GroundAtom> held;
    Clock::time_point started = Clock::now();
    if (ltm_defines("holds", 1)) {
      for (const ltm::Term& h : scenario_.ltm->find_all(ltm::Term::compound("holds", {ltm::Term::variable("X")}))) {
        held.push_back(ground_atom(h.args[0], "holds/1"));
      }
    } else {
      for (VariableId id = 0; id < wmv_.count(); ++id) {
        if (!wmv_.truth(id)) continue;
        std::optional<vocabulary::Variable> v = variable_parts(wmv_.name(id));
        if (!v) continue;
        if (std::optional<htn::GroundAtom> a = vocabulary::atom_of(*v, domain, problem)) held.push_back(*a);
      }
    }
    result_.prolog_seconds += seconds_since(started);
    std::vector<bool> changed(domain.predicates.size(), false);
    for (const htn::Action& action : domain.actions) {
      for (const htn::Effect& e : action.effects) changed[e.atom.predicate] = true;
    }
    std::vector<htn::GroundAtom> state;
    for (const htn::GroundAtom& a : problem.init) {
      if (!changed[a.predicate]) state.push_back(a);
    }
    for (const htn::GroundAtom& ground : held) {
      if (std::find(state.begin(), state.end(), ground) == state.end()) state.push_back(ground);
    }
    return state;
  }

  // A variable's name read back into its parts (`'cup-1'.at(counter)` -> cup-1, at, [counter]); nullopt for a
  // name of another shape (a behaviour's own variable).
  static std::optional<vocabulary::Variable> variable_parts(const std::string& name) {
    ltm::Term term;
    try {
      term = ltm::parse_term(name);
    } catch (const core::InputError&) {
      return std::nullopt;
    }
    vocabulary::Variable v;
    const ltm::Term* fact = &term;
    if (term.kind == ltm::Term::Kind::Compound && term.name == "." && term.args.size() == 2) {
      if (term.args[0].kind == ltm::Term::Kind::Compound) return std::nullopt;
      v.subject = atom_text(term.args[0]);
      fact = &term.args[1];
    }
    v.property = fact->name;
    for (const ltm::Term& a : fact->args) {
      if (a.kind == ltm::Term::Kind::Compound) return std::nullopt;
      v.arguments.push_back(atom_text(a));
    }
    return v;
  }

  // What a replan took the agents to believe where it differs from the truth, for the trace:
  // "; with the beliefs human1 does not know (at glue-bottle shelf)"; empty when it planned on the truth.
  std::string believed_text(const htn::Problem& problem) const {
    std::string text;
    for (const htn::BeliefState& state : problem.beliefs) {
      for (const htn::BeliefLiteral& literal : state.literals) {
        std::string atom = "(" + scenario_.domain->predicates[literal.atom.predicate].name;
        for (htn::ObjectId o : literal.atom.arguments) atom += " " + problem.objects[o].name;
        atom += ")";
        const char* how = literal.value == htn::BeliefLiteral::Value::True    ? "believes"
                          : literal.value == htn::BeliefLiteral::Value::False ? "believes not"
                                                                              : "does not know";
        text += fmt::format("{} {} {} {}", text.empty() ? "; with the beliefs" : ",", problem.objects[state.agent].name,
                            how, atom);
      }
    }
    return text;
  }

  // A term of the LTM as an atom of the domain and problem; `source` names the LTM predicate that gave it.
  htn::GroundAtom ground_atom(const ltm::Term& atom, std::string_view source) const {
    const htn::Domain& domain = *scenario_.domain;
    const htn::Problem& problem = *scenario_.problem;
    std::optional<htn::PredicateId> predicate = domain.find_predicate(atom.name);
    htn::GroundAtom ground;
    bool ok = predicate.has_value() && (atom.kind == ltm::Term::Kind::Atom || atom.kind == ltm::Term::Kind::Compound);
    if (ok) {
      ground.predicate = *predicate;
      for (const ltm::Term& arg : atom.args) {
        std::optional<htn::ObjectId> o = problem.find_object(atom_text(arg));
        if (!o) ok = false;
        if (o) ground.arguments.push_back(*o);
      }
      ok = ok && ground.arguments.size() == domain.predicates[*predicate].parameter_types.size();
    }
    if (!ok) {
      throw core::InputError({}, fmt::format("{} of the LTM gave {}, which is no atom of domain {} and problem {}",
                                             source, atom.to_text(), domain.name, problem.name));
    }
    return ground;
  }

  // The humans' beliefs now, as the problem's belief states: the LTM's believes(Agent, Literal) over what
  // current_state() told it, a literal being an atom, not(Atom) or unknown(Atom). An LTM without believes/2
  // says nothing of beliefs: the replan then takes every agent to know the truth.
  std::vector<htn::BeliefState> current_beliefs() {
    const htn::Problem& problem = *scenario_.problem;
    Clock::time_point started = Clock::now();
    std::vector<ltm::Term> said;
    if (ltm_defines("believes", 2)) {
      said = scenario_.ltm->find_all(
          ltm::Term::compound("believes", {ltm::Term::variable("A"), ltm::Term::variable("L")}));
    }
    result_.prolog_seconds += seconds_since(started);
    std::vector<htn::BeliefState> beliefs;
    for (const ltm::Term& b : said) {
      const std::string agent = atom_text(b.args[0]);
      std::optional<htn::ObjectId> who = problem.find_object(agent);
      const htn::Domain& domain = *scenario_.domain;
      if (!who || !domain.agent_type || !htn::has_type(domain, problem, *who, *domain.agent_type)) {
        throw core::InputError({}, fmt::format("believes/2 of the LTM gave {}, whose first argument is no agent of "
                                               "problem {}",
                                               b.to_text(), problem.name));
      }
      const ltm::Term& literal = b.args[1];
      htn::BeliefLiteral l;
      const bool wrapped = literal.kind == ltm::Term::Kind::Compound && literal.args.size() == 1 &&
                           (literal.name == "not" || literal.name == "unknown");
      l.value = !wrapped                ? htn::BeliefLiteral::Value::True
                : literal.name == "not" ? htn::BeliefLiteral::Value::False
                                        : htn::BeliefLiteral::Value::Unknown;
      l.atom = ground_atom(wrapped ? literal.args[0] : literal, "believes/2");
      auto state = std::find_if(beliefs.begin(), beliefs.end(), [&](const auto& s) { return s.agent == *who; });
      if (state == beliefs.end()) state = beliefs.insert(beliefs.end(), htn::BeliefState{*who, {}, {}});
      // The first literal about an atom wins: a rule set that says two things of one fact says the first.
      bool said_already = std::any_of(state->literals.begin(), state->literals.end(),
                                      [&](const htn::BeliefLiteral& k) { return k.atom == l.atom; });
      if (!said_already) state->literals.push_back(std::move(l));
    }
    return beliefs;
  }

  // Replaces the plans by a new one from the current state. Returns false when the trial ends instead: no
  // domain and problem to replan with, the LTM cannot say the state, the replans used up, or no plan exists.
  bool replan(const std::string& why) {
    plan_failed_ = false;
    last_progress_ = now_;
    auto give_up = [&](const std::string& outcome, const std::string& detail) {
      emit(trace::Supervision{now_, "plan-repair", fmt::format("{}: {}", why, detail)});
      result_.outcome = outcome;
      return false;
    };
    if (!scenario_.domain || !scenario_.problem) {
      return give_up("stuck", "no replanning without the domain and the problem (--domain, --problem)");
    }
    if (replans_ >= static_cast<int>(p_.max_replans)) {
      return give_up("failed", fmt::format("{} replans already, the limit", replans_));
    }
    ++replans_;
    htn::Problem problem = *scenario_.problem;
    problem.init = current_state();
    problem.beliefs = p_.beliefs != 0 ? current_beliefs() : std::vector<htn::BeliefState>{};
    hatp::PlannerOptions options;
    options.beliefs = p_.beliefs != 0;
    options.max_nodes = static_cast<std::uint64_t>(p_.replan_nodes);
    options.timeout_seconds = p_.replan_timeout;
    options.seed = spec_.seed;
    Clock::time_point started = Clock::now();
    hatp::PlanningResult planned = hatp::plan(*scenario_.domain, problem, options);
    result_.planning_seconds += seconds_since(started);  // wall time stays out of the trace: it is no input
    if (planned.status != hatp::PlanningStatus::Solved) {
      std::string limit;  // which parameter to raise
      if (planned.node_limit) {
        limit = fmt::format(" (--set replan_nodes={:g})", p_.replan_nodes);
      } else if (planned.stop_reason == core::StopReason::Timeout) {
        limit = fmt::format(" (--set replan_timeout={:g})", p_.replan_timeout);
      }
      return give_up("failed", "no plan from the current state: " + planned.explanation + limit);
    }
    plan::annotate_streams(*scenario_.domain, problem, *planned.plan);
    auto input = std::make_unique<PlanInput>();
    input->name = fmt::format("replan{}", replans_);
    input->plan = std::move(*planned.plan);
    // The old plans leave the WM: their subtrees go, their steps stop counting.
    std::size_t old_steps = 0;
    for (std::size_t p = 0; p < plans_.size(); ++p) {
      if (plans_[p].retired) continue;
      for (const PlanStep& step : plans_[p].steps) old_steps += step.done ? 0 : 1;
      for (std::uint32_t n : plan_roots_[p]) remove(n, "replaced");
      plans_[p].retired = true;
    }
    emit(trace::Supervision{
        now_, "plan-repair",
        fmt::format("{}: replan {} of at most {}: {} steps instead of the {} left{}", why, replans_,
                    static_cast<int>(p_.max_replans), input->plan.actions.size(), old_steps, believed_text(problem))});
    replanned_.push_back(std::move(input));
    add_plan(*replanned_.back());
    allocate_plan(plans_.size() - 1);
    while (has_unexpanded()) alive_process();
    advance_plan(plans_.size() - 1);
    return true;
  }

  // A plan's task or action (by id) as a child of `parent`.
  std::uint32_t allocate_plan_task(std::uint32_t parent, plan::StepId id, int plan, double emphasis, Releaser releaser,
                                   std::optional<ltm::Term> ltm_instance = std::nullopt) {
    PlanState& state = plans_[plan];
    ltm::Term instance;
    const plan::Decomposition* decomposition = nullptr;
    int step = -1;
    if (auto d = state.decomposition_of.find(id); d != state.decomposition_of.end()) {
      decomposition = d->second;
      instance = action_term(decomposition->task, decomposition->arguments);
    } else {
      std::size_t s = state.step_of_action.at(id);
      const plan::Action& a = *state.steps[s].action;
      instance = action_term(a.name, a.arguments);
      step = static_cast<int>(s);
    }
    if (ltm_instance) instance = *ltm_instance;
    std::uint32_t n = new_node(parent, instance, emphasis, std::move(releaser), plan);
    nodes_[n].decomposition = decomposition;
    nodes_[n].step = step;
    if (step >= 0) state.steps[step].node = n;
    attach(n, step >= 0 ? fmt::format("{}:{}", state.input->name, step + 1) : "");
    if (step >= 0) advance_plan(static_cast<std::size_t>(plan));
    return n;
  }

  // Makes a new node concrete (with its behaviour instance) or queues it for expansion.
  void attach(std::uint32_t n, const std::string& detail) {
    Node& node = nodes_[n];
    // A task the plan refined is abstract even when a behaviour has its name (the plan's search(A,O) is
    // going and looking; the behaviour search/2 is what attention may do instead).
    const std::size_t arity = node.instance.kind == ltm::Term::Kind::Compound ? node.instance.args.size() : 0;
    const BehaviourSpec* spec = node.decomposition != nullptr ? nullptr : behaviour_of(node.instance.name, arity);
    if (spec != nullptr) {
      node.concrete = true;
      node.expanded = true;
      node.counts = spec->competes;
    }
    if (node.counts && node.parent != none) ++nodes_[node.parent].counted_children;
    if (spec != nullptr) {
      emit_node("allocated", n, detail);
      Resolved args;
      std::optional<std::string> why = spec->kind == BehaviourKind::Act
                                           ? resolve_domain_action(*spec, nodes_[n].instance, args)
                                           : resolve_arguments(*spec, nodes_[n].instance, world_, args);
      if (why) {
        remove(n, "failed: " + *why);
        return;
      }
      if (!args.robot_does_it) {
        if (nodes_[n].step < 0 && nodes_[n].plan >= 0 && !nodes_[n].goal) {
          remove(n, "another agent's option");  // what the human might do instead: nothing to watch
          return;
        }
        watch(n);
        return;
      }
      // What the robot may do beside a plan's steps (search, place) is an option, not a part of the task:
      // the task is done without it.
      if (nodes_[n].plan >= 0 && nodes_[n].step < 0 && nodes_[n].counts) {
        nodes_[n].counts = false;
        if (nodes_[n].parent != none) --nodes_[nodes_[n].parent].counted_children;
      }
      bind_instance(n, args);
      return;
    }
    emit_node("allocated", n, detail);
    unexpanded_.push_back(n);
  }

  // The behaviour an instance runs: the table's, else, for an action of the scenario's domain, the domain action.
  const BehaviourSpec* behaviour_of(const std::string& name, std::size_t arity) const {
    if (const BehaviourSpec* spec = find_behaviour(name, arity)) return spec;
    return is_domain_action(name, arity) ? &behaviour::domain_action_behaviour() : nullptr;
  }

  bool is_domain_action(const std::string& name, std::size_t arity) const {
    const htn::Action* action = scenario_.actions ? scenario_.actions->find(name) : nullptr;
    return action != nullptr && action->parameter_count == arity;
  }

  static std::vector<std::string> argument_names(const ltm::Term& instance) {
    std::vector<std::string> names;
    for (const ltm::Term& a : instance.args) names.push_back(atom_text(a));
    return names;
  }

  // A domain action's instance resolved by the world's model: who does it, where. The reason when it is none.
  std::optional<std::string> resolve_domain_action(const BehaviourSpec& spec, const ltm::Term& instance,
                                                   Resolved& out) const {
    for (const ltm::Term& a : instance.args) {
      if (a.kind == ltm::Term::Kind::Variable) return std::string("an argument is unbound");
    }
    world::DomainAction action;
    try {
      action = scenario_.actions->resolve(instance.name, argument_names(instance));
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    out.spec = &spec;
    out.kind = BehaviourKind::Act;
    out.agent = action.actor;
    out.robot_does_it = std::find(action.actors.begin(), action.actors.end(), world_.robot.name) != action.actors.end();
    out.location = action.place.value_or("");
    out.onto = action.onto;
    return std::nullopt;
  }

  void bind_instance(std::uint32_t n, const Resolved& args) {
    const std::string& text = nodes_[n].text;
    auto [it, inserted] = instance_of_.try_emplace(text, static_cast<std::uint32_t>(instances_.size()));
    if (inserted || !instances_[it->second].alive) {
      Instance inst;
      inst.text = text;
      inst.term = nodes_[n].instance;
      inst.args = args;
      it->second = static_cast<std::uint32_t>(instances_.size());
      instances_.push_back(std::move(inst));
    }
    std::uint32_t i = it->second;
    instances_[i].nodes.push_back(n);
    nodes_[n].instance_index = i;
    sample_now(i);
  }

  // Another agent's action: nothing to run, its goal to observe through situation assessment.
  void watch(std::uint32_t n) {
    if (!nodes_[n].goal) {
      // At the plan's line for that action when the plan was read from a file.
      core::SourceLocation where;
      const Node& node = nodes_[n];
      if (node.plan >= 0 && node.step >= 0 && plans_[node.plan].steps[node.step].action != nullptr) {
        where = plans_[node.plan].steps[node.step].action->location;
      }
      throw core::InputError(where, fmt::format("{} is an action of another agent and has no goal/2 in "
                                                "the LTM: wm-run cannot observe when it is done",
                                                nodes_[n].text));
    }
    watched_.push_back(n);
    nodes_[n].watching = true;
    emit(trace::Supervision{now_, "monitor", fmt::format("{} node {}", nodes_[n].text, nodes_[n].id)});
  }

  // Supervision watches the other agents' actions every cycle: one observed done is accomplished.
  void observe_others() {
    for (std::size_t k = 0; k < watched_.size();) {
      std::uint32_t n = watched_[k];
      if (!nodes_[n].alive) {
        watched_[k] = watched_.back();
        watched_.pop_back();
        continue;
      }
      // A watched action that is no plan step (the human taking what the robot put down) is observed only
      // once its releaser has held: its goal coming true otherwise is another action's doing (the hand-over).
      if (nodes_[n].step < 0 && !nodes_[n].armed && nodes_[n].releaser.holds(wmv_)) nodes_[n].armed = true;
      if ((nodes_[n].step >= 0 || nodes_[n].armed) && its_turn(nodes_[n]) && nodes_[n].goal->holds(wmv_)) {
        last_progress_ = now_;
        if (nodes_[n].step >= 0) implied_moves(n);
        emit(trace::Supervision{now_, "observed",
                                fmt::format("{} node {}{}", nodes_[n].text, nodes_[n].id,
                                            nodes_[n].step >= 0 ? " " + plan_step_of(n) : "")});
        accomplish(n);
        continue;  // accomplish() removed it: the alive check above drops it
      }
      ++k;
    }
  }

  bool has_unexpanded() {
    while (!unexpanded_.empty() && !nodes_[unexpanded_.back()].alive) unexpanded_.pop_back();
    return !unexpanded_.empty();
  }

  // One expansion per cycle, depth first: the last node queued is a child of the latest expansion.
  void alive_process() {
    if (!has_unexpanded()) return;
    std::uint32_t n = unexpanded_.back();
    unexpanded_.pop_back();
    expand(n);
  }

  void expand(std::uint32_t n) {
    Node& node = nodes_[n];
    node.expanded = true;
    // A task the plan refines into steps is not done by its goal holding now: the plan, made from now, undoes
    // it first (puts the bracket it holds down to fetch the glue, then takes the bracket again).
    const bool planned_steps = node.decomposition != nullptr && !node.decomposition->subtasks.empty();
    if (node.goal && !planned_steps && node.goal->holds(wmv_)) {
      accomplish(n);
      return;
    }
    if (nodes_[n].decomposition != nullptr) {
      // The plan chose a method: the LTM's method/3 clauses of that name, when it has them; else every
      // alternative, matched by the plan's subtasks.
      const std::string& method = nodes_[n].decomposition->method;
      std::vector<std::vector<ltm::SubSchema>> alternatives =
          timed_prolog([&] { return scenario_.ltm->method_schemata(method, nodes_[n].instance); });
      if (alternatives.empty()) {
        tell_ltm();
        alternatives = timed_prolog([&] { return scenario_.ltm->schemata(nodes_[n].instance); });
      }
      expand_by_plan(n, alternatives);
      return;
    }
    tell_ltm();
    std::vector<std::vector<ltm::SubSchema>> alternatives =
        timed_prolog([&] { return scenario_.ltm->schemata(nodes_[n].instance); });
    if (alternatives.empty()) {
      remove(n, "no-definition");
      return;
    }
    // Without a plan, the first alternative that has something to do (a task's "already done" method is empty)
    // and that the task's own arguments bind whole: an alternative that leaves variables for a plan to bind
    // (who goes where) cannot run without one. Failing that, the first with something to do, whose unbound
    // releaser is then reported.
    std::size_t chosen = 0;
    while (chosen + 1 < alternatives.size() && alternatives[chosen].empty()) ++chosen;
    for (std::size_t alt = chosen; alt < alternatives.size(); ++alt) {
      if (!alternatives[alt].empty() && is_ground(alternatives[alt])) {
        chosen = alt;
        break;
      }
    }
    emit_node("expanded", n, fmt::format("alternative {}", chosen + 1));
    if (alternatives[chosen].empty()) {
      accomplish(n, false);
      return;
    }
    std::vector<std::uint32_t> abstract_children;
    for (const ltm::SubSchema& sub : alternatives[chosen]) {
      std::uint32_t child = new_node(n, sub.schema, sub.emphasis, releaser_of(sub, {}, n), nodes_[n].plan);
      attach(child, "");
    }
    queue_children_depth_first(n);
  }

  static bool is_ground(const ltm::Term& term) {
    if (term.kind == ltm::Term::Kind::Variable) return false;
    for (const ltm::Term& arg : term.args)
      if (!is_ground(arg)) return false;
    return true;
  }

  static bool is_ground(const std::vector<ltm::SubSchema>& alternative) {
    for (const ltm::SubSchema& sub : alternative) {
      if (!is_ground(sub.schema)) return false;
      for (const ltm::Term& literal : sub.releaser)
        if (!is_ground(literal)) return false;
    }
    return true;
  }

  Releaser releaser_of(const ltm::SubSchema& sub, const Bindings& bindings, std::uint32_t parent) {
    std::vector<ltm::Term> terms;
    for (const ltm::Term& t : sub.releaser) terms.push_back(substitute(t, bindings));
    return Releaser::from_terms(terms, sub.location, "the schema of " + nodes_[parent].text);
  }

  // The plan chose a method: its subtasks are matched, in order, to the sub-schemata of the LTM alternative
  // they unify with; the alternative's other sub-schemata (reflexes such as avoid) come along.
  void expand_by_plan(std::uint32_t n, const std::vector<std::vector<ltm::SubSchema>>& alternatives) {
    const plan::Decomposition& d = *nodes_[n].decomposition;
    PlanState& state = plans_[nodes_[n].plan];
    std::vector<ltm::Term> subtasks;
    for (plan::StepId id : d.subtasks) {
      if (auto dd = state.decomposition_of.find(id); dd != state.decomposition_of.end()) {
        subtasks.push_back(action_term(dd->second->task, dd->second->arguments));
      } else {
        const plan::Action& a = *state.steps[state.step_of_action.at(id)].action;
        subtasks.push_back(action_term(a.name, a.arguments));
      }
    }
    for (std::size_t alt = 0; alt < alternatives.size(); ++alt) {
      const std::vector<ltm::SubSchema>& subs = alternatives[alt];
      Bindings bindings;
      std::vector<int> matched(subs.size(), -1);
      std::size_t from = 0;
      bool ok = true;
      for (std::size_t k = 0; k < subtasks.size() && ok; ++k) {
        ok = false;
        for (std::size_t j = from; j < subs.size(); ++j) {
          Bindings trial = bindings;
          if (unify(subs[j].schema, subtasks[k], trial)) {
            bindings = std::move(trial);
            matched[j] = static_cast<int>(k);
            from = j + 1;
            ok = true;
            break;
          }
        }
      }
      if (!ok || (subtasks.empty() && !subs.empty())) continue;
      emit_node("expanded", n, fmt::format("alternative {} (plan method {})", alt + 1, d.method));
      if (subs.empty()) {
        accomplish(n, false);
        return;
      }
      for (std::size_t j = 0; j < subs.size(); ++j) {
        Releaser releaser = releaser_of(subs[j], bindings, n);
        ltm::Term instance = substitute(subs[j].schema, bindings);
        if (matched[j] >= 0) {
          allocate_plan_task(n, d.subtasks[matched[j]], nodes_[n].plan, subs[j].emphasis, std::move(releaser),
                             instance);
        } else {
          std::uint32_t child = new_node(n, instance, subs[j].emphasis, std::move(releaser), nodes_[n].plan);
          attach(child, "");
        }
      }
      queue_children_depth_first(n);
      return;
    }
    // No LTM schema matches the plan's method: the plan's subtasks, as they are, always released.
    emit_node("expanded", n, fmt::format("plan method {} (no LTM schema matches it)", d.method));
    if (d.subtasks.empty()) {
      accomplish(n, false);
      return;
    }
    for (plan::StepId id : d.subtasks) allocate_plan_task(n, id, nodes_[n].plan, 1, Releaser());
    queue_children_depth_first(n);
  }

  // attach() queued the abstract children in order; the stack must pop the first one first.
  void queue_children_depth_first(std::uint32_t n) {
    std::size_t count = 0;
    for (std::uint32_t c : nodes_[n].children) {
      if (nodes_[c].alive && !nodes_[c].concrete && !nodes_[c].expanded) ++count;
    }
    if (count > 1) std::reverse(unexpanded_.end() - static_cast<std::ptrdiff_t>(count), unexpanded_.end());
  }

  // --- release, accomplishment and removal ---

  bool released(std::uint32_t n) {
    Node& node = nodes_[n];
    if (!node.alive) return false;
    if (node.release_stamp == cycle_ + 1) return node.release_value;
    bool value = node.releaser.holds(wmv_) && !(node.goal && node.goal->holds(wmv_)) && links_done(node) &&
                 (p_.plan_sequence == 0 || robots_turn(node)) && extra_in_turn(n) &&
                 (node.parent == none || released(node.parent));
    node.release_stamp = cycle_ + 1;
    node.release_value = value;
    return value;
  }

  // A plan step whose effect holds counts as done only when its agents' earlier steps are: the robot standing at
  // the table at the start has not yet made the plan's later move back to the table.
  // Another agent's walk is a means the executive cannot see to the metre: a human walks towards what it
  // takes or works on, not onto the location the plan names. So a human's move the plan has before a step does
  // not hold that step back; it is done when the step is (implied_moves).
  bool its_turn(const Node& node) const {
    if (node.step < 0) return true;
    return earlier_done(plans_[node.plan], static_cast<std::size_t>(node.step));
  }

  bool earlier_done(const PlanState& state, std::size_t step) const {
    for (std::size_t k : state.steps[step].before) {
      if (state.steps[k].done) continue;
      if (!state.steps[k].others_move || !earlier_done(state, k)) return false;
    }
    return true;
  }

  // Accomplishes the other agents' moves not yet observed that the plan has before `step`, which is observed:
  // the agent walked its own way.
  void implied_moves(std::uint32_t n) {
    PlanState& state = plans_[nodes_[n].plan];
    std::vector<std::size_t> pending{static_cast<std::size_t>(nodes_[n].step)};
    std::vector<std::size_t> moves;
    while (!pending.empty()) {
      std::size_t s = pending.back();
      pending.pop_back();
      for (std::size_t k : state.steps[s].before) {
        if (state.steps[k].done || !state.steps[k].others_move) continue;
        if (std::find(moves.begin(), moves.end(), k) == moves.end()) moves.push_back(k);
        pending.push_back(k);
      }
    }
    std::sort(moves.begin(), moves.end());
    for (std::size_t k : moves) {
      std::uint32_t m = state.steps[k].node;
      if (m == none || !nodes_[m].alive) {
        state.steps[k].done = true;
        continue;
      }
      emit(trace::Supervision{
          now_, "observed",
          fmt::format("{} node {} {}, implied by {}", nodes_[m].text, nodes_[m].id, plan_step_of(m), nodes_[n].text)});
      accomplish(m);
    }
  }

  // A behaviour that is no plan step but belongs to a plan's task (place beside the hand-over, search beside
  // the take) competes only while that task is under way: one of its plan steps not done and in its turn.
  bool extra_in_turn(std::uint32_t n) const {
    const Node& node = nodes_[n];
    if (!node.concrete || node.step >= 0 || node.plan < 0 || node.parent == none) return true;
    return has_step_in_turn(node.parent);
  }

  bool has_step_in_turn(std::uint32_t n) const {
    for (std::uint32_t c : nodes_[n].children) {
      const Node& child = nodes_[c];
      if (!child.alive) continue;
      if (child.step >= 0 && !plans_[child.plan].steps[child.step].done && its_turn(child)) return true;
      if (!child.concrete && has_step_in_turn(c)) return true;
    }
    return false;
  }

  // For release, only the robot's own earlier steps count: a joint step (the hand-over) is the robot's to
  // begin, and its behaviour waits for the other (receive waits for the human to give).
  bool robots_turn(const Node& node) const {
    if (node.step < 0) return true;
    const PlanState& state = plans_[node.plan];
    for (std::size_t k : state.steps[node.step].before) {
      if (state.steps[k].robot && !state.steps[k].done) return false;
    }
    return true;
  }

  // A plan step waits for the other agents' steps it is linked to (the plan's cross-stream links, after=).
  bool links_done(const Node& node) const {
    if (node.step < 0) return true;
    const PlanState& state = plans_[node.plan];
    for (plan::StepId id : state.steps[node.step].action->after) {
      auto found = state.step_of_action.find(id);
      if (found != state.step_of_action.end() && !state.steps[found->second].done) return false;
    }
    return true;
  }

  void remove(std::uint32_t n, const std::string& reason) {
    Node& node = nodes_[n];
    if (!node.alive) return;
    bool accomplished = reason == "accomplished" || reason == "parent-accomplished";
    node.alive = false;  // first: its children's removal must not find it alive and accomplish it again
    for (std::uint32_t c : nodes_[n].children) {
      if (nodes_[c].alive) remove(c, accomplished ? "parent-accomplished" : "parent-removed");
    }
    if (node.counts && node.parent != none) --nodes_[node.parent].counted_children;
    // The behaviour running for it ends before the node goes: done when its task was achieved meanwhile (the
    // human took what the robot held out), interrupted otherwise.
    if (node.instance_index != none) {
      Instance& inst = instances_[node.instance_index];
      inst.nodes.erase(std::remove(inst.nodes.begin(), inst.nodes.end(), n), inst.nodes.end());
      if (inst.nodes.empty()) retire(node.instance_index, accomplished);
    }
    emit_node("removed", n, reason);
    if (node.step >= 0) {
      PlanState& state = plans_[node.plan];
      if (accomplished) state.steps[node.step].done = true;
      state.steps[node.step].node = none;
      advance_plan(static_cast<std::size_t>(node.plan));
    }
    std::uint32_t parent = node.parent;
    if (parent != none && nodes_[parent].alive && parent != root_) check_parent(parent);
  }

  void retire(std::uint32_t i, bool accomplished) {
    Instance& inst = instances_[i];
    inst.alive = false;
    leave_contention(i);
    if (running_ && running_->instance == i) {
      if (running_->action != 0) sim_.cancel(running_->action);
      emit(trace::Completion{now_, inst.text, running_->node, accomplished ? "done" : "interrupted",
                             accomplished ? "its task was achieved" : "its nodes left the WM"});
      running_.reset();
      after_resource_freed();
    }
  }

  // A task whose counted children are all gone is accomplished; so is one whose goal holds.
  void check_parent(std::uint32_t n) {
    Node& node = nodes_[n];
    if (!node.expanded) return;
    if (node.goal && node.goal->holds(wmv_)) {
      accomplish(n);
      return;
    }
    if (node.counted_children == 0) accomplish(n);
  }

  // `progress`: something was done for it. A task found done already (its method is empty, as for a hand
  // already free) earns its parent no goal bonus: it would pull the parent's behaviours for nothing.
  void accomplish(std::uint32_t n, bool progress = true) {
    std::uint32_t parent = nodes_[n].parent;
    if (progress && parent != none && parent != root_ && nodes_[parent].alive && p_.k_g > 0) {
      nodes_[parent].bonus_g += p_.k_g;
      emit_node("goal-bonus", parent, fmt::format("{}", nodes_[parent].bonus_g));
      refresh_mu(parent);
    }
    remove(n, "accomplished");
  }

  // A top-down change reaches the behaviours below at their next activation: mu is computed when sampled
  // (memoised until the next change), so a goal bonus on a task with 10,000 behaviours costs nothing now.
  void refresh_mu(std::uint32_t) { ++mu_epoch_; }

  double mu_of(std::uint32_t n) {
    Node& node = nodes_[n];
    if (node.mu_epoch == mu_epoch_) return node.mu;
    double parent_mu = node.parent == none ? 1.0 : mu_of(node.parent);
    node.mu = parent_mu * node.emphasis + node.bonus_g;
    node.mu_epoch = mu_epoch_;
    return node.mu;
  }

  bool root_done() const { return nodes_[root_].counted_children == 0; }

  // --- what a trial that did not achieve waited for ---

  // The false literals of a releaser or goal, with their values: "free(robot1) = 0, cup1.at(shelf) unknown".
  std::string false_literals(const Releaser& releaser) const {
    std::vector<std::string> out;
    for (const Literal& l : releaser.literals()) {
      if (l.holds(wmv_)) continue;
      const std::optional<double> value = wmv_.get(l.variable);
      out.push_back(fmt::format("{} ({})", l.text(),
                                value ? fmt::format("{} = {:g}", l.variable, *value) : l.variable + " unknown"));
    }
    return fmt::format("{}", fmt::join(out, ", "));
  }

  // The plan step a trial that ends without achieving waited for, and what held it: for `wm-run` to say without
  // -v. Empty when no plan step is left.
  std::string waiting_for() {
    for (std::size_t p = 0; p < plans_.size(); ++p) {
      const PlanState& state = plans_[p];
      if (state.retired) continue;
      for (std::size_t k = 0; k < state.steps.size(); ++k) {
        const PlanStep& step = state.steps[k];
        if (step.done) continue;
        const plan::Action& a = *step.action;
        const std::string name =
            fmt::format("plan step {}:{} {}", state.input->name, k + 1, action_term(a.name, a.arguments).to_text());
        if (step.node == none || !nodes_[step.node].alive) return name + ", which is not in the working memory";
        const Node& node = nodes_[step.node];
        if (!its_turn(node)) continue;  // an earlier step holds it: that one is named first
        for (plan::StepId id : a.after) {
          auto found = state.step_of_action.find(id);
          if (found == state.step_of_action.end() || state.steps[found->second].done) continue;
          const plan::Action& before = *state.steps[found->second].action;
          return fmt::format("{}: its link waits for step {}:{} {}", name, state.input->name, found->second + 1,
                             action_term(before.name, before.arguments).to_text());
        }
        if (node.watching) {
          return fmt::format("{}: another agent's, watched until its goal holds: {}", name,
                             node.goal ? false_literals(*node.goal) : std::string("it has no goal"));
        }
        if (!node.releaser.holds(wmv_)) {
          return fmt::format("{}: its releaser does not hold: {}", name, false_literals(node.releaser));
        }
        for (std::uint32_t up = node.parent; up != none; up = nodes_[up].parent) {
          if (!nodes_[up].releaser.holds(wmv_)) {
            return fmt::format("{}: the releaser of its task {} does not hold: {}", name, nodes_[up].text,
                               false_literals(nodes_[up].releaser));
          }
        }
        if (running_ && node.instance_index == running_->instance) {
          const Resolved& run = instances_[running_->instance].args;
          const bool with_other = run.kind == BehaviourKind::Give || run.kind == BehaviourKind::Receive;
          return fmt::format("{}: dispatched at {:.2f} s, still running{}", name, running_->since,
                             with_other ? fmt::format(" (a hand-over waits for {} to take part)", run.human) : "");
        }
        return name + ": released, it never held the robot for " + fmt::format("{:g}", p_.hold_cycles) + " cycles";
      }
    }
    return "";
  }

  // --- plan guidance ---

  void advance_plan(std::size_t p) {
    PlanState& state = plans_[p];
    std::size_t next = 0;  // the robot's next step: the humans' steps are watched, not guided
    while (next < state.steps.size() && (state.steps[next].done || !state.steps[next].robot)) ++next;
    bool changed = next != state.next;
    state.next = next;
    if (changed && p_.plan_order != 1) {
      for (const PlanStep& step : state.steps) {
        if (step.node != none && nodes_[step.node].alive && nodes_[step.node].instance_index != none) {
          sample_now(nodes_[step.node].instance_index);
        }
      }
    }
    // Done when every step is, the other agents' too: a plan whose steps are all the human's is not done when
    // it is allocated.
    if (!state.announced_done &&
        std::all_of(state.steps.begin(), state.steps.end(), [](const PlanStep& step) { return step.done; })) {
      state.announced_done = true;
      emit(trace::Supervision{now_, "plan-done", state.input->name});
    }
    if (next >= state.steps.size()) return;
    std::uint32_t n = state.steps[next].node;
    if (n == none || !nodes_[n].alive || nodes_[n].plan_bonus > 0 || (!changed && granted_[p] == n)) return;
    nodes_[n].plan_bonus = p_.k_p;
    granted_[p] = n;
    emit(trace::Supervision{now_, "plan-step",
                            fmt::format("{}:{} node {} gains k_p", state.input->name, next + 1, nodes_[n].id)});
    if (nodes_[n].instance_index != none) sample_now(nodes_[n].instance_index);
  }

  // A waiting plan step loses its pull only while it could have been taken: not while the robot is committed
  // to an action nothing may interrupt. A taken step that can be interrupted (receive, waiting for the human)
  // fades too, so that an idle partner lets another behaviour win.
  void decay_plan_bonuses() {
    if (running_ && !instances_[running_->instance].args.spec->interruptible) {
      for (std::size_t p = 0; p < plans_.size(); ++p) advance_plan(p);
      return;
    }
    double loss = p_.plan_decay * p_.supervision_period;
    for (std::size_t p = 0; p < plans_.size(); ++p) {
      PlanState& state = plans_[p];
      for (std::size_t s = 0; s < state.steps.size(); ++s) {
        std::uint32_t n = state.steps[s].node;
        if (n == none || nodes_[n].plan_bonus <= 0) continue;
        nodes_[n].plan_bonus = std::max(0.0, nodes_[n].plan_bonus - loss);
        if (nodes_[n].instance_index != none) sample_now(nodes_[n].instance_index);
      }
    }
    // A step that became next before its node existed gets its k_p once the node is allocated.
    for (std::size_t p = 0; p < plans_.size(); ++p) advance_plan(p);
  }

  // --- the behaviours' clocks ---

  void sample_now(std::uint32_t i) { schedule(i, now_); }

  void schedule(std::uint32_t i, double at) {
    Instance& inst = instances_[i];
    ++inst.generation;
    due_.push(Due{at, order_++, i, inst.generation});
  }

  void sample_due() {
    while (!due_.empty() && due_.top().time <= now_ + 1e-9) {
      Due d = due_.top();
      due_.pop();
      Instance& inst = instances_[d.instance];
      if (!inst.alive || d.generation != inst.generation) continue;
      sample(d.instance);
    }
  }

  void sample(std::uint32_t i) {
    ++result_.activations;
    // Goals first: a node whose goal holds is accomplished without acting.
    bool acting = running_ && running_->instance == i;  // its own completion will accomplish it
    if (!acting) {
      std::size_t k = 0;
      while (k < instances_[i].nodes.size()) {
        std::uint32_t n = instances_[i].nodes[k];
        if (nodes_[n].goal && its_turn(nodes_[n]) && nodes_[n].goal->holds(wmv_)) {
          accomplish(n);  // removes n from the instance's nodes
          if (!instances_[i].alive) return;
          continue;
        }
        ++k;
      }
    }
    Instance& inst = instances_[i];
    if (!inst.alive) return;
    double best_mu = 0;
    std::uint32_t best_node = none;
    for (std::uint32_t n : inst.nodes) {
      if (!released(n)) continue;
      double mu = (mu_of(n) + nodes_[n].plan_bonus) * plan_order_factor(n);
      if (best_node == none || mu > best_mu) {
        best_mu = mu;
        best_node = n;
      }
    }
    inst.released = best_node != none;
    inst.best_node = best_node;
    inst.mu = best_node != none ? best_mu : 1.0;
    inst.stimulus = stimulus_of(inst);
    inst.lambda = lambda_of(inst.stimulus, p_);
    inst.e = inst.mu / inst.lambda;
    inst.period = std::clamp(inst.lambda / inst.mu, p_.period_min, p_.period_max);
    if (inst.released && inst.args.spec->competes && inst.args.robot_does_it) {
      enter_contention(i);
    } else {
      leave_contention(i);
    }
    if (details_) {
      emit(trace::Activation{now_, inst.text, best_node == none ? 0 : nodes_[best_node].id, inst.lambda, inst.mu,
                             inst.e, inst.period, inst.released, inst.stimulus});
    }
    schedule(i, now_ + inst.period);
  }

  // Plan-order emphasis: a plan step k steps behind its plan's next step has its mu times plan_order^k.
  double plan_order_factor(std::uint32_t n) const {
    const Node& node = nodes_[n];
    if (node.step < 0 || p_.plan_order == 1) return 1;
    const PlanState& state = plans_[node.plan];
    int behind = 0;
    for (std::size_t s = state.next; s < static_cast<std::size_t>(node.step); ++s)
      behind += state.steps[s].done || !state.steps[s].robot ? 0 : 1;
    return std::pow(p_.plan_order, behind);
  }

  std::optional<double> stimulus_of(const Instance& inst) const {
    if (inst.args.spec->stimulus.empty()) return std::nullopt;
    world::Point robot = sim_.robot_position();
    std::optional<world::Point> target;
    switch (inst.args.kind) {
      case BehaviourKind::Give:
      case BehaviourKind::Receive:
      case BehaviourKind::Inform:
        if (!inst.args.human.empty()) target = sim_.human_position(inst.args.human);
        break;
      case BehaviourKind::GotoXY:
        if (inst.args.numbers.size() == 2) target = world::Point{inst.args.numbers[0], inst.args.numbers[1]};
        break;
      default:
        if (!inst.args.location.empty()) {
          target = sim_.location_position(inst.args.location);
        } else if (!inst.args.object.empty()) {
          target = sim_.object_position(inst.args.object);
        }
    }
    if (!target) return std::nullopt;
    return world::distance(robot, *target);
  }

  // --- contention for the robot ---

  void enter_contention(std::uint32_t i) {
    contention_.put(i, instances_[i].e);
    instances_[i].in_contention = true;
  }

  void leave_contention(std::uint32_t i) {
    if (!instances_[i].in_contention) return;
    contention_.remove(i);
    instances_[i].in_contention = false;
  }

  void contend() {
    // The most emphasised released candidate wins; an exact tie goes to the behaviour instantiated first (the
    // set orders by -e, then by instance). DESIGN's "a tie gives no winner" would stop the robot for good
    // whenever two plans hold the same move: equal stimuli never stop being equal.
    std::uint32_t winner = contention_.top();
    if (winner != winner_) {
      winner_ = winner;
      held_ = winner == none ? 0 : 1;
      emit_contention();
    } else if (winner != none) {
      ++held_;
    }
    if (winner == none || held_ < static_cast<int>(p_.hold_cycles)) return;
    if (running_) {
      if (running_->instance == winner) return;
      if (!instances_[running_->instance].args.spec->interruptible) return;
      interrupt("another behaviour won: " + instances_[winner].text);
    }
    dispatch(winner);
  }

  void emit_contention() {
    if (!details_) return;
    trace::Contention c{now_, "robot.action", {}, winner_ == none ? "" : instances_[winner_].text, held_};
    for (std::uint32_t i : contention_.ordered()) {
      const Instance& inst = instances_[i];
      c.candidates.push_back(
          {inst.text, inst.best_node == none ? 0 : nodes_[inst.best_node].id, inst.e, inst.released, inst.lambda < 1});
    }
    emit(std::move(c));
  }

  void interrupt(const std::string& why) {
    Instance& inst = instances_[running_->instance];
    if (running_->action != 0) sim_.cancel(running_->action);
    emit(trace::Completion{now_, inst.text, running_->node, "interrupted", why});
    running_.reset();
  }

  // Action substitution: a behaviour that is no plan step takes the robot while a released plan step of the
  // same task is pending (place instead of the hand-over). When it is done, so is the step it stands for; the task's
  // other parts (the human now taking the object) are watched as before.
  // Either way, an option of a plan's task taking the robot is action-level repair by attention: the task is
  // done another way than the plan's, without replanning.
  void note_substitution(std::uint32_t node) {
    if (nodes_[node].step >= 0 || nodes_[node].parent == none || nodes_[node].plan < 0) return;
    if (!substitute_for(node)) {
      emit(trace::Supervision{now_, "action-repair",
                              fmt::format("{} for {}", nodes_[node].text, nodes_[nodes_[node].parent].text)});
    }
  }

  // Records and reports the plan step `node` stands for, if any; false when it stands for none.
  bool substitute_for(std::uint32_t node) {
    for (std::uint32_t sibling : nodes_[nodes_[node].parent].children) {
      const Node& s = nodes_[sibling];
      if (!s.alive || s.step < 0 || s.instance_index == none) continue;
      // Only a step the robot could have taken is substituted: a search that makes the take possible does
      // not stand for it.
      if (plans_[s.plan].steps[s.step].done || !released(sibling)) continue;
      if (!nodes_[node].goal) return false;  // an option without a goal (search) explores; it stands for no step
      substitutes_[node] = sibling;
      std::string others;  // what the other agents now do for the task instead (the human takes it)
      for (std::uint32_t other : nodes_[nodes_[node].parent].children) {
        if (nodes_[other].alive && nodes_[other].step < 0 && nodes_[other].watching) {
          others += (others.empty() ? "; watching " : ", ") + nodes_[other].text;
        }
      }
      emit(trace::Supervision{
          now_, "substitution",
          fmt::format("{} for {} ({}){}", nodes_[node].text, s.text, plan_step_of(sibling), others)});
      return true;
    }
    return false;
  }

  std::string plan_step_of(std::uint32_t node) const {
    const Node& n = nodes_[node];
    if (n.step < 0) return "";
    return fmt::format("{}:{}", plans_[n.plan].input->name, n.step + 1);
  }

  void dispatch(std::uint32_t i) {
    Instance& inst = instances_[i];
    std::uint32_t node = inst.best_node;
    if (node == none || !released(node)) {
      sample_now(i);
      return;
    }
    if (nodes_[node].step >= 0) judge_decision(i);
    note_substitution(node);
    last_progress_ = now_;
    ++result_.dispatches;
    emit(trace::Dispatch{now_, inst.text, nodes_[node].id, plan_step_of(node)});
    running_ = Running{i, nodes_[node].id, node, 0, -1, 0, false, now_};
    start(*running_);
    winner_ = none;
    held_ = 0;
  }

  void start(Running& run) {
    const Instance& inst = instances_[run.instance];
    const Resolved& a = inst.args;
    Clock::time_point started = Clock::now();
    switch (a.kind) {
      case BehaviourKind::Go:
      case BehaviourKind::Look: run.action = sim_.move_to(sim_.location_position(a.location)); break;
      case BehaviourKind::GotoXY: run.action = sim_.move_to({a.numbers[0], a.numbers[1]}); break;
      case BehaviourKind::Reach:
      case BehaviourKind::Follow: run.action = sim_.move_to(sim_.object_position(a.object)); break;
      case BehaviourKind::Wander: run.action = sim_.move_to(random_free_point()); break;
      case BehaviourKind::Search:
        run.phase = 0;
        if (!world_.locations.empty()) run.action = sim_.move_to(world_.locations[0].position);
        break;
      case BehaviourKind::Clean:
      case BehaviourKind::Glue:
      case BehaviourKind::Attach:
      case BehaviourKind::Pick:
      case BehaviourKind::Place:
      case BehaviourKind::Give:
      case BehaviourKind::Receive:
      case BehaviourKind::Inform:
      case BehaviourKind::Point:
      case BehaviourKind::Act:
        if (!within_reach(a)) {
          run.approaching = true;
          run.action = sim_.move_to(reach_target(a));
        } else {
          act(run);
        }
        break;
      case BehaviourKind::Wait: run.ends_at = a.numbers.empty() ? -1 : now_ + a.numbers[0]; break;
      case BehaviourKind::Avoid:
      case BehaviourKind::Handover: break;  // resolved to give or receive
    }
    result_.world_seconds += seconds_since(started);
  }

  // Pick, place, give and receive act within reach of their target: out of it, the robot drives there first.

  world::Point reach_target(const Resolved& a) const {
    switch (a.kind) {
      case BehaviourKind::Pick: return sim_.object_position(a.object);
      case BehaviourKind::Place: return a.location.empty() ? sim_.robot_position() : sim_.location_position(a.location);
      case BehaviourKind::Clean:
      case BehaviourKind::Glue:
      case BehaviourKind::Attach: return world_.find_slot(a.slot)->position;
      case BehaviourKind::Point:
      case BehaviourKind::Act: return a.location.empty() ? sim_.robot_position() : sim_.location_position(a.location);
      default: return sim_.human_position(a.human);
    }
  }

  // Receiving waits where the robot is (the giver comes), informing is speech; the others drive within reach
  // first (pointing: to its location, from which the human sees the robot).
  bool within_reach(const Resolved& a) const {
    if (a.kind == BehaviourKind::Receive || a.kind == BehaviourKind::Inform) return true;
    // A domain action that needs its actor at its place drives onto it (the world checks `at` within
    // at_tolerance); the others within reach.
    const double close = a.kind == BehaviourKind::Act && a.onto ? p_.at_tolerance : p_.reach;
    return world::distance(sim_.robot_position(), reach_target(a)) <= close;
  }

  void act(Running& run) {
    const Resolved& a = instances_[run.instance].args;
    run.approaching = false;
    switch (a.kind) {
      case BehaviourKind::Pick:
        run.action = sim_.pick(a.object);
        run.ends_at = now_ + p_.manipulation_time;
        break;
      case BehaviourKind::Place:
        run.action = sim_.place(a.object, a.location.empty() ? std::nullopt : std::optional(a.location));
        run.ends_at = now_ + p_.manipulation_time;
        break;
      case BehaviourKind::Give: run.action = sim_.give(a.object, a.human); break;
      case BehaviourKind::Receive: run.action = sim_.receive(a.human, a.object); break;
      case BehaviourKind::Clean: run.action = sim_.work(world::WorkKind::Clean, a.slot, std::nullopt); break;
      case BehaviourKind::Glue: run.action = sim_.work(world::WorkKind::Glue, a.slot, a.object); break;
      case BehaviourKind::Attach: run.action = sim_.work(world::WorkKind::Attach, a.slot, a.object); break;
      case BehaviourKind::Inform: run.action = sim_.inform(a.human, a.object); break;
      case BehaviourKind::Point: run.action = sim_.point(a.human, a.object); break;
      case BehaviourKind::Act: {
        const ltm::Term& term = instances_[run.instance].term;
        run.action = sim_.perform(term.name, argument_names(term));
        break;
      }
      default: break;
    }
  }

  world::Point random_free_point() {
    std::uniform_real_distribution<double> x(0, world_.width), y(0, world_.height);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      world::Point p{x(wander_), y(wander_)};
      if (world::is_reachable_point(world_, p)) return p;
    }
    return sim_.robot_position();
  }

  void poll_running() {
    if (!running_) return;
    Running& run = *running_;
    const Resolved& a = instances_[run.instance].args;
    world::ActionStatus status = world::ActionStatus::Running;
    if (run.action != 0) status = sim_.status(run.action);
    if (status == world::ActionStatus::Failed) {
      finish(false, sim_.failure(run.action));
      return;
    }
    bool sim_done = run.action == 0 || status == world::ActionStatus::Done;
    if (run.approaching) {
      if (within_reach(a)) {
        if (!sim_done) sim_.cancel(run.action);
        act(run);
      } else if (sim_done) {
        run.action = sim_.move_to(reach_target(a));  // the target moved (a walking human): follow it
      }
      return;
    }
    switch (a.kind) {
      case BehaviourKind::Search:
        if (world::distance(sim_.robot_position(), sim_.object_position(a.object)) <= p_.near_distance) {
          if (run.action != 0) sim_.cancel(run.action);
          finish(true, "");
          return;
        }
        if (sim_done && !world_.locations.empty()) {
          run.phase = (run.phase + 1) % static_cast<int>(world_.locations.size());
          run.action = sim_.move_to(world_.locations[run.phase].position);
        }
        return;
      case BehaviourKind::Follow:
        if (sim_done) run.action = sim_.move_to(sim_.object_position(a.object));
        return;
      case BehaviourKind::Wander:
        if (sim_done) run.action = sim_.move_to(random_free_point());
        return;
      case BehaviourKind::Wait:
        if (run.ends_at >= 0 && now_ + 1e-9 >= run.ends_at) finish(true, "");
        return;
      default: break;
    }
    if (!sim_done) return;
    if (run.ends_at >= 0 && now_ + 1e-9 < run.ends_at) return;
    switch (a.kind) {
      case BehaviourKind::Look: write_variable(variable_name(a.location, "searched"), 1); break;
      case BehaviourKind::GotoXY:
        write_variable(ltm::Term::compound(".", {instances_[run.instance].term, ltm::Term::atom("arrived")}).to_text(),
                       1);
        break;
      default: break;
    }
    assess();
    finish(true, "");
  }

  void finish(bool done, const std::string& why) {
    std::uint32_t i = running_->instance;
    std::uint64_t node = running_->node;
    std::uint32_t node_index = running_->node_index;
    running_.reset();
    last_progress_ = now_;
    Instance& inst = instances_[i];
    // A built-in behaviour that did an action of the domain (a take, a hand-over) made its geometry true; the
    // domain's other effects of it follow, as the world makes them for a domain action (world/actions.hpp).
    if (done && inst.args.kind != BehaviourKind::Act && is_domain_action(inst.term.name, inst.term.args.size()) &&
        sim_.domain_action(inst.term.name, argument_names(inst.term))) {
      sim_.apply_effects(inst.term.name, argument_names(inst.term));
      assess();
    }
    emit(trace::Completion{now_, inst.text, node, done ? "done" : "failed", why});
    // The act is done for the node it was dispatched for and for the other nodes carrying it, but a plan step
    // that is not this one: a plan that makes the same move twice must make it twice.
    std::uint32_t dispatched = node_index;
    std::vector<std::uint32_t> carriers;
    for (std::uint32_t n : inst.nodes) {
      if (n == dispatched || nodes_[n].step < 0) carriers.push_back(n);
    }
    if (done) {
      if (auto substituted = substitutes_.find(dispatched); substituted != substitutes_.end()) {
        std::uint32_t step = substituted->second;
        substitutes_.erase(substituted);
        if (nodes_[step].alive) {
          emit(trace::Supervision{now_, "substituted",
                                  fmt::format("{} done by {}", plan_step_of(step), nodes_[dispatched].text)});
          accomplish(step);
        }
      }
    }
    for (std::uint32_t n : carriers) {
      if (!nodes_[n].alive) continue;
      if (done) {
        accomplish(n);
      } else {
        if (nodes_[n].step >= 0 && !plans_[nodes_[n].plan].retired) plan_failed_ = true;
        remove(n, "failed: " + why);
      }
    }
    after_resource_freed();
  }

  // The robot is free: the plan steps look at the world afresh before the next decision (the others keep
  // their clocks: attention samples a less emphasised behaviour less often, and a cycle stays cheap).
  void after_resource_freed() {
    winner_ = none;
    held_ = 0;
    for (const PlanState& state : plans_) {
      for (const PlanStep& step : state.steps) {
        if (step.node != none && nodes_[step.node].alive && nodes_[step.node].instance_index != none) {
          sample_now(nodes_[step.node].instance_index);
        }
      }
    }
  }

  // --- the oracle's judgement of a plan step's dispatch (DESIGN §5) ---

  void judge_decision(std::uint32_t selected) {
    if (observer_ == nullptr) return;
    OracleState state;
    state.robot = sim_.robot_position();
    state.held = sim_.held_objects();
    for (const world::Object& o : world_.objects) {
      if (std::find(state.held.begin(), state.held.end(), o.name) == state.held.end()) {
        state.objects.emplace_back(o.name, sim_.object_position(o.name));
      }
    }
    std::map<std::uint32_t, StepRef> ref_of;  // instance -> its plan step
    for (std::size_t p = 0; p < plans_.size(); ++p) {
      state.plans.emplace_back();
      state.done.emplace_back();
      for (std::size_t s = 0; s < plans_[p].steps.size(); ++s) {
        const PlanStep& step = plans_[p].steps[s];
        const plan::Action& a = *step.action;
        const BehaviourSpec* spec = find_behaviour(a.name, a.arguments.size());
        if (spec == nullptr || !CompletionOracle::models(spec->kind)) return;  // not a geometric plan
        Resolved r;
        if (resolve_arguments(*spec, action_term(a.name, a.arguments), world_, r)) return;
        state.plans[p].push_back({spec->kind, r.object, r.location});
        state.done[p].push_back(step.done);
        if (step.node != none && nodes_[step.node].instance_index != none) {
          ref_of[nodes_[step.node].instance_index] = {p, s};
        }
      }
    }
    if (!ref_of.count(selected)) return;
    trace::Decision decision;
    decision.t = now_;
    decision.selected = instances_[selected].text;
    double optimum = oracle_.optimum(state);
    decision.optimum = std::isfinite(optimum) ? optimum : -1;
    StepRef s = ref_of[selected];
    decision.violation = s.step != plans_[s.plan].next;
    double after = oracle_.after(state, s);
    decision.after = std::isfinite(after) ? after : -1;
    decision.worse = !std::isfinite(after) || after > optimum + 1e-6;
    std::vector<std::uint32_t> candidates;
    for (std::uint32_t i : contention_.ordered()) {
      if (ref_of.count(i)) candidates.push_back(i);
    }
    if (std::find(candidates.begin(), candidates.end(), selected) == candidates.end()) candidates.push_back(selected);
    for (std::uint32_t i : candidates) {
      StepRef r = ref_of[i];
      bool in_order = r.step == plans_[r.plan].next;
      double if_taken = in_order ? oracle_.after(state, r) : no_completion;
      bool best = std::isfinite(optimum) && std::isfinite(if_taken) && if_taken <= optimum + 1e-6;
      decision.candidates.push_back({instances_[i].text, fmt::format("{}:{}", plans_[r.plan].input->name, r.step + 1),
                                     instances_[i].e, instances_[i].lambda < 1, best});
    }
    ++result_.decisions;
    emit(std::move(decision));
  }

  const Scenario& scenario_;
  const Parameters& p_;
  TrialSpec spec_;
  Observer* observer_;
  bool details_;
  world::World world_;
  world::Simulation sim_;
  CompletionOracle oracle_;
  std::mt19937_64 wander_;
  std::optional<dialogue::Manager> dialogue_;
  std::size_t next_turn_ = 0;                  // the next of scenario_.dialogue_turns to hear
  std::vector<std::uint32_t> dialogue_nodes_;  // the tasks the dialogue's execute moves allocated

  Variables wmv_;
  std::uint64_t wmv_version_ = 1;   // counts the changes of wmv_, so that the LTM is told only what changed
  std::uint64_t told_version_ = 0;  // the version tell_ltm() last told
  bool told_problem_ = false;
  std::vector<std::pair<world::Fact, VariableId>> fact_ids_;
  std::vector<VariableId> assessed_;  // the variables the last assessment gave, sorted
  std::size_t assessed_count_ = 0;
  std::vector<Node> nodes_;
  std::uint64_t next_id_ = 1;
  std::uint32_t root_ = none;
  std::vector<std::uint32_t> unexpanded_;
  std::vector<std::uint32_t> watched_;                  // other agents' actions, observed by their goals
  std::map<std::uint32_t, std::uint32_t> substitutes_;  // a dispatched node -> the plan step it stands for
  std::vector<std::unique_ptr<PlanInput>> replanned_;   // the plans plan-level repair made
  std::vector<std::vector<std::uint32_t>> plan_roots_;  // per plan, its root nodes in the WM
  double last_progress_ = 0;
  bool plan_failed_ = false;
  int replans_ = 0;
  std::vector<Instance> instances_;
  std::map<std::string, std::uint32_t> instance_of_;
  std::priority_queue<Due, std::vector<Due>, std::greater<>> due_;
  std::uint64_t order_ = 0;
  CandidateHeap contention_;
  std::uint32_t winner_ = none;
  int held_ = 0;
  std::optional<Running> running_;
  std::vector<PlanState> plans_;
  std::map<std::size_t, std::uint32_t> granted_;
  std::uint64_t cycle_ = 0;
  std::uint64_t mu_epoch_ = 1;
  double now_ = 0;
  TrialResult result_;
};

}  // namespace

TrialResult run_trial(const Scenario& scenario, const Parameters& parameters, const TrialSpec& spec,
                      Observer* observer) {
  Executive executive(scenario, parameters, spec, observer);
  return executive.run();
}

}  // namespace saphari::wm
