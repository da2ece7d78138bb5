#ifndef OMPL_FORMATION_SMOOTHING_PATH_WRITER_
#define OMPL_FORMATION_SMOOTHING_PATH_WRITER_

#include "ompl_formation/common/JsonWriter.h"
#include "ompl_formation/spaces/ConstrainedSetup.h"
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/PlaneScenario.h"

#include <string>

namespace ompl_formation
{
    /** \brief Writes a planned path as path.csv and path.json, each atomically. A formation path
        has one CSV row per waypoint and spacecraft (waypoint, spacecraft, x, y, z, qx, qy, qz, qw;
        quaternions scalar last, body to inertial, docs/constraints.md); a plane path one row per
        waypoint (waypoint, x, y). path.json adds the problem's geometry (writeGeometry()); a plane
        path also every constraint's true and safe margins per waypoint. Beside TrajectoryWriter, which
        writes what a smoother makes of the path; formation-plan writes both. */
    class PathWriter
    {
      public:
        /** \brief Writes \a path of \a setup (a FormationSetup or a PlaneSetup) into the existing
            directory \a dir. \throws std::runtime_error if a file cannot be written. */
        static void write(const ConstrainedSetup &setup, const ompl::geometric::PathGeometric &path,
                          const std::string &dir);

        /** \brief Writes the members "workspace" ({"lower", "upper"}, length units), "collision_radius"
            (R, 0 = none) and "safety_margin" (s) of \a scenario into the open object of \a json. */
        static void writeGeometry(JsonWriter &json, const Scenario &scenario);

        /** \brief Writes the members "workspace" ({"lower", "upper"}), "safety_margin" (s) and "ellipses"
            ([{"center", "axes"}], Eq. 3.4) of \a scenario into the open object of \a json. */
        static void writeGeometry(JsonWriter &json, const PlaneScenario &scenario);

      private:
        static void writeFormation(const FormationSetup &setup, const ompl::geometric::PathGeometric &path,
                                   const std::string &dir);
        static void writePlane(const ConstrainedSetup &setup, const ompl::geometric::PathGeometric &path,
                               const std::string &dir);
    };
}  // namespace ompl_formation

#endif
