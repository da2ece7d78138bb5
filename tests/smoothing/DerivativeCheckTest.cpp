// Ipopt's own derivative checker (derivative_test first-order) on the smoother's NLP: constraint
// Jacobian and cost gradient against finite differences at the starting point, for both costs and
// with pointing and collision constraints (coupled maneuver) and a sun constraint (simple maneuver).
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

using namespace ompl_formation;

namespace
{
    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
            ++n;
        return n;
    }

    std::string derivativeReport(
        const std::string &scenario, CostType cost, const std::string &file,
        IpoptSmoother::Decomposition decomposition = IpoptSmoother::Decomposition::Joint,
        double trustRegion = std::numeric_limits<double>::infinity())
    {
        FormationSetup setup(smoothing_test::scenario(scenario));
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        const auto path = scenario == "simple_maneuver" ? smoothing_test::simpleManeuverPath(setup)
                                                        : smoothing_test::path(setup);
        IpoptSmoother smoother(setup);
        smoother.setCostType(cost);
        smoother.setMaxIterations(1);
        smoother.setDecomposition(decomposition);
        smoother.setMaxSweeps(1);
        if (std::isfinite(trustRegion))
        {
            smoother.setTrustRegion(trustRegion);
            smoother.setMaxRounds(1);
        }
        smoother.setMarginRetries(0);
        smoother.setStringOption("derivative_test", "first-order");
        smoother.setStringOption("derivative_test_print_all", "no");
        // Check at the starting point itself (a random perturbation could leave the unit sphere far).
        smoother.setNumericOption("point_perturbation_radius", 0.0);
        smoother.setNumericOption("derivative_test_tol", 1e-4);
        smoother.setStringOption("output_file", file);
        smoother.setIntegerOption("file_print_level", 5);
        smoother.smooth(tp.compute(path));
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }
}  // namespace

TEST_CASE("Ipopt derivative_test: no errors in the first derivatives", "[smoothing]")
{
    for (const char *scenario : {"simple_maneuver", "coupled_maneuver"})
        for (const CostType cost : {CostType::L1, CostType::Quadratic})
        {
            INFO(scenario << " " << costTypeName(cost));
            const std::string file = std::string(FORMATION_BINARY_DIR) + "/derivative_test_" + scenario +
                                     "_" + costTypeName(cost) + ".out";
            const std::string report = derivativeReport(scenario, cost, file);
            CHECK(report.find("Starting derivative checker") != std::string::npos);
            CHECK(report.find("No errors detected by derivative checker") != std::string::npos);
        }
}

TEST_CASE("Ipopt derivative_test on the per-spacecraft NLPs and on a screened trust-region NLP",
          "[smoothing]")
{
    // One NLP per spacecraft, the others fixed: their coordinates must drop out of every row.
    const std::string sweeps = derivativeReport(
        "coupled_maneuver", CostType::L1, std::string(FORMATION_BINARY_DIR) + "/derivative_test_sweeps.out",
        IpoptSmoother::Decomposition::PerSpacecraft);
    CHECK(count(sweeps, "Starting derivative checker") == 3);
    CHECK(count(sweeps, "No errors detected by derivative checker") == 3);
    // Screened rows and box bounds: the structure changes, the derivatives must not.
    const std::string screened =
        derivativeReport("coupled_maneuver", CostType::Quadratic,
                         std::string(FORMATION_BINARY_DIR) + "/derivative_test_screened.out",
                         IpoptSmoother::Decomposition::Joint, 1.0);
    CHECK(count(screened, "Starting derivative checker") == 1);
    CHECK(count(screened, "No errors detected by derivative checker") == 1);
}
