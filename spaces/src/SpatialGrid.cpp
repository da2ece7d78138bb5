#include "ompl_formation/spaces/SpatialGrid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ompl_formation
{
    namespace
    {
        std::int64_t cellIndex(double x, double cell)
        {
            return static_cast<std::int64_t>(std::floor(x / cell));
        }
    }  // namespace

    void SpatialGrid::closePairs(const std::vector<Eigen::AlignedBox3d> &boxes, double reach,
                                 std::vector<std::pair<unsigned int, unsigned int>> &pairs)
    {
        assert(reach > 0.0);
        pairs.clear();
        entries_.clear();
        const std::size_t n = boxes.size();
        if (n < 2)
            return;
        grown_.resize(n);
        Eigen::AlignedBox3d all;
        for (std::size_t i = 0; i < n; ++i)
        {
            assert(!boxes[i].isEmpty());
            grown_[i] = Eigen::AlignedBox3d(boxes[i].min().array() - 0.5 * reach,
                                            boxes[i].max().array() + 0.5 * reach);
            all.extend(grown_[i]);
        }
        // Widen the cells until the entries are linear in the boxes; a cell as wide as everything
        // holds every box once.
        const std::size_t limit = 27 * n + 64;
        cell_ = reach;
        while (true)
        {
            double count = 0.0;
            for (const auto &b : grown_)
            {
                double cells = 1.0;
                for (int a = 0; a < 3; ++a)
                    cells *=
                        static_cast<double>(cellIndex(b.max()[a], cell_) - cellIndex(b.min()[a], cell_) + 1);
                count += cells;
            }
            if (count <= static_cast<double>(limit) || cell_ >= all.sizes().maxCoeff())
                break;
            cell_ *= 2.0;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto &b = grown_[i];
            for (std::int64_t x = cellIndex(b.min().x(), cell_); x <= cellIndex(b.max().x(), cell_); ++x)
                for (std::int64_t y = cellIndex(b.min().y(), cell_); y <= cellIndex(b.max().y(), cell_); ++y)
                    for (std::int64_t z = cellIndex(b.min().z(), cell_); z <= cellIndex(b.max().z(), cell_);
                         ++z)
                        entries_.push_back({x, y, z, static_cast<unsigned int>(i)});
        }
        // Number the cells of the grid's range in (x, y, z) order when the count fits 62 bits: the
        // same order as comparing (x, y, z), by one key.
        std::int64_t low[3], span[3];
        for (int a = 0; a < 3; ++a)
        {
            low[a] = cellIndex(all.min()[a], cell_);
            span[a] = cellIndex(all.max()[a], cell_) - low[a] + 1;
        }
        const double cells =
            static_cast<double>(span[0]) * static_cast<double>(span[1]) * static_cast<double>(span[2]);
        if (cells < 4.0e18)
        {
            // Sort (key, box) pairs, half the size of the entries, and decode the cells after.
            const auto s1 = static_cast<std::uint64_t>(span[1]), s2 = static_cast<std::uint64_t>(span[2]);
            keyed_.resize(entries_.size());
            for (std::size_t q = 0; q < entries_.size(); ++q)
            {
                const Entry &e = entries_[q];
                keyed_[q] = {(static_cast<std::uint64_t>(e.x - low[0]) * s1 +
                              static_cast<std::uint64_t>(e.y - low[1])) *
                                     s2 +
                                 static_cast<std::uint64_t>(e.z - low[2]),
                             e.box};
            }
            std::sort(keyed_.begin(), keyed_.end());
            for (std::size_t q = 0; q < keyed_.size(); ++q)
            {
                const std::uint64_t key = keyed_[q].first;
                entries_[q] = {static_cast<std::int64_t>(key / s2 / s1) + low[0],
                               static_cast<std::int64_t>(key / s2 % s1) + low[1],
                               static_cast<std::int64_t>(key % s2) + low[2], keyed_[q].second};
            }
        }
        else
            std::sort(entries_.begin(), entries_.end());
        for (std::size_t first = 0; first < entries_.size();)
        {
            std::size_t last = first + 1;
            const Entry &e = entries_[first];
            while (last < entries_.size() && entries_[last].x == e.x && entries_[last].y == e.y &&
                   entries_[last].z == e.z)
                ++last;
            for (std::size_t a = first; a < last; ++a)
                for (std::size_t b = a + 1; b < last; ++b)
                {
                    const auto &ga = grown_[entries_[a].box];
                    const auto &gb = grown_[entries_[b].box];
                    // Grown boxes overlap (strictly) iff the L-infinity gap of the boxes is < reach.
                    if (((ga.min().array() - gb.max().array()) >= 0.0).any() ||
                        ((gb.min().array() - ga.max().array()) >= 0.0).any())
                        continue;
                    // Report the pair from the cell of the lower corner of the intersection only.
                    const Eigen::Vector3d corner = ga.min().cwiseMax(gb.min());
                    if (cellIndex(corner.x(), cell_) != e.x || cellIndex(corner.y(), cell_) != e.y ||
                        cellIndex(corner.z(), cell_) != e.z)
                        continue;
                    pairs.emplace_back(entries_[a].box, entries_[b].box);  // a < b within a cell: sorted
                }
            first = last;
        }
        std::sort(pairs.begin(), pairs.end());
    }
}  // namespace ompl_formation
