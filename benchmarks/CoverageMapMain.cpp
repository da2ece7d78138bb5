// coverage-map: the region of a plane problem (seed section 3.3) that one Connect call of a connector
// reaches from the start or from the goal (seed section 3.3.1, Figs. 3.10-3.13), on a grid of targets,
// as CSV for scripts/write_results.py. The connector is ConnectorRRT's, with the parameters a benchmark
// config would give it (the scenario's planner range/step, then --param). Seeded: the random connector
// draws from ompl::RNG, seeded with --seed, which the CSV records.
// Exit codes: 0 written, 1 runtime failure, 2 bad input.
#include "CoverageMap.h"
#include "support/CommandLine.h"

#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/common/ScenarioError.h"
#include "ompl_formation/planners/PlannerRegistry.h"
#include "ompl_formation/spaces/ProblemFile.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <chrono>
#include <iostream>

namespace ob = ompl::base;
namespace po = boost::program_options;
using namespace ompl_formation;

namespace
{
    /** The program (exit codes above); errors that leave it are mapped by CommandLine::run(). */
    int run(int argc, char **argv)
    {
        std::string scenario, connector = "potential", out;
        std::vector<std::string> paramList;
        unsigned int nx = 141, ny = 0;
        unsigned long seed = 1;
        po::options_description visible("Options");
        visible.add_options()("help,h", "print this help and exit")(
            "connector", po::value(&connector)->default_value(connector), "direct, potential or random")(
            "param", po::value(&paramList)->composing(),
            "NAME=VALUE: a ConnectorRRT parameter (trials, radius, range, step, max_connector_steps, ...); "
            "repeatable")("grid", po::value(&nx)->default_value(nx),
                          "targets along x (>= 2), corners included")("grid-y", po::value(&ny),
                                                                      "targets along y (default: as --grid)")(
            "seed", po::value(&seed)->default_value(seed), "seed of ompl::RNG (>= 1), recorded in the CSV")(
            "out", po::value(&out), "CSV file to write (required)");
        po::variables_map vm;
        const apps::CommandLine line(
            "coverage-map",
            "Usage: coverage-map SCENARIO.yaml --connector direct|potential|random --out MAP.csv\n",
            "SCENARIO.yaml", scenario);
        if (const int code = line.parse(argc, argv, visible, vm); code >= 0)
            return code;
        if (ny == 0)
            ny = nx;
        if (scenario.empty() || out.empty() || nx < 2 || ny < 2 || seed == 0)
            return line.usageError("need SCENARIO.yaml, --out, a grid of at least 2 x 2 and a seed >= 1");
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

        std::map<std::string, std::string> params{{"connector", connector}};
        for (const auto &p : paramList)
        {
            const auto eq = p.find('=');
            if (eq == std::string::npos || eq == 0)
                return line.usageError("--param '" + p + "': expected NAME=VALUE");
            params[p.substr(0, eq)] = p.substr(eq + 1);
        }

        std::unique_ptr<ConstrainedSetup> setup;
        ob::PlannerPtr planner;
        try
        {
            const ProblemFile file = ProblemFile::load(scenario);
            if (file.plane() == nullptr)
                throw ScenarioError(scenario, 0, "kind",
                                    "coverage maps are drawn over a plane workspace: expected 'kind: plane'");
            // Before anything draws a random number, so that the whole map follows from the seed.
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
            setup = file.makeSetup();
            planner = PlannerRegistry::standard().allocate("connectorrrt", setup->getSpaceInformation());
            // The scenario's range and step, then the command line's, as formation-benchmark does.
            auto effective = file.plannerDefaults(planner->params());
            for (const auto &p : params)
                effective[p.first] = p.second;
            planner =
                PlannerRegistry::standard().allocate("connectorrrt", setup->getSpaceInformation(), effective);
            setup->setPlanner(planner);
            setup->setup();
        }
        catch (const ScenarioError &)
        {
            throw;
        }
        catch (const std::exception &e)
        {
            throw std::invalid_argument(scenario + ": " + e.what());  // a connector it cannot set up
        }

        auto &plane = dynamic_cast<PlaneSetup &>(*setup);
        const auto &rrt = dynamic_cast<const ConnectorRRT &>(*planner);
        benchmarks::CoverageMap map(plane, rrt);
        const auto started = std::chrono::steady_clock::now();
        std::size_t lastTenth = 0;
        const auto cells = map.compute(nx, ny,
                                       [&](std::size_t done, std::size_t total)
                                       {
                                           const std::size_t tenth = 10 * done / total;
                                           if (tenth != lastTenth)
                                               std::cerr << "coverage-map: " << 10 * tenth << "% (" << done
                                                         << " of " << total << " targets)\n";
                                           lastTenth = tenth;
                                       });
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        std::string resolved;
        planner->params().getParams(params);
        for (const auto &p : params)
            resolved += (resolved.empty() ? "" : " ") + p.first + "=" + p.second;
        std::string command;
        for (int k = 0; k < argc; ++k)
            command += (k ? " " : "") + std::string(argv[k]);
        AtomicFile file(out);
        benchmarks::CoverageMap::writeCsv(file.stream(), cells,
                                          {{"coverage-map", "one Connect call toward each target"},
                                           {"scenario", scenario},
                                           {"problem", plane.getProblemName()},
                                           {"connector", rrt.getConnector()},
                                           {"parameters", resolved},
                                           {"grid", std::to_string(nx) + "x" + std::to_string(ny)},
                                           {"seed", std::to_string(seed)},
                                           {"seconds", JsonWriter::number(seconds)},
                                           {"command", command}});
        file.commit();
        std::cerr << "coverage-map: wrote " << out << " (" << cells.size() << " targets, " << seconds
                  << " s)\n";
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return apps::CommandLine::run("coverage-map", [&] { return run(argc, argv); });
}
