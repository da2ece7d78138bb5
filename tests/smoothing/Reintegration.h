#ifndef OMPL_FORMATION_TESTS_SMOOTHING_REINTEGRATION_
#define OMPL_FORMATION_TESTS_SMOOTHING_REINTEGRATION_

// An independent check of a written trajectory.csv, as a GNC engineer would fly it: the written
// inputs held over each step, integrated by RK4 with 100 sub-steps per step from the written first
// state (Eqs. 2.6-2.8 written out here, sharing no code with the library), compared with every
// written state. Nothing here uses the library's dynamics. expectedOf() reads the goals from a scenario.
#include "ompl_formation/spaces/Scenario.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace smoothing_test
{
    /** One row of trajectory.csv. */
    struct WrittenRow
    {
        unsigned int step{0};
        double time{0.0};
        Eigen::Vector3d r, v, w, force, torque;
        Eigen::Vector4d q;  // x y z w
    };

    /** The rows of \a csv per spacecraft name, in step order. */
    inline std::map<std::string, std::vector<WrittenRow>> readTrajectoryCsv(const std::string &csv)
    {
        std::map<std::string, std::vector<WrittenRow>> out;
        std::ifstream in(csv);
        std::string line;
        std::getline(in, line);  // header
        while (std::getline(in, line))
        {
            std::stringstream s(line);
            std::string cell;
            std::vector<std::string> cells;
            while (std::getline(s, cell, ','))
                cells.push_back(cell);
            if (cells.size() != 22)
                continue;
            WrittenRow row;
            row.step = static_cast<unsigned int>(std::stoul(cells[0]));
            row.time = std::stod(cells[1]);
            const auto at = [&](int c) { return std::stod(cells[static_cast<std::size_t>(c)]); };
            row.r = {at(3), at(4), at(5)};
            row.v = {at(6), at(7), at(8)};
            row.q = {at(9), at(10), at(11), at(12)};
            row.w = {at(13), at(14), at(15)};
            row.force = {at(16), at(17), at(18)};
            row.torque = {at(19), at(20), at(21)};
            out[cells[2]].push_back(row);
        }
        return out;
    }

    /** d/dt of (r, v, q, w) under held force T and body torque M (Eqs. 2.6-2.8, unit mass). */
    inline Eigen::Matrix<double, 13, 1> rigidBodyRates(const Eigen::Matrix<double, 13, 1> &x,
                                                       const Eigen::Vector3d &force,
                                                       const Eigen::Vector3d &torque,
                                                       const Eigen::Matrix3d &inertia)
    {
        Eigen::Matrix<double, 13, 1> d;
        d.segment<3>(0) = x.segment<3>(3);
        d.segment<3>(3) = force;
        const Eigen::Quaterniond q(x(9), x(6), x(7), x(8));
        const Eigen::Vector3d w = x.segment<3>(10);
        const Eigen::Quaterniond qdot(q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z()));
        d.segment<3>(6) = 0.5 * qdot.vec();
        d(9) = 0.5 * qdot.w();
        d.segment<3>(10) = inertia.inverse() * (torque - w.cross(inertia * w));
        return d;
    }

    /** What re-integrating a written trajectory found. */
    struct Reintegration
    {
        /** Largest gap between the integrated and the written states over all points: position,
            velocity, rate (norms) and attitude (eigen-axis angle, rad). */
        double maxStateError{0.0};
        /** Largest gap at the last point between the integrated state and \a goal at rest. */
        double maxGoalError{0.0};
        /** Points compared. */
        std::size_t points{0};
    };

    /** What a spacecraft must do: its inertia and its goal. */
    struct Expected
    {
        Eigen::Matrix3d inertia{Eigen::Matrix3d::Identity()};
        Eigen::Vector3d position{Eigen::Vector3d::Zero()};
        Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
    };

    /** Inertia and goal of every spacecraft of \a scenario, by name. */
    inline std::map<std::string, Expected> expectedOf(const ompl_formation::Scenario &scenario)
    {
        std::map<std::string, Expected> out;
        for (const auto &s : scenario.spacecraft)
            out[s.name] = {s.inertia, s.goalPosition, s.goalAttitude};
        return out;
    }

    /** Integrates every spacecraft's written inputs from its written first state over every step and
        compares; \a expected gives each spacecraft's inertia and goal by name. Each step starts from the
        integrated state, not the written one: errors accumulate as they would in flight. */
    inline Reintegration reintegrate(const std::string &csv, const std::map<std::string, Expected> &expected)
    {
        Reintegration result;
        for (const auto &[name, rows] : readTrajectoryCsv(csv))
        {
            const auto goal = expected.find(name);
            if (goal == expected.end())
            {
                result.maxGoalError = INFINITY;
                continue;
            }
            const Eigen::Matrix3d &inertia = goal->second.inertia;
            Eigen::Matrix<double, 13, 1> x;
            x << rows[0].r, rows[0].v, rows[0].q, rows[0].w;
            for (std::size_t k = 0; k + 1 < rows.size(); ++k)
            {
                const double h = (rows[k + 1].time - rows[k].time) / 100.0;
                for (int n = 0; n < 100; ++n)
                {
                    const auto k1 = rigidBodyRates(x, rows[k].force, rows[k].torque, inertia);
                    const auto k2 = rigidBodyRates(x + 0.5 * h * k1, rows[k].force, rows[k].torque, inertia);
                    const auto k3 = rigidBodyRates(x + 0.5 * h * k2, rows[k].force, rows[k].torque, inertia);
                    const auto k4 = rigidBodyRates(x + h * k3, rows[k].force, rows[k].torque, inertia);
                    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                }
                const WrittenRow &next = rows[k + 1];
                const Eigen::Quaterniond integrated(x(9), x(6), x(7), x(8)),
                    written(next.q(3), next.q(0), next.q(1), next.q(2));
                result.maxStateError =
                    std::max({result.maxStateError, (x.segment<3>(0) - next.r).norm(),
                              (x.segment<3>(3) - next.v).norm(), (x.segment<3>(10) - next.w).norm(),
                              integrated.normalized().angularDistance(written.normalized())});
                ++result.points;
            }
            const Eigen::Quaterniond end(x(9), x(6), x(7), x(8));
            result.maxGoalError =
                std::max({result.maxGoalError, (x.segment<3>(0) - goal->second.position).norm(),
                          end.normalized().angularDistance(goal->second.attitude), x.segment<3>(3).norm(),
                          x.segment<3>(10).norm()});
        }
        return result;
    }
}  // namespace smoothing_test

#endif
