// The factor updated in place against fresh factorizations of the same matrices.
#include "ompl_formation/planners/GramCholesky.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <vector>

using ompl_formation::GramCholesky;

namespace
{
    /** G = A A^T + 1e-3 I for 60 random rows of 3 coordinates among 30 (sparse, like collision rows). */
    Eigen::MatrixXd randomGram(unsigned int seed)
    {
        std::srand(seed);
        const int m = 60, n = 30;
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, n);
        for (int k = 0; k < m; ++k)
            for (int e = 0; e < 3; ++e)
                a(k, std::rand() % n) += Eigen::VectorXd::Random(1)[0];
        return a * a.transpose() + 1e-3 * Eigen::MatrixXd::Identity(m, m);
    }

    /** G restricted to \a rows, in that order. */
    Eigen::MatrixXd restrict(const Eigen::MatrixXd &g, const std::vector<int> &rows)
    {
        const Eigen::Index p = static_cast<Eigen::Index>(rows.size());
        Eigen::MatrixXd out(p, p);
        for (Eigen::Index i = 0; i < p; ++i)
            for (Eigen::Index j = 0; j < p; ++j)
                out(i, j) = g(rows[static_cast<std::size_t>(i)], rows[static_cast<std::size_t>(j)]);
        return out;
    }

    /** Appends row \a k of \a g after \a rows. */
    void appendRow(GramCholesky &f, const Eigen::MatrixXd &g, std::vector<int> &rows, int k)
    {
        Eigen::VectorXd cross(static_cast<Eigen::Index>(rows.size()));
        for (std::size_t i = 0; i < rows.size(); ++i)
            cross[static_cast<Eigen::Index>(i)] = g(rows[i], k);
        f.append(cross, g(k, k), 0.0);
        rows.push_back(k);
    }
}  // namespace

TEST_CASE("appends and removals keep L L^T equal to G on the rows kept", "[gram_cholesky]")
{
    const Eigen::MatrixXd g = randomGram(11);
    GramCholesky f;
    std::vector<int> rows;
    for (int k = 0; k < 40; ++k)
        appendRow(f, g, rows, k);
    REQUIRE(f.size() == 40u);
    // Remove at the front, in the middle and at the end, then append more: the triangle survives.
    for (const std::size_t k : {0u, 17u, 37u, 5u})
    {
        f.remove(k);
        rows.erase(rows.begin() + static_cast<std::ptrdiff_t>(k));
    }
    for (int k = 40; k < 60; ++k)
        appendRow(f, g, rows, k);
    const Eigen::MatrixXd expected = restrict(g, rows);
    const Eigen::MatrixXd l = f.factor();
    CHECK(l.isLowerTriangular());
    CHECK((l.diagonal().array() > 0.0).all());
    CHECK((l * l.transpose() - expected).lpNorm<Eigen::Infinity>() <=
          1e-10 * expected.lpNorm<Eigen::Infinity>());
    // The solve against a fresh dense factorization of the same matrix.
    const Eigen::VectorXd rhs = Eigen::VectorXd::Random(static_cast<Eigen::Index>(rows.size()));
    Eigen::VectorXd x;
    f.solve(rhs, x);
    const Eigen::VectorXd fresh = expected.llt().solve(rhs);
    CHECK((x - fresh).lpNorm<Eigen::Infinity>() <= 1e-8 * (1.0 + fresh.lpNorm<Eigen::Infinity>()));
}

TEST_CASE("a block append equals the rows appended one at a time", "[gram_cholesky]")
{
    const Eigen::MatrixXd g = randomGram(12);
    GramCholesky single, blocked;
    std::vector<int> rows;
    for (int k = 0; k < 25; ++k)
        appendRow(single, g, rows, k);
    for (int k = 25; k < 50; ++k)
        appendRow(single, g, rows, k);
    // The same 50 rows as two blocks: 25 onto an empty factor, 25 onto those.
    blocked.append(Eigen::MatrixXd(0, 25), g.topLeftCorner(25, 25), 0.0);
    blocked.append(g.block(0, 25, 25, 25), g.block(25, 25, 25, 25), 0.0);
    REQUIRE(blocked.size() == 50u);
    CHECK((single.factor() - blocked.factor()).lpNorm<Eigen::Infinity>() <= 1e-10);
}

TEST_CASE("a sparse factorization's L taken over, then updated", "[gram_cholesky]")
{
    const Eigen::MatrixXd g = randomGram(13).topLeftCorner(30, 30);
    const Eigen::SparseMatrix<double> gs = g.sparseView();
    const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt(gs);
    REQUIRE(llt.info() == Eigen::Success);
    GramCholesky f;
    f.assign(llt.matrixL());
    // The factor is of P G P^T: its rows in the permuted order.
    std::vector<int> rows(30);
    for (int i = 0; i < 30; ++i)
        rows[static_cast<std::size_t>(llt.permutationP().indices()[i])] = i;
    f.remove(3);
    rows.erase(rows.begin() + 3);
    const Eigen::MatrixXd expected = restrict(g, rows);
    const Eigen::MatrixXd l = f.factor();
    CHECK((l * l.transpose() - expected).lpNorm<Eigen::Infinity>() <=
          1e-10 * expected.lpNorm<Eigen::Infinity>());
}

TEST_CASE("a dependent row gets the floor as its squared pivot", "[gram_cholesky]")
{
    // Rows (1, 0), (0, 1), (1, 1) of A: the third is the sum of the first two, G's pivot is 0.
    Eigen::MatrixXd a(3, 2);
    a << 1, 0, 0, 1, 1, 1;
    const Eigen::MatrixXd g = a * a.transpose();
    GramCholesky f;
    f.append(Eigen::MatrixXd(0, 2), g.topLeftCorner(2, 2), 1e-12);
    f.append(g.block(0, 2, 2, 1).col(0), g(2, 2), 1e-12);
    CHECK(f.factor()(2, 2) == Approx(1e-6).epsilon(1e-3));
    CHECK(f.factor()(2, 0) == Approx(1.0));
    CHECK(f.factor()(2, 1) == Approx(1.0));
}
