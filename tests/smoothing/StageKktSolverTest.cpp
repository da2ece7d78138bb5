// The stage recursion of InteriorPointQp (private StageKktSolver): its solves of random stage-structured
// regularized KKT systems against a dense LU solve of the same matrix, its inertia test and its checks of
// the stage map.
#include "StageKktSolver.h"

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

using namespace ompl_formation;
using Triplets = std::vector<Eigen::Triplet<double>>;

namespace
{
    /** A random stage-structured system: stage sizes 1-6, 0-5 rows of A per stage (touching it and the
        next, no more than either has variables), P = B'B per stage, 0-4 rows of G per stage; the
        variables of the stages interleaved in the problem's order (a shuffled map); with \a fixedEnds
        rows fixing every variable of the first and the last stage besides (x_0 and x_K fixed: the last
        stage has more rows than variables). */
    struct RandomSystem
    {
        std::vector<int> stages;
        Eigen::SparseMatrix<double> P, A, G;
        Eigen::VectorXd w;

        RandomSystem(int count, unsigned int seed, bool fixedEnds)
        {
            std::mt19937 random(seed);
            std::uniform_int_distribution<int> size(1, 6), rowCount(0, 5), gCount(0, 4);
            std::uniform_real_distribution<double> value(-1.0, 1.0), weight(0.1, 10.0);
            for (int k = 0; k < count; ++k)
                for (int i = size(random); i > 0; --i)
                    stages.push_back(k);
            std::shuffle(stages.begin(), stages.end(), random);
            const int n = static_cast<int>(stages.size());
            std::vector<std::vector<int>> members(count);
            for (int j = 0; j < n; ++j)
                members[stages[j]].push_back(j);
            Triplets p, a, g;
            int rows = 0, gRows = 0, into = 0;  // into: the rows into the current stage
            for (int k = 0; k < count; ++k)
            {
                const std::vector<int> &own = members[k];
                const Eigen::Index nz = static_cast<Eigen::Index>(own.size());
                const Eigen::MatrixXd b = Eigen::MatrixXd::NullaryExpr(nz, nz, [&] { return value(random); });
                const Eigen::MatrixXd block = b.transpose() * b;
                for (Eigen::Index i = 0; i < nz; ++i)
                    for (Eigen::Index j = 0; j < nz; ++j)
                        p.emplace_back(own[i], own[j], block(i, j));
                // Rows like dynamics: a unit entry on a distinct variable of stage k+1, random entries on
                // stage k (fewer than either stage has variables); with the ends fixed, rows fixing every
                // variable of the first and the last stage. A has full row rank, and with P positive
                // definite the unregularized matrix is nonsingular.
                const bool last = k + 1 == count;
                if (!last)
                {
                    // Into a fixed last stage only as many rows as stage k has variables no row fixes.
                    const int free = static_cast<int>(own.size()) -
                                     (fixedEnds && k == 0 ? static_cast<int>(own.size()) : into);
                    const int limit = fixedEnds && k + 2 == count
                                          ? std::max(free, 0)
                                          : static_cast<int>(std::min(own.size(), members[k + 1].size()));
                    into = 0;
                    for (int r = 0, wanted = std::min(rowCount(random), limit); r < wanted; ++r, ++rows)
                    {
                        for (int j : own)
                            a.emplace_back(rows, j, value(random));
                        a.emplace_back(rows, members[k + 1][r], 1.0);
                        ++into;
                    }
                }
                if (fixedEnds && (k == 0 || last))
                    for (int j : own)
                        a.emplace_back(rows++, j, 1.0);
                for (int r = gCount(random); r > 0; --r, ++gRows)
                    for (int j : own)
                        g.emplace_back(gRows, j, value(random));
            }
            P.resize(n, n);
            P.setFromTriplets(p.begin(), p.end());
            A.resize(rows, n);
            A.setFromTriplets(a.begin(), a.end());
            G.resize(gRows, n);
            G.setFromTriplets(g.begin(), g.end());
            w = Eigen::VectorXd::NullaryExpr(gRows, [&] { return weight(random); });
        }

        /** [P + G'WG + delta I, A'; A, -delta I], dense. */
        Eigen::MatrixXd dense(double delta) const
        {
            const Eigen::Index n = P.rows(), rows = A.rows();
            Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + rows, n + rows);
            const Eigen::MatrixXd g = G;
            k.topLeftCorner(n, n) = Eigen::MatrixXd(P) + g.transpose() * w.asDiagonal() * g;
            k.topLeftCorner(n, n).diagonal().array() += delta;
            k.bottomLeftCorner(rows, n) = A;
            k.topRightCorner(n, rows) = Eigen::MatrixXd(A).transpose();
            k.bottomRightCorner(rows, rows).diagonal().setConstant(-delta);
            return k;
        }
    };

    StageKktSolver factorized(const RandomSystem &system, double delta)
    {
        StageKktSolver solver;
        solver.analyze(system.stages, system.P, system.A, system.G);
        solver.loadEqualities(system.A);
        solver.assemble(system.P, system.G, system.w);
        REQUIRE(solver.factorize(delta));
        return solver;
    }
}  // namespace

TEST_CASE("StageKktSolver solves random stage-structured KKT systems as a dense LU does", "[smoothing][qp]")
{
    for (unsigned int seed = 1; seed <= 20; ++seed)
        for (const double delta : {1e-6, 1e-9})
        {
            const RandomSystem system(2 + static_cast<int>(seed % 7), seed, seed % 2 == 0);
            StageKktSolver solver = factorized(system, delta);
            CHECK(solver.numStages() == 2 + static_cast<int>(seed % 7));
            const Eigen::MatrixXd k = system.dense(delta);
            std::mt19937 random(seed);
            std::uniform_real_distribution<double> value(-1.0, 1.0);
            const Eigen::VectorXd rhs = Eigen::VectorXd::NullaryExpr(k.rows(), [&] { return value(random); });
            Eigen::VectorXd x(k.rows());
            solver.solve(rhs, x);
            const Eigen::VectorXd reference = k.partialPivLu().solve(rhs);
            // Backward error at rounding level; forward error relative to the dense solve's.
            const double residual = (k * x - rhs).lpNorm<Eigen::Infinity>() /
                                    (k.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>());
            INFO("seed " << seed << " delta " << delta << " residual " << residual);
            CHECK(residual < 1e-13);
            CHECK((x - reference).lpNorm<Eigen::Infinity>() <
                  1e-10 * (1.0 + reference.lpNorm<Eigen::Infinity>()));
        }
}

TEST_CASE("StageKktSolver reuses its analysis for new values", "[smoothing][qp]")
{
    // Same patterns, other weights: assemble and factorize again, the solve follows the new matrix.
    RandomSystem system(5, 7, true);
    StageKktSolver solver = factorized(system, 1e-8);
    system.w *= 3.0;
    solver.assemble(system.P, system.G, system.w);
    REQUIRE(solver.factorize(1e-8));
    const Eigen::MatrixXd k = system.dense(1e-8);
    const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(k.rows(), -1.0, 2.0);
    Eigen::VectorXd x(k.rows());
    solver.solve(rhs, x);
    CHECK((k * x - rhs).lpNorm<Eigen::Infinity>() <
          1e-12 * k.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>());
}

TEST_CASE("StageKktSolver reports a matrix that is not quasi-definite", "[smoothing][qp]")
{
    // An empty row of A without regularization: its pivot S = delta = 0 is not positive.
    const RandomSystem system(3, 11, false);
    Eigen::SparseMatrix<double> a = system.A;
    a.conservativeResize(a.rows() + 1, a.cols());
    StageKktSolver solver;
    solver.analyze(system.stages, system.P, a, system.G);
    solver.loadEqualities(a);
    solver.assemble(system.P, system.G, system.w);
    CHECK_FALSE(solver.factorize(0.0));
    CHECK(solver.factorize(1e-9));
}

TEST_CASE("StageKktSolver rejects a stage map the matrices do not follow", "[smoothing][qp]")
{
    // Variables 0, 1 in stage 0, 2 in stage 1, 3 in stage 2.
    const std::vector<int> stages{0, 0, 1, 2};
    Eigen::SparseMatrix<double> none(0, 4), p(4, 4), a(1, 4), g(1, 4);
    StageKktSolver solver;
    const auto compressed = [](Eigen::SparseMatrix<double> &matrix) -> const Eigen::SparseMatrix<double> &
    {
        matrix.makeCompressed();
        return matrix;
    };
    p.insert(0, 1) = 1.0;
    p.insert(1, 0) = 1.0;
    CHECK_NOTHROW(solver.analyze(stages, compressed(p), none, none));
    p.insert(0, 2) = 1.0;
    p.insert(2, 0) = 1.0;
    CHECK_THROWS_AS(solver.analyze(stages, compressed(p), none, none), std::invalid_argument);
    p.setZero();
    a.insert(0, 1) = 1.0;
    a.insert(0, 2) = 1.0;  // stages 0 and 1: allowed
    CHECK_NOTHROW(solver.analyze(stages, compressed(p), compressed(a), none));
    a.insert(0, 3) = 1.0;  // stage 2 too
    CHECK_THROWS_AS(solver.analyze(stages, p, compressed(a), none), std::invalid_argument);
    g.insert(0, 2) = 1.0;
    CHECK_NOTHROW(solver.analyze(stages, p, none, compressed(g)));
    g.insert(0, 0) = 1.0;
    CHECK_THROWS_AS(solver.analyze(stages, p, none, compressed(g)), std::invalid_argument);
}
