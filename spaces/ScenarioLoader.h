#ifndef OMPL_FORMATION_SPACES_SCENARIO_LOADER_
#define OMPL_FORMATION_SPACES_SCENARIO_LOADER_

#include "ompl_formation/spaces/PlaneScenario.h"
#include "ompl_formation/spaces/Scenario.h"
#include "ompl_formation/common/ScenarioError.h"

#include <string>

namespace ompl_formation
{
    /** \brief Reads scenario files (YAML, schema in docs/scenarios.md) into a Scenario, or a
        PlaneScenario for `kind: plane` files.

        Every problem is reported as a ScenarioError naming the file, the line, the field and what was
        expected: malformed YAML, missing or unknown fields, unknown constraint types, spacecraft or
        instrument names, zero quaternions or vectors, negative radii, angles outside [0, 180], and a
        start or goal that violates a constraint with the safety margin (which one, by how much). */
    class ScenarioLoader
    {
      public:
        /** \brief Loads and checks the scenario at \a path. \throws ScenarioError */
        static Scenario load(const std::string &path);

        /** \brief Parses and checks scenario text \a text; \a origin names it in messages.
            \throws ScenarioError */
        static Scenario parse(const std::string &text, const std::string &origin);

        /** \brief The `kind` of the file at \a path: "formation" (default) or "plane".
            \throws ScenarioError */
        static std::string kindOf(const std::string &path);

        /** \brief Loads and checks a `kind: plane` file (seed section 3.3). \throws ScenarioError */
        static PlaneScenario loadPlane(const std::string &path);

        /** \brief Parses and checks `kind: plane` text. \throws ScenarioError */
        static PlaneScenario parsePlane(const std::string &text, const std::string &origin);

        /** \brief Checks that start and goal are inside the bounds and satisfy every constraint with the
            safety margin. \throws ScenarioError */
        static void checkEndpoints(const Scenario &scenario);
    };
}  // namespace ompl_formation

#endif
