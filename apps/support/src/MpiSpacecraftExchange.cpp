#include "MpiSpacecraftExchange.h"

#include "LauncherRanks.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>

#ifdef FORMATION_WITH_MPI
#include <mpi.h>
#endif

namespace ompl_formation::apps
{
#ifdef FORMATION_WITH_MPI
    std::shared_ptr<MpiSpacecraftExchange> MpiSpacecraftExchange::join(int &argc, char **&argv)
    {
        if (LauncherRanks::fromEnvironment().size <= 1)
            return nullptr;
        MPI_Init(&argc, &argv);
        int rank = 0, size = 1;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
        // A failing rank must not leave the others waiting in a collective forever.
        MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_ARE_FATAL);
        return std::shared_ptr<MpiSpacecraftExchange>(
            new MpiSpacecraftExchange(static_cast<unsigned int>(rank), static_cast<unsigned int>(size)));
    }

    MpiSpacecraftExchange::~MpiSpacecraftExchange()
    {
        MPI_Finalize();
    }

    void MpiSpacecraftExchange::allGather(std::vector<std::vector<double>> &blocks) const
    {
        // This rank's blocks, one after the other, then every rank's lengths and data.
        std::vector<int> lengths(blocks.size(), 0);
        std::vector<double> mine;
        for (std::size_t i = 0; i < blocks.size(); ++i)
            if (owns(static_cast<unsigned int>(i)))
            {
                lengths[i] = static_cast<int>(blocks[i].size());
                mine.insert(mine.end(), blocks[i].begin(), blocks[i].end());
            }
        MPI_Allreduce(MPI_IN_PLACE, lengths.data(), static_cast<int>(lengths.size()), MPI_INT, MPI_SUM,
                      MPI_COMM_WORLD);
        std::vector<int> counts(size_, 0), offsets(size_, 0);
        for (std::size_t i = 0; i < blocks.size(); ++i)
            counts[i % size_] += lengths[i];
        for (unsigned int r = 1; r < size_; ++r)
            offsets[r] = offsets[r - 1] + counts[r - 1];
        std::vector<double> all(static_cast<std::size_t>(offsets[size_ - 1] + counts[size_ - 1]));
        MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(),
                       offsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
        std::vector<int> at = offsets;
        for (std::size_t i = 0; i < blocks.size(); ++i)
        {
            const unsigned int owner = static_cast<unsigned int>(i % size_);
            const double *from = all.data() + at[owner];
            blocks[i].assign(from, from + lengths[i]);
            at[owner] += lengths[i];
        }
    }

    bool MpiSpacecraftExchange::any(bool flag) const
    {
        int value = flag ? 1 : 0;
        MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
        return value != 0;
    }

    bool MpiSpacecraftExchange::same(double value) const
    {
        // Bitwise: the smallest and the largest bit pattern of all ranks agree.
        long long bits = 0;
        static_assert(sizeof bits == sizeof value, "a double is 64 bits");
        std::memcpy(&bits, &value, sizeof bits);
        long long low = bits, high = bits;
        MPI_Allreduce(MPI_IN_PLACE, &low, 1, MPI_LONG_LONG, MPI_MIN, MPI_COMM_WORLD);
        MPI_Allreduce(MPI_IN_PLACE, &high, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
        return low == high;
    }

    void MpiSpacecraftExchange::abortAll(const std::string &message, int code) const
    {
        std::cerr << message << " (rank " << rank_ << " of " << size_ << "; ending every rank)" << std::endl;
        MPI_Abort(MPI_COMM_WORLD, code);
        std::_Exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] true if it did
    }
#else
    std::shared_ptr<MpiSpacecraftExchange> MpiSpacecraftExchange::join(int &, char **&)
    {
        if (LauncherRanks::fromEnvironment().size > 1)
            throw std::runtime_error(
                "started with several processes (mpirun), but this build has no MPI: "
                "each would compute and write the same result alone; run it once, "
                "or rebuild with MPI (FORMATION_WITH_MPI, libopenmpi-dev)");
        return nullptr;
    }

    MpiSpacecraftExchange::~MpiSpacecraftExchange() = default;

    void MpiSpacecraftExchange::allGather(std::vector<std::vector<double>> &) const {}

    bool MpiSpacecraftExchange::any(bool flag) const
    {
        return flag;
    }

    bool MpiSpacecraftExchange::same(double) const
    {
        return true;
    }

    void MpiSpacecraftExchange::abortAll(const std::string &message, int code) const
    {
        std::cerr << message << std::endl;
        std::_Exit(code);
    }
#endif
}  // namespace ompl_formation::apps
