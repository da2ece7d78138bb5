#ifndef OMPL_FORMATION_APPS_BENCHMARK_BENCHMARK_CONFIG_
#define OMPL_FORMATION_APPS_BENCHMARK_BENCHMARK_CONFIG_

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ompl_formation::apps
{
    /** \brief One planner of a benchmark: an instance of a registry planner with its parameters and
        the problem settings in force for it. */
    struct PlannerInstance
    {
        /** \brief Instance name (the key of its line in [planner]). */
        std::string name;
        /** \brief Registry name of the planner ("connectorrrt", "rrtconnect", ...; lower case). */
        std::string type;
        /** \brief 1 for the first instance declared under its key, 2 for the next, ... */
        int copy{1};
        /** \brief The planner's name in the log if given ("INSTANCE.name = X", as in OMPL.app). */
        std::string logName;
        /** \brief Line declaring the instance. */
        int line{0};
        /** \brief Parameters NAME -> VALUE, set through the planner's ParamSet. */
        std::map<std::string, std::string> params;
        /** \brief Line of each parameter (and of "name"), for errors found when the planner is allocated. */
        std::map<std::string, int> paramLines;
        /** \brief Valid state sampler: uniform (default), gaussian, obstacle_based or max_clearance. */
        std::string sampler{"uniform"};
        /** \brief Optimization objective: length (default) or max_min_clearance. */
        std::string objective{"length"};
        /** \brief The objective's cost threshold, if given (optimizing planners stop below it). */
        std::optional<double> threshold;
    };

    /** \brief A benchmark config in OMPL.app's ini format (see docs/benchmarking.md): '#' starts a
        comment anywhere on a line, ';' at its start; [problem] scenario, name, objective,
        objective.threshold, sampler; [benchmark] time_limit, mem_limit, run_count, output (a
        directory), save_paths, seed; [planner] "KEY=" or "KEY=TYPE" lines (a key given again declares
        another instance), "KEY.PARAM=VALUE" and "KEY.name=NAME" lines for the last instance of KEY,
        and "problem.SETTING=VALUE" lines for the last instance declared. */
    struct BenchmarkConfig
    {
        /** \brief Longest time limit accepted, s (one day): OMPL's timed termination overflows on
            larger ones. */
        static constexpr double maxTimeLimit = 86400.0;

        /** \brief The config file (for messages). */
        std::string file;
        /** \brief Scenario file, resolved against the config file's directory. */
        std::string scenario;
        /** \brief Experiment name; the config file's stem unless [problem] name is given. */
        std::string name;
        /** \brief Time limit per run, s, in (0, maxTimeLimit]. */
        double timeLimit{10.0};
        /** \brief Memory limit per run, MB. */
        double memLimit{4096.0};
        /** \brief Runs of each planner. */
        unsigned int runCount{10};
        /** \brief Directory of the log, resolved against the config file's directory (OMPL.app's
            output; default: the config file's directory). */
        std::string outputDirectory;
        /** \brief Line of [benchmark] output (0 if not given), for errors found when it is created. */
        int outputLine{0};
        /** \brief The log file: outputDirectory / "<name>.log". */
        std::string output;
        /** \brief "none" (default), "all" or "shortest", as in OMPL.app: which solution paths to save
            next to the log (see SolutionPathSaver). */
        std::string savePaths{"none"};
        /** \brief Seed of the first run; run i uses seed + i. */
        unsigned long seed{1};
        /** \brief The planners, in config order. */
        std::vector<PlannerInstance> planners;

        /** \brief Reads \a path. \throws ScenarioError "FILE:LINE: ..." on any unknown section, key,
            planner or malformed value, or if the file cannot be read. */
        static BenchmarkConfig load(const std::string &path);

        /** \brief Parses \a text; \a origin names it in errors and relative scenario and output paths
            are resolved against its directory. \throws ScenarioError */
        static BenchmarkConfig parse(const std::string &text, const std::string &origin);
    };
}  // namespace ompl_formation::apps

#endif
