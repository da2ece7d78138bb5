#include "ompl_formation/spaces/FormationConstraintModel.h"

#include "ompl_formation/spaces/SpatialGrid.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <limits>
#include <tuple>

namespace ob = ompl::base;

namespace ompl_formation
{
    namespace
    {
        // One scratch snapshot per thread keeps the const interface thread-safe without allocating.
        FormationSnapshot &scratch(int which)
        {
            thread_local FormationSnapshot snapshots[2];
            return snapshots[which];
        }

        /** A grid reach a little above \a reach, so that rounding in the grid's box arithmetic
            never leaves out a pair at exactly the reach; and > 0, which the grid needs (a
            non-positive reach still finds the overlapping boxes). */
        double gridReach(double reach)
        {
            return std::max(reach, 1e-9) * (1.0 + 1e-12) + 1e-12;
        }

        /** Up to this many spacecraft the screens take every pair instead of a grid. */
        constexpr unsigned int directPairLimit = 16;

        /** One screened constraint of a close pair. */
        struct ClosePair
        {
            std::size_t k;
            unsigned int i, j;
        };

        /** Per-thread scratch of the screens, and the last step's screen kept for the queries that
            follow it: the screened constraints of the pairs whose \a cover boxes are closer than
            \a reach (L-infinity gap), found by one grid, for the model numbered \a owner. */
        struct ScreenScratch
        {
            SpatialGrid grid;
            std::vector<Eigen::AlignedBox3d> boxes;
            std::vector<std::pair<unsigned int, unsigned int>> pairs;
            std::vector<double> translation, rotation;
            std::uint64_t owner{0};
            std::vector<Eigen::AlignedBox3d> cover;
            double reach{0.0};
            std::vector<ClosePair> kept;
        };

        /** Numbers the models for the per-thread screens (0: none). */
        std::atomic<std::uint64_t> modelCount{0};

        /** Whether every box lies in the kept screen's cover box of its spacecraft. */
        bool covered(const ScreenScratch &sc, std::uint64_t owner,
                     const std::vector<Eigen::AlignedBox3d> &boxes)
        {
            if (sc.owner != owner || sc.cover.size() != boxes.size())
                return false;
            for (std::size_t i = 0; i < boxes.size(); ++i)
                if (!sc.cover[i].contains(boxes[i]))
                    return false;
            return true;
        }

        ScreenScratch &screenScratch()
        {
            thread_local ScreenScratch scratch;
            return scratch;
        }

        /** Point boxes at the positions of \a s grown by \a grow[i] (none when empty). */
        void pointBoxes(const FormationSnapshot &s, const std::vector<double> *grow,
                        std::vector<Eigen::AlignedBox3d> &boxes)
        {
            boxes.resize(s.position.size());
            for (std::size_t i = 0; i < boxes.size(); ++i)
            {
                const double g = grow != nullptr ? (*grow)[i] : 0.0;
                boxes[i] = Eigen::AlignedBox3d(s.position[i].array() - g, s.position[i].array() + g);
            }
        }
    }  // namespace

    FormationConstraintModel::FormationConstraintModel(FormationStateSpacePtr space,
                                                       std::vector<FormationConstraintPtr> constraints)
        : space_(std::move(space)), constraints_(std::move(constraints)), screenId_(++modelCount)
    {
        const unsigned int n = space_->getNumSpacecraft();
        std::vector<std::tuple<unsigned int, unsigned int, std::size_t>> screened;
        for (std::size_t k = 0; k < constraints_.size(); ++k)
        {
            const double d = constraints_[k]->screeningDistance();
            const std::vector<unsigned int> sc = constraints_[k]->spacecraft();
            if (std::isfinite(d) && sc.size() == 2 && sc[0] != sc[1] && sc[0] < n && sc[1] < n)
            {
                screened.emplace_back(std::min(sc[0], sc[1]), std::max(sc[0], sc[1]), k);
                maxScreeningDistance_ = std::max(maxScreeningDistance_, d);
            }
            else
                unscreened_.push_back(k);
        }
        std::sort(screened.begin(), screened.end());
        pairStart_.assign(n + 1, 0);
        for (const auto &e : screened)
            ++pairStart_[std::get<0>(e) + 1];
        for (unsigned int i = 0; i < n; ++i)
            pairStart_[i + 1] += pairStart_[i];
        for (const auto &e : screened)
        {
            pairPartner_.push_back(std::get<1>(e));
            pairConstraint_.push_back(std::get<2>(e));
        }
    }

    template <typename F>
    void FormationConstraintModel::forClosePairs(const std::vector<Eigen::AlignedBox3d> &boxes, double reach,
                                                 F &&f) const
    {
        if (pairConstraint_.empty())
            return;
        if (space_->getNumSpacecraft() <= directPairLimit)
        {
            // A few spacecraft: every pair, which the grid would only slow down (a superset is
            // always sound; the callers apply their exact tests).
            for (unsigned int i = 0; i + 1 < pairStart_.size(); ++i)
                for (std::size_t e = pairStart_[i]; e < pairStart_[i + 1]; ++e)
                    f(pairConstraint_[e], i, pairPartner_[e]);
            return;
        }
        ScreenScratch &scratch = screenScratch();
        const double r = gridReach(reach);
        if (reach <= scratch.reach && covered(scratch, screenId_, boxes))
        {
            // Boxes inside the kept screen's covers: a pair closer than reach has covers closer
            // still, so it is among the kept ones; the grid's own test picks it out.
            for (const ClosePair &p : scratch.kept)
            {
                const Eigen::AlignedBox3d &a = boxes[p.i], &b = boxes[p.j];
                if (((a.min() - b.max()).array() < r).all() && ((b.min() - a.max()).array() < r).all())
                    f(p.k, p.i, p.j);
            }
            return;
        }
        scratch.grid.closePairs(boxes, r, scratch.pairs);
        for (const auto &pair : scratch.pairs)
        {
            // Named copies: a lambda may not capture structured bindings in C++17 (clang refuses).
            const unsigned int i = pair.first, j = pair.second;
            forPairConstraints(i, j, [&](std::size_t k) { f(k, i, j); });
        }
    }

    template <typename F>
    void FormationConstraintModel::forPairConstraints(unsigned int i, unsigned int j, F &&f) const
    {
        const auto first = pairPartner_.begin() + static_cast<std::ptrdiff_t>(pairStart_[i]);
        const auto last = pairPartner_.begin() + static_cast<std::ptrdiff_t>(pairStart_[i + 1]);
        for (auto it = std::lower_bound(first, last, j); it != last && *it == j; ++it)
            f(pairConstraint_[static_cast<std::size_t>(it - pairPartner_.begin())]);
    }

    void FormationConstraintModel::keepScreen(double reach) const
    {
        // Called with the step's boxes in the scratch: each grown by its own translation, so that
        // the states and motions of this step, its corrections and most of the next step's box
        // stay inside; the reach grown by the largest translation, for smallestMargin().
        ScreenScratch &sc = screenScratch();
        const unsigned int n = space_->getNumSpacecraft();
        double grow = 0.0;
        sc.cover.resize(n);
        for (unsigned int i = 0; i < n; ++i)
        {
            sc.cover[i] = Eigen::AlignedBox3d(sc.boxes[i].min().array() - sc.translation[i],
                                              sc.boxes[i].max().array() + sc.translation[i]);
            grow = std::max(grow, sc.translation[i]);
        }
        sc.owner = screenId_;
        sc.reach = reach + grow;
        sc.kept.clear();
        sc.grid.closePairs(sc.cover, gridReach(sc.reach), sc.pairs);
        for (const auto &pair : sc.pairs)
        {
            const unsigned int i = pair.first, j = pair.second;
            forPairConstraints(i, j, [&](std::size_t k) { sc.kept.push_back({k, i, j}); });
        }
    }

    void FormationConstraintModel::nearConstraints(const ob::State *state,
                                                   const Eigen::Ref<const Eigen::VectorXd> &box, double reach,
                                                   ConstraintLimit limit,
                                                   std::vector<NearConstraint> &out) const
    {
        out.clear();
        FormationSnapshot &s = scratch(0);
        s.assign(*space_, state);
        const unsigned int n = space_->getNumSpacecraft();
        ScreenScratch &sc = screenScratch();
        sc.translation.resize(n);
        sc.rotation.resize(n);
        for (unsigned int i = 0; i < n; ++i)
        {
            sc.translation[i] = box.segment<3>(6 * i).norm();
            sc.rotation[i] = box.segment<3>(6 * i + 3).norm();
        }
        const auto consider = [&](std::size_t k, unsigned int, unsigned int)
        {
            const double m = constraints_[k]->margin(s, limit);
            const double b = constraints_[k]->stepBound(s, sc.translation, sc.rotation);
            if (m < b + reach)
                out.push_back({k, m, b});
        };
        for (const std::size_t k : unscreened_)
            consider(k, 0, 0);
        // Spacecraft i moves by at most translation[i] within the box, so a pair whose grown boxes
        // are D + reach apart keeps margin >= d - D >= translation[i] + translation[j] + reach.
        pointBoxes(s, &sc.translation, sc.boxes);
        if (!pairConstraint_.empty() && n > directPairLimit &&
            !(maxScreeningDistance_ + reach <= sc.reach && covered(sc, screenId_, sc.boxes)))
            keepScreen(maxScreeningDistance_ + reach);
        forClosePairs(sc.boxes, maxScreeningDistance_ + reach, consider);
        std::sort(out.begin(), out.end(),
                  [](const NearConstraint &a, const NearConstraint &b) { return a.index < b.index; });
    }

    void FormationConstraintModel::motionConstraints(const ob::State *from, const ob::State *to, double reach,
                                                     ConstraintLimit, std::vector<std::size_t> &out) const
    {
        out = unscreened_;
        if (!pairConstraint_.empty())
        {
            const unsigned int n = space_->getNumSpacecraft();
            ScreenScratch &sc = screenScratch();
            sc.boxes.resize(n);
            for (unsigned int i = 0; i < n; ++i)
            {
                // The direct motion is a straight line in position (Eq. 2.17): it stays in this box.
                sc.boxes[i] = Eigen::AlignedBox3d(space_->getPosition(from, i));
                sc.boxes[i].extend(Eigen::Vector3d(space_->getPosition(to, i)));
            }
            forClosePairs(
                sc.boxes, maxScreeningDistance_ + reach,
                [&](std::size_t k, unsigned int i, unsigned int j)
                {
                    // Exact smallest distance of the linear relative motion d(t) = d0 + t dd, t in [0, 1].
                    const Eigen::Vector3d d0 = space_->getPosition(from, i) - space_->getPosition(from, j);
                    const Eigen::Vector3d dd = space_->getPosition(to, i) - space_->getPosition(to, j) - d0;
                    const double dd2 = dd.squaredNorm();
                    const double t = dd2 > 0.0 ? std::clamp(-d0.dot(dd) / dd2, 0.0, 1.0) : 0.0;
                    const double dmin = (d0 + t * dd).norm();
                    const double rounding = 1e-9 * (1.0 + d0.norm() + std::sqrt(dd2));
                    if (dmin - constraints_[k]->screeningDistance() < reach + rounding)
                        out.push_back(k);
                });
            std::sort(out.begin(), out.end());
        }
    }

    void FormationConstraintModel::marginsOf(const ob::State *state, ConstraintLimit limit,
                                             const std::vector<std::size_t> &indices,
                                             Eigen::Ref<Eigen::VectorXd> out) const
    {
        FormationSnapshot &s = scratch(0);
        s.assign(*space_, state);
        for (std::size_t r = 0; r < indices.size(); ++r)
            out[static_cast<Eigen::Index>(r)] = constraints_[indices[r]]->margin(s, limit);
    }

    void FormationConstraintModel::rateBoundsOf(const ob::State *from, const ob::State *to,
                                                const std::vector<std::size_t> &indices,
                                                Eigen::Ref<Eigen::VectorXd> out) const
    {
        const FormationMotion &motion = motionOf(from, to);
        for (std::size_t r = 0; r < indices.size(); ++r)
            out[static_cast<Eigen::Index>(r)] = constraints_[indices[r]]->rateBound(motion);
    }

    void FormationConstraintModel::gradientsOf(const ob::State *state,
                                               const std::vector<std::size_t> &indices,
                                               std::vector<GradientEntry> &entries,
                                               std::vector<std::size_t> &offsets) const
    {
        FormationSnapshot &s = scratch(0);
        s.assign(*space_, state);
        entries.clear();
        offsets.assign(1, 0);
        for (const std::size_t k : indices)
        {
            constraints_[k]->gradient(s, AttitudeCoordinates::RotationVector, entries, 0);
            offsets.push_back(entries.size());
        }
    }

    double FormationConstraintModel::smallestMargin(const ob::State *state, ConstraintLimit limit,
                                                    std::size_t *which) const
    {
        FormationSnapshot &s = scratch(0);
        s.assign(*space_, state);
        double best = std::numeric_limits<double>::infinity();
        std::size_t arg = constraints_.size();
        const auto consider = [&](std::size_t k, unsigned int, unsigned int)
        {
            const double m = constraints_[k]->margin(s, limit);
            if (m < best || (m == best && k < arg))
            {
                best = m;
                arg = k;
            }
        };
        for (const std::size_t k : unscreened_)
            consider(k, 0, 0);
        if (!pairConstraint_.empty())
        {
            ScreenScratch &sc = screenScratch();
            pointBoxes(s, nullptr, sc.boxes);
            Eigen::AlignedBox3d all;
            for (const auto &b : sc.boxes)
                all.extend(b);
            const double extent = all.sizes().maxCoeff();
            // Inside the kept screen's covers, a pair it does not hold is at least its reach apart:
            // margin >= reach - D, and the answer is exact once below that.
            if (space_->getNumSpacecraft() > directPairLimit && covered(sc, screenId_, sc.boxes))
            {
                forClosePairs(sc.boxes, sc.reach, consider);
                if (best <= sc.reach - maxScreeningDistance_)
                {
                    if (which != nullptr)
                        *which = arg;
                    return best;
                }
            }
            // A pair left out by a grid of reach D + r has margin >= d - D >= r: the smallest margin
            // is exact once it is below r. Without other constraints, r doubles until it is, or
            // until the reach spans every spacecraft (then every pair was evaluated).
            double r = std::isfinite(best) ? best : maxScreeningDistance_;
            while (true)
            {
                forClosePairs(sc.boxes, maxScreeningDistance_ + r, consider);
                if (best <= r || maxScreeningDistance_ + r > extent ||
                    space_->getNumSpacecraft() <= directPairLimit)
                    break;
                r = 2.0 * std::max(r, 1.0) + maxScreeningDistance_;
            }
        }
        if (which != nullptr)
            *which = arg;
        return best;
    }

    void FormationConstraintModel::margins(const FormationSnapshot &snapshot, ConstraintLimit limit,
                                           Eigen::Ref<Eigen::VectorXd> out) const
    {
        assert(static_cast<std::size_t>(out.size()) == constraints_.size());
        for (std::size_t k = 0; k < constraints_.size(); ++k)
            out[k] = constraints_[k]->margin(snapshot, limit);
    }

    void FormationConstraintModel::margins(const ob::State *state, ConstraintLimit limit,
                                           Eigen::Ref<Eigen::VectorXd> out) const
    {
        FormationSnapshot &s = scratch(0);
        s.assign(*space_, state);
        margins(s, limit, out);
    }

    void FormationConstraintModel::gradient(const ob::State *state, std::size_t k,
                                            std::vector<GradientEntry> &out) const
    {
        FormationSnapshot &s = scratch(0);
        s.assign(*space_, state);
        constraints_[k]->gradient(s, AttitudeCoordinates::RotationVector, out, 0);
    }

    const FormationMotion &FormationConstraintModel::motionOf(const ob::State *from,
                                                              const ob::State *to) const
    {
        FormationSnapshot &a = scratch(0);
        FormationSnapshot &b = scratch(1);
        a.assign(*space_, from);
        b.assign(*space_, to);
        thread_local FormationMotion motion;
        motion.assign(a, b);
        return motion;
    }

    void FormationConstraintModel::rateBounds(const ob::State *from, const ob::State *to,
                                              Eigen::Ref<Eigen::VectorXd> out) const
    {
        const FormationMotion &motion = motionOf(from, to);
        for (std::size_t k = 0; k < constraints_.size(); ++k)
            out[k] = constraints_[k]->rateBound(motion);
    }

    void FormationConstraintModel::stepBounds(const ob::State *state,
                                              const Eigen::Ref<const Eigen::VectorXd> &box,
                                              Eigen::Ref<Eigen::VectorXd> out) const
    {
        FormationSnapshot &s = scratch(0);
        s.assign(*space_, state);
        const unsigned int n = space_->getNumSpacecraft();
        // A box of half-width b in 3 coordinates has a diagonal of sqrt(3) b.
        thread_local std::vector<double> translation, rotation;
        translation.resize(n);
        rotation.resize(n);
        for (unsigned int i = 0; i < n; ++i)
        {
            translation[i] = box.segment<3>(6 * i).norm();
            rotation[i] = box.segment<3>(6 * i + 3).norm();
        }
        for (std::size_t k = 0; k < constraints_.size(); ++k)
            out[k] = constraints_[k]->stepBound(s, translation, rotation);
    }

    void FormationConstraintModel::retract(const ob::State *state,
                                           const Eigen::Ref<const Eigen::VectorXd> &dx, ob::State *out) const
    {
        for (unsigned int i = 0; i < space_->getNumSpacecraft(); ++i)
        {
            const Eigen::Vector3d r = space_->getPosition(state, i) + dx.segment<3>(6 * i);
            const Eigen::Vector3d theta = dx.segment<3>(6 * i + 3);
            const double angle = theta.norm();
            Eigen::Quaterniond q = space_->getAttitude(state, i);
            if (angle > 0.0)
                q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle)) * q;
            space_->setPosition(out, i, r);
            space_->setAttitude(out, i, q);
        }
    }

    void FormationConstraintModel::localCoordinates(const ob::State *from, const ob::State *to,
                                                    Eigen::Ref<Eigen::VectorXd> dx) const
    {
        for (unsigned int i = 0; i < space_->getNumSpacecraft(); ++i)
        {
            dx.segment<3>(6 * i) = space_->getPosition(to, i) - space_->getPosition(from, i);
            Eigen::Quaterniond delta = space_->getAttitude(to, i) * space_->getAttitude(from, i).conjugate();
            if (delta.w() < 0.0)
                delta.coeffs() = -delta.coeffs();  // short arc, as the direct motion
            const Eigen::AngleAxisd aa(delta);
            dx.segment<3>(6 * i + 3) = aa.angle() * aa.axis();
        }
    }
}  // namespace ompl_formation
