#ifndef OMPL_FORMATION_SMOOTHING_SRC_SPARSE_ROW_INDEX_
#define OMPL_FORMATION_SMOOTHING_SRC_SPARSE_ROW_INDEX_

#include <Eigen/SparseCore>

#include <vector>

namespace ompl_formation
{
    /** \brief A compressed column-major sparse matrix read by rows (private): the entries of row g are
        slots start[g] .. start[g+1]-1, each with its value position in valuePtr() and its column, the
        columns increasing. InteriorPointQp and StageKktSolver assemble G' W G from it. */
    struct SparseRowIndex
    {
        /** \brief The index of compressed \a matrix. */
        explicit SparseRowIndex(const Eigen::SparseMatrix<double> &matrix);

        /** \brief Row g's first slot (rows + 1 entries). */
        std::vector<int> start;
        /** \brief Per slot, the value position of the entry. */
        std::vector<int> entry;
        /** \brief Per slot, the column of the entry. */
        std::vector<int> column;
    };
}  // namespace ompl_formation

#endif
