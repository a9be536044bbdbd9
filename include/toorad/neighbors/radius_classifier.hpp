#pragma once
/// @file
/// Fixed-radius neighbor classification with scikit-learn's RadiusNeighborsClassifier semantics,
/// plus TOORAD's veto rule, over a uniform-grid index.
///
/// Semantics (scikit-learn 1.2, one output):
/// - A training point p is a neighbor of the query q iff d(p, q) ≤ r, d the Euclidean distance
///   computed as sqrt(Σ_i (p_i − q_i)²) summed in coordinate order (the radius is inclusive).
/// - Weights::Uniform: every neighbor votes 1. Weights::Distance: a neighbor votes 1/d; if any
///   neighbor is at distance 0, only the neighbors at distance 0 vote, each with weight 1.
/// - predict_proba: the class votes divided by their sum, one column per class in ascending label
///   order (classes()). predict: the class of the largest probability, the lowest label winning
///   ties.
/// - A query with no neighbor is an outlier. With an outlier label, its probability row is one-hot
///   on that label, or all zero if the label is not a training class, and predict returns the
///   outlier label. Without one, predict and predict_proba throw InvalidArgument (scikit-learn
///   raises ValueError); the noexcept queries report the empty ball instead.
///
/// TOORAD's rule (passes_veto): a query passes iff no neighbor carries a label other than the
/// success label; an empty ball passes or fails as the caller says (the authors let it pass).
///
/// Index: a uniform grid of cells of side h ≥ r (h = r unless the data's bounding box would need
/// more than max(8n, 65536) cells; then h grows until it fits), the last axis binned 4 times finer,
/// points sorted by cell in row-major order (stable in the training order). A query reads the at
/// most 3 cells per axis its ball overlaps, as 3^(D−1) contiguous runs of sorted points: cells
/// adjacent along the last axis are adjacent in memory, which is also why the finer bins there cost
/// nothing and trim each run to within h/4 of q_last ± r. The cell range is widened by a few ulps
/// of |q| so that rounding can never drop a neighbor; tests/neighbors checks every index set
/// against brute force. The cost grows as 3^D, so grids suit small D; D is capped at 16.
///
/// Queries are const, thread-safe and never allocate (radius_neighbors grows its output vector
/// only beyond its capacity).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "toorad/core/check.hpp"
#include "toorad/core/types.hpp"

namespace toorad {

/// How neighbors vote (scikit-learn's `weights`).
enum class Weights {
  Uniform,  ///< each neighbor votes 1
  Distance  ///< each neighbor votes 1/d (neighbors at d = 0 outvote all others, 1 each)
};

/// What passes_veto() answers for a query with no neighbor.
enum class EmptyBall {
  Pass,   ///< unknown region counts as feasible (TOORAD's choice)
  Reject  ///< unknown region counts as infeasible
};

/// Fixed-radius neighbor classifier in D dimensions (D fixed, 1 ≤ D ≤ 16, or Eigen::Dynamic with
/// the dimension taken from fit()).
///
/// Usage: construct with the radius and the weighting, fit() once with the D×n training points
/// and their n labels, then query from any number of threads.
template <class Scalar, int D>
class RadiusNeighborsClassifier {
  static_assert(std::is_floating_point_v<Scalar>, "Scalar must be a floating-point type");

 public:
  /// Largest dimension supported (fixed D or the dimension of dynamic-size training points).
  static constexpr int kMaxDimension = 16;
  /// Largest number of distinct training labels (predict keeps its votes on the stack).
  static constexpr int kMaxClasses = 1024;
  static_assert(D == Eigen::Dynamic || (D >= 1 && D <= kMaxDimension), "D must be Eigen::Dynamic or in [1, 16]");

  using Point = Vec<Scalar, D>;
  using Points = Eigen::Matrix<Scalar, D, Eigen::Dynamic>;

  /// radius: finite and > 0, in the units of the points. outlier_label: label given to queries
  /// with no neighbor (std::nullopt: such queries are an error of predict/predict_proba).
  /// Throws InvalidArgument for a bad radius or weights value. Allocation: none.
  explicit RadiusNeighborsClassifier(Scalar radius, Weights weights = Weights::Uniform,
                                     std::optional<int> outlier_label = std::nullopt)
      : radius_(radius), weights_(weights), outlier_label_(outlier_label) {
    TOORAD_CHECK(std::isfinite(radius) && radius > 0, "RadiusNeighborsClassifier: radius = ", radius,
                 ": must be finite and > 0");
    TOORAD_CHECK(weights == Weights::Uniform || weights == Weights::Distance,
                 "RadiusNeighborsClassifier: weights = ", static_cast<int>(weights),
                 ": must be Weights::Uniform or Weights::Distance");
    radius_sq_ = largest_square_within(radius);
  }

  /// Stores the training set: points (D×n, column j = point j, finite) and labels (n values, any
  /// int). Replaces any earlier fit. Throws InvalidArgument naming the bad field and value: no
  /// points, label count ≠ n, a non-finite coordinate, a dynamic dimension outside [1, 16], more
  /// than kMaxClasses distinct labels. Allocation: O(n + cells). Complexity: O(n log n).
  void fit(const Points& points, const std::vector<int>& labels) {
    const Eigen::Index n = points.cols();
    const Eigen::Index dim = points.rows();
    TOORAD_CHECK(n > 0, "RadiusNeighborsClassifier::fit: points has 0 columns: need at least one point");
    TOORAD_CHECK(n <= std::numeric_limits<int>::max(), "RadiusNeighborsClassifier::fit: points has ", n,
                 " columns: at most ", std::numeric_limits<int>::max());
    TOORAD_CHECK(dim >= 1 && dim <= kMaxDimension, "RadiusNeighborsClassifier::fit: points has ", dim,
                 " rows: the dimension must be in [1, ", kMaxDimension, "]");
    TOORAD_CHECK(static_cast<Eigen::Index>(labels.size()) == n,
                 "RadiusNeighborsClassifier::fit: labels.size() = ", labels.size(), " but points has ", n, " columns");
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = 0; i < dim; ++i) {
        TOORAD_CHECK(std::isfinite(points(i, j)), "RadiusNeighborsClassifier::fit: points(", i, ", ", j,
                     ") = ", points(i, j), ": must be finite");
      }
    }
    std::vector<int> classes(labels);
    std::sort(classes.begin(), classes.end());
    classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
    TOORAD_CHECK(static_cast<int>(classes.size()) <= kMaxClasses, "RadiusNeighborsClassifier::fit: labels has ",
                 classes.size(), " distinct values: at most ", kMaxClasses);

    dim_ = static_cast<int>(dim);
    classes_ = std::move(classes);
    build_grid(points);

    // Counting sort by cell, stable in the training order.
    const auto count = static_cast<std::size_t>(n);
    std::vector<std::size_t> cell_of(count);
    cell_start_.assign(num_cells_ + 1, 0);
    for (std::size_t j = 0; j < count; ++j) {
      std::size_t key = 0;
      for (int i = 0; i < dim_; ++i) {
        key += static_cast<std::size_t>(cell_coordinate(i, points(i, static_cast<Eigen::Index>(j)))) * stride_[i];
      }
      cell_of[j] = key;
      ++cell_start_[key + 1];
    }
    for (std::size_t c = 0; c < num_cells_; ++c) cell_start_[c + 1] += cell_start_[c];
    std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
    sorted_points_.resize(dim, n);
    sorted_index_.resize(count);
    sorted_class_.resize(count);
    for (std::size_t j = 0; j < count; ++j) {
      const auto slot = static_cast<std::size_t>(next[cell_of[j]]++);
      sorted_points_.col(static_cast<Eigen::Index>(slot)) = points.col(static_cast<Eigen::Index>(j));
      sorted_index_[slot] = static_cast<int>(j);
      sorted_class_[slot] = class_index(labels[j]);
    }
    outlier_class_ = outlier_label_ ? class_index(*outlier_label_) : -1;
  }

  /// True once fit() has succeeded.
  bool fitted() const noexcept { return !classes_.empty(); }
  /// The radius r.
  Scalar radius() const noexcept { return radius_; }
  /// The cell side h of the index (r unless the data needed coarser cells).
  Scalar cell_size() const noexcept { return cell_size_; }
  /// The weighting.
  Weights weights() const noexcept { return weights_; }
  /// The outlier label, if any.
  std::optional<int> outlier_label() const noexcept { return outlier_label_; }
  /// Dimension of the training points (0 before fit() when D is dynamic).
  int dimension() const noexcept { return D == Eigen::Dynamic ? dim_ : D; }
  /// Number of training points (0 before fit()).
  Eigen::Index size() const noexcept { return sorted_points_.cols(); }
  /// Number of distinct training labels (0 before fit()).
  int num_classes() const noexcept { return static_cast<int>(classes_.size()); }
  /// The distinct training labels in ascending order (the columns of predict_proba).
  /// Allocation: one vector of num_classes() ints.
  std::vector<int> classes() const { return classes_; }

  /// Indices (training order, ascending) of the training points within the radius of q.
  /// Throws InvalidArgument if not fitted, if q has a non-finite coordinate or (dynamic D) the
  /// wrong size. Allocation: only if `out` must grow beyond its capacity.
  /// Complexity: O(3^D + m + k log k), m = points in the visited cells, k = neighbors.
  void radius_neighbors(const Point& q, std::vector<int>& out) const {
    check_query(q, "radius_neighbors");
    out.clear();
    for_each_neighbor<Stop::Never>(q, [&](int j) {
      out.push_back(sorted_index_[static_cast<std::size_t>(j)]);
      return true;
    });
    std::sort(out.begin(), out.end());
  }

  /// Class probabilities of q into `out` (size num_classes(), column order classes()).
  /// Throws InvalidArgument if not fitted, for a bad q (see radius_neighbors), if out has the wrong
  /// size, or if q has no neighbor and there is no outlier label. Allocation: none.
  /// Complexity: O(3^D + m + num_classes()).
  void predict_proba(const Point& q, Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> out) const {
    check_query(q, "predict_proba");
    TOORAD_CHECK(out.size() == num_classes(), "RadiusNeighborsClassifier::predict_proba: out.size() = ", out.size(),
                 " but there are ", num_classes(), " classes");
    if (!class_votes(q, out.data())) raise_no_neighbor(q, "predict_proba");
  }

  /// The predicted label of q. Throws as predict_proba does (except for `out`).
  /// Allocation: none. Complexity: O(3^D + m + num_classes()).
  int predict(const Point& q) const {
    check_query(q, "predict");
    Scalar proba[kMaxClasses];
    if (!class_votes(q, proba)) raise_no_neighbor(q, "predict");
    const int k = num_classes();
    int best = 0;
    bool all_zero = proba[0] == 0;
    for (int c = 1; c < k; ++c) {
      if (proba[c] > proba[best]) best = c;
      all_zero = all_zero && proba[c] == 0;
    }
    if (all_zero) return *outlier_label_;  // an outlier whose label is not a class
    return classes_[static_cast<std::size_t>(best)];
  }

  /// TOORAD's rule: true iff every training point within the radius of q has the label
  /// `success_label`; a query with no neighbor passes iff empty_ball == EmptyBall::Pass. Returns
  /// false (rejects) before fit(), for a non-finite q or (dynamic D) a q of the wrong size.
  /// Stops at the first vetoing neighbor. Allocation: none. Complexity: O(3^D + m).
  bool passes_veto(const Point& q, int success_label, EmptyBall empty_ball) const noexcept {
    if (!query_ok(q)) return false;
    const int success = class_index(success_label);
    bool any = false;
    bool vetoed = false;
    for_each_neighbor<Stop::Early>(q, [&](int j) {
      any = true;
      vetoed = sorted_class_[static_cast<std::size_t>(j)] != success;
      return !vetoed;
    });
    if (vetoed) return false;
    return any || empty_ball == EmptyBall::Pass;
  }

  /// Number of training points within the radius of q (0 before fit() or for a bad q).
  /// Allocation: none. Complexity: O(3^D + m).
  int count_neighbors(const Point& q) const noexcept {
    if (!query_ok(q)) return 0;
    int count = 0;
    for_each_neighbor<Stop::Never>(q, [&](int) {
      ++count;
      return true;
    });
    return count;
  }

  /// Number of training points within the radius of q that carry `label` (0 if it is not a class,
  /// before fit() or for a bad q). Allocation: none. Complexity: O(3^D + m).
  int count_neighbors_with_label(const Point& q, int label) const noexcept {
    const int c = class_index(label);
    if (c < 0 || !query_ok(q)) return 0;
    int count = 0;
    for_each_neighbor<Stop::Never>(q, [&](int j) {
      count += sorted_class_[static_cast<std::size_t>(j)] == c;
      return true;
    });
    return count;
  }

 private:
  static constexpr auto kArrayDim = static_cast<std::size_t>(D == Eigen::Dynamic ? kMaxDimension : D);
  // The last axis is binned this many times finer than h: its cells are contiguous in memory, so
  // a query still reads one run per cell of the other axes, and the run starts and ends within
  // h/kLastAxisBins of q_last ± r instead of up to h beyond.
  static constexpr int kLastAxisBins = 4;

  // The largest t with fl(sqrt(t)) ≤ r, so that `d² ≤ t` is exactly `sqrt(d²) ≤ r`.
  static Scalar largest_square_within(Scalar r) {
    constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();
    Scalar t = r * r;
    while (std::sqrt(t) > r) t = std::nextafter(t, Scalar(0));
    while (std::sqrt(std::nextafter(t, kInf)) <= r) t = std::nextafter(t, kInf);
    return t;
  }

  int class_index(int label) const noexcept {
    const auto it = std::lower_bound(classes_.begin(), classes_.end(), label);
    return it != classes_.end() && *it == label ? static_cast<int>(it - classes_.begin()) : -1;
  }

  // Cells of side h over the bounding box of the points, the last axis binned kLastAxisBins times
  // finer; h grows from r until the cell count fits the budget.
  void build_grid(const Points& points) {
    const double budget = std::max(8.0 * static_cast<double>(points.cols()), 65536.0);
    const int last = dim_ - 1;
    double extent[kArrayDim] = {};
    for (int i = 0; i < dim_; ++i) {
      origin_[i] = points.row(i).minCoeff();
      extent[i] = static_cast<double>(points.row(i).maxCoeff()) - static_cast<double>(origin_[i]);
    }
    double h = static_cast<double>(radius_);
    for (;;) {
      double cells = 1;
      for (int i = 0; i < dim_; ++i) cells *= std::floor(extent[i] / (i == last ? h / kLastAxisBins : h)) + 1;
      if (cells <= budget) break;
      h *= 1.01 * std::pow(cells / budget, 1.0 / dim_);
    }
    cell_size_ = std::max(static_cast<Scalar>(h), radius_);
    // Cell counts from the same rounding as the cell coordinates of the points themselves.
    num_cells_ = 1;
    for (int i = last; i >= 0; --i) {
      inverse_cell_size_[i] = (i == last ? Scalar(kLastAxisBins) : Scalar(1)) / cell_size_;
      const Scalar t = (points.row(i).maxCoeff() - origin_[i]) * inverse_cell_size_[i];
      cells_[i] = static_cast<int>(t) + 1;
      stride_[i] = num_cells_;
      num_cells_ *= static_cast<std::size_t>(cells_[i]);
    }
  }

  // Cell coordinate of x along axis i, clamped to [−1, cells]: monotone non-decreasing in x.
  int cell_coordinate(int i, Scalar x) const noexcept {
    const Scalar t = (x - origin_[i]) * inverse_cell_size_[i];
    if (!(t >= 0)) return -1;
    if (t >= static_cast<Scalar>(cells_[i])) return cells_[i];
    return static_cast<int>(t);
  }

  Scalar distance_squared(int j, const Point& q) const noexcept {
    const Scalar* p = sorted_points_.data() + static_cast<std::ptrdiff_t>(j) * dimension();
    Scalar d2 = 0;
    for (int i = 0; i < dimension(); ++i) {
      const Scalar d = p[i] - q[i];
      d2 += d * d;
    }
    return d2;
  }

  // Calls visit(begin, end) for each run of sorted points in the cells the ball of q overlaps
  // (begin ≤ end: empty runs too); visit returns false to stop. A neighbor p has
  // |p_i − q_i| ≤ r(1 + 4ε) on every axis; widening the range by 8ε(r + |q_i|) covers that and the
  // rounding of q_i ± margin, and cell_coordinate is monotone, so every neighbor's cell is inside
  // the range.
  template <class Visit>
  void visit_runs(const Point& q, Visit&& visit) const noexcept {
    constexpr Scalar kSlack = 8 * std::numeric_limits<Scalar>::epsilon();
    const int dim = dimension();
    int lo[kArrayDim];
    int hi[kArrayDim];
    for (int i = 0; i < dim; ++i) {
      const Scalar margin = radius_ + kSlack * (radius_ + std::abs(q[i]));
      lo[i] = std::max(cell_coordinate(i, q[i] - margin), 0);
      hi[i] = std::min(cell_coordinate(i, q[i] + margin), cells_[i] - 1);
      if (lo[i] > hi[i]) return;
    }
    const int last = dim - 1;
    int c[kArrayDim];
    std::copy(lo, lo + dim, c);
    for (;;) {
      std::size_t base = 0;
      for (int i = 0; i < last; ++i) base += static_cast<std::size_t>(c[i]) * stride_[i];
      const int begin = cell_start_[base + static_cast<std::size_t>(lo[last])];
      const int end = cell_start_[base + static_cast<std::size_t>(hi[last]) + 1];
      if (!visit(begin, end)) return;
      int i = last - 1;
      for (; i >= 0; --i) {
        if (++c[i] <= hi[i]) break;
        c[i] = lo[i];
      }
      if (i < 0) return;
    }
  }

  // Calls f(j) for each sorted point j within the radius of q, in sorted order.
  //
  // Stop::Early (f returns false to stop): each run's candidates are tested and handed to f in
  // turn, so the scan ends at the first neighbor f rejects.
  //
  // Stop::Never (f's result is ignored): the runs are short (a few points each in 4-D), so a loop
  // per run would mispredict its exit once per run, and whether a candidate is in the ball is
  // unpredictable. Instead the runs' indices are appended to one candidate list kLane at a time
  // (a fixed-width store, the count advanced by the run's length; a longer run takes more lanes);
  // when the list is full and at the end it is compacted in place to the neighbors, the count
  // advanced by each distance test's outcome, and f runs on them.
  enum class Stop { Never, Early };
  template <Stop kStop, class F>
  void for_each_neighbor(const Point& q, F&& f) const noexcept {
    if constexpr (kStop == Stop::Early) {
      visit_runs(q, [&](int begin, int end) {
        for (int j = begin; j < end; ++j) {
          if (distance_squared(j, q) <= radius_sq_ && !f(j)) return false;
        }
        return true;
      });
    } else {
      constexpr int kLane = 8;
      constexpr int kCapacity = 256;
      int candidates[kCapacity + kLane];
      int count = 0;
      auto flush = [&]() {
        int inside = 0;
        for (int k = 0; k < count; ++k) {
          const int j = candidates[k];
          candidates[inside] = j;
          inside += distance_squared(j, q) <= radius_sq_ ? 1 : 0;
        }
        for (int k = 0; k < inside; ++k) f(candidates[k]);
        count = 0;
      };
      visit_runs(q, [&](int begin, int end) {
        for (;;) {
          if (count > kCapacity - kLane) flush();
          for (int k = 0; k < kLane; ++k) candidates[count + k] = begin + k;
          const int left = end - begin;
          count += std::min(left, kLane);
          if (left <= kLane) return true;
          begin += kLane;
        }
      });
      flush();
    }
  }

  bool query_ok(const Point& q) const noexcept {
    if (!fitted() || q.size() != dim_) return false;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      if (!std::isfinite(q[i])) return false;
    }
    return true;
  }

  void check_query(const Point& q, const char* function) const {
    TOORAD_CHECK(fitted(), "RadiusNeighborsClassifier::", function, ": call fit() first");
    TOORAD_CHECK(q.size() == dim_, "RadiusNeighborsClassifier::", function, ": q has size ", q.size(),
                 " but the training points have dimension ", dim_);
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      TOORAD_CHECK(std::isfinite(q[i]), "RadiusNeighborsClassifier::", function, ": q[", i, "] = ", q[i],
                   ": must be finite");
    }
  }

  [[noreturn]] void raise_no_neighbor(const Point& q, const char* function) const {
    detail::raise_invalid_argument("RadiusNeighborsClassifier::", function, ": no training point within radius ",
                                   radius_, " of q = (", q.transpose(), ") and no outlier_label was given");
  }

  // Normalized class votes of q into proba[0, num_classes()); false if q has no neighbor and there
  // is no outlier label. An outlier's row is one-hot on the outlier class, or all zero.
  bool class_votes(const Point& q, Scalar* proba) const noexcept {
    const int k = num_classes();
    std::fill(proba, proba + k, Scalar(0));
    int neighbors = 0;
    bool at_zero = false;  // some neighbor at distance 0: only those vote
    for_each_neighbor<Stop::Never>(q, [&](int j) {
      ++neighbors;
      const auto c = static_cast<std::size_t>(sorted_class_[static_cast<std::size_t>(j)]);
      if (weights_ == Weights::Uniform) {
        proba[c] += 1;
        return true;
      }
      const Scalar d2 = distance_squared(j, q);
      if (d2 == 0) {
        if (!at_zero) std::fill(proba, proba + k, Scalar(0));
        at_zero = true;
        proba[c] += 1;
      } else if (!at_zero) {
        proba[c] += 1 / std::sqrt(d2);
      }
      return true;
    });
    if (neighbors == 0) {
      if (!outlier_label_) return false;
      if (outlier_class_ >= 0) proba[outlier_class_] = 1;
      return true;
    }
    Scalar sum = 0;
    for (int c = 0; c < k; ++c) sum += proba[c];
    for (int c = 0; c < k; ++c) proba[c] /= sum;
    return true;
  }

  Scalar radius_;
  Weights weights_;
  std::optional<int> outlier_label_;
  Scalar radius_sq_ = 0;
  int dim_ = D == Eigen::Dynamic ? 0 : D;
  std::vector<int> classes_;
  int outlier_class_ = -1;
  // Index.
  Scalar cell_size_ = 0;
  Scalar inverse_cell_size_[kArrayDim] = {};  // per axis: 1/h, kLastAxisBins/h for the last
  Scalar origin_[kArrayDim] = {};
  int cells_[kArrayDim] = {};
  std::size_t stride_[kArrayDim] = {};
  std::size_t num_cells_ = 0;
  std::vector<int> cell_start_;    // num_cells_ + 1 offsets into the sorted arrays
  Points sorted_points_;           // training points in cell order
  std::vector<int> sorted_index_;  // training index of each sorted point
  std::vector<int> sorted_class_;  // class index (into classes_) of each sorted point
};

}  // namespace toorad
