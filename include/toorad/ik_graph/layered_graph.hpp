#pragma once
/// @file
/// The best path through a layered graph of IK solutions: one layer per goal pose, nodes with a
/// value (JLWKI), edges only between consecutive layers. A virtual start node links to every node
/// of layer 0 and every node of the last layer links to a virtual end node.
///
/// Returned: the complete path (one node per layer) of maximal total value if one exists; else,
/// among the paths from layer 0 to the deepest layer any path reaches, the one of maximal total.
/// This is exact: a dynamic program over the layers (the graph is a DAG in layer order) computes,
/// for every node, the best total of a path from layer 0 ending there. TOORAD's search (a heap
/// that stopped when the end node was first popped) returned suboptimal paths in most random
/// graphs; this one is checked against brute-force enumeration.
///
/// Ties are broken deterministically: among equal totals the lowest node index wins, both for the
/// last node and for every predecessor (the predecessor of highest total wins even where adding the
/// node's value rounds two totals to the same sum). A node whose value is NaN is treated as absent.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "toorad/core/check.hpp"
#include "toorad/core/constants.hpp"

namespace toorad {

/// Depth and total of a best path; the nodes are in the workspace (LayeredGraphWorkspace::path).
struct LayeredPathSummary {
  bool complete = false;  ///< the path visits every layer
  int depth = 0;          ///< layers on the path (0: layer 0 is empty)
  double total = 0;       ///< sum of the node values on the path
};

/// A best path with its nodes.
struct LayeredPath {
  bool complete = false;
  int depth = 0;
  std::vector<int> nodes;  ///< node index in each of the layers 0 … depth−1
  double total = 0;
};

/// TOORAD's reach and manipulability ratios of a path over `layer_count` goals:
/// R_reach = N_p / N_total, R_manip = Σ value / N_total (both 0 for no layers).
struct LayeredScores {
  double reach = 0;
  double manipulability = 0;
};

/// R_reach and R_manip of a path through `layer_count` layers.
inline LayeredScores layered_scores(const LayeredPathSummary& path, int layer_count) noexcept {
  if (layer_count <= 0) return {};
  return {static_cast<double>(path.depth) / layer_count, path.total / layer_count};
}
inline LayeredScores layered_scores(const LayeredPath& path, int layer_count) noexcept {
  return layered_scores(LayeredPathSummary{path.complete, path.depth, path.total}, layer_count);
}

/// Buffers of the search, reused across calls. After reserve(layers, nodes) a search over at most
/// that many layers and nodes (all layers together) allocates nothing.
template <class Scalar>
class LayeredGraphWorkspace {
 public:
  void reserve(std::size_t layers, std::size_t nodes) {
    offsets_.reserve(layers + 1);
    best_.reserve(nodes);
    parent_.reserve(nodes);
    order_.reserve(nodes);
    path_.reserve(layers);
  }
  /// Nodes of the last path found, one per layer 0 … depth−1.
  const std::vector<int>& path() const noexcept { return path_; }

  template <class S, class SizeFn, class ValueFn, class EdgeFn>
  friend LayeredPathSummary best_layered_path(int, SizeFn&&, ValueFn&&, EdgeFn&&, LayeredGraphWorkspace<S>&);

 private:
  std::vector<std::size_t> offsets_;
  std::vector<Scalar> best_;
  std::vector<int> parent_;
  std::vector<int> order_;  // reached nodes of the current layer, best first
  std::vector<int> path_;
};

/// The allocation-free form: the graph is given by callables, so it can be read straight from IK
/// solution sets. `layer_size(l)` → number of nodes of layer l, `value(l, i)` → value of node i of
/// layer l, `edge(l, i, j)` → whether node i of layer l links to node j of layer l + 1.
/// The path's nodes are left in ws.path().
/// Allocation: none once ws is reserved for the graph's size. Complexity: O(Σ_l n_l log n_l) to
/// order each layer's reached nodes, then per node of the next layer edge tests in that order until
/// the first edge: O(Σ_l n_l·n_{l+1}) in the worst case (a sparse graph), ~n_{l+1} when most pairs
/// link.
template <class Scalar, class SizeFn, class ValueFn, class EdgeFn>
LayeredPathSummary best_layered_path(int layer_count, SizeFn&& layer_size, ValueFn&& value, EdgeFn&& edge,
                                     LayeredGraphWorkspace<Scalar>& ws) {
  constexpr Scalar kUnreached = -std::numeric_limits<Scalar>::infinity();
  ws.path_.clear();
  ws.offsets_.clear();
  ws.best_.clear();
  ws.parent_.clear();
  LayeredPathSummary out;
  if (layer_count <= 0) return out;
  std::size_t nodes = 0;
  for (int l = 0; l < layer_count; ++l) {
    ws.offsets_.push_back(nodes);
    nodes += static_cast<std::size_t>(std::max(0, static_cast<int>(layer_size(l))));
  }
  ws.offsets_.push_back(nodes);
  ws.best_.resize(nodes, kUnreached);
  ws.parent_.resize(nodes, -1);
  auto count = [&](int l) {
    return static_cast<int>(ws.offsets_[static_cast<std::size_t>(l) + 1] - ws.offsets_[static_cast<std::size_t>(l)]);
  };
  auto at = [&](int l, int i) { return ws.offsets_[static_cast<std::size_t>(l)] + static_cast<std::size_t>(i); };

  int depth = 0;
  for (int i = 0; i < count(0); ++i) {
    const Scalar v = static_cast<Scalar>(value(0, i));
    if (v == v) {
      ws.best_[at(0, i)] = v;
      depth = 1;
    }
  }
  for (int l = 0; depth == l + 1 && l + 1 < layer_count; ++l) {
    // Predecessors by best total, highest first (lowest index first among equals): the first one
    // with an edge to j is j's best parent, and the same one a full scan in index order keeps.
    ws.order_.clear();
    for (int i = 0; i < count(l); ++i)
      if (ws.best_[at(l, i)] != kUnreached) ws.order_.push_back(i);
    std::sort(ws.order_.begin(), ws.order_.end(), [&](int a, int b) {
      const Scalar ba = ws.best_[at(l, a)], bb = ws.best_[at(l, b)];
      return ba > bb || (ba == bb && a < b);
    });
    for (int j = 0; j < count(l + 1); ++j) {
      const Scalar v = static_cast<Scalar>(value(l + 1, j));
      if (!(v == v)) continue;
      for (int i : ws.order_) {
        if (!edge(l, i, j)) continue;
        ws.best_[at(l + 1, j)] = ws.best_[at(l, i)] + v;
        ws.parent_[at(l + 1, j)] = i;
        depth = l + 2;
        break;
      }
    }
  }
  if (depth == 0) return out;
  const int last = depth - 1;
  int node = -1;
  for (int i = 0; i < count(last); ++i) {
    const Scalar b = ws.best_[at(last, i)];
    if (b != kUnreached && (node < 0 || b > ws.best_[at(last, node)])) node = i;
  }
  out.depth = depth;
  out.complete = depth == layer_count;
  out.total = static_cast<double>(ws.best_[at(last, node)]);
  ws.path_.resize(static_cast<std::size_t>(depth));
  for (int l = last; l >= 0; --l) {
    ws.path_[static_cast<std::size_t>(l)] = node;
    node = ws.parent_[at(l, node)];
  }
  return out;
}

/// Best path of a graph given as node values per layer (values[l][i]) and an edge predicate
/// `edge(l, i, j)` (node i of layer l → node j of layer l + 1).
/// Allocation: the returned path's nodes (and the workspace on first use). Complexity: as above.
template <class Scalar, class EdgeFn>
LayeredPath best_layered_path(const std::vector<std::vector<Scalar>>& values, EdgeFn&& edge,
                              LayeredGraphWorkspace<Scalar>& ws) {
  const LayeredPathSummary s = best_layered_path(
      static_cast<int>(values.size()),
      [&](int l) { return static_cast<int>(values[static_cast<std::size_t>(l)].size()); },
      [&](int l, int i) { return values[static_cast<std::size_t>(l)][static_cast<std::size_t>(i)]; }, edge, ws);
  return LayeredPath{s.complete, s.depth, ws.path(), s.total};
}

/// TOORAD's edge rule between two joint configurations: every non-continuous joint moves by less
/// than `threshold` [rad] (40° by default); continuous joints are ignored.
/// Allocation: none. Complexity: O(N).
template <class Vector, class Mask>
bool joint_step_within(const Vector& a, const Vector& b, const Mask& continuous,
                       double threshold = 40.0 * kPi / 180.0) noexcept {
  for (int i = 0; i < static_cast<int>(a.size()); ++i)
    if (!continuous[static_cast<std::size_t>(i)] && !(std::abs(a[i] - b[i]) < threshold)) return false;
  return true;
}

}  // namespace toorad
