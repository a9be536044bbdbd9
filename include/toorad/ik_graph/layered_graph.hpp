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

/// Buffers of the search, reused across calls, and its incremental form: a caller that produces a
/// layer's nodes one at a time asks, before it spends work on a candidate node (a collision test,
/// a JLWKI), whether any path reaches it, and adds only the nodes it keeps:
///
///     ws.start();
///     for each layer: ws.open_layer();
///                     for each candidate: if (ws.find_parent(edge) && keep) ws.add_node(value, id);
///                     if (ws.layer_size(l) == 0) break;  // no path passes this layer
///     LayeredPathSummary s = ws.finish();
///
/// `edge(id)` says whether the previous layer's node with caller id `id` links to the candidate.
/// The result (depth, total, path) is the one best_layered_path gives for the same graph, node for
/// node and bit for bit: a node's best total is its best linked predecessor's plus its value, with
/// the predecessors tried in order of total (highest first, lowest node first among equals).
/// After reserve(layers, nodes) a graph of at most that many layers and nodes allocates nothing.
template <class Scalar>
class LayeredGraphWorkspace {
 public:
  void reserve(std::size_t layers, std::size_t nodes) {
    offsets_.reserve(layers + 1);
    best_.reserve(nodes);
    parent_.reserve(nodes);
    id_.reserve(nodes);
    order_.reserve(nodes);
    path_.reserve(layers);
  }
  /// Caller ids of the nodes of the last path found, one per layer 0 … depth−1.
  const std::vector<int>& path() const noexcept { return path_; }

  /// Begins a new graph (no layers).
  void start() noexcept {
    offsets_.clear();
    best_.clear();
    parent_.clear();
    id_.clear();
    order_.clear();
    path_.clear();
    offsets_.push_back(0);
  }
  /// Layers opened since start().
  int layers() const noexcept { return static_cast<int>(offsets_.size()) - 1; }
  /// Nodes added to layer l < layers().
  int layer_size(int l) const noexcept {
    return static_cast<int>(offsets_[static_cast<std::size_t>(l) + 1] - offsets_[static_cast<std::size_t>(l)]);
  }
  /// Opens the next layer: the previous one's nodes are put in predecessor order.
  /// Complexity: O(n log n) for the previous layer's n nodes.
  void open_layer() {
    const int l = layers();
    order_.clear();
    if (l > 0) {
      for (int i = 0; i < layer_size(l - 1); ++i) order_.push_back(i);
      const std::size_t base = offsets_[static_cast<std::size_t>(l) - 1];
      std::sort(order_.begin(), order_.end(), [&](int a, int b) {
        const Scalar ba = best_[base + static_cast<std::size_t>(a)], bb = best_[base + static_cast<std::size_t>(b)];
        return ba > bb || (ba == bb && a < b);
      });
    }
    offsets_.push_back(offsets_.back());
  }
  /// Whether some path reaches a candidate node of the open layer: on layer 0 always; else whether
  /// edge(id) holds for some node of the previous layer (by its caller id); the first such node in
  /// predecessor order is remembered for add_node.
  /// Complexity: edge tests until the first that holds (all of the previous layer's when none does).
  template <class EdgeFn>
  bool find_parent(EdgeFn&& edge) {
    const int l = layers() - 1;
    if (l == 0) {
      pending_parent_ = -1;
      return true;
    }
    const std::size_t base = offsets_[static_cast<std::size_t>(l) - 1];
    for (int i : order_) {
      if (edge(id_[base + static_cast<std::size_t>(i)])) {
        pending_parent_ = i;
        return true;
      }
    }
    return false;
  }
  /// Adds a node of value `value` and caller id `id` to the open layer, linked to the predecessor
  /// the last find_parent (which must have returned true) found. A NaN value adds nothing (false).
  bool add_node(Scalar value, int id) {
    if (!(value == value)) return false;
    const int l = layers() - 1;
    Scalar total = value;
    if (l > 0) total += best_[offsets_[static_cast<std::size_t>(l) - 1] + static_cast<std::size_t>(pending_parent_)];
    best_.push_back(total);
    parent_.push_back(pending_parent_);
    id_.push_back(id);
    ++offsets_.back();
    return true;
  }
  /// The best path over the layers opened: through every layer if they are all non-empty, else
  /// through the layers before the first empty one. Its caller ids are left in path().
  LayeredPathSummary finish() {
    LayeredPathSummary out;
    path_.clear();
    int depth = 0;
    while (depth < layers() && layer_size(depth) > 0) ++depth;
    if (depth == 0) return out;
    const int last = depth - 1;
    const std::size_t base = offsets_[static_cast<std::size_t>(last)];
    int node = 0;
    for (int i = 1; i < layer_size(last); ++i)
      if (best_[base + static_cast<std::size_t>(i)] > best_[base + static_cast<std::size_t>(node)]) node = i;
    out.depth = depth;
    out.complete = depth == layers();
    out.total = static_cast<double>(best_[base + static_cast<std::size_t>(node)]);
    path_.resize(static_cast<std::size_t>(depth));
    for (int l = last; l >= 0; --l) {
      const std::size_t at = offsets_[static_cast<std::size_t>(l)] + static_cast<std::size_t>(node);
      path_[static_cast<std::size_t>(l)] = id_[at];
      node = parent_[at];
    }
    return out;
  }

 private:
  std::vector<std::size_t> offsets_;  // layer l's nodes: [offsets_[l], offsets_[l + 1])
  std::vector<Scalar> best_;          // per node, the best total of a path from layer 0 ending there
  std::vector<int> parent_;           // per node, its predecessor's index in the previous layer
  std::vector<int> id_;               // per node, the caller's id
  std::vector<int> order_;            // the previous layer's nodes, best first
  std::vector<int> path_;
  int pending_parent_ = -1;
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
  ws.start();
  for (int l = 0; l < layer_count; ++l) {
    ws.open_layer();
    for (int j = 0; j < static_cast<int>(layer_size(l)); ++j) {
      const Scalar v = static_cast<Scalar>(value(l, j));
      if (v == v && ws.find_parent([&](int i) { return edge(l - 1, i, j); })) ws.add_node(v, j);
    }
    if (ws.layer_size(l) == 0) break;
  }
  return ws.finish();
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
