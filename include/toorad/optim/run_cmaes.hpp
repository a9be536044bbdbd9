#pragma once
/// @file
/// The ask/tell loop of CMA-ES for searches that own their Cmaes (planner levels keep one per
/// workspace and reset it per seed): TOORAD's arm level and robot level both run through
/// run_cmaes with a per-slot evaluator. cmaes_minimize (cmaes.hpp) is the one-call form for a
/// plain function.

#include <cstddef>
#include <utility>
#include <vector>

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

/// run_cmaes with each population's slots split over the processes of `group` (null: this process
/// alone) as well as `pool`: `results[k] = evaluate(k, x_k)` by parallel_map (core/parallel.hpp;
/// T is_bytewise_copyable), so every process holds every slot's result; the fitness of slot k is
/// `cost(results[k])`; then `on_evaluated(population, results)` on every process. Every process
/// runs the same CMA-ES, so they stay in step: the same run, bit for bit, as one process.
/// Collective over the group.
/// Allocation: what parallel_map's sharing allocates (none without a group), and what `evaluate`
/// and `on_evaluated` allocate. Complexity: as run_cmaes.
/// @return es.status() when the run stops.
template <class Scalar, int N, class T, class Evaluate, class Cost, class OnEvaluated>
CmaesStatus run_cmaes(Cmaes<Scalar, N>& es, ThreadPool* pool, const ProcessGroup* group, std::vector<T>& results,
                      Evaluate&& evaluate, Cost&& cost, OnEvaluated&& on_evaluated) {
  while (es.status() == CmaesStatus::Running) {
    const auto& population = es.ask();
    parallel_map(
        pool, group, static_cast<std::size_t>(population.cols()),
        [&](std::size_t k) { return evaluate(k, population.col(static_cast<Eigen::Index>(k))); }, results);
    VecX<Scalar>& fitness = es.fitness();
    for (Eigen::Index k = 0; k < population.cols(); ++k) fitness[k] = cost(results[static_cast<std::size_t>(k)]);
    on_evaluated(population, std::as_const(results));
    es.tell(fitness);
  }
  return es.status();
}

}  // namespace toorad
