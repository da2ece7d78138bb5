// SmootherRegistry: the smoothers by name that formation-plan's --smoother and PathSmoothing choose from.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/IpoptSmoother.h"
#include "ompl_formation/smoothing/SmootherRegistry.h"

#include <catch2/catch.hpp>

using namespace ompl_formation;
using Catch::Matchers::Contains;

TEST_CASE("SmootherRegistry::standard holds ipopt and slp, each making its smoother", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const SmootherRegistry &registry = SmootherRegistry::standard();
    CHECK(registry.names() == std::vector<std::string>{"ipopt", "slp"});
    for (const std::string &name : registry.names())
    {
        INFO(name);
        CHECK(registry.has(name));
        CHECK_FALSE(registry.description(name).empty());
        CHECK(registry.allocate(name, setup)->getName() == name);
    }
    CHECK_FALSE(registry.has("none"));
    CHECK_THROWS_WITH(registry.allocate("scp", setup), "unknown smoother 'scp': expected one of ipopt, slp");
    CHECK_THROWS_AS(registry.description("scp"), std::invalid_argument);
}

TEST_CASE("SmootherRegistry: only a program that owns its process gets Ipopt's retained heap", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    const auto library = SmootherRegistry::standard().allocate("ipopt", setup);
    const auto program = SmootherRegistry::standard().allocate("ipopt", setup, true);
    CHECK_FALSE(dynamic_cast<const IpoptSmoother &>(*library).getSolverOptions().retainHeap);
    CHECK(dynamic_cast<const IpoptSmoother &>(*program).getSolverOptions().retainHeap);
}

TEST_CASE("SmootherRegistry: a smoother is one entry; names are checked", "[smoothing]")
{
    const FormationSetup setup(smoothing_test::scenario("simple_maneuver"));
    SmootherRegistry registry;
    CHECK(registry.names().empty());
    CHECK_THROWS_WITH(registry.allocate("ipopt", setup), Contains("(none registered)"));
    bool owned = false;
    const SmootherRegistry::Factory factory = [&owned](const FormationSetup &s, bool ownsProcess)
    {
        owned = ownsProcess;
        return std::make_unique<smoothing_test::Unchanged>(s);
    };
    registry.add("unchanged", "hands back its input", factory);
    registry.add("b-2_", "also", factory);
    CHECK(registry.names() == std::vector<std::string>{"b-2_", "unchanged"});
    CHECK(registry.description("unchanged") == "hands back its input");
    CHECK(registry.allocate("unchanged", setup, true)->getName() == "unchanged");
    CHECK(owned);
    // Added again: replaced, not listed twice.
    registry.add("unchanged", "replaced", factory);
    CHECK(registry.names().size() == 2);
    CHECK(registry.description("unchanged") == "replaced");
    for (const char *bad : {"none", "", "Upper", "with space", "a.b"})
    {
        INFO(bad);
        CHECK_THROWS_WITH(registry.add(bad, "x", factory), Contains("expected a name of lower case letters"));
    }
    CHECK_THROWS_WITH(registry.add("empty", "x", nullptr), Contains("needs a factory"));
}
