// libFuzzer harness: benchmark config text through BenchmarkConfig::parse (see ScenarioFuzzer.cpp).
#include "benchmark/BenchmarkConfig.h"
#include "ompl_formation/common/ScenarioError.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try
    {
        ompl_formation::apps::BenchmarkConfig::parse(std::string(reinterpret_cast<const char *>(data), size),
                                                     "fuzz.cfg");
    }
    catch (const ompl_formation::ScenarioError &)
    {
    }
    return 0;
}
