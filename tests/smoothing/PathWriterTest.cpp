// PathWriter: path.csv and path.json of a formation plan and of a plane plan (docs/smoothing.md).
#include "../common/TestFiles.h"
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/PathWriter.h"
#include "ompl_formation/spaces/PlaneConstraintModel.h"
#include "ompl_formation/spaces/PlaneSetup.h"

#include <ompl/base/goals/GoalState.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ompl_formation;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using test::occurrences;
using test::readText;

namespace
{
    fs::path freshDir(const std::string &name)
    {
        const fs::path dir = fs::path(FORMATION_BINARY_DIR) / "test_output" / "path_writer" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    std::vector<std::string> lines(const fs::path &file)
    {
        std::ifstream in(file);
        std::vector<std::string> out;
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }
}  // namespace

TEST_CASE("PathWriter writes a formation path: one CSV row per waypoint and spacecraft", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const auto path = smoothing_test::simpleManeuverPath(setup);  // start, two via points, goal
    const fs::path dir = freshDir("formation");
    PathWriter::write(setup, path, dir.string());
    const auto csv = lines(dir / "path.csv");
    REQUIRE(csv.size() == 1 + 4);  // header, 4 waypoints x 1 spacecraft
    CHECK(csv[0] == "waypoint,spacecraft,x,y,z,qx,qy,qz,qw");
    // simple_maneuver.yaml: sc1 starts at (-9, -9, -9) with the identity attitude; the first via point
    // is (-3, -3, -3).
    CHECK(csv[1] == "0,sc1,-9,-9,-9,0,0,0,1");
    CHECK(csv[2].rfind("1,sc1,-3,-3,-3,", 0) == 0);
    const std::string json = readText(dir / "path.json");
    CHECK_THAT(json, Contains("\"scenario\": \"simple_maneuver\"") && Contains("\"spacecraft\": [\"sc1\"]") &&
                         Contains("\"lower\": [-12, -12, -12]") && Contains("\"collision_radius\": 0"));
    CHECK(occurrences(json, "\"position\"") == 4);
    CHECK_FALSE(fs::exists(dir / "path.json.partial"));
    CHECK_THROWS_AS(PathWriter::write(setup, path, (dir / "missing").string()), std::runtime_error);
}

TEST_CASE("PathWriter writes a plane path with every ellipse's margins per waypoint", "[smoothing]")
{
    const PlaneSetup setup(
        ScenarioLoader::loadPlane(std::string(FORMATION_SOURCE_DIR) + "/scenarios/narrow_passage_2d.yaml"));
    REQUIRE(FormationSetup::of(setup) == nullptr);
    ompl::geometric::PathGeometric path(setup.getSpaceInformation());
    path.append(setup.getProblemDefinition()->getStartState(0));
    path.append(setup.getGoal()->as<ompl::base::GoalState>()->getState());
    const fs::path dir = freshDir("plane");
    PathWriter::write(setup, path, dir.string());
    // narrow_passage_2d.yaml: start (0, 0), goal (1, 1), two ellipses.
    CHECK(lines(dir / "path.csv") == std::vector<std::string>{"waypoint,x,y", "0,0,0", "1,1,1"});
    const std::string json = readText(dir / "path.json");
    CHECK_THAT(json,
               Contains("\"center\": [0.2, 0.44]") && Contains("\"name\": \"ellipse 1 at (0.8, 0.56)\""));
    CHECK(occurrences(json, "\"true_margin\"") == 2);
    // Eq. 3.4 at the start (0, 0): ((x - cx) / a)^2 + ((y - cy) / b)^2 - 1 for ellipse 0 (centre (0.2,
    // 0.44), semi-axes (0.5, 0.05)) is 0.16 + 77.44 - 1 = 76.6 and for ellipse 1 ((0.8, 0.56), same axes)
    // 2.56 + 125.44 - 1 = 127; the safe margin replaces 1 by (1 + s)^2 = 1.0404 (s = 0.02).
    const auto first = [&json](const std::string &key, std::size_t which)
    {
        std::size_t at = 0;
        for (std::size_t k = 0; k <= which; ++k)
            at = json.find("\"" + key + "\": [", at) + key.size() + 5;
        return std::stod(json.substr(at));
    };
    CHECK(first("true_margin", 0) == Approx(76.6));
    CHECK(first("true_margin", 1) == Approx(127.0));
    CHECK(first("safe_margin", 0) == Approx(76.6 + 1.0 - 1.0404));
    CHECK(occurrences(json, "\"safe_margin\"") == 2);
}
