#ifndef OMPL_FORMATION_SMOOTHING_SRC_SPACECRAFT_BLOCKS_
#define OMPL_FORMATION_SMOOTHING_SRC_SPACECRAFT_BLOCKS_

#include "ompl_formation/smoothing/Trajectory.h"

#include <cstddef>
#include <vector>

namespace ompl_formation
{
    /** \brief Doubles per sample in appendSamples(): position, velocity, attitude (x, y, z, w), rate,
        force, torque. */
    constexpr std::size_t sampleDoubles = 19;

    /** \brief Appends the K + 1 samples of spacecraft \a i of \a t to \a block (SpacecraftExchange's
        per-spacecraft data), sampleDoubles each. */
    inline void appendSamples(const Trajectory &t, unsigned int i, std::vector<double> &block)
    {
        for (unsigned int k = 0; k <= t.numSteps(); ++k)
        {
            const SpacecraftSample &s = t.at(k, i);
            const Eigen::Vector4d &q = s.attitude.coeffs();
            for (const Eigen::Vector3d *v : {&s.position, &s.velocity})
                block.insert(block.end(), v->data(), v->data() + 3);
            block.insert(block.end(), q.data(), q.data() + 4);
            for (const Eigen::Vector3d *v : {&s.rate, &s.force, &s.torque})
                block.insert(block.end(), v->data(), v->data() + 3);
        }
    }

    /** \brief The inverse of appendSamples(): spacecraft \a i of \a t from the doubles at \a data. */
    inline void readSamples(const double *data, Trajectory &t, unsigned int i)
    {
        for (unsigned int k = 0; k <= t.numSteps(); ++k, data += sampleDoubles)
        {
            SpacecraftSample &s = t.at(k, i);
            s.position = Eigen::Vector3d(data);
            s.velocity = Eigen::Vector3d(data + 3);
            s.attitude.coeffs() = Eigen::Vector4d(data + 6);
            s.rate = Eigen::Vector3d(data + 10);
            s.force = Eigen::Vector3d(data + 13);
            s.torque = Eigen::Vector3d(data + 16);
        }
    }

    /** \brief A weighted sum of every sample of \a t: equal trajectories give bitwise equal sums, so
        processes can check that they start from the same one (SpacecraftExchange::same()). */
    inline double checksum(const Trajectory &t)
    {
        double sum = 0.0, weight = 1.0;
        std::vector<double> block;
        for (unsigned int i = 0; i < t.numSpacecraft(); ++i)
        {
            block.clear();
            appendSamples(t, i, block);
            for (const double value : block)
            {
                sum += weight * value;
                weight = weight < 2.0 ? weight + 1e-3 : 1.0;  // position-dependent, bounded
            }
        }
        return sum;
    }
}  // namespace ompl_formation

#endif
