#pragma once
/// What `wm-run --check` and `wm-run --list-variables` tell a user about their files before a run (issue 21).
///
/// The working-memory variables a releaser or a goal may name are those situation assessment writes (the
/// world's facts: `robot1.at(table)`, `cup1.robot1`, `dist(robot1,cup1)`, ... and the domain's facts the world
/// keeps: `poured(cup1)`), and those behaviours write (`L.searched`, `gotoxy(X,Y).arrived`). A name no one
/// writes is never true: a misspelt `C.prsent` silently holds a task back forever. check_variables() reads
/// every schema/2, method/3 and goal/2 clause of the LTM as written and reports each such name at its clause,
/// with the nearest names that are written.
///
///     wm::Scenario scenario = wm::load_scenario(files);          // reads and cross-checks the files
///     for (const core::Diagnostic& d : wm::check_variables(scenario)) core::report(std::cerr, d);
///     wm::write_variables(std::cout, scenario, seed);
///
/// Deliberately not checked: a variable whose name is a Prolog variable (`C.R`, bound when a node is made),
/// and what a releaser compares a number with.

#include <cstdint>
#include <ostream>
#include <vector>

#include "saphari/core/diagnostic.hpp"
#include "saphari/wm/executive.hpp"

namespace saphari::wm {

/// The releasers and goals of the scenario's LTM that name a variable nothing writes, in clause order.
std::vector<core::Diagnostic> check_variables(const Scenario& scenario);

/// Every variable situation assessment writes for the scenario's world at the start (placed by `seed`), with its
/// value, then the facts the domain's actions may make true or false (their predicates, typed), then the
/// variables behaviours write, each group under a `#` comment line.
void write_variables(std::ostream& out, const Scenario& scenario, std::uint64_t seed);

}  // namespace saphari::wm
