#ifndef OMPL_FORMATION_PLANNERS_CONNECTOR_RRT_
#define OMPL_FORMATION_PLANNERS_CONNECTOR_RRT_

#include "ompl_formation/planners/LocalConnector.h"

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <memory>
#include <string>
#include <utility>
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

        Outcomes as OMPL's RRTConnect: EXACT_SOLUTION when the trees meet; when the termination
        condition ends the search first (also when it is true on entry) TIMEOUT, or
        APPROXIMATE_SOLUTION with the start-tree path to the state closest to the goal (its distance
        as the solution difference, ompl::base::Goal::isSatisfied) if the start tree grew;
        UNRECOGNIZED_GOAL_TYPE (logged "Unknown type of goal") unless the goal is a
        GoalSampleableRegion; INVALID_START without a valid start; INVALID_GOAL when no goal state
        can be sampled. The planner is directed (specs_.directed): goal-tree motions are checked from
        the new state toward the tree, the direction a path runs, as RRTConnect checks them; under the
        certified FormationMotionValidator on a space with symmetric interpolation (every space of
        this project) the forward certificate already covers the reverse motion, its very states, and
        is not repeated. getPlannerData() holds both trees
        (start vertices tagged 1, goal vertices 2) and the edge that joins them.

        It uses the ConstraintModel of the problem: given explicitly, or taken from the space
        information's FormationValidityChecker (formations, the plane of section 3.3). On any other
        space information (a validity checker without a ConstraintModel) setup() warns and plans
        with the direct connector, which needs only the motion validator (plain checkMotion), so the
        planner runs wherever OMPL's planners do.

        Parameters (declareParam, for benchmark configs and MoveIt-style maps; range strings in
        docs/connectors.md): connector (direct|potential|random, default potential), range, step,
        angular_step, angle_weight, trials, radius, direct_start, max_connector_steps. Every
        setter throws ompl::Exception on a value outside its range string; through the ParamSet
        (setParam, setParams) such a value, or one that is not a number of the parameter's type, is
        refused: the call returns false and logs the parameter and what was expected. Progress
        properties and planner-data properties: "iterations INTEGER", "connector steps INTEGER",
        "connector time REAL". */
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
        /** \brief Longest motion of the direct connector, distance units in [0, 10000] (default 0 =
            0.2 of the space's maximum extent, OMPL's default, at setup). \throws ompl::Exception */
        void setRange(double range);
        /** \brief See setRange(). */
        double getRange() const { return range_; }
        /** \brief Potential-Extend's step limit on length coordinates, in [0.001, 100] (default 0.5).
            \throws ompl::Exception */
        void setStep(double step);
        /** \brief See setStep(). */
        double getStep() const { return step_; }
        /** \brief Potential-Extend's step limit on angle coordinates, rad in [0.001, 3.14] (default
            0.15). \throws ompl::Exception */
        void setAngularStep(double step);
        /** \brief See setAngularStep(). */
        double getAngularStep() const { return angularStep_; }
        /** \brief Potential-Extend's weight of angles against lengths, K of seed Eq. 3.5, in [0, 100]
            (default 0.1; parameter "angle_weight"). Not the space's metric weight Ka (the scenario's
            `ka`, FormationStateSpace::setOrientationWeight, default 6). \throws ompl::Exception */
        void setAngleWeight(double weight);
        /** \brief See setAngleWeight(). */
        double getAngleWeight() const { return angleWeight_; }
        /** \brief Random-Extend's N_trials, in [1, 1000] (default 8). \throws ompl::Exception */
        void setTrials(unsigned int trials);
        /** \brief See setTrials(). */
        unsigned int getTrials() const { return trials_; }
        /** \brief Random-Extend's radius R, distance units in [0, 10000] (default 0 = 0.02 of the
            maximum extent at setup). \throws ompl::Exception */
        void setRadius(double radius);
        /** \brief See setRadius(). */
        double getRadius() const { return radius_; }
        /** \brief Most Extend steps per Connect, in [0, 1000000] (default 1000; 0 = unlimited).
            \throws ompl::Exception */
        void setMaxConnectorSteps(unsigned int steps);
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

        /** \brief A new connector as this planner uses it: the one named by getConnector() (the direct
            one without a ConstraintModel) with this planner's parameters and constraint model (valid
            after setup()); for tools that study one connector call, e.g. benchmarks/CoverageMap. */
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
        /** \brief Declares parameter \a name with range string \a range through the ParamSet as text,
            parsed strictly and checked against \a range, so that a bad value is refused (setParam
            returns false) instead of being wrapped, truncated or thrown out of setParams. */
        template <typename T>
        void declareChecked(const std::string &name, const std::string &range, void (ConnectorRRT::*set)(T),
                            T (ConnectorRRT::*get)() const);
        /** \brief Keeps \a m (a start-tree branch end) in \a closest if it is nearer the goal than \a best.
         */
        void noteApproach(Motion *m, double &best, Motion *&closest) const;

        ConstraintModelPtr model_;
        LocalConnectorPtr connector_;
        ompl::base::StateSamplerPtr sampler_;
        Tree startTree_, goalTree_;
        std::string connectorName_{"potential"};
        double range_{0.0}, step_{0.5}, angularStep_{0.15}, angleWeight_{0.1}, radius_{0.0};
        unsigned int trials_{8}, maxConnectorSteps_{1000};
        bool directStart_{true};
        /** \brief Whether setup() fell back to the direct connector (no ConstraintModel). */
        bool directOnly_{false};
        /** \brief Whether motions need no reverse check (FormationMotionValidator, symmetric space). */
        bool directionFree_{false};
        /** \brief The start-tree and goal-tree states joined by the last solution (equal states). */
        std::pair<const ompl::base::State *, const ompl::base::State *> connection_{nullptr, nullptr};
        unsigned long iterations_{0}, retiredSteps_{0};
        double connectorTime_{0.0};
    };
}  // namespace ompl_formation

#endif
