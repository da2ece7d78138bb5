// Planners by name, with MoveIt-style parameter maps.
#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/planners/PlannerRegistry.h"
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/ScenarioLoader.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>

#include <catch2/catch.hpp>

namespace ob = ompl::base;
using namespace ompl_formation;

TEST_CASE("every registered planner allocates and sets up on a formation", "[registry]")
{
    FormationSetup setup(
        ScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/scenarios/four_vehicles.yaml"));
    setup.setup();
    const auto &registry = PlannerRegistry::standard();
    REQUIRE(registry.has("connectorrrt"));
    REQUIRE(registry.has("rrtconnect"));
    REQUIRE(registry.has("kpiece"));
    REQUIRE(registry.has("stride"));
    for (const auto &name : registry.names())
    {
        INFO(name);
        auto planner = registry.allocate(name, setup.getSpaceInformation());
        planner->setProblemDefinition(setup.getProblemDefinition());
        REQUIRE_NOTHROW(planner->setup());  // projection planners use the default projection
    }
}

TEST_CASE("parameters are set from a string map and checked", "[registry]")
{
    FormationSetup setup(
        ScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/scenarios/four_vehicles.yaml"));
    const auto &registry = PlannerRegistry::standard();
    auto planner =
        registry.allocate("connectorrrt", setup.getSpaceInformation(),
                          {{"connector", "random"}, {"trials", "12"}, {"radius", "0.7"}, {"step", "0.25"}});
    auto *c = dynamic_cast<ConnectorRRT *>(planner.get());
    REQUIRE(c != nullptr);
    CHECK(c->getConnector() == "random");
    CHECK(c->getTrials() == 12);
    CHECK(c->getRadius() == Approx(0.7));
    CHECK(c->getStep() == Approx(0.25));
    // The planner's parameter set also takes a map directly, as MoveIt configurations do.
    CHECK(planner->params().setParams({{"connector", "direct"}, {"range", "3.5"}}, false));
    CHECK(c->getConnector() == "direct");
    CHECK(c->getRange() == Approx(3.5));
    CHECK_THROWS_WITH(
        registry.allocate("connectorrrt", setup.getSpaceInformation(), {{"connector", "teleport"}}),
        Catch::Matchers::Contains(
            "parameter 'connector': expected one of direct, potential, random, got 'teleport'"));
    CHECK_THROWS_WITH(registry.allocate("connectorrrt", setup.getSpaceInformation(), {{"nosuch", "1"}}),
                      Catch::Matchers::Contains("has no parameter 'nosuch'"));
    CHECK_THROWS_WITH(registry.allocate("nosuch", setup.getSpaceInformation()),
                      Catch::Matchers::Contains("unknown planner 'nosuch'"));
}

TEST_CASE("OMPL.app's planner names and OMPL's class names, in any case", "[registry]")
{
    const auto &registry = PlannerRegistry::standard();
    // OMPL.app's geometric planners (its benchmark documentation) but aps (docs/benchmarking.md).
    for (const char *name :
         {"kpiece", "bkpiece", "lbkpiece", "est", "sbl", "prm", "lazyprm", "lazyprmstar", "rrt", "rrtconnect",
          "lazyrrt", "rrtstar", "lbtrrt", "trrt", "spars", "spars2", "stride", "pdst", "fmt"})
    {
        INFO(name);
        CHECK(registry.has(name));
    }
    CHECK(registry.resolve("RRTConnect") == "rrtconnect");
    CHECK(registry.resolve("KPIECE1") == "kpiece");
    CHECK(registry.resolve("SPARStwo") == "spars2");
    CHECK(registry.resolve("PRMstar") == "prmstar");
    CHECK_FALSE(registry.has("aps"));  // its paths failed re-certification
    CHECK(registry.has("ConnectorRRT"));
    CHECK_FALSE(registry.has("XXL"));      // needs a workspace decomposition a formation has not
    CHECK_FALSE(registry.has("BITstar"));  // its informed sampler takes only RealVector, SE2, SE3
    // Allocated by either name, the planner is the same class (its OMPL name, whatever the case given).
    FormationSetup setup(
        ScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/scenarios/four_vehicles.yaml"));
    CHECK(registry.allocate("LBKPIECE1", setup.getSpaceInformation())->getName() == "LBKPIECE1");
    CHECK(registry.allocate("lbkpiece", setup.getSpaceInformation())->getName() == "LBKPIECE1");
    const auto names = registry.names();
    CHECK(std::is_sorted(names.begin(), names.end()));
    CHECK(std::find(names.begin(), names.end(), "kpiece1") == names.end());  // aliases listed apart
}

TEST_CASE("stock planners' values are checked against their range strings", "[registry]")
{
    FormationSetup setup(
        ScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/scenarios/four_vehicles.yaml"));
    const auto &registry = PlannerRegistry::standard();
    const auto si = setup.getSpaceInformation();
    CHECK_THROWS_WITH(
        registry.allocate("rrtconnect", si, {{"range", "abc"}}),
        Catch::Matchers::Equals("planner 'rrtconnect': parameter 'range': expected a number in [0, "
                                "10000], got 'abc'"));
    CHECK_THROWS_WITH(
        registry.allocate("rrtconnect", si, {{"range", "-1"}}),
        Catch::Matchers::Contains("parameter 'range': expected a number in [0, 10000], got '-1'"));
    CHECK_THROWS_WITH(registry.allocate("prm", si, {{"max_nearest_neighbors", "1e3"}}),
                      Catch::Matchers::Contains("parameter 'max_nearest_neighbors': expected an integer"));
    CHECK(registry.allocate("rrtconnect", si, {{"range", "2.5"}})->params()["range"].getValue() == "2.5");
}

TEST_CASE("every registered planner plans a formation for a moment without failing", "[registry]")
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto &registry = PlannerRegistry::standard();
    for (const auto &name : registry.names())
    {
        INFO(name);
        FormationSetup setup(
            ScenarioLoader::load(std::string(FORMATION_SOURCE_DIR) + "/scenarios/simple_maneuver.yaml"));
        setup.setPlanner(registry.allocate(name, setup.getSpaceInformation()));
        ob::PlannerStatus status;
        REQUIRE_NOTHROW(status = setup.solve(0.2));
        CHECK((status == ob::PlannerStatus::EXACT_SOLUTION ||
               status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT));
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
            CHECK(setup.verifyPath(setup.getSolutionPath()).valid);
    }
}
