#include "saphari/plan/streams.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <unordered_map>

#include "saphari/htn/expression.hpp"
#include "state.hpp"

namespace saphari::plan {
namespace {

using detail::Binding;
using detail::State;
using Key = State::Key;

// Every atom a formula mentions under a binding, quantifiers expanded over the objects of their types.
class Footprint {
 public:
  explicit Footprint(const detail::TypeTable& types) : types_(types) {}

  void formula(const htn::Formula& f, const detail::Variables& variables, Binding& binding, std::vector<Key>& out) {
    switch (f.kind) {
      case htn::Formula::Kind::True:
      case htn::Formula::Kind::Equal: return;
      case htn::Formula::Kind::Atom: out.push_back(key(f.atom, binding)); return;
      case htn::Formula::Kind::Forall:
      case htn::Formula::Kind::Exists:
        each(f.bound, 0, variables, binding, [&] { formula(f.children[0], variables, binding, out); });
        return;
      default:
        for (const htn::Formula& c : f.children) formula(c, variables, binding, out);
    }
  }

  template <typename Visit>
  void each(const std::vector<htn::VariableIndex>& bound, std::size_t k, const detail::Variables& variables,
            Binding& binding, const Visit& visit) {
    if (k == bound.size()) {
      visit();
      return;
    }
    htn::VariableIndex v = bound[k];
    htn::ObjectId saved = binding[v];
    for (htn::ObjectId o : types_.objects(variables[v].type)) {
      binding[v] = o;
      each(bound, k + 1, variables, binding, visit);
    }
    binding[v] = saved;
  }

  static Key key(const htn::Atom& atom, const Binding& binding) {
    Key k{atom.predicate};
    for (const htn::Term& t : atom.arguments) k.push_back(detail::Evaluator::value(t, binding));
    return k;
  }

 private:
  const detail::TypeTable& types_;
};

struct ResolvedAction {
  const htn::Action* lifted = nullptr;
  Binding binding;                    // parameters, then room for quantified variables
  std::vector<std::uint32_t> agents;  // indices into the plan's streams
};

class Analysis {
 public:
  Analysis(const htn::Domain& domain, const htn::Problem& problem, Plan& plan)
      : domain_(domain),
        problem_(problem),
        plan_(plan),
        types_(domain, problem),
        evaluator_(domain, problem, types_),
        footprint_(types_),
        functions_(domain, problem) {}

  void run() {
    plan_.streams.clear();
    std::vector<htn::ObjectId> agents = htn::agents_of(domain_, problem_);
    std::unordered_map<htn::ObjectId, std::uint32_t> stream_of;
    for (htn::ObjectId a : agents) {
      stream_of[a] = static_cast<std::uint32_t>(plan_.streams.size());
      plan_.streams.push_back({problem_.objects[a].name, {}});
    }
    std::size_t n = plan_.actions.size();
    resolved_.resize(n);
    for (std::size_t j = 0; j < n; ++j) resolve(j, stream_of);
    predecessors_.assign(n, {});
    if (!agents.empty()) causal_orderings();
    schedule();
    penalties();
    plan_.annotated = true;
  }

 private:
  void resolve(std::size_t j, const std::unordered_map<htn::ObjectId, std::uint32_t>& stream_of) {
    Action& action = plan_.actions[j];
    auto task = domain_.find_task(action.name);
    if (!task || !domain_.tasks[*task].primitive) {
      throw core::InputError(action.location, fmt::format("action {}: '{}' is not an action of domain '{}'", action.id,
                                                          action.name, domain_.name));
    }
    const htn::Action& lifted = domain_.actions[domain_.tasks[*task].action];
    if (action.arguments.size() != lifted.parameter_count) {
      throw core::InputError(action.location,
                             fmt::format("action {}: '{}' takes {} arguments, not {}", action.id, action.name,
                                         lifted.parameter_count, action.arguments.size()));
    }
    ResolvedAction& r = resolved_[j];
    r.lifted = &lifted;
    r.binding.assign(lifted.variables.size(), htn::none);
    for (std::size_t i = 0; i < action.arguments.size(); ++i) {
      auto object = problem_.find_object(action.arguments[i]);
      if (!object || !types_.has_type(*object, lifted.variables[i].type)) {
        throw core::InputError(action.location,
                               fmt::format("action {}: '{}' is not an object of type '{}'", action.id,
                                           action.arguments[i], domain_.types[lifted.variables[i].type].name));
      }
      r.binding[i] = *object;
    }
    std::vector<htn::ObjectId> arguments(r.binding.begin(), r.binding.begin() + lifted.parameter_count);
    action.cost = htn::action_cost(functions_, lifted, arguments);
    action.duration = htn::action_duration(functions_, lifted, arguments);
    action.actors.clear();
    for (htn::ObjectId a : htn::action_actors(lifted, arguments)) {
      action.actors.push_back(problem_.objects[a].name);
      r.agents.push_back(stream_of.at(a));
      plan_.streams[r.agents.back()].actions.push_back(action.id);
    }
  }

  // The orderings of the found order that executing it needs, then each stream's, transitively reduced.
  void causal_orderings() {
    struct Track {
      std::int64_t writer = -1;
      std::vector<std::uint32_t> readers;  // since the writer
    };
    std::unordered_map<Key, Track, State::KeyHash> tracks;
    State state(problem_.init);
    std::size_t n = plan_.actions.size();
    std::vector<std::set<std::uint32_t, std::greater<>>> direct(n);
    std::vector<std::int64_t> last_of_stream(plan_.streams.size(), -1);
    for (std::uint32_t j = 0; j < n; ++j) {
      ResolvedAction& r = resolved_[j];
      const htn::Action& lifted = *r.lifted;
      std::vector<Key> reads;
      footprint_.formula(lifted.precondition, lifted.variables, r.binding, reads);
      std::vector<std::pair<Key, bool>> writes;
      for (const htn::Effect& effect : lifted.effects) {
        footprint_.each(effect.bound, 0, lifted.variables, r.binding, [&] {
          footprint_.formula(effect.condition, lifted.variables, r.binding, reads);
          if (evaluator_.holds(effect.condition, lifted.variables, r.binding, state)) {
            writes.emplace_back(Footprint::key(effect.atom, r.binding), !effect.negative);
          }
        });
      }
      for (const Key& k : reads) {
        auto found = tracks.find(k);
        if (found != tracks.end() && found->second.writer >= 0) direct[j].insert(std::uint32_t(found->second.writer));
      }
      for (const auto& [k, add] : writes) {
        Track& t = tracks[k];
        if (t.writer >= 0) direct[j].insert(std::uint32_t(t.writer));
        for (std::uint32_t reader : t.readers) {
          if (reader != j) direct[j].insert(reader);
        }
      }
      for (const Key& k : reads) tracks[k].readers.push_back(j);
      for (const auto& [k, add] : writes) {
        Track& t = tracks[k];
        t.writer = j;
        t.readers.clear();
      }
      for (std::uint32_t s : r.agents) {
        if (last_of_stream[s] >= 0) direct[j].insert(std::uint32_t(last_of_stream[s]));
        last_of_stream[s] = j;
      }
      // Deletes first, then adds, as the validator applies them.
      for (const auto& [k, add] : writes) {
        if (!add) state.erase(k);
      }
      for (const auto& [k, add] : writes) {
        if (add) state.insert(k);
      }
    }
    // Transitive reduction: predecessors from the latest down; one already reachable is implied.
    std::size_t words = (n + 63) / 64;
    std::vector<std::uint64_t> reach(n * words, 0);
    for (std::uint32_t j = 0; j < n; ++j) {
      std::uint64_t* mine = reach.data() + std::size_t(j) * words;
      for (std::uint32_t i : direct[j]) {
        if ((mine[i >> 6] >> (i & 63)) & 1U) continue;
        predecessors_[j].push_back(i);
        const std::uint64_t* theirs = reach.data() + std::size_t(i) * words;
        for (std::size_t w = 0; w < words; ++w) mine[w] |= theirs[w];
        mine[i >> 6] |= std::uint64_t{1} << (i & 63);
      }
      std::sort(predecessors_[j].begin(), predecessors_[j].end());
      Action& action = plan_.actions[j];
      action.after.clear();
      for (std::uint32_t i : predecessors_[j]) {
        const std::vector<std::uint32_t>& a = resolved_[i].agents;
        bool shared = std::any_of(a.begin(), a.end(), [&](std::uint32_t s) {
          return std::find(resolved_[j].agents.begin(), resolved_[j].agents.end(), s) != resolved_[j].agents.end();
        });
        if (!shared) action.after.push_back(plan_.actions[i].id);
      }
    }
  }

  void schedule() {
    plan_.makespan = 0;
    plan_.action_cost = 0;
    double previous_end = 0;
    bool sequential = plan_.streams.empty();
    for (std::size_t j = 0; j < plan_.actions.size(); ++j) {
      Action& action = plan_.actions[j];
      double start = sequential ? previous_end : 0;
      for (std::uint32_t i : predecessors_[j]) start = std::max(start, plan_.actions[i].end);
      action.start = start;
      action.end = start + action.duration;
      previous_end = action.end;
      plan_.makespan = std::max(plan_.makespan, action.end);
      plan_.action_cost += action.cost;
    }
  }

  bool counts(const htn::SocialRule& rule, std::uint32_t stream) const {
    if (rule.agent_types.empty()) return true;
    htn::ObjectId agent = *problem_.find_object(plan_.streams[stream].agent);
    return std::any_of(rule.agent_types.begin(), rule.agent_types.end(),
                       [&](htn::TypeId t) { return types_.has_type(agent, t); });
  }

  // Ids to positions, for the streams' ids.
  std::size_t position(StepId id) const { return position_.at(id); }

  double measure(const htn::SocialRule& rule) {
    switch (rule.kind) {
      case htn::SocialRule::Kind::WastedTime: {
        double waited = 0;
        for (std::uint32_t s = 0; s < plan_.streams.size(); ++s) {
          if (!counts(rule, s)) continue;
          double free_at = 0;
          for (StepId id : plan_.streams[s].actions) {
            const Action& a = plan_.actions[position(id)];
            waited += a.start - free_at;
            free_at = a.end;
          }
        }
        return waited;
      }
      case htn::SocialRule::Kind::EffortBalance: {
        std::vector<double> efforts;
        for (std::uint32_t s = 0; s < plan_.streams.size(); ++s) {
          if (!counts(rule, s)) continue;
          double effort = 0;
          for (StepId id : plan_.streams[s].actions) effort += plan_.actions[position(id)].cost;
          efforts.push_back(effort);
        }
        if (efforts.empty()) return 0;
        return *std::max_element(efforts.begin(), efforts.end()) - *std::min_element(efforts.begin(), efforts.end());
      }
      case htn::SocialRule::Kind::CrossedLinks: {
        std::size_t links = 0;
        for (const Action& a : plan_.actions) links += a.after.size();
        return double(links);
      }
      case htn::SocialRule::Kind::UndesiredSequence: return double(sequence_occurrences(rule));
    }
    return 0;
  }

  // The distinct bindings of the rule's variables under which its steps occur in plan order.
  std::size_t sequence_occurrences(const htn::SocialRule& rule) {
    if (rule.sequence.empty()) return 0;
    struct Partial {
      Binding binding;
      std::size_t next = 0;
      std::size_t first = 0;  // the position of the first step's action
    };
    std::vector<Partial> partials;
    std::set<Binding> found;
    auto unify = [&](const htn::SocialRule::Step& step, std::size_t j, Binding& binding) {
      const ResolvedAction& r = resolved_[j];
      if (r.lifted != &domain_.actions[step.action]) return false;
      for (std::size_t k = 0; k < step.arguments.size(); ++k) {
        const htn::Term& t = step.arguments[k];
        htn::ObjectId value = r.binding[k];
        if (!t.is_variable()) {
          if (t.index != value) return false;
          continue;
        }
        if (binding[t.index] == htn::none) {
          if (!types_.has_type(value, rule.parameters[t.index].type)) return false;
          binding[t.index] = value;
        } else if (binding[t.index] != value) {
          return false;
        }
      }
      return true;
    };
    for (std::size_t j = 0; j < plan_.actions.size(); ++j) {
      std::vector<Partial> extended;
      Partial fresh{Binding(rule.parameters.size(), htn::none), 0, j};
      partials.push_back(fresh);
      for (const Partial& p : partials) {
        Partial next = p;
        if (!unify(rule.sequence[p.next], j, next.binding)) continue;
        if (p.next == 0) next.first = j;
        ++next.next;
        if (next.next == rule.sequence.size()) {
          if (condition_held(rule, next)) found.insert(next.binding);
        } else {
          extended.push_back(std::move(next));
        }
      }
      partials.pop_back();  // the fresh one: it lives on only where it matched
      for (Partial& p : extended) partials.push_back(std::move(p));
      if (partials.size() > max_partials) {
        throw core::InputError(rule.location, fmt::format("social rule '{}': more than {} partial matches in a plan "
                                                          "of {} actions",
                                                          rule.name, max_partials, plan_.actions.size()));
      }
    }
    return found.size();
  }

  template <typename P>
  bool condition_held(const htn::SocialRule& rule, const P& match) {
    if (rule.condition.kind == htn::Formula::Kind::True) return true;
    const State& before = state_before(match.first);
    Binding binding = match.binding;
    std::vector<htn::VariableIndex> unbound;
    for (htn::VariableIndex v = 0; v < rule.parameter_count; ++v) {
      if (binding[v] == htn::none) unbound.push_back(v);
    }
    bool held = false;
    footprint_.each(unbound, 0, rule.parameters, binding, [&] {
      if (!held) held = evaluator_.holds(rule.condition, rule.parameters, binding, before);
    });
    return held;
  }

  const State& state_before(std::size_t position) {
    if (states_.empty()) {
      State state(problem_.init);
      for (std::size_t j = 0; j < plan_.actions.size(); ++j) {
        states_.push_back(state);
        evaluator_.apply(*resolved_[j].lifted, resolved_[j].binding, state);
      }
      states_.push_back(state);
    }
    return states_[position];
  }

  void penalties() {
    position_.clear();
    for (std::size_t j = 0; j < plan_.actions.size(); ++j) position_[plan_.actions[j].id] = j;
    plan_.penalties.clear();
    plan_.cost = plan_.action_cost;
    for (const htn::SocialRule& rule : domain_.rules) {
      double penalty = rule.penalty * measure(rule);
      plan_.penalties.push_back({rule.name, penalty});
      plan_.cost += penalty;
    }
  }

  static constexpr std::size_t max_partials = 1'000'000;

  const htn::Domain& domain_;
  const htn::Problem& problem_;
  Plan& plan_;
  detail::TypeTable types_;
  detail::Evaluator evaluator_;
  Footprint footprint_;
  htn::FunctionTable functions_;
  std::vector<ResolvedAction> resolved_;
  std::vector<std::vector<std::uint32_t>> predecessors_;  // reduced, by position
  std::unordered_map<StepId, std::size_t> position_;
  std::vector<State> states_;  // before each action, for rule conditions, filled on first use
};

}  // namespace

void annotate_streams(const htn::Domain& domain, const htn::Problem& problem, Plan& plan) {
  Analysis(domain, problem, plan).run();
}

bool uses_hatp_extensions(const htn::Domain& domain) {
  if (domain.agent_type || domain.action_costs || !domain.rules.empty()) return true;
  return std::any_of(domain.actions.begin(), domain.actions.end(),
                     [](const htn::Action& a) { return a.cost || a.duration; });
}

}  // namespace saphari::plan
