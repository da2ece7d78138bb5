// The projection behind Potential-Extend against programs solved by hand.
#include "ompl_formation/planners/PolytopeProjection.h"

#include <catch2/catch.hpp>

#include <limits>

using ompl_formation::PolytopeProjection;

TEST_CASE("no half-space: the point itself", "[projection]")
{
    PolytopeProjection projection;
    Eigen::VectorXd y;
    projection.project(Eigen::Vector3d(2, -0.5, -3), {}, y);
    CHECK(y.isApprox(Eigen::Vector3d(2, -0.5, -3)));
}

TEST_CASE("a point already inside is unchanged", "[projection]")
{
    PolytopeProjection projection;
    Eigen::VectorXd y;
    projection.project(Eigen::Vector2d(1, 1), {{{{0, 1.0}, {1, 1.0}}, 1.5}}, y);
    CHECK(y.isApprox(Eigen::Vector2d(1, 1)));
}

TEST_CASE("sliding along tangent planes, by hand", "[projection]")
{
    PolytopeProjection projection;
    Eigen::VectorXd y;
    // Behind the plane y1 <= 0.2 (-y1 >= -0.2): the closest point to (1, 1) is (0.2, 1).
    projection.project(Eigen::Vector2d(1, 1), {{{{0, -1.0}}, -0.2}}, y);
    CHECK(y[0] == Approx(0.2).margin(1e-12));
    CHECK(y[1] == Approx(1.0).margin(1e-12));
    // A corner of y1 <= 0.2 and y1 + 2 y2 <= 1: closest to (1, 1) is (0.2, 0.4).
    projection.project(Eigen::Vector2d(1, 1), {{{{0, -1.0}}, -0.2}, {{{0, -1.0}, {1, -2.0}}, -1.0}}, y);
    CHECK(y[0] == Approx(0.2).margin(1e-12));
    CHECK(y[1] == Approx(0.4).margin(1e-12));
    // A constraint that is active alone but not at the optimum with the other: y2 <= 0.5 and
    // y1 + y2 <= 1 from (2, 0): the projection onto the second plane (1.5, -0.5) meets the first.
    projection.project(Eigen::Vector2d(2, 0), {{{{1, -1.0}}, -0.5}, {{{0, -1.0}, {1, -1.0}}, -1.0}}, y);
    CHECK(y[0] == Approx(1.5).margin(1e-12));
    CHECK(y[1] == Approx(-0.5).margin(1e-12));
}

TEST_CASE("random programs: KKT conditions hold", "[projection]")
{
    std::srand(3);
    PolytopeProjection projection;
    for (int trial = 0; trial < 200; ++trial)
    {
        const int n = 6, m = 1 + trial % 8;
        std::vector<PolytopeProjection::HalfSpace> hs(m);
        Eigen::MatrixXd a(m, n);
        Eigen::VectorXd b(m);
        for (int k = 0; k < m; ++k)
        {
            a.row(k) = Eigen::VectorXd::Random(n);
            b[k] = -std::abs(Eigen::VectorXd::Random(1)[0]);  // 0 is feasible
            for (int c = 0; c < n; ++c)
                hs[k].a.push_back({static_cast<std::size_t>(c), a(k, c)});
            hs[k].b = b[k];
        }
        const Eigen::VectorXd p = 3 * Eigen::VectorXd::Random(n);
        Eigen::VectorXd y;
        projection.project(p, hs, y);
        // Feasible, and no feasible direction from y brings it closer to p: y - p = A^T lambda,
        // lambda >= 0 on the active rows. Checked through optimality against 0 and random feasible points.
        CHECK((a * y - b).minCoeff() >= -1e-9);
        for (int s = 0; s < 20; ++s)
        {
            Eigen::VectorXd q = Eigen::VectorXd::Random(n) * 0.1;
            if ((a * q - b).minCoeff() >= 0.0)
                CHECK((y - p).squaredNorm() <= (q - p).squaredNorm() + 1e-9);
        }
    }
}

namespace
{
    /** A crowd-like program: \a groups independent chains of \a perGroup collision-like rows
        (each row +u on one spacecraft, -u on the next), 3 coordinates per spacecraft. */
    std::vector<PolytopeProjection::HalfSpace> chains(int groups, int perGroup, unsigned int seed,
                                                      Eigen::VectorXd &p)
    {
        std::srand(seed);
        const int perChain = perGroup + 1;
        p = 2.0 * Eigen::VectorXd::Random(3 * groups * perChain);
        std::vector<PolytopeProjection::HalfSpace> hs;
        for (int g = 0; g < groups; ++g)
            for (int r = 0; r < perGroup; ++r)
            {
                const std::size_t i = static_cast<std::size_t>(g * perChain + r), j = i + 1;
                const Eigen::Vector3d u = Eigen::Vector3d::Random().normalized();
                PolytopeProjection::HalfSpace h;
                for (std::size_t k = 0; k < 3; ++k)
                {
                    h.a.push_back({3 * i + k, u[static_cast<Eigen::Index>(k)]});
                    h.a.push_back({3 * j + k, -u[static_cast<Eigen::Index>(k)]});
                }
                h.b = -0.2 * std::abs(Eigen::VectorXd::Random(1)[0]);  // 0 feasible
                hs.push_back(h);
            }
        return hs;
    }
}  // namespace

TEST_CASE("independent blocks: one program each, the same projection as solved whole", "[projection]")
{
    Eigen::VectorXd p;
    const auto hs = chains(12, 5, 5, p);
    PolytopeProjection blocks, whole;
    whole.setDenseLimit(1000);  // the textbook method on each block
    Eigen::VectorXd y1, y2;
    blocks.project(p, hs, y1);
    whole.project(p, hs, y2);
    CHECK(blocks.getBlockCount() == 12u);
    CHECK(blocks.getLargestBlock() == 5u);
    CHECK((y1 - y2).lpNorm<Eigen::Infinity>() < 1e-12);
}

TEST_CASE("a crowd: the many-at-once path gives the textbook projection, in memory linear in the rows",
          "[projection]")
{
    // One block of 400 rows (a chain through 401 spacecraft), solved by the crowd path (dense limit
    // 16) and by one constraint at a time with dense factorizations (dense limit above the size).
    Eigen::VectorXd p;
    const auto hs = chains(1, 400, 9, p);
    PolytopeProjection crowd, textbook;
    crowd.setDenseLimit(16);
    textbook.setDenseLimit(100000);
    Eigen::VectorXd y1, y2, l1, l2;
    crowd.project(p, hs, y1, &l1);
    textbook.project(p, hs, y2, &l2);
    CHECK(crowd.getBlockCount() == 1u);
    CHECK((y1 - y2).lpNorm<Eigen::Infinity>() < 1e-9);
    CHECK(l1.minCoeff() >= 0.0);
    // Feasible: a^T y >= b on every row, and the stored entries are the rows' 6 entries twice.
    for (const auto &h : hs)
    {
        double ay = 0.0;
        for (const auto &e : h.a)
            ay += e.value * y1[static_cast<Eigen::Index>(e.index)];
        CHECK(ay >= h.b - 1e-9);
    }
    CHECK(crowd.getStoredEntries() == 2u * 6u * hs.size());
}

TEST_CASE("a crowd's factors updated in place give the projection of fresh factorizations", "[projection]")
{
    // Three chains of 150 rows in one program, and every row repeated (dependent rows, as when two
    // near-identical linearizations bind): the crowd path with its updated factor against the same
    // path refactorizing every group at every change (factor limit 0).
    Eigen::VectorXd p;
    auto hs = chains(3, 150, 21, p);
    const std::size_t single = hs.size();
    for (std::size_t k = 0; k < single; ++k)
        hs.push_back(hs[k]);
    // The dense factor (no sparse one), the sparse factor with its Schur complement (refactorized
    // every 64 changes, and every 3), against fresh grouped factorizations (neither).
    PolytopeProjection dense, sparse, sparseOften, fresh;
    for (PolytopeProjection *q : {&dense, &sparse, &sparseOften, &fresh})
        q->setDenseLimit(16);
    dense.setSparseChanges(0);
    sparseOften.setSparseChanges(3);
    fresh.setSparseChanges(0);
    fresh.setFactorLimit(0);
    Eigen::VectorXd y0;
    fresh.project(p, hs, y0);
    for (PolytopeProjection *q : {&dense, &sparse, &sparseOften})
    {
        Eigen::VectorXd y;
        q->project(p, hs, y);
        CHECK(q->getBlockCount() == 3u);
        CHECK((y - y0).lpNorm<Eigen::Infinity>() < 1e-9);
        for (const auto &h : hs)
        {
            double ay = 0.0;
            for (const auto &e : h.a)
                ay += e.value * y[static_cast<Eigen::Index>(e.index)];
            CHECK(ay >= h.b - 1e-9);
        }
    }
}

TEST_CASE("many rows on the same coordinates need no m x m matrix", "[projection]")
{
    // 20,000 half-spaces on the same 3 coordinates (an m x m Gram matrix would be 3.2 GB): the
    // projection of (2, 2, 2) onto y_k <= 1 repeated, and random tangent planes of the unit ball
    // that do not bind. Only the rows are stored.
    std::vector<PolytopeProjection::HalfSpace> hs;
    std::srand(4);
    for (int k = 0; k < 20000; ++k)
    {
        if (k < 3)
        {
            hs.push_back({{{static_cast<std::size_t>(k), -1.0}}, -1.0});
            continue;
        }
        const Eigen::Vector3d u = Eigen::Vector3d::Random().normalized();
        hs.push_back(
            {{{0, -u.x()}, {1, -u.y()}, {2, -u.z()}}, -4.0});  // u^T y <= 4: holds at p and at (1, 1, 1)
    }
    PolytopeProjection projection;
    Eigen::VectorXd y;
    projection.project(Eigen::Vector3d(2, 2, 2), hs, y);
    CHECK(y.isApprox(Eigen::Vector3d(1, 1, 1), 1e-12));
    CHECK(projection.getBlockCount() == 1u);
    CHECK(projection.getStoredEntries() <= 2u * 3u * hs.size());
}

TEST_CASE("the termination condition stops the projection between changes", "[projection]")
{
    Eigen::VectorXd p;
    const auto hs = chains(1, 300, 13, p);
    PolytopeProjection projection;
    unsigned int polls = 0;
    const ompl::base::PlannerTerminationCondition stopAfterOne([&] { return ++polls > 1; });
    Eigen::VectorXd y, lambda;
    projection.project(p, hs, y, &lambda, &stopAfterOne);
    CHECK(polls == 2u);  // polled before every round of changes, stopped at the first true
    CHECK(lambda.minCoeff() >= 0.0);
    // Unstopped, the same program needs more rounds than the one allowed.
    unsigned int rounds = 0;
    const ompl::base::PlannerTerminationCondition never([&] { return ++rounds == 0u; });
    PolytopeProjection unstopped;
    Eigen::VectorXd y2;
    unstopped.project(p, hs, y2, nullptr, &never);
    CHECK(rounds > 2u);
}

namespace
{
    /** min_k a_k^T y - b_k: feasible when >= 0. */
    double smallestSlack(const std::vector<PolytopeProjection::HalfSpace> &hs, const Eigen::VectorXd &y)
    {
        double slack = std::numeric_limits<double>::infinity();
        for (const auto &h : hs)
        {
            double ay = 0.0;
            for (const auto &e : h.a)
                ay += e.value * y[static_cast<Eigen::Index>(e.index)];
            slack = std::min(slack, ay - h.b);
        }
        return slack;
    }

    /** A swarm-like state: spacecraft on a jittered lattice of \a side^3 sites (spacing 1, 3
        coordinates each), a collision row for every pair closer than 2 (the unit direction from j
        to i on i, its negative on j, keeping them R = 0.9 apart: a^T y >= R - distance, 0
        feasible), and the point p that contracts the crowd toward its centre by \a squeeze (the
        step of a swap through the middle). */
    std::vector<PolytopeProjection::HalfSpace> packed(int side, double squeeze, unsigned int seed,
                                                      Eigen::VectorXd &p)
    {
        std::srand(seed);
        std::vector<Eigen::Vector3d> at;
        for (int x = 0; x < side; ++x)
            for (int y = 0; y < side; ++y)
                for (int z = 0; z < side; ++z)
                    at.push_back(Eigen::Vector3d(x, y, z) + 0.05 * Eigen::Vector3d::Random());
        const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5 * (side - 1));
        p.resize(static_cast<Eigen::Index>(3 * at.size()));
        for (std::size_t i = 0; i < at.size(); ++i)
            p.segment<3>(static_cast<Eigen::Index>(3 * i)) =
                squeeze * (centre - at[i]) + 0.1 * Eigen::Vector3d::Random();
        std::vector<PolytopeProjection::HalfSpace> hs;
        for (std::size_t i = 0; i < at.size(); ++i)
            for (std::size_t j = i + 1; j < at.size(); ++j)
            {
                const Eigen::Vector3d d = at[i] - at[j];
                if (d.norm() >= 2.0)
                    continue;
                const Eigen::Vector3d u = d.normalized();
                PolytopeProjection::HalfSpace h;
                for (std::size_t k = 0; k < 3; ++k)
                {
                    h.a.push_back({3 * i + k, u[static_cast<Eigen::Index>(k)]});
                    h.a.push_back({3 * j + k, -u[static_cast<Eigen::Index>(k)]});
                }
                h.b = 0.9 - d.norm();
                hs.push_back(h);
            }
        return hs;
    }
}  // namespace

TEST_CASE(
    "block pivoting gives the projection of one change at a time, on swarm states and random "
    "crowds, cold and warm",
    "[projection]")
{
    // A 5 x 5 x 5 crowd squeezed by 10%, 20% and 40% (about a thousand rows), and
    // random chains, each solved by the crowd path with block pivoting, by the same path without
    // it, and by the textbook method (one constraint per change, dense factors); then a step later
    // (p moved a little), warm-started from the first multipliers as a branch's next step is.
    for (int trial = 0; trial < 6; ++trial)
    {
        Eigen::VectorXd p;
        const auto hs = trial < 3 ? packed(5, 0.1 * (1 << trial), 30 + trial, p)
                                  : chains(2, 300, 40 + static_cast<unsigned int>(trial), p);
        PolytopeProjection pivoting, alone, textbook;
        pivoting.setDenseLimit(16);
        alone.setDenseLimit(16);
        alone.setPivotLimit(0);
        textbook.setDenseLimit(100000);
        Eigen::VectorXd y0, y1, y2, l0, l1, l2;
        textbook.project(p, hs, y0, &l0);
        alone.project(p, hs, y1, &l1);
        pivoting.project(p, hs, y2, &l2);
        CHECK(pivoting.getLargestBlock() > 16u);
        CHECK((y1 - y0).lpNorm<Eigen::Infinity>() < 1e-9);
        CHECK((y2 - y0).lpNorm<Eigen::Infinity>() < 1e-9);
        CHECK(l2.minCoeff() >= 0.0);
        CHECK(smallestSlack(hs, y2) >= -1e-9);
        // The next step: the same rows, p moved by up to 5% of its size.
        const Eigen::VectorXd q = p + 0.05 * p.cwiseAbs().maxCoeff() * Eigen::VectorXd::Random(p.size());
        Eigen::VectorXd z0, z1, z2, m1 = l1, m2 = l2;
        textbook.project(q, hs, z0);
        alone.project(q, hs, z1, &m1);
        pivoting.project(q, hs, z2, &m2);
        CHECK((z1 - z0).lpNorm<Eigen::Infinity>() < 1e-9);
        CHECK((z2 - z0).lpNorm<Eigen::Infinity>() < 1e-9);
    }
}

TEST_CASE("block pivoting needs fewer passive-set solves than one change at a time on a squeezed crowd",
          "[projection]")
{
    // The crowd squeezed by 10%, cold and then warm-started a step later: the active-set loop adds
    // rows in batches that share no spacecraft and releases them one per solve; block pivoting
    // exchanges every row on the wrong side per solve (12 against 5 solves cold when written).
    Eigen::VectorXd p, y1, y2, l1, l2;
    const auto hs = packed(6, 0.1, 30, p);
    PolytopeProjection pivoting, alone;
    pivoting.setDenseLimit(16);
    alone.setDenseLimit(16);
    alone.setPivotLimit(0);
    alone.project(p, hs, y1, &l1);
    pivoting.project(p, hs, y2, &l2);
    CHECK((y1 - y2).lpNorm<Eigen::Infinity>() < 1e-9);
    CHECK(pivoting.getSolveCount() < alone.getSolveCount());
    std::srand(5);
    const Eigen::VectorXd q = p + 0.05 * p.cwiseAbs().maxCoeff() * Eigen::VectorXd::Random(p.size());
    alone.project(q, hs, y1, &l1);
    pivoting.project(q, hs, y2, &l2);
    CHECK((y1 - y2).lpNorm<Eigen::Infinity>() < 1e-9);
    CHECK(pivoting.getSolveCount() < alone.getSolveCount());
}
