#pragma once
/// The HATP reading of a totally ordered plan: one action stream per agent, the cross-stream links where one
/// agent waits for another, the earliest schedule, and the cost with the social rules' penalties.
///
/// Links come from the found order by causal-link analysis with threat protection: executing the plan, each
/// action reads some atoms (every atom its precondition and its effects' conditions mention, quantifiers
/// expanded) and writes some (the effects that fire). An action must follow the last earlier writer of every
/// atom it reads or writes, and every earlier reader of an atom it writes since that atom's last writer. Any
/// order of the actions that keeps these orderings and each agent's stream executes like the found one and
/// ends in the same state. The orderings, with each stream's own, are transitively reduced; the links are
/// the remaining orderings between actions that share no agent. The earliest schedule starts every action
/// at the latest end among the actions it follows (its stream's previous action and its links).
///
/// Penalties (htn::SocialRule): wasted time, the time an agent's stream waits between the end of its previous
/// action (or 0) and the start of the next; an undesired sequence, each binding of the rule's variables for
/// which its actions occur in this order, with its condition holding before the first; effort balance, the
/// largest minus the smallest total action cost among the agents (a joint action counts for each actor);
/// crossed links, the number of links. Each measure is multiplied by the rule's penalty.
///
///     plan::annotate_streams(domain, problem, plan);  // fills the annotations, sets plan.annotated
///
/// A domain without agents has one implicit sequence: actions run one after another, with no streams or
/// links. Throws core::InputError when an action of the plan is not one of the domain's with declared
/// objects of the right types, or when a cost or duration is bad (htn/expression.hpp).

#include "saphari/htn/model.hpp"
#include "saphari/plan/plan.hpp"

namespace saphari::plan {

void annotate_streams(const htn::Domain& domain, const htn::Problem& problem, Plan& plan);

/// Whether the domain uses an HATP extension (agents, action costs, durations or social rules): its plans are
/// then annotated.
bool uses_hatp_extensions(const htn::Domain& domain);

}  // namespace saphari::plan
