#include <fmt/format.h>

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "bounds.hpp"
#include "dynamics.hpp"
#include "saphari/pomdp/policy.hpp"

namespace saphari::pomdp {
namespace {

std::string escaped(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string quoted(std::string_view text) { return '"' + escaped(text) + '"'; }

// A DOT label of several lines: each line escaped on its own, then joined by DOT's own "\n" escape. Escaping
// the joined text instead would double the backslash, and Graphviz would print a literal "\n".
std::string quoted_lines(const std::vector<std::string>& lines) {
  std::string out = "\"";
  for (std::size_t i = 0; i < lines.size(); ++i) out += (i == 0 ? "" : "\\n") + escaped(lines[i]);
  return out + '"';
}

}  // namespace

void write_policy_graph(std::ostream& out, const Model& model, const Policy& policy, const GraphOptions& options) {
  detail::Dynamics dynamics(model);
  detail::AlphaSet vectors(model.state_count());
  for (const AlphaVector& vector : policy.vectors) vectors.add(vector.values, vector.action);
  // Nodes are numbered in the order they are reached, so the file does not depend on the vectors' order.
  std::map<std::size_t, std::size_t> node_of_vector;
  std::deque<std::pair<std::size_t, detail::SparseBelief>> frontier;
  std::vector<std::size_t> vector_of_node;
  const auto node_for = [&](const detail::SparseBelief& belief) {
    double value;
    const std::size_t vector = vectors.best(belief, value);
    auto [it, inserted] = node_of_vector.try_emplace(vector, vector_of_node.size());
    if (inserted) {
      vector_of_node.push_back(vector);
      if (vector_of_node.size() <= options.max_nodes) frontier.emplace_back(it->second, belief);
    }
    return it->second;
  };
  std::vector<std::string> edges;
  node_for(detail::SparseBelief::from_dense(model.start));
  std::vector<detail::SparseBelief> successors;
  while (!frontier.empty()) {
    auto [node, belief] = std::move(frontier.front());
    frontier.pop_front();
    const std::size_t action = vectors.action(vector_of_node[node]);
    dynamics.successors(belief, action, successors);
    // Observations leading to the same node share one edge, labelled with all of them.
    std::map<std::size_t, std::vector<std::string>> labels;
    for (std::size_t o = 0; o < successors.size(); ++o) {
      detail::SparseBelief& next = successors[o];
      const double probability = next.sum();
      if (probability < options.min_probability) continue;
      next.scale(1.0 / probability);
      const std::size_t target = node_for(next);
      labels[target].push_back(model.observations[o]);
    }
    for (const auto& [target, observations] : labels)
      edges.push_back(fmt::format("  n{} -> n{} [label={}];", node, target, quoted_lines(observations)));
  }
  out << "digraph policy {\n  rankdir=LR;\n  node [shape=box, style=rounded];\n";
  const std::size_t shown = std::min(vector_of_node.size(), options.max_nodes);
  for (std::size_t node = 0; node < vector_of_node.size(); ++node)
    out << fmt::format("  n{} [label={}{}];\n", node, quoted(model.actions[vectors.action(vector_of_node[node])]),
                       node == 0 ? ", penwidth=2" : "");
  for (const std::string& edge : edges) out << edge << '\n';
  if (shown < vector_of_node.size())
    out << fmt::format("  // cut at {} expanded nodes (--max-nodes); {} more were reached\n", options.max_nodes,
                       vector_of_node.size() - shown);
  out << "}\n";
}

}  // namespace saphari::pomdp
