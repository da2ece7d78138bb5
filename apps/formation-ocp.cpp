// formation-ocp FILE [--out DIR] [--starts N] [--seed S] [--verbose] [--help]: solves a multi-phase optimal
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

#include "CommandLine.h"

#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

namespace
{
    namespace po = boost::program_options;

    struct Options
    {
        std::string file, out;
        bool verbose{false};
        long long starts{-1}, seed{-1};  // -1: the file's
    };

    /** Parses the command line into \a o: -1 to go on, else the exit code (0 after --help, 2 on errors). */
    int parse(int argc, char **argv, Options &o)
    {
        po::options_description visible("Options");
        visible.add_options()("help,h", "print this help")("out", po::value(&o.out),
                                                           "result directory (default out/ocp/<name>)")(
            "starts", po::value(&o.starts),
            "multi-start: N >= 1 solves, start 0 from the file's guess, the others from seeded perturbations "
            "of it (default: the file's, else 1)")(
            "seed", po::value(&o.seed),
            "seed of the perturbations, integer >= 0 (default: the file's, else 1)")("verbose",
                                                                                     "Ipopt's iteration log");
        po::variables_map vm;
        const ompl_formation::apps::CommandLine line("formation-ocp",
                                                     "Usage: formation-ocp FILE [options]\n  FILE  problem "
                                                     "file (YAML, e.g. scenarios/ocp/sensor.yaml)\n",
                                                     "FILE", o.file);
        if (const int code = line.parse(argc, argv, visible, vm); code >= 0)
            return code;
        if (vm.count("starts") && (o.starts < 1 || o.starts > 100000))
        {
            std::cerr << "formation-ocp: --starts expects an integer in 1..100000, got " << o.starts << "\n";
            return 2;
        }
        if (vm.count("seed") && o.seed < 0)
        {
            std::cerr << "formation-ocp: --seed expects an integer >= 0, got " << o.seed << "\n";
            return 2;
        }
        o.verbose = vm.count("verbose") != 0;
        return -1;
    }

    /** The program: exit code 0 solved, 1 not solved or not written, 2 bad command line or file. */
    int run(int argc, char **argv)
    {
        using namespace ompl_formation::ocp;
        Options o;
        if (const int code = parse(argc, argv, o); code >= 0)
            return code;
        const std::string &file = o.file;
        std::string out = o.out;
        const long long starts = o.starts, seed = o.seed;
        const bool verbose = o.verbose;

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
}  // namespace

int main(int argc, char **argv)
{
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception &e)
    {
        std::cerr << "formation-ocp: " << e.what() << "\n";
        return 1;
    }
}
