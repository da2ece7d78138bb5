#ifndef OMPL_FORMATION_OCP_OCP_SCENARIO_
#define OMPL_FORMATION_OCP_OCP_SCENARIO_

#include "ompl_formation/ocp/MultiPhaseProblem.h"
#include "ompl_formation/ocp/OcpSolver.h"

#include <limits>
#include <string>
#include <vector>

namespace ompl_formation
{
    namespace ocp
    {
        /** \brief A problem file of scenarios/ocp/ once loaded (schema in docs/ocp.md): the
            multi-phase problem, the solver settings, the geometry for plots and the seed's numbers. */
        struct OcpScenario
        {
            /** \brief A result the seed reports for this problem (Tables 4.1-4.2, appendix A). */
            struct SeedResult
            {
                /** \brief "DIDO" or "NTG". */
                std::string software;
                /** \brief Cost (s for minimum time). */
                double cost;
                /** \brief Computation time (s, 1.4 GHz Pentium M). */
                double seconds;
                /** \brief Cost function calls. */
                int calls;
            };

            /** \brief A disc: obstacle (stay out, Eq. A.10) or sensing area (stay in, Eq. 4.52). */
            struct Circle
            {
                /** \brief Centre (L). */
                Eigen::Vector2d centre;
                /** \brief Radius (L). */
                double radius;
                /** \brief "obstacle" or "sensor". */
                std::string role;
                /** \brief Phase it applies to (0-based), -1 for all. */
                int phase;
            };

            /** \brief A convex area a phase must stay in (Eq. 4.59). */
            struct Polygon
            {
                /** \brief Vertices in order (L). */
                std::vector<Eigen::Vector2d> vertices;
                /** \brief Phase (0-based). */
                int phase;
                /** \brief Running-cost weight of that phase. */
                double weight;
            };

            /** \brief Short id (the file's stem). */
            std::string name;
            /** \brief One or two sentences. */
            std::string description;
            /** \brief Where in the seed, e.g. "section 4.6, Table 4.1". */
            std::string seedReference;
            /** \brief Path it was loaded from. */
            std::string file;
            /** \brief The seed's results. */
            std::vector<SeedResult> seedResults;
            /** \brief The problem. */
            MultiPhaseProblem problem;
            /** \brief The vehicle's speed bound V_max (L/s, Eq. 4.41; infinity when the file sets none). */
            double speedMax{std::numeric_limits<double>::infinity()};
            /** \brief Solver settings (defaults unless the file has a solver section). */
            OcpSolver::Options solver;
            /** \brief Discs for plots. */
            std::vector<Circle> circles;
            /** \brief Areas for plots. */
            std::vector<Polygon> polygons;
        };
    }  // namespace ocp
}  // namespace ompl_formation

#endif
