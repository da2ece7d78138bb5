#ifndef OMPL_FORMATION_APPS_BENCHMARK_SOLUTION_PATH_SAVER_
#define OMPL_FORMATION_APPS_BENCHMARK_SOLUTION_PATH_SAVER_

#include <ompl/base/Planner.h>

#include <cstddef>
#include <map>
#include <string>

namespace ompl_formation::apps
{
    /** \brief OMPL.app's [benchmark] save_paths: "none" saves nothing; "all" saves the solution of
        every run that has one, approximate ones included, to "<prefix>.<planner>.seed<S>.path";
        "shortest" keeps, per planner, the shortest exact solution so far in "<prefix>.<planner>.
        shortest.path" (rewritten whole when a shorter one comes). Files are in OMPL's
        PathGeometric::printAsMatrix format (one state per line), which the OMPL.app GUI plays back. */
    class SolutionPathSaver
    {
      public:
        /** \brief A saver in mode \a mode ("none", "all" or "shortest"; \throws std::invalid_argument
            otherwise) writing files named after \a prefix (the log's path without its extension). */
        SolutionPathSaver(const std::string &mode, std::string prefix);

        /** \brief Saves the solution of the run \a planner just finished with \a seed, as the mode
            says; \returns the file written, or "" if none. \throws std::runtime_error if it cannot. */
        std::string save(const ompl::base::PlannerPtr &planner, unsigned long seed);

        /** \brief Files written so far (a "shortest" file rewritten counts once per write). */
        std::size_t written() const { return written_; }

      private:
        enum class Mode
        {
            none,
            all,
            shortest
        };
        Mode mode_{Mode::none};
        std::string prefix_;
        /** \brief Length of each planner's shortest exact solution saved so far. */
        std::map<std::string, double> shortest_;
        std::size_t written_{0};
    };
}  // namespace ompl_formation::apps

#endif
