#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <functional>
#include <map>
#include <set>
#include <tuple>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/edit_distance.hpp"
#include "saphari/htn/hddl.hpp"
#include "sexpr.hpp"

namespace saphari::htn {
namespace {

using detail::SExpr;

std::string lowercase(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

bool is_keyword(const SExpr& e, std::string_view keyword) { return e.is_atom() && lowercase(e.text) == keyword; }

using core::edit_distance;

template <typename Map>
std::string suggestion(const Map& names, std::string_view wanted) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, wanted.size() / 3) + 1;
  for (const auto& [name, id] : names) {
    std::size_t distance = edit_distance(lowercase(name), lowercase(wanted));
    if (distance < best_distance || (distance == best_distance && !best.empty() && name < best)) {
      best_distance = distance;
      best = name;
    }
  }
  return best.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", best);
}

// A decimal number as PDDL writes it: `3`, `2.5`, `-1`, `3.`; no exponent, no leading '+' or '.'.
bool is_number_text(std::string_view text) {
  std::size_t i = text.starts_with('-') ? 1 : 0;
  std::size_t digits = i;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  if (i == digits) return false;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  }
  return i == text.size();
}

const char* const rule_kinds = "'wasted-time', 'undesired-sequence', 'effort-balance' or 'crossed-links'";

// The state shared by the domain and problem readers: the file name for diagnostics and helpers to check
// the shape of expressions.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  core::SourceLocation where(const SExpr& e) const { return {file_, e.line, e.column}; }

  [[noreturn]] void fail(const SExpr& e, const std::string& message) const {
    throw core::InputError(where(e), message);
  }

  const SExpr& expect_list(const SExpr& e, std::string_view what) const {
    if (!e.is_list) fail(e, fmt::format("expected {}, found '{}'", what, e.text));
    return e;
  }

  std::string_view expect_name(const SExpr& e, std::string_view what) const {
    if (e.is_list) fail(e, fmt::format("expected {}, found a list", what));
    if (e.text.empty() || e.text[0] == '?' || e.text[0] == ':') {
      fail(e, fmt::format("expected {}, found '{}'", what, e.text));
    }
    return e.text;
  }

  // The value of a number literal; none when `e` is not one. Throws for a number too large for a double.
  std::optional<double> number(const SExpr& e) const {
    if (e.is_list || !is_number_text(e.text)) return std::nullopt;
    double value = 0;
    // from_chars, unlike strtod, ignores the locale: "2.5" is read the same everywhere.
    auto [end, error] = std::from_chars(e.text.data(), e.text.data() + e.text.size(), value);
    if (error != std::errc() || end != e.text.data() + e.text.size()) {
      fail(e, fmt::format("number '{}' is out of range", e.text));
    }
    return value;
  }

  // The position just after the last element of a list, for "missing ..." errors.
  const SExpr& last_or_self(const SExpr& list) const { return list.items.empty() ? list : list.items.back(); }

  const std::string& file() const { return file_; }

 protected:
  std::string file_;
};

// Parses `a b - t c - (either t1 t2) d` into (name-expression, types) pairs; untyped names get `object`.
struct TypedName {
  const SExpr* name;
  std::vector<TypeId> types;
};

class DomainReader : public Reader {
 public:
  DomainReader(std::string file, Domain& domain) : Reader(std::move(file)), domain_(domain) {}

  void read(const std::vector<SExpr>& top) {
    if (top.size() > 1) fail(top[1], "unexpected text after the domain definition");
    const SExpr& define = top[0];
    if (!define.is_list || define.items.empty() || !is_keyword(define.items[0], "define")) {
      fail(define, "expected '(define (domain NAME) ...)'");
    }
    domain_.file = file_;
    domain_.location = where(define);
    if (define.items.size() < 2 || !define.items[1].is_list || define.items[1].items.size() != 2 ||
        !is_keyword(define.items[1].items[0], "domain")) {
      bool is_problem = define.items.size() >= 2 && define.items[1].is_list && !define.items[1].items.empty() &&
                        is_keyword(define.items[1].items[0], "problem");
      fail(define.items.size() < 2 ? define : define.items[1],
           is_problem ? "this is a problem file; expected '(domain NAME)' after 'define'"
                      : "expected '(domain NAME)' after 'define'");
    }
    domain_.name = std::string(expect_name(define.items[1].items[1], "a domain name"));
    add_type("object", where(define));

    // Declarations first, so that a section may use names declared further down.
    std::vector<const SExpr*> tasks, actions, methods, types, functions, rules, observations;
    for (std::size_t i = 2; i < define.items.size(); ++i) {
      const SExpr& section = define.items[i];
      if (!section.is_list || section.items.empty() || !section.items[0].is_atom()) {
        fail(section, "expected a section such as '(:predicates ...)'");
      }
      std::string keyword = lowercase(section.items[0].text);
      if (keyword == ":requirements") {
        read_requirements(section);
      } else if (keyword == ":types") {
        types.push_back(&section);
      } else if (keyword == ":functions") {
        functions.push_back(&section);
      } else if (keyword == ":social-rule") {
        rules.push_back(&section);
      } else if (keyword == ":observe") {
        observations.push_back(&section);
      } else if (keyword == ":constants" || keyword == ":predicates" || keyword == ":task" || keyword == ":action" ||
                 keyword == ":method") {
        if (keyword == ":constants") constants_.push_back(&section);
        if (keyword == ":predicates") predicates_.push_back(&section);
        if (keyword == ":task") tasks.push_back(&section);
        if (keyword == ":action") actions.push_back(&section);
        if (keyword == ":method") methods.push_back(&section);
      } else {
        fail(section.items[0], fmt::format("unknown domain section '{}'", section.items[0].text));
      }
    }
    for (const SExpr* section : types) read_types(*section);
    check_type_cycles();
    domain_.agent_type = domain_.find_type("agent");
    for (const SExpr* section : constants_) read_constants(*section);
    for (const SExpr* section : predicates_) read_predicates(*section);
    for (const SExpr* section : functions) read_functions(*section);
    for (const SExpr* section : tasks) declare_task(*section);
    for (const SExpr* section : actions) declare_action(*section);
    for (std::size_t i = 0; i < actions.size(); ++i) read_action_body(*actions[i], static_cast<ActionId>(i));
    for (const SExpr* section : methods) read_method(*section);
    for (const SExpr* section : rules) read_rule(*section);
    for (const SExpr* section : observations) read_observation(*section);
  }

  // ---- shared with the problem reader -------------------------------------------------------------

  TypeId resolve_type(const SExpr& e) {
    if (e.is_list) {
      if (e.items.size() < 2 || !is_keyword(e.items[0], "either")) fail(e, "expected a type or '(either TYPE ...)'");
      return either_type(e);
    }
    auto found = domain_.find_type(e.text);
    if (!found) fail(e, fmt::format("unknown type '{}'{}", e.text, suggestion(domain_.type_index, e.text)));
    return *found;
  }

  std::vector<TypedName> typed_list(const SExpr& list, bool variables) {
    std::vector<TypedName> result;
    std::size_t untyped_from = 0;
    for (std::size_t i = 0; i < list.items.size(); ++i) {
      const SExpr& item = list.items[i];
      if (item.is_atom() && item.text == "-") {
        if (i + 1 >= list.items.size()) fail(item, "expected a type after '-'");
        if (untyped_from == result.size()) fail(item, "'-' must follow at least one name");
        const SExpr& type_expr = list.items[i + 1];
        std::vector<TypeId> types;
        if (!variables && type_expr.is_list && type_expr.items.size() >= 2 &&
            is_keyword(type_expr.items[0], "either")) {
          // An object of `(either a b)` is simply of both types.
          for (std::size_t k = 1; k < type_expr.items.size(); ++k) types.push_back(resolve_type(type_expr.items[k]));
        } else {
          types.push_back(resolve_type(type_expr));
        }
        for (std::size_t k = untyped_from; k < result.size(); ++k) result[k].types = types;
        untyped_from = result.size();
        ++i;
        continue;
      }
      if (item.is_list) fail(item, variables ? "expected a variable such as '?x'" : "expected a name");
      if (variables && item.text[0] != '?')
        fail(item, fmt::format("expected a variable such as '?x', found '{}'", item.text));
      if (!variables) expect_name(item, "a name");
      result.push_back({&item, {}});
    }
    for (std::size_t k = untyped_from; k < result.size(); ++k) result[k].types = {0};
    return result;
  }

  Domain& domain() { return domain_; }
  // Set while reading a problem: the domain must then stay as it is (see ProblemReader).
  bool frozen_ = false;

 private:
  void read_requirements(const SExpr& section) {
    static const std::set<std::string> known = {":strips",
                                                ":typing",
                                                ":negative-preconditions",
                                                ":disjunctive-preconditions",
                                                ":equality",
                                                ":existential-preconditions",
                                                ":universal-preconditions",
                                                ":quantified-preconditions",
                                                ":conditional-effects",
                                                ":adl",
                                                ":hierarchy",
                                                ":method-preconditions",
                                                ":htn-method-prec",
                                                ":action-costs",
                                                ":total-order",
                                                ":htn"};
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& item = section.items[i];
      if (item.is_list || !known.contains(lowercase(item.text))) {
        fail(item, fmt::format("unknown requirement '{}'", item.is_list ? "(...)" : std::string(item.text)));
      }
      domain_.requirements.push_back(lowercase(item.text));
      if (domain_.requirements.back() == ":action-costs") domain_.action_costs = true;
    }
  }

  TypeId add_type(std::string_view name, core::SourceLocation location) {
    if (auto found = domain_.find_type(name)) return *found;
    auto id = static_cast<TypeId>(domain_.types.size());
    domain_.types.push_back({std::string(name), {}, std::move(location)});
    domain_.type_index.emplace(std::string(name), id);
    return id;
  }

  // `(either a b)` becomes a type of its own whose members are the members of a and b: it is made a
  // supertype of each.
  TypeId either_type(const SExpr& e) {
    std::vector<TypeId> members;
    std::string name = "(either";
    for (std::size_t i = 1; i < e.items.size(); ++i) {
      TypeId member = resolve_type(e.items[i]);
      members.push_back(member);
      name += " " + domain_.types[member].name;
    }
    name += ")";
    bool is_new = !domain_.find_type(name);
    if (is_new && frozen_)
      fail(e, fmt::format("type '{}' is not used in the domain, so a problem cannot use it", name));
    TypeId id = add_type(name, where(e));
    if (is_new) {
      domain_.types[id].parents.push_back(0);
      for (TypeId member : members) domain_.types[member].parents.push_back(id);
    }
    return id;
  }

  void read_types(const SExpr& section) {
    // A type named only as a parent is declared by that use, as planners commonly accept.
    std::vector<std::pair<const SExpr*, const SExpr*>> declarations;  // (name, parent or null)
    std::size_t pending = 0;
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& item = section.items[i];
      if (item.is_atom() && item.text == "-") {
        if (i + 1 >= section.items.size()) fail(item, "expected a type after '-'");
        if (pending == declarations.size()) fail(item, "'-' must follow at least one type name");
        for (std::size_t k = pending; k < declarations.size(); ++k) declarations[k].second = &section.items[i + 1];
        pending = declarations.size();
        ++i;
        continue;
      }
      expect_name(item, "a type name");
      declarations.push_back({&item, nullptr});
    }
    for (auto& [name, parent] : declarations) add_type(name->text, where(*name));
    for (auto& [name, parent] : declarations) {
      TypeId child = *domain_.find_type(name->text);
      if (parent == nullptr) {
        if (child != 0 && domain_.types[child].parents.empty()) domain_.types[child].parents.push_back(0);
        continue;
      }
      std::vector<TypeId> parents;
      if (parent->is_list) {
        if (parent->items.size() < 2 || !is_keyword(parent->items[0], "either")) {
          fail(*parent, "expected a type or '(either TYPE ...)'");
        }
        for (std::size_t k = 1; k < parent->items.size(); ++k) {
          parents.push_back(add_type(expect_name(parent->items[k], "a type name"), where(parent->items[k])));
        }
      } else {
        parents.push_back(add_type(expect_name(*parent, "a type name"), where(*parent)));
      }
      for (TypeId p : parents) {
        if (p == child) fail(*name, fmt::format("type '{}' is declared as its own subtype", name->text));
        auto& list = domain_.types[child].parents;
        list.erase(std::remove(list.begin(), list.end(), TypeId{0}), list.end());
        if (std::find(list.begin(), list.end(), p) == list.end()) list.push_back(p);
      }
    }
    for (TypeId t = 1; t < domain_.types.size(); ++t) {
      if (domain_.types[t].parents.empty()) domain_.types[t].parents.push_back(0);
    }
  }

  void check_type_cycles() {
    // Depth-first search with colours; a back edge is a cycle in the hierarchy.
    std::vector<int> colour(domain_.types.size(), 0);
    std::function<void(TypeId)> visit = [&](TypeId t) {
      colour[t] = 1;
      for (TypeId p : domain_.types[t].parents) {
        if (colour[p] == 1) {
          throw core::InputError(domain_.types[t].location,
                                 fmt::format("type '{}' is its own ancestor", domain_.types[t].name));
        }
        if (colour[p] == 0) visit(p);
      }
      colour[t] = 2;
    };
    for (TypeId t = 0; t < domain_.types.size(); ++t) {
      if (colour[t] == 0) visit(t);
    }
  }

  void read_constants(const SExpr& section) {
    SExpr rest = section;
    rest.items.erase(rest.items.begin());
    for (TypedName& typed : typed_list(rest, false)) {
      std::string name(typed.name->text);
      if (auto first = constant_index_.find(name); first != constant_index_.end()) {
        throw core::InputError(core::Diagnostic{where(*typed.name),
                                                fmt::format("constant '{}' is declared twice", name),
                                                {{domain_.constants[first->second].location, "first declared here"}}});
      }
      constant_index_.emplace(name, static_cast<ObjectId>(domain_.constants.size()));
      domain_.constants.push_back({name, typed.types, where(*typed.name)});
    }
  }

  void read_predicates(const SExpr& section) {
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& declaration = expect_list(section.items[i], "a predicate declaration '(name ?x - type ...)'");
      if (declaration.items.empty()) fail(declaration, "empty predicate declaration");
      std::string name(expect_name(declaration.items[0], "a predicate name"));
      if (auto first = domain_.find_predicate(name)) {
        throw core::InputError(core::Diagnostic{where(declaration.items[0]),
                                                fmt::format("predicate '{}' is declared twice", name),
                                                {{domain_.predicates[*first].location, "first declared here"}}});
      }
      SExpr parameters = declaration;
      parameters.items.erase(parameters.items.begin());
      Predicate predicate{name, {}, where(declaration.items[0])};
      for (TypedName& typed : typed_list(parameters, true)) predicate.parameter_types.push_back(typed.types[0]);
      domain_.predicate_index.emplace(name, static_cast<PredicateId>(domain_.predicates.size()));
      domain_.predicates.push_back(std::move(predicate));
    }
  }

  // `(:functions (distance ?a ?b - place) (total-cost) - number ...)`: each declaration optionally followed by
  // `- number`, which may also close several declarations at once, as in a typed list.
  void read_functions(const SExpr& section) {
    bool after_declaration = false;
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& item = section.items[i];
      if (item.is_atom() && item.text == "-") {
        if (!after_declaration) fail(item, "'-' must follow a function declaration");
        if (i + 1 >= section.items.size()) fail(item, "expected 'number' after '-'");
        const SExpr& type = section.items[i + 1];
        if (!is_keyword(type, "number")) {
          fail(type, fmt::format("expected 'number' after '-', found '{}': functions are numeric",
                                 type.is_list ? std::string("(...)") : std::string(type.text)));
        }
        after_declaration = false;
        ++i;
        continue;
      }
      const SExpr& declaration = expect_list(item, "a function declaration '(name ?x - type ...)'");
      if (declaration.items.empty()) fail(declaration, "empty function declaration");
      std::string name(expect_name(declaration.items[0], "a function name"));
      after_declaration = true;
      if (is_keyword(declaration.items[0], "total-cost")) {
        if (declaration.items.size() != 1) fail(declaration.items[1], "'total-cost' takes no parameters");
        if (total_cost_declared_) {
          throw core::InputError(core::Diagnostic{where(declaration.items[0]),
                                                  "function 'total-cost' is declared twice",
                                                  {{*total_cost_declared_, "first declared here"}}});
        }
        total_cost_declared_ = where(declaration.items[0]);
        continue;
      }
      if (auto first = domain_.find_function(name)) {
        throw core::InputError(core::Diagnostic{where(declaration.items[0]),
                                                fmt::format("function '{}' is declared twice", name),
                                                {{domain_.functions[*first].location, "first declared here"}}});
      }
      SExpr parameters = declaration;
      parameters.items.erase(parameters.items.begin());
      Function function{name, {}, where(declaration.items[0])};
      for (TypedName& typed : typed_list(parameters, true)) function.parameter_types.push_back(typed.types[0]);
      domain_.function_index.emplace(name, static_cast<FunctionId>(domain_.functions.size()));
      domain_.functions.push_back(std::move(function));
    }
  }

  // Reads `:key value` pairs of a task, action or method; `allowed` lists the keys it may have.
  std::unordered_map<std::string, const SExpr*> keyed_fields(const SExpr& section, std::size_t first,
                                                             const std::set<std::string>& allowed,
                                                             std::string_view what) {
    std::unordered_map<std::string, const SExpr*> fields;
    for (std::size_t i = first; i < section.items.size(); i += 2) {
      const SExpr& key = section.items[i];
      if (!key.is_atom() || key.text.empty() || key.text[0] != ':') {
        fail(key, fmt::format("expected a keyword such as ':parameters' in {}", what));
      }
      std::string keyword = lowercase(key.text);
      if (!allowed.contains(keyword)) fail(key, fmt::format("unknown keyword '{}' in {}", key.text, what));
      if (fields.contains(keyword)) fail(key, fmt::format("'{}' given twice in {}", key.text, what));
      if (i + 1 >= section.items.size()) fail(key, fmt::format("expected a value after '{}'", key.text));
      fields.emplace(keyword, &section.items[i + 1]);
    }
    return fields;
  }

  std::vector<Variable> parameters_of(const SExpr* parameters) {
    std::vector<Variable> variables;
    if (parameters == nullptr) return variables;
    expect_list(*parameters, "a parameter list '(?x - type ...)'");
    std::set<std::string_view> seen;
    for (TypedName& typed : typed_list(*parameters, true)) {
      if (!seen.insert(typed.name->text).second) {
        fail(*typed.name, fmt::format("parameter '{}' is declared twice", typed.name->text));
      }
      variables.push_back({std::string(typed.name->text), typed.types[0]});
    }
    return variables;
  }

  TaskId add_task(const SExpr& name_expr, std::vector<TypeId> parameter_types, bool primitive, ActionId action) {
    std::string name(expect_name(name_expr, "a task name"));
    if (auto existing = domain_.find_task(name)) {
      const Task& first = domain_.tasks[*existing];
      const char* kind = primitive ? "action" : "task";
      const char* first_kind = first.primitive ? "action" : "task";
      if (first.primitive != primitive) {
        throw core::InputError(
            core::Diagnostic{where(name_expr),
                             fmt::format("{} '{}' has the same name as {} '{}'", kind, name, first_kind, name),
                             {{first.location, fmt::format("{} '{}' declared here", first_kind, name)}}});
      }
      throw core::InputError(core::Diagnostic{where(name_expr),
                                              fmt::format("{} '{}' is declared twice", kind, name),
                                              {{first.location, "first declared here"}}});
    }
    auto id = static_cast<TaskId>(domain_.tasks.size());
    domain_.tasks.push_back({name, std::move(parameter_types), primitive, action, false, where(name_expr)});
    domain_.task_index.emplace(name, id);
    return id;
  }

  void declare_task(const SExpr& section) {
    if (section.items.size() < 2) fail(section, "expected a task name after ':task'");
    auto fields = keyed_fields(section, 2, {":parameters"}, "a task declaration");
    std::vector<TypeId> types;
    for (const Variable& v : parameters_of(fields.contains(":parameters") ? fields[":parameters"] : nullptr)) {
      types.push_back(v.type);
    }
    add_task(section.items[1], std::move(types), false, none);
  }

  void declare_action(const SExpr& section) {
    if (section.items.size() < 2) fail(section, "expected an action name after ':action'");
    auto fields = keyed_fields(section, 2, action_keys, "an action");
    Action action;
    action.name = std::string(expect_name(section.items[1], "an action name"));
    action.location = where(section.items[1]);
    action.variables = parameters_of(fields.contains(":parameters") ? fields[":parameters"] : nullptr);
    action.parameter_count = static_cast<std::uint32_t>(action.variables.size());
    std::vector<TypeId> types;
    for (const Variable& v : action.variables) types.push_back(v.type);
    auto id = static_cast<ActionId>(domain_.actions.size());
    action.task = add_task(section.items[1], std::move(types), true, id);
    domain_.actions.push_back(std::move(action));
  }

  inline static const std::set<std::string> action_keys = {":parameters", ":precondition", ":effect",
                                                           ":actors",     ":duration",     ":informs"};

  // ---- formulas ------------------------------------------------------------------------------------

  // Variable scopes while reading a schema: names visible now, innermost last.
  struct Scope {
    std::vector<Variable>* variables;
    std::vector<std::pair<std::string, VariableIndex>> visible;
  };

  std::optional<VariableIndex> lookup(const Scope& scope, std::string_view name) const {
    for (auto it = scope.visible.rbegin(); it != scope.visible.rend(); ++it) {
      if (it->first == name) return it->second;
    }
    return std::nullopt;
  }

 public:
  Term term(const Scope& scope, const SExpr& e) const {
    if (e.is_list) fail(e, "expected a variable or a constant, found a list");
    if (e.text[0] == '?') {
      auto v = lookup(scope, e.text);
      if (!v) fail(e, fmt::format("unknown variable '{}'", e.text));
      return Term::variable(*v);
    }
    auto found = constant_index_.find(std::string(e.text));
    if (found != constant_index_.end()) return Term::object(found->second);
    if (problem_objects_ != nullptr) {
      auto object = problem_objects_->find(std::string(e.text));
      if (object != problem_objects_->end()) return Term::object(object->second);
      fail(e, fmt::format("unknown object '{}'{}", e.text, suggestion(*problem_objects_, e.text)));
    }
    fail(e, fmt::format("unknown constant '{}'{}", e.text, suggestion(constant_index_, e.text)));
  }

  Atom atom(const Scope& scope, const SExpr& e) const {
    std::string_view name = expect_name(e.items[0], "a predicate name");
    auto predicate = domain_.find_predicate(name);
    if (!predicate)
      fail(e.items[0], fmt::format("unknown predicate '{}'{}", name, suggestion(domain_.predicate_index, name)));
    const Predicate& declared = domain_.predicates[*predicate];
    if (e.items.size() - 1 != declared.parameter_types.size()) {
      throw core::InputError(core::Diagnostic{
          where(e.items[0]),
          fmt::format("predicate '{}' takes {} argument{}, given {}", name, declared.parameter_types.size(),
                      declared.parameter_types.size() == 1 ? "" : "s", e.items.size() - 1),
          {{declared.location, "declared here"}}});
    }
    Atom result{*predicate, {}};
    for (std::size_t i = 1; i < e.items.size(); ++i) result.arguments.push_back(term(scope, e.items[i]));
    return result;
  }

  // ---- types, function terms and numeric expressions -----------------------------------------------

  // Whether every object of type t is of type p. `(either a b)` is a supertype of a and b, so it lies within
  // p when each of its members does, although it is not a subtype of p.
  bool within(TypeId t, TypeId p) const {
    if (domain_.is_subtype(t, p)) return true;
    if (!domain_.types[t].name.starts_with("(either")) return false;
    bool any = false;
    for (TypeId member = 0; member < domain_.types.size(); ++member) {
      const std::vector<TypeId>& parents = domain_.types[member].parents;
      if (std::find(parents.begin(), parents.end(), t) == parents.end()) continue;
      if (!within(member, p)) return false;
      any = true;
    }
    return any;
  }

  bool is_agent_type(TypeId t) const { return domain_.agent_type && within(t, *domain_.agent_type); }

  const std::string& type_name(TypeId t) const { return domain_.types[t].name; }

  // The objects that object terms index: the domain's constants, or the problem's objects while reading one.
  const std::vector<Object>& objects() const { return object_list_ != nullptr ? *object_list_ : domain_.constants; }

  // `(f arg...)`: a declared function with as many arguments as parameters, each of the parameter's type.
  std::pair<FunctionId, std::vector<Term>> function_term(const Scope& scope, const SExpr& e) const {
    std::string_view name = expect_name(e.items[0], "a function name");
    auto function = domain_.find_function(name);
    if (!function) {
      fail(e.items[0], fmt::format("undeclared function '{}'{}", name, suggestion(domain_.function_index, name)));
    }
    const Function& declared = domain_.functions[*function];
    if (e.items.size() - 1 != declared.parameter_types.size()) {
      throw core::InputError(core::Diagnostic{
          where(e.items[0]),
          fmt::format("function '{}' takes {} argument{}, given {}", name, declared.parameter_types.size(),
                      declared.parameter_types.size() == 1 ? "" : "s", e.items.size() - 1),
          {{declared.location, "declared here"}}});
    }
    std::vector<Term> arguments;
    for (std::size_t i = 1; i < e.items.size(); ++i) {
      Term t = term(scope, e.items[i]);
      TypeId wanted = declared.parameter_types[i - 1];
      std::vector<TypeId> have =
          t.is_variable() ? std::vector<TypeId>{(*scope.variables)[t.index].type} : objects()[t.index].types;
      if (std::none_of(have.begin(), have.end(), [&](TypeId h) { return within(h, wanted); })) {
        fail(e.items[i], fmt::format("argument '{}' of function '{}' must be of type '{}', not '{}'", e.items[i].text,
                                     name, type_name(wanted), type_name(have[0])));
      }
      arguments.push_back(t);
    }
    return {*function, std::move(arguments)};
  }

  // A number, a function term, or `(+ E E...)`, `(* E E...)`, `(- E)`, `(- E E)`, `(/ E E)`.
  Expression expression(const Scope& scope, const SExpr& e, std::size_t depth = 0) const {
    if (depth > detail::max_nesting) fail(e, "expression nested too deeply");
    Expression result;
    result.location = where(e);
    if (e.is_atom()) {
      auto value = number(e);
      if (!value) {
        fail(e,
             fmt::format("expected a number or a numeric expression such as '(distance ?a ?b)', found '{}'", e.text));
      }
      result.number = *value;
      return result;
    }
    if (e.items.empty() || e.items[0].is_list) {
      fail(e, "expected a number or a numeric expression such as '(distance ?a ?b)' or '(+ 1 2)'");
    }
    const SExpr& head = e.items[0];
    std::size_t operands = e.items.size() - 1;
    if (head.text == "+" || head.text == "*" || head.text == "-" || head.text == "/") {
      char op = head.text[0];
      bool fits = op == '-' ? operands == 1 || operands == 2 : op == '/' ? operands == 2 : operands >= 2;
      if (!fits) {
        fail(e, fmt::format("'{}' takes {}, given {}", head.text,
                            op == '-'   ? "1 or 2 operands"
                            : op == '/' ? "2 operands"
                                        : "2 or more operands",
                            operands));
      }
      result.kind = op == '+'   ? Expression::Kind::Add
                    : op == '-' ? Expression::Kind::Subtract
                    : op == '*' ? Expression::Kind::Multiply
                                : Expression::Kind::Divide;
      for (std::size_t i = 1; i < e.items.size(); ++i)
        result.children.push_back(expression(scope, e.items[i], depth + 1));
      return result;
    }
    if (is_keyword(head, "total-cost")) {
      fail(head, "'total-cost' cannot be used in an expression: it is the plan's cost, which actions only increase");
    }
    if (head.text == "=") {
      fail(head,
           "expected a numeric expression, found '(= ...)': a duration is written ':duration EXPR', e.g. "
           "':duration 5'");
    }
    result.kind = Expression::Kind::Function;
    std::tie(result.function, result.arguments) = function_term(scope, e);
    return result;
  }

  std::vector<VariableIndex> bind(Scope& scope, const SExpr& list) {
    expect_list(list, "a variable list '(?x - type ...)'");
    std::vector<VariableIndex> bound;
    for (TypedName& typed : typed_list(list, true)) {
      auto index = static_cast<VariableIndex>(scope.variables->size());
      scope.variables->push_back({std::string(typed.name->text), typed.types[0]});
      scope.visible.emplace_back(std::string(typed.name->text), index);
      bound.push_back(index);
    }
    return bound;
  }

  Formula formula(Scope& scope, const SExpr& e, std::size_t depth = 0) {
    Formula f;
    f.location = where(e);
    if (depth > detail::max_nesting) fail(e, "formula nested too deeply");
    expect_list(e, "a formula in parentheses");
    if (e.items.empty()) return f;  // `()` is true
    if (e.items[0].is_list) fail(e.items[0], "expected a predicate or a connective such as 'and'");
    std::string head = lowercase(e.items[0].text);
    auto arity = [&](std::size_t n) {
      if (e.items.size() != n + 1)
        fail(e, fmt::format("'{}' takes {} argument{}", e.items[0].text, n, n == 1 ? "" : "s"));
    };
    if (head == "and" || head == "or") {
      f.kind = head == "and" ? Formula::Kind::And : Formula::Kind::Or;
      for (std::size_t i = 1; i < e.items.size(); ++i) f.children.push_back(formula(scope, e.items[i], depth + 1));
    } else if (head == "not") {
      arity(1);
      f.kind = Formula::Kind::Not;
      f.children.push_back(formula(scope, e.items[1], depth + 1));
    } else if (head == "imply") {
      arity(2);
      f.kind = Formula::Kind::Imply;
      f.children.push_back(formula(scope, e.items[1], depth + 1));
      f.children.push_back(formula(scope, e.items[2], depth + 1));
    } else if (head == "forall" || head == "exists") {
      arity(2);
      f.kind = head == "forall" ? Formula::Kind::Forall : Formula::Kind::Exists;
      std::size_t visible = scope.visible.size();
      f.bound = bind(scope, e.items[1]);
      f.children.push_back(formula(scope, e.items[2], depth + 1));
      scope.visible.resize(visible);
    } else if (head == "=") {
      arity(2);
      f.kind = Formula::Kind::Equal;
      f.left = term(scope, e.items[1]);
      f.right = term(scope, e.items[2]);
    } else if (head == "sortof") {
      // `(sortof ?x - T)`: ?x must be of type T; the reader narrows the variable's type.
      if (e.items.size() != 4 || !e.items[1].is_atom() || e.items[1].text[0] != '?' || !is_keyword(e.items[2], "-")) {
        fail(e, "expected '(sortof ?x - TYPE)'");
      }
      Term t = term(scope, e.items[1]);
      TypeId type = resolve_type(e.items[3]);
      Variable& v = (*scope.variables)[t.index];
      if (domain_.is_subtype(type, v.type))
        v.type = type;
      else if (!domain_.is_subtype(v.type, type))
        v.type = type;
    } else {
      f.kind = Formula::Kind::Atom;
      f.atom = atom(scope, e);
    }
    return f;
  }

  // The action whose effect is being read, and where its `(increase (total-cost) ...)` was first seen.
  struct EffectSink {
    Action& action;
    std::optional<core::SourceLocation> cost_at;
  };

  // `under` names the innermost 'forall' or 'when' around e, empty at the top of the effect (and its 'and's).
  void effects(Scope& scope, const SExpr& e, std::vector<VariableIndex> bound, const Formula& condition,
               EffectSink& sink, std::string_view under = {}, std::size_t depth = 0) {
    if (depth > detail::max_nesting) fail(e, "effect nested too deeply");
    expect_list(e, "an effect in parentheses");
    if (e.items.empty()) return;
    if (e.items[0].is_list) fail(e.items[0], "expected a predicate or 'and', 'not', 'forall', 'when'");
    std::string head = lowercase(e.items[0].text);
    std::vector<Effect>& out = sink.action.effects;
    if (head == "and") {
      for (std::size_t i = 1; i < e.items.size(); ++i) {
        effects(scope, e.items[i], bound, condition, sink, under, depth + 1);
      }
    } else if (head == "not") {
      if (e.items.size() != 2) fail(e, "'not' takes 1 argument");
      const SExpr& inner = expect_list(e.items[1], "an atom after 'not'");
      if (inner.items.empty()) fail(inner, "expected an atom after 'not'");
      out.push_back({bound, condition, atom(scope, inner), true});
    } else if (head == "forall") {
      if (e.items.size() != 3) fail(e, "'forall' takes 2 arguments");
      std::size_t visible = scope.visible.size();
      for (VariableIndex v : bind(scope, e.items[1])) bound.push_back(v);
      effects(scope, e.items[2], bound, condition, sink, "forall", depth + 1);
      scope.visible.resize(visible);
    } else if (head == "when") {
      if (e.items.size() != 3) fail(e, "'when' takes 2 arguments");
      Formula inner = formula(scope, e.items[1]);
      if (condition.kind != Formula::Kind::True) {
        Formula both;
        both.kind = Formula::Kind::And;
        both.location = inner.location;
        both.children = {condition, std::move(inner)};
        inner = std::move(both);
      }
      effects(scope, e.items[2], bound, inner, sink, "when", depth + 1);
    } else if (head == "increase" && e.items.size() == 3 && e.items[1].is_list && !e.items[1].items.empty() &&
               e.items[1].items[0].is_atom()) {
      if (!is_keyword(e.items[1].items[0], "total-cost")) {
        fail(e.items[0], fmt::format("numeric effect 'increase' of '{}' is not supported: functions are static, only "
                                     "'(increase (total-cost) EXPR)' is read, as the action's cost",
                                     e.items[1].items[0].text));
      }
      cost(scope, e, sink, under);
    } else if (head == "increase" || head == "decrease" || head == "assign") {
      fail(e.items[0], fmt::format("numeric effect '{}' is not supported", e.items[0].text));
    } else {
      out.push_back({bound, condition, atom(scope, e), false});
    }
  }

  // `(increase (total-cost) EXPR)`: the action's cost.
  void cost(const Scope& scope, const SExpr& e, EffectSink& sink, std::string_view under) {
    const SExpr& target = e.items[1];
    if (target.items.size() != 1) fail(target.items[1], "'total-cost' takes no arguments");
    if (!under.empty()) {
      fail(e.items[0], fmt::format("an action's cost cannot be under '{}': '(increase (total-cost) EXPR)' must be "
                                   "a conjunct of the effect itself",
                                   under));
    }
    if (!domain_.action_costs) fail(e.items[0], "'(increase (total-cost) ...)' needs the requirement ':action-costs'");
    if (sink.cost_at) {
      throw core::InputError(
          core::Diagnostic{where(e.items[0]),
                           fmt::format("action '{}' increases 'total-cost' twice: it has one cost", sink.action.name),
                           {{*sink.cost_at, "first increased here"}}});
    }
    sink.cost_at = where(e.items[0]);
    Expression value = expression(scope, e.items[2]);
    if (value.kind == Expression::Kind::Number && value.number < 0) {
      fail(e.items[2], fmt::format("the cost of action '{}' is negative", sink.action.name));
    }
    sink.action.cost = std::move(value);
  }

  Scope scope_for(std::vector<Variable>& variables) {
    Scope scope{&variables, {}};
    for (VariableIndex i = 0; i < variables.size(); ++i) scope.visible.emplace_back(variables[i].name, i);
    return scope;
  }

 private:
  void read_action_body(const SExpr& section, ActionId id) {
    auto fields = keyed_fields(section, 2, action_keys, "an action");
    Action& action = domain_.actions[id];
    Scope scope = scope_for(action.variables);
    read_actors(section, fields, action);
    if (fields.contains(":precondition")) action.precondition = formula(scope, *fields[":precondition"]);
    if (fields.contains(":effect")) {
      EffectSink sink{action, std::nullopt};
      effects(scope, *fields[":effect"], {}, Formula{}, sink);
    }
    if (fields.contains(":informs")) read_informs(*fields[":informs"], action);
    if (fields.contains(":duration")) {
      Expression duration = expression(scope, *fields[":duration"]);
      if (duration.kind == Expression::Kind::Number && duration.number < 0) {
        fail(*fields[":duration"], fmt::format("the duration of action '{}' is negative", action.name));
      }
      action.duration = std::move(duration);
    }
  }

  // `:informs (?hearer ?about)`: a communication action, which changes beliefs only.
  void read_informs(const SExpr& value, Action& action) {
    const SExpr& key = *(&value - 1);
    if (!domain_.agent_type) fail(key, "':informs' needs agents, but the domain declares no type 'agent'");
    const SExpr& list = expect_list(value, "'(?hearer ?about)': the agent told and the object it is told about");
    if (list.items.size() != 2) {
      fail(list, fmt::format("':informs' names {} parameter{}; expected '(?hearer ?about)': the agent told and the "
                             "object it is told about",
                             list.items.size(), list.items.size() == 1 ? "" : "s"));
    }
    auto parameter = [&](const SExpr& item) {
      if (item.is_list || item.text[0] != '?') {
        fail(item, fmt::format("expected a parameter of the action such as '?h', found '{}'",
                               item.is_list ? std::string("(...)") : std::string(item.text)));
      }
      for (VariableIndex v = 0; v < action.parameter_count; ++v) {
        if (action.variables[v].name == item.text) return v;
      }
      fail(item, fmt::format("'{}' is not a parameter of action '{}'", item.text, action.name));
    };
    Action::Communication communication{parameter(list.items[0]), parameter(list.items[1])};
    if (!is_agent_type(action.variables[communication.hearer].type)) {
      fail(list.items[0], fmt::format("the hearer '{}' is of type '{}', which is not an agent type ('agent' or a "
                                      "subtype)",
                                      list.items[0].text, type_name(action.variables[communication.hearer].type)));
    }
    if (communication.hearer == communication.about) fail(list.items[1], "an agent is not told about itself");
    if (!action.effects.empty()) {
      fail(key, fmt::format("communication action '{}' has effects: it may only change the hearer's beliefs (and "
                            "cost '(increase (total-cost) EXPR)')",
                            action.name));
    }
    action.communication = communication;
  }

  // `(:observe NAME :parameters (...) [:observer ?o] :fact (p ...) [:condition GD])`.
  void read_observation(const SExpr& section) {
    if (section.items.size() < 2) fail(section, "expected a rule name after ':observe'");
    auto fields = keyed_fields(section, 2, {":parameters", ":observer", ":fact", ":condition"}, "a perception rule");
    ObservationRule rule;
    rule.name = std::string(expect_name(section.items[1], "a perception rule name"));
    rule.location = where(section.items[1]);
    for (const ObservationRule& other : domain_.observations) {
      if (other.name == rule.name) {
        throw core::InputError(core::Diagnostic{where(section.items[1]),
                                                fmt::format("perception rule '{}' is declared twice", rule.name),
                                                {{other.location, "first declared here"}}});
      }
    }
    if (!domain_.agent_type) fail(section.items[0], "':observe' needs agents, but the domain declares no type 'agent'");
    rule.variables = parameters_of(fields.contains(":parameters") ? fields[":parameters"] : nullptr);
    rule.parameter_count = static_cast<std::uint32_t>(rule.variables.size());
    if (auto observer = fields.find(":observer"); observer != fields.end()) {
      const SExpr& item = *observer->second;
      VariableIndex v = 0;
      while (v < rule.parameter_count && (item.is_list || rule.variables[v].name != item.text)) ++v;
      if (v == rule.parameter_count) {
        fail(item, fmt::format("':observer' must name a parameter of perception rule '{}', found '{}'", rule.name,
                               item.is_list ? std::string("(...)") : std::string(item.text)));
      }
      if (!is_agent_type(rule.variables[v].type)) {
        fail(item, fmt::format("observer '{}' is of type '{}', which is not an agent type ('agent' or a subtype)",
                               item.text, type_name(rule.variables[v].type)));
      }
      rule.observer = v;
    } else {
      VariableIndex v = 0;
      while (v < rule.parameter_count && !is_agent_type(rule.variables[v].type)) ++v;
      if (v == rule.parameter_count) {
        fail(section.items[1], fmt::format("perception rule '{}' has no observer: give it a parameter of an agent "
                                           "type or ':observer'",
                                           rule.name));
      }
      rule.observer = v;
    }
    if (!fields.contains(":fact")) {
      fail(section.items[1], fmt::format("perception rule '{}' has no ':fact': the fact the observer perceives, "
                                         "e.g. ':fact (at ?i ?l)'",
                                         rule.name));
    }
    Scope scope = scope_for(rule.variables);
    const SExpr& fact = expect_list(*fields[":fact"], "a fact '(predicate ?x ...)'");
    if (fact.items.empty()) fail(fact, "expected a fact '(predicate ?x ...)'");
    if (is_keyword(fact.items[0], "not") || is_keyword(fact.items[0], "and")) {
      fail(fact.items[0], "':fact' is one atom '(predicate ?x ...)': the observer perceives whether it holds");
    }
    rule.fact = atom(scope, fact);
    if (fields.contains(":condition")) rule.condition = formula(scope, *fields[":condition"]);
    domain_.observations.push_back(std::move(rule));
  }

  // `:actors (?a ?b)` when given, else the first parameter of an agent type; none in a domain without agents.
  void read_actors(const SExpr& section, const std::unordered_map<std::string, const SExpr*>& fields, Action& action) {
    auto given = fields.find(":actors");
    if (given != fields.end()) {
      const SExpr& key = *(given->second - 1);  // keyed_fields points at the value just after its key
      if (!domain_.agent_type) fail(key, "':actors' needs agents, but the domain declares no type 'agent'");
      const SExpr& list = expect_list(*given->second, "a list of the action's parameters '(?a ?b)'");
      if (list.items.empty()) fail(list, "':actors' names no parameter");
      for (const SExpr& item : list.items) {
        if (item.is_list || item.text[0] != '?') {
          fail(item, fmt::format("expected a parameter of the action such as '?a', found '{}'",
                                 item.is_list ? std::string("(...)") : std::string(item.text)));
        }
        VariableIndex v = 0;
        while (v < action.parameter_count && action.variables[v].name != item.text) ++v;
        if (v == action.parameter_count) {
          fail(item, fmt::format("'{}' is not a parameter of action '{}'", item.text, action.name));
        }
        if (std::find(action.actors.begin(), action.actors.end(), v) != action.actors.end()) {
          fail(item, fmt::format("actor '{}' is named twice", item.text));
        }
        if (!is_agent_type(action.variables[v].type)) {
          fail(item, fmt::format("actor '{}' is of type '{}', which is not an agent type ('agent' or a subtype)",
                                 item.text, type_name(action.variables[v].type)));
        }
        action.actors.push_back(v);
      }
      return;
    }
    if (!domain_.agent_type) return;
    for (VariableIndex v = 0; v < action.parameter_count; ++v) {
      if (is_agent_type(action.variables[v].type)) {
        action.actors.push_back(v);
        return;
      }
    }
    fail(section.items[1],
         fmt::format("action '{}' has no actor: give it a parameter of an agent type or ':actors'", action.name));
  }

 public:
  // Reads `(task args)` as a subtask or a method's task.
  Subtask subtask(const Scope& scope, const SExpr& e, std::string label) const {
    expect_list(e, "a task '(name args...)'");
    if (e.items.empty()) fail(e, "expected a task '(name args...)'");
    std::string_view name = expect_name(e.items[0], "a task name");
    auto task = domain_.find_task(name);
    if (!task) fail(e.items[0], fmt::format("unknown task '{}'{}", name, suggestion(domain_.task_index, name)));
    const Task& declared = domain_.tasks[*task];
    if (e.items.size() - 1 != declared.parameter_types.size()) {
      throw core::InputError(
          core::Diagnostic{where(e.items[0]),
                           fmt::format("task '{}' takes {} argument{}, given {}", name, declared.parameter_types.size(),
                                       declared.parameter_types.size() == 1 ? "" : "s", e.items.size() - 1),
                           {{declared.location, "declared here"}}});
    }
    Subtask result{std::move(label), *task, {}, where(e)};
    for (std::size_t i = 1; i < e.items.size(); ++i) result.arguments.push_back(term(scope, e.items[i]));
    return result;
  }

  // Reads the subtask and ordering fields of a method or of the problem's :htn into network.
  void task_network(Scope& scope, const std::unordered_map<std::string, const SExpr*>& fields, TaskNetwork& network,
                    const SExpr& owner) {
    const SExpr* subtasks = nullptr;
    bool ordered = false;
    for (const char* key : {":subtasks", ":tasks", ":ordered-subtasks", ":ordered-tasks"}) {
      auto found = fields.find(key);
      if (found == fields.end()) continue;
      if (subtasks != nullptr) fail(*found->second, "a task network has one list of subtasks");
      subtasks = found->second;
      ordered = std::string_view(key).starts_with(":ordered");
    }
    std::unordered_map<std::string, std::uint32_t> labels;
    if (subtasks != nullptr) {
      expect_list(*subtasks, "a list of subtasks");
      std::vector<const SExpr*> entries;
      if (!subtasks->items.empty() && is_keyword(subtasks->items[0], "and")) {
        for (std::size_t i = 1; i < subtasks->items.size(); ++i) entries.push_back(&subtasks->items[i]);
      } else if (!subtasks->items.empty()) {
        entries.push_back(subtasks);
      }
      for (const SExpr* entry : entries) {
        expect_list(*entry, "a subtask '(id (task args))' or '(task args)'");
        bool labelled = entry->items.size() == 2 && entry->items[0].is_atom() && entry->items[1].is_list;
        std::string label = labelled ? std::string(entry->items[0].text) : std::string();
        if (labelled && !labels.emplace(label, static_cast<std::uint32_t>(network.subtasks.size())).second) {
          fail(entry->items[0], fmt::format("subtask id '{}' is used twice", label));
        }
        network.subtasks.push_back(subtask(scope, labelled ? entry->items[1] : *entry, label));
      }
    }
    auto n = static_cast<std::uint32_t>(network.subtasks.size());
    if (ordered) {
      for (std::uint32_t i = 0; i + 1 < n; ++i) network.orderings.emplace_back(i, i + 1);
    }
    if (auto found = fields.find(":ordering"); found != fields.end()) {
      if (ordered) fail(*found->second, "':ordering' cannot be combined with ordered subtasks");
      read_orderings(*found->second, labels, network);
    }
    if (auto found = fields.find(":constraints"); found != fields.end()) {
      network.constraints = formula(scope, *found->second);
    }
    order_network(network, owner);
  }

 private:
  void read_orderings(const SExpr& e, const std::unordered_map<std::string, std::uint32_t>& labels,
                      TaskNetwork& network) {
    expect_list(e, "ordering constraints '(and (< id1 id2) ...)'");
    std::vector<const SExpr*> entries;
    if (!e.items.empty() && is_keyword(e.items[0], "and")) {
      for (std::size_t i = 1; i < e.items.size(); ++i) entries.push_back(&e.items[i]);
    } else if (!e.items.empty()) {
      entries.push_back(&e);
    }
    auto label = [&](const SExpr& id) {
      if (id.is_list) fail(id, "expected a subtask id");
      auto found = labels.find(std::string(id.text));
      if (found == labels.end()) fail(id, fmt::format("unknown subtask id '{}'", id.text));
      return found->second;
    };
    for (const SExpr* entry : entries) {
      expect_list(*entry, "an ordering constraint '(< id1 id2)'");
      if (entry->items.size() != 3 || !entry->items[0].is_atom() ||
          (entry->items[0].text != "<" && entry->items[0].text != ">")) {
        fail(*entry, "expected an ordering constraint '(< id1 id2)'");
      }
      std::uint32_t a = label(entry->items[1]);
      std::uint32_t b = label(entry->items[2]);
      if (entry->items[0].text == ">") std::swap(a, b);
      if (a == b) fail(*entry, "a subtask cannot be ordered before itself");
      network.orderings.emplace_back(a, b);
    }
  }

  // Kahn's algorithm, taking the lowest ready index first so that the order is deterministic.
  void order_network(TaskNetwork& network, const SExpr& owner) {
    auto n = static_cast<std::uint32_t>(network.subtasks.size());
    std::vector<std::uint32_t> incoming(n, 0);
    std::vector<std::vector<std::uint32_t>> successors(n);
    for (auto [a, b] : network.orderings) {
      successors[a].push_back(b);
      ++incoming[b];
    }
    std::set<std::uint32_t> ready;
    for (std::uint32_t i = 0; i < n; ++i) {
      if (incoming[i] == 0) ready.insert(i);
    }
    network.order.clear();
    network.totally_ordered = true;
    while (!ready.empty()) {
      if (ready.size() > 1) network.totally_ordered = false;
      std::uint32_t next = *ready.begin();
      ready.erase(ready.begin());
      network.order.push_back(next);
      for (std::uint32_t s : successors[next]) {
        if (--incoming[s] == 0) ready.insert(s);
      }
    }
    if (network.order.size() != n) fail(owner, "the ordering constraints form a cycle");
  }

  void read_method(const SExpr& section) {
    if (section.items.size() < 2) fail(section, "expected a method name after ':method'");
    auto fields = keyed_fields(section, 2,
                               {":parameters", ":task", ":precondition", ":subtasks", ":tasks", ":ordered-subtasks",
                                ":ordered-tasks", ":ordering", ":constraints", ":decided-by"},
                               "a method");
    Method method;
    method.name = std::string(expect_name(section.items[1], "a method name"));
    method.location = where(section.items[1]);
    if (auto first = domain_.find_method(method.name)) {
      throw core::InputError(core::Diagnostic{where(section.items[1]),
                                              fmt::format("method '{}' is declared twice", method.name),
                                              {{domain_.methods[*first].location, "first declared here"}}});
    }
    method.network.variables = parameters_of(fields.contains(":parameters") ? fields[":parameters"] : nullptr);
    method.network.parameter_count = static_cast<std::uint32_t>(method.network.variables.size());
    Scope scope = scope_for(method.network.variables);
    if (!fields.contains(":task")) fail(section.items[1], fmt::format("method '{}' has no ':task'", method.name));
    const SExpr& task_expr = *fields[":task"];
    if (task_expr.is_list && !task_expr.items.empty() && task_expr.items[0].is_atom()) {
      auto task = domain_.find_task(task_expr.items[0].text);
      if (!task) {
        fail(task_expr.items[0],
             fmt::format("method '{}' is for unknown task '{}'{}", method.name, task_expr.items[0].text,
                         suggestion(domain_.task_index, task_expr.items[0].text)));
      }
      if (domain_.tasks[*task].primitive) {
        fail(task_expr.items[0],
             fmt::format("method '{}' decomposes '{}', which is an action", method.name, task_expr.items[0].text));
      }
    }
    Subtask task = subtask(scope, task_expr, "");
    method.task = task.task;
    method.task_arguments = std::move(task.arguments);
    if (fields.contains(":decided-by")) method.decider = decider(*fields[":decided-by"], method);
    if (fields.contains(":precondition")) method.precondition = formula(scope, *fields[":precondition"]);
    task_network(scope, fields, method.network, section.items[1]);
    if (method.network.constraints.kind != Formula::Kind::True) {
      if (method.precondition.kind == Formula::Kind::True) {
        method.precondition = method.network.constraints;
      } else {
        Formula both;
        both.kind = Formula::Kind::And;
        both.location = method.precondition.location;
        both.children = {method.precondition, method.network.constraints};
        method.precondition = std::move(both);
      }
      method.network.constraints = Formula{};
    }
    domain_.method_index.emplace(method.name, static_cast<MethodId>(domain_.methods.size()));
    domain_.methods.push_back(std::move(method));
  }

  // `:decided-by ?a`: an agent argument of the method's task, whose beliefs the precondition is read in.
  VariableIndex decider(const SExpr& item, const Method& method) {
    const SExpr& key = *(&item - 1);
    if (!domain_.agent_type) fail(key, "':decided-by' needs agents, but the domain declares no type 'agent'");
    if (item.is_list || item.text[0] != '?') {
      fail(item, fmt::format("expected a parameter of the method such as '?a', found '{}'",
                             item.is_list ? std::string("(...)") : std::string(item.text)));
    }
    for (const Term& t : method.task_arguments) {
      if (!t.is_variable() || method.network.variables[t.index].name != item.text) continue;
      if (!is_agent_type(method.network.variables[t.index].type)) {
        fail(item, fmt::format("'{}' is of type '{}', which is not an agent type ('agent' or a subtype)", item.text,
                               type_name(method.network.variables[t.index].type)));
      }
      return t.index;
    }
    fail(item, fmt::format("':decided-by' must name an argument of the method's task, and '{}' is none", item.text));
  }

  // `(:social-rule NAME :kind KIND :penalty NUMBER ...)`; which other keywords a rule takes depends on its kind.
  void read_rule(const SExpr& section) {
    if (section.items.size() < 2) fail(section, "expected a social rule name after ':social-rule'");
    auto fields = keyed_fields(section, 2, {":kind", ":penalty", ":agents", ":parameters", ":sequence", ":condition"},
                               "a social rule");
    SocialRule rule;
    rule.name = std::string(expect_name(section.items[1], "a social rule name"));
    rule.location = where(section.items[1]);
    if (auto first = rule_index_.find(rule.name); first != rule_index_.end()) {
      throw core::InputError(core::Diagnostic{where(section.items[1]),
                                              fmt::format("social rule '{}' is declared twice", rule.name),
                                              {{domain_.rules[first->second].location, "first declared here"}}});
    }
    if (!fields.contains(":kind")) {
      fail(section.items[1], fmt::format("social rule '{}' has no ':kind': expected {}", rule.name, rule_kinds));
    }
    static const std::map<std::string, SocialRule::Kind> kinds = {
        {"wasted-time", SocialRule::Kind::WastedTime},
        {"undesired-sequence", SocialRule::Kind::UndesiredSequence},
        {"effort-balance", SocialRule::Kind::EffortBalance},
        {"crossed-links", SocialRule::Kind::CrossedLinks}};
    const SExpr& kind = *fields[":kind"];
    auto known = kind.is_atom() ? kinds.find(lowercase(kind.text)) : kinds.end();
    if (known == kinds.end()) {
      fail(kind, fmt::format("unknown kind '{}' of social rule '{}': expected {}",
                             kind.is_list ? std::string("(...)") : std::string(kind.text), rule.name, rule_kinds));
    }
    rule.kind = known->second;
    std::set<std::string> belongs = {":kind", ":penalty"};
    if (rule.kind == SocialRule::Kind::WastedTime || rule.kind == SocialRule::Kind::EffortBalance) {
      belongs.insert(":agents");
    } else if (rule.kind == SocialRule::Kind::UndesiredSequence) {
      belongs.insert({":parameters", ":sequence", ":condition"});
    }
    for (std::size_t i = 2; i < section.items.size(); i += 2) {  // in the order written, for a stable report
      if (!belongs.contains(lowercase(section.items[i].text))) {
        fail(section.items[i], fmt::format("'{}' does not belong to a '{}' rule", section.items[i].text, known->first));
      }
    }
    if (!fields.contains(":penalty"))
      fail(section.items[1], fmt::format("social rule '{}' has no ':penalty'", rule.name));
    const SExpr& penalty = *fields[":penalty"];
    auto value = number(penalty);
    if (!value) {
      fail(penalty, fmt::format("expected a number after ':penalty', found '{}'",
                                penalty.is_list ? std::string("(...)") : std::string(penalty.text)));
    }
    if (*value < 0) fail(penalty, fmt::format("the penalty of social rule '{}' is negative", rule.name));
    rule.penalty = *value;
    if (fields.contains(":agents")) rule.agent_types = rule_agents(*fields[":agents"], rule.name);
    if (rule.kind == SocialRule::Kind::UndesiredSequence) read_sequence(section, fields, rule);
    rule_index_.emplace(rule.name, static_cast<RuleId>(domain_.rules.size()));
    domain_.rules.push_back(std::move(rule));
  }

  std::vector<TypeId> rule_agents(const SExpr& e, const std::string& rule) {
    std::vector<TypeId> types;
    for (const SExpr& item : expect_list(e, "a list of agent types '(human robot)'").items) {
      TypeId t = resolve_type(item);
      if (!is_agent_type(t)) {
        fail(item,
             fmt::format("type '{}' in ':agents' of social rule '{}' is not an agent type{}", type_name(t), rule,
                         domain_.agent_type ? " ('agent' or a subtype)" : ": the domain declares no type 'agent'"));
      }
      if (std::find(types.begin(), types.end(), t) != types.end()) {
        fail(item, fmt::format("type '{}' is named twice in ':agents'", type_name(t)));
      }
      types.push_back(t);
    }
    return types;
  }

  // An undesired sequence's parameters, steps and condition.
  void read_sequence(const SExpr& section, std::unordered_map<std::string, const SExpr*>& fields, SocialRule& rule) {
    const SExpr* parameters = fields.contains(":parameters") ? fields[":parameters"] : nullptr;
    rule.parameters = parameters_of(parameters);
    rule.parameter_count = static_cast<std::uint32_t>(rule.parameters.size());
    if (!fields.contains(":sequence")) {
      fail(section.items[1], fmt::format("social rule '{}' has no ':sequence': an undesired sequence names 2 or more "
                                         "actions",
                                         rule.name));
    }
    const SExpr& sequence = expect_list(*fields[":sequence"], "a list of steps '((action ?x ...) ...)'");
    Scope scope = scope_for(rule.parameters);
    for (const SExpr& step : sequence.items) rule.sequence.push_back(rule_step(scope, step, rule.name));
    if (rule.sequence.size() < 2) {
      fail(sequence, fmt::format("the ':sequence' of social rule '{}' has {} step{}; it needs 2 or more", rule.name,
                                 rule.sequence.size(), rule.sequence.size() == 1 ? "" : "s"));
    }
    // A parameter no step names would count every occurrence once per value it can take.
    std::vector<bool> named(rule.parameter_count, false);
    for (const SocialRule::Step& step : rule.sequence) {
      for (const Term& t : step.arguments) {
        if (t.is_variable()) named[t.index] = true;
      }
    }
    for (VariableIndex v = 0; v < rule.parameter_count; ++v) {
      if (named[v]) continue;
      const SExpr* declared = parameters;
      for (const SExpr& item : parameters->items) {
        if (item.is_atom() && item.text == rule.parameters[v].name) declared = &item;
      }
      fail(*declared, fmt::format("parameter '{}' of social rule '{}' is named by no step of ':sequence' (a variable "
                                  "only the condition needs goes under 'exists')",
                                  rule.parameters[v].name, rule.name));
    }
    if (fields.contains(":condition")) {
      Scope condition_scope = scope_for(rule.parameters);
      rule.condition = formula(condition_scope, *fields[":condition"]);
    }
  }

  SocialRule::Step rule_step(const Scope& scope, const SExpr& e, const std::string& rule) const {
    expect_list(e, "a step '(action ?x ...)'");
    if (e.items.empty()) fail(e, "expected a step '(action ?x ...)'");
    std::string_view name = expect_name(e.items[0], "an action name");
    auto task = domain_.find_task(name);
    if (task && !domain_.tasks[*task].primitive) {
      fail(e.items[0],
           fmt::format("'{}' in social rule '{}' is a compound task, but a sequence names actions", name, rule));
    }
    if (!task) {
      std::map<std::string, ActionId> actions;
      for (ActionId a = 0; a < domain_.actions.size(); ++a) actions.emplace(domain_.actions[a].name, a);
      fail(e.items[0], fmt::format("unknown action '{}' in social rule '{}'{}", name, rule, suggestion(actions, name)));
    }
    const Action& action = domain_.actions[domain_.tasks[*task].action];
    if (e.items.size() - 1 != action.parameter_count) {
      throw core::InputError(
          core::Diagnostic{where(e.items[0]),
                           fmt::format("action '{}' takes {} argument{}, given {}", name, action.parameter_count,
                                       action.parameter_count == 1 ? "" : "s", e.items.size() - 1),
                           {{action.location, "declared here"}}});
    }
    SocialRule::Step step{domain_.tasks[*task].action, {}, where(e)};
    for (std::size_t i = 1; i < e.items.size(); ++i) step.arguments.push_back(term(scope, e.items[i]));
    return step;
  }

  Domain& domain_;
  std::vector<const SExpr*> constants_, predicates_;
  std::unordered_map<std::string, ObjectId> constant_index_;
  std::unordered_map<std::string, RuleId> rule_index_;
  std::optional<core::SourceLocation> total_cost_declared_;

 public:
  // Set while reading a problem, so that terms may name the problem's objects.
  const std::unordered_map<std::string, ObjectId>* problem_objects_ = nullptr;
  const std::vector<Object>* object_list_ = nullptr;
  void index_constants() {
    for (ObjectId i = 0; i < domain_.constants.size(); ++i) constant_index_.emplace(domain_.constants[i].name, i);
  }
};

class ProblemReader : public Reader {
 public:
  // The term reader is the domain reader, frozen: with frozen_ set it never changes the domain (a new
  // `either` type is refused instead), which is what makes the const_cast safe.
  ProblemReader(std::string file, const Domain& domain, Problem& problem)
      : Reader(file), domain_(domain), problem_(problem), terms_(std::move(file), const_cast<Domain&>(domain)) {
    terms_.index_constants();
    terms_.frozen_ = true;
  }

  void read(const std::vector<SExpr>& top) {
    if (top.size() > 1) fail(top[1], "unexpected text after the problem definition");
    const SExpr& define = top[0];
    if (!define.is_list || define.items.empty() || !is_keyword(define.items[0], "define")) {
      fail(define, "expected '(define (problem NAME) ...)'");
    }
    problem_.file = file_;
    problem_.location = where(define);
    if (define.items.size() < 2 || !define.items[1].is_list || define.items[1].items.size() != 2 ||
        !is_keyword(define.items[1].items[0], "problem")) {
      fail(define.items.size() < 2 ? define : define.items[1],
           is_keyword(define.items.size() >= 2 && define.items[1].is_list && !define.items[1].items.empty()
                          ? define.items[1].items[0]
                          : define,
                      "domain")
               ? "this is a domain file; expected '(problem NAME)' after 'define'"
               : "expected '(problem NAME)' after 'define'");
    }
    problem_.name = std::string(expect_name(define.items[1].items[1], "a problem name"));
    for (const Object& constant : domain_.constants) {
      problem_.object_index.emplace(constant.name, static_cast<ObjectId>(problem_.objects.size()));
      problem_.objects.push_back(constant);
    }
    const SExpr* htn = nullptr;
    const SExpr* init = nullptr;
    const SExpr* goal = nullptr;
    std::vector<const SExpr*> beliefs;
    bool has_domain = false;
    for (std::size_t i = 2; i < define.items.size(); ++i) {
      const SExpr& section = define.items[i];
      if (!section.is_list || section.items.empty() || !section.items[0].is_atom()) {
        fail(section, "expected a section such as '(:objects ...)'");
      }
      std::string keyword = lowercase(section.items[0].text);
      if (keyword == ":domain") {
        if (section.items.size() != 2) fail(section, "expected '(:domain NAME)'");
        problem_.domain_name = std::string(expect_name(section.items[1], "a domain name"));
        if (lowercase(problem_.domain_name) != lowercase(domain_.name)) {
          throw core::InputError(
              core::Diagnostic{where(section.items[1]),
                               fmt::format("problem '{}' is for domain '{}', but the domain read is '{}'",
                                           problem_.name, problem_.domain_name, domain_.name),
                               {{domain_.location, fmt::format("domain '{}' defined here", domain_.name)}}});
        }
        has_domain = true;
      } else if (keyword == ":requirements") {
        continue;
      } else if (keyword == ":objects") {
        read_objects(section);
      } else if (keyword == ":htn") {
        if (htn != nullptr) fail(section, "the problem has two ':htn' sections");
        htn = &section;
      } else if (keyword == ":init") {
        if (init != nullptr) fail(section, "the problem has two ':init' sections");
        init = &section;
      } else if (keyword == ":goal") {
        if (goal != nullptr) fail(section, "the problem has two ':goal' sections");
        goal = &section;
      } else if (keyword == ":beliefs") {
        beliefs.push_back(&section);
      } else {
        fail(section.items[0], fmt::format("unknown problem section '{}'", section.items[0].text));
      }
    }
    if (!has_domain) fail(define.items[1], "the problem does not name its domain: expected '(:domain NAME)'");
    terms_.problem_objects_ = &problem_.object_index;
    terms_.object_list_ = &problem_.objects;
    problem_.init_location = init != nullptr ? where(*init) : problem_.location;
    if (init != nullptr) read_init(*init);
    if (htn != nullptr) read_htn(*htn);
    if (goal != nullptr) {
      if (goal->items.size() != 2) fail(*goal, "expected '(:goal FORMULA)'");
      std::vector<Variable> variables;
      auto scope = terms_.scope_for(variables);
      problem_.goal = terms_.formula(scope, goal->items[1]);
      problem_.goal_variables = std::move(variables);
    }
    if (htn == nullptr && goal == nullptr) fail(define, "the problem has neither an ':htn' nor a ':goal'");
    for (const SExpr* section : beliefs) read_beliefs(*section);
  }

 private:
  void read_objects(const SExpr& section) {
    SExpr rest = section;
    rest.items.erase(rest.items.begin());
    for (TypedName& typed : terms_.typed_list(rest, false)) {
      std::string name(typed.name->text);
      if (auto existing = problem_.object_index.find(name); existing != problem_.object_index.end()) {
        const Object& first = problem_.objects[existing->second];
        // Declaring a domain constant again as an object of the same type is common and harmless.
        if (existing->second < domain_.constants.size()) {
          for (TypeId t : typed.types) {
            if (std::find(first.types.begin(), first.types.end(), t) == first.types.end()) {
              problem_.objects[existing->second].types.push_back(t);
            }
          }
          continue;
        }
        throw core::InputError(core::Diagnostic{where(*typed.name),
                                                fmt::format("object '{}' is declared twice", name),
                                                {{first.location, "first declared here"}}});
      }
      problem_.object_index.emplace(name, static_cast<ObjectId>(problem_.objects.size()));
      problem_.objects.push_back({name, typed.types, where(*typed.name)});
    }
  }

  void read_init(const SExpr& section) {
    std::vector<Variable> none_variables;
    auto scope = terms_.scope_for(none_variables);
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& fact = expect_list(section.items[i], "a fact '(predicate objects...)'");
      if (fact.items.empty()) fail(fact, "expected a fact '(predicate objects...)'");
      if (is_keyword(fact.items[0], "=")) {
        function_value(scope, fact);
        continue;
      }
      if (is_keyword(fact.items[0], "not")) {
        fail(fact.items[0],
             "':init' lists only the facts that hold: leave out '(not ...)', a fact not listed is false");
      }
      Atom a = terms_.atom(scope, fact);
      GroundAtom ground{a.predicate, {}};
      for (const Term& t : a.arguments) ground.arguments.push_back(t.index);
      problem_.init.push_back(std::move(ground));
    }
  }

  // `(:beliefs AGENT LITERAL...)`, each literal `(p a b)`, `(not (p a b))` or `(unknown (p a b))`.
  void read_beliefs(const SExpr& section) {
    if (!domain_.agent_type) fail(section.items[0], "':beliefs' needs agents, but the domain declares no type 'agent'");
    if (section.items.size() < 2 || section.items[1].is_list) {
      fail(section.items.size() < 2 ? section : section.items[1],
           "expected '(:beliefs AGENT LITERAL...)': the agent whose initial beliefs differ from the true state");
    }
    std::vector<Variable> none_variables;
    auto scope = terms_.scope_for(none_variables);
    const SExpr& name = section.items[1];
    Term agent = terms_.term(scope, name);
    if (!has_type(domain_, problem_, agent.index, *domain_.agent_type)) {
      fail(name, fmt::format("'{}' is not an agent: a belief state belongs to an object of type 'agent' or a subtype",
                             name.text));
    }
    for (const BeliefState& other : problem_.beliefs) {
      if (other.agent == agent.index) {
        throw core::InputError(core::Diagnostic{where(name),
                                                fmt::format("agent '{}' has two belief states", name.text),
                                                {{other.location, "first given here"}}});
      }
    }
    BeliefState state{agent.index, {}, where(name)};
    for (std::size_t i = 2; i < section.items.size(); ++i) {
      const SExpr* fact =
          &terms_.expect_list(section.items[i], "a belief '(p ...)', '(not (p ...))' or '(unknown (p ...))'");
      if (fact->items.empty()) fail(*fact, "expected a belief '(p ...)', '(not (p ...))' or '(unknown (p ...))'");
      BeliefLiteral literal;
      literal.location = where(*fact);
      bool negated = is_keyword(fact->items[0], "not");
      if (negated || is_keyword(fact->items[0], "unknown")) {
        if (fact->items.size() != 2 || !fact->items[1].is_list || fact->items[1].items.empty()) {
          fail(*fact, fmt::format("expected '({} (predicate objects...))'", fact->items[0].text));
        }
        literal.value = negated ? BeliefLiteral::Value::False : BeliefLiteral::Value::Unknown;
        fact = &fact->items[1];
      }
      if (is_keyword(fact->items[0], "=")) fail(fact->items[0], "a belief is about a fact, not a function value");
      Atom a = terms_.atom(scope, *fact);
      literal.atom.predicate = a.predicate;
      for (const Term& t : a.arguments) literal.atom.arguments.push_back(t.index);
      for (const BeliefLiteral& other : state.literals) {
        if (other.atom == literal.atom) {
          throw core::InputError(
              core::Diagnostic{where(*fact),
                               fmt::format("agent '{}' believes {} twice", name.text, text_of(*fact)),
                               {{other.location, "first given here"}}});
        }
      }
      state.literals.push_back(std::move(literal));
    }
    problem_.beliefs.push_back(std::move(state));
  }

  // `(= (f a b) 3.5)` in :init; `(= (total-cost) 0)` is accepted and ignored, every plan's cost starting at 0.
  void function_value(const auto& scope, const SExpr& fact) {
    if (fact.items.size() != 3 || !fact.items[1].is_list || fact.items[1].items.empty()) {
      fail(fact, "expected a function value '(= (function objects...) NUMBER)'");
    }
    const SExpr& target = fact.items[1];
    const SExpr& value = fact.items[2];
    bool total_cost = is_keyword(target.items[0], "total-cost");
    if (total_cost && target.items.size() != 1) fail(target.items[1], "'total-cost' takes no arguments");
    std::optional<std::pair<FunctionId, std::vector<Term>>> term;
    if (!total_cost) term = terms_.function_term(scope, target);
    std::optional<double> amount = number(value);
    if (!amount) {
      fail(value, fmt::format("expected a number as the value of '{}', found '{}'", text_of(target),
                              value.is_list ? std::string("(...)") : std::string(value.text)));
    }
    if (total_cost) return;
    FunctionValue result{term->first, {}, *amount, where(fact)};
    for (const Term& t : term->second) result.arguments.push_back(t.index);
    auto [first, is_new] =
        value_index_.emplace(std::make_pair(result.function, result.arguments), problem_.function_values.size());
    if (!is_new) {
      throw core::InputError(
          core::Diagnostic{where(fact),
                           fmt::format("the value of '{}' is given twice", text_of(target)),
                           {{problem_.function_values[first->second].location, "first given here"}}});
    }
    problem_.function_values.push_back(std::move(result));
  }

  // `(f a b)` as written, for messages.
  // Appended piece by piece: GCC 12 at -O3 takes `" " + std::string&&` (the operator that inserts into the
  // temporary) for an overlapping copy and warns -Wrestrict (GCC bug 105329).
  static std::string text_of(const SExpr& e) {
    if (e.is_atom()) return std::string(e.text);
    std::string text(1, '(');
    for (std::size_t i = 0; i < e.items.size(); ++i) {
      if (i > 0) text += ' ';
      text += text_of(e.items[i]);
    }
    text += ')';
    return text;
  }

  void read_htn(const SExpr& section) {
    std::unordered_map<std::string, const SExpr*> fields;
    for (std::size_t i = 1; i < section.items.size(); i += 2) {
      const SExpr& key = section.items[i];
      static const std::set<std::string> allowed = {":parameters",    ":subtasks", ":tasks",      ":ordered-subtasks",
                                                    ":ordered-tasks", ":ordering", ":constraints"};
      if (!key.is_atom() || !allowed.contains(lowercase(key.text))) {
        fail(key, fmt::format("unknown keyword '{}' in ':htn'", key.is_atom() ? std::string(key.text) : "(...)"));
      }
      if (i + 1 >= section.items.size()) fail(key, fmt::format("expected a value after '{}'", key.text));
      fields.emplace(lowercase(key.text), &section.items[i + 1]);
    }
    TaskNetwork network;
    if (auto found = fields.find(":parameters"); found != fields.end()) {
      for (TypedName& typed : terms_.typed_list(terms_.expect_list(*found->second, "a parameter list"), true)) {
        network.variables.push_back({std::string(typed.name->text), typed.types[0]});
      }
    }
    network.parameter_count = static_cast<std::uint32_t>(network.variables.size());
    auto scope = terms_.scope_for(network.variables);
    terms_.task_network(scope, fields, network, section);
    problem_.initial_network = std::move(network);
  }

  const Domain& domain_;
  Problem& problem_;
  DomainReader terms_;
  std::map<std::pair<FunctionId, std::vector<ObjectId>>, std::size_t> value_index_;
};

}  // namespace

Domain read_domain(std::string_view text, const std::string& file) {
  core::check_text(text, file);  // names become JSON plans and Prolog atoms, which take only UTF-8
  std::vector<SExpr> top = detail::parse_sexprs(text, file);
  Domain domain;
  DomainReader reader(file, domain);
  reader.read(top);
  return domain;
}

Problem read_problem(std::string_view text, const std::string& file, const Domain& domain) {
  core::check_text(text, file);
  std::vector<SExpr> top = detail::parse_sexprs(text, file);
  Problem problem;
  ProblemReader reader(file, domain, problem);
  reader.read(top);
  return problem;
}

Domain read_domain_file(const std::string& path) { return read_domain(core::read_text_file(path), path); }

Problem read_problem_file(const std::string& path, const Domain& domain) {
  return read_problem(core::read_text_file(path), path, domain);
}

}  // namespace saphari::htn
