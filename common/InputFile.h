#ifndef OMPL_FORMATION_COMMON_INPUT_FILE_
#define OMPL_FORMATION_COMMON_INPUT_FILE_

#include <cstddef>
#include <string>

namespace ompl_formation
{
    /** \brief Reads a whole problem or config file, refusing what is not one: a directory, a device or
        FIFO (e.g. /dev/zero, which would be read without end) and anything larger than maxBytes. */
    class InputFile
    {
      public:
        /** \brief Largest input file read, bytes (8 MiB): some 40 times a generated 1000-spacecraft
            scenario, and small enough that no reader's memory depends on what a hostile file holds. */
        static constexpr std::size_t maxBytes = 8u << 20;

        /** \brief The contents of \a path. \throws ScenarioError naming \a path (line 0) if it does not
            exist, is not a regular file, is larger than \a limit bytes or cannot be read. */
        static std::string read(const std::string &path, std::size_t limit = maxBytes);
    };
}  // namespace ompl_formation

#endif
