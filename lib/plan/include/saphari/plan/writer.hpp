#pragma once
/// Plan writers: the native line format, JSON and the competition's (IPC) block format.
///
/// Every format opens with the header `;; saphari-plan 2 hatp-plan VERSION seed=N` (in JSON its fields are the
/// first keys of the object). Output depends only on the plan: the same plan gives the same bytes.
///
/// Native, version 2 (`;;` starts a comment line; one record per line, fields separated by one space):
///
///     ;; saphari-plan 2 hatp-plan 0.1.0 seed=0
///     domain transport
///     problem p01
///     length 2
///     action 0 drive truck-0 city-loc-1 city-loc-0
///     action 1 noop truck-0 city-loc-0
///     root 2
///     task 2 get-to truck-0 city-loc-0 -> m-drive 0 1
///
/// `domain` and `problem` are left out when the plan does not know them; `length` is the number of
/// `action` lines. An annotated plan (Plan::annotated: a domain with HATP extensions, see plan/streams.hpp)
/// has, after `length`, the lines `cost C` (the total), `action-cost C`, one `penalty RULE P` per social rule,
/// `makespan T`, `optimality proven|...` when the search was asked for the least cost, and one
/// `stream AGENT IDS...` per agent; and its action lines end with `key=value` attributes:
///
///     action 4 handover robot1 bracket1 human1 actors=robot1,human1 cost=2 duration=1.5 start=3 end=4.5 after=2
///
/// (`actors` and `after` are left out when empty; `after` lists the ids of the other agents' actions this one
/// waits for.) Numbers are written with at most 6 decimals, trailing zeros dropped. Version 1 is version 2
/// without annotations; a version 1 file reads as before.
///
/// IPC: the header line, then `==>`, one line `ID NAME ARGS` per action, `root IDS`, one line
/// `ID TASK ARGS -> METHOD SUBTASK-IDS` per decomposition, and `<==`.
///
///     std::ostringstream out;
///     plan::write_plan(out, plan, plan::PlanFormat::Ipc);

#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "saphari/plan/plan.hpp"

namespace saphari::plan {

enum class PlanFormat { Native, Json, Ipc };

/// The newest native/JSON plan format version this saphari reads and the one it writes.
inline constexpr int plan_format_version = 2;

/// The name of the format as the `--format` flag spells it: "native", "json", "ipc".
std::string_view plan_format_name(PlanFormat format);

/// Parses a `--format` value ("native", "json" or "ipc", lower case); nullopt for anything else.
std::optional<PlanFormat> parse_plan_format(std::string_view name);

/// Writes `plan` in `format`. Throws std::invalid_argument (misuse) when a name cannot be written: empty,
/// holding white space, control characters, '=' or ';', or `->`, or (in JSON) not valid UTF-8.
void write_plan(std::ostream& out, const Plan& plan, PlanFormat format);

/// write_plan into a string.
std::string plan_to_string(const Plan& plan, PlanFormat format);

/// A number as the plan files write it: fixed point, at most 6 decimals, no trailing zeros ("2.5", "3").
std::string format_number(double value);

/// Whether `name` can be written as an action, task, method or object name in every plan format.
bool is_plan_name(std::string_view name);

}  // namespace saphari::plan
