#ifndef OMPL_FORMATION_SPACES_SPATIAL_GRID_
#define OMPL_FORMATION_SPACES_SPATIAL_GRID_

#include <Eigen/Geometry>

#include <cstdint>
#include <utility>
#include <vector>

namespace ompl_formation
{
    /** \brief A uniform grid over axis-aligned boxes (one per spacecraft: its position, or the box
        its position sweeps along a motion) that finds the pairs of boxes closer than a reach
        without looking at all N (N - 1) / 2 pairs (issue 19's screening).

        closePairs() reports every pair whose boxes' L-infinity gap, max over the axes of the
        distance between the two intervals, is below the reach. The Euclidean distance of any two
        points of the boxes is at least that gap, so a pair left out has every point of one box at
        least \a reach away from every point of the other: the conservative screen that
        FormationConstraintModel builds on (the bounds are in docs/constraints.md).

        Each box, grown by reach / 2 on every side, is entered in the cells it overlaps; two grown
        boxes that overlap share the cell holding the lower corner of their intersection, and the
        pair is reported from that cell only. Cells are at least the reach wide and are widened
        until the entries are at most 27 per box plus 64, so memory is linear in the number of
        boxes whatever their sizes. Not thread-safe (each thread keeps its own grid). */
    class SpatialGrid
    {
      public:
        /** \brief Appends to \a pairs (cleared first) every pair (i, j), i < j, of \a boxes whose
            L-infinity gap is below \a reach (> 0, length units), sorted by (i, j). Empty boxes are
            not allowed. */
        void closePairs(const std::vector<Eigen::AlignedBox3d> &boxes, double reach,
                        std::vector<std::pair<unsigned int, unsigned int>> &pairs);

        /** \brief Cell entries made by the last closePairs() (at most 27 per box plus 64). */
        std::size_t getEntryCount() const { return entries_.size(); }

        /** \brief Cell width of the last closePairs() (>= its reach). */
        double getCellSize() const { return cell_; }

      private:
        /** \brief One box entered in one cell. */
        struct Entry
        {
            std::int64_t x, y, z;
            unsigned int box;
            bool operator<(const Entry &o) const
            {
                return x != o.x ? x < o.x : y != o.y ? y < o.y : z != o.z ? z < o.z : box < o.box;
            }
        };

        std::vector<Entry> entries_;
        /** \brief The entries as (cell number in (x, y, z) order, box) while sorting, when the grid's
            cells can be numbered in 62 bits: one integer comparison instead of four. */
        std::vector<std::pair<std::uint64_t, unsigned int>> keyed_;
        std::vector<Eigen::AlignedBox3d> grown_;
        double cell_{0.0};
    };
}  // namespace ompl_formation

#endif
