// qp-solver-benchmark: InteriorPointQp on the stage-structured minimum-L1-fuel problem of a 3-D double
// integrator (issue 15), for K = 25 .. 800 stages, to show the time per solve growing linearly in K.
// Per stage k: state x_k = (r, v) (6), thrust u_k (3), epigraph t_k >= |u_k| (3); x_{k+1} = Ad x_k + Bd u_k
// (inputs held over the step), x_0 = 0 and x_K = (D, 0) fixed, |u| <= uMax, and a few half-spaces
// n'r_k <= 1000 that never bind (the "many inactive rows" of the smoother's subproblems). The optimum is
// 2 |D|_1 / ((K-1) dt) (smoothing/SmoothingCost.h, lowerBound), printed next to the solver's.
// A second table solves K = 50 with its rows and columns scaled by random powers of ten, with and
// without the solver's Ruiz equilibration. Not a test: it times. Usage: qp-solver-benchmark [repeats (default
// 20) [refinement steps (default: the solver's)]]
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
        std::printf("\n| spread | equilibration rounds | status | iterations | objective | optimum |\n");
        std::printf("|---|---|---|---|---|---|\n");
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
            {
                InteriorPointQp solver;
                InteriorPointQp::Settings settings;
                settings.equilibrationIterations = rounds;
                solver.setSettings(settings);
                const InteriorPointQp::Solution solution = solver.solve(scaled);
                std::printf("| 1e%.0f | %d | %s | %d | %.8g | %.8g |\n", spread, rounds,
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
            "| K | n | p | m | status | iterations | objective | 2 |D|_1 / ((K-1) dt) | first solve (ms) "
            "| median solve, cached analysis (ms) | median / K (us) |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (int stages : {25, 50, 100, 200, 400, 800})
        {
            // The distance grows with K so that the bang-off-bang pushes stay inside |u| <= uMax = 1.
            const Eigen::Vector3d distance = 0.05 * stages * Eigen::Vector3d(1.0, -2.0, 0.5);
            const InteriorPointQp::Problem problem = fuelProblem(stages, dt, distance, 1.0);
            InteriorPointQp solver;
            InteriorPointQp::Settings settings;
            if (arguments.size() > 1)
                settings.refinementSteps = number(arguments[1], "refinement steps", 0);
            solver.setSettings(settings);
            double start = cpuSeconds();
            InteriorPointQp::Solution solution = solver.solve(problem);
            const double first = cpuSeconds() - start;
            std::vector<double> times;
            for (int r = 0; r < repeats; ++r)
            {
                start = cpuSeconds();
                solution = solver.solve(problem);
                times.push_back(cpuSeconds() - start);
            }
            std::nth_element(times.begin(), times.begin() + repeats / 2, times.end());
            const double median = times[repeats / 2];
            std::printf("| %d | %ld | %ld | %ld | %s | %d | %.6f | %.6f | %.2f | %.2f | %.1f |\n", stages,
                        static_cast<long>(problem.q.size()), static_cast<long>(problem.b.size()),
                        static_cast<long>(problem.h.size()), statusName(solution.status).c_str(),
                        solution.iterations, solution.objective,
                        2.0 * distance.lpNorm<1>() / ((stages - 1) * dt), 1e3 * first, 1e3 * median,
                        1e6 * median / stages);
        }
        scalingTable(dt);
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return apps::CommandLine::run("qp-solver-benchmark", [&] { return run(argc, argv); });
}
