#ifndef OMPL_FORMATION_SMOOTHING_SPACECRAFT_EXCHANGE_
#define OMPL_FORMATION_SMOOTHING_SPACECRAFT_EXCHANGE_

#include <memory>
#include <vector>

namespace ompl_formation
{
    /** \brief How a smoother that solves one program per spacecraft shares them among cooperating
        processes (issue 15: the decomposition across MPI ranks). Process rank() of size() solves the
        programs of the spacecraft i with i mod size() == rank() (owns()); after each round allGather()
        hands every process every spacecraft's result, so that all of them take the same decisions on
        the same data and hold the same trajectory. Every method but rank(), size() and owns() is
        collective: every process calls it, in the same order.

        The library knows no message-passing system: a program implements this (formation-plan's
        MpiSpacecraftExchange, over MPI_COMM_WORLD). Without one a smoother runs in one process. */
    class SpacecraftExchange
    {
      public:
        virtual ~SpacecraftExchange() = default;

        /** \brief This process's rank, 0..size()-1. */
        virtual unsigned int rank() const = 0;
        /** \brief Number of cooperating processes, at least 1. */
        virtual unsigned int size() const = 0;
        /** \brief Whether spacecraft \a i is this process's to solve: i mod size() == rank(). */
        bool owns(unsigned int i) const { return i % size() == rank(); }

        /** \brief On entry blocks[i] holds item i's data for the items this process owns (owns(i): the
            spacecraft, or any other indexed work split the same way; any length, the others' entries
            are ignored); on return every entry holds its owner's data. */
        virtual void allGather(std::vector<std::vector<double>> &blocks) const = 0;
        /** \brief Whether \a flag is true in any process (a stop decision all must take together, such as
            a time limit read from each process's own clock). */
        virtual bool any(bool flag) const = 0;
        /** \brief Whether \a value is the same in every process (bitwise equal doubles). */
        virtual bool same(double value) const = 0;
    };

    /** \brief Shared handle; null: one process. */
    using SpacecraftExchangePtr = std::shared_ptr<const SpacecraftExchange>;
}  // namespace ompl_formation

#endif
