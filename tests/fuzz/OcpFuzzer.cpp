// libFuzzer harness: optimal-control problem text through OcpScenarioLoader (see ScenarioFuzzer.cpp).
// The origin "fuzz.yaml" makes "name: fuzz" the only name that passes the stem check.
#include "ompl_formation/common/ScenarioError.h"
#include "ompl_formation/ocp/OcpScenarioLoader.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try
    {
        ompl_formation::ocp::OcpScenarioLoader::parse(std::string(reinterpret_cast<const char *>(data), size),
                                                      "fuzz.yaml");
    }
    catch (const ompl_formation::ScenarioError &)
    {
    }
    return 0;
}
