// ConnectorRRT solving real problems over several seeds, every path re-verified with the certified
// motion validator; termination, determinism and the Benchmark-facing data.
#include "ompl_formation/planners/ConnectorRRT.h"
#include "ompl_formation/planners/ParamRange.h"
#include "ompl_formation/planners/PotentialConnector.h"
#include "ompl_formation/spaces/PlaneSetup.h"
#include "ompl_formation/spaces/ProblemFile.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <sstream>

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

    /** Collects OMPL's log messages while alive (the previous handler is restored after). */
    class CapturedLog : public ompl::msg::OutputHandler
    {
      public:
        CapturedLog() : previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
        ~CapturedLog() override
        {
            ompl::msg::useOutputHandler(previous_);
            ompl::msg::setLogLevel(level_);
        }
        void log(const std::string &text, ompl::msg::LogLevel, const char *, int) override
        {
            text_ += text + "\n";
        }
        const std::string &text() const { return text_; }

      private:
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel level_;
        std::string text_;
    };

    /** A plane problem: start (0.1, 0.5), goal (0.9, 0.5), the given obstacles. */
    PlaneScenario plane(std::vector<PlaneConstraintModel::Ellipse> ellipses)
    {
        PlaneScenario sc;
        sc.name = "plane";
        sc.start = {0.1, 0.5};
        sc.goal = {0.9, 0.5};
        sc.ellipses = std::move(ellipses);
        return sc;
    }

    /** Motions allowed only with x not decreasing: a directed problem. */
    class OneWayValidator : public ob::DiscreteMotionValidator
    {
      public:
        using ob::DiscreteMotionValidator::DiscreteMotionValidator;
        bool checkMotion(const ob::State *a, const ob::State *b) const override
        {
            return forward(a, b) && ob::DiscreteMotionValidator::checkMotion(a, b);
        }
        bool checkMotion(const ob::State *a, const ob::State *b,
                         std::pair<ob::State *, double> &lastValid) const override
        {
            if (forward(a, b))
                return ob::DiscreteMotionValidator::checkMotion(a, b, lastValid);
            lastValid.second = 0.0;
            return false;
        }

      private:
        static bool forward(const ob::State *a, const ob::State *b)
        {
            return b->as<ob::RealVectorStateSpace::StateType>()->values[0] >=
                   a->as<ob::RealVectorStateSpace::StateType>()->values[0];
        }
    };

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

TEST_CASE("the termination condition is polled inside the connector and honoured at once", "[connector]")
{
    // The direct connector cannot solve the crossing, so the run ends on the termination condition. It
    // trips at its 200th poll (a count, not a clock): the planner must return within a few more polls,
    // and it must have polled inside its connect loops (more polls than iterations), not only once per
    // iteration of its main loop.
    auto setup = load("crossing_16");
    auto planner = std::make_shared<ConnectorRRT>(setup->getSpaceInformation());
    planner->setConnector("direct");
    setup->setPlanner(planner);
    setup->setup();
    constexpr unsigned long tripAt = 200;
    unsigned long polls = 0;
    const ob::PlannerTerminationCondition ptc([&] { return ++polls >= tripAt; });
    const ob::PlannerStatus status = planner->solve(ptc);
    // Out of time: nothing, or (as RRTConnect) the start tree's closest approach.
    CHECK((status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION));
    CHECK(polls >= tripAt);
    CHECK(polls <= tripAt + 4);
    CHECK(planner->getIterations() < polls / 2);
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

TEST_CASE("an already-true termination condition returns TIMEOUT, as RRTConnect", "[connector][semantics]")
{
    auto setup = load("narrow_passage_2d");
    auto planner = std::make_shared<ConnectorRRT>(setup->getSpaceInformation());
    setup->setPlanner(planner);
    setup->setup();
    CHECK(setup->solve(ob::plannerAlwaysTerminatingCondition()) == ob::PlannerStatus::TIMEOUT);
    CHECK(planner->getIterations() == 0);
    CHECK_FALSE(setup->getProblemDefinition()->hasSolution());
}

TEST_CASE("out of time, the closest approach is an approximate solution with its difference",
          "[connector][semantics]")
{
    // A wall from the bottom to the top at x = 0.8 (semi-axes 0.05 x 0.6) parts start and goal.
    PlaneSetup setup(plane({{{0.8, 0.5}, {0.05, 0.6}}}));
    auto planner = std::make_shared<ConnectorRRT>(setup.getSpaceInformation());
    planner->setConnector("direct");
    setup.setPlanner(planner);
    setup.setup();
    ompl::RNG::setSeed(3);
    REQUIRE(setup.solve(0.3) == ob::PlannerStatus::APPROXIMATE_SOLUTION);
    const auto &pdef = setup.getProblemDefinition();
    CHECK(pdef->hasApproximateSolution());
    const auto &path = setup.getSolutionPath();
    const auto si = setup.getSpaceInformation();
    ob::ScopedState<> start(si), goal(si);
    start = setup.getProblemDefinition()->getStartState(0);
    goal[0] = 0.9;
    goal[1] = 0.5;
    CHECK(si->distance(path.getState(0), start.get()) == 0.0);
    // The difference is the goal's distance from the path's end: across the wall, so at least the
    // wall's inflated half width (1.02 * 0.05) plus the 0.1 from the wall's axis to the goal.
    const double difference = pdef->getSolutionDifference();
    CHECK(difference == Approx(si->distance(path.getState(path.getStateCount() - 1), goal.get())));
    CHECK(difference >= 0.1 + 0.05 * 1.02 - 1e-9);
    CHECK(difference < 0.8);  // closer than the start
}

TEST_CASE("a goal that cannot be sampled is logged as RRTConnect logs it", "[connector][semantics]")
{
    auto setup = load("narrow_passage_2d");
    const auto si = setup->getSpaceInformation();
    class Disc : public ob::GoalRegion
    {
      public:
        using ob::GoalRegion::GoalRegion;
        double distanceGoal(const ob::State *) const override { return 1.0; }
    };
    setup->setGoal(std::make_shared<Disc>(si));
    auto planner = std::make_shared<ConnectorRRT>(si);
    setup->setPlanner(planner);
    setup->setup();
    CapturedLog log;
    CHECK(planner->solve(ob::timedPlannerTerminationCondition(1.0)) ==
          ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    CHECK_THAT(log.text(), Catch::Matchers::Contains("ConnectorRRT: Unknown type of goal"));
}

TEST_CASE("goal-tree motions are checked the way the path runs; the joining edge is in the planner data",
          "[connector][semantics]")
{
    // Only motions with x not decreasing are free: the start tree grows right, the goal tree (whose
    // motions the path runs from the new state to the tree) left. Checked forward, the goal tree
    // could only grow right, and a path through it would run right to left.
    PlaneSetup setup(plane({}));
    const auto si = setup.getSpaceInformation();
    si->setMotionValidator(std::make_shared<OneWayValidator>(si));
    auto planner = std::make_shared<ConnectorRRT>(si);
    planner->setConnector("direct");
    planner->setDirectStart(false);  // not solved by the first straight connection
    planner->setRange(0.05);
    setup.setPlanner(planner);
    setup.setup();
    ompl::RNG::setSeed(11);
    REQUIRE(setup.solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION);
    const auto &path = setup.getSolutionPath();
    for (std::size_t k = 1; k < path.getStateCount(); ++k)
        CHECK(si->checkMotion(path.getState(k - 1), path.getState(k)));
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    unsigned int goalTree = 0, joining = 0;
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        goalTree += data.getVertex(v).getTag() == 2 ? 1 : 0;
        std::vector<unsigned int> out;
        data.getEdges(v, out);
        for (unsigned int w : out)
            joining += data.getVertex(v).getTag() == 1 && data.getVertex(w).getTag() == 2 ? 1 : 0;
    }
    CHECK(goalTree > 1);
    CHECK(joining == 1);
    // Every goal-tree edge points toward the goal and is free that way.
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        std::vector<unsigned int> out;
        data.getEdges(v, out);
        for (unsigned int w : out)
            CHECK(si->checkMotion(data.getVertex(v).getState(), data.getVertex(w).getState()));
    }
}

TEST_CASE("without a ConstraintModel the planner warns and plans with the direct connector",
          "[connector][semantics]")
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    ompl::geometric::SimpleSetup ss(space);
    ss.setStateValidityChecker(
        [](const ob::State *s)
        {
            return s->as<ob::RealVectorStateSpace::StateType>()->values[0] < 0.4 ||
                   s->as<ob::RealVectorStateSpace::StateType>()->values[1] > 0.6;
        });
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.1;
    start[1] = 0.1;
    goal[0] = 0.9;
    goal[1] = 0.9;
    ss.setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<ConnectorRRT>(ss.getSpaceInformation());
    REQUIRE(planner->getConnector() == "potential");
    ss.setPlanner(planner);
    CapturedLog log;
    ompl::RNG::setSeed(2);
    REQUIRE_NOTHROW(ss.setup());
    CHECK_THAT(log.text(), Catch::Matchers::Contains("has no ConstraintModel"));
    CHECK(planner->makeConnector()->getName() == "direct");
    REQUIRE(ss.solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION);
    CHECK(ss.getSolutionPath().check());
}

TEST_CASE("every declared parameter's range string is what its setter accepts", "[connector][params]")
{
    auto setup = load("narrow_passage_2d");
    ConnectorRRT planner(setup->getSpaceInformation());
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::vector<std::string> names;
    planner.params().getParamNames(names);
    CHECK(names.size() == 9);
    for (const auto &name : names)
    {
        INFO(name);
        auto &param = planner.params()[name];
        const ParamRange range(param.getRangeSuggestion());
        REQUIRE((range.isInterval() || range.isChoice()));
        const std::string before = param.getValue();
        CHECK_FALSE(param.setValue("abc"));
        CHECK_FALSE(param.setValue(""));
        CHECK(param.getValue() == before);
        if (range.isChoice())
        {
            for (const auto &c : range.choices())
                CHECK(param.setValue(c));
            CHECK_FALSE(param.setValue("bogus"));
        }
        else
        {
            const auto text = [](double v)
            {
                std::ostringstream s;
                s.precision(15);
                s << v;
                return s.str();
            };
            CHECK(param.setValue(text(range.lower())));
            CHECK(param.setValue(text(range.upper())));
            CHECK(param.getValue() == text(range.upper()));
            const double outside = range.isIntegral() ? 1.0 : 1e-3 * (range.upper() - range.lower());
            CHECK_FALSE(param.setValue(text(range.lower() - outside)));
            CHECK_FALSE(param.setValue(text(range.upper() + outside)));
            CHECK(param.getValue() == text(range.upper()));  // a refused value changes nothing
            if (range.isIntegral())
            {
                CHECK_FALSE(param.setValue("1e3"));
                CHECK_FALSE(param.setValue("2.5"));
            }
        }
    }
}

TEST_CASE("bad parameter values: setters throw, setParams returns false", "[connector][params]")
{
    auto setup = load("narrow_passage_2d");
    ConnectorRRT planner(setup->getSpaceInformation());
    CHECK_THROWS_AS(planner.setTrials(0), ompl::Exception);
    CHECK_THROWS_AS(planner.setStep(-5.0), ompl::Exception);
    CHECK_THROWS_AS(planner.setRange(-1.0), ompl::Exception);
    CHECK_THROWS_AS(planner.setAngularStep(100.0), ompl::Exception);
    CHECK_THROWS_AS(planner.setConnector("bogus"), ompl::Exception);
    CHECK_THROWS_WITH(planner.setAngularStep(100.0),
                      Catch::Matchers::Contains("angular_step must be in [0.001, 3.14]"));
    CapturedLog log;
    CHECK_FALSE(planner.params().setParams({{"trials", "-1"}}));
    CHECK(planner.getTrials() == 8);
    CHECK_FALSE(planner.params().setParams({{"max_connector_steps", "1e3"}}));
    CHECK(planner.getMaxConnectorSteps() == 1000);
    CHECK_FALSE(planner.params().setParams({{"connector", "bogus"}}));
    CHECK(planner.getConnector() == "potential");
    CHECK(planner.params().setParams({{"angle_weight", "0.5"}, {"direct_start", "false"}}));
    CHECK(planner.getAngleWeight() == 0.5);
    CHECK_FALSE(planner.getDirectStart());
    CHECK_THAT(log.text(), Catch::Matchers::Contains("'trials'") && Catch::Matchers::Contains("'connector'"));
    CHECK_FALSE(planner.params().hasParam("ka"));
}
