#ifndef OMPL_FORMATION_SMOOTHING_SRC_PARALLEL_FOR_
#define OMPL_FORMATION_SMOOTHING_SRC_PARALLEL_FOR_

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ompl_formation
{
    /** \brief The number of cores (at least 1). */
    inline unsigned int defaultThreadCount()
    {
        return std::max(1u, std::thread::hardware_concurrency());
    }

    /** \brief Calls \a body(i) for i = 0..count-1 on \a threads threads (the caller's among them),
        each taking the next index when it is done, so uneven items balance. \a body must touch only
        data of its own index (or read shared data). The first exception a call throws is rethrown
        here once every thread has stopped; the indices not yet taken are then skipped. */
    template <typename Body>
    void parallelFor(unsigned int count, unsigned int threads, const Body &body)
    {
        threads = std::max(1u, std::min(threads, count));
        if (threads == 1)
        {
            for (unsigned int i = 0; i < count; ++i)
                body(i);
            return;
        }
        std::atomic<unsigned int> next{0};
        std::mutex mutex;
        std::exception_ptr failure;
        const auto work = [&]
        {
            for (unsigned int i = next++; i < count; i = next++)
                try
                {
                    body(i);
                }
                catch (...)
                {
                    const std::lock_guard<std::mutex> lock(mutex);
                    if (!failure)
                        failure = std::current_exception();
                    next = count;
                }
        };
        std::vector<std::thread> pool;
        for (unsigned int t = 1; t < threads; ++t)
            pool.emplace_back(work);
        work();
        for (std::thread &t : pool)
            t.join();
        if (failure)
            std::rethrow_exception(failure);
    }
}  // namespace ompl_formation

#endif
