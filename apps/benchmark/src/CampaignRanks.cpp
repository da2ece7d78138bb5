#include "benchmark/CampaignRanks.h"

#include "LauncherRanks.h"

#include <filesystem>

#ifdef FORMATION_WITH_MPI
#include <mpi.h>
#endif

namespace ompl_formation::apps
{
    CampaignRanks::CampaignRanks(int &argc, char **&argv)
    {
#ifdef FORMATION_WITH_MPI
        MPI_Init(&argc, &argv);
        mpi_ = true;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
        (void)argc;
        (void)argv;
        const LauncherRanks launched = LauncherRanks::fromEnvironment();
        rank_ = launched.rank;
        size_ = launched.size;
#endif
        if (size_ < 1 || rank_ < 0 || rank_ >= size_)
            rank_ = 0, size_ = 1;
    }

    CampaignRanks::~CampaignRanks()
    {
#ifdef FORMATION_WITH_MPI
        if (mpi_)
            MPI_Finalize();
#endif
    }

    std::string CampaignRanks::logFor(const std::string &log) const
    {
        if (size_ == 1)
            return log;
        const std::filesystem::path p(log);
        return (p.parent_path() /
                (p.stem().string() + ".rank" + std::to_string(rank_) + p.extension().string()))
            .string();
    }
}  // namespace ompl_formation::apps
