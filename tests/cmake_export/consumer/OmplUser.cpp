// What an OMPL 1.5 user relies on, against the installed package: ConnectorRRT's outcomes as
// RRTConnect's, its parameters refused through the ParamSet, the registry's OMPL names, and
// ConnectorRRT in ompl::tools::Benchmark. Prints "ompl user ok" when every check holds.
#include "Expect.h"

#include <ompl_formation/planners/ConnectorRRT.h>
#include <ompl_formation/planners/PlannerRegistry.h>
#include <ompl_formation/spaces/PlaneSetup.h>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <sstream>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace of = ompl_formation;

namespace
{
    /** Start (0.1, 0.5), goal (0.9, 0.5); a wall at x = 0.8 from bottom to top when \a walled. */
    of::PlaneScenario plane(bool walled)
    {
        of::PlaneScenario sc;
        sc.name = walled ? "walled" : "open";
        sc.start = {0.1, 0.5};
        sc.goal = {0.9, 0.5};
        if (walled)
            sc.ellipses.push_back({{0.8, 0.5}, {0.05, 0.6}});
        return sc;
    }
}  // namespace

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);
    {
        of::PlaneSetup setup(plane(false));
        auto planner = std::make_shared<of::ConnectorRRT>(setup.getSpaceInformation());
        setup.setPlanner(planner);
        setup.setup();
        expect(setup.solve(ob::plannerAlwaysTerminatingCondition()) == ob::PlannerStatus::TIMEOUT,
               "an already-true condition: TIMEOUT");
    }
    {
        of::PlaneSetup setup(plane(true));
        auto planner = std::make_shared<of::ConnectorRRT>(setup.getSpaceInformation());
        planner->setConnector("direct");
        setup.setPlanner(planner);
        expect(setup.solve(0.3) == ob::PlannerStatus::APPROXIMATE_SOLUTION,
               "out of time: APPROXIMATE_SOLUTION");
        expect(setup.getProblemDefinition()->getSolutionDifference() > 0.1, "with its difference");
    }
    {
        of::PlaneSetup setup(plane(false));
        struct Anywhere : ob::GoalRegion
        {
            using ob::GoalRegion::GoalRegion;
            double distanceGoal(const ob::State *) const override { return 1.0; }
        };
        setup.setGoal(std::make_shared<Anywhere>(setup.getSpaceInformation()));
        auto planner = std::make_shared<of::ConnectorRRT>(setup.getSpaceInformation());
        setup.setPlanner(planner);
        setup.setup();
        expect(planner->solve(ob::timedPlannerTerminationCondition(1.0)) ==
                   ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE,
               "a GoalRegion: UNRECOGNIZED_GOAL_TYPE");
    }
    {
        // Any SpaceInformation: no ConstraintModel, the direct connector.
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        og::SimpleSetup ss(space);
        ss.setStateValidityChecker([](const ob::State *) { return true; });
        ob::ScopedState<> start(space), goal(space);
        start[0] = start[1] = 0.1;
        goal[0] = goal[1] = 0.9;
        ss.setStartAndGoalStates(start, goal);
        ss.setPlanner(std::make_shared<of::ConnectorRRT>(ss.getSpaceInformation()));
        expect(ss.solve(1.0) == ob::PlannerStatus::EXACT_SOLUTION, "ConnectorRRT on a plain space");
    }
    {
        of::PlaneSetup setup(plane(false));
        of::ConnectorRRT planner(setup.getSpaceInformation());
        expect(!planner.params().setParams({{"trials", "-1"}}) && planner.getTrials() == 8,
               "trials=-1 refused");
        expect(!planner.params().setParams({{"max_connector_steps", "1e3"}}),
               "max_connector_steps=1e3 refused");
        expect(!planner.params().setParams({{"connector", "bogus"}}), "connector=bogus refused, no throw");
        bool threw = false;
        try
        {
            planner.setAngularStep(100.0);
        }
        catch (const ompl::Exception &)
        {
            threw = true;
        }
        expect(threw, "setAngularStep(100) throws");
        const auto &registry = of::PlannerRegistry::standard();
        for (const char *name :
             {"RRTConnect", "prmstar", "LazyPRMstar", "lbtrrt", "FMT", "spars", "SPARStwo", "KPIECE1"})
            expect(registry.has(name), name);
        expect(registry.allocate("rrtconnect", setup.getSpaceInformation(), {{"range", "0.5"}})->getName() ==
                   "RRTConnect",
               "allocated by name with parameters");
    }
    {
        of::PlaneSetup setup(plane(false));
        ompl::tools::Benchmark benchmark(setup, "in_code");
        benchmark.addPlanner(std::make_shared<of::ConnectorRRT>(setup.getSpaceInformation()));
        ompl::tools::Benchmark::Request request(2.0, 1024.0, 2, 0.05, false, false, false);
        benchmark.benchmark(request);
        std::ostringstream log;
        benchmark.saveResultsToStream(log);
        expect(log.str().find("iterations INTEGER") != std::string::npos,
               "ConnectorRRT's progress in the log");
        expect(benchmark.getRecordedExperimentData().planners.at(0).runs.size() == 2, "two runs");
    }
    std::cout << (failures() == 0 ? "ompl user ok" : "ompl user FAILED") << "\n";
    return failures() == 0 ? 0 : 1;
}
