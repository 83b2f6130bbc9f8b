#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "rvc/error.hpp"
#include "rvc/traj/linear_solvers.hpp"

using namespace rvc::traj;

namespace {

struct Tri {
  std::vector<double> sub, diag, sup;
  Eigen::MatrixXd dense(bool cyclic) const {
    const int n = static_cast<int>(diag.size());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      A(i, i) = diag[i];
      if (i > 0) A(i, i - 1) = sub[i];
      if (i + 1 < n) A(i, i + 1) = sup[i];
    }
    if (cyclic) {
      A(0, n - 1) += sub[0];
      A(n - 1, 0) += sup[n - 1];
    }
    return A;
  }
};

Tri random_dominant(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Tri t{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    t.sub[i] = u(rng);
    t.sup[i] = u(rng);
    t.diag[i] = (u(rng) > 0 ? 1 : -1) * (2.5 + std::abs(u(rng)));
  }
  return t;
}

}  // namespace

TEST(Thomas, MatchesDenseSolveOnRandomDominantSystems) {
  std::mt19937 rng(11);
  for (int n : {1, 2, 3, 7, 50, 400}) {
    Tri t = random_dominant(n, rng);
    const Eigen::MatrixXd A = t.dense(false);
    Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> X = B;
    thomas(t.sub.data(), t.diag.data(), t.sup.data(), X.data(), n, 3);
    const Eigen::MatrixXd ref = A.partialPivLu().solve(B);
    EXPECT_LT((X - ref).norm(), 1e-12 * (1.0 + ref.norm())) << "n=" << n;
  }
}

TEST(Thomas, OneRightHandSideMatchesDenseSolveForEveryParity) {
  // One right-hand side is eliminated from both ends; even and odd sizes meet differently.
  std::mt19937 rng(12);
  for (int n = 1; n <= 41; ++n) {
    Tri t = random_dominant(n, rng);
    const Eigen::MatrixXd A = t.dense(false);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    Eigen::VectorXd x = b;
    thomas(t.sub.data(), t.diag.data(), t.sup.data(), x.data(), n);
    const Eigen::VectorXd ref = A.partialPivLu().solve(b);
    EXPECT_LT((x - ref).norm(), 1e-12 * (1.0 + ref.norm())) << "n=" << n;
  }
}

TEST(Thomas, ZeroPivotThrows) {
  std::vector<double> sub{0, 1}, diag{0, 1}, sup{1, 0}, rhs{1, 1};
  EXPECT_THROW(thomas(sub.data(), diag.data(), sup.data(), rhs.data(), 2), rvc::InvalidInput);
  // A zero pivot where the two eliminations meet, and one on the bottom-up side.
  std::vector<double> s3{0, 1, 1}, d3{1, 2, 1}, u3{1, 1, 0}, r3{1, 1, 1};
  EXPECT_THROW(thomas(s3.data(), d3.data(), u3.data(), r3.data(), 3), rvc::InvalidInput);
  std::vector<double> s5{0, 0, 0, 0, 0}, d5{1, 1, 1, 0, 1}, u5{0, 0, 0, 0, 0}, r5{1, 1, 1, 1, 1};
  EXPECT_THROW(thomas(s5.data(), d5.data(), u5.data(), r5.data(), 5), rvc::InvalidInput);
}

TEST(CyclicThomas, MatchesDenseSolve) {
  std::mt19937 rng(12);
  for (int n : {3, 4, 9, 200}) {
    const Tri t = random_dominant(n, rng);
    Eigen::VectorXd b = Eigen::VectorXd::Random(n), x = b;
    cyclic_thomas(t.sub.data(), t.diag.data(), t.sup.data(), x.data(), n, 1);
    const Eigen::VectorXd ref = t.dense(true).partialPivLu().solve(b);
    EXPECT_LT((x - ref).norm(), 1e-12 * (1.0 + ref.norm())) << "n=" << n;
  }
  std::vector<double> two(2, 1.0), rhs(2, 1.0);
  EXPECT_THROW(cyclic_thomas(two.data(), two.data(), two.data(), rhs.data(), 2), rvc::InvalidInput);
}

TEST(BandMatrix, MatchesDenseSolveWithPivoting) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 5, 40}) {
    const int kl = 3, ku = 2;
    BandMatrix M(n, kl, ku);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) {
        const double v = i == j ? 0.1 * u(rng) : u(rng);  // small diagonal: pivoting needed
        A(i, j) = v;
        M(i, j) = v;
      }
    if (n == 1) A(0, 0) = M(0, 0) = 0.5;
    Eigen::VectorXd b = Eigen::VectorXd::Random(n), x = b;
    M.solve(x.data(), 1);
    const Eigen::VectorXd ref = A.fullPivLu().solve(b);
    EXPECT_LT((A * x - b).norm(), 1e-10 * (1.0 + b.norm())) << "n=" << n;
    EXPECT_LT((x - ref).norm(), 1e-8 * (1.0 + ref.norm())) << "n=" << n;
  }
  BandMatrix S(2, 1, 1);
  S(0, 0) = 1, S(0, 1) = 2, S(1, 0) = 2, S(1, 1) = 4;
  double r[2] = {1, 1};
  EXPECT_THROW(S.solve(r, 1), rvc::InvalidInput);
}
