// ConnectorRRT solving real problems over several seeds, every path re-verified with the certified
// motion validator; termination, determinism and the Benchmark-facing data.
#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/planners/PotentialConnector.h"
#include "ompl_formation/spaces/PlaneSetup.h"
#include "ompl_formation/spaces/ProblemFile.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <map>

namespace ob = ompl::base;
using namespace ompl_formation;

namespace
{
    std::string scenarioPath(const std::string &name)
    {
        return std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    }

    std::unique_ptr<ConstrainedSetup> load(const std::string &name)
    {
        return ProblemFile::load(scenarioPath(name)).makeSetup();
    }

    struct Outcome
    {
        bool solved{false}, verified{false};
        unsigned long iterations{0};
        std::vector<double> coordinates;  // the path, for comparing runs
    };

    Outcome plan(const std::string &name, const std::string &connector, double timeLimit)
    {
        const ProblemFile file = ProblemFile::load(scenarioPath(name));
        auto setup = file.makeSetup();
        auto planner = std::make_shared<ConnectorRRT>(setup->getSpaceInformation());
        planner->setConnector(connector);
        planner->params().setParams(file.plannerDefaults(planner->params()));  // the 2D files' step 0.01
        setup->setPlanner(planner);
        Outcome out;
        out.solved = setup->solve(timeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
        out.iterations = planner->getIterations();
        if (out.solved)
        {
            const auto &path = setup->getSolutionPath();
            out.verified = setup->verifyPath(path).valid;
            for (std::size_t w = 0; w < path.getStateCount(); ++w)
            {
                std::vector<double> reals;
                setup->getStateSpace()->copyToReals(reals, path.getState(w));
                out.coordinates.insert(out.coordinates.end(), reals.begin(), reals.end());
            }
        }
        return out;
    }

    std::vector<std::string> allScenarios()
    {
        std::vector<std::string> names;
        for (const auto &e :
             std::filesystem::directory_iterator(std::string(FORMATION_SOURCE_DIR) + "/scenarios"))
            if (e.path().extension() == ".yaml")
                names.push_back(e.path().stem().string());
        std::sort(names.begin(), names.end());
        return names;
    }
}  // namespace

TEST_CASE("the potential connector solves every scenario over 10 seeds, paths certified", "[connector]")
{
    // Reseeding between runs is intended here; OMPL's warning about it would only be noise.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto names = allScenarios();
    REQUIRE(names.size() >= 25);  // 23 formation files and the two 2D examples of 3.3
    for (const auto &name : names)
        for (unsigned long seed = 1; seed <= 10; ++seed)
        {
            INFO(name << " seed " << seed);
            ompl::RNG::setSeed(seed);
            const Outcome o = plan(name, "potential", 30.0);
            CHECK(o.solved);
            CHECK(o.verified);
        }
}

TEST_CASE("the random and direct connectors solve the easier problems", "[connector]")
{
    const std::map<std::string, std::vector<std::string>> easier{
        {"random", {"obstacle_field_2d", "narrow_passage_2d", "simple_maneuver", "example_a", "example_c"}},
        {"direct",
         {"obstacle_field_2d", "narrow_passage_2d", "simple_maneuver", "example_a", "example_c",
          "four_vehicles"}}};
    for (const auto &[connector, names] : easier)
        for (const auto &name : names)
            for (unsigned long seed = 1; seed <= 5; ++seed)
            {
                INFO(connector << " " << name << " seed " << seed);
                ompl::RNG::setSeed(seed);
                const Outcome o = plan(name, connector, 20.0);
                CHECK(o.solved);
                CHECK(o.verified);
            }
}

TEST_CASE("the same seed gives the same path; another seed another one", "[connector]")
{
    ompl::RNG::setSeed(17);
    const Outcome a = plan("narrow_passage_2d", "random", 10.0);
    ompl::RNG::setSeed(17);
    const Outcome b = plan("narrow_passage_2d", "random", 10.0);
    ompl::RNG::setSeed(18);
    const Outcome c = plan("narrow_passage_2d", "random", 10.0);
    REQUIRE(a.solved);
    REQUIRE(b.solved);
    REQUIRE(c.solved);
    CHECK(a.coordinates == b.coordinates);
    CHECK(a.iterations == b.iterations);
    CHECK(a.coordinates != c.coordinates);
}

TEST_CASE("a 0.1 s limit on a 16-spacecraft problem is honoured inside the connector", "[connector]")
{
    // The direct connector cannot solve the crossing, so the run ends on the termination condition.
    auto setup = load("crossing_16");
    auto planner = std::make_shared<ConnectorRRT>(setup->getSpaceInformation());
    planner->setConnector("direct");
    setup->setPlanner(planner);
    setup->setup();
    const auto start = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = setup->solve(0.1);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(status == ob::PlannerStatus::TIMEOUT);
    CHECK(elapsed < 0.5);
}

TEST_CASE("planner data holds both trees and the benchmark properties", "[connector]")
{
    ompl::RNG::setSeed(5);
    auto setup = load("narrow_passage_2d");
    auto planner = std::make_shared<ConnectorRRT>(setup->getSpaceInformation());
    planner->setConnector("direct");
    setup->setPlanner(planner);
    REQUIRE(setup->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(setup->getSpaceInformation());
    planner->getPlannerData(data);
    CHECK(data.numStartVertices() == 1);
    CHECK(data.numGoalVertices() == 1);
    CHECK(data.numVertices() > 2);
    unsigned int startTree = 0, goalTree = 0;
    for (unsigned int v = 0; v < data.numVertices(); ++v)
        (data.getVertex(v).getTag() == 1 ? startTree : goalTree)++;
    CHECK(startTree > 1);
    CHECK(goalTree > 1);
    CHECK(data.properties.at("iterations INTEGER") == std::to_string(planner->getIterations()));
    CHECK(std::stoul(data.properties.at("connector steps INTEGER")) >= planner->getIterations());
    CHECK(data.properties.count("connector time REAL") == 1);
    const auto progress = planner->getPlannerProgressProperties();
    CHECK(progress.count("iterations INTEGER") == 1);
}

TEST_CASE("Potential-Extend slides around a disc instead of stopping at it", "[connector]")
{
    // One circle of radius 0.2 at the centre; from (0.2, 0.5) to (0.8, 0.5) straight through it.
    PlaneScenario sc;
    sc.name = "disc";
    sc.lowerBound = {0, 0};
    sc.upperBound = {1, 1};
    sc.start = {0.2, 0.5};
    sc.goal = {0.8, 0.5};
    sc.ellipses.push_back({{0.5, 0.5}, {0.2, 0.2}});
    PlaneSetup setup(sc);
    setup.setup();
    const auto si = setup.getSpaceInformation();
    PotentialConnector connector(si, setup.getModel());
    connector.setStep(0.01);
    ob::ScopedState<> from(si), to(si);
    from[0] = 0.2;
    from[1] = 0.5;
    to[0] = 0.8;
    to[1] = 0.5;
    std::vector<ob::State *> branch;
    const bool reached =
        connector.connect(from.get(), to.get(), ob::plannerNonTerminatingCondition(), branch);
    // The exact symmetric start has no preferred side; it may stop at the disc, but never inside it.
    for (auto *s : branch)
    {
        CHECK(si->isValid(s));
        si->freeState(s);
    }
    branch.clear();
    // Slightly off the axis it goes around: a half circle of radius ~0.2 plus the two legs.
    from[1] = 0.51;
    to[1] = 0.51;
    REQUIRE(connector.connect(from.get(), to.get(), ob::plannerNonTerminatingCondition(), branch));
    double length = si->distance(from.get(), branch.front());
    for (std::size_t k = 1; k < branch.size(); ++k)
        length += si->distance(branch[k - 1], branch[k]);
    CHECK(length == Approx(0.2 * 1.02 * M_PI + 0.2).epsilon(0.1));
    CHECK(si->distance(branch.back(), to.get()) == 0.0);
    for (auto *s : branch)
        si->freeState(s);
    (void)reached;
}
