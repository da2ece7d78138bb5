#ifndef OMPL_FORMATION_APPS_BENCHMARK_BENCHMARK_CONFIG_
#define OMPL_FORMATION_APPS_BENCHMARK_BENCHMARK_CONFIG_

#include <map>
#include <string>
#include <vector>

namespace ompl_formation::apps
{
    /** \brief One planner of a benchmark: a named instance of a registry planner with its parameters. */
    struct PlannerInstance
    {
        /** \brief Instance name (the key of its line in [planner]). */
        std::string name;
        /** \brief Registry name of the planner ("connectorrrt", "rrtconnect", ...). */
        std::string type;
        /** \brief Line declaring the instance. */
        int line{0};
        /** \brief Parameters NAME -> VALUE, set through the planner's ParamSet. */
        std::map<std::string, std::string> params;
        /** \brief Line of each parameter, for errors found when the planner is allocated. */
        std::map<std::string, int> paramLines;
    };

    /** \brief A benchmark config in OMPL.app's ini format (see docs/benchmarking.md):
        [problem] scenario, name; [benchmark] time_limit, mem_limit, run_count, output, save_paths, seed;
        [planner] "INSTANCE=" or "INSTANCE=TYPE" lines and "INSTANCE.PARAM=VALUE" lines. */
    struct BenchmarkConfig
    {
        /** \brief The config file (for messages). */
        std::string file;
        /** \brief Scenario file, resolved against the config file's directory. */
        std::string scenario;
        /** \brief Experiment name; the config file's stem unless [problem] name is given. */
        std::string name;
        /** \brief Time limit per run, s. */
        double timeLimit{10.0};
        /** \brief Memory limit per run, MB. */
        double memLimit{4096.0};
        /** \brief Runs of each planner. */
        unsigned int runCount{10};
        /** \brief Log file to write (relative to the working directory); "<name>.log" by default. */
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

        /** \brief Parses \a text; \a origin names it in errors and relative scenario paths are resolved
            against its directory. \throws ScenarioError */
        static BenchmarkConfig parse(const std::string &text, const std::string &origin);
    };
}  // namespace ompl_formation::apps

#endif
