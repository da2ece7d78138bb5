#ifndef OMPL_FORMATION_TESTS_SMOOTHING_SMOOTHING_TEST_SUPPORT_
#define OMPL_FORMATION_TESTS_SMOOTHING_SMOOTHING_TEST_SUPPORT_

// Helpers shared by the smoothing tests: scenario loading and initial paths.
#include "../common/TestTimeScale.h"
#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/smoothing/Smoother.h"
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/ScenarioLoader.h"

#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace smoothing_test
{
    /** A smoother that hands back its input (it splits nothing: Smoother's default Joint), for
        registries of the tests' own. */
    class Unchanged : public ompl_formation::Smoother
    {
      public:
        using Smoother::Smoother;
        std::string getName() const override { return "unchanged"; }

      protected:
        Candidate optimize(const ompl_formation::Trajectory &initial) override
        {
            return {initial, "unchanged", 0};
        }
    };

    inline ompl_formation::Scenario scenario(const std::string &name)
    {
        return ompl_formation::ScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + name +
                                                    ".yaml");
    }

    /** The scenario \a name with the dynamics model \a dynamics instead of the file's. */
    inline ompl_formation::Scenario scenario(const std::string &name,
                                             ompl_formation::Scenario::Dynamics dynamics)
    {
        ompl_formation::Scenario s = scenario(name);
        s.dynamics = dynamics;
        return s;
    }

    /** The path start -> via... -> goal; each via point lists (position, attitude) per spacecraft. */
    inline ompl::geometric::PathGeometric path(
        const ompl_formation::FormationSetup &setup,
        const std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Quaterniond>>> &via = {})
    {
        const auto &space = *setup.getFormationSpace();
        ompl::geometric::PathGeometric p(setup.getSpaceInformation());
        ompl::base::ScopedState<> state(setup.getStateSpace());
        setup.configuration(false, state.get());
        p.append(state.get());
        for (const auto &config : via)
        {
            for (unsigned int i = 0; i < config.size(); ++i)
            {
                space.setPosition(state.get(), i, config[i].first);
                space.setAttitude(state.get(), i, config[i].second);
            }
            p.append(state.get());
        }
        setup.configuration(true, state.get());
        p.append(state.get());
        return p;
    }

    /** A path of the simple maneuver (seed 2.3.1) around the sun cone: body X turns up from +x to
        +z (about y), rolls about z, then turns down to +y (about x); never within 45 deg of the sun. */
    inline ompl::geometric::PathGeometric simpleManeuverPath(const ompl_formation::FormationSetup &setup)
    {
        const Eigen::Quaterniond up(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitY()));
        const Eigen::Quaterniond rolled(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()) *
                                        Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
        return path(setup,
                    {{{Eigen::Vector3d::Constant(-3.0), up}}, {{Eigen::Vector3d::Constant(3.0), rolled}}});
    }

    /** A path found by the project's ConnectorRRT within \a seconds (stretched by the test time scale;
        empty path if none). */
    inline ompl::geometric::PathGeometric planned(ompl_formation::FormationSetup &setup, double seconds)
    {
        setup.setPlanner(std::make_shared<ompl_formation::ConnectorRRT>(setup.getSpaceInformation()));
        if (setup.solve(ompl_formation::test::scaled(seconds)) != ompl::base::PlannerStatus::EXACT_SOLUTION)
            return ompl::geometric::PathGeometric(setup.getSpaceInformation());
        return setup.getSolutionPath();
    }
    /** Every formation scenario file of scenarios/ (plane files skipped), sorted. */
    inline std::vector<std::string> formationScenarios()
    {
        std::vector<std::string> out;
        for (const auto &entry :
             std::filesystem::directory_iterator(std::string(FORMATION_SOURCE_DIR) + "/scenarios"))
            if (entry.path().extension() == ".yaml" &&
                ompl_formation::ScenarioLoader::kindOf(entry.path().string()) != "plane")
                out.push_back(entry.path().stem().string());
        std::sort(out.begin(), out.end());
        return out;
    }
}  // namespace smoothing_test

#endif
