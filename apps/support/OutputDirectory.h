#ifndef OMPL_FORMATION_APPS_SUPPORT_OUTPUT_DIRECTORY_
#define OMPL_FORMATION_APPS_SUPPORT_OUTPUT_DIRECTORY_

#include <functional>
#include <string>
#include <vector>

namespace ompl_formation::apps
{
    /** \brief A program's result directory that only ever holds one run's results, whole.

        The constructor, called before any planning, creates the directory, takes an exclusive lock
        on it (flock() of DIR/.lock, released when the process ends however it ends, so a second run
        on the same directory fails at once instead of mixing files) and creates a private staging
        directory DIR/.staging-XXXXXX, which also proves the directory writable. The run writes its
        files into staging(); commit() then removes the earlier run's result files (any file of DIR that
        is a result name and that this run did not write), renames every staged file into DIR and renames
        the file named \a last (the summary, which lists the run's files) last. A reader therefore
        sees either the earlier run's results, or a directory without \a last while commit() runs, or
        this run's results: a run's results are the files its summary lists. Without commit() (an
        error, a full disk), the staging directory is removed and DIR is left as it was; one left by
        a killed process is removed by the next run, which holds the lock. */
    class OutputDirectory
    {
      public:
        /** \brief Opens \a dir for \a program (its name in messages); \a resultNames are every file
            name a run of the program may write there, \a last the one committed last.
            \throws std::runtime_error naming the directory if it cannot be created or written, or if
            another process holds its lock. */
        OutputDirectory(std::string dir, std::string program, std::vector<std::string> resultNames,
                        std::string last);
        /** \brief As above for a program whose result names are not a fixed list (formation-ocp's
            phase_K.csv, one per phase): \a isResult tells whether a file name is one. */
        OutputDirectory(std::string dir, std::string program,
                        std::function<bool(const std::string &)> isResult, std::string last);
        /** \brief Removes the staging directory if commit() did not run; releases the lock. */
        ~OutputDirectory();
        OutputDirectory(const OutputDirectory &) = delete;
        OutputDirectory &operator=(const OutputDirectory &) = delete;

        /** \brief The directory the results end up in. */
        const std::string &directory() const { return dir_; }
        /** \brief The private directory to write this run's files into before commit(). */
        const std::string &staging() const { return staging_; }
        /** \brief The names of the files staged so far (sorted; unfinished "*.partial*" files left out). */
        std::vector<std::string> stagedFiles() const;

        /** \brief Moves the staged files into directory() (the \a last one last) after removing the
            earlier run's result files that this run did not write; then removes the staging directory.
            \throws std::runtime_error if a file cannot be moved or removed. */
        void commit();

      private:
        std::string dir_, program_, staging_, last_;
        std::function<bool(const std::string &)> isResult_;
        int lock_{-1};
        bool committed_{false};
    };
}  // namespace ompl_formation::apps

#endif
