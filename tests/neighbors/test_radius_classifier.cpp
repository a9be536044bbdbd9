#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <toorad/core/check.hpp>
#include <toorad/core/parallel.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/types.hpp>
#include <toorad/neighbors/radius_classifier.hpp>

#include "support/alloc_guard.hpp"
#include "support/invalid_argument.hpp"

using namespace toorad;

namespace {

// Independent oracle: scikit-learn's RadiusNeighborsClassifier written out literally over all
// training points in index order (no index, no shortcut).
template <class Scalar>
struct Oracle {
  std::vector<std::vector<Scalar>> points;
  std::vector<int> labels;
  Scalar radius;
  Weights weights;
  std::optional<int> outlier;

  std::vector<int> classes() const {
    std::vector<int> c = labels;
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    return c;
  }
  Scalar distance(std::size_t j, const std::vector<Scalar>& q) const {
    Scalar s = 0;
    for (std::size_t i = 0; i < q.size(); ++i) s += (points[j][i] - q[i]) * (points[j][i] - q[i]);
    return std::sqrt(s);
  }
  std::vector<int> neighbors(const std::vector<Scalar>& q) const {
    std::vector<int> out;
    for (std::size_t j = 0; j < points.size(); ++j)
      if (distance(j, q) <= radius) out.push_back(static_cast<int>(j));
    return out;
  }
  // Empty optional: "no neighbor and no outlier label" (scikit-learn raises).
  std::optional<std::vector<Scalar>> proba(const std::vector<Scalar>& q) const {
    const std::vector<int> cls = classes();
    std::vector<Scalar> p(cls.size(), Scalar(0));
    const std::vector<int> nb = neighbors(q);
    auto column = [&](int label) {
      return static_cast<std::size_t>(std::find(cls.begin(), cls.end(), label) - cls.begin());
    };
    if (nb.empty()) {
      if (!outlier) return std::nullopt;
      const std::size_t c = column(*outlier);
      if (c < cls.size()) p[c] = 1;
      return p;
    }
    bool any_zero = false;
    for (int j : nb) any_zero = any_zero || distance(static_cast<std::size_t>(j), q) == 0;
    for (int j : nb) {
      const Scalar d = distance(static_cast<std::size_t>(j), q);
      Scalar w = 1;
      if (weights == Weights::Distance) w = any_zero ? (d == 0 ? Scalar(1) : Scalar(0)) : 1 / d;
      p[column(labels[static_cast<std::size_t>(j)])] += w;
    }
    Scalar sum = 0;
    for (Scalar v : p) sum += v;
    for (Scalar& v : p) v /= sum;
    return p;
  }
  std::optional<int> predict(const std::vector<Scalar>& q) const {
    const auto p = proba(q);
    if (!p) return std::nullopt;
    const std::vector<int> cls = classes();
    if (std::all_of(p->begin(), p->end(), [](Scalar v) { return v == 0; })) return *outlier;
    return cls[static_cast<std::size_t>(std::max_element(p->begin(), p->end()) - p->begin())];
  }
};

template <class Scalar, int D>
Eigen::Matrix<Scalar, D, Eigen::Dynamic> to_matrix(const std::vector<std::vector<Scalar>>& pts, int dim) {
  Eigen::Matrix<Scalar, D, Eigen::Dynamic> m(dim, static_cast<Eigen::Index>(pts.size()));
  for (std::size_t j = 0; j < pts.size(); ++j)
    for (int i = 0; i < dim; ++i) m(i, static_cast<Eigen::Index>(j)) = pts[j][static_cast<std::size_t>(i)];
  return m;
}

template <class Scalar, int D>
Vec<Scalar, D> to_vec(const std::vector<Scalar>& q) {
  Vec<Scalar, D> v(static_cast<Eigen::Index>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i) v[static_cast<Eigen::Index>(i)] = q[i];
  return v;
}

// Lattice data: coordinates are multiples of r/2 (exact in binary for r a power of two), so many
// distances are exactly r and vote counts tie. `jitter` adds continuous noise to some points;
// `offset` shifts everything (large offsets stress the rounding of cell coordinates).
template <class Scalar>
std::vector<std::vector<Scalar>> lattice_points(Rng& rng, int n, int dim, Scalar r, int extent, double jitter,
                                                double offset) {
  std::vector<std::vector<Scalar>> pts(static_cast<std::size_t>(n), std::vector<Scalar>(static_cast<std::size_t>(dim)));
  for (auto& p : pts) {
    const bool noisy = rng.uniform() < 0.5;
    for (auto& x : p) {
      double v = static_cast<double>(r) / 2 * static_cast<double>(rng.uniform_int(static_cast<std::uint64_t>(extent)));
      if (noisy) v += jitter * rng.uniform(-1.0, 1.0);
      x = static_cast<Scalar>(offset + v);
    }
  }
  return pts;
}

template <class Scalar, int D>
void check_against_oracle(int dim, Scalar r, Weights weights, std::optional<int> outlier, double offset, int extent,
                          std::uint64_t seed) {
  Rng rng(seed);
  const int n = 150 + static_cast<int>(rng.uniform_int(150));
  Oracle<Scalar> oracle{
      lattice_points<Scalar>(rng, n, dim, r, extent, 0.3 * static_cast<double>(r), offset), {}, r, weights, outlier};
  for (int j = 0; j < n; ++j) oracle.labels.push_back(static_cast<int>(rng.uniform_int(3)) * 5 - 3);  // -3, 2, 7
  RadiusNeighborsClassifier<Scalar, D> clf(r, weights, outlier);
  clf.fit(to_matrix<Scalar, D>(oracle.points, dim), oracle.labels);
  REQUIRE(clf.classes() == oracle.classes());
  const int k = clf.num_classes();
  std::vector<int> got;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> proba(k);
  int mismatches = 0, empty = 0;
  for (int t = 0; t < 400; ++t) {
    // Queries: lattice points (exact-r distances, duplicates of training points) and jittered ones,
    // some outside the data's bounding box.
    auto q = lattice_points<Scalar>(rng, 1, dim, r, extent + 4, t % 3 == 0 ? 0.0 : 0.3 * static_cast<double>(r),
                                    offset - static_cast<double>(r))[0];
    const auto qv = to_vec<Scalar, D>(q);
    clf.radius_neighbors(qv, got);
    const auto want = oracle.neighbors(q);
    if (got != want) ++mismatches;
    REQUIRE(clf.count_neighbors(qv) == static_cast<int>(want.size()));
    const auto want_proba = oracle.proba(q);
    if (!want_proba) {
      ++empty;
      REQUIRE_THROWS_AS(clf.predict(qv), InvalidArgument);
      REQUIRE_THROWS_AS(clf.predict_proba(qv, proba), InvalidArgument);
      continue;
    }
    clf.predict_proba(qv, proba);
    Scalar top = 0, second = 0;
    for (int c = 0; c < k; ++c) {
      const Scalar w = (*want_proba)[static_cast<std::size_t>(c)];
      if (weights == Weights::Uniform) {
        REQUIRE(proba[c] == w);  // integer counts: exact whatever the order
      } else {
        REQUIRE(std::abs(proba[c] - w) <= 64 * std::numeric_limits<Scalar>::epsilon());
      }
      if (w > top) {
        second = top;
        top = w;
      } else if (w > second) {
        second = w;
      }
    }
    // Distance weights sum 1/d in another order than the oracle: labels must agree unless the
    // two best classes are within rounding of each other.
    if (weights == Weights::Uniform || top - second > 64 * std::numeric_limits<Scalar>::epsilon()) {
      REQUIRE(clf.predict(qv) == *oracle.predict(q));
    }
    // TOORAD's veto against its definition.
    bool any_bad = false;
    for (int j : want) any_bad = any_bad || oracle.labels[static_cast<std::size_t>(j)] != 2;
    REQUIRE(clf.passes_veto(qv, 2, EmptyBall::Pass) == !any_bad);
    REQUIRE(clf.passes_veto(qv, 2, EmptyBall::Reject) == (!any_bad && !want.empty()));
  }
  REQUIRE(mismatches == 0);
  if (!outlier) REQUIRE(empty > 0);  // the query set reaches outside the data
}

// n points uniform in [0, 1]^4 with random labels 0 … classes − 1, fitted with distance weights
// and outlier label 0.
RadiusNeighborsClassifier<double, 4> uniform_cube_classifier(Rng& rng, int n, int classes, double radius) {
  Eigen::Matrix<double, 4, Eigen::Dynamic> pts(4, n);
  std::vector<int> labels(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < 4; ++i) pts(i, j) = rng.uniform();
    labels[static_cast<std::size_t>(j)] = static_cast<int>(rng.uniform_int(static_cast<std::uint64_t>(classes)));
  }
  RadiusNeighborsClassifier<double, 4> clf(radius, Weights::Distance, 0);
  clf.fit(pts, labels);
  return clf;
}

}  // namespace

TEST_CASE("neighbors: scikit-learn's documented example", "[neighbors]") {
  // sklearn.neighbors.RadiusNeighborsClassifier docstring: X = [[0], [1], [2], [3]], y = [0, 0, 1, 1],
  // radius 1.0: predict([[1.5]]) = [0] (a 1:1 tie, the lower class wins), predict_proba([[1.0]]) =
  // [[2/3, 1/3]] (the radius is inclusive: 0 and 2 are at distance exactly 1).
  RadiusNeighborsClassifier<double, 1> clf(1.0);
  Eigen::Matrix<double, 1, Eigen::Dynamic> x(1, 4);
  x << 0, 1, 2, 3;
  clf.fit(x, {0, 0, 1, 1});
  REQUIRE(clf.predict(Vec<double, 1>(1.5)) == 0);
  Eigen::VectorXd p(2);
  clf.predict_proba(Vec<double, 1>(1.0), p);
  REQUIRE(p[0] == 2.0 / 3.0);
  REQUIRE(p[1] == 1.0 / 3.0);
  std::vector<int> nb;
  clf.radius_neighbors(Vec<double, 1>(1.0), nb);
  REQUIRE(nb == std::vector<int>{0, 1, 2});
}

TEST_CASE("neighbors: uniform weights match the brute-force oracle in 1 to 4 dimensions", "[neighbors]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    check_against_oracle<double, 4>(4, 0.25, Weights::Uniform, std::nullopt, 0.0, 8, seed);
    check_against_oracle<double, 2>(2, 0.5, Weights::Uniform, 7, 0.0, 12, seed);
    check_against_oracle<double, 1>(1, 0.125, Weights::Uniform, 11, 0.0, 40, seed);
    check_against_oracle<double, 3>(3, 0.25, Weights::Uniform, std::nullopt, 0.0, 8, seed);
  }
}

TEST_CASE("neighbors: distance weights match the brute-force oracle", "[neighbors]") {
  for (std::uint64_t seed = 11; seed <= 16; ++seed) {
    check_against_oracle<double, 4>(4, 0.25, Weights::Distance, -3, 0.0, 8, seed);
    check_against_oracle<double, 2>(2, 0.5, Weights::Distance, std::nullopt, 0.0, 12, seed);
  }
}

TEST_CASE("neighbors: float and dynamic-size points match the oracle", "[neighbors]") {
  for (std::uint64_t seed = 21; seed <= 24; ++seed) {
    check_against_oracle<float, 4>(4, 0.25f, Weights::Uniform, 2, 0.0, 8, seed);
    check_against_oracle<double, Eigen::Dynamic>(3, 0.25, Weights::Uniform, std::nullopt, 0.0, 8, seed);
    check_against_oracle<double, Eigen::Dynamic>(5, 0.5, Weights::Distance, 7, 0.0, 5, seed);
  }
}

TEST_CASE("neighbors: far from the origin the index still matches the oracle", "[neighbors]") {
  // Coordinates near 1e6 with a radius that is not a power of two: q ± r, the cell coordinates and
  // the distances all round (the index widens its cell range by a few ulps of |q| for this).
  for (std::uint64_t seed = 31; seed <= 34; ++seed) {
    check_against_oracle<double, 3>(3, 0.1, Weights::Uniform, 2, 1e6 + 0.3, 10, seed);
    check_against_oracle<double, 4>(4, 0.0625, Weights::Uniform, 2, 1048576.0, 8, seed);
    check_against_oracle<float, 2>(2, 0.3f, Weights::Uniform, 2, 4096.7, 12, seed);
  }
}

TEST_CASE("neighbors: sparse data far apart gets coarser cells and stays exact", "[neighbors]") {
  // 4-D points spread over a box 10^4 radii wide: r-sized cells would be 10^16; the index widens
  // its cells and still returns exactly the oracle's neighbor sets.
  Rng rng(41);
  Oracle<double> oracle{{}, {}, 0.5, Weights::Uniform, 0};
  for (int j = 0; j < 400; ++j) {
    std::vector<double> p(4);
    const double cluster = 1000.0 * static_cast<double>(rng.uniform_int(6));
    for (double& x : p) x = cluster + rng.uniform(-1.0, 1.0);
    oracle.points.push_back(p);
    oracle.labels.push_back(static_cast<int>(rng.uniform_int(2)));
  }
  RadiusNeighborsClassifier<double, 4> clf(0.5, Weights::Uniform, 0);
  clf.fit(to_matrix<double, 4>(oracle.points, 4), oracle.labels);
  REQUIRE(clf.cell_size() > 10 * clf.radius());
  std::vector<int> got;
  for (int t = 0; t < 300; ++t) {
    std::vector<double> q = oracle.points[rng.uniform_int(400)];
    for (double& x : q) x += rng.uniform(-0.5, 0.5);
    clf.radius_neighbors(to_vec<double, 4>(q), got);
    REQUIRE(got == oracle.neighbors(q));
    REQUIRE(clf.predict(to_vec<double, 4>(q)) == *oracle.predict(q));
  }
}

TEST_CASE("neighbors: dense balls with long runs and hundreds of candidates match the oracle", "[neighbors]") {
  // 3,000 points in a 2-D box four radii wide: every query's cells hold hundreds of candidates in
  // runs far longer than the index's 8-wide candidate lanes and its 256-candidate batches.
  Rng rng(43);
  Oracle<double> oracle{{}, {}, 0.25, Weights::Uniform, std::nullopt};
  for (int j = 0; j < 3000; ++j) {
    oracle.points.push_back({rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0)});
    oracle.labels.push_back(rng.uniform() < 0.02 ? 1 : 0);
  }
  for (Weights w : {Weights::Uniform, Weights::Distance}) {
    oracle.weights = w;
    RadiusNeighborsClassifier<double, 2> clf(0.25, w);
    clf.fit(to_matrix<double, 2>(oracle.points, 2), oracle.labels);
    std::vector<int> got;
    Eigen::VectorXd proba(2);
    int largest = 0;
    for (int t = 0; t < 200; ++t) {
      const std::vector<double> q{rng.uniform(-0.1, 1.1), rng.uniform(-0.1, 1.1)};
      const auto qv = to_vec<double, 2>(q);
      const std::vector<int> want = oracle.neighbors(q);
      largest = std::max(largest, static_cast<int>(want.size()));
      clf.radius_neighbors(qv, got);
      REQUIRE(got == want);
      REQUIRE(clf.count_neighbors(qv) == static_cast<int>(want.size()));
      REQUIRE(clf.count_neighbors_with_label(qv, 1) == std::count_if(want.begin(), want.end(), [&](int j) {
                return oracle.labels[static_cast<std::size_t>(j)] == 1;
              }));
      if (want.empty()) continue;
      clf.predict_proba(qv, proba);
      const std::vector<double> want_proba = *oracle.proba(q);
      REQUIRE(std::abs(proba[0] - want_proba[0]) <= 1e-12);
      REQUIRE(std::abs(proba[1] - want_proba[1]) <= 1e-12);
      bool any_bad = false;
      for (int j : want) any_bad = any_bad || oracle.labels[static_cast<std::size_t>(j)] != 0;
      REQUIRE(clf.passes_veto(qv, 0, EmptyBall::Reject) == !any_bad);
    }
    REQUIRE(largest > 256);
  }
}

TEST_CASE("neighbors: ties go to the lowest class in both weightings", "[neighbors]") {
  Eigen::Matrix<double, 2, Eigen::Dynamic> x(2, 4);
  x << 1, -1, 0, 0,  //
      0, 0, 1, -1;
  for (Weights w : {Weights::Uniform, Weights::Distance}) {
    RadiusNeighborsClassifier<double, 2> clf(1.0, w);
    clf.fit(x, {9, 4, 9, 4});  // two of each at distance 1 from the origin
    REQUIRE(clf.predict(Vec<double, 2>(0, 0)) == 4);
    clf.fit(x, {4, 9, 9, 9});
    REQUIRE(clf.predict(Vec<double, 2>(0, 0)) == 9);
  }
}

TEST_CASE("neighbors: with distance weights a neighbor at distance zero outvotes every other", "[neighbors]") {
  Eigen::Matrix<double, 1, Eigen::Dynamic> x(1, 5);
  x << 0.0, 0.0, 0.1, 0.1, 0.1;
  RadiusNeighborsClassifier<double, 1> clf(1.0, Weights::Distance);
  clf.fit(x, {5, 6, 1, 1, 1});  // duplicates of the query with different labels, closer class 1 points
  Eigen::VectorXd p(3);
  clf.predict_proba(Vec<double, 1>(0.0), p);
  REQUIRE(p[0] == 0.0);  // class 1: only the zero-distance points vote
  REQUIRE(p[1] == 0.5);
  REQUIRE(p[2] == 0.5);
  REQUIRE(clf.predict(Vec<double, 1>(0.0)) == 5);
  // Off the duplicates, 1/d weights: from -0.1, classes 5 and 6 vote 1/0.1 each, class 1 3/0.2.
  clf.predict_proba(Vec<double, 1>(-0.1), p);
  REQUIRE(p[0] == Approx(15.0 / 35.0).epsilon(1e-14));
  REQUIRE(p[1] == Approx(10.0 / 35.0).epsilon(1e-14));
  REQUIRE(p[2] == Approx(10.0 / 35.0).epsilon(1e-14));
  RadiusNeighborsClassifier<double, 1> uniform(1.0, Weights::Uniform);
  uniform.fit(x, {5, 6, 1, 1, 1});
  REQUIRE(uniform.predict(Vec<double, 1>(0.0)) == 1);  // uniform: 3 votes against 1 and 1
}

TEST_CASE("neighbors: empty balls follow the outlier label and the veto's explicit option", "[neighbors]") {
  Eigen::Matrix<double, 2, Eigen::Dynamic> x(2, 3);
  x << 0, 0.05, 0.1,  //
      0, 0, 0;
  const std::vector<int> y = {1, 1, 2};
  const Vec<double, 2> far(5, 5);
  Eigen::VectorXd p(2);

  RadiusNeighborsClassifier<double, 2> none(0.1);
  none.fit(x, y);
  const std::string what = test::invalid_argument_message([&] { (void)none.predict(far); });
  REQUIRE(what.find("no training point within radius 0.1") != std::string::npos);
  REQUIRE(what.find("outlier_label") != std::string::npos);
  REQUIRE_THROWS_AS(none.predict_proba(far, p), InvalidArgument);
  REQUIRE(none.count_neighbors(far) == 0);

  RadiusNeighborsClassifier<double, 2> known(0.1, Weights::Uniform, 2);
  known.fit(x, y);
  REQUIRE(known.predict(far) == 2);
  known.predict_proba(far, p);
  REQUIRE(p == Eigen::Vector2d(0, 1));

  RadiusNeighborsClassifier<double, 2> unknown(0.1, Weights::Distance, -1);
  unknown.fit(x, y);
  REQUIRE(unknown.predict(far) == -1);  // not a class: all-zero row, predict still says -1
  unknown.predict_proba(far, p);
  REQUIRE(p == Eigen::Vector2d(0, 0));
  REQUIRE(unknown.predict(Vec<double, 2>(0, 0)) == 1);

  REQUIRE(none.passes_veto(far, 1, EmptyBall::Pass));
  REQUIRE_FALSE(none.passes_veto(far, 1, EmptyBall::Reject));
  REQUIRE(none.passes_veto(Vec<double, 2>(-0.05, 0), 1, EmptyBall::Reject));      // only label-1 points
  REQUIRE_FALSE(none.passes_veto(Vec<double, 2>(0.0, 0), 1, EmptyBall::Pass));    // 0.1 away: label 2, inclusive
  REQUIRE_FALSE(none.passes_veto(Vec<double, 2>(-0.05, 0), 3, EmptyBall::Pass));  // 3 is no class: all veto
}

TEST_CASE("neighbors: bad input is an InvalidArgument naming the field", "[neighbors]") {
  using test::invalid_argument_message;
  REQUIRE(invalid_argument_message([] { RadiusNeighborsClassifier<double, 4> c(0.0); }).find("radius = 0") !=
          std::string::npos);
  REQUIRE(invalid_argument_message([] { RadiusNeighborsClassifier<double, 4> c(-1.0); }).find("radius = -1") !=
          std::string::npos);
  REQUIRE(invalid_argument_message([] { RadiusNeighborsClassifier<double, 4> c(std::nan("")); }).find("radius = nan") !=
          std::string::npos);
  REQUIRE(invalid_argument_message([] {
            RadiusNeighborsClassifier<double, 4> c(0.1, static_cast<Weights>(7));
          }).find("weights = 7") != std::string::npos);

  RadiusNeighborsClassifier<double, 4> clf(0.1);
  Eigen::Matrix<double, 4, Eigen::Dynamic> pts = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, 3);
  REQUIRE(invalid_argument_message([&] {
            clf.fit(pts, {1, 2});
          }).find("labels.size() = 2 but points has 3 columns") != std::string::npos);
  REQUIRE(invalid_argument_message([&] {
            clf.fit(Eigen::Matrix<double, 4, Eigen::Dynamic>(4, 0), {});
          }).find("0 columns") != std::string::npos);
  pts(2, 1) = std::numeric_limits<double>::infinity();
  REQUIRE(invalid_argument_message([&] { clf.fit(pts, {1, 2, 3}); }).find("points(2, 1) = inf") != std::string::npos);
  REQUIRE_FALSE(clf.fitted());
  const Vec<double, 4> q = Vec<double, 4>::Zero();
  REQUIRE(invalid_argument_message([&] { (void)clf.predict(q); }).find("call fit() first") != std::string::npos);
  REQUIRE_FALSE(clf.passes_veto(q, 1, EmptyBall::Pass));

  pts(2, 1) = 0;
  clf.fit(pts, {1, 2, 3});
  Vec<double, 4> bad = q;
  bad[3] = std::nan("");
  REQUIRE(invalid_argument_message([&] { (void)clf.predict(bad); }).find("q[3] = nan") != std::string::npos);
  REQUIRE_FALSE(clf.passes_veto(bad, 1, EmptyBall::Pass));
  Eigen::VectorXd p2(2);
  REQUIRE(invalid_argument_message([&] { clf.predict_proba(q, p2); }).find("out.size() = 2 but there are 3 classes") !=
          std::string::npos);

  RadiusNeighborsClassifier<double, Eigen::Dynamic> dyn(0.1);
  dyn.fit(Eigen::MatrixXd::Zero(3, 5), {0, 0, 1, 1, 1});
  REQUIRE(invalid_argument_message([&] {
            (void)dyn.predict(Eigen::VectorXd::Zero(4));
          }).find("q has size 4 but the training points have dimension 3") != std::string::npos);
  REQUIRE_FALSE(dyn.passes_veto(Eigen::VectorXd::Zero(2), 0, EmptyBall::Pass));
  REQUIRE(invalid_argument_message([&] {
            dyn.fit(Eigen::MatrixXd::Zero(17, 5), {0, 0, 1, 1, 1});
          }).find("17 rows") != std::string::npos);
  REQUIRE(dyn.dimension() == 3);  // a failed fit keeps the previous one
}

TEST_CASE("neighbors: queries allocate nothing", "[neighbors][alloc]") {
  Rng rng(51);
  const int n = 2000;
  const auto clf = uniform_cube_classifier(rng, n, 3, 0.2);
  Eigen::VectorXd proba(3);
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(n));
  long allocations = 0;
  int checksum = 0;
  {
    test::AllocScope scope;
    for (int t = 0; t < 200; ++t) {
      const Vec<double, 4> q{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
      checksum += clf.predict(q);
      clf.predict_proba(q, proba);
      checksum += clf.passes_veto(q, 1, EmptyBall::Pass) ? 1 : 0;
      checksum += clf.count_neighbors(q);
      checksum += clf.count_neighbors_with_label(q, 1);
      clf.radius_neighbors(q, out);
      checksum += static_cast<int>(out.size());
    }
    allocations = scope.count();
  }
  REQUIRE(allocations == 0);
  REQUIRE(checksum > 0);
}

TEST_CASE("neighbors: concurrent queries give the serial answers", "[neighbors]") {
  Rng rng(61);
  const auto clf = uniform_cube_classifier(rng, 3000, 4, 0.15);
  std::vector<Vec<double, 4>> queries(4000);
  for (auto& q : queries) q = Vec<double, 4>{rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform()};
  std::vector<int> serial(queries.size()), parallel(queries.size());
  for (std::size_t t = 0; t < queries.size(); ++t) serial[t] = clf.predict(queries[t]);
  ThreadPool pool(4);
  parallel_for(&pool, queries.size(), [&](std::size_t t) { parallel[t] = clf.predict(queries[t]); });
  REQUIRE(parallel == serial);
}
