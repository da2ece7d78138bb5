// trajectory.csv / trajectory.json (docs/smoothing.md).
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/TimeParameterization.h"
#include "ompl_formation/smoothing/TrajectoryWriter.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ompl_formation;

TEST_CASE("TrajectoryWriter writes whole files, or none", "[smoothing]")
{
    FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    TimeParameterization tp(setup.getFormationSpace());
    tp.configure(setup.getScenario());
    const Trajectory t = tp.compute(smoothing_test::simpleManeuverPath(setup));
    const std::filesystem::path dir =
        std::filesystem::path(FORMATION_BINARY_DIR) / "test_smoothing_writer_out";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    TrajectoryWriter writer(setup);
    SmoothingResult result;
    result.status = "test";
    result.fallback = "quote \" and backslash \\";
    writer.write(dir.string(), t, &result, "none");

    std::ifstream csv(dir / "trajectory.csv");
    std::string line;
    std::getline(csv, line);
    CHECK(line == "step,time,spacecraft,x,y,z,vx,vy,vz,qx,qy,qz,qw,wx,wy,wz,Tx,Ty,Tz,Mx,My,Mz");
    int rows = 0;
    std::string first;
    while (std::getline(csv, line))
        if (rows++ == 0)
            first = line;
    CHECK(rows == 46);  // K = 45 steps, one spacecraft
    // Step 0: at the start, at rest, identity attitude, zero rate; then the first push.
    CHECK(first.rfind("0,0,sc1,-9,-9,-9,0,0,0,0,0,0,1,0,0,0,", 0) == 0);

    std::ifstream in(dir / "trajectory.json");
    std::stringstream json;
    json << in.rdbuf();
    const std::string text = json.str();
    for (const char *key : {"\"format\": \"ompl_formation trajectory 1\"", "\"time_step\": 1",
                            "\"num_steps\": 45", "\"name\": \"sc1\"", "\"name\": \"sun_avoidance\"",
                            "\"true_margin\"", "\"fallback\": \"quote \\\" and backslash \\\\\"",
                            // The scenario's geometry, for the viewer (docs/viewer.md).
                            "\"lower\": [-12, -12, -12]", "\"upper\": [12, 12, 12]",
                            "\"collision_radius\": 0", "\"safety_margin\": 0.02"})
        CHECK(text.find(key) != std::string::npos);
    CHECK(!std::filesystem::exists(dir / "trajectory.json.partial"));

    CHECK_THROWS_AS(writer.write((dir / "missing").string(), t), std::runtime_error);
    CHECK(!std::filesystem::exists(dir / "missing"));
    CHECK_THROWS_AS(TrajectoryWriter({"a", "b"}).write(dir.string(), t), std::invalid_argument);
    std::filesystem::remove_all(dir);
}
