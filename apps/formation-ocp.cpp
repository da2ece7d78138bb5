// formation-ocp FILE [--out DIR] [--starts N] [--seed S] [--verbose] [--help]: solves a multi-phase optimal
// control problem file (seed chapter 4 and appendix A; schema in docs/ocp.md) and writes the trajectory
// per phase (CSV), trajectory.json and summary.json into DIR (default out/ocp/NAME). --starts and
// --seed override the file's solver.multi_start.
//
// DIR is formation-plan's kind of result directory (OutputDirectory): locked and proved writable
// before solving, so that a second run on it fails at once; the run's files are staged and appear
// together, replacing the previous run's (summary.json lists them).
//
// Exit codes: 0 solved, 1 not solved (results are still written, with "solved": false) or the
// results cannot be written, 2 bad command line, problem file or result directory (nothing written).
#include "ompl_formation/ocp/MinimumTimeBound.h"
#include "ompl_formation/ocp/OcpResultWriter.h"
#include "ompl_formation/ocp/OcpScenarioLoader.h"
#include "ompl_formation/ocp/OcpSolver.h"

#include "support/CommandLine.h"
#include "support/OutputDirectory.h"

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>
#include <stdexcept>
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
            return line.usageError("--starts expects an integer in 1..100000, got " +
                                   std::to_string(o.starts));
        if (vm.count("seed") && o.seed < 0)
            return line.usageError("--seed expects an integer >= 0, got " + std::to_string(o.seed));
        o.verbose = vm.count("verbose") != 0;
        return -1;
    }

    /** Whether \a name is a file a run writes (OcpResultWriter): an earlier run's that this one does not
        write are removed. */
    bool isResult(const std::string &name)
    {
        static const std::regex phase("phase_[0-9]+\\.csv");
        return name == "trajectory.json" || name == "summary.json" || std::regex_match(name, phase);
    }

    /** The program (exit codes above); errors that leave it are mapped by CommandLine::run(). */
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

        OcpScenario scenario = OcpScenarioLoader::load(file);
        if (out.empty())
            out = "out/ocp/" + scenario.name;
        // Locked and proved writable before solving; the run's files are staged and appear together.
        std::optional<ompl_formation::apps::OutputDirectory> directory;
        try
        {
            directory.emplace(out, "formation-ocp", isResult, "summary.json");
        }
        catch (const std::runtime_error &e)
        {
            throw std::invalid_argument(e.what());  // an unusable --out: bad input, before any work
        }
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

        const std::vector<std::string> staged =
            OcpResultWriter::write(scenario, result, directory->staging());
        directory->commit();
        for (const std::string &path : staged)
            std::cout << "  wrote "
                      << (std::filesystem::path(out) / std::filesystem::path(path).filename()).string()
                      << "\n";
        return result.solved ? 0 : 1;
    }
}  // namespace

int main(int argc, char **argv)
{
    return ompl_formation::apps::CommandLine::run("formation-ocp", [&] { return run(argc, argv); });
}
