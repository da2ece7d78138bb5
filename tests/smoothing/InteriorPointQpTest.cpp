// InteriorPointQp (issue 15): QPs and LPs whose optimum is known in closed form or by hand, KKT residuals
// of a random stage-structured QP, certificates of infeasibility and unboundedness, bad dimensions.
#include "ompl_formation/smoothing/InteriorPointQp.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

using namespace ompl_formation;
using Status = InteriorPointQp::Status;
using Triplets = std::vector<Eigen::Triplet<double>>;

namespace
{
    Eigen::SparseMatrix<double> sparse(int rows, int cols, const Triplets &entries)
    {
        Eigen::SparseMatrix<double> matrix(rows, cols);
        matrix.setFromTriplets(entries.begin(), entries.end());
        return matrix;
    }

    Eigen::SparseMatrix<double> identity(int n)
    {
        Eigen::SparseMatrix<double> matrix(n, n);
        matrix.setIdentity();
        return matrix;
    }

    Eigen::VectorXd vector(std::initializer_list<double> values)
    {
        Eigen::VectorXd v(values.size());
        int i = 0;
        for (double value : values)
            v[i++] = value;
        return v;
    }

    /** A solver to 1e-10: the default tolerance 1e-8 bounds s'z relative to 1 + |objective|, looser than
        the 1e-7 absolute checks below when the objective is large. */
    InteriorPointQp tightSolver()
    {
        InteriorPointQp solver;
        InteriorPointQp::Settings settings;
        settings.tolerance = 1e-10;
        solver.setSettings(settings);
        return solver;
    }

    /** The KKT conditions of \a problem at \a solution, checked from scratch (not from the solver's
        own residuals): stationarity, primal feasibility, z >= 0, complementarity z_i (h - Gx)_i. */
    void requireKkt(const InteriorPointQp::Problem &problem, const InteriorPointQp::Solution &solution,
                    double tolerance)
    {
        const Eigen::VectorXd &x = solution.x;
        Eigen::VectorXd stationarity = problem.q;
        if (problem.P.rows() > 0)
            stationarity += problem.P * x;
        if (problem.A.rows() > 0)
            stationarity += problem.A.transpose() * solution.y;
        if (problem.G.rows() > 0)
            stationarity += problem.G.transpose() * solution.z;
        CHECK(stationarity.lpNorm<Eigen::Infinity>() < tolerance);
        if (problem.A.rows() > 0)
            CHECK((problem.A * x - problem.b).lpNorm<Eigen::Infinity>() < tolerance);
        if (problem.G.rows() > 0)
        {
            const Eigen::VectorXd slack = problem.h - problem.G * x;
            CHECK(slack.minCoeff() > -tolerance);
            CHECK(solution.z.minCoeff() >= 0.0);
            CHECK(slack.cwiseProduct(solution.z).lpNorm<Eigen::Infinity>() < tolerance);
        }
    }

    /** Rest-to-rest 3-D double integrator under held inputs, K steps of dt: per step k = 0..K-1 the
        variables r_k, v_k (k = 0..K), u_k and t_k >= |u_k| (epigraph rows u - t <= 0, -u - t <= 0),
        r_{k+1} = r_k + dt v_k + dt^2 / 2 u_k, v_{k+1} = v_k + dt u_k, r_0 = 0, v_0 = v_K = 0, r_K = D,
        |u| <= uMax, cost dt sum t; plus \a halfSpaces inactive rows n'r_k <= 1000 per step. Layout:
        stage k holds [r_k, v_k, u_k, t_k] (12 entries), then r_K, v_K. */
    InteriorPointQp::Problem doubleIntegrator(int steps, double dt, const Eigen::Vector3d &distance,
                                              double uMax, int halfSpaces)
    {
        const int stage = 12, n = stage * steps + 6;
        Triplets a, g;
        std::vector<double> b, h;
        auto r = [&](int k, int i) { return stage * k + i; };
        auto v = [&](int k, int i) { return stage * k + 3 + i; };
        auto u = [&](int k, int i) { return stage * k + 6 + i; };
        auto t = [&](int k, int i) { return stage * k + 9 + i; };
        auto equality = [&](const std::vector<std::pair<int, double>> &terms, double rhs)
        {
            for (const auto &[column, value] : terms)
                a.emplace_back(static_cast<int>(b.size()), column, value);
            b.push_back(rhs);
        };
        auto inequality = [&](const std::vector<std::pair<int, double>> &terms, double rhs)
        {
            for (const auto &[column, value] : terms)
                g.emplace_back(static_cast<int>(h.size()), column, value);
            h.push_back(rhs);
        };
        for (int i = 0; i < 3; ++i)
        {
            equality({{r(0, i), 1.0}}, 0.0);
            equality({{v(0, i), 1.0}}, 0.0);
        }
        for (int k = 0; k < steps; ++k)
        {
            for (int i = 0; i < 3; ++i)
            {
                equality({{r(k + 1, i), 1.0}, {r(k, i), -1.0}, {v(k, i), -dt}, {u(k, i), -0.5 * dt * dt}},
                         0.0);
                equality({{v(k + 1, i), 1.0}, {v(k, i), -1.0}, {u(k, i), -dt}}, 0.0);
                inequality({{u(k, i), 1.0}, {t(k, i), -1.0}}, 0.0);
                inequality({{u(k, i), -1.0}, {t(k, i), -1.0}}, 0.0);
                inequality({{u(k, i), 1.0}}, uMax);
                inequality({{u(k, i), -1.0}}, uMax);
            }
            for (int j = 0; j < halfSpaces; ++j)
            {
                const double angle = 2.0 * M_PI * j / halfSpaces;
                inequality({{r(k, 0), std::cos(angle)}, {r(k, 1), std::sin(angle)}, {r(k, 2), 0.5}}, 1000.0);
            }
        }
        for (int i = 0; i < 3; ++i)
        {
            equality({{r(steps, i), 1.0}}, distance[i]);
            equality({{v(steps, i), 1.0}}, 0.0);
        }
        InteriorPointQp::Problem problem;
        problem.q = Eigen::VectorXd::Zero(n);
        for (int k = 0; k < steps; ++k)
            for (int i = 0; i < 3; ++i)
                problem.q[t(k, i)] = dt;
        problem.A = sparse(static_cast<int>(b.size()), n, a);
        problem.b = Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
        problem.G = sparse(static_cast<int>(h.size()), n, g);
        problem.h = Eigen::Map<const Eigen::VectorXd>(h.data(), static_cast<Eigen::Index>(h.size()));
        return problem;
    }
}  // namespace

TEST_CASE("InteriorPointQp projects a point on a box", "[smoothing][qp]")
{
    // min 1/2 |x - c|^2 s.t. l <= x <= u: x = clamp(c, l, u); the multiplier of an active upper bound is
    // c - u, of an active lower bound l - c (stationarity x - c + z_upper - z_lower = 0).
    const Eigen::VectorXd c = vector({2.0, -3.0, 0.5, 7.0}), l = vector({-1.0, -1.0, -1.0, 0.0}),
                          u = vector({1.0, 1.0, 1.0, 5.0});
    InteriorPointQp::Problem problem;
    problem.P = identity(4);
    problem.q = -c;
    Triplets g;
    for (int i = 0; i < 4; ++i)
        g.emplace_back(i, i, 1.0), g.emplace_back(4 + i, i, -1.0);
    problem.G = sparse(8, 4, g);
    problem.h.resize(8);
    problem.h << u, -l;
    InteriorPointQp solver = tightSolver();
    const InteriorPointQp::Solution solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    const Eigen::VectorXd expected = vector({1.0, -1.0, 0.5, 5.0});
    CHECK((solution.x - expected).lpNorm<Eigen::Infinity>() < 1e-7);
    CHECK(solution.z[0] == Approx(1.0).margin(1e-7));  // 2 - 1
    CHECK(solution.z[3] == Approx(2.0).margin(1e-7));  // 7 - 5
    CHECK(solution.z[5] == Approx(2.0).margin(1e-7));  // -1 - (-3)
    CHECK(solution.z[2] == Approx(0.0).margin(1e-7));
    // 1/2 |x - c|^2 - 1/2 |c|^2 = 4.5 - 31.125.
    CHECK(solution.objective == Approx(-26.625).margin(1e-7));
    requireKkt(problem, solution, 1e-7);
}

TEST_CASE("InteriorPointQp projects a point on a half-space", "[smoothing][qp]")
{
    // min 1/2 |x - c|^2 s.t. a'x <= beta with a'c = 15 > beta = 1: x = c - (a'c - beta) / |a|^2 a,
    // z = 14 / 9; a point already inside stays (z = 0).
    const Eigen::VectorXd a = vector({1.0, 2.0, 2.0}), c = vector({3.0, 3.0, 3.0});
    InteriorPointQp::Problem problem;
    problem.P = identity(3);
    problem.q = -c;
    problem.G = sparse(1, 3, {{0, 0, 1.0}, {0, 1, 2.0}, {0, 2, 2.0}});
    problem.h = vector({1.0});
    InteriorPointQp solver = tightSolver();
    InteriorPointQp::Solution solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    CHECK((solution.x - (c - 14.0 / 9.0 * a)).lpNorm<Eigen::Infinity>() < 1e-7);
    CHECK(solution.z[0] == Approx(14.0 / 9.0).margin(1e-7));

    problem.h[0] = 20.0;  // same pattern: the cached analysis is reused
    solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    CHECK((solution.x - c).lpNorm<Eigen::Infinity>() < 1e-7);
    CHECK(solution.z[0] == Approx(0.0).margin(1e-7));

    // Another pattern (a second row x1 <= 0) on the same object, then copies and moves of it.
    problem.G = sparse(2, 3, {{0, 0, 1.0}, {0, 1, 2.0}, {0, 2, 2.0}, {1, 0, 1.0}});
    problem.h = vector({20.0, 0.0});
    InteriorPointQp copy(solver);
    for (InteriorPointQp *each : {&solver, &copy})
    {
        solution = each->solve(problem);
        REQUIRE(solution.status == Status::Solved);
        CHECK((solution.x - vector({0.0, 3.0, 3.0})).lpNorm<Eigen::Infinity>() < 1e-7);
        CHECK(solution.z[1] == Approx(3.0).margin(1e-7));
    }
    InteriorPointQp moved(std::move(copy));
    CHECK(moved.solve(problem).status == Status::Solved);
    CHECK(moved.getSettings().tolerance == 1e-10);
}

TEST_CASE("InteriorPointQp solves equality-constrained least squares (m = 0)", "[smoothing][qp]")
{
    // min 1/2 sum w_i (x_i - c_i)^2 s.t. sum x_i = 1: the normal equations w_i (x_i - c_i) + y = 0 give
    // x_i = c_i - y / w_i, y = (sum c - 1) / sum (1 / w) = (10 - 1) / (1 + 1/2 + 1/4 + 1/8) = 4.8.
    const Eigen::VectorXd w = vector({1.0, 2.0, 4.0, 8.0}), c = vector({1.0, 2.0, 3.0, 4.0});
    InteriorPointQp::Problem problem;
    problem.P = identity(4);
    for (int i = 0; i < 4; ++i)
        problem.P.coeffRef(i, i) = w[i];
    problem.q = -w.cwiseProduct(c);
    problem.A = sparse(1, 4, {{0, 0, 1.0}, {0, 1, 1.0}, {0, 2, 1.0}, {0, 3, 1.0}});
    problem.b = vector({1.0});
    InteriorPointQp solver;
    const InteriorPointQp::Solution solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    const double y = 9.0 / 1.875;
    CHECK(solution.y[0] == Approx(y).margin(1e-8));
    for (int i = 0; i < 4; ++i)
        CHECK(solution.x[i] == Approx(c[i] - y / w[i]).margin(1e-8));
    CHECK(solution.iterations <= 1);  // the start already solves the linear KKT system
    CHECK(solution.z.size() == 0);
}

TEST_CASE("InteriorPointQp finds an LP vertex with redundant rows", "[smoothing][qp]")
{
    // max 3 x1 + 5 x2 s.t. x1 <= 4, 2 x2 <= 12, 3 x1 + 2 x2 <= 18, x >= 0: the vertex (2, 6) of value 36,
    // shadow prices (0, 3/2, 1) (the last two rows active: 3 = 3 z3, 5 = 2 z2 + 2 z3). The row
    // x1 <= 4 appears twice and x1 + x2 <= 100 never binds.
    InteriorPointQp::Problem problem;
    problem.q = vector({-3.0, -5.0});
    problem.G = sparse(7, 2,
                       {{0, 0, 1.0},
                        {1, 1, 2.0},
                        {2, 0, 3.0},
                        {2, 1, 2.0},
                        {3, 0, -1.0},
                        {4, 1, -1.0},
                        {5, 0, 1.0},
                        {6, 0, 1.0},
                        {6, 1, 1.0}});
    problem.h = vector({4.0, 12.0, 18.0, 0.0, 0.0, 4.0, 100.0});
    InteriorPointQp solver = tightSolver();
    const InteriorPointQp::Solution solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    CHECK(solution.x[0] == Approx(2.0).margin(1e-7));
    CHECK(solution.x[1] == Approx(6.0).margin(1e-7));
    CHECK(solution.objective == Approx(-36.0).margin(1e-7));
    CHECK(solution.z[1] == Approx(1.5).margin(1e-7));
    CHECK(solution.z[2] == Approx(1.0).margin(1e-7));
    CHECK(solution.z[0] + solution.z[5] == Approx(0.0).margin(1e-7));
    requireKkt(problem, solution, 1e-7);
}

TEST_CASE("InteriorPointQp fits the median in L1 through epigraph variables", "[smoothing][qp]")
{
    // min_x sum_i |x - c_i| as min sum t_i s.t. x - t_i <= c_i, -x - t_i <= -c_i (x free): the median
    // 7 of c = (1, 2, 7, 9, 20), value 6 + 5 + 0 + 2 + 13 = 26.
    const std::vector<double> c{1.0, 2.0, 7.0, 9.0, 20.0};
    const int count = static_cast<int>(c.size());
    InteriorPointQp::Problem problem;
    problem.q = Eigen::VectorXd::Ones(count + 1);
    problem.q[0] = 0.0;
    Triplets g;
    problem.h.resize(2 * count);
    for (int i = 0; i < count; ++i)
    {
        g.emplace_back(2 * i, 0, 1.0), g.emplace_back(2 * i, 1 + i, -1.0);
        g.emplace_back(2 * i + 1, 0, -1.0), g.emplace_back(2 * i + 1, 1 + i, -1.0);
        problem.h[2 * i] = c[i];
        problem.h[2 * i + 1] = -c[i];
    }
    problem.G = sparse(2 * count, count + 1, g);
    InteriorPointQp solver = tightSolver();
    const InteriorPointQp::Solution solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    CHECK(solution.x[0] == Approx(7.0).margin(1e-6));
    CHECK(solution.objective == Approx(26.0).margin(1e-7));
    requireKkt(problem, solution, 1e-7);
}

TEST_CASE("InteriorPointQp meets the KKT conditions on a random stage-structured QP", "[smoothing][qp]")
{
    // K stages of 8 variables: x_{k+1} = M_k x_k + N_k (random couplings on the first 4 entries),
    // 10 random rows per stage made feasible at a random point with random slack (some zero: active at
    // that point), P block diagonal L L' with some stages rank-deficient.
    std::mt19937 random(15);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const int stages = 30, width = 8, rowsPerStage = 10, n = stages * width;
    Eigen::VectorXd point(n);
    for (int i = 0; i < n; ++i)
        point[i] = normal(random);
    Triplets p, a, g;
    std::vector<double> b, h;
    for (int k = 0; k < stages; ++k)
    {
        const int rank = k % 3 == 0 ? 3 : width;
        Eigen::MatrixXd l(width, rank);
        for (int i = 0; i < width; ++i)
            for (int j = 0; j < rank; ++j)
                l(i, j) = normal(random);
        const Eigen::MatrixXd block = l * l.transpose();
        for (int i = 0; i < width; ++i)
            for (int j = 0; j < width; ++j)
                p.emplace_back(k * width + i, k * width + j, block(i, j));
        for (int row = 0; row < rowsPerStage; ++row)
        {
            const int span = k + 1 < stages ? 2 * width : width;
            double value = 0.0;
            for (int j = 0; j < span; ++j)
                if (uniform(random) < 0.4)
                {
                    const double entry = normal(random);
                    g.emplace_back(static_cast<int>(h.size()), k * width + j, entry);
                    value += entry * point[k * width + j];
                }
            h.push_back(value + (uniform(random) < 0.3 ? 0.0 : uniform(random)));
        }
        if (k + 1 < stages)
            for (int i = 0; i < 4; ++i)
            {
                double value = point[(k + 1) * width + i];
                a.emplace_back(static_cast<int>(b.size()), (k + 1) * width + i, 1.0);
                for (int j = 0; j < width; ++j)
                {
                    const double entry = 0.5 * normal(random);
                    a.emplace_back(static_cast<int>(b.size()), k * width + j, -entry);
                    value -= entry * point[k * width + j];
                }
                b.push_back(value);
            }
    }
    InteriorPointQp::Problem problem;
    problem.P = sparse(n, n, p);
    problem.q.resize(n);
    for (int i = 0; i < n; ++i)
        problem.q[i] = normal(random);
    problem.A = sparse(static_cast<int>(b.size()), n, a);
    problem.b = Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
    problem.G = sparse(static_cast<int>(h.size()), n, g);
    problem.h = Eigen::Map<const Eigen::VectorXd>(h.data(), static_cast<Eigen::Index>(h.size()));
    InteriorPointQp solver = tightSolver();
    const InteriorPointQp::Solution solution = solver.solve(problem);
    INFO("status " << statusName(solution.status) << " after " << solution.iterations << " iterations");
    REQUIRE(solution.status == Status::Solved);
    requireKkt(problem, solution, 1e-7);
    CHECK(solution.iterations < 40);
}

TEST_CASE("InteriorPointQp attains the L1 fuel bound of a rest-to-rest double integrator", "[smoothing][qp]")
{
    // Per axis v_K = dt sum u_k = 0 and D = dt sum_{k=1..K-1} v_k (v_0 = 0, the dt^2/2 terms cancel), and
    // |v_k| <= dt/2 sum |u|, so dt sum |u| >= 2 max |v| >= 2 |D| / ((K-1) dt), with equality only for
    // v_1 = ... = v_{K-1}: u_0 = -u_{K-1} = D / ((K-1) dt^2), nothing in between (smoothing/SmoothingCost.h
    // lowerBound). D = (3, 4, 12), K = 20, dt = 0.5: cost 2 * 19 / (19 * 0.5) = 4, push 12 / 4.75 on z.
    const Eigen::Vector3d distance(3.0, 4.0, 12.0);
    const int steps = 20;
    const double dt = 0.5;
    InteriorPointQp::Problem problem = doubleIntegrator(steps, dt, distance, 10.0, 4);
    InteriorPointQp solver = tightSolver();
    InteriorPointQp::Solution solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    CHECK(solution.objective == Approx(4.0).margin(1e-6));
    for (int i = 0; i < 3; ++i)
    {
        const double push = distance[i] / ((steps - 1) * dt * dt);
        CHECK(solution.x[6 + i] == Approx(push).margin(1e-5));
        CHECK(solution.x[12 * (steps - 1) + 6 + i] == Approx(-push).margin(1e-5));
        CHECK(solution.x[12 * (steps / 2) + 6 + i] == Approx(0.0).margin(1e-5));
    }
    requireKkt(problem, solution, 1e-7);

    // The same structure again with another distance (the cached analysis): 2 * 6 / 9.5.
    problem = doubleIntegrator(steps, dt, Eigen::Vector3d(-1.0, 0.0, 5.0), 10.0, 4);
    solution = solver.solve(problem);
    REQUIRE(solution.status == Status::Solved);
    CHECK(solution.objective == Approx(12.0 / 9.5).margin(1e-6));
}

TEST_CASE("InteriorPointQp's stage recursion solves as its sparse LDL' does", "[smoothing][qp]")
{
    // The fuel bound above (K = 20, D = (3, 4, 12), dt = 0.5: cost 4) with its stage map (stage k holds
    // r_k, v_k, u_k, t_k; stage K holds r_K, v_K), by both linear solvers on one object and on fresh ones.
    InteriorPointQp::Problem problem = doubleIntegrator(20, 0.5, Eigen::Vector3d(3.0, 4.0, 12.0), 10.0, 4);
    problem.stages.resize(problem.q.size());
    for (Eigen::Index j = 0; j < problem.q.size(); ++j)
        problem.stages[j] = static_cast<int>(j / 12);
    std::vector<InteriorPointQp::Solution> solutions;
    InteriorPointQp shared = tightSolver();
    for (const auto kind :
         {InteriorPointQp::KktSolver::SparseLdlt, InteriorPointQp::KktSolver::StageRecursion,
          InteriorPointQp::KktSolver::Automatic, InteriorPointQp::KktSolver::SparseLdlt})
    {
        InteriorPointQp::Settings settings = shared.getSettings();
        settings.kktSolver = kind;
        shared.setSettings(settings);
        solutions.push_back(shared.solve(problem));
        InteriorPointQp fresh;
        fresh.setSettings(settings);
        solutions.push_back(fresh.solve(problem));
    }
    for (const InteriorPointQp::Solution &solution : solutions)
    {
        REQUIRE(solution.status == Status::Solved);
        CHECK(solution.objective == Approx(4.0).margin(1e-6));
        CHECK((solution.x - solutions[0].x).lpNorm<Eigen::Infinity>() < 1e-5);
        requireKkt(problem, solution, 1e-7);
    }

    // A QP in closed form: the projection on a box, one variable a stage (x = clamp(c, l, u)).
    InteriorPointQp::Problem box;
    box.P = identity(3);
    box.q = -vector({2.0, -3.0, 0.5});
    box.G = sparse(6, 3, {{0, 0, 1.0}, {1, 1, 1.0}, {2, 2, 1.0}, {3, 0, -1.0}, {4, 1, -1.0}, {5, 2, -1.0}});
    box.h = vector({1.0, 1.0, 1.0, 1.0, 1.0, 1.0});
    box.stages = {0, 1, 2};
    InteriorPointQp staged = tightSolver();
    const InteriorPointQp::Solution projection = staged.solve(box);
    REQUIRE(projection.status == Status::Solved);
    CHECK((projection.x - vector({1.0, -1.0, 0.5})).lpNorm<Eigen::Infinity>() < 1e-7);
    CHECK(projection.z[0] == Approx(1.0).margin(1e-7));  // 2 - 1
    CHECK(projection.z[4] == Approx(2.0).margin(1e-7));  // -1 - (-3)
}

TEST_CASE("InteriorPointQp rejects a stage map it cannot use", "[smoothing][qp]")
{
    InteriorPointQp solver;
    InteriorPointQp::Settings settings;
    settings.kktSolver = InteriorPointQp::KktSolver::Automatic;  // the stage recursion with a map
    solver.setSettings(settings);
    InteriorPointQp::Problem problem;
    problem.P = identity(3);
    problem.q = vector({1.0, 2.0, 3.0});
    problem.A = sparse(1, 3, {{0, 0, 1.0}, {0, 2, 1.0}});
    problem.b = vector({1.0});
    problem.stages = {0, 1};
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("Problem.stages"));
    problem.stages = {0, -1, 1};
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains(">= 0"));
    problem.stages = {0, 1, 2};  // the row of A spans stages 0 and 2
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("two consecutive stages"));
    problem.stages = {0, 1, 1};
    CHECK(solver.solve(problem).status == Status::Solved);
    problem.stages.clear();
    settings.kktSolver = InteriorPointQp::KktSolver::StageRecursion;
    solver.setSettings(settings);
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("needs Problem.stages"));
    settings.kktSolver = InteriorPointQp::KktSolver::SparseLdlt;
    solver.setSettings(settings);
    problem.stages = {0, 1, 2};  // ignored by the sparse LDL'
    CHECK(solver.solve(problem).status == Status::Solved);
}

TEST_CASE("InteriorPointQp certifies primal infeasibility", "[smoothing][qp]")
{
    InteriorPointQp solver;
    SECTION("contradicting bounds on a QP: x <= -1, -x <= -1")
    {
        InteriorPointQp::Problem problem;
        problem.P = identity(1);
        problem.q = vector({0.0});
        problem.G = sparse(2, 1, {{0, 0, 1.0}, {1, 0, -1.0}});
        problem.h = vector({-1.0, -1.0});
        CHECK(solver.solve(problem).status == Status::PrimalInfeasible);
    }
    SECTION("an equality out of reach of the bounds: x1 + x2 = 3, x1 <= 1, x2 <= 1")
    {
        InteriorPointQp::Problem problem;
        problem.q = vector({1.0, 1.0});
        problem.A = sparse(1, 2, {{0, 0, 1.0}, {0, 1, 1.0}});
        problem.b = vector({3.0});
        problem.G = sparse(2, 2, {{0, 0, 1.0}, {1, 1, 1.0}});
        problem.h = vector({1.0, 1.0});
        const InteriorPointQp::Solution solution = solver.solve(problem);
        CHECK(solution.status == Status::PrimalInfeasible);
        // The certificate itself: A'y + G'z ~ 0 with b'y + h'z < 0 (Farkas).
        const double value = 3.0 * solution.y[0] + solution.z.sum();
        CHECK(value < 0.0);
        CHECK(std::abs(solution.y[0] + solution.z[0]) < 1e-6 * std::abs(value));
    }
}

TEST_CASE("InteriorPointQp certifies unboundedness", "[smoothing][qp]")
{
    InteriorPointQp solver;
    SECTION("an LP: min -x1 - x2 s.t. x1 - x2 <= 1, x >= 0 (ray (1, 1))")
    {
        InteriorPointQp::Problem problem;
        problem.q = vector({-1.0, -1.0});
        problem.G = sparse(3, 2, {{0, 0, 1.0}, {0, 1, -1.0}, {1, 0, -1.0}, {2, 1, -1.0}});
        problem.h = vector({1.0, 0.0, 0.0});
        CHECK(solver.solve(problem).status == Status::DualInfeasible);
    }
    SECTION("a QP flat along its ray: min 1/2 x1^2 - x2 s.t. x2 >= 0")
    {
        InteriorPointQp::Problem problem;
        problem.P = sparse(2, 2, {{0, 0, 1.0}});
        problem.q = vector({0.0, -1.0});
        problem.G = sparse(1, 2, {{0, 1, -1.0}});
        problem.h = vector({0.0});
        CHECK(solver.solve(problem).status == Status::DualInfeasible);
    }
}

TEST_CASE("InteriorPointQp rejects inconsistent dimensions", "[smoothing][qp]")
{
    InteriorPointQp solver;
    InteriorPointQp::Problem problem;
    problem.P = identity(3);
    problem.q = vector({1.0, 2.0});
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("Problem.P"));
    problem.P = identity(2);
    problem.A = sparse(1, 3, {{0, 0, 1.0}});
    problem.b = vector({1.0});
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("Problem.A"));
    problem.A = sparse(1, 2, {{0, 0, 1.0}});
    problem.G = sparse(2, 2, {{0, 0, 1.0}});
    problem.h = vector({1.0});
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("Problem.G"));
    problem.G = sparse(1, 2, {{0, 0, 1.0}});
    problem.P = sparse(2, 2, {{0, 1, 1.0}});
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("symmetric"));
    problem.P = identity(2);
    problem.q[0] = std::nan("");
    CHECK_THROWS_WITH(solver.solve(problem), Catch::Contains("Problem.q"));
    problem.q = Eigen::VectorXd();
    problem.P.resize(0, 0);
    CHECK_THROWS_AS(solver.solve(problem), std::invalid_argument);

    InteriorPointQp::Settings settings;
    settings.stepFraction = 1.0;
    CHECK_THROWS_AS(solver.setSettings(settings), std::invalid_argument);
    settings = InteriorPointQp::Settings();
    settings.tolerance = 0.0;
    CHECK_THROWS_AS(solver.setSettings(settings), std::invalid_argument);
}

TEST_CASE("InteriorPointQp stops at the iteration limit and names its statuses", "[smoothing][qp]")
{
    InteriorPointQp solver;
    InteriorPointQp::Settings settings;
    settings.maxIterations = 2;
    solver.setSettings(settings);
    const InteriorPointQp::Solution solution =
        solver.solve(doubleIntegrator(10, 0.5, {1.0, 2.0, 3.0}, 10.0, 0));
    CHECK(solution.status == Status::IterationLimit);
    CHECK(solution.iterations == 2);
    CHECK(statusName(Status::Solved) == "solved");
    CHECK(statusName(Status::IterationLimit) == "iteration_limit");
    CHECK(statusName(Status::PrimalInfeasible) == "primal_infeasible");
    CHECK(statusName(Status::DualInfeasible) == "dual_infeasible");
    CHECK(statusName(Status::NumericalFailure) == "numerical_failure");
}
