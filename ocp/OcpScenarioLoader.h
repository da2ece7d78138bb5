#ifndef OMPL_FORMATION_OCP_OCP_SCENARIO_LOADER_
#define OMPL_FORMATION_OCP_OCP_SCENARIO_LOADER_

#include "ompl_formation/common/ScenarioError.h"
#include "ompl_formation/ocp/OcpScenario.h"

#include <string>

namespace ompl_formation
{
    namespace ocp
    {
        /** \brief Reads a multi-phase UAV problem file (YAML, schema in docs/ocp.md) into an
            OcpScenario: a planar double integrator (Eqs. A.2-A.3) with speed and input bounds
            (A.4-A.5), start and goal (A.6-A.9), obstacles (A.10) and per-phase sensing discs (4.52),
            convex areas (4.59), weights (4.57) and duration bounds (4.53). */
        class OcpScenarioLoader
        {
          public:
            /** \brief Loads \a path; throws ScenarioError naming the file, line and field on any
                missing, unknown or out-of-range entry. */
            static OcpScenario load(const std::string &path);

            /** \brief Reads problem text \a text as if it were the file \a origin (whose stem must be the
                problem's name); throws ScenarioError as load() does. */
            static OcpScenario parse(const std::string &text, const std::string &origin);
        };
    }  // namespace ocp
}  // namespace ompl_formation

#endif
