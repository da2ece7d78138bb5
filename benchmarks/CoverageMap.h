#ifndef OMPL_FORMATION_BENCHMARKS_COVERAGE_MAP_
#define OMPL_FORMATION_BENCHMARKS_COVERAGE_MAP_

#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/planners/LocalConnector.h"
#include "ompl_formation/spaces/PlaneSetup.h"

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace ompl_formation::benchmarks
{
    /** \brief The coverage of one connector (seed section 3.3.1, Figs. 3.10-3.13): over a grid of
        targets spanning a plane problem's workspace, whether one Connect call from the start, and one
        from the goal, reaches each target, and where the branch stops. The connector is the one
        ConnectorRRT builds from its parameters, so a map shows what a planner of the benchmark
        configs does in its first call. */
    class CoverageMap
    {
      public:
        /** \brief What one Connect call toward a target did. */
        struct Reach
        {
            /** \brief Whether the branch ended at the target. */
            bool reached{false};
            /** \brief Where the branch stopped (workspace units; the origin if it made no step). */
            double stopX{0.0}, stopY{0.0};
            /** \brief States the branch appended. */
            std::size_t states{0};
        };

        /** \brief One grid target. */
        struct Cell
        {
            /** \brief Grid indices (0-based, x fastest in output order). */
            unsigned int i{0}, j{0};
            /** \brief The target (workspace units). */
            double x{0.0}, y{0.0};
            /** \brief Whether the target satisfies the constraints; invalid targets are not tried. */
            bool valid{false};
            /** \brief The calls from the start and from the goal. */
            Reach fromStart, fromGoal;
        };

        /** \brief A map of \a setup (set up, with its planner) for the connector of \a planner, a
            ConnectorRRT set up on \a setup's space information (its range and radius resolved). */
        CoverageMap(PlaneSetup &setup, const ConnectorRRT &planner);

        /** \brief Runs every target of an \a nx x \a ny grid (>= 2 each) over the workspace bounds,
            corners included, rows of increasing y; calls \a progress(done, total) after each row. */
        std::vector<Cell> compute(unsigned int nx, unsigned int ny,
                                  const std::function<void(std::size_t, std::size_t)> &progress = {});

        /** \brief Writes \a cells as CSV with a header of "# key: value" comment lines \a about. */
        static void writeCsv(std::ostream &out, const std::vector<Cell> &cells,
                             const std::vector<std::pair<std::string, std::string>> &about);

      private:
        /** \brief One Connect call from \a origin toward \a target. */
        Reach connect(const ompl::base::State *origin, const ompl::base::State *target);

        PlaneSetup &setup_;
        LocalConnectorPtr connector_;
    };
}  // namespace ompl_formation::benchmarks

#endif
