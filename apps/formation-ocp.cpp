// formation-ocp FILE [--out DIR] [--starts N] [--seed S] [--verbose]: solves a multi-phase optimal
// control problem file (seed chapter 4 and appendix A; schema in docs/ocp.md) and writes the trajectory
// per phase (CSV), trajectory.json and summary.json into DIR (default out/ocp/NAME). --starts and
// --seed override the file's solver.multi_start.
//
// Exit codes: 0 solved, 1 not solved (results are still written, with "solved": false) or the
// results cannot be written, 2 bad command line or problem file (nothing written).
#include "ompl_formation/ocp/MinimumTimeBound.h"
#include "ompl_formation/ocp/OcpResultWriter.h"
#include "ompl_formation/ocp/OcpScenarioLoader.h"
#include "ompl_formation/ocp/OcpSolver.h"

#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

namespace
{
    int usage(const char *program)
    {
        std::cerr << "usage: " << program << " FILE [--out DIR] [--starts N] [--seed S] [--verbose]\n"
                  << "  FILE        problem file (YAML, e.g. scenarios/ocp/sensor.yaml)\n"
                  << "  --out DIR   result directory (default out/ocp/<name>)\n"
                  << "  --starts N  multi-start: N >= 1 solves, start 0 from the file's guess, the others\n"
                  << "              from seeded perturbations of it (default: the file's, else 1)\n"
                  << "  --seed S    seed of the perturbations, integer >= 0 (default: the file's, else 1)\n"
                  << "  --verbose   Ipopt's iteration log\n";
        return 2;
    }

    // A whole-string decimal integer in [lo, hi], or false.
    bool parseInteger(const std::string &text, long long lo, long long hi, long long &value)
    {
        if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])))
            return false;
        errno = 0;
        char *end = nullptr;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (errno != 0 || *end != '\0' || v < lo || v > hi)
            return false;
        value = v;
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    using namespace ompl_formation::ocp;
    std::string file, out;
    bool verbose = false;
    long long starts = -1, seed = -1;  // -1: the file's
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg == "--out" && i + 1 < argc)
            out = argv[++i];
        else if ((arg == "--starts" || arg == "--seed") && i + 1 < argc)
        {
            const std::string value = argv[++i];
            const bool isStarts = arg == "--starts";
            if (!parseInteger(value, isStarts ? 1 : 0, isStarts ? 100000 : LLONG_MAX,
                              isStarts ? starts : seed))
            {
                std::cerr << argv[0] << ": " << arg << " expects an integer >= " << (isStarts ? 1 : 0)
                          << ", got '" << value << "'\n";
                return usage(argv[0]);
            }
        }
        else if (arg == "--verbose")
            verbose = true;
        else if (arg == "-h" || arg == "--help")
        {
            usage(argv[0]);
            return 0;
        }
        else if (!arg.empty() && arg[0] != '-' && file.empty())
            file = arg;
        else
        {
            std::cerr << argv[0] << ": unexpected argument '" << arg << "'\n";
            return usage(argv[0]);
        }
    }
    if (file.empty())
        return usage(argv[0]);

    OcpScenario scenario;
    try
    {
        scenario = OcpScenarioLoader::load(file);
    }
    catch (const ompl_formation::ScenarioError &e)
    {
        std::cerr << "formation-ocp: " << e.what() << "\n";
        return 2;
    }
    if (out.empty())
        out = "out/ocp/" + scenario.name;
    // Overrides go into the scenario so that summary.json records what was run.
    if (starts > 0)
        scenario.solver.multiStart.starts = static_cast<int>(starts);
    if (seed >= 0)
        scenario.solver.multiStart.seed = static_cast<std::uint64_t>(seed);

    std::size_t nodes = 0;
    for (const auto &phase : scenario.problem.phases())
        nodes += static_cast<std::size_t>(phase.nodes());
    std::cout << "formation-ocp: " << scenario.name << " (" << scenario.seedReference
              << "): " << scenario.problem.phases().size() << " phases, " << nodes << " nodes\n";

    OcpSolver::Options options = scenario.solver;
    if (verbose)
        options.printLevel = 5;
    OcpSolver solver(options);
    solver.setProgress([](const std::string &line) { std::cout << "  " << line << std::endl; });
    OcpSolver::Result result;
    try
    {
        result = solver.solve(scenario.problem);
    }
    catch (const std::exception &e)
    {
        std::cerr << "formation-ocp: solve failed: " << e.what() << "\n";
        return 1;
    }

    char line[256];
    std::snprintf(line, sizeof line, "%s: cost %.4f in %.3f s, %d iterations, max violation %.2e",
                  result.solved ? "solved" : "NOT solved", result.cost, result.seconds, result.iterations,
                  result.maxViolation);
    std::cout << line << "\n  phase durations:";
    for (const auto &traj : result.trajectories)
        std::cout << " " << traj.duration();
    std::cout << "\n";
    const MinimumTimeBound bound(scenario);
    if (bound.applicable())
    {
        std::snprintf(line, sizeof line,
                      "  cost lower bound %.4f (heading-free, docs/ocp.md); phases >=", bound.cost());
        std::cout << line;
        for (const double d : bound.phaseDurations())
            std::cout << " " << d;
        std::cout << " s\n";
    }
    else
        std::cout << "  no cost lower bound: " << bound.reason() << "\n";
    for (const auto &seedResult : scenario.seedResults)
        std::cout << "  seed " << seedResult.software << ": cost " << seedResult.cost << " in "
                  << seedResult.seconds << " s\n";

    try
    {
        for (const std::string &path : OcpResultWriter::write(scenario, result, out))
            std::cout << "  wrote " << path << "\n";
    }
    catch (const std::exception &e)
    {
        std::cerr << "formation-ocp: " << e.what() << "\n";
        return 1;
    }
    return result.solved ? 0 : 1;
}
