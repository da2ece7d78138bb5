#include "ompl_formation/planners/ConnectorRRT.h"

#include "ompl_formation/spaces/FormationMotionValidator.h"

#include "ompl_formation/planners/DirectConnector.h"
#include "ompl_formation/planners/ParamRange.h"
#include "ompl_formation/planners/PotentialConnector.h"
#include "ompl_formation/planners/RandomConnector.h"
#include "ompl_formation/spaces/FormationValidityChecker.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

#include <chrono>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_formation
{
    namespace
    {
        // The range strings are the one statement of each parameter's bounds: the ParamSet shows
        // them and the setters check against them.
        const char *const kConnectors = "direct,potential,random";
        const char *const kRangeRange = "0.:1.:10000.";
        const char *const kStepRange = "0.001:0.01:100.";
        const char *const kAngularStepRange = "0.001:0.01:3.14";
        const char *const kAngleWeightRange = "0.:0.1:100.";
        const char *const kTrialsRange = "1:1:1000";
        const char *const kRadiusRange = "0.:0.1:10000.";
        const char *const kMaxConnectorStepsRange = "0:1:1000000";

        /** Returns \a value if it is inside \a range. \throws ompl::Exception naming \a name */
        template <typename T>
        T inRange(const char *name, const char *range, T value)
        {
            const ParamRange r(range);
            const double v = static_cast<double>(value);
            if (!(v >= r.lower() && v <= r.upper()))
            {
                std::ostringstream s;
                s.precision(15);
                s << "ConnectorRRT: " << name << " must be in [" << r.lower() << ", " << r.upper()
                  << "], got " << v;
                throw ompl::Exception(s.str());
            }
            return value;
        }

        template <typename T>
        T fromText(const std::string &text);
        template <>
        double fromText<double>(const std::string &text)
        {
            double v = 0.0;
            ParamRange::parseReal(text, v);
            return v;
        }
        template <>
        unsigned int fromText<unsigned int>(const std::string &text)
        {
            long long v = 0;
            ParamRange::parseInteger(text, v);
            return static_cast<unsigned int>(v);  // inside the checked range
        }
        template <>
        bool fromText<bool>(const std::string &text)
        {
            return text == "1" || text == "true";
        }

        std::string toText(double v)
        {
            std::ostringstream s;
            s.precision(15);
            s << v;
            return s.str();
        }
        std::string toText(unsigned int v)
        {
            return std::to_string(v);
        }
        std::string toText(bool v)
        {
            return v ? "1" : "0";
        }
    }  // namespace

    template <typename T>
    void ConnectorRRT::declareChecked(const std::string &name, const std::string &range,
                                      void (ConnectorRRT::*set)(T), T (ConnectorRRT::*get)() const)
    {
        params_.declareParam<std::string>(
            name,
            [this, name, range, set](const std::string &text)
            {
                // std::invalid_argument is what OMPL's SpecificParam turns into "false" and a log line.
                const std::string error = ParamRange(range).check(text);
                if (!error.empty())
                    throw std::invalid_argument("ConnectorRRT: parameter '" + name + "': " + error);
                try
                {
                    (this->*set)(fromText<T>(text));
                }
                catch (const ompl::Exception &e)
                {
                    throw std::invalid_argument(e.what());
                }
            },
            [this, get] { return toText((this->*get)()); });
        params_[name].setRangeSuggestion(range);
    }

    void ConnectorRRT::setRange(double range)
    {
        range_ = inRange("range", kRangeRange, range);
    }

    void ConnectorRRT::setStep(double step)
    {
        step_ = inRange("step", kStepRange, step);
    }

    void ConnectorRRT::setAngularStep(double step)
    {
        angularStep_ = inRange("angular_step", kAngularStepRange, step);
    }

    void ConnectorRRT::setAngleWeight(double weight)
    {
        angleWeight_ = inRange("angle_weight", kAngleWeightRange, weight);
    }

    void ConnectorRRT::setTrials(unsigned int trials)
    {
        trials_ = inRange("trials", kTrialsRange, trials);
    }

    void ConnectorRRT::setRadius(double radius)
    {
        radius_ = inRange("radius", kRadiusRange, radius);
    }

    void ConnectorRRT::setMaxConnectorSteps(unsigned int steps)
    {
        maxConnectorSteps_ = inRange("max_connector_steps", kMaxConnectorStepsRange, steps);
    }

    ConnectorRRT::ConnectorRRT(const ob::SpaceInformationPtr &si, ConstraintModelPtr model)
        : ob::Planner(si, "ConnectorRRT"), model_(std::move(model))
    {
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
        specs_.directed = true;
        specs_.approximateSolutions = true;
        // Every parameter goes through the ParamSet as text, checked against its range string.
        params_.declareParam<std::string>(
            "connector",
            [this](const std::string &name)
            {
                try
                {
                    setConnector(name);
                }
                catch (const ompl::Exception &e)
                {
                    throw std::invalid_argument(e.what());  // setParam() returns false and logs it
                }
            },
            [this] { return connectorName_; });
        params_["connector"].setRangeSuggestion(kConnectors);
        declareChecked<double>("range", kRangeRange, &ConnectorRRT::setRange, &ConnectorRRT::getRange);
        declareChecked<double>("step", kStepRange, &ConnectorRRT::setStep, &ConnectorRRT::getStep);
        declareChecked<double>("angular_step", kAngularStepRange, &ConnectorRRT::setAngularStep,
                               &ConnectorRRT::getAngularStep);
        declareChecked<double>("angle_weight", kAngleWeightRange, &ConnectorRRT::setAngleWeight,
                               &ConnectorRRT::getAngleWeight);
        declareChecked<unsigned int>("trials", kTrialsRange, &ConnectorRRT::setTrials,
                                     &ConnectorRRT::getTrials);
        declareChecked<double>("radius", kRadiusRange, &ConnectorRRT::setRadius, &ConnectorRRT::getRadius);
        declareChecked<bool>("direct_start", "0,1", &ConnectorRRT::setDirectStart,
                             &ConnectorRRT::getDirectStart);
        declareChecked<unsigned int>("max_connector_steps", kMaxConnectorStepsRange,
                                     &ConnectorRRT::setMaxConnectorSteps,
                                     &ConnectorRRT::getMaxConnectorSteps);
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_); });
        addPlannerProgressProperty("connector steps INTEGER",
                                   [this] { return std::to_string(getConnectorSteps()); });
        addPlannerProgressProperty("connector time REAL", [this] { return std::to_string(connectorTime_); });
    }

    ConnectorRRT::~ConnectorRRT()
    {
        freeTree(startTree_);
        freeTree(goalTree_);
    }

    void ConnectorRRT::setConnector(const std::string &name)
    {
        if (!ParamRange(kConnectors).check(name).empty())
            throw ompl::Exception("ConnectorRRT: unknown connector '" + name +
                                  "'; expected direct, potential or random");
        connectorName_ = name;
        setup_ = false;  // the connector is rebuilt by setup()
    }

    unsigned long ConnectorRRT::getConnectorSteps() const
    {
        return retiredSteps_ + (connector_ ? connector_->getStepCount() : 0);
    }

    LocalConnectorPtr ConnectorRRT::makeConnector() const
    {
        LocalConnectorPtr c;
        if (connectorName_ == "direct" || !model_)
            c = std::make_shared<DirectConnector>(si_, model_, range_);
        else if (connectorName_ == "random")
        {
            auto r = std::make_shared<RandomConnector>(si_, model_);
            r->setTrials(trials_);
            r->setRadius(radius_);
            c = r;
        }
        else
        {
            auto p = std::make_shared<PotentialConnector>(si_, model_);
            p->setStep(step_);
            p->setAngularStep(angularStep_);
            p->setAngleWeight(angleWeight_);
            c = p;
        }
        c->setMaxSteps(maxConnectorSteps_);
        return c;
    }

    void ConnectorRRT::setup()
    {
        ob::Planner::setup();
        if (!model_)
            if (auto checker =
                    std::dynamic_pointer_cast<FormationValidityChecker>(si_->getStateValidityChecker()))
                model_ = checker->getModel();
        // FormationMotionValidator certifies every state of the motion, and on a space with symmetric
        // interpolation a -> b and b -> a pass through the same states: its verdict is the reverse one.
        directionFree_ =
            dynamic_cast<FormationMotionValidator *>(si_->getMotionValidator().get()) != nullptr &&
            si_->getStateSpace()->hasSymmetricInterpolate();
        directOnly_ = !model_;
        if (directOnly_ && connectorName_ != "direct")
            OMPL_WARN(
                "%s: the validity checker has no ConstraintModel (pass one, or use a "
                "FormationValidityChecker); planning with the direct connector instead of '%s'",
                getName().c_str(), connectorName_.c_str());
        ompl::tools::SelfConfig sc(si_, getName());
        sc.configurePlannerRange(range_);
        if (radius_ <= 0.0)
            radius_ = 0.02 * si_->getMaximumExtent();
        if (!startTree_)
            startTree_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(this));
        if (!goalTree_)
            goalTree_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(this));
        const auto distance = [this](const Motion *a, const Motion *b)
        { return si_->distance(a->state, b->state); };
        startTree_->setDistanceFunction(distance);
        goalTree_->setDistanceFunction(distance);
        if (connector_)
            retiredSteps_ += connector_->getStepCount();
        connector_ = makeConnector();
    }

    void ConnectorRRT::freeTree(Tree &tree)
    {
        if (!tree)
            return;
        std::vector<Motion *> motions;
        tree->list(motions);
        for (Motion *m : motions)
        {
            si_->freeState(m->state);
            delete m;
        }
        tree->clear();
    }

    void ConnectorRRT::clear()
    {
        ob::Planner::clear();
        sampler_.reset();
        freeTree(startTree_);
        freeTree(goalTree_);
        connection_ = {nullptr, nullptr};
        iterations_ = 0;
        retiredSteps_ = 0;
        connectorTime_ = 0.0;
        if (connector_)
            connector_ = makeConnector();
    }

    const ob::State *ConnectorRRT::firstState(const Tree &tree)
    {
        std::vector<Motion *> motions;
        tree->list(motions);
        for (const Motion *m : motions)
            if (m->parent == nullptr)
                return m->state;
        return motions.front()->state;
    }

    ConnectorRRT::Motion *ConnectorRRT::grow(Tree &tree, Motion *from, const ob::State *target,
                                             const ob::PlannerTerminationCondition &ptc, bool &reached)
    {
        std::vector<ob::State *> branch;
        const auto start = std::chrono::steady_clock::now();
        // A path runs from the goal tree's new states toward its root: check those motions that way,
        // unless the validator's certificate holds whichever way the motion runs (setup()).
        connector_->setReversed(&tree == &goalTree_ && !directionFree_);
        reached = si_->distance(from->state, target) == 0.0 ||
                  connector_->connect(from->state, target, ptc, branch);
        connectorTime_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        Motion *last = from;
        for (ob::State *s : branch)
        {
            auto *m = new Motion{s, last};
            tree->add(m);
            last = m;
        }
        return last;
    }

    void ConnectorRRT::noteApproach(Motion *m, double &best, Motion *&closest) const
    {
        // RRTConnect's approximate solution: of the start tree's branch ends of this solve(), the one
        // nearest the goal by the goal's own distance (Goal::isSatisfied); a root alone is no path.
        if (m->parent == nullptr)
            return;
        double d = std::numeric_limits<double>::infinity();
        pdef_->getGoal()->isSatisfied(m->state, &d);
        if (d < best)
        {
            best = d;
            closest = m;
        }
    }

    ob::PlannerStatus ConnectorRRT::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (goal == nullptr)
        {
            OMPL_ERROR("%s: Unknown type of goal", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        while (const ob::State *st = pis_.nextStart())
            startTree_->add(new Motion{si_->cloneState(st), nullptr});
        if (startTree_->size() == 0)
        {
            OMPL_ERROR("%s: Motion planning start tree could not be initialized!", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        if (!goal->couldSample())
        {
            OMPL_ERROR("%s: Insufficient states in sampleable goal region", getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (!sampler_)
            sampler_ = si_->allocStateSampler();

        // OMPL's motion validators take no termination condition: lend ours to the certified one for
        // this solve, so that a motion with tiny certification steps cannot outlast it.
        auto *validator = dynamic_cast<FormationMotionValidator *>(si_->getMotionValidator().get());
        struct Lend
        {
            FormationMotionValidator *validator;
            ~Lend()
            {
                if (validator != nullptr)
                    validator->setTerminationCondition(nullptr);
            }
        } lend{validator};
        if (validator != nullptr)
            validator->setTerminationCondition(&ptc);

        ob::State *alpha = si_->allocState();
        bool startIsA = true, noGoal = false;
        Motion *meetA = nullptr, *meetB = nullptr, *closest = nullptr;
        double approach = std::numeric_limits<double>::infinity();
        while (!ptc)
        {
            // Keep drawing goal states while the goal tree is small, as RRTConnect does.
            if (goalTree_->size() == 0 || pis_.getSampledGoalsCount() < goalTree_->size() / 2)
            {
                if (const ob::State *g =
                        pis_.nextGoal(goalTree_->size() == 0 ? ptc : ob::plannerAlwaysTerminatingCondition()))
                    goalTree_->add(new Motion{si_->cloneState(g), nullptr});
                if (goalTree_->size() == 0)
                {
                    OMPL_ERROR("%s: Unable to sample any valid states for goal tree", getName().c_str());
                    noGoal = !ptc;  // sampling did not stop for time: the goal has no valid state
                    break;
                }
            }
            ++iterations_;
            Tree &a = startIsA ? startTree_ : goalTree_;
            Tree &b = startIsA ? goalTree_ : startTree_;
            // The first iteration aims tree A straight at the root of tree B: with a connector that
            // slides along constraints this alone solves most problems (directStart, default on).
            if (iterations_ == 1 && directStart_)
                si_->copyState(alpha, b->size() > 0 ? firstState(b) : alpha);
            else
                sampler_->sampleUniform(alpha);
            Motion query{alpha, nullptr};
            bool reached = false;
            Motion *xs = grow(a, a->nearest(&query), alpha, ptc, reached);
            Motion toward{xs->state, nullptr};
            Motion *xsPrime = grow(b, b->nearest(&toward), xs->state, ptc, reached);
            if (reached)
            {
                meetA = startIsA ? xs : xsPrime;
                meetB = startIsA ? xsPrime : xs;
                break;
            }
            noteApproach(startIsA ? xs : xsPrime, approach, closest);
            startIsA = !startIsA;
        }
        si_->freeState(alpha);
        if (meetA == nullptr)
        {
            if (noGoal)
                return ob::PlannerStatus::INVALID_GOAL;
            if (closest == nullptr)
                return ob::PlannerStatus::TIMEOUT;
            std::vector<Motion *> chain;
            for (Motion *m = closest; m != nullptr; m = m->parent)
                chain.push_back(m);
            auto path = std::make_shared<og::PathGeometric>(si_);
            for (auto it = chain.rbegin(); it != chain.rend(); ++it)
                path->append((*it)->state);
            pdef_->addSolutionPath(path, true, approach, getName());
            return ob::PlannerStatus::APPROXIMATE_SOLUTION;
        }
        // meetA (start tree) and meetB (goal tree) hold the same state.
        connection_ = {meetA->state, meetB->state};
        std::vector<Motion *> front, back;
        for (Motion *m = meetA; m != nullptr; m = m->parent)
            front.push_back(m);
        for (Motion *m = meetB->parent; m != nullptr; m = m->parent)
            back.push_back(m);
        auto path = std::make_shared<og::PathGeometric>(si_);
        for (auto it = front.rbegin(); it != front.rend(); ++it)
            path->append((*it)->state);
        for (Motion *m : back)
            path->append(m->state);
        pdef_->addSolutionPath(path, false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    void ConnectorRRT::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        std::vector<Motion *> motions;
        if (startTree_)
            startTree_->list(motions);
        for (const Motion *m : motions)
        {
            if (m->parent == nullptr)
                data.addStartVertex(ob::PlannerDataVertex(m->state, 1));
            else
                data.addEdge(ob::PlannerDataVertex(m->parent->state, 1), ob::PlannerDataVertex(m->state, 1));
        }
        motions.clear();
        if (goalTree_)
            goalTree_->list(motions);
        for (const Motion *m : motions)
        {
            if (m->parent == nullptr)
                data.addGoalVertex(ob::PlannerDataVertex(m->state, 2));
            else  // goal-tree edges point toward the goal, as a path runs
                data.addEdge(ob::PlannerDataVertex(m->state, 2), ob::PlannerDataVertex(m->parent->state, 2));
        }
        // The edge that joins the trees (between the two copies of the meeting state).
        if (connection_.first != nullptr)
            data.addEdge(ob::PlannerDataVertex(connection_.first, 1),
                         ob::PlannerDataVertex(connection_.second, 2));
        data.properties["iterations INTEGER"] = std::to_string(iterations_);
        data.properties["connector steps INTEGER"] = std::to_string(getConnectorSteps());
        data.properties["connector time REAL"] = std::to_string(connectorTime_);
    }
}  // namespace ompl_formation
