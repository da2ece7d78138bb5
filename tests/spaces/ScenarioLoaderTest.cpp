// Scenario files: every shipped file loads with valid endpoints; every kind of bad input is reported
// with its file, line and field.
#include "ompl_formation/spaces/FormationSetup.h"
#include "ompl_formation/spaces/PlaneSetup.h"
#include "ompl_formation/spaces/ScenarioLoader.h"

#include "../common/ScenarioErrorOf.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

using namespace ompl_formation;

namespace
{
    // Two spacecraft 10 apart; sc1 points its X axis at sc2 within 30 deg; the sun is along +z.
    const std::string valid = R"(name: pair
description: test pair
seed_reference: none
workspace: {lower: [-20, -20, -20], upper: [20, 20, 20]}
collision_radius: 2
inertial_vectors:
  sun: [0, 0, 1]
spacecraft:
  - name: sc1
    start: {position: [0, 0, 0]}
    goal: {position: [0, 5, 0], attitude: {axis: [0, 0, 1], angle_deg: 90}}
    instruments: {ranging: [1, 0, 0]}
  - name: sc2
    start: {position: [10, 0, 0], attitude: {quaternion: [0, 0, 0, 1]}}
    goal: {position: [0, 15, 0]}
constraints:
  - type: relative_stay_inside
    spacecraft: sc1
    instrument: ranging
    target_spacecraft: sc2
    angle_deg: 30
  - type: absolute_stay_outside
    spacecraft: sc1
    instrument: ranging
    target: sun
    angle_deg: 20
)";

    std::string replaced(const std::string &what, const std::string &with)
    {
        const auto at = valid.find(what);
        REQUIRE(at != std::string::npos);
        std::string s = valid;
        s.replace(at, what.size(), with);
        return s;
    }

    /** The message of the ScenarioError that parsing \a text throws. */
    std::string errorOf(const std::string &text)
    {
        return test::scenarioErrorOf([&] { ScenarioLoader::parse(text, "bad.yaml"); }, text);
    }
}  // namespace

TEST_CASE("a valid scenario loads", "[scenario]")
{
    const Scenario s = ScenarioLoader::parse(valid, "pair.yaml");
    REQUIRE(s.spacecraft.size() == 2);
    CHECK(s.pointing.size() == 2);
    CHECK(s.safetyMargin == Approx(0.02));
    CHECK(s.spacecraft[0].goalAttitude.w() == Approx(std::cos(M_PI / 4)));
    CHECK(s.buildConstraints().size() == 3);  // one pair + two pointing
}

TEST_CASE("the dynamics key: zoh by default, euler on request, nothing else", "[scenario]")
{
    using Catch::Matchers::Contains;
    CHECK(ScenarioLoader::parse(valid, "pair.yaml").dynamics == Scenario::Dynamics::Zoh);
    CHECK(ScenarioLoader::parse(replaced("collision_radius: 2", "collision_radius: 2\ndynamics: euler"),
                                "e.yaml")
              .dynamics == Scenario::Dynamics::Euler);
    CHECK(
        ScenarioLoader::parse(replaced("collision_radius: 2", "collision_radius: 2\ndynamics: zoh"), "z.yaml")
            .dynamics == Scenario::Dynamics::Zoh);
    CHECK_THAT(errorOf(replaced("collision_radius: 2", "collision_radius: 2\ndynamics: rk4")),
               Contains("bad.yaml:6: field 'dynamics': expected zoh or euler, got 'rk4'"));
}

TEST_CASE("bad scenario files name file, line and field", "[scenario]")
{
    using Catch::Matchers::Contains;
    CHECK_THAT(errorOf("name: [unclosed\n"), Contains("bad.yaml:") && Contains("malformed YAML"));
    CHECK_THAT(errorOf(replaced("seed_reference: none\n", "")),
               Contains("bad.yaml:1: field 'seed_reference': missing required field"));
    CHECK_THAT(errorOf(replaced("collision_radius: 2", "colision_radius: 2")),
               Contains("bad.yaml:5: field 'colision_radius': unknown field"));
    CHECK_THAT(
        errorOf(replaced("relative_stay_inside", "relative_stay_near")),
        Contains("bad.yaml:17: field 'constraints[0].type': unknown constraint type 'relative_stay_near'"));
    CHECK_THAT(errorOf(replaced("target_spacecraft: sc2", "target_spacecraft: sc9")),
               Contains("bad.yaml:20: field 'constraints[0].target_spacecraft': unknown spacecraft 'sc9'"));
    CHECK_THAT(errorOf(replaced("instrument: ranging\n    target_spacecraft",
                                "instrument: laser\n    target_spacecraft")),
               Contains("bad.yaml:19: field 'constraints[0].instrument': unknown instrument 'laser'"));
    CHECK_THAT(
        errorOf(replaced("quaternion: [0, 0, 0, 1]", "quaternion: [0, 0, 0, 0]")),
        Contains(
            "bad.yaml:14: field 'spacecraft[1].start.attitude.quaternion': expected a non-zero quaternion"));
    CHECK_THAT(errorOf(replaced("collision_radius: 2", "collision_radius: -1")),
               Contains("bad.yaml:5: field 'collision_radius': got -1, expected a non-negative radius"));
    CHECK_THAT(
        errorOf(replaced("angle_deg: 30", "angle_deg: 190")),
        Contains("bad.yaml:21: field 'constraints[0].angle_deg': got 190, expected an angle in [0, 180]"));
    CHECK_THAT(errorOf(replaced("target: sun", "target: moon")),
               Contains("field 'constraints[1].target': unknown inertial vector 'moon'"));
    // A start that violates a constraint: sc2 off the ranging cone (45 deg > 30 deg * 0.98).
    CHECK_THAT(
        errorOf(replaced("position: [10, 0, 0]", "position: [10, 10, 0]")),
        Contains(
            "bad.yaml:17: field 'constraints[0]': the start violates 'relative_stay_inside sc1.ranging -> "
            "sc2 (30 deg)' by 0.164"));
    CHECK_THAT(errorOf(replaced("position: [10, 0, 0]", "position: [1, 0, 0]")),
               Contains("the start violates 'collision sc1-sc2 (R 2)' by 1.04"));
    CHECK_THAT(
        errorOf(replaced("position: [0, 15, 0]", "position: [0, 25, 0]")),
        Contains("bad.yaml:15: field 'spacecraft[1].goal.position': the goal position of 'sc2' is outside"));
}

TEST_CASE("a missing file is reported", "[scenario]")
{
    CHECK_THROWS_WITH(ScenarioLoader::load("/nonexistent/x.yaml"),
                      Catch::Matchers::Contains("cannot open the file"));
}

TEST_CASE("every shipped scenario loads and its start and goal are valid", "[scenario]")
{
    namespace fs = std::filesystem;
    int count = 0, planes = 0;
    for (const auto &entry : fs::directory_iterator(fs::path(FORMATION_SOURCE_DIR) / "scenarios"))
    {
        if (entry.path().extension() != ".yaml")
            continue;
        INFO(entry.path());
        if (ScenarioLoader::kindOf(entry.path().string()) == "plane")
        {
            PlaneScenario plane;
            REQUIRE_NOTHROW(plane = ScenarioLoader::loadPlane(entry.path().string()));
            CHECK(plane.name == entry.path().stem().string());
            PlaneSetup setup(plane);
            setup.setup();
            CHECK(setup.getSpaceInformation()->isValid(setup.getProblemDefinition()->getStartState(0)));
            ++planes;
            continue;
        }
        Scenario s;
        REQUIRE_NOTHROW(s = ScenarioLoader::load(entry.path().string()));
        CHECK(s.name == entry.path().stem().string());
        FormationSetup setup(s);
        setup.setup();
        CHECK(setup.getSpaceInformation()->isValid(setup.getProblemDefinition()->getStartState(0)));
        ompl::base::ScopedState<> goal(setup.getStateSpace());
        setup.configuration(true, goal.get());
        CHECK(setup.getSpaceInformation()->isValid(goal.get()));
        ++count;
    }
    CHECK(count >= 23);
    CHECK(planes == 2);
}

TEST_CASE("plane files (seed 3.3) load and report their errors", "[scenario]")
{
    using Catch::Matchers::Contains;
    const std::string plane = R"(kind: plane
name: p
description: d
seed_reference: s
workspace: {lower: [0, 0], upper: [1, 1]}
start: [0, 0]
goal: [1, 1]
ellipses:
  - {center: [0.5, 0.5], axes: [0.2, 0.1]}
)";
    const PlaneScenario p = ScenarioLoader::parsePlane(plane, "p.yaml");
    REQUIRE(p.ellipses.size() == 1);
    CHECK(p.ellipses[0].axes.x() == Approx(0.2));
    const auto bad = [&](const std::string &what, const std::string &with)
    {
        std::string s = plane;
        s.replace(s.find(what), what.size(), with);
        return test::scenarioErrorOf([&] { ScenarioLoader::parsePlane(s, "p.yaml"); }, s);
    };
    CHECK_THAT(bad("axes: [0.2, 0.1]", "axes: [0.2, -0.1]"),
               Contains("p.yaml:9: field 'ellipses[0].axes': expected positive semi-axes"));
    CHECK_THAT(bad("goal: [1, 1]", "goal: [0.5, 0.55]"),
               Contains("p.yaml:9: field 'ellipses[0]': the goal violates 'ellipse 0 at (0.5, 0.5)'"));
    CHECK_THAT(bad("goal: [1, 1]", "goal: [2, 1]"),
               Contains("p.yaml:7: field 'goal': expected a point inside"));
    CHECK_THAT(bad("kind: plane", "kind: plain"), Contains("p.yaml:1: field 'kind': expected 'plane'"));
}

TEST_CASE("a key given twice is an error naming both lines", "[scenario][hostile]")
{
    CHECK_THAT(errorOf(replaced("collision_radius: 2\n", "collision_radius: 2\ncollision_radius: 5\n")),
               Catch::Matchers::Contains(
                   "bad.yaml:6: field 'collision_radius': duplicate key (first given on line 5)"));
    // Nested maps too.
    CHECK_THAT(errorOf(replaced("sun: [0, 0, 1]", "sun: [0, 0, 1]\n  sun: [1, 0, 0]")),
               Catch::Matchers::Contains("bad.yaml:8: field 'sun': duplicate key (first given on line 7)"));
}

TEST_CASE("a second YAML document is an error, not ignored", "[scenario][hostile]")
{
    CHECK_THAT(errorOf(valid + "---\nname: other\n"),
               Catch::Matchers::Contains("expected one YAML document, got more"));
}

TEST_CASE("input on which yaml-cpp yields documents without end is an error, not an out-of-memory",
          "[scenario][hostile]")
{
    // Found by fuzz_run_scenario under make sanitize (tests/fuzz/corpus/scenario/endless_documents.yaml):
    // YAML::LoadAll grew past 2 GB on these three bytes.
    CHECK_THAT(errorOf(std::string(",\x01\x02")),
               Catch::Matchers::Contains("expected one YAML document, got more"));
}

TEST_CASE("a non-scalar key is an error, not a crash", "[scenario][hostile]")
{
    CHECK_THAT(errorOf("[]: 1\n"), Catch::Matchers::Contains("bad.yaml:1: expected a plain text key"));
    CHECK_THAT(errorOf(replaced("sun: [0, 0, 1]", "? [a, b]\n  : [0, 0, 1]")),
               Catch::Matchers::Contains("expected a plain text key"));
}

TEST_CASE("aliases that expand without bound are refused", "[scenario][hostile]")
{
    // Each level doubles: 2^40 nodes from a few hundred bytes.
    std::string laughs = "a0: &a0 [x, x]\n";
    for (int i = 1; i <= 40; ++i)
        laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) +
                  ", *a" + std::to_string(i - 1) + "]\n";
    CHECK_THAT(errorOf(laughs), Catch::Matchers::Contains("YAML aliases expand to more nodes"));
}

TEST_CASE("spacecraft names that would break CSV or JSON are refused", "[scenario][hostile]")
{
    using Catch::Matchers::Contains;
    CHECK_THAT(errorOf(replaced("- name: sc1", "- name: \"sc,\\\"1\"")),
               Contains("bad.yaml:9: field 'spacecraft[0].name': expected a non-empty name without commas"));
    CHECK_THAT(errorOf(replaced("- name: sc1", "- name: \"sc\\n1\"")),
               Contains("field 'spacecraft[0].name'"));
    CHECK_THAT(errorOf(replaced("- name: sc1", "- name: \"sc\\x01\"")),
               Contains("expected text without control characters"));
    CHECK_THAT(errorOf(replaced("description: test pair", "description: \"\xff\xfe\"")),
               Contains("field 'description': expected UTF-8 text"));
}

TEST_CASE("planner time limits are positive, finite and at most 1e6 s", "[scenario][hostile]")
{
    using Catch::Matchers::Contains;
    // 0 used to pass the loader and fail later as "--time-limit must be positive", without the place.
    CHECK_THAT(errorOf(valid + "planner: {time_limit: 0}\n"),
               Contains("field 'planner.time_limit': got 0, expected a positive time of at most 1e6"));
    // 1e308 used to overflow the deadline, so that planning stopped at once.
    CHECK_THAT(errorOf(valid + "planner: {time_limit: 1e308}\n"),
               Contains("field 'planner.time_limit': got 1e+308"));
    CHECK_THAT(errorOf(valid + "planner: {time_limit: .inf}\n"),
               Contains("field 'planner.time_limit': expected a number"));
    CHECK(ScenarioLoader::parse(valid + "planner: {time_limit: 1e6}\n", "ok.yaml").planner.timeLimit == 1e6);
}

TEST_CASE("planner seeds are in [1, 2^32 - 1], so the recorded seed is the one that ran",
          "[scenario][hostile]")
{
    using Catch::Matchers::Contains;
    CHECK_THAT(errorOf(valid + "planner: {seed: 0}\n"),
               Contains("field 'planner.seed': expected an integer in [1, 4294967295]"));
    CHECK_THAT(errorOf(valid + "planner: {seed: 4294967296}\n"), Contains("field 'planner.seed'"));
    CHECK_THAT(errorOf(valid + "planner: {seed: -1}\n"), Contains("field 'planner.seed'"));
    CHECK(ScenarioLoader::parse(valid + "planner: {seed: 4294967295}\n", "ok.yaml").planner.seed ==
          4294967295ul);
}

TEST_CASE("the smoother's step count is checked when the file is read", "[scenario][hostile]")
{
    using Catch::Matchers::Contains;
    // T / dT = 1e7 steps: 5.5 GB and a float-cast overflow before this check.
    CHECK_THAT(
        errorOf(valid + "smoother: {total_time: 45, time_step: 4.5e-6}\n"),
        Contains(
            "field 'smoother.time_step': total_time / time_step gives 1e+07 steps; expected 2 to 100000"));
    // dT > T used to fail after planning, with files written.
    CHECK_THAT(errorOf(valid + "smoother: {total_time: 1, time_step: 2}\n"),
               Contains("field 'smoother.time_step': total_time / time_step gives 1 steps"));
    // Only dT: a straight crossing of the 69.3-long diagonal at speed 1 must fit.
    CHECK_THAT(errorOf(valid + "smoother: {time_step: 1e-4}\n"),
               Contains("field 'smoother.time_step': expected a time step"));
    const Scenario ok =
        ScenarioLoader::parse(valid + "smoother: {total_time: 100000, time_step: 1}\n", "ok.yaml");
    CHECK(*ok.smoother.totalTime == 100000.0);
}

TEST_CASE("a huge quaternion is normalized without overflow", "[scenario][hostile]")
{
    // ||[1e308, 1e308, 0, 0]|| overflows to inf; the attitude is a 180 deg turn about [1, 1, 0].
    const Scenario sc = ScenarioLoader::parse(
        replaced("quaternion: [0, 0, 0, 1]", "quaternion: [1e308, 1e308, 0, 0]"), "q.yaml");
    const Eigen::Quaterniond &q = sc.spacecraft[1].startAttitude;
    CHECK(q.x() == Approx(std::sqrt(0.5)));
    CHECK(q.y() == Approx(std::sqrt(0.5)));
    CHECK(q.w() == Approx(0.0).margin(1e-15));
    // And a direction: [1e308, 1e308, 0] is [1, 1, 0] / sqrt(2).
    const Scenario d = ScenarioLoader::parse(replaced("sun: [0, 0, 1]", "sun: [1e308, 1e308, 0]"), "d.yaml");
    CHECK(d.pointing[1].inertialVector.x() == Approx(std::sqrt(0.5)));
}

TEST_CASE("a workspace beyond +-1e12 is refused with the place", "[scenario][hostile]")
{
    CHECK_THAT(
        errorOf(replaced("lower: [-20, -20, -20], upper: [20, 20, 20]",
                         "lower: [-1e308, -20, -20], upper: [1e308, 20, 20]")),
        Catch::Matchers::Contains("bad.yaml:4: field 'workspace.lower': expected coordinates within +-1e12"));
}

TEST_CASE("directories, devices and oversized files are refused as scenario files", "[scenario][hostile]")
{
    using Catch::Matchers::Contains;
    CHECK_THROWS_WITH(ScenarioLoader::load(FORMATION_SOURCE_DIR),
                      Contains("expected a file, got a directory"));
    // /dev/zero used to be read to 4.2 GB, then std::bad_alloc.
    CHECK_THROWS_WITH(ScenarioLoader::load("/dev/zero"), Contains("/dev/zero: expected a regular file"));
}
