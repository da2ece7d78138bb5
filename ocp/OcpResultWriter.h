#ifndef OMPL_FORMATION_OCP_OCP_RESULT_WRITER_
#define OMPL_FORMATION_OCP_OCP_RESULT_WRITER_

#include "ompl_formation/ocp/OcpScenario.h"
#include "ompl_formation/ocp/OcpSolver.h"

#include <string>
#include <vector>

namespace ompl_formation
{
    namespace ocp
    {
        /** \brief Writes a solve's results into a directory: phase_K.csv (collocation points of phase
            K, 1-based), trajectory.json (all phases, a fine resampling between nodes, the guess and
            the geometry, for scripts/plot_ocp.py) and summary.json (problem, solved, cost,
            solve_time_s, iterations, phase_durations, max_constraint_violation, cost_lower_bound
            (MinimumTimeBound), multi_start (seed, starts, each start's outcome, the kept one),
            per-round details and files, the names of the files written, summary.json last).

            Every file is written under a temporary name and renamed once complete, summary.json
            last, so a directory never holds a partial file that looks whole. */
        class OcpResultWriter
        {
          public:
            /** \brief Writes \a result of \a scenario into \a directory (created if missing); returns
                the paths written, in the order of summary.json's "files". Throws std::runtime_error if a file
               cannot be written. */
            static std::vector<std::string> write(const OcpScenario &scenario,
                                                  const OcpSolver::Result &result,
                                                  const std::string &directory);
        };
    }  // namespace ocp
}  // namespace ompl_formation

#endif
