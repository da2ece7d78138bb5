// The grid behind the pair screens: exactly the pairs whose boxes are closer than the reach (in the
// L-infinity gap), and entries linear in the boxes whatever their sizes.
#include "ompl_formation/spaces/SpatialGrid.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <algorithm>

using ompl_formation::SpatialGrid;

namespace
{
    double gap(const Eigen::AlignedBox3d &a, const Eigen::AlignedBox3d &b)
    {
        double g = 0.0;
        for (int k = 0; k < 3; ++k)
            g = std::max({g, a.min()[k] - b.max()[k], b.min()[k] - a.max()[k]});
        return g;
    }

    std::vector<std::pair<unsigned int, unsigned int>> bruteForce(
        const std::vector<Eigen::AlignedBox3d> &boxes, double reach)
    {
        std::vector<std::pair<unsigned int, unsigned int>> out;
        for (unsigned int i = 0; i < boxes.size(); ++i)
            for (unsigned int j = i + 1; j < boxes.size(); ++j)
                if (gap(boxes[i], boxes[j]) < reach)
                    out.emplace_back(i, j);
        return out;
    }
}  // namespace

TEST_CASE("two points: kept just inside the reach, left out at it", "[grid]")
{
    SpatialGrid grid;
    std::vector<std::pair<unsigned int, unsigned int>> pairs;
    const Eigen::Vector3d a(0.3, -1.0, 2.0);
    for (const double d : {0.999, 1.0, 1.001})
    {
        const std::vector<Eigen::AlignedBox3d> boxes{
            Eigen::AlignedBox3d(a), Eigen::AlignedBox3d(Eigen::Vector3d(a + Eigen::Vector3d(0, d, 0)))};
        grid.closePairs(boxes, 1.0, pairs);
        INFO("distance " << d);
        CHECK(pairs.size() == (d < 1.0 ? 1u : 0u));
    }
    // Diagonal: the L-infinity gap (0.8) is below the reach even though the distance (1.39) is not;
    // kept, which is conservative.
    const std::vector<Eigen::AlignedBox3d> diagonal{Eigen::AlignedBox3d(Eigen::Vector3d::Zero()),
                                                    Eigen::AlignedBox3d(Eigen::Vector3d(0.8, 0.8, 0.8))};
    grid.closePairs(diagonal, 1.0, pairs);
    CHECK(pairs.size() == 1u);
}

TEST_CASE("random boxes: the pairs of the brute force, each once, sorted", "[grid]")
{
    ompl::RNG rng(7);
    SpatialGrid grid;
    std::vector<std::pair<unsigned int, unsigned int>> pairs;
    for (int trial = 0; trial < 20; ++trial)
    {
        const unsigned int n = 50 + 10 * trial;
        std::vector<Eigen::AlignedBox3d> boxes;
        for (unsigned int i = 0; i < n; ++i)
        {
            const Eigen::Vector3d c(rng.uniformReal(-20, 20), rng.uniformReal(-20, 20),
                                    rng.uniformReal(-20, 20));
            // Points, small boxes and now and then a long motion's box.
            const double size = trial % 3 == 0 ? 0.0 : rng.uniformReal(0.0, i % 17 == 0 ? 30.0 : 1.0);
            boxes.emplace_back(c, c + Eigen::Vector3d::Constant(size));
        }
        const double reach = 0.5 + 0.25 * (trial % 5);
        grid.closePairs(boxes, reach, pairs);
        INFO("trial " << trial);
        CHECK(pairs == bruteForce(boxes, reach));
        CHECK(grid.getEntryCount() <= 27 * n + 64);
    }
}

TEST_CASE("boxes far larger than the reach: entries stay linear in the boxes", "[grid]")
{
    SpatialGrid grid;
    std::vector<std::pair<unsigned int, unsigned int>> pairs;
    std::vector<Eigen::AlignedBox3d> boxes;
    for (unsigned int i = 0; i < 200; ++i)
        boxes.emplace_back(Eigen::Vector3d(i, 0, 0), Eigen::Vector3d(i + 100.0, 100.0, 100.0));
    grid.closePairs(boxes, 0.01, pairs);
    CHECK(grid.getEntryCount() <= 27 * boxes.size() + 64);
    CHECK(grid.getCellSize() > 0.01);
    CHECK(pairs == bruteForce(boxes, 0.01));  // boxes at most 100 apart in x overlap
}

TEST_CASE("cells too many to number in one key: the same pairs", "[grid]")
{
    // Points 2e9 apart with a reach of 0.01: some 1e34 cells span the grid, beyond one 64-bit key,
    // so the entries are sorted by their three cell indices instead; close pairs at both ends.
    ompl::RNG rng(8);
    std::vector<Eigen::AlignedBox3d> boxes;
    for (int i = 0; i < 40; ++i)
    {
        const double side = i % 2 == 0 ? -1e9 : 1e9;
        const Eigen::Vector3d c(side + rng.uniformReal(0, 0.04), side + rng.uniformReal(0, 0.04),
                                side + rng.uniformReal(0, 0.04));
        boxes.emplace_back(c);
    }
    SpatialGrid grid;
    std::vector<std::pair<unsigned int, unsigned int>> pairs;
    grid.closePairs(boxes, 0.01, pairs);
    CHECK(!pairs.empty());
    CHECK(pairs.size() < 20u * 19u);  // not every pair of a side
    CHECK(pairs == bruteForce(boxes, 0.01));
}
