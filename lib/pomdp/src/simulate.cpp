#include <cmath>
#include <stdexcept>

#include "bounds.hpp"
#include "dynamics.hpp"
#include "saphari/core/rng.hpp"
#include "saphari/pomdp/policy.hpp"

namespace saphari::pomdp {
namespace {

// A uniform number in [0, 1) from the top 53 bits: the same on every platform, unlike the standard
// distributions, whose algorithms the standard leaves to the library.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::size_t draw_column(std::mt19937_64& rng, const SparseMatrix& matrix, std::size_t row) {
  const double u = uniform(rng);
  double cumulative = 0;
  std::size_t last = 0;
  for (SparseMatrix::InnerIterator it(matrix, static_cast<Eigen::Index>(row)); it; ++it) {
    cumulative += it.value();
    last = static_cast<std::size_t>(it.col());
    if (u < cumulative) return last;
  }
  return last;  // rounding left u above the row's sum: the last possible entry
}

std::size_t draw_state(std::mt19937_64& rng, const detail::SparseBelief& belief) {
  const double u = uniform(rng);
  double cumulative = 0;
  for (std::size_t i = 0; i < belief.size(); ++i) {
    cumulative += belief.probabilities[i];
    if (u < cumulative) return belief.states[i];
  }
  return belief.states.back();
}

}  // namespace

SimulationResult simulate(const Model& model, const Policy& policy, const SimulationOptions& options) {
  if (options.runs == 0) throw std::invalid_argument("a simulation needs at least one run");
  std::size_t steps = options.steps;
  if (steps == 0) {
    if (model.discount >= 1) throw std::invalid_argument("an undiscounted model needs a number of steps");
    steps = static_cast<std::size_t>(std::ceil(std::log(1e-6) / std::log(model.discount)));
  }
  detail::Dynamics dynamics(model);
  detail::AlphaSet vectors(model.state_count());
  for (const AlphaVector& vector : policy.vectors) vectors.add(vector.values, vector.action);
  const detail::SparseBelief start = detail::SparseBelief::from_dense(model.start);
  std::mt19937_64 rng = core::RandomStreams(options.seed).stream("pomdp.simulate");
  std::vector<detail::SparseBelief> successors;
  double sum = 0, sum_of_squares = 0;
  core::Budget budget(options.limits);
  std::size_t done = 0;
  for (; done < options.runs; ++done) {
    if (budget.exhausted()) break;
    detail::SparseBelief belief = start;
    std::size_t state = draw_state(rng, belief);
    double total = 0, weight = 1;
    for (std::size_t t = 0; t < steps; ++t) {
      double value;
      const std::size_t action = vectors.action(vectors.best(belief, value));
      total += weight * model.reward(static_cast<Eigen::Index>(state), static_cast<Eigen::Index>(action));
      weight *= model.discount;
      state = draw_column(rng, model.transition[action], state);
      const std::size_t observation = draw_column(rng, model.observation[action], state);
      dynamics.successors(belief, action, successors);
      belief = std::move(successors[observation]);
      const double probability = belief.sum();
      if (probability <= 0) break;  // the model says this cannot happen; the belief has nowhere to go
      belief.scale(1.0 / probability);
    }
    sum += total;
    sum_of_squares += total * total;
  }
  SimulationResult result;
  result.runs = done;
  result.steps = steps;
  result.stopped = budget.stop_reason();
  if (done == 0) return result;
  const double n = static_cast<double>(done);
  result.mean = sum / n;
  const double variance = done > 1 ? std::max(0.0, (sum_of_squares - n * result.mean * result.mean) / (n - 1)) : 0;
  result.standard_error = std::sqrt(variance / n);
  result.confidence_low = result.mean - 1.96 * result.standard_error;
  result.confidence_high = result.mean + 1.96 * result.standard_error;
  return result;
}

}  // namespace saphari::pomdp
