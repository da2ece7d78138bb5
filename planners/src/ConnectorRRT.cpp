#include "ompl_formation/planners/ConnectorRRT.h"

#include "ompl_formation/spaces/FormationMotionValidator.h"

#include "ompl_formation/planners/DirectConnector.h"
#include "ompl_formation/planners/PotentialConnector.h"
#include "ompl_formation/planners/RandomConnector.h"
#include "ompl_formation/spaces/FormationValidityChecker.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

#include <chrono>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_formation
{
    ConnectorRRT::ConnectorRRT(const ob::SpaceInformationPtr &si, ConstraintModelPtr model)
        : ob::Planner(si, "ConnectorRRT"), model_(std::move(model))
    {
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
        specs_.directed = true;
        declareParam<std::string>("connector", this, &ConnectorRRT::setConnector, &ConnectorRRT::getConnector,
                                  "direct,potential,random");
        declareParam<double>("range", this, &ConnectorRRT::setRange, &ConnectorRRT::getRange, "0.:1.:10000.");
        declareParam<double>("step", this, &ConnectorRRT::setStep, &ConnectorRRT::getStep, "0.001:0.01:100.");
        declareParam<double>("angular_step", this, &ConnectorRRT::setAngularStep,
                             &ConnectorRRT::getAngularStep, "0.001:0.01:3.14");
        declareParam<double>("ka", this, &ConnectorRRT::setKa, &ConnectorRRT::getKa, "0.:0.1:100.");
        declareParam<unsigned int>("trials", this, &ConnectorRRT::setTrials, &ConnectorRRT::getTrials,
                                   "1:1:1000");
        declareParam<double>("radius", this, &ConnectorRRT::setRadius, &ConnectorRRT::getRadius,
                             "0.:0.1:10000.");
        declareParam<bool>("direct_start", this, &ConnectorRRT::setDirectStart, &ConnectorRRT::getDirectStart,
                           "0,1");
        declareParam<unsigned int>("max_connector_steps", this, &ConnectorRRT::setMaxConnectorSteps,
                                   &ConnectorRRT::getMaxConnectorSteps, "0:1:1000000");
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
        if (name != "direct" && name != "potential" && name != "random")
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
        if (connectorName_ == "direct")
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
            p->setOrientationWeight(ka_);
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
        if (!model_)
            throw ompl::Exception(
                "ConnectorRRT needs a ConstraintModel: pass one, or use a FormationValidityChecker");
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

    ob::PlannerStatus ConnectorRRT::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (goal == nullptr)
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        while (const ob::State *st = pis_.nextStart())
            startTree_->add(new Motion{si_->cloneState(st), nullptr});
        if (startTree_->size() == 0)
            return ob::PlannerStatus::INVALID_START;
        if (!goal->couldSample())
            return ob::PlannerStatus::INVALID_GOAL;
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
        bool startIsA = true;
        Motion *meetA = nullptr, *meetB = nullptr;
        while (!ptc)
        {
            // Keep drawing goal states while the goal tree is small, as RRTConnect does.
            if (goalTree_->size() == 0 || pis_.getSampledGoalsCount() < goalTree_->size() / 2)
            {
                if (const ob::State *g =
                        pis_.nextGoal(goalTree_->size() == 0 ? ptc : ob::plannerAlwaysTerminatingCondition()))
                    goalTree_->add(new Motion{si_->cloneState(g), nullptr});
                if (goalTree_->size() == 0)
                    break;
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
            startIsA = !startIsA;
        }
        si_->freeState(alpha);
        if (meetA == nullptr)
        {
            if (goalTree_->size() == 0)
                return ob::PlannerStatus::INVALID_GOAL;
            return ob::PlannerStatus::TIMEOUT;
        }
        // meetA (start tree) and meetB (goal tree) hold the same state.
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
        data.properties["iterations INTEGER"] = std::to_string(iterations_);
        data.properties["connector steps INTEGER"] = std::to_string(getConnectorSteps());
        data.properties["connector time REAL"] = std::to_string(connectorTime_);
    }
}  // namespace ompl_formation
