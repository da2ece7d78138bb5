#ifndef OMPL_FORMATION_SPACES_SCENARIO_
#define OMPL_FORMATION_SPACES_SCENARIO_

#include "ompl_formation/spaces/FormationConstraint.h"
#include "ompl_formation/spaces/PointingConstraint.h"

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief A reconfiguration problem as a scenario file states it (schema: docs/scenarios.md):
        spacecraft with start and goal poses and instruments, constraints, radii, margins, bounds and
        optional planner and smoother settings. Loaded by ScenarioLoader. */
    class Scenario
    {
      public:
        /** \brief One spacecraft of the formation. */
        struct Spacecraft
        {
            /** \brief Unique name. */
            std::string name;
            /** \brief Start and goal positions (length units, inertial frame). */
            Eigen::Vector3d startPosition{Eigen::Vector3d::Zero()}, goalPosition{Eigen::Vector3d::Zero()};
            /** \brief Start and goal attitudes, body to inertial (Eq. 2.12), unit. */
            Eigen::Quaterniond startAttitude{Eigen::Quaterniond::Identity()},
                goalAttitude{Eigen::Quaterniond::Identity()};
            /** \brief Inertia matrix J (Eq. 2.8); identity unless the file says otherwise. */
            Eigen::Matrix3d inertia{Eigen::Matrix3d::Identity()};
            /** \brief Named body-frame unit vectors (instruments). */
            std::map<std::string, Eigen::Vector3d> instruments;
            /** \brief 1-based lines of the start and goal positions in the file, for messages. */
            int startLine{0}, goalLine{0};
        };

        /** \brief Kinds of pointing constraint of the scenario files. */
        enum class PointingType
        {
            AbsoluteStayOutside,  ///< Eq. 2.11
            AbsoluteStayInside,   ///< Eq. 2.13
            RelativeStayOutside,  ///< Eq. 2.14
            RelativeStayInside    ///< Eq. 2.15
        };

        /** \brief One pointing constraint of the file (collision constraints are implied by the radius). */
        struct Pointing
        {
            /** \brief Kind of constraint. */
            PointingType type{PointingType::AbsoluteStayOutside};
            /** \brief Optional name from the file ("" if none). */
            std::string name;
            /** \brief Index of the spacecraft owning the instrument. */
            unsigned int spacecraft{0};
            /** \brief Instrument name and its body vector (unit). */
            std::string instrument;
            Eigen::Vector3d bodyVector{Eigen::Vector3d::UnitX()};
            /** \brief Target spacecraft index (relative constraints only). */
            unsigned int target{0};
            /** \brief Inertial direction z (absolute constraints only, unit) and its name if named. */
            Eigen::Vector3d inertialVector{Eigen::Vector3d::UnitX()};
            std::string inertialName;
            /** \brief Cone half-angle theta, degrees in [0, 180]. */
            double angleDeg{0.0};
            /** \brief 1-based line in the file, for messages. */
            int line{0};
        };

        /** \brief Optional planner defaults of the file. */
        struct PlannerSettings
        {
            /** \brief Largest planning time limit accepted, s (1e6, some 11.6 days): beyond about 9e9 s the
                deadline overflows the steady clock and planning would stop at once. */
            static constexpr double maxTimeLimit = 1e6;
            /** \brief Largest seed accepted (2^32 - 1): OMPL's std::mt19937 keeps the low 32 bits, so a
                larger one would run as another; 0 is refused too (OMPL replaces it). */
            static constexpr unsigned long maxSeed = 4294967295ul;
            /** \brief Planning time limit, s. */
            std::optional<double> timeLimit;
            /** \brief Planner range (maximum motion length, distance units). */
            std::optional<double> range;
            /** \brief Ka of the distance (seed 6). */
            std::optional<double> ka;
            /** \brief Random seed. */
            std::optional<unsigned long> seed;
            /** \brief Step limit of the potential connector (length units). */
            std::optional<double> step;
        };

        /** \brief The model of the motion between the smoother's time steps (the `dynamics` key). */
        enum class Dynamics
        {
            /** Exact propagation of Eqs. 2.6-2.8 with the inputs held over each step: the seed's
                Eq. 2.18 itself (the default). */
            Zoh,
            /** The seed's explicit-Euler approximation of Eq. 2.18, Eqs. 2.19-2.25, kept to reproduce
                the seed's numbers. */
            Euler
        };

        /** \brief Optional smoother settings of the file. */
        struct SmootherSettings
        {
            /** \brief Most time steps a trajectory may have (100,000), checked when the file is read: the
                smoother's memory grows with spacecraft x steps. */
            static constexpr unsigned int maxSteps = 100000;
            /** \brief Total maneuver time T, s. */
            std::optional<double> totalTime;
            /** \brief Time step Delta T, s. */
            std::optional<double> timeStep;
        };

        /** \brief Short id (the file's stem). */
        std::string name;
        /** \brief Free text description and seed reference. */
        std::string description, seedReference;
        /** \brief Path the scenario was loaded from ("" if built in code). */
        std::string file;
        /** \brief Position bounds of every spacecraft. */
        Eigen::Vector3d lowerBound{-10, -10, -10}, upperBound{10, 10, 10};
        /** \brief Collision radius R of Eq. 2.10 (0 disables collision constraints). */
        double collisionRadius{0.0};
        /** \brief Safety fraction s (seed 2.2.2), default 0.02. */
        double safetyMargin{0.02};
        /** \brief The spacecraft. */
        std::vector<Spacecraft> spacecraft;
        /** \brief Pointing constraints. */
        std::vector<Pointing> pointing;
        /** \brief Planner defaults. */
        PlannerSettings planner;
        /** \brief Smoother settings. */
        SmootherSettings smoother;
        /** \brief Dynamics model of the smoother's trajectories; default Dynamics::Zoh. */
        Dynamics dynamics{Dynamics::Zoh};

        /** \brief Index of the spacecraft called \a name, or -1. */
        int findSpacecraft(const std::string &spacecraftName) const;

        /** \brief Every constraint of the problem: one collision constraint per pair when the radius is
            positive, then the pointing constraints in file order. */
        std::vector<FormationConstraintPtr> buildConstraints() const;
    };
}  // namespace ompl_formation

#endif
