#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <vector>

#include <toorad/core/constants.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/ik_graph/layered_graph.hpp>

#include "support/alloc_guard.hpp"

using namespace toorad;

namespace {

struct RandomGraph {
  std::vector<std::vector<double>> values;
  std::vector<std::vector<std::vector<char>>> edges;  // edges[l][i][j]
  bool edge(int l, int i, int j) const {
    return edges[static_cast<std::size_t>(l)][static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] != 0;
  }
};

RandomGraph random_graph(Rng& rng) {
  RandomGraph g;
  const int layers = 1 + static_cast<int>(rng.uniform_int(6));
  const double density = rng.uniform(0.1, 0.9);
  for (int l = 0; l < layers; ++l) {
    std::vector<double> layer(rng.uniform_int(5));
    // Values on a 1/4 grid so that ties happen and sums are exact.
    for (double& v : layer) v = 0.25 * static_cast<double>(rng.uniform_int(5));
    g.values.push_back(layer);
  }
  for (int l = 0; l + 1 < layers; ++l) {
    const std::size_t n = g.values[static_cast<std::size_t>(l)].size(),
                      m = g.values[static_cast<std::size_t>(l) + 1].size();
    std::vector<std::vector<char>> e(n, std::vector<char>(m));
    for (auto& row : e)
      for (char& c : row) c = rng.uniform() < density ? 1 : 0;
    g.edges.push_back(e);
  }
  return g;
}

// Brute force: every path from layer 0; keep the deepest, then the largest total, then the
// smallest node sequence read from the last layer backwards (the documented tie rule).
LayeredPath brute_force(const RandomGraph& g) {
  LayeredPath best;
  std::vector<int> path;
  std::function<void(int, double)> extend = [&](int l, double total) {
    const int depth = static_cast<int>(path.size());
    bool better = depth > best.depth || (depth == best.depth && total > best.total);
    if (depth == best.depth && total == best.total && depth > 0) {
      better = std::lexicographical_compare(path.rbegin(), path.rend(), best.nodes.rbegin(), best.nodes.rend());
    }
    if (depth > 0 && better) {
      best.depth = depth;
      best.total = total;
      best.nodes = path;
    }
    if (l + 1 >= static_cast<int>(g.values.size())) return;
    const int next = l + 1;
    for (int j = 0; j < static_cast<int>(g.values[static_cast<std::size_t>(next)].size()); ++j) {
      if (l >= 0 && !g.edge(l, path.back(), j)) continue;
      path.push_back(j);
      extend(next, total + g.values[static_cast<std::size_t>(next)][static_cast<std::size_t>(j)]);
      path.pop_back();
    }
  };
  extend(-1, 0.0);
  best.complete = best.depth == static_cast<int>(g.values.size());
  return best;
}

}  // namespace

TEST_CASE("ik_graph: best path equals brute-force enumeration on random layered graphs", "[ik_graph]") {
  Rng rng(31);
  LayeredGraphWorkspace<double> ws;
  int complete = 0, partial = 0, empty = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const RandomGraph g = random_graph(rng);
    const LayeredPath expected = brute_force(g);
    const LayeredPath got = best_layered_path(
        g.values, [&](int l, int i, int j) { return g.edge(l, i, j); }, ws);
    INFO("trial " << trial);
    REQUIRE(got.depth == expected.depth);
    CHECK(got.complete == expected.complete);
    CHECK(got.total == expected.total);
    CHECK(got.nodes == expected.nodes);
    // The path is a real path with that total.
    double total = 0;
    for (int l = 0; l < got.depth; ++l) {
      total += g.values[static_cast<std::size_t>(l)][static_cast<std::size_t>(got.nodes[static_cast<std::size_t>(l)])];
      if (l > 0)
        CHECK(g.edge(l - 1, got.nodes[static_cast<std::size_t>(l) - 1], got.nodes[static_cast<std::size_t>(l)]));
    }
    CHECK(total == got.total);
    complete += got.complete;
    partial += !got.complete && got.depth > 0;
    empty += got.depth == 0;
  }
  // The random graphs exercise every case.
  CHECK(complete > 300);
  CHECK(partial > 300);
  CHECK(empty > 50);
}

TEST_CASE("ik_graph: the incremental form that drops nodes equals the callable form without them", "[ik_graph]") {
  // A caller that asks find_parent first and then rejects a node (a collision) must get the path of
  // the graph in which that node is absent, and must never be asked about unreachable nodes twice.
  Rng rng(47);
  LayeredGraphWorkspace<double> incremental, callable;
  int dropped_total = 0, unreachable_total = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    RandomGraph g = random_graph(rng);
    std::vector<std::vector<double>> kept = g.values;
    incremental.start();
    for (int l = 0; l < static_cast<int>(g.values.size()); ++l) {
      incremental.open_layer();
      for (int j = 0; j < static_cast<int>(g.values[static_cast<std::size_t>(l)].size()); ++j) {
        const bool reachable = incremental.find_parent([&](int i) { return g.edge(l - 1, i, j); });
        const bool drop = rng.uniform() < 0.3;
        if (!reachable || drop) {
          kept[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)] = std::nan("");
          dropped_total += reachable;
          unreachable_total += !reachable;
          continue;
        }
        incremental.add_node(g.values[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)], j);
      }
      if (incremental.layer_size(l) == 0) break;
    }
    const LayeredPathSummary a = incremental.finish();
    const LayeredPath b = best_layered_path(
        kept, [&](int l, int i, int j) { return g.edge(l, i, j); }, callable);
    INFO("trial " << trial);
    REQUIRE(a.depth == b.depth);
    CHECK(a.total == b.total);
    CHECK(incremental.path() == b.nodes);
    CHECK(a.complete == (b.complete && b.depth == static_cast<int>(g.values.size())));
  }
  CHECK(dropped_total > 500);
  CHECK(unreachable_total > 500);
}

TEST_CASE("ik_graph: a greedy or early-stopping search would be wrong here", "[ik_graph]") {
  // Layer 0: a high-value node with a poor continuation and a low one with a rich continuation.
  const std::vector<std::vector<double>> values = {{0.9, 0.1}, {0.0, 0.95}, {0.5}};
  const std::vector<std::vector<std::vector<int>>> edges = {{{1, 0}, {0, 1}}, {{1}, {1}}};
  LayeredGraphWorkspace<double> ws;
  const LayeredPath p = best_layered_path(
      values,
      [&](int l, int i, int j) {
        return edges[static_cast<std::size_t>(l)][static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] != 0;
      },
      ws);
  CHECK(p.complete);
  CHECK(p.nodes == std::vector<int>{1, 1, 0});
  CHECK(p.total == Approx(1.55));
  const LayeredScores s = layered_scores(p, 3);
  CHECK(s.reach == 1);
  CHECK(s.manipulability == Approx(1.55 / 3));
}

TEST_CASE("ik_graph: partial paths and empty layers and the reach ratio", "[ik_graph]") {
  LayeredGraphWorkspace<double> ws;
  auto none = [](int, int, int) { return false; };
  auto all = [](int, int, int) { return true; };
  const LayeredPath zero = best_layered_path(std::vector<std::vector<double>>{}, all, ws);
  CHECK(zero.depth == 0);
  CHECK_FALSE(zero.complete);
  CHECK(layered_scores(zero, 0).reach == 0);
  const LayeredPath first_empty = best_layered_path(std::vector<std::vector<double>>{{}, {0.5}}, all, ws);
  CHECK(first_empty.depth == 0);
  CHECK(first_empty.nodes.empty());
  // No edges: only layer 0 is reached; R_reach counts the one node on the path (1-based, unlike the
  // authors' 0-based layer index), R_manip its value.
  const LayeredPath one = best_layered_path(std::vector<std::vector<double>>{{0.2, 0.7, 0.7}, {0.9}, {0.9}}, none, ws);
  CHECK(one.depth == 1);
  CHECK(one.nodes == std::vector<int>{1});  // tie between nodes 1 and 2: the lowest index
  const LayeredScores s = layered_scores(one, 3);
  CHECK(s.reach == Approx(1.0 / 3));
  CHECK(s.manipulability == Approx(0.7 / 3));
  // A NaN value is an absent node.
  const LayeredPath nan = best_layered_path(std::vector<std::vector<double>>{{std::nan(""), 0.1}, {0.3}}, all, ws);
  CHECK(nan.complete);
  CHECK(nan.nodes == std::vector<int>{1, 0});
}

TEST_CASE("ik_graph: the joint-step edge rule ignores continuous joints", "[ik_graph]") {
  const std::array<bool, 7> continuous = {false, false, false, false, true, false, true};
  Vec<double, 7> a = Vec<double, 7>::Zero(), b = a;
  b[4] = 3;  // forearm roll: continuous
  b[6] = -3;
  CHECK(joint_step_within(a, b, continuous));
  b[2] = 40 * toorad::kPi / 180;  // exactly 40°: not less than the threshold
  CHECK_FALSE(joint_step_within(a, b, continuous));
  b[2] = 39.9 * toorad::kPi / 180;
  CHECK(joint_step_within(a, b, continuous));
  CHECK_FALSE(joint_step_within(a, b, continuous, 0.5));
}

TEST_CASE("ik_graph: the callable form allocates nothing once the workspace is reserved", "[ik_graph][alloc]") {
  Rng rng(5);
  std::vector<std::vector<double>> values(20, std::vector<double>(30));
  for (auto& layer : values)
    for (double& v : layer) v = rng.uniform();
  LayeredGraphWorkspace<double> ws;
  ws.reserve(20, 600);
  double total = 0;
  long count = 0;
  {
    test::AllocScope scope;
    for (int rep = 0; rep < 10; ++rep) {
      const LayeredPathSummary s = best_layered_path(
          20, [&](int l) { return static_cast<int>(values[static_cast<std::size_t>(l)].size()); },
          [&](int l, int i) { return values[static_cast<std::size_t>(l)][static_cast<std::size_t>(i)]; },
          [](int, int i, int j) { return (i + j) % 3 != 0; }, ws);
      total += s.total;
    }
    count = scope.count();
  }
  REQUIRE(count == 0);
  CHECK(total > 0);
  CHECK(ws.path().size() == 20);
}
