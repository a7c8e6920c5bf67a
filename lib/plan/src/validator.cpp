#include "saphari/plan/validator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "beliefs.hpp"
#include "saphari/plan/streams.hpp"
#include "saphari/plan/writer.hpp"
#include "state.hpp"

namespace saphari::plan {
namespace {

using detail::Binding;
using detail::Evaluator;
using detail::State;
using detail::TypeTable;
using detail::Variables;
using NodeIndex = std::uint32_t;

constexpr NodeIndex no_node = htn::none;
constexpr std::uint32_t nowhere = htn::none;  // no position in the action sequence
constexpr std::size_t npos = static_cast<std::size_t>(-1);

// How far a number the plan states may be from the one recomputed: the writers round to 6 decimals
// (plan::format_number, at most 5e-7 off) and JSON keeps the double, so 1e-6 takes any plan we write; beyond
// 1,000 it grows in proportion (1e-9 of the number), for the rounding of long sums in doubles.
constexpr double annotation_tolerance = 1e-6;

std::string lowercase(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

std::string plural(std::size_t n, std::string_view word) { return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s"); }

// An action or a decomposition of the plan, resolved against the domain.
struct Node {
  bool is_action = true;
  std::size_t index = 0;   // into plan.actions or plan.decompositions
  bool duplicate = false;  // its id was used before: no reference reaches it
  bool ok = false;         // a declared action or compound task, with objects of the right types
  htn::TaskId task = htn::none;
  std::vector<htn::ObjectId> arguments;
  htn::MethodId method = htn::none;               // task nodes: a declared method for the task
  std::vector<NodeIndex> children;                // task nodes: the subtasks whose ids resolved
  bool children_complete = true;                  // every subtask id resolved
  std::vector<NodeIndex> users;                   // the task nodes listing it, no_node for root
  std::uint32_t first = nowhere, last = nowhere;  // the positions of the actions below it
  bool broken = false;                            // one of its subtasks is also its ancestor
  bool checked = false;                           // matched against its method, or skipped
  bool empty() const { return first == nowhere; }
};

// What a task node or root must match: a method, or the problem's initial task network; prepared once.
struct Schema {
  const Variables* variables = nullptr;
  std::uint32_t parameter_count = 0;
  const std::vector<htn::Term>* task_arguments = nullptr;  // null for root
  const htn::TaskNetwork* network = nullptr;
  const htn::Formula* precondition = nullptr;
  std::vector<std::vector<char>> before;       // transitive closure of the ordering constraints
  std::vector<const htn::Formula*> conjuncts;  // of the precondition (root: the constraints)
  std::vector<std::vector<htn::VariableIndex>> conjunct_parameters;
  std::vector<std::vector<std::uint32_t>> conjuncts_of;  // by parameter
  std::vector<char> fixed;  // by parameter: it occurs in the task or a subtask (else only the precondition binds it)
};

void collect_parameters(const htn::Formula& f, std::uint32_t parameter_count, std::vector<htn::VariableIndex>& out) {
  auto add = [&](const htn::Term& t) {
    if (t.is_variable() && t.index < parameter_count && std::find(out.begin(), out.end(), t.index) == out.end()) {
      out.push_back(t.index);
    }
  };
  for (const htn::Term& t : f.atom.arguments) add(t);
  if (f.kind == htn::Formula::Kind::Equal) {
    add(f.left);
    add(f.right);
  }
  for (const htn::Formula& child : f.children) collect_parameters(child, parameter_count, out);
}

void flatten(const htn::Formula& f, std::vector<const htn::Formula*>& out) {
  if (f.kind == htn::Formula::Kind::And) {
    for (const htn::Formula& child : f.children) flatten(child, out);
  } else if (f.kind != htn::Formula::Kind::True) {
    out.push_back(&f);
  }
}

std::unique_ptr<Schema> make_schema(const Variables& variables, std::uint32_t parameter_count,
                                    const std::vector<htn::Term>* task_arguments, const htn::TaskNetwork& network,
                                    const htn::Formula& precondition) {
  auto schema = std::make_unique<Schema>();
  schema->variables = &variables;
  schema->parameter_count = parameter_count;
  schema->task_arguments = task_arguments;
  schema->network = &network;
  schema->precondition = &precondition;
  std::size_t k = network.subtasks.size();
  std::vector<std::vector<std::uint32_t>> successors(k);
  for (auto [a, b] : network.orderings) {
    if (a < k && b < k) successors[a].push_back(b);
  }
  schema->before.assign(k, std::vector<char>(k, 0));
  for (std::size_t s = 0; s < k; ++s) {
    std::vector<std::uint32_t> stack(successors[s].begin(), successors[s].end());
    while (!stack.empty()) {
      std::uint32_t t = stack.back();
      stack.pop_back();
      if (schema->before[s][t]) continue;
      schema->before[s][t] = 1;
      stack.insert(stack.end(), successors[t].begin(), successors[t].end());
    }
  }
  flatten(precondition, schema->conjuncts);
  schema->fixed.assign(parameter_count, 0);
  auto fix = [&](const htn::Term& t) {
    if (t.is_variable() && t.index < parameter_count) schema->fixed[t.index] = 1;
  };
  if (task_arguments != nullptr) std::for_each(task_arguments->begin(), task_arguments->end(), fix);
  for (const htn::Subtask& subtask : network.subtasks)
    std::for_each(subtask.arguments.begin(), subtask.arguments.end(), fix);
  schema->conjuncts_of.resize(parameter_count);
  for (std::uint32_t c = 0; c < schema->conjuncts.size(); ++c) {
    std::vector<htn::VariableIndex> parameters;
    collect_parameters(*schema->conjuncts[c], parameter_count, parameters);
    for (htn::VariableIndex v : parameters) schema->conjuncts_of[v].push_back(c);
    schema->conjunct_parameters.push_back(std::move(parameters));
  }
  return schema;
}

struct Bounds {
  std::uint32_t lo = 0, hi = 0;  // the positions the children's empty subtrees may take
};

struct Mode {
  bool precondition = true;  // check the precondition (needs a state)
  bool ordering = true;      // check the ordering constraints against the children's positions
  bool beliefs = false;      // check the precondition in the decider's beliefs too (needs a Decider)
};

// The believer that decides a method (`:decided-by`), with the beliefs in the state the search is given.
struct Decider {
  const detail::BeliefTracker* beliefs = nullptr;  // null: no decider with a belief state, or beliefs unchecked
  std::size_t believer = detail::BeliefTracker::no_believer;
};

// The search for a binding of a schema's variables and a one-to-one assignment of the plan's children to the
// schema's subtasks: iterative backtracking (no recursion over anything the plan controls), pruning with each
// precondition conjunct as soon as its parameters are bound. With Mode::beliefs a conjunct must also be
// believed by the decider, so that a parameter only the precondition binds may take a value the truth and the
// decider's beliefs both allow, as the planner's ground method does.
class Search {
 public:
  enum class Result { Found, NotFound, GaveUp };

  Search(const htn::Domain& domain, const std::vector<Node>& nodes, const TypeTable& types, const Evaluator& evaluator,
         const Schema& schema, const std::vector<htn::ObjectId>* task_arguments, const std::vector<NodeIndex>& children,
         Bounds bounds, const State* state, Decider decider, Mode mode, std::uint64_t budget)
      : domain_(domain),
        nodes_(nodes),
        types_(types),
        evaluator_(evaluator),
        schema_(schema),
        task_arguments_(task_arguments),
        children_(children),
        bounds_(bounds),
        state_(state),
        decider_(decider),
        mode_(mode),
        budget_(budget) {
    if (state_ == nullptr) mode_.precondition = false;
    if (!mode_.precondition || decider_.beliefs == nullptr) mode_.beliefs = false;
  }

  Result run() {
    if (!start()) return Result::NotFound;
    std::size_t k = schema_.network->subtasks.size();
    if (children_.size() != k) {
      count_failed_ = true;
      return Result::NotFound;
    }
    order_children();
    used_.assign(k, 0);
    struct Frame {
      std::size_t choice = 0;
      std::size_t mark = 0;
      std::size_t child = npos;
    };
    std::vector<Frame> frames(k + 2 + schema_.parameter_count);
    std::size_t level = 0;
    frames[0].mark = trail_.size();
    assigned_.assign(k, npos);
    for (;;) {
      Frame& frame = frames[level];
      bool advanced = false;
      if (level < k) {
        depth_ = level + 1;
        while (frame.choice < try_order_.size()) {
          std::size_t ci = try_order_[frame.choice++];
          if (used_[ci]) continue;
          if (++steps_ > budget_) return Result::GaveUp;
          if (assign(level, ci)) {
            used_[ci] = 1;
            assigned_[level] = ci;
            frame.child = ci;
            advanced = true;
            break;
          }
          undo(frame.mark);
        }
      } else if (level == k) {
        if (frame.choice == 0) {
          frame.choice = 1;
          advanced = place_empty_children();
        }
      } else {
        depth_ = level + 1;
        htn::VariableIndex v = free_[level - k - 1];
        const std::vector<htn::ObjectId>& objects = types_.objects((*schema_.variables)[v].type);
        while (frame.choice < objects.size()) {
          if (++steps_ > budget_) return Result::GaveUp;
          if (bind(v, objects[frame.choice++])) {
            advanced = true;
            break;
          }
          undo(frame.mark);
        }
      }
      if (advanced) {
        if (level >= k && level + 1 == k + 1 + free_.size()) return Result::Found;
        ++level;
        frames[level] = Frame{0, trail_.size(), npos};
        continue;
      }
      undo(frame.mark);
      if (level == 0) return Result::NotFound;
      --level;
      Frame& back = frames[level];
      if (level < k && back.child != npos) {
        used_[back.child] = 0;
        assigned_[level] = npos;
        back.child = npos;
      }
      undo(back.mark);
    }
  }

  /// After NotFound without the precondition: the first of the schema's subtasks that no child matches by
  /// itself (npos when each matches some child), shown with what the task's arguments bind.
  std::size_t first_unmatched_subtask(std::string& shown) {
    mode_ = {false, false};
    if (!start()) return npos;
    std::size_t mark = trail_.size();
    for (std::uint32_t s : schema_.network->order) {
      bool matched = false;
      for (std::size_t ci = 0; ci < children_.size() && !matched; ++ci) {
        matched = unify_subtask(s, ci);
        undo(mark);
      }
      if (!matched) {
        const htn::Subtask& subtask = schema_.network->subtasks[s];
        shown = "(" + domain_.tasks[subtask.task].name;
        // Appended, not `" " + show(...)`: GCC 12 at -O3 takes that operator (which inserts into the temporary)
        // for an overlapping copy and warns -Wrestrict (GCC bug 105329).
        for (const htn::Term& t : subtask.arguments) {
          shown += ' ';
          shown += evaluator_.show(t, *schema_.variables, binding_);
        }
        shown += ")";
        return s;
      }
    }
    return npos;
  }

  bool arguments_failed() const { return arguments_failed_; }
  bool count_failed() const { return count_failed_; }
  /// The precondition conjunct that failed deepest in the search (the most complete candidate), shown with
  /// its bindings; parameters that only the precondition binds are left as variables.
  const std::string& failed_condition() const { return failed_condition_; }
  /// Those parameters, e.g. "?x ?y": the condition holds for no value of them.
  const std::string& failed_free_parameters() const { return failed_free_; }
  /// For each child (by its index in the children list) with no action below it: the position it takes.
  const std::vector<std::uint32_t>& placement() const { return placement_; }
  /// After Found: the values of the schema's parameters (its quantified variables unbound).
  const Binding& binding() const { return binding_; }
  /// After Found: for each of the schema's subtasks, the index in the children list of the child it got.
  std::vector<std::size_t> assignment() const {
    std::vector<std::size_t> result(assigned_.size(), npos);
    for (std::size_t level = 0; level < assigned_.size(); ++level) {
      result[schema_.network->order[level]] = assigned_[level];
    }
    return result;
  }

 private:
  // Resets the binding and binds the task's arguments; checks the conjuncts without parameters.
  bool start() {
    depth_ = 0;
    binding_.assign(schema_.variables->size(), htn::none);
    trail_.clear();
    unbound_.clear();
    for (const auto& parameters : schema_.conjunct_parameters) unbound_.push_back(parameters.size());
    if (mode_.precondition) {
      for (std::uint32_t c = 0; c < schema_.conjuncts.size(); ++c) {
        if (unbound_[c] == 0 && !holds(c)) return false;
      }
    }
    if (task_arguments_ != nullptr) {
      const std::vector<htn::Term>& terms = *schema_.task_arguments;
      for (std::size_t i = 0; i < terms.size() && i < task_arguments_->size(); ++i) {
        if (!unify(terms[i], (*task_arguments_)[i])) {
          arguments_failed_ = true;  // meaningful without the precondition only: see Validator::match
          return false;
        }
      }
    }
    return true;
  }

  bool holds(std::uint32_t c) {
    if (evaluator_.holds(*schema_.conjuncts[c], *schema_.variables, binding_, *state_)) {
      // A conjunct true but not believed is not a failure of the precondition: Validator::match tells them apart.
      return !mode_.beliefs ||
             decider_.beliefs->believes(decider_.believer, *schema_.conjuncts[c], *schema_.variables, binding_);
    }
    if (failed_condition_.empty() || depth_ > failure_depth_) {
      failure_depth_ = depth_;
      // With a parameter that only the precondition binds, one conjunct for one value says little: the
      // whole precondition is shown, those parameters left as variables.
      failed_free_.clear();
      for (htn::VariableIndex v : schema_.conjunct_parameters[c]) {
        if (!schema_.fixed[v]) failed_free_ += (failed_free_.empty() ? "" : " ") + (*schema_.variables)[v].name;
      }
      if (failed_free_.empty()) {
        failed_condition_ = evaluator_.culprit(*schema_.conjuncts[c], *schema_.variables, binding_, *state_);
      } else {
        Binding shown = binding_;
        for (htn::VariableIndex v = 0; v < schema_.parameter_count; ++v) {
          if (!schema_.fixed[v]) shown[v] = htn::none;
        }
        failed_condition_ = evaluator_.show(*schema_.precondition, *schema_.variables, shown);
      }
    }
    return false;
  }

  bool bind(htn::VariableIndex v, htn::ObjectId o) {
    if (v >= schema_.parameter_count) return false;  // the reader never lets a subtask name a quantified variable
    binding_[v] = o;
    trail_.push_back(v);
    for (std::uint32_t c : schema_.conjuncts_of[v]) --unbound_[c];
    if (mode_.precondition) {
      for (std::uint32_t c : schema_.conjuncts_of[v]) {
        if (unbound_[c] == 0 && !holds(c)) return false;
      }
    }
    return true;
  }

  void undo(std::size_t mark) {
    while (trail_.size() > mark) {
      htn::VariableIndex v = trail_.back();
      trail_.pop_back();
      binding_[v] = htn::none;
      for (std::uint32_t c : schema_.conjuncts_of[v]) ++unbound_[c];
    }
  }

  bool unify(const htn::Term& term, htn::ObjectId value) {
    if (!term.is_variable()) return term.index == value;
    if (binding_[term.index] != htn::none) return binding_[term.index] == value;
    if (!types_.has_type(value, (*schema_.variables)[term.index].type)) return false;
    return bind(term.index, value);
  }

  bool unify_subtask(std::uint32_t s, std::size_t ci) {
    const htn::Subtask& subtask = schema_.network->subtasks[s];
    const Node& child = nodes_[children_[ci]];
    if (child.task != subtask.task || child.arguments.size() != subtask.arguments.size()) return false;
    for (std::size_t j = 0; j < subtask.arguments.size(); ++j) {
      if (!unify(subtask.arguments[j], child.arguments[j])) return false;
    }
    return true;
  }

  // Children are tried in the order of their actions, those without actions last: in a totally ordered
  // plan the first candidate is then the right one.
  void order_children() {
    try_order_.resize(children_.size());
    std::iota(try_order_.begin(), try_order_.end(), std::size_t{0});
    std::stable_sort(try_order_.begin(), try_order_.end(), [&](std::size_t a, std::size_t b) {
      return nodes_[children_[a]].first < nodes_[children_[b]].first;
    });
  }

  bool assign(std::size_t level, std::size_t ci) {
    std::uint32_t s = schema_.network->order[level];
    if (!unify_subtask(s, ci)) return false;
    if (!mode_.ordering) return true;
    const Node& child = nodes_[children_[ci]];
    if (child.empty()) return true;
    for (std::size_t l = 0; l < level; ++l) {
      std::uint32_t other = schema_.network->order[l];
      const Node& sibling = nodes_[children_[assigned_[l]]];
      if (sibling.empty()) continue;
      if (schema_.before[other][s] && !(sibling.last < child.first)) return false;
      if (schema_.before[s][other] && !(child.last < sibling.first)) return false;
    }
    return true;
  }

  // Every child without actions takes the earliest position after its ordered predecessors; it must not
  // pass its ordered successors. Then the parameters still unbound are the free ones of the next levels.
  bool place_empty_children() {
    const std::vector<std::uint32_t>& order = schema_.network->order;
    placement_.assign(children_.size(), nowhere);
    for (std::size_t i = 0; i < order.size(); ++i) {
      const Node& child = nodes_[children_[assigned_[i]]];
      if (!child.empty()) continue;
      std::uint32_t lo = bounds_.lo, hi = bounds_.hi;
      if (mode_.ordering) {
        for (std::size_t l = 0; l < order.size(); ++l) {
          const Node& sibling = nodes_[children_[assigned_[l]]];
          if (l == i || sibling.empty()) continue;
          if (schema_.before[order[l]][order[i]]) lo = std::max(lo, sibling.last + 1);
          if (schema_.before[order[i]][order[l]]) hi = std::min(hi, sibling.first);
        }
        if (lo > hi) return false;
      }
      placement_[assigned_[i]] = lo;
    }
    free_.clear();
    for (htn::VariableIndex v = 0; v < schema_.parameter_count; ++v) {
      if (binding_[v] == htn::none) free_.push_back(v);
    }
    return true;
  }

  const htn::Domain& domain_;
  const std::vector<Node>& nodes_;
  const TypeTable& types_;
  const Evaluator& evaluator_;
  const Schema& schema_;
  const std::vector<htn::ObjectId>* task_arguments_;
  const std::vector<NodeIndex>& children_;
  Bounds bounds_;
  const State* state_;
  Decider decider_;
  Mode mode_;
  std::uint64_t budget_;
  std::uint64_t steps_ = 0;

  Binding binding_;
  std::vector<htn::VariableIndex> trail_;
  std::vector<std::size_t> unbound_;  // by conjunct: parameters not yet bound
  std::vector<std::size_t> try_order_;
  std::vector<char> used_;
  std::vector<std::size_t> assigned_;  // by level: the child list index
  std::vector<htn::VariableIndex> free_;
  std::vector<std::uint32_t> placement_;
  std::string failed_condition_;
  std::string failed_free_;
  std::size_t depth_ = 0;  // the search level being tried, 0 for the task's arguments
  std::size_t failure_depth_ = 0;
  bool arguments_failed_ = false;
  bool count_failed_ = false;
};

class Validator {
 public:
  Validator(const htn::Domain& domain, const htn::Problem& problem, const Plan& plan, const ValidationOptions& options)
      : domain_(domain),
        problem_(problem),
        plan_(plan),
        options_(options),
        types_(domain, problem),
        evaluator_(domain, problem, types_),
        schemas_(domain.methods.size()) {}

  ValidationReport run() {
    bool htn = problem_.initial_network.has_value();
    check_names();
    build_nodes(htn);
    if (htn) {
      link();
      check_usage();
      compute_spans();
    } else if (!plan_.root.empty() || !plan_.decompositions.empty()) {
      report_.diagnostics.push_back({plan_location(),
                                     "the problem has no ':htn' section: the plan's decomposition is not checked",
                                     {},
                                     core::Severity::Warning});
    }
    execute(htn);
    check_annotations();
    if (report_.error_count > options_.max_errors) {
      std::size_t more = report_.error_count - options_.max_errors;
      report_.diagnostics.push_back(unplaced(fmt::format("{} more error{} not listed", more, more == 1 ? "" : "s")));
    }
    return std::move(report_);
  }

 private:
  // ---- diagnostics ------------------------------------------------------------------------------------

  core::SourceLocation plan_location() const { return {plan_.file, 0, 0}; }

  // A note at no place in particular, set field by field: as a braced temporary (`{{}, text, {}, Note}`) GCC
  // 12.2 at -O3 warns that destroying the file name of its empty location may read it uninitialised
  // (-Wmaybe-uninitialized inside std::string, a false positive: the name is a value-initialised string).
  static core::Diagnostic unplaced(std::string message) {
    core::Diagnostic note;
    note.message = std::move(message);
    note.severity = core::Severity::Note;
    return note;
  }

  // The note of the action that stops the execution, built as unplaced() is, for the same warning.
  static std::vector<core::DiagnosticNote> not_executed_further() {
    std::vector<core::DiagnosticNote> notes(1);
    notes[0].message = "the plan is not executed further: the actions after it and the goal are not checked";
    return notes;
  }

  core::SourceLocation location(NodeIndex n) const {
    const Node& node = nodes_[n];
    const core::SourceLocation& at =
        node.is_action ? plan_.actions[node.index].location : plan_.decompositions[node.index].location;
    return at.file.empty() ? plan_location() : at;
  }

  StepId id(NodeIndex n) const {
    const Node& node = nodes_[n];
    return node.is_action ? plan_.actions[node.index].id : plan_.decompositions[node.index].id;
  }

  // `action 3 (drive truck-0 a b)` or `task 12 (deliver p0 l1)`.
  std::string describe(NodeIndex n) const {
    const Node& node = nodes_[n];
    const std::string& name = node.is_action ? plan_.actions[node.index].name : plan_.decompositions[node.index].task;
    const std::vector<std::string>& arguments =
        node.is_action ? plan_.actions[node.index].arguments : plan_.decompositions[node.index].arguments;
    std::string text = fmt::format("{} {} ({}", node.is_action ? "action" : "task", id(n), name);
    for (const std::string& argument : arguments) text += " " + argument;
    return text + ")";
  }

  void error(core::SourceLocation where, std::string message, std::vector<core::DiagnosticNote> notes = {}) {
    if (++report_.error_count > options_.max_errors) return;
    report_.diagnostics.push_back({std::move(where), std::move(message), std::move(notes), core::Severity::Error});
  }

  void error(NodeIndex n, const std::string& message, std::vector<core::DiagnosticNote> notes = {}) {
    error(location(n), describe(n) + ": " + message, std::move(notes));
  }

  void root_error(const std::string& message, std::vector<core::DiagnosticNote> notes = {}) {
    error(plan_.root_location.file.empty() ? plan_location() : plan_.root_location, "root: " + message,
          std::move(notes));
  }

  // ---- the annotations: costs, penalties and the schedule ---------------------------------------------

  // The costs, penalties and schedule a plan states are recomputed from its actions alone, as the planner
  // annotates the plan it writes (plan::annotate_streams: nothing of the search), and must agree within
  // annotation_tolerance. Only a plan whose actions are all the domain's, with objects of the right types, can
  // be annotated; the errors that say why not are reported already.
  void check_annotations() {
    if (!plan_.annotated) return;
    for (std::size_t i = 0; i < plan_.actions.size(); ++i) {
      if (!nodes_[i].ok || nodes_[i].duplicate) return;
    }
    Plan recomputed;
    recomputed.actions = plan_.actions;
    try {
      annotate_streams(domain_, problem_, recomputed);
    } catch (const core::InputError& bad) {
      // A cost the problem gives no value for, or a negative one: the inputs' fault, reported as they are.
      const core::Diagnostic& d = bad.diagnostic();
      error(d.location, d.message, d.notes);
      return;
    }
    auto where = [&](const core::SourceLocation& at) { return at.file.empty() ? plan_location() : at; };
    auto differs = [](double stated, double actual) {
      return std::abs(stated - actual) > annotation_tolerance * (1 + std::abs(actual) * 1e-3);
    };
    auto check = [&](const core::SourceLocation& at, double stated, double actual, const std::string& message) {
      if (plan_.states(at) && differs(stated, actual)) error(where(at), message);
    };
    check(plan_.cost_location, plan_.cost, recomputed.cost,
          fmt::format("the plan states cost {} but its actions{} cost {}", format_number(plan_.cost),
                      domain_.rules.empty() ? "" : " and penalties", format_number(recomputed.cost)));
    check(plan_.action_cost_location, plan_.action_cost, recomputed.action_cost,
          fmt::format("the plan states action-cost {} but its actions cost {}", format_number(plan_.action_cost),
                      format_number(recomputed.action_cost)));
    for (const RulePenalty& stated : plan_.penalties) {
      auto rule = std::find_if(recomputed.penalties.begin(), recomputed.penalties.end(),
                               [&](const RulePenalty& p) { return p.rule == stated.rule; });
      if (rule == recomputed.penalties.end()) {
        if (plan_.states(stated.location)) {
          error(where(stated.location), fmt::format("the plan states a penalty for '{}', which is not a social "
                                                    "rule of domain {}",
                                                    stated.rule, domain_.name));
        }
        continue;
      }
      check(stated.location, stated.penalty, rule->penalty,
            fmt::format("the plan states penalty {} for social rule {} but its actions incur {}",
                        format_number(stated.penalty), stated.rule, format_number(rule->penalty)));
    }
    check(plan_.makespan_location, plan_.makespan, recomputed.makespan,
          fmt::format("the plan states makespan {} but its earliest schedule ends at {}", format_number(plan_.makespan),
                      format_number(recomputed.makespan)));
    for (std::size_t i = 0; i < plan_.actions.size(); ++i) {
      const Action& stated = plan_.actions[i];
      const Action& actual = recomputed.actions[i];
      auto n_i = static_cast<NodeIndex>(i);
      auto number = [&](const core::SourceLocation& at, std::string_view key, double stated_value, double actual_value,
                        std::string_view truth) {
        if (!plan_.states(at) || !differs(stated_value, actual_value)) return;
        error(at.file.empty() ? location(n_i) : at,
              fmt::format("{}: the plan states {}={} but {} {}", describe(n_i), key, format_number(stated_value), truth,
                          format_number(actual_value)));
      };
      number(stated.cost_location, "cost", stated.cost, actual.cost, "the action costs");
      number(stated.duration_location, "duration", stated.duration, actual.duration, "the action lasts");
      number(stated.start_location, "start", stated.start, actual.start, "the earliest schedule starts it at");
      number(stated.end_location, "end", stated.end, actual.end, "the earliest schedule ends it at");
    }
  }

  // ---- names, ids and signatures ----------------------------------------------------------------------

  void check_names() {
    if (!plan_.domain.empty() && lowercase(plan_.domain) != lowercase(domain_.name)) {
      error(plan_location(),
            fmt::format("the plan is for domain {}, but the domain is {}", plan_.domain, domain_.name));
    }
    if (!plan_.problem.empty() && lowercase(plan_.problem) != lowercase(problem_.name)) {
      error(plan_location(),
            fmt::format("the plan is for problem {}, but the problem is {}", plan_.problem, problem_.name));
    }
  }

  // Without an initial task network the decompositions are not looked at at all.
  void build_nodes(bool htn) {
    nodes_.reserve(plan_.actions.size() + plan_.decompositions.size());
    for (std::size_t i = 0; i < plan_.actions.size(); ++i) {
      Node node;
      node.index = i;
      node.first = node.last = static_cast<std::uint32_t>(i);
      add_node(std::move(node), plan_.actions[i].id);
    }
    for (std::size_t i = 0; htn && i < plan_.decompositions.size(); ++i) {
      Node node;
      node.is_action = false;
      node.index = i;
      add_node(std::move(node), plan_.decompositions[i].id);
    }
  }

  void add_node(Node node, StepId step) {
    auto n = static_cast<NodeIndex>(nodes_.size());
    bool is_action = node.is_action;
    nodes_.push_back(std::move(node));
    auto [found, inserted] = index_.emplace(step, n);
    if (!inserted) {
      nodes_[n].duplicate = true;
      error(n, fmt::format("id {} is already used by {}", step, describe(found->second)));
    }
    if (is_action) {
      resolve_action(n);
    } else {
      resolve_task(n);
    }
  }

  bool resolve_arguments(NodeIndex n, const std::vector<std::string>& arguments, const htn::Task& task,
                         std::string_view what) {
    if (arguments.size() != task.parameter_types.size()) {
      error(n, fmt::format("{} {} takes {}, given {}", what, task.name, plural(task.parameter_types.size(), "argument"),
                           arguments.size()));
      return false;
    }
    std::vector<htn::ObjectId> objects;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
      std::optional<htn::ObjectId> object = problem_.find_object(arguments[i]);
      if (!object) {
        error(n, fmt::format("unknown object '{}'", arguments[i]));
        return false;
      }
      if (!types_.has_type(*object, task.parameter_types[i])) {
        error(n, fmt::format("argument {} ({}) is not of type {}", i + 1, arguments[i],
                             domain_.types[task.parameter_types[i]].name));
        return false;
      }
      objects.push_back(*object);
    }
    nodes_[n].arguments = std::move(objects);
    return true;
  }

  void resolve_action(NodeIndex n) {
    const Action& action = plan_.actions[nodes_[n].index];
    std::optional<htn::TaskId> task = domain_.find_task(action.name);
    if (!task) {
      error(n, fmt::format("unknown action '{}'", action.name));
      return;
    }
    if (!domain_.tasks[*task].primitive) {
      error(n, fmt::format("{} is a compound task, not an action", action.name));
      return;
    }
    nodes_[n].task = *task;
    nodes_[n].ok = resolve_arguments(n, action.arguments, domain_.tasks[*task], "action");
  }

  void resolve_task(NodeIndex n) {
    const Decomposition& d = plan_.decompositions[nodes_[n].index];
    std::optional<htn::TaskId> task = domain_.find_task(d.task);
    if (!task) {
      error(n, fmt::format("unknown task '{}'", d.task));
      return;
    }
    if (domain_.tasks[*task].primitive) {
      error(n, fmt::format("{} is an action, not a compound task", d.task));
      return;
    }
    nodes_[n].task = *task;
    if (!resolve_arguments(n, d.arguments, domain_.tasks[*task], "task")) return;
    nodes_[n].ok = true;
    std::optional<htn::MethodId> method = domain_.find_method(d.method);
    if (!method) {
      error(n, fmt::format("unknown method '{}'", d.method));
      return;
    }
    const htn::Method& m = domain_.methods[*method];
    if (m.task != *task) {
      error(n, fmt::format("method {} is for task {}, not {}", m.name, domain_.tasks[m.task].name, d.task),
            {{m.location, fmt::format("method {} is declared here", m.name)}});
      return;
    }
    nodes_[n].method = *method;
  }

  // ---- the decomposition's structure ------------------------------------------------------------------

  void link() {
    for (StepId step : plan_.root) {
      auto found = index_.find(step);
      if (found == index_.end()) {
        root_error(fmt::format("unknown task id {}", step));
        root_complete_ = false;
        continue;
      }
      root_children_.push_back(found->second);
      nodes_[found->second].users.push_back(no_node);
    }
    for (NodeIndex n = 0; n < nodes_.size(); ++n) {
      if (nodes_[n].is_action || nodes_[n].duplicate) continue;
      for (StepId step : plan_.decompositions[nodes_[n].index].subtasks) {
        auto found = index_.find(step);
        if (found == index_.end()) {
          error(n, fmt::format("unknown subtask id {}", step));
          nodes_[n].children_complete = false;
          continue;
        }
        nodes_[n].children.push_back(found->second);
        nodes_[found->second].users.push_back(n);
      }
    }
  }

  void check_usage() {
    for (NodeIndex n = 0; n < nodes_.size(); ++n) {
      const Node& node = nodes_[n];
      if (node.duplicate) continue;
      if (node.users.empty()) {
        // A communication action (HATP perspective taking) is inserted by the planner, not decomposed.
        if (node.is_action && node.ok && domain_.actions[domain_.tasks[node.task].action].communication) continue;
        error(n, "not part of the decomposition (neither in root nor a subtask of any task)");
      } else if (node.users.size() > 1) {
        constexpr std::size_t shown = 12;
        std::string where;
        for (std::size_t i = 0; i < node.users.size() && i < shown; ++i) {
          if (i > 0) where += i + 1 == node.users.size() ? " and " : ", ";
          where += node.users[i] == no_node ? std::string("in root") : fmt::format("in task {}", id(node.users[i]));
        }
        if (node.users.size() > shown) where += ", ...";
        error(n, fmt::format("used {} times ({}); each action and task must be used once", node.users.size(), where));
      }
    }
  }

  // Depth-first with an explicit stack: the positions of the actions below every task, the order in which
  // tasks are first reached (parents before children), and cycles.
  void compute_spans() {
    std::vector<char> colour(nodes_.size(), 0);  // 0 new, 1 on the stack, 2 done
    std::vector<std::pair<NodeIndex, std::size_t>> stack;
    auto visit = [&](NodeIndex start) {
      if (colour[start] != 0) return;
      colour[start] = 1;
      stack.emplace_back(start, 0);
      if (!nodes_[start].is_action) discovery_.push_back(start);
      while (!stack.empty()) {
        auto [n, next] = stack.back();
        Node& node = nodes_[n];
        if (next < node.children.size()) {
          ++stack.back().second;
          NodeIndex c = node.children[next];
          if (colour[c] == 1) {
            error(n, fmt::format("subtask {} is also one of its ancestors (a cycle of subtasks)", id(c)));
            node.broken = true;
          } else if (colour[c] == 0) {
            colour[c] = 1;
            stack.emplace_back(c, 0);
            if (!nodes_[c].is_action) discovery_.push_back(c);
          }
          continue;
        }
        for (NodeIndex c : node.children) {
          const Node& child = nodes_[c];
          if (colour[c] != 2 || child.empty()) continue;
          node.first = std::min(node.first, child.first);
          node.last = node.last == nowhere ? child.last : std::max(node.last, child.last);
        }
        colour[n] = 2;
        stack.pop_back();
      }
    };
    for (NodeIndex c : root_children_) visit(c);
    for (NodeIndex n = 0; n < nodes_.size(); ++n) {
      if (!nodes_[n].duplicate) visit(n);
    }
  }

  // ---- execution and matching, in the order of the action sequence ------------------------------------

  void execute(bool htn) {
    auto n = static_cast<std::uint32_t>(plan_.actions.size());
    pending_.assign(n + 1, {});
    if (htn) {
      for (NodeIndex t : discovery_) {
        if (!nodes_[t].empty()) pending_[nodes_[t].first].push_back(t);
      }
    }
    State state(problem_.init);
    detail::BeliefTracker beliefs(domain_, problem_, types_, state);
    bool known = true;  // false once an action could not be executed
    Binding binding;
    const detail::BeliefTracker* checked_beliefs = beliefs.active() && options_.beliefs ? &beliefs : nullptr;
    for (std::uint32_t p = 0;; ++p) {
      if (htn && p == 0) match_root(state);
      for (std::size_t q = 0; q < pending_[p].size(); ++q) {
        match_task(pending_[p][q], p, known ? &state : nullptr, known ? checked_beliefs : nullptr);
      }
      if (p == n) break;
      if (!known) continue;
      const Node& node = nodes_[p];
      if (!node.ok) {
        known = false;
        continue;
      }
      const htn::Action& action = domain_.actions[domain_.tasks[node.task].action];
      binding.assign(action.variables.size(), htn::none);
      std::copy(node.arguments.begin(), node.arguments.end(), binding.begin());
      if (!evaluator_.holds(action.precondition, action.variables, binding, state)) {
        error(p,
              fmt::format("precondition {} does not hold",
                          evaluator_.culprit(action.precondition, action.variables, binding, state)),
              not_executed_further());
        known = false;
        continue;
      }
      if (beliefs.active() && options_.beliefs) {
        if (std::string why = beliefs.unbelieved(action, binding); !why.empty()) {
          error(p, fmt::format("its actor does not believe its precondition: {}", why), not_executed_further());
          known = false;
          continue;
        }
      }
      evaluator_.apply(action, binding, state);
      if (beliefs.active()) beliefs.after(action, binding, state);
      report_.executed_actions = p + 1;
    }
    if (known) check_goal(state);
    // Tasks without actions whose position no parent could give, and tasks outside the decomposition.
    for (NodeIndex t : discovery_) {
      if (!nodes_[t].checked) match_task(t, nowhere, nullptr, nullptr);
    }
  }

  void check_goal(const State& state) {
    Binding binding(problem_.goal_variables.size(), htn::none);
    if (evaluator_.holds(problem_.goal, problem_.goal_variables, binding, state)) return;
    error(plan_location(),
          fmt::format("goal {} does not hold in the final state",
                      evaluator_.culprit(problem_.goal, problem_.goal_variables, binding, state)),
          {{problem_.goal.location, "the goal is defined here"}});
  }

  enum class Verdict { Ok, Unbelieved, Precondition, Ordering, Structure, Count, Arguments, GaveUp };

  struct Outcome {
    Verdict verdict = Verdict::Ok;
    std::vector<std::uint32_t> placement;  // empty unless the children's positions are known
    std::string condition;                 // Precondition: the part that failed; Unbelieved: why it is not believed
    std::string free_parameters;           // Precondition, Unbelieved: the parameters it failed for every value of
    std::string unmatched;                 // Structure: a subtask no child matches, shown
    std::size_t unmatched_index = npos;
    std::vector<std::size_t> assignment;  // Ordering: a match of the subtasks that ignores the order
  };

  // Tries with everything, then without the decider's beliefs, then without the precondition, then without
  // the ordering, so that a failure is reported for the first thing that breaks it.
  Outcome match(const Schema& schema, const std::vector<htn::ObjectId>* task_arguments,
                const std::vector<NodeIndex>& children, Bounds bounds, const State* state, Decider decider = {}) {
    Outcome outcome;
    auto search = [&](Mode mode) {
      return Search(domain_, nodes_, types_, evaluator_, schema, task_arguments, children, bounds, state, decider, mode,
                    options_.max_binding_steps);
    };
    auto verdict = [&](Verdict v) {
      outcome.verdict = v;
      return outcome;
    };
    bool beliefs = decider.beliefs != nullptr && state != nullptr;
    Search full = search({true, true, beliefs});
    Search::Result result = full.run();
    if (result == Search::Result::Found) {
      outcome.placement = full.placement();
      return verdict(Verdict::Ok);
    }
    if (result == Search::Result::GaveUp) return verdict(Verdict::GaveUp);
    // The precondition's failures are those of a search on the truth alone: the beliefs prune other branches.
    std::optional<Search> truth;
    if (beliefs) {
      truth.emplace(search({true, true}));
      result = truth->run();
      if (result == Search::Result::GaveUp) return verdict(Verdict::GaveUp);
      if (result == Search::Result::Found) {
        // Why not, for the binding the truth allows.
        outcome.placement = truth->placement();
        Binding binding = truth->binding();
        outcome.condition =
            decider.beliefs->unbelieved(decider.believer, *schema.precondition, *schema.variables, binding);
        outcome.free_parameters = unfixed_parameters(schema);
        return verdict(Verdict::Unbelieved);
      }
    }
    const Search& precondition = truth ? *truth : full;
    // Without a state the first search did not check the precondition: it already is the structural one.
    std::optional<Search> structural;
    const Search* basis = &precondition;
    if (state != nullptr) {
      structural.emplace(search({false, true}));
      result = structural->run();
      if (result == Search::Result::GaveUp) return verdict(Verdict::GaveUp);
      if (result == Search::Result::Found) {
        outcome.placement = structural->placement();
        outcome.condition = precondition.failed_condition();
        outcome.free_parameters = precondition.failed_free_parameters();
        return verdict(Verdict::Precondition);
      }
      basis = &*structural;
    }
    if (basis->arguments_failed()) return verdict(Verdict::Arguments);
    if (basis->count_failed()) return verdict(Verdict::Count);
    Search unordered = search({false, false});
    result = unordered.run();
    if (result == Search::Result::GaveUp) return verdict(Verdict::GaveUp);
    if (result == Search::Result::Found) {
      outcome.assignment = unordered.assignment();
      return verdict(Verdict::Ordering);
    }
    Search probe = search({false, false});
    outcome.unmatched_index = probe.first_unmatched_subtask(outcome.unmatched);
    return verdict(Verdict::Structure);
  }

  const Schema& method_schema(htn::MethodId m) {
    if (!schemas_[m]) {
      const htn::Method& method = domain_.methods[m];
      schemas_[m] = make_schema(method.network.variables, method.network.parameter_count, &method.task_arguments,
                                method.network, method.precondition);
    }
    return *schemas_[m];
  }

  // `subtask 4` or `subtasks 4 5`; long lists are cut (a root may have hundreds of tasks).
  std::string ids(std::string_view word, const std::vector<NodeIndex>& children) const {
    constexpr std::size_t shown = 12;
    std::string text(word);
    if (children.size() != 1) text += 's';
    for (std::size_t i = 0; i < children.size() && i < shown; ++i) text += fmt::format(" {}", id(children[i]));
    if (children.size() > shown) text += fmt::format(" ... ({} in all)", children.size());
    return text;
  }

  // For an Ordering verdict: one ordering constraint that the children's actions break, under a match of
  // the subtasks that ignores the order. `what` is "subtask" or "task".
  std::string broken_order(const Schema& schema, const std::vector<NodeIndex>& children,
                           const std::vector<std::size_t>& assignment, Bounds bounds, std::string_view what) const {
    std::size_t k = assignment.size();
    for (std::size_t a = 0; a < k; ++a) {
      for (std::size_t b = 0; b < k; ++b) {
        if (!schema.before[a][b]) continue;
        const Node& first = nodes_[children[assignment[a]]];
        const Node& second = nodes_[children[assignment[b]]];
        if (!first.empty() && !second.empty() && !(first.last < second.first)) {
          return fmt::format("{} {} must come before {} {}", what, id(children[assignment[a]]), what,
                             id(children[assignment[b]]));
        }
      }
    }
    for (std::size_t e = 0; e < k; ++e) {
      if (!nodes_[children[assignment[e]]].empty()) continue;
      std::uint32_t lo = bounds.lo, hi = bounds.hi;
      for (std::size_t o = 0; o < k; ++o) {
        const Node& other = nodes_[children[assignment[o]]];
        if (o == e || other.empty()) continue;
        if (schema.before[o][e]) lo = std::max(lo, other.last + 1);
        if (schema.before[e][o]) hi = std::min(hi, other.first);
      }
      if (lo > hi) {
        return fmt::format("{} {} has no action, and no place between the {}s it must follow and precede", what,
                           id(children[assignment[e]]), what);
      }
    }
    return {};
  }

  // The parameters that only the precondition binds, e.g. "?x ?y".
  static std::string unfixed_parameters(const Schema& schema) {
    std::vector<char> seen(schema.parameter_count, 0);
    for (const auto& parameters : schema.conjunct_parameters) {
      for (htn::VariableIndex v : parameters) {
        if (!schema.fixed[v]) seen[v] = 1;
      }
    }
    std::string names;
    for (htn::VariableIndex v = 0; v < schema.parameter_count; ++v) {
      if (seen[v]) names += (names.empty() ? "" : " ") + (*schema.variables)[v].name;
    }
    return names;
  }

  // The believer that decides `method` for the task `node`, when beliefs are checked.
  static Decider decider_of(const Node& node, const htn::Method& method, const detail::BeliefTracker* beliefs) {
    if (beliefs == nullptr || !method.decider) return {};
    for (std::size_t i = 0; i < method.task_arguments.size() && i < node.arguments.size(); ++i) {
      const htn::Term& t = method.task_arguments[i];
      if (!t.is_variable() || t.index != *method.decider) continue;
      std::size_t b = beliefs->believer(node.arguments[i]);
      return b == detail::BeliefTracker::no_believer ? Decider{} : Decider{beliefs, b};
    }
    return {};
  }

  static std::string for_any(const std::string& parameters) {
    return parameters.empty() ? std::string() : " for any " + parameters;
  }

  static std::string_view are(const std::vector<NodeIndex>& children) { return children.size() == 1 ? "is" : "are"; }

  std::string show_task(const htn::Method& method) const {
    std::string text = "(" + domain_.tasks[method.task].name;
    for (const htn::Term& t : method.task_arguments) {
      if (t.is_variable()) {
        const htn::Variable& v = method.network.variables[t.index];
        text += fmt::format(" {} - {}", v.name, domain_.types[v.type].name);
      } else {
        text += " " + problem_.objects[t.index].name;
      }
    }
    return text + ")";
  }

  bool children_usable(const std::vector<NodeIndex>& children) const {
    return std::all_of(children.begin(), children.end(), [&](NodeIndex c) { return nodes_[c].ok; });
  }

  // Queues the children without actions at the positions the parent's match gave them.
  void place(const std::vector<NodeIndex>& children, const std::vector<std::uint32_t>& placement, std::uint32_t from) {
    for (std::size_t i = 0; i < children.size() && i < placement.size(); ++i) {
      NodeIndex c = children[i];
      if (placement[i] == nowhere || nodes_[c].is_action || nodes_[c].checked || placed_.contains(c)) continue;
      placed_.insert(c);
      pending_[std::max(placement[i], from)].push_back(c);
    }
  }

  // `state` and `beliefs` (null: not checked) are those just before the position.
  void match_task(NodeIndex t, std::uint32_t position, const State* state, const detail::BeliefTracker* beliefs) {
    Node& node = nodes_[t];
    if (node.checked) return;
    node.checked = true;
    if (!node.ok || node.method == htn::none || node.broken || !node.children_complete ||
        !children_usable(node.children)) {
      return;
    }
    const htn::Method& method = domain_.methods[node.method];
    Bounds bounds = node.empty() ? Bounds{position, position} : Bounds{node.first, node.last + 1};
    if (position == nowhere) state = nullptr;
    Outcome outcome = match(method_schema(node.method), &node.arguments, node.children, bounds, state,
                            decider_of(node, method, beliefs));
    const std::string subtasks =
        node.children.empty() ? std::string("without subtasks") : "into " + ids("subtask", node.children);
    switch (outcome.verdict) {
      case Verdict::Ok: break;
      case Verdict::Unbelieved:
        error(t, fmt::format("its decider does not believe the precondition of method {}{}: {}", method.name,
                             for_any(outcome.free_parameters), outcome.condition));
        break;
      case Verdict::Precondition:
        error(t, outcome.condition.empty()
                     ? fmt::format("the precondition of method {} holds for no binding of its variables", method.name)
                     : fmt::format("precondition {} of method {} does not hold{}", outcome.condition, method.name,
                                   for_any(outcome.free_parameters)));
        break;
      case Verdict::Ordering:
        error(t,
              fmt::format("{} {} not in an order that method {} allows", ids("subtask", node.children),
                          are(node.children), method.name),
              {{method.location,
                broken_order(method_schema(node.method), node.children, outcome.assignment, bounds, "subtask")}});
        break;
      case Verdict::Count:
        error(t, fmt::format("method {} does not decompose it {}", method.name, subtasks),
              {{method.location,
                fmt::format("method {} has {}", method.name, plural(method.network.subtasks.size(), "subtask"))}});
        break;
      case Verdict::Structure: {
        std::vector<core::DiagnosticNote> notes;
        if (outcome.unmatched_index != npos) {
          notes.push_back({method.network.subtasks[outcome.unmatched_index].location,
                           fmt::format("no subtask matches {}", outcome.unmatched)});
        } else {
          notes.push_back({method.location, fmt::format("each subtask of method {} matches some subtask, but not "
                                                        "one to one",
                                                        method.name)});
        }
        error(t, fmt::format("method {} does not decompose it {}", method.name, subtasks), std::move(notes));
        break;
      }
      case Verdict::Arguments:
        error(t, fmt::format("method {} does not apply to it", method.name),
              {{method.location, fmt::format("method {} decomposes {}", method.name, show_task(method))}});
        break;
      case Verdict::GaveUp:
        error(t, fmt::format("gave up matching method {} after {} candidate bindings", method.name,
                             options_.max_binding_steps));
        break;
    }
    if (position != nowhere && !outcome.placement.empty()) place(node.children, outcome.placement, position);
  }

  void match_root(const State& state) {
    const htn::TaskNetwork& network = *problem_.initial_network;
    if (!root_complete_ || !children_usable(root_children_)) return;
    root_schema_ = make_schema(network.variables, network.parameter_count, nullptr, network, network.constraints);
    auto n = static_cast<std::uint32_t>(plan_.actions.size());
    Outcome outcome = match(*root_schema_, nullptr, root_children_, Bounds{0, n}, &state);
    switch (outcome.verdict) {
      case Verdict::Ok:
      case Verdict::Unbelieved: break;  // root has no decider
      case Verdict::Precondition:
        root_error(outcome.condition.empty()
                       ? std::string("the constraints of the initial task network hold for no binding")
                       : fmt::format("constraint {} of the initial task network does not hold{}", outcome.condition,
                                     for_any(outcome.free_parameters)));
        break;
      case Verdict::Ordering:
        root_error(
            fmt::format("{} {} not in an order that the initial task network allows", ids("task", root_children_),
                        are(root_children_)),
            {{problem_.location, broken_order(*root_schema_, root_children_, outcome.assignment,
                                              Bounds{0, static_cast<std::uint32_t>(plan_.actions.size())}, "task")}});
        break;
      case Verdict::Count:
      case Verdict::Structure:
      case Verdict::Arguments: {
        std::vector<core::DiagnosticNote> notes;
        if (outcome.verdict == Verdict::Count) {
          notes.push_back({problem_.location,
                           fmt::format("the initial task network has {}", plural(network.subtasks.size(), "task"))});
        } else if (outcome.unmatched_index != npos) {
          notes.push_back({network.subtasks[outcome.unmatched_index].location,
                           fmt::format("no task matches {}", outcome.unmatched)});
        } else {
          notes.push_back({problem_.location,
                           "each task of the initial task network matches some task of root, "
                           "but not one to one"});
        }
        root_error(root_children_.empty()
                       ? std::string("an empty root does not match the initial task network")
                       : fmt::format("{} {} not match the initial task network", ids("task", root_children_),
                                     root_children_.size() == 1 ? "does" : "do"),
                   std::move(notes));
        break;
      }
      case Verdict::GaveUp:
        root_error(fmt::format("gave up matching the initial task network after {} candidate bindings",
                               options_.max_binding_steps));
        break;
    }
    if (!outcome.placement.empty()) place(root_children_, outcome.placement, 0);
  }

  const htn::Domain& domain_;
  const htn::Problem& problem_;
  const Plan& plan_;
  const ValidationOptions& options_;
  TypeTable types_;
  Evaluator evaluator_;
  std::vector<std::unique_ptr<Schema>> schemas_;
  std::unique_ptr<Schema> root_schema_;

  std::vector<Node> nodes_;  // the actions in plan order, then the decompositions
  std::unordered_map<StepId, NodeIndex> index_;
  std::vector<NodeIndex> root_children_;
  bool root_complete_ = true;
  std::vector<NodeIndex> discovery_;
  std::unordered_set<NodeIndex> placed_;
  std::vector<std::vector<NodeIndex>> pending_;  // by position: the tasks to match in the state there
  ValidationReport report_;
};

}  // namespace

ValidationReport validate(const htn::Domain& domain, const htn::Problem& problem, const Plan& plan,
                          const ValidationOptions& options) {
  return Validator(domain, problem, plan, options).run();
}

}  // namespace saphari::plan
