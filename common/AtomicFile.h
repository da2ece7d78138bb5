#ifndef OMPL_FORMATION_COMMON_ATOMIC_FILE_
#define OMPL_FORMATION_COMMON_ATOMIC_FILE_

#include <fstream>
#include <string>

namespace ompl_formation
{
    /** \brief A result file that appears whole or not at all: written to "<path>.partial-XXXXXX" (a
        name unique to this writer, mkstemp(), so that two writers of one path never share one),
        renamed to \a path by commit(); dropped if the writer is destroyed before (an error, an
        interruption). */
    class AtomicFile
    {
      public:
        /** \brief Creates and opens "<path>.partial-XXXXXX" for writing. \throws std::runtime_error if it
            cannot. */
        explicit AtomicFile(std::string path);
        ~AtomicFile();
        AtomicFile(const AtomicFile &) = delete;
        AtomicFile &operator=(const AtomicFile &) = delete;

        /** \brief The stream to write to. */
        std::ofstream &stream() { return out_; }

        /** \brief Flushes and closes, checks that every write succeeded and renames into place.
            \throws std::runtime_error (the partial file is removed by the destructor) */
        void commit();

      private:
        std::string path_, partial_;
        std::ofstream out_;
        bool committed_{false};
    };
}  // namespace ompl_formation

#endif
