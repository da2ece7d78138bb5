// libFuzzer harness: scenario text (formation and plane files) through ScenarioLoader. Built with
// -fsanitize=fuzzer under clang (FORMATION_FUZZ), and always as a replay test over
// tests/fuzz/corpus/scenario (FuzzReplay.cpp).
#include "FuzzInput.h"

#include "ompl_formation/spaces/ScenarioLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using ompl_formation::ScenarioLoader;
    ompl_formation::fuzz::answer(data, size,
                                 [](const std::string &text) { ScenarioLoader::parse(text, "fuzz.yaml"); });
    return ompl_formation::fuzz::answer(
        data, size, [](const std::string &text) { ScenarioLoader::parsePlane(text, "fuzz.yaml"); });
}
