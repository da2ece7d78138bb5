#ifndef OMPL_FORMATION_PLANNERS_CONNECTOR_RRT_
#define OMPL_FORMATION_PLANNERS_CONNECTOR_RRT_

#include "ompl_formation/planners/LocalConnector.h"

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <memory>
#include <string>
#include <vector>

namespace ompl_formation
{
    /** \brief Rrt-Bidirectional (seed section 2.2.1) with a pluggable Connect: the seed's direct
        connection, Potential-Extend (3.2.1) or Random-Extend (3.2.2). The planner's name in OMPL
        (and in benchmark logs) is "ConnectorRRT".

        Each iteration samples alpha, connects the nearest state of tree A toward it, then connects
        the nearest state of tree B toward the new end of A; the trees meet when B's branch reaches
        it exactly. The trees swap roles every iteration. Unlike OMPL's RRTConnect, the termination
        condition is polled inside the connectors too.

        It needs the ConstraintModel of the problem: given explicitly, or taken from the space
        information's FormationValidityChecker, so it runs on any space whose constraints implement
        ConstraintModel (formations, the plane of section 3.3).

        Parameters (declareParam, for benchmark configs and MoveIt-style maps): connector
        (direct|potential|random, default potential), range, step, angular_step, ka, trials, radius,
        direct_start, max_connector_steps. Progress properties and planner-data properties: "iterations
       INTEGER", "connector steps INTEGER", "connector time REAL". */
    class ConnectorRRT : public ompl::base::Planner
    {
      public:
        /** \brief Planner on \a si; \a model defaults to the one of si's validity checker. */
        explicit ConnectorRRT(const ompl::base::SpaceInformationPtr &si, ConstraintModelPtr model = nullptr);
        ~ConnectorRRT() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Connector: "direct", "potential" (default) or "random". \throws ompl::Exception */
        void setConnector(const std::string &name);
        /** \brief See setConnector(). */
        const std::string &getConnector() const { return connectorName_; }
        /** \brief Longest motion of the direct connector (distance units; 0 = 0.2 of the space's
            maximum extent, OMPL's default, at setup). */
        void setRange(double range) { range_ = range; }
        /** \brief See setRange(). */
        double getRange() const { return range_; }
        /** \brief Potential-Extend's step limit on length coordinates (default 0.5). */
        void setStep(double step) { step_ = step; }
        /** \brief See setStep(). */
        double getStep() const { return step_; }
        /** \brief Potential-Extend's step limit on angle coordinates, rad (default 0.15). */
        void setAngularStep(double step) { angularStep_ = step; }
        /** \brief See setAngularStep(). */
        double getAngularStep() const { return angularStep_; }
        /** \brief Potential-Extend's weight of angles against lengths (default 0.1, seed Eq. 3.5). */
        void setKa(double ka) { ka_ = ka; }
        /** \brief See setKa(). */
        double getKa() const { return ka_; }
        /** \brief Random-Extend's N_trials (default 8). */
        void setTrials(unsigned int trials) { trials_ = trials; }
        /** \brief See setTrials(). */
        unsigned int getTrials() const { return trials_; }
        /** \brief Random-Extend's radius R (distance units; 0 = 0.02 of the maximum extent at setup). */
        void setRadius(double radius) { radius_ = radius; }
        /** \brief See setRadius(). */
        double getRadius() const { return radius_; }
        /** \brief Most Extend steps per Connect (default 1000; 0 = unlimited). */
        void setMaxConnectorSteps(unsigned int steps) { maxConnectorSteps_ = steps; }
        /** \brief See setMaxConnectorSteps(). */
        unsigned int getMaxConnectorSteps() const { return maxConnectorSteps_; }

        /** \brief Whether the first iteration aims at the other tree's root instead of a random
            sample (default true; false is the seed's algorithm to the letter). */
        void setDirectStart(bool direct) { directStart_ = direct; }
        /** \brief See setDirectStart(). */
        bool getDirectStart() const { return directStart_; }

        /** \brief Main-loop iterations of the last solve() calls since clear(). */
        unsigned long getIterations() const { return iterations_; }
        /** \brief Extend steps of the connector since clear(). */
        unsigned long getConnectorSteps() const;

        /** \brief A new connector as this planner uses it: the one named by getConnector() with this
            planner's parameters and constraint model (valid after setup()); for tools that study one
            connector call, e.g. benchmarks/CoverageMap. */
        LocalConnectorPtr makeConnector() const;
        /** \brief Seconds spent in the connector since clear(). */
        double getConnectorTime() const { return connectorTime_; }

      private:
        struct Motion
        {
            ompl::base::State *state{nullptr};
            Motion *parent{nullptr};
        };
        using Tree = std::shared_ptr<ompl::NearestNeighbors<Motion *>>;

        /** \brief Runs the connector from \a from toward \a target and adds the branch to \a tree;
            returns the branch's last motion (\a from if empty) and sets \a reached. */
        Motion *grow(Tree &tree, Motion *from, const ompl::base::State *target,
                     const ompl::base::PlannerTerminationCondition &ptc, bool &reached);
        void freeTree(Tree &tree);
        /** \brief A root state of \a tree (non-empty). */
        static const ompl::base::State *firstState(const Tree &tree);

        ConstraintModelPtr model_;
        LocalConnectorPtr connector_;
        ompl::base::StateSamplerPtr sampler_;
        Tree startTree_, goalTree_;
        std::string connectorName_{"potential"};
        double range_{0.0}, step_{0.5}, angularStep_{0.15}, ka_{0.1}, radius_{0.0};
        unsigned int trials_{8}, maxConnectorSteps_{1000};
        bool directStart_{true};
        unsigned long iterations_{0}, retiredSteps_{0};
        double connectorTime_{0.0};
    };
}  // namespace ompl_formation

#endif
