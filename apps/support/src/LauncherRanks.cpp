#include "LauncherRanks.h"

#include <cstdlib>

namespace ompl_formation::apps
{
    LauncherRanks LauncherRanks::fromEnvironment()
    {
        const char *pairs[][2] = {{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                  {"PMI_RANK", "PMI_SIZE"},
                                  {"SLURM_PROCID", "SLURM_NTASKS"}};
        for (const auto &p : pairs)
        {
            const char *r = std::getenv(p[0]), *s = std::getenv(p[1]);
            if (r == nullptr || s == nullptr)
                continue;
            const int rank = std::atoi(r), size = std::atoi(s);
            if (size >= 1 && rank >= 0 && rank < size)
                return {rank, size};
            break;
        }
        return {};
    }
}  // namespace ompl_formation::apps
