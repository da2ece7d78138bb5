// libFuzzer harness: optimal-control problem text through OcpScenarioLoader (see ScenarioFuzzer.cpp).
// The origin "fuzz.yaml" makes "name: fuzz" the only name that passes the stem check.
#include "FuzzInput.h"

#include "ompl_formation/ocp/OcpScenarioLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return ompl_formation::fuzz::answer(
        data, size,
        [](const std::string &text) { ompl_formation::ocp::OcpScenarioLoader::parse(text, "fuzz.yaml"); });
}
