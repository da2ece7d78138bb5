// The sparse base factor with its Schur complement of changes against fresh dense solves.
#include "ompl_formation/planners/SparseGramFactor.h"

#include <Eigen/Cholesky>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <stdexcept>
#include <vector>

using ompl_formation::GradientEntry;
using ompl_formation::SparseGramFactor;

namespace
{
    /** Rows of A in CSR and CSC, as PolytopeProjection's blocks hold them. */
    struct SparseRows
    {
        std::vector<std::size_t> rowStart{0}, columnStart;
        std::vector<GradientEntry> rowEntries, columnEntries;
        Eigen::MatrixXd dense;

        explicit SparseRows(const Eigen::MatrixXd &a) : dense(a)
        {
            for (Eigen::Index k = 0; k < a.rows(); ++k)
            {
                for (Eigen::Index j = 0; j < a.cols(); ++j)
                    if (a(k, j) != 0.0)
                        rowEntries.push_back({static_cast<std::size_t>(j), a(k, j)});
                rowStart.push_back(rowEntries.size());
            }
            columnStart.assign(1, 0);
            for (Eigen::Index j = 0; j < a.cols(); ++j)
            {
                for (Eigen::Index k = 0; k < a.rows(); ++k)
                    if (a(k, j) != 0.0)
                        columnEntries.push_back({static_cast<std::size_t>(k), a(k, j)});
                columnStart.push_back(columnEntries.size());
            }
        }

        SparseGramFactor::Rows view() const { return {&rowStart, &rowEntries, &columnStart, &columnEntries}; }
    };

    /** 120 collision-like rows among 40 spacecraft of 3 coordinates: +u on one, -u on another. */
    Eigen::MatrixXd collisionRows(unsigned int seed)
    {
        std::srand(seed);
        const int m = 120, spacecraft = 40;
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, 3 * spacecraft);
        for (int k = 0; k < m; ++k)
        {
            const int i = std::rand() % spacecraft;
            const int j = (i + 1 + std::rand() % (spacecraft - 1)) % spacecraft;
            const Eigen::Vector3d u = Eigen::Vector3d::Random().normalized();
            a.block<1, 3>(k, 3 * i) = u.transpose();
            a.block<1, 3>(k, 3 * j) = -u.transpose();
        }
        return a;
    }

    /** The dense solution of (A_P A_P^T + eps I) z_P = rhs_P, 0 off P. */
    Eigen::VectorXd denseSolve(const Eigen::MatrixXd &a, double eps, const std::vector<bool> &passive,
                               const Eigen::VectorXd &rhs)
    {
        std::vector<Eigen::Index> rows;
        for (std::size_t k = 0; k < passive.size(); ++k)
            if (passive[k])
                rows.push_back(static_cast<Eigen::Index>(k));
        const Eigen::Index p = static_cast<Eigen::Index>(rows.size());
        Eigen::MatrixXd ap(p, a.cols());
        Eigen::VectorXd rp(p);
        for (Eigen::Index i = 0; i < p; ++i)
        {
            ap.row(i) = a.row(rows[static_cast<std::size_t>(i)]);
            rp[i] = rhs[rows[static_cast<std::size_t>(i)]];
        }
        const Eigen::MatrixXd g = ap * ap.transpose() + eps * Eigen::MatrixXd::Identity(p, p);
        const Eigen::VectorXd zp = g.llt().solve(rp);
        Eigen::VectorXd z = Eigen::VectorXd::Zero(a.rows());
        for (Eigen::Index i = 0; i < p; ++i)
            z[rows[static_cast<std::size_t>(i)]] = zp[i];
        return z;
    }
}  // namespace

TEST_CASE("additions and removals through the Schur complement solve as fresh dense factorizations",
          "[sparse_gram]")
{
    // A random walk of passive sets over 120 rows, one to four rows in or out per update, with a
    // change limit of 64 and of 5 (many refactorizations): every solve against a dense Cholesky
    // solve of the same G_PP (eps 1e-3 keeps G_PP well conditioned).
    const SparseRows rows(collisionRows(3));
    const double eps = 1e-3;
    for (const std::size_t limit : {64u, 5u})
    {
        SparseGramFactor factor;
        factor.reset(rows.view(), eps);
        factor.setChangeLimit(limit);
        std::srand(17);
        std::vector<bool> passive(120, false);
        for (std::size_t k = 0; k < 120; k += 3)
            passive[k] = true;
        const Eigen::VectorXd rhs = Eigen::VectorXd::Random(120);
        Eigen::VectorXd z;
        for (int round = 0; round < 200; ++round)
        {
            const int flips = 1 + std::rand() % 4;
            for (int f = 0; f < flips; ++f)
            {
                const std::size_t k = static_cast<std::size_t>(std::rand() % 120);
                passive[k] = !passive[k];
            }
            REQUIRE(factor.update(passive));
            REQUIRE(factor.solve(rhs, z));
            CHECK(factor.changeCount() <= limit);
            const Eigen::VectorXd expected = denseSolve(rows.dense, eps, passive, rhs);
            CHECK((z - expected).lpNorm<Eigen::Infinity>() <=
                  1e-9 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
            for (std::size_t k = 0; k < 120; ++k)
                if (!passive[k])
                    CHECK(z[static_cast<Eigen::Index>(k)] == 0.0);
        }
        // At least 200 changes over the walk: with a limit of 5, 200 / 6 refactorizations at least.
        if (limit == 5)
            CHECK(factor.factorizations() >= 34u);
        else
            CHECK(factor.factorizations() >= 1u);
    }
}

TEST_CASE("the base is refactorized exactly when the changes pass the limit", "[sparse_gram]")
{
    const SparseRows rows(collisionRows(5));
    SparseGramFactor factor;
    factor.reset(rows.view(), 1e-6);
    factor.setChangeLimit(3);
    std::vector<bool> passive(120, false);
    for (std::size_t k = 0; k < 10; ++k)
        passive[k] = true;
    REQUIRE(factor.update(passive));
    CHECK(factor.factorizations() == 1u);
    CHECK(factor.baseSize() == 10u);
    // Row 20 in, row 3 out, row 21 in: three changes, the same base.
    passive[20] = true;
    REQUIRE(factor.update(passive));
    passive[3] = false;
    REQUIRE(factor.update(passive));
    passive[21] = true;
    REQUIRE(factor.update(passive));
    CHECK(factor.factorizations() == 1u);
    CHECK(factor.changeCount() == 3u);
    // Undoing a change takes it out of the complement.
    passive[3] = true;
    REQUIRE(factor.update(passive));
    CHECK(factor.changeCount() == 2u);
    // Two more changes: 4 > 3, the current set (12 rows) becomes the base.
    passive[30] = true;
    passive[31] = true;
    REQUIRE(factor.update(passive));
    CHECK(factor.factorizations() == 2u);
    CHECK(factor.changeCount() == 0u);
    CHECK(factor.baseSize() == 14u);
    CHECK(factor.factorEntries() >= 14u);
}

TEST_CASE("a duplicated row, by hand", "[sparse_gram]")
{
    // Rows a and a with a = (3, 4): G = [[25 + e, 25], [25, 25 + e]], rhs (1, 1) gives
    // z = (1, 1) / (50 + e); the second copy enters as a change of the base holding the first.
    Eigen::MatrixXd a(2, 2);
    a << 3, 4, 3, 4;
    const SparseRows rows(a);
    for (const double eps : {1e-6, 1e-14})
    {
        SparseGramFactor factor;
        factor.reset(rows.view(), eps);
        Eigen::VectorXd z;
        REQUIRE(factor.update({true, false}));
        REQUIRE(factor.solve(Eigen::Vector2d(1, 1), z));
        CHECK(z[0] == Approx(1.0 / (25.0 + eps)).epsilon(1e-12));
        CHECK(z[1] == 0.0);
        REQUIRE(factor.update({true, true}));
        REQUIRE(factor.solve(Eigen::Vector2d(1, 1), z));
        // A^T z = a (z0 + z1), what the projection uses, is a 2 / (50 + e) to rounding; z0 - z1
        // lies along the eigenvalue e of G: accurate for e = 1e-6 (condition 5e7), arbitrary to
        // rounding at 1e-14.
        CHECK(25.0 * (z[0] + z[1]) == Approx(50.0 / (50.0 + eps)).epsilon(1e-9));
        if (eps > 1e-10)
        {
            CHECK(z[0] == Approx(1.0 / (50.0 + eps)).epsilon(1e-6));
            CHECK(z[1] == Approx(1.0 / (50.0 + eps)).epsilon(1e-6));
        }
        // Empty: z = 0.
        REQUIRE(factor.update({false, false}));
        REQUIRE(factor.solve(Eigen::Vector2d(1, 1), z));
        CHECK(z.isZero(0.0));
    }
}

TEST_CASE("bad input names what was expected", "[sparse_gram]")
{
    SparseGramFactor factor;
    CHECK_THROWS_AS(factor.reset({}, 1.0), std::invalid_argument);
    const SparseRows rows(Eigen::MatrixXd::Identity(2, 2));
    CHECK_THROWS_AS(factor.reset(rows.view(), 0.0), std::invalid_argument);
    CHECK_THROWS_AS(factor.setChangeLimit(0), std::invalid_argument);
}

TEST_CASE("a crowd's lattice of contacts, factorized supernodal, solves as dense factorizations",
          "[sparse_gram]")
{
    // 6 x 6 x 6 spacecraft on a lattice, a collision-like row between each and its 3 forward
    // neighbours (540 rows on 648 coordinates): the fill of a three-dimensional mesh, for which
    // CHOLMOD chooses its supernodal factor. The whole set, then a walk of changes with the
    // default limit, against dense Cholesky solves.
    const int side = 6, spacecraft = side * side * side;
    std::vector<std::pair<int, int>> contacts;
    for (int x = 0; x < side; ++x)
        for (int y = 0; y < side; ++y)
            for (int z = 0; z < side; ++z)
            {
                const int i = (x * side + y) * side + z;
                if (x + 1 < side)
                    contacts.emplace_back(i, i + side * side);
                if (y + 1 < side)
                    contacts.emplace_back(i, i + side);
                if (z + 1 < side)
                    contacts.emplace_back(i, i + 1);
            }
    std::srand(23);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(contacts.size()), 3 * spacecraft);
    for (std::size_t k = 0; k < contacts.size(); ++k)
    {
        const Eigen::Vector3d u = Eigen::Vector3d::Random().normalized();
        a.block<1, 3>(static_cast<Eigen::Index>(k), 3 * contacts[k].first) = u.transpose();
        a.block<1, 3>(static_cast<Eigen::Index>(k), 3 * contacts[k].second) = -u.transpose();
    }
    const SparseRows rows(a);
    const std::size_t m = contacts.size();
    const double eps = 1e-6;
    SparseGramFactor factor;
    factor.reset(rows.view(), eps);
    std::vector<bool> passive(m, true);
    const Eigen::VectorXd rhs = Eigen::VectorXd::Random(static_cast<Eigen::Index>(m));
    Eigen::VectorXd z;
    REQUIRE(factor.update(passive));
    CHECK(factor.supernodal());
    for (int round = 0; round < 12; ++round)
    {
        REQUIRE(factor.solve(rhs, z));
        const Eigen::VectorXd expected = denseSolve(rows.dense, eps, passive, rhs);
        CHECK((z - expected).lpNorm<Eigen::Infinity>() <= 1e-8 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
        for (int f = 0; f < 9; ++f)
        {
            const std::size_t k = static_cast<std::size_t>(std::rand()) % m;
            passive[k] = !passive[k];
        }
        REQUIRE(factor.update(passive));
    }
}

TEST_CASE("solves with the same and with other right-hand sides on one base agree with dense ones",
          "[sparse_gram]")
{
    // L^-1 P rhs_B is kept from one solve to the next on the same base: alternating two right-hand
    // sides, and one that differs from the first in a single base entry, must each give their own
    // solution (no stale forward solve), before and after changes join the complement.
    const SparseRows rows(collisionRows(3));
    const double eps = 1e-3;
    SparseGramFactor factor;
    factor.reset(rows.view(), eps);
    std::vector<bool> passive(120, false);
    for (std::size_t k = 0; k < 120; k += 2)
        passive[k] = true;
    std::srand(23);
    const Eigen::VectorXd first = Eigen::VectorXd::Random(120), second = Eigen::VectorXd::Random(120);
    Eigen::VectorXd third = first;
    third[4] += 0.5;  // row 4 is in the base
    Eigen::VectorXd z;
    for (int round = 0; round < 6; ++round)
    {
        if (round > 0)
            passive[static_cast<std::size_t>(7 * round)] = !passive[static_cast<std::size_t>(7 * round)];
        REQUIRE(factor.update(passive));
        for (const Eigen::VectorXd *rhs :
             std::initializer_list<const Eigen::VectorXd *>{&first, &second, &first, &third, &first})
        {
            REQUIRE(factor.solve(*rhs, z));
            const Eigen::VectorXd expected = denseSolve(rows.dense, eps, passive, *rhs);
            CHECK((z - expected).lpNorm<Eigen::Infinity>() <=
                  1e-9 * (1.0 + expected.lpNorm<Eigen::Infinity>()));
        }
    }
    CHECK(factor.factorizations() == 1u);  // five changes, all in the complement
}
