// ScpSmoother shared by several processes (issue 15's decomposition across MPI ranks), with the
// processes played by threads over an in-memory SpacecraftExchange: the same trajectory as one alone.
#include "SmoothingTestSupport.h"

#include "ompl_formation/smoothing/ScpSmoother.h"
#include "ompl_formation/smoothing/SpacecraftExchange.h"
#include "ompl_formation/smoothing/TimeParameterization.h"

#include <ompl/util/RandomNumbers.h>

#include <catch2/catch.hpp>

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

using namespace ompl_formation;

namespace
{
    /** What the ranks of one job share: a slot per rank and a reusable barrier. */
    struct Board
    {
        explicit Board(unsigned int n) : size(n), blocks(n), flags(n), values(n) {}

        /** Returns once every rank has called it (the mutex orders the slots' writes before the reads). */
        void barrier()
        {
            std::unique_lock<std::mutex> lock(mutex);
            const unsigned long round = generation;
            if (++arrived == size)
            {
                arrived = 0;
                ++generation;
                changed.notify_all();
            }
            else
                changed.wait(lock, [&] { return generation != round; });
        }

        const unsigned int size;
        std::mutex mutex;
        std::condition_variable changed;
        unsigned int arrived{0};
        unsigned long generation{0};
        std::vector<std::vector<std::vector<double>>> blocks;
        std::vector<char> flags;
        std::vector<double> values;
    };

    /** Rank \a rank of a job of threads on \a board. */
    class ThreadExchange : public SpacecraftExchange
    {
      public:
        ThreadExchange(Board &board, unsigned int rank) : board_(board), rank_(rank) {}
        unsigned int rank() const override { return rank_; }
        unsigned int size() const override { return board_.size; }

        void allGather(std::vector<std::vector<double>> &blocks) const override
        {
            board_.blocks[rank_] = blocks;
            board_.barrier();
            for (std::size_t i = 0; i < blocks.size(); ++i)
                blocks[i] = board_.blocks[i % board_.size][i];
            board_.barrier();  // nobody writes the next round before all have read this one
        }

        bool any(bool flag) const override
        {
            board_.flags[rank_] = flag ? 1 : 0;
            board_.barrier();
            bool result = false;
            for (const char f : board_.flags)
                result = result || f != 0;
            board_.barrier();
            return result;
        }

        bool same(double value) const override
        {
            board_.values[rank_] = value;
            board_.barrier();
            bool result = true;
            for (const double v : board_.values)
                result = result && v == board_.values[0];
            board_.barrier();
            return result;
        }

      private:
        Board &board_;
        unsigned int rank_;
    };

    /** ConnectorRRT's plan of \a name, discretized, from seed 5. */
    Trajectory plannedStart(FormationSetup &setup)
    {
        ompl::RNG::setSeed(5);
        const auto path = smoothing_test::planned(setup, 10.0);
        REQUIRE(path.getStateCount() >= 2);
        TimeParameterization tp(setup.getFormationSpace());
        tp.configure(setup.getScenario());
        return tp.compute(path);
    }

    /** The results of \a ranks smoothers of \a setup sharing one job, rank r starting from starts[r]. */
    std::vector<SmoothingResult> smoothTogether(const FormationSetup &setup,
                                                const std::vector<Trajectory> &starts)
    {
        const unsigned int ranks = static_cast<unsigned int>(starts.size());
        Board board(ranks);
        std::vector<SmoothingResult> results(ranks);
        std::vector<std::thread> job;
        for (unsigned int r = 0; r < ranks; ++r)
            job.emplace_back(
                [&, r]
                {
                    ScpSmoother scp(setup);
                    scp.setThreads(1);
                    scp.setExchange(std::make_shared<ThreadExchange>(board, r));
                    results[r] = scp.smooth(starts[r]);
                });
        for (std::thread &t : job)
            t.join();
        return results;
    }

    void checkSameTrajectory(const Trajectory &a, const Trajectory &b)
    {
        REQUIRE(a.numSteps() == b.numSteps());
        for (unsigned int k = 0; k <= a.numSteps(); ++k)
            for (unsigned int i = 0; i < a.numSpacecraft(); ++i)
            {
                CHECK(a.at(k, i).force == b.at(k, i).force);
                CHECK(a.at(k, i).torque == b.at(k, i).torque);
                CHECK(a.at(k, i).position == b.at(k, i).position);
                CHECK(a.at(k, i).attitude.coeffs() == b.at(k, i).attitude.coeffs());
            }
    }
}  // namespace

TEST_CASE("SCP exchange: two or three processes give the trajectory of one alone", "[smoothing]")
{
    // Each spacecraft's program is the same wherever it is solved, and every decision after the
    // exchange is taken on the same data, so the split changes nothing, bit for bit.
    FormationSetup setup(smoothing_test::scenario("formation_shape_change"));
    const Trajectory initial = plannedStart(setup);
    REQUIRE(initial.numSpacecraft() >= 3);
    ScpSmoother alone(setup);
    alone.setThreads(1);
    const SmoothingResult reference = alone.smooth(initial);
    REQUIRE(reference.feasible);
    REQUIRE(reference.costAfter < reference.costBefore);
    for (const unsigned int ranks : {2u, 3u})
    {
        INFO(ranks << " processes");
        const std::vector<SmoothingResult> results =
            smoothTogether(setup, std::vector<Trajectory>(ranks, initial));
        for (const SmoothingResult &r : results)
        {
            CHECK(r.feasible);
            CHECK(r.iterations == reference.iterations);
            CHECK(r.costAfter == reference.costAfter);
            checkSameTrajectory(r.trajectory, reference.trajectory);
        }
    }
}

TEST_CASE("SCP exchange: processes that start from different trajectories are refused together",
          "[smoothing]")
{
    // Ranks that planned different paths would mix spacecraft of two plans: every rank stops, none
    // waits for the others, and each hands back its own start.
    FormationSetup setup(smoothing_test::scenario("formation_shape_change"));
    const Trajectory initial = plannedStart(setup);
    Trajectory other = initial;
    other.at(1, 0).force.x() += 1e-9;
    other.rebuild();
    const std::vector<SmoothingResult> results = smoothTogether(setup, {initial, other});
    for (const SmoothingResult &r : results)
    {
        CHECK(r.costAfter == r.costBefore);
        CHECK_THAT(r.fallback, Catch::Contains("different trajectories"));
    }
}
