#pragma once
/// @file
/// Shortest edge-path (geodesic) distances over a mesh, from a set of source vertices: what the
/// cloth's tethers (long-range attachments, Kim et al. 2012) are measured with at build time.

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>
#include <vector>

#include "toorad/core/types.hpp"

namespace toorad {

/// For each source, the length of the shortest path along `edges` from it to every vertex, edges
/// weighted by their length in `positions` (Dijkstra's algorithm); +∞ for vertices the source does
/// not reach. distance[s][v] for source s = sources[s].
/// Allocation: the result, the adjacency and a queue. Complexity: O(sources · E log V).
template <class Scalar>
std::vector<std::vector<Scalar>> edge_geodesic_distances(const Eigen::Matrix<Scalar, 3, Eigen::Dynamic>& positions,
                                                         const std::vector<std::array<int, 2>>& edges,
                                                         const std::vector<int>& sources) {
  const auto n = static_cast<std::size_t>(positions.cols());
  // Adjacency (CSR) of the edges, with their lengths.
  std::vector<int> start(n + 1, 0), next;
  std::vector<Scalar> length;
  for (const auto& e : edges) {
    ++start[static_cast<std::size_t>(e[0]) + 1];
    ++start[static_cast<std::size_t>(e[1]) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  next.resize(static_cast<std::size_t>(start.back()));
  length.resize(next.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& e : edges) {
    const Scalar l = (positions.col(e[0]) - positions.col(e[1])).norm();
    for (int side = 0; side < 2; ++side) {
      const int u = e[static_cast<std::size_t>(side)], v = e[static_cast<std::size_t>(1 - side)];
      const auto slot = static_cast<std::size_t>(fill[static_cast<std::size_t>(u)]++);
      next[slot] = v;
      length[slot] = l;
    }
  }
  const Scalar infinity = std::numeric_limits<Scalar>::infinity();
  std::vector<std::vector<Scalar>> distance(sources.size(), std::vector<Scalar>(n, infinity));
  using Item = std::pair<Scalar, int>;
  for (std::size_t g = 0; g < sources.size(); ++g) {
    std::vector<Scalar>& d = distance[g];
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    d[static_cast<std::size_t>(sources[g])] = 0;
    queue.push({Scalar(0), sources[g]});
    while (!queue.empty()) {
      const auto [du, u] = queue.top();
      queue.pop();
      if (du > d[static_cast<std::size_t>(u)]) continue;
      for (int s = start[static_cast<std::size_t>(u)]; s < start[static_cast<std::size_t>(u) + 1]; ++s) {
        const int v = next[static_cast<std::size_t>(s)];
        const Scalar dv = du + length[static_cast<std::size_t>(s)];
        if (dv < d[static_cast<std::size_t>(v)]) {
          d[static_cast<std::size_t>(v)] = dv;
          queue.push({dv, v});
        }
      }
    }
  }
  return distance;
}

}  // namespace toorad
