#ifndef OMPL_FORMATION_TESTS_COMMON_TEST_TIME_SCALE_
#define OMPL_FORMATION_TESTS_COMMON_TEST_TIME_SCALE_

// The factor by which tests stretch the time limits they give planners and smoothers. Under
// AddressSanitizer the same work takes several times as long (`make sanitize` sets the factor), and a
// test that checks a converged result must not see a time limit instead. Only limits are scaled: no
// test asserts wall-clock speed.
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ompl_formation::test
{
    /** \brief FORMATION_TEST_TIME_SCALE, a finite factor in [1, 1000]; 1 when unset. Throws
        std::invalid_argument naming the variable on any other value. */
    inline double timeScale()
    {
        const char *text = std::getenv("FORMATION_TEST_TIME_SCALE");
        if (text == nullptr || *text == '\0')
            return 1.0;
        char *end = nullptr;
        const double scale = std::strtod(text, &end);
        if (*end != '\0' || !std::isfinite(scale) || scale < 1.0 || scale > 1000.0)
            throw std::invalid_argument(
                std::string("FORMATION_TEST_TIME_SCALE: expected a number in [1, 1000], got '") + text + "'");
        return scale;
    }

    /** \brief \a seconds stretched by timeScale(). */
    inline double scaled(double seconds)
    {
        return seconds * timeScale();
    }
}  // namespace ompl_formation::test

#endif
