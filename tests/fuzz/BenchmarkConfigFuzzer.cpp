// libFuzzer harness: benchmark config text through BenchmarkConfig::parse (see ScenarioFuzzer.cpp).
#include "FuzzInput.h"

#include "benchmark/BenchmarkConfig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return ompl_formation::fuzz::answer(data, size,
                                        [](const std::string &text)
                                        { ompl_formation::apps::BenchmarkConfig::parse(text, "fuzz.cfg"); });
}
