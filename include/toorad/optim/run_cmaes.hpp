#pragma once
/// @file
/// The ask/tell loop of CMA-ES for searches that own their Cmaes (planner levels keep one per
/// workspace and reset it per seed): TOORAD's arm level and robot level both run through
/// run_cmaes with a per-slot evaluator. cmaes_minimize (cmaes.hpp) is the one-call form for a
/// plain function.

#include <cstddef>
#include <utility>

#include <Eigen/Core>

#include "toorad/core/parallel.hpp"
#include "toorad/optim/cmaes.hpp"

namespace toorad {

/// Runs `es` from its current state until it stops. Each iteration asks for a population, sets
/// `es.fitness()[k] = evaluate(k, x_k)` for every slot k (x_k the population's column k, in user
/// space; on `pool` when one is given, so that evaluate(k, ·) may write only to what slot k owns:
/// core/parallel.hpp), then calls `on_evaluated(population, fitness)` on the calling thread — the
/// place for reductions in slot order, which keep results identical for any thread count — and
/// tells the fitness.
/// Allocation: none beyond what `evaluate` and `on_evaluated` allocate. Complexity: iterations × λ
/// evaluations plus the CMA-ES updates.
/// @return es.status() when the run stops.
template <class Scalar, int N, class Evaluate, class OnEvaluated>
CmaesStatus run_cmaes(Cmaes<Scalar, N>& es, ThreadPool* pool, Evaluate&& evaluate, OnEvaluated&& on_evaluated) {
  while (es.status() == CmaesStatus::Running) {
    const auto& population = es.ask();
    VecX<Scalar>& fitness = es.fitness();
    parallel_for(pool, static_cast<std::size_t>(population.cols()), [&](std::size_t k) {
      const Eigen::Index slot = static_cast<Eigen::Index>(k);
      fitness[slot] = evaluate(k, population.col(slot));
    });
    on_evaluated(population, std::as_const(fitness));
    es.tell(fitness);
  }
  return es.status();
}

}  // namespace toorad
