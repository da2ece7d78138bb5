// The consumers' one check: prints what failed and counts it.
#ifndef OMPL_FORMATION_CONSUMER_EXPECT_
#define OMPL_FORMATION_CONSUMER_EXPECT_

#include <iostream>

/** \brief Failed checks so far. */
inline int &failures()
{
    static int count = 0;
    return count;
}

/** \brief Prints "FAILED: what" and counts it unless \a condition holds. */
inline void expect(bool condition, const char *what)
{
    if (!condition)
    {
        std::cout << "FAILED: " << what << "\n";
        ++failures();
    }
}

#endif
