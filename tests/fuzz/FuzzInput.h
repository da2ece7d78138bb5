#ifndef OMPL_FORMATION_TESTS_FUZZ_FUZZ_INPUT_
#define OMPL_FORMATION_TESTS_FUZZ_FUZZ_INPUT_

#include "ompl_formation/common/ScenarioError.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace ompl_formation::fuzz
{
    /** \brief What every harness does with one input: \a read (a loader) on its bytes as text. A
        ScenarioError is the expected answer to bad input; anything else escapes to libFuzzer (or
        FuzzReplay), which reports it as a defect. Returns 0, as LLVMFuzzerTestOneInput must. */
    template <class Read>
    int answer(const std::uint8_t *data, std::size_t size, Read read)
    {
        try
        {
            read(std::string(reinterpret_cast<const char *>(data), size));
        }
        catch (const ScenarioError &)
        {
        }
        return 0;
    }
}  // namespace ompl_formation::fuzz

#endif
