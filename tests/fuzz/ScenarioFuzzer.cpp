// libFuzzer harness: scenario text (formation and plane files) through ScenarioLoader. A ScenarioError
// is the expected answer to bad input; anything else that escapes (another exception, a crash, a
// sanitizer report) is a defect. Built with -fsanitize=fuzzer under clang (FORMATION_FUZZ), and
// always as a replay test over tests/fuzz/corpus/scenario (FuzzReplay.cpp).
#include "ompl_formation/common/ScenarioError.h"
#include "ompl_formation/spaces/ScenarioLoader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    for (const bool plane : {false, true})
    {
        try
        {
            if (plane)
                ompl_formation::ScenarioLoader::parsePlane(text, "fuzz.yaml");
            else
                ompl_formation::ScenarioLoader::parse(text, "fuzz.yaml");
        }
        catch (const ompl_formation::ScenarioError &)
        {
        }
    }
    return 0;
}
