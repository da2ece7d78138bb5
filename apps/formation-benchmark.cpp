// formation-benchmark: runs a benchmark config (OMPL.app's ini format, docs/benchmarking.md) through
// OMPL's Benchmark harness and writes OMPL's log format for ompl_benchmark_statistics / Planner Arena,
// as <output directory>/<name>.log (the config's directory by default, as in OMPL.app; --out DIR).
// Under mpirun or srun the runs are spread over the ranks by index (and so by seed), one log per rank.
// [benchmark] save_paths = all|shortest saves solution paths next to the log (SolutionPathSaver.h).
// Exit codes: 0 campaign complete, 1 runtime failure, 2 bad input, 130 interrupted (finished runs kept
// in "<log>.partial").
#include "benchmark/BenchmarkConfig.h"
#include "benchmark/CampaignBenchmark.h"
#include "benchmark/CampaignRanks.h"
#include "benchmark/SolutionPathSaver.h"
#include "ompl_formation/common/AtomicFile.h"
#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/common/ScenarioError.h"
#include "ompl_formation/planners/CountingStateSampler.h"
#include "ompl_formation/planners/PlannerRegistry.h"
#include "ompl_formation/spaces/ProblemFile.h"
#include "support/CommandLine.h"
#include "support/ProgressLog.h"

#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>

#include <unistd.h>
#include <iostream>
#include <optional>
#include <sstream>

namespace ob = ompl::base;
namespace ot = ompl::tools;
namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace ompl_formation;

namespace
{
    volatile std::sig_atomic_t interrupted = 0;

    void onSignal(int sig)
    {
        // Stop after the current run; a second signal kills at once (default action).
        interrupted = 1;
        std::signal(sig, SIG_DFL);
    }

    struct Options
    {
        std::string config, out;
        bool quiet{false};
    };

    /** Parses the command line; returns an exit code to stop with, or -1 to go on. */
    int parse(int argc, char **argv, Options &o)
    {
        po::options_description visible("Options");
        auto add = visible.add_options();
        add("help,h", "print this help and exit");
        add("out", po::value(&o.out), "directory for the log (default: the config's output path as given)");
        add("quiet,q", "print only errors");
        po::variables_map vm;
        const apps::CommandLine line("formation-benchmark",
                                     "Usage: formation-benchmark CONFIG.cfg [options]\n"
                                     "       mpirun -np K formation-benchmark CONFIG.cfg [options]\n",
                                     "CONFIG.cfg", o.config);
        if (const int code = line.parse(argc, argv, visible, vm); code >= 0)
            return code;
        o.quiet = vm.count("quiet") != 0;
        return -1;
    }

    /** Checks each parameter alone so that an error names its line. \throws ScenarioError */
    void checkParams(const apps::BenchmarkConfig &config, const apps::PlannerInstance &instance,
                     const ob::SpaceInformationPtr &si)
    {
        for (const auto &p : instance.params)
            try
            {
                PlannerRegistry::standard().allocate(instance.type, si, {p});
            }
            catch (const ompl::Exception &e)
            {
                throw ScenarioError(config.file, instance.paramLines.at(p.first),
                                    "planner." + instance.name + "." + p.first, e.what());
            }
    }

    /** The planner's name in the log: "INSTANCE.name" if given, else OMPL's name, with "_INSTANCE" when
        the instance is not named after its planner and "_2", "_3", ... for a key declared again. */
    std::string logName(const apps::PlannerInstance &instance, const ob::PlannerPtr &planner)
    {
        if (!instance.logName.empty())
            return instance.logName;
        std::string name = planner->getName();
        if (PlannerRegistry::standard().resolve(instance.name) != instance.type)
            name += "_" + instance.name;
        if (instance.copy > 1)
            name += "_" + std::to_string(instance.copy);
        return name;
    }

    /** Makes sure the log can be written where it goes, before any run. \throws ScenarioError */
    void checkOutput(const apps::BenchmarkConfig &config, const std::string &logPath)
    {
        const auto fail = [&](const std::string &what)
        { throw ScenarioError(config.file, config.outputLine, "benchmark.output", what); };
        const fs::path log(logPath);
        const fs::path dir = log.has_parent_path() ? log.parent_path() : fs::path(".");
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec || !fs::is_directory(dir))
            fail("cannot create the log's directory '" + dir.string() + "'" +
                 (ec ? ": " + ec.message() : ""));
        if (fs::is_directory(log))
            fail("the log '" + logPath + "' is an existing directory");
        // A probe file, so that an unwritable directory fails now rather than after the campaign.
        const fs::path probe = dir / (".formation-benchmark-probe." + std::to_string(::getpid()));
        {
            std::ofstream out(probe);
            if (!(out << "probe\n") || !(out.flush()))
                fail("cannot write in the log's directory '" + dir.string() + "'");
        }
        fs::remove(probe, ec);
    }

    /** The problem settings of \a instance on \a setup: its valid state sampler and objective. */
    void applySettings(const apps::PlannerInstance &instance, ConstrainedSetup &setup,
                       const ob::OptimizationObjectivePtr &defaultObjective)
    {
        const auto &si = setup.getSpaceInformation();
        if (instance.sampler == "gaussian")
            si->setValidStateSamplerAllocator([](const ob::SpaceInformation *s)
                                              { return std::make_shared<ob::GaussianValidStateSampler>(s); });
        else if (instance.sampler == "obstacle_based")
            si->setValidStateSamplerAllocator(
                [](const ob::SpaceInformation *s)
                { return std::make_shared<ob::ObstacleBasedValidStateSampler>(s); });
        else if (instance.sampler == "max_clearance")
            si->setValidStateSamplerAllocator(
                [](const ob::SpaceInformation *s)
                { return std::make_shared<ob::MaximizeClearanceValidStateSampler>(s); });
        else
            si->clearValidStateSamplerAllocator();
        ob::OptimizationObjectivePtr objective = defaultObjective;
        if (instance.objective == "max_min_clearance")
            objective = std::make_shared<ob::MaximizeMinClearanceObjective>(si);
        else if (instance.threshold)
            objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
        if (objective && instance.threshold)
            objective->setCostThreshold(ob::Cost(*instance.threshold));
        setup.getProblemDefinition()->setOptimizationObjective(objective);
    }

    /** Writes all finished runs to \a path whole (temp file, then rename). */
    void checkpoint(apps::CampaignBenchmark &campaign, const std::string &path, unsigned long seed)
    {
        AtomicFile file(path);
        campaign.save(file.stream(), static_cast<std::uint_fast32_t>(seed));
        file.commit();
    }
    /** The program (exit codes above); errors that leave it are mapped by CommandLine::run(). */
    int run(int argc, char **argv)
    {
        apps::CampaignRanks ranks(argc, argv);
        Options o;
        if (const int code = parse(argc, argv, o); code >= 0)
            return code;
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const std::string who = ranks.size() > 1 ? "rank " + std::to_string(ranks.rank()) + "/" +
                                                       std::to_string(ranks.size()) + ": "
                                                 : "";
        apps::ProgressLog log(o.quiet || (ranks.rank() != 0 && ranks.size() > 1));

        apps::BenchmarkConfig config;
        std::optional<ProblemFile> file;
        std::unique_ptr<ConstrainedSetup> setup;
        int numSpacecraft = 0;
        std::vector<std::map<std::string, std::string>> params;
        try
        {
            config = apps::BenchmarkConfig::load(o.config);
            file = ProblemFile::load(config.scenario);
            setup = file->makeSetup();
            numSpacecraft = file->formation() ? static_cast<int>(file->formation()->spacecraft.size()) : 0;
            std::map<std::string, int> names;
            for (const auto &instance : config.planners)
            {
                checkParams(config, instance, setup->getSpaceInformation());
                const auto probe =
                    PlannerRegistry::standard().allocate(instance.type, setup->getSpaceInformation());
                // Runs are kept per log name: two instances under one name would be merged.
                const std::string name = logName(instance, probe);
                if (const auto [it, fresh] = names.emplace(name, instance.line); !fresh)
                    throw ScenarioError(config.file, instance.line, "planner." + instance.name,
                                        "a second planner named '" + name +
                                            "' in the log (the first on line " + std::to_string(it->second) +
                                            "); give it another with '" + instance.name + ".name = NAME'");
                // The scenario's range and step fill in what the config leaves out, as in formation-plan.
                auto effective = instance.params;
                const auto defaults = file->plannerDefaults(probe->params());
                effective.insert(defaults.begin(), defaults.end());
                params.push_back(std::move(effective));
                // The log's setup description names a planner of the config, not SimpleSetup's default.
                if (!setup->getPlanner())
                    setup->setPlanner(probe);
            }
            setup->setup();
        }
        catch (const ScenarioError &)
        {
            throw;
        }
        catch (const std::exception &e)
        {
            throw std::invalid_argument(o.config + ": " + e.what());  // a planner the config cannot set up
        }

        std::string logPath = config.output;
        if (!o.out.empty())
            logPath = (fs::path(o.out) / fs::path(config.output).filename()).string();
        logPath = ranks.logFor(logPath);
        const std::string partial = logPath + ".partial";
        checkOutput(config, logPath);

        // Path files are named after this rank's log: "<stem>[.rankR].<planner>...path".
        apps::SolutionPathSaver paths(config.savePaths, fs::path(logPath).replace_extension("").string());

        apps::CampaignBenchmark campaign(*setup, config.name);
        campaign.addExperimentParameter("num_spacecraft", "INTEGER", std::to_string(numSpacecraft));
        campaign.addExperimentParameter("num_constraints", "INTEGER",
                                        std::to_string(setup->getModel()->numConstraints()));
        campaign.addExperimentParameter("num_dimensions", "INTEGER",
                                        std::to_string(setup->getStateSpace()->getDimension()));
        campaign.addExperimentParameter("num_ranks", "INTEGER", std::to_string(ranks.size()));
        // Planner parameters live in the planner configurations only, as OMPL's Benchmark writes them:
        // experiment columns that differ between configs break Planner Arena's plots of merged logs.
        const ob::OptimizationObjectivePtr defaultObjective =
            setup->getProblemDefinition()->getOptimizationObjective();
        // Without problem settings the space information is left exactly as set up.
        const bool customSettings =
            std::any_of(config.planners.begin(), config.planners.end(),
                        [](const apps::PlannerInstance &p)
                        { return p.sampler != "uniform" || p.objective != "length" || p.threshold; });

        // Stock RRT-family planners publish no iteration count; their samples tell it.
        const CountingStateSampler::Counts samples = CountingStateSampler::install(*setup);
        unsigned long runSeed = 0;
        const apps::PlannerInstance *current = nullptr;
        campaign.setPreRunEvent([&](const ob::PlannerPtr &) { samples.reset(); });
        campaign.setPostRunEvent(
            [&](const ob::PlannerPtr &, ot::Benchmark::RunProperties &properties)
            {
                properties["seed INTEGER"] = std::to_string(runSeed);
                properties["rank INTEGER"] = std::to_string(ranks.rank());
                if (properties.count("iterations INTEGER") == 0)
                    if (const auto iterations = CountingStateSampler::iterationsOf(current->type, samples))
                        properties["iterations INTEGER"] = std::to_string(*iterations);
            });

        std::signal(SIGINT, onSignal);
        std::signal(SIGTERM, onSignal);
        const ot::Benchmark::Request request(config.timeLimit, config.memLimit, 1, 0.05, false, false, false);
        unsigned int mine = 0;
        for (unsigned int i = 0; i < config.runCount; ++i)
            mine += ranks.owns(i) ? 1 : 0;
        const std::size_t total = static_cast<std::size_t>(mine) * config.planners.size();
        log(who + "benchmark '" + config.name + "' on " + setup->getProblemName() + ": " +
            std::to_string(config.planners.size()) + " planners x " + std::to_string(mine) + " of " +
            std::to_string(config.runCount) + " runs, time limit " + JsonWriter::number(config.timeLimit) +
            " s -> " + logPath);
        for (unsigned int i = 0; i < config.runCount && interrupted == 0; ++i)
        {
            if (!ranks.owns(i))
                continue;
            runSeed = config.seed + i;
            for (std::size_t k = 0; k < config.planners.size() && interrupted == 0; ++k)
            {
                current = &config.planners[k];
                // Reseeding after generators exist is what we want here (every run from its own seed);
                // silence OMPL's error about it.
                ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
                ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(runSeed));
                ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
                if (customSettings)
                    applySettings(*current, *setup, defaultObjective);
                const auto planner = PlannerRegistry::standard().allocate(
                    current->type, setup->getSpaceInformation(), params[k]);
                planner->setName(logName(*current, planner));
                const auto &outcome = campaign.runOnce(planner, request);
                // The problem definition still holds this run's solution until the next run clears it.
                const std::string pathFile = paths.save(planner, runSeed);
                checkpoint(campaign, partial, config.seed);
                std::ostringstream s;
                s << who << "run " << campaign.numRuns() << "/" << total << " " << planner->getName()
                  << " seed " << runSeed << ": "
                  << (outcome.at("solved BOOLEAN") != "1" ? "not solved"
                      : outcome.count("approximate solution BOOLEAN") != 0 &&
                              outcome.at("approximate solution BOOLEAN") == "1"
                          ? "approximate solution"
                          : "solved")
                  << " in " << outcome.at("time REAL") << " s";
                if (const auto it = outcome.find("iterations INTEGER"); it != outcome.end())
                    s << ", " << it->second << " iterations";
                if (!pathFile.empty())
                    s << ", path -> " << pathFile;
                log(s.str());
            }
        }
        if (interrupted != 0)
        {
            std::cerr << "formation-benchmark: " << who << "interrupted after " << campaign.numRuns()
                      << " of " << total << " runs; finished runs are in "
                      << (campaign.numRuns() > 0 ? partial : "(none)") << "\n";
            return 130;
        }
        if (campaign.numRuns() == 0)
            checkpoint(campaign, partial, config.seed);
        fs::rename(partial, logPath);
        log(who + "wrote " + logPath + " (" + std::to_string(campaign.numRuns()) + " runs" +
            (config.savePaths == "none" ? std::string()
                                        : ", " + std::to_string(paths.written()) + " path files written") +
            ")");
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    return apps::CommandLine::run("formation-benchmark", [&] { return run(argc, argv); });
}
