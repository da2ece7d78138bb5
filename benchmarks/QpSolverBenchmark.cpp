// qp-solver-benchmark: InteriorPointQp on the stage-structured minimum-L1-fuel problem of a 3-D double
// integrator (issue 15), for K = 25 .. 800 stages, to show the time per solve growing linearly in K.
// Per stage k: state x_k = (r, v) (6), thrust u_k (3), epigraph t_k >= |u_k| (3); x_{k+1} = Ad x_k + Bd u_k
// (inputs held over the step), x_0 = 0 and x_K = (D, 0) fixed, |u| <= uMax, and a few half-spaces
// n'r_k <= 1000 that never bind (the "many inactive rows" of the smoother's subproblems). The optimum is
// 2 |D|_1 / ((K-1) dt) (smoothing/SmoothingCost.h, lowerBound), printed next to the solver's. Each K is
// solved side by side by the two KKT solvers (Settings::kktSolver SparseLdlt and StageRecursion), their
// timed solves alternating.
// A second table solves K = 50 with its rows and columns scaled by random powers of ten, with and
// without the solver's Ruiz equilibration, by both KKT solvers. Not a test: it times. Usage:
// qp-solver-benchmark [repeats (default 20) [refinement steps (default: the solver's)]]
#include "ompl_formation/smoothing/InteriorPointQp.h"
#include "support/CommandLine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using namespace ompl_formation;

namespace
{
    constexpr int stateSize = 6, inputSize = 3, stageSize = stateSize + 2 * inputSize, halfSpaces = 4;

    InteriorPointQp::Problem fuelProblem(int stages, double dt, const Eigen::Vector3d &distance, double uMax)
    {
        Eigen::MatrixXd ad = Eigen::MatrixXd::Identity(stateSize, stateSize);
        ad.topRightCorner(3, 3) = dt * Eigen::Matrix3d::Identity();
        Eigen::MatrixXd bd(stateSize, inputSize);
        bd << 0.5 * dt * dt * Eigen::Matrix3d::Identity(), dt * Eigen::Matrix3d::Identity();
        const int n = stageSize * stages + stateSize;
        std::vector<Eigen::Triplet<double>> a, g;
        std::vector<double> b, h;
        auto state = [](int k) { return stageSize * k; };
        auto input = [](int k) { return stageSize * k + stateSize; };
        auto bound = [](int k) { return stageSize * k + stateSize + inputSize; };
        for (int i = 0; i < stateSize; ++i)  // x_0 = 0, x_K = (D, 0)
        {
            a.emplace_back(static_cast<int>(b.size()), state(0) + i, 1.0);
            b.push_back(0.0);
            a.emplace_back(static_cast<int>(b.size()), state(stages) + i, 1.0);
            b.push_back(i < 3 ? distance[i] : 0.0);
        }
        for (int k = 0; k < stages; ++k)
        {
            for (int i = 0; i < stateSize; ++i)  // x_{k+1} - Ad x_k - Bd u_k = 0
            {
                const int row = static_cast<int>(b.size());
                a.emplace_back(row, state(k + 1) + i, 1.0);
                for (int j = 0; j < stateSize; ++j)
                    if (ad(i, j) != 0.0)
                        a.emplace_back(row, state(k) + j, -ad(i, j));
                for (int j = 0; j < inputSize; ++j)
                    if (bd(i, j) != 0.0)
                        a.emplace_back(row, input(k) + j, -bd(i, j));
                b.push_back(0.0);
            }
            for (int i = 0; i < inputSize; ++i)  // +-u - t <= 0, +-u <= uMax
                for (double sign : {1.0, -1.0})
                {
                    g.emplace_back(static_cast<int>(h.size()), input(k) + i, sign);
                    g.emplace_back(static_cast<int>(h.size()), bound(k) + i, -1.0);
                    h.push_back(0.0);
                    g.emplace_back(static_cast<int>(h.size()), input(k) + i, sign);
                    h.push_back(uMax);
                }
            for (int j = 0; j < halfSpaces; ++j)
            {
                const double angle = 2.0 * M_PI * (j + 0.5) / halfSpaces;
                const int row = static_cast<int>(h.size());
                g.emplace_back(row, state(k) + 0, std::cos(angle));
                g.emplace_back(row, state(k) + 1, std::sin(angle));
                g.emplace_back(row, state(k) + 2, 0.3);
                h.push_back(1000.0);
            }
        }
        InteriorPointQp::Problem problem;
        problem.q = Eigen::VectorXd::Zero(n);
        for (int k = 0; k < stages; ++k)
            problem.q.segment(bound(k), inputSize).setConstant(dt);
        problem.A.resize(static_cast<Eigen::Index>(b.size()), n);
        problem.A.setFromTriplets(a.begin(), a.end());
        problem.b = Eigen::Map<const Eigen::VectorXd>(b.data(), static_cast<Eigen::Index>(b.size()));
        problem.G.resize(static_cast<Eigen::Index>(h.size()), n);
        problem.G.setFromTriplets(g.begin(), g.end());
        problem.h = Eigen::Map<const Eigen::VectorXd>(h.data(), static_cast<Eigen::Index>(h.size()));
        problem.stages.resize(n);
        for (int j = 0; j < n; ++j)
            problem.stages[j] = j / stageSize;
        return problem;
    }

    /** This process's CPU time, s: on a machine shared with other builds the wall clock mostly measures
        the others. */
    double cpuSeconds()
    {
        timespec now{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
        return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
    }
    /** \a text as an integer >= \a lo, the positional argument \a what. \throws std::invalid_argument */
    int number(const std::string &text, const std::string &what, int lo)
    {
        std::size_t end = 0;
        int value = lo - 1;
        try
        {
            value = std::stoi(text, &end);
        }
        catch (const std::logic_error &)  // not a number, or out of range
        {
        }
        if (end != text.size() || value < lo)
            throw std::invalid_argument(what + " expects an integer >= " + std::to_string(lo) + ", got '" +
                                        text + "'");
        return value;
    }

    /** The second table: K = 50 under random row and column scalings, without and with equilibration. */
    void scalingTable(double dt)
    {
        // Rows and columns scaled by 10^U(-spread, spread): x = diag(c) x', rows of A and G times r.
        std::printf(
            "\n| spread | equilibration rounds | KKT solver | status | iterations | objective | optimum |\n");
        std::printf("|---|---|---|---|---|---|---|\n");
        std::mt19937 random(3);
        std::uniform_real_distribution<double> exponent(-1.0, 1.0);
        const int stages = 50;
        const Eigen::Vector3d distance = 0.05 * stages * Eigen::Vector3d(1.0, -2.0, 0.5);
        const InteriorPointQp::Problem base = fuelProblem(stages, dt, distance, 1.0);
        for (double spread : {0.0, 1.0, 2.0, 3.0})
        {
            auto powers = [&](Eigen::Index size)
            {
                Eigen::VectorXd v(size);
                for (Eigen::Index i = 0; i < size; ++i)
                    v[i] = std::pow(10.0, spread * exponent(random));
                return v;
            };
            const Eigen::VectorXd cols = powers(base.q.size()), rowsA = powers(base.b.size()),
                                  rowsG = powers(base.h.size());
            InteriorPointQp::Problem scaled = base;
            scaled.q = cols.cwiseProduct(base.q);
            scaled.A = rowsA.asDiagonal() * base.A * cols.asDiagonal();
            scaled.b = rowsA.cwiseProduct(base.b);
            scaled.G = rowsG.asDiagonal() * base.G * cols.asDiagonal();
            scaled.h = rowsG.cwiseProduct(base.h);
            for (int rounds : {0, 10})
                for (const auto kind :
                     {InteriorPointQp::KktSolver::SparseLdlt, InteriorPointQp::KktSolver::StageRecursion})
                {
                    InteriorPointQp solver;
                    InteriorPointQp::Settings settings;
                    settings.equilibrationIterations = rounds;
                    settings.kktSolver = kind;
                    solver.setSettings(settings);
                    const InteriorPointQp::Solution solution = solver.solve(scaled);
                    std::printf(
                        "| 1e%.0f | %d | %s | %s | %d | %.8g | %.8g |\n", spread, rounds,
                        kind == InteriorPointQp::KktSolver::SparseLdlt ? "sparse LDL'" : "stage recursion",
                        statusName(solution.status).c_str(), solution.iterations, solution.objective,
                        2.0 * distance.lpNorm<1>() / ((stages - 1) * dt));
                }
        }
    }

    /** The tables (usage above); errors that leave it are mapped by CommandLine::run(). */
    int run(int argc, char **argv)
    {
        std::vector<std::string> arguments;
        boost::program_options::options_description visible("Options");
        visible.add_options()("help,h", "print this help and exit");
        boost::program_options::variables_map vm;
        const apps::CommandLine line("qp-solver-benchmark",
                                     "Usage: qp-solver-benchmark [REPEATS (default 20) [REFINEMENT_STEPS "
                                     "(default: the solver's)]]\n",
                                     "REPEATS", arguments, 0);
        if (const int code = line.parse(argc, argv, visible, vm); code >= 0)
            return code;
        if (arguments.size() > 2)
            return line.usageError("expected at most two arguments, got " + std::to_string(arguments.size()));
        const int repeats = arguments.empty() ? 20 : number(arguments[0], "repeats", 1);
        const double dt = 1.0;
        std::printf(
            "| K | n | p | m | 2 |D|_1 / ((K-1) dt) | KKT solver | status | iterations | objective | first "
            "solve "
            "(ms) | median solve, cached analysis (ms) | median / K (us) | sparse median / this median |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        const InteriorPointQp::KktSolver kinds[] = {InteriorPointQp::KktSolver::SparseLdlt,
                                                    InteriorPointQp::KktSolver::StageRecursion};
        const char *names[] = {"sparse LDL'", "stage recursion"};
        for (int stages : {25, 50, 100, 200, 400, 800})
        {
            // The distance grows with K so that the bang-off-bang pushes stay inside |u| <= uMax = 1.
            const Eigen::Vector3d distance = 0.05 * stages * Eigen::Vector3d(1.0, -2.0, 0.5);
            const InteriorPointQp::Problem problem = fuelProblem(stages, dt, distance, 1.0);
            InteriorPointQp solvers[2];
            InteriorPointQp::Solution solutions[2];
            double first[2];
            std::vector<double> times[2];
            for (int s = 0; s < 2; ++s)
            {
                InteriorPointQp::Settings settings;
                if (arguments.size() > 1)
                    settings.refinementSteps = number(arguments[1], "refinement steps", 0);
                settings.kktSolver = kinds[s];
                solvers[s].setSettings(settings);
                const double start = cpuSeconds();
                solutions[s] = solvers[s].solve(problem);
                first[s] = cpuSeconds() - start;
            }
            for (int r = 0; r < repeats; ++r)
                for (int s = 0; s < 2; ++s)
                {
                    const double start = cpuSeconds();
                    solutions[s] = solvers[s].solve(problem);
                    times[s].push_back(cpuSeconds() - start);
                }
            double medians[2];
            for (int s = 0; s < 2; ++s)
            {
                std::nth_element(times[s].begin(), times[s].begin() + repeats / 2, times[s].end());
                medians[s] = times[s][repeats / 2];
            }
            for (int s = 0; s < 2; ++s)
                std::printf(
                    "| %d | %ld | %ld | %ld | %.6f | %s | %s | %d | %.6f | %.2f | %.3f | %.1f | %.2f |\n",
                    stages, static_cast<long>(problem.q.size()), static_cast<long>(problem.b.size()),
                    static_cast<long>(problem.h.size()), 2.0 * distance.lpNorm<1>() / ((stages - 1) * dt),
                    names[s], statusName(solutions[s].status).c_str(), solutions[s].iterations,
                    solutions[s].objective, 1e3 * first[s], 1e3 * medians[s], 1e6 * medians[s] / stages,
                    medians[0] / medians[s]);
        }
        scalingTable(dt);
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return apps::CommandLine::run("qp-solver-benchmark", [&] { return run(argc, argv); });
}
