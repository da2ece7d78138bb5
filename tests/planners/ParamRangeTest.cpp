// OMPL range suggestions read as the values a parameter accepts.
#include "ompl_formation/planners/ParamRange.h"

#include <catch2/catch.hpp>

using ompl_formation::ParamRange;

TEST_CASE("an interval of reals", "[params]")
{
    const ParamRange r("0.:1.:10000.");
    REQUIRE(r.isInterval());
    CHECK_FALSE(r.isIntegral());
    CHECK(r.lower() == 0.0);
    CHECK(r.upper() == 10000.0);
    CHECK(r.check("0").empty());
    CHECK(r.check("2.5e3").empty());
    CHECK(r.check("10000").empty());
    CHECK(r.check("-1") == "expected a number in [0, 10000], got '-1'");
    CHECK(r.check("10000.5") == "expected a number in [0, 10000], got '10000.5'");
    CHECK(r.check("abc") == "expected a number in [0, 10000], got 'abc'");
    CHECK_FALSE(r.check("5 ").empty());
    CHECK_FALSE(r.check("inf").empty());
    CHECK_FALSE(r.check("nan").empty());
    CHECK_FALSE(r.check("").empty());
}

TEST_CASE("an interval of integers", "[params]")
{
    const ParamRange r("1:1:1000");
    REQUIRE(r.isInterval());
    CHECK(r.isIntegral());
    CHECK(r.check("1").empty());
    CHECK(r.check("1000").empty());
    CHECK(r.check("0") == "expected an integer in [1, 1000], got '0'");
    CHECK(r.check("-1") == "expected an integer in [1, 1000], got '-1'");
    CHECK(r.check("1e3") == "expected an integer in [1, 1000], got '1e3'");
    CHECK(r.check("2.0") == "expected an integer in [1, 1000], got '2.0'");
    CHECK(r.check("99999999999999999999999") ==
          "expected an integer in [1, 1000], got '99999999999999999999999'");
    CHECK(ParamRange("8:1000").check("7") == "expected an integer in [8, 1000], got '7'");
}

TEST_CASE("a list of choices, and what is not checked", "[params]")
{
    const ParamRange r("direct,potential,random");
    REQUIRE(r.isChoice());
    CHECK(r.check("random").empty());
    CHECK(r.check("teleport") == "expected one of direct, potential, random, got 'teleport'");
    const ParamRange flag("0,1");
    CHECK(flag.check("1").empty());
    CHECK(flag.check("true").empty());
    CHECK_FALSE(flag.check("2").empty());
    CHECK(ParamRange("").check("anything").empty());
    CHECK(ParamRange("a:b:c").check("anything").empty());
}
