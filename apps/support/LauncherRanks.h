#ifndef OMPL_FORMATION_APPS_SUPPORT_LAUNCHER_RANKS_
#define OMPL_FORMATION_APPS_SUPPORT_LAUNCHER_RANKS_

namespace ompl_formation::apps
{
    /** \brief A process's place in a parallel job, as its launcher exported it. */
    struct LauncherRanks
    {
        /** \brief 0-based rank. */
        int rank{0};
        /** \brief Number of processes, at least 1. */
        int size{1};

        /** \brief From the first launcher whose pair of variables is set: mpirun (OMPI_COMM_WORLD_RANK
            and _SIZE), other PMI launchers (PMI_RANK, PMI_SIZE), Slurm's srun (SLURM_PROCID,
            SLURM_NTASKS); rank 0 of 1 when none is, or when the values are inconsistent. */
        static LauncherRanks fromEnvironment();
    };
}  // namespace ompl_formation::apps

#endif
