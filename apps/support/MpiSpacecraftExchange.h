#ifndef OMPL_FORMATION_APPS_SUPPORT_MPI_SPACECRAFT_EXCHANGE_
#define OMPL_FORMATION_APPS_SUPPORT_MPI_SPACECRAFT_EXCHANGE_

#include "ompl_formation/smoothing/SpacecraftExchange.h"

#include <memory>
#include <string>
#include <vector>

namespace ompl_formation::apps
{
    /** \brief SpacecraftExchange over MPI_COMM_WORLD (issue 15: one smoothing shared by the ranks of
        `mpirun -np R formation-plan FILE`). It owns the process's MPI session: MPI_Init when made,
        MPI_Finalize when the last handle goes. */
    class MpiSpacecraftExchange : public SpacecraftExchange
    {
      public:
        /** \brief The exchange of a program started by a launcher with more than one process
            (LauncherRanks::fromEnvironment()), after MPI_Init; null for a single process, which then
            needs no MPI at all. \throws std::runtime_error if launched with several processes by a
            build without MPI (each would compute and write the same result on its own). */
        static std::shared_ptr<MpiSpacecraftExchange> join(int &argc, char **&argv);

        ~MpiSpacecraftExchange() override;
        MpiSpacecraftExchange(const MpiSpacecraftExchange &) = delete;
        MpiSpacecraftExchange &operator=(const MpiSpacecraftExchange &) = delete;

        unsigned int rank() const override { return rank_; }
        unsigned int size() const override { return size_; }
        void allGather(std::vector<std::vector<double>> &blocks) const override;
        bool any(bool flag) const override;
        bool same(double value) const override;

        /** \brief Prints \a message with this rank and ends every process of the job with exit code
            \a code (MPI_Abort): a rank that cannot go on must not leave the others waiting in a collective.
         */
        [[noreturn]] void abortAll(const std::string &message, int code) const;

      private:
        MpiSpacecraftExchange(unsigned int rank, unsigned int size) : rank_(rank), size_(size) {}

        unsigned int rank_, size_;
    };
}  // namespace ompl_formation::apps

#endif
