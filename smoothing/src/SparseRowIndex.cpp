#include "SparseRowIndex.h"

#include <cassert>

namespace ompl_formation
{
    SparseRowIndex::SparseRowIndex(const Eigen::SparseMatrix<double> &matrix)
        : start(matrix.rows() + 1, 0), entry(matrix.nonZeros()), column(matrix.nonZeros())
    {
        assert(matrix.isCompressed());
        const int *outer = matrix.outerIndexPtr();
        const int *inner = matrix.innerIndexPtr();
        for (Eigen::Index e = 0; e < matrix.nonZeros(); ++e)
            ++start[inner[e] + 1];
        for (Eigen::Index g = 0; g < matrix.rows(); ++g)
            start[g + 1] += start[g];
        std::vector<int> next(start.begin(), start.end() - 1);
        for (int j = 0; j < matrix.cols(); ++j)
            for (int e = outer[j]; e < outer[j + 1]; ++e)
            {
                const int slot = next[inner[e]]++;
                entry[slot] = e;
                column[slot] = j;
            }
    }
}  // namespace ompl_formation
