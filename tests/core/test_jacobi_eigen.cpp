#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <toorad/core/jacobi_eigen.hpp>
#include <toorad/core/random.hpp>
#include <toorad/core/symmetric_eigen_solver.hpp>

#include "support/alloc_guard.hpp"

namespace {
// The oracles work at run-time size for every N: one instantiation each of Eigen's QR and
// eigensolver serves all the sizes tested (fixed-size instantiations of them are slow to compile).
template <int N>
Eigen::Matrix<double, N, N> random_symmetric(toorad::Rng& rng, int n, double spread) {
  Eigen::MatrixXd G(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) G(i, j) = rng.normal();
  const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(G).householderQ();
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) d[i] = std::pow(10.0, spread * (rng.uniform() - 0.5));
  return Q * d.asDiagonal() * Q.transpose();
}

template <int N>
void check_decomposition(const Eigen::Matrix<double, N, N>& A, toorad::JacobiEigenSolver<double, N>& solver) {
  REQUIRE(solver.compute(A));
  const auto& V = solver.eigenvectors();
  const auto& L = solver.eigenvalues();
  const Eigen::Index n = A.rows();
  REQUIRE((V.transpose() * V - Eigen::Matrix<double, N, N>::Identity(n, n)).cwiseAbs().maxCoeff() < 1e-13);
  REQUIRE((V * L.asDiagonal() * V.transpose() - A).cwiseAbs().maxCoeff() < 1e-13 * A.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> reference{Eigen::MatrixXd(A)};
  std::vector<double> ours(L.data(), L.data() + n);
  std::sort(ours.begin(), ours.end());
  // Eigen's tridiagonal QL is accurate to ~ε‖A‖ in absolute terms; compare at that level.
  const double scale = A.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i)
    REQUIRE(ours[static_cast<std::size_t>(i)] ==
            Approx(reference.eigenvalues()[i]).epsilon(1e-12).margin(1e-13 * scale));
}
}  // namespace

TEST_CASE("core: Jacobi eigensolver matches Eigen on random symmetric matrices", "[core]") {
  toorad::Rng rng(8);
  toorad::JacobiEigenSolver<double, 4> fixed;
  toorad::JacobiEigenSolver<double, Eigen::Dynamic> dynamic(9);
  for (int trial = 0; trial < 200; ++trial) {
    check_decomposition<4>(random_symmetric<4>(rng, 4, 8.0), fixed);  // warm-started from the last
    check_decomposition<Eigen::Dynamic>(random_symmetric<Eigen::Dynamic>(rng, 9, 6.0), dynamic);
  }
}

TEST_CASE("core: Jacobi eigensolver handles degenerate matrices", "[core]") {
  toorad::JacobiEigenSolver<double, 3> solver;
  check_decomposition<3>(Eigen::Matrix3d::Identity(), solver);
  check_decomposition<3>(Eigen::Vector3d(3, 1, 2).asDiagonal().toDenseMatrix(), solver);
  Eigen::Matrix3d repeated;
  repeated << 2, 1, 0, 1, 2, 0, 0, 0, 3;  // eigenvalues 1, 3, 3
  check_decomposition<3>(repeated, solver);
  REQUIRE(solver.compute(Eigen::Matrix3d::Zero()));
  REQUIRE(solver.eigenvalues().isZero());
  toorad::JacobiEigenSolver<double, 1> one;
  REQUIRE(one.compute(Eigen::Matrix<double, 1, 1>(5.0)));
  REQUIRE(one.eigenvalues()[0] == 5.0);
}

TEST_CASE("core: Jacobi eigensolver allocates nothing for fixed or dynamic sizes", "[core][alloc]") {
  toorad::Rng rng(4);
  const Eigen::Matrix4d A = random_symmetric<4>(rng, 4, 3.0);
  const Eigen::MatrixXd B = random_symmetric<Eigen::Dynamic>(rng, 12, 3.0);
  toorad::JacobiEigenSolver<double, 4> fixed;
  toorad::JacobiEigenSolver<double, Eigen::Dynamic> dynamic(12);
  long count = 0;
  bool ok = true;
  {
    toorad::test::AllocScope scope;
    for (int i = 0; i < 10; ++i) ok = fixed.compute(A) && dynamic.compute(B) && ok;
    count = scope.count();
  }
  REQUIRE(ok);
  REQUIRE(count == 0);
}

TEST_CASE("core: SymmetricEigenSolver picks Jacobi or QL by size and both decompose correctly", "[core]") {
  toorad::Rng rng(12);
  toorad::SymmetricEigenSolver<double, 3> small;
  toorad::SymmetricEigenSolver<double, 7> large;
  toorad::SymmetricEigenSolver<double, Eigen::Dynamic> dyn_small(4), dyn_large(9);
  auto check = [](const auto& A, auto& solver) {
    REQUIRE(solver.compute(A));
    const auto& V = solver.eigenvectors();
    const auto& L = solver.eigenvalues();
    REQUIRE((V * L.asDiagonal() * V.transpose() - A).cwiseAbs().maxCoeff() < 1e-12 * A.cwiseAbs().maxCoeff());
    REQUIRE((V.transpose() * V).isIdentity(1e-13));
  };
  for (int trial = 0; trial < 20; ++trial) {
    check(random_symmetric<3>(rng, 3, 4.0), small);
    check(random_symmetric<7>(rng, 7, 4.0), large);
    check(random_symmetric<Eigen::Dynamic>(rng, 4, 4.0), dyn_small);
    check(random_symmetric<Eigen::Dynamic>(rng, 9, 4.0), dyn_large);
  }
}
