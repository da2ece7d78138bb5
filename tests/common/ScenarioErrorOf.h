// Test support shared by the loaders' tests: the message of the ScenarioError a parse throws.
#ifndef OMPL_FORMATION_TESTS_COMMON_SCENARIO_ERROR_OF_
#define OMPL_FORMATION_TESTS_COMMON_SCENARIO_ERROR_OF_

#include "ompl_formation/common/ScenarioError.h"

#include <catch2/catch.hpp>

#include <string>

namespace ompl_formation::test
{
    /** \brief The message of the ScenarioError that \a parse (a callable parsing \a input) throws; the
        test fails, showing \a input, if it throws none. */
    template <class Parse>
    std::string scenarioErrorOf(Parse parse, const std::string &input)
    {
        try
        {
            parse();
        }
        catch (const ScenarioError &e)
        {
            return e.what();
        }
        FAIL("no ScenarioError for:\n" << input);
        return "";
    }
}  // namespace ompl_formation::test

#endif
