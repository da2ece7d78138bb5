// The examples of docs/api.md, built against the installed package: a Scenario built in code
// (no file) planned with ConnectorRRT, and a ConstraintModel wired into the user's own validity
// checker, planned with OMPL's RRTConnect; the plan smoothed (PathSmoothing) and written (PathWriter,
// TrajectoryWriter). Prints "api ok" when every check holds.
#include "Expect.h"

#include <ompl_formation/planners/ConnectorRRT.h>
#include <ompl_formation/smoothing/PathSmoothing.h>
#include <ompl_formation/smoothing/PathWriter.h>
#include <ompl_formation/smoothing/TrajectoryWriter.h>
#include <ompl_formation/spaces/FormationSetup.h>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace ob = ompl::base;
namespace of = ompl_formation;

namespace
{
    // [scenario]
    /** Two spacecraft that swap places along x (1 m apart at least), the first turning its telescope
        from +x to +y while keeping it out of a 30 degree cone around the sun direction +z. */
    of::Scenario swapScenario()
    {
        of::Scenario sc;
        sc.name = "swap_in_code";
        sc.lowerBound = {-5, -5, -5};
        sc.upperBound = {5, 5, 5};
        sc.collisionRadius = 1.0;  // Eq. 2.10: centres at least 1 apart (with the 2% safety margin)

        of::Scenario::Spacecraft a, b;
        a.name = "a";
        a.startPosition = {-2, 0, 0};
        a.goalPosition = {2, 0, 0};
        a.goalAttitude = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
        a.instruments["telescope"] = Eigen::Vector3d::UnitX();
        b.name = "b";
        b.startPosition = {2, 0, 0};
        b.goalPosition = {-2, 0, 0};
        sc.spacecraft = {a, b};

        of::Scenario::Pointing sun;
        sun.type = of::Scenario::PointingType::AbsoluteStayOutside;  // Eq. 2.11
        sun.name = "telescope_sun";
        sun.spacecraft = 0;
        sun.instrument = "telescope";
        sun.bodyVector = a.instruments["telescope"];
        sun.inertialVector = Eigen::Vector3d::UnitZ();
        sun.angleDeg = 30.0;
        sc.pointing.push_back(sun);
        return sc;
    }
    // [scenario]

    // [checker]
    /** The user's own validity checker: the formation's constraints (any ConstraintModel, with the
        safety margin) and a rule of the user's, here that spacecraft 0 stays at y >= -0.5. */
    class KeepOutChecker : public ob::StateValidityChecker
    {
      public:
        KeepOutChecker(const ob::SpaceInformationPtr &si, of::ConstraintModelPtr model,
                       of::FormationStateSpacePtr space)
            : ob::StateValidityChecker(si), model_(std::move(model)), space_(std::move(space))
        {
        }

        bool isValid(const ob::State *state) const override
        {
            return si_->satisfiesBounds(state) &&
                   model_->smallestMargin(state, of::ConstraintLimit::Safe) > 0.0 &&
                   space_->getPosition(state, 0).y() >= -0.5;
        }

      private:
        of::ConstraintModelPtr model_;
        of::FormationStateSpacePtr space_;
    };
    // [checker]
}  // namespace

int main()
{
    ompl::RNG::setSeed(1);
    {
        // [plan]
        of::FormationSetup setup(swapScenario());
        auto planner = std::make_shared<of::ConnectorRRT>(setup.getSpaceInformation());
        planner->setConnector("potential");  // Potential-Extend, seed 3.2.1 (the default)
        setup.setPlanner(planner);
        const ob::PlannerStatus status = setup.solve(10.0);
        const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION &&
                            setup.verifyPath(setup.getSolutionPath()).valid;  // certified again
        // [plan]
        expect(setup.getModel()->numConstraints() == 2, "one collision pair and one pointing constraint");
        expect(solved, "ConnectorRRT solves the scenario built in code");
        const std::string dir =
            (std::filesystem::temp_directory_path() / "ompl_formation_api_example").string();
        std::filesystem::create_directories(dir);
        // [smooth]
        of::PathSmoothing::Options options;  // Ipopt, L1 cost (Eq. 2.30), its own decomposition
        of::PathSmoothing smoothing(setup, options);
        const of::SmoothingResult result = smoothing.smooth(setup.getSolutionPath());
        if (result.feasible)  // it passed the TrajectoryVerifier; otherwise there is nothing to fly
            of::TrajectoryWriter(setup).write(dir, result.trajectory, &result, options.smoother);
        of::PathWriter::write(setup, setup.getSolutionPath(), dir);  // path.csv, path.json
        // [smooth]
        expect(result.feasible, "the smoothed trajectory passes its check");
        expect(
            std::filesystem::exists(dir + "/trajectory.json") && std::filesystem::exists(dir + "/path.csv"),
            "the trajectory and the path are written");
        std::filesystem::remove_all(dir);
    }
    {
        // [wire]
        of::FormationSetup setup(swapScenario());
        const auto si = setup.getSpaceInformation();
        si->setStateValidityChecker(
            std::make_shared<KeepOutChecker>(si, setup.getConstraintModel(), setup.getFormationSpace()));
        setup.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(si));
        const bool solved = setup.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION;
        // ConnectorRRT no longer finds the model in the checker: give it explicitly.
        auto connector = std::make_shared<of::ConnectorRRT>(si, setup.getConstraintModel());
        // [wire]
        expect(solved, "RRTConnect solves with the user's checker");
        if (solved)
        {
            const auto &path = setup.getSolutionPath();
            bool kept = true;
            for (std::size_t k = 0; k < path.getStateCount(); ++k)
                kept = kept && setup.getFormationSpace()->getPosition(path.getState(k), 0).y() >= -0.5;
            expect(kept, "every waypoint keeps the user's rule");
        }
        setup.clear();
        setup.setPlanner(connector);
        expect(setup.solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION, "ConnectorRRT with the model given");
    }
    std::cout << (failures() == 0 ? "api ok" : "api FAILED") << "\n";
    return failures() == 0 ? 0 : 1;
}
