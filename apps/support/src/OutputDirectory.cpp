#include "OutputDirectory.h"

#include <sys/file.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace ompl_formation::apps
{
    namespace
    {
        constexpr const char *stagingPrefix = ".staging-";

        std::string systemError()
        {
            return std::strerror(errno);
        }
    }  // namespace

    OutputDirectory::OutputDirectory(std::string dir, std::string program,
                                     std::vector<std::string> resultNames, std::string last)
        : OutputDirectory(
              std::move(dir), std::move(program),
              [names = std::move(resultNames)](const std::string &name)
              { return std::find(names.begin(), names.end(), name) != names.end(); },
              std::move(last))
    {
    }

    OutputDirectory::OutputDirectory(std::string dir, std::string program,
                                     std::function<bool(const std::string &)> isResult, std::string last)
        : dir_(std::move(dir)),
          program_(std::move(program)),
          last_(std::move(last)),
          isResult_(std::move(isResult))
    {
        const std::string where = "output directory '" + dir_ + "'";
        std::error_code error;
        fs::create_directories(dir_, error);
        if (error)
            throw std::runtime_error("cannot create " + where + ": " + error.message());
        if (!fs::is_directory(dir_, error))
            throw std::runtime_error(where + " exists and is not a directory");
        const std::string lockFile = dir_ + "/.lock";
        lock_ = ::open(lockFile.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (lock_ < 0)
            throw std::runtime_error("cannot write into " + where + ": " + systemError());
        if (::flock(lock_, LOCK_EX | LOCK_NB) != 0)
        {
            const std::string reason =
                errno == EWOULDBLOCK ? "another " + program_ +
                                           " run is writing its results there (it "
                                           "holds " +
                                           lockFile + "); wait for it to end or choose another directory"
                                     : systemError();
            ::close(lock_);
            lock_ = -1;
            throw std::runtime_error("cannot use " + where + ": " + reason);
        }
        // Holding the lock, no other run is writing: staging directories here are a killed run's.
        for (const auto &entry : fs::directory_iterator(dir_, error))
            if (entry.path().filename().string().rfind(stagingPrefix, 0) == 0)
                fs::remove_all(entry.path(), error);
        std::string pattern = dir_ + "/" + stagingPrefix + "XXXXXX";
        if (::mkdtemp(pattern.data()) == nullptr)
        {
            const std::string reason = systemError();
            ::close(lock_);
            throw std::runtime_error("cannot write into " + where + ": " + reason);
        }
        staging_ = pattern;
    }

    OutputDirectory::~OutputDirectory()
    {
        if (!committed_)
        {
            std::error_code ignored;  // a destructor reports nothing; the next run cleans up
            fs::remove_all(staging_, ignored);
        }
        if (lock_ >= 0)
            ::close(lock_);  // releases the flock
    }

    std::vector<std::string> OutputDirectory::stagedFiles() const
    {
        std::vector<std::string> names;
        for (const auto &entry : fs::directory_iterator(staging_))
        {
            const std::string name = entry.path().filename().string();
            if (entry.is_regular_file() && name.find(".partial") == std::string::npos)
                names.push_back(name);
        }
        std::sort(names.begin(), names.end());
        return names;
    }

    void OutputDirectory::commit()
    {
        const std::vector<std::string> staged = stagedFiles();
        const auto fail = [&](const std::string &what)
        { throw std::runtime_error(what + " in output directory '" + dir_ + "': " + systemError()); };
        // The summary goes first, so that no summary ever lists files of another run.
        if (::unlink((dir_ + "/" + last_).c_str()) != 0 && errno != ENOENT)
            fail("cannot remove the earlier " + last_);
        std::vector<std::string> earlier;
        for (const auto &entry : fs::directory_iterator(dir_))
        {
            const std::string name = entry.path().filename().string();
            if (entry.is_regular_file() && isResult_(name) &&
                std::find(staged.begin(), staged.end(), name) == staged.end())
                earlier.push_back(name);
        }
        for (const std::string &name : earlier)
            if (::unlink((dir_ + "/" + name).c_str()) != 0 && errno != ENOENT)
                fail("cannot remove the earlier run's " + name);
        std::vector<std::string> order;
        for (const std::string &name : staged)
            if (name != last_)
                order.push_back(name);
        if (std::find(staged.begin(), staged.end(), last_) != staged.end())
            order.push_back(last_);
        for (const std::string &name : order)
            if (std::rename((staging_ + "/" + name).c_str(), (dir_ + "/" + name).c_str()) != 0)
                fail("cannot move " + name + " into place");
        committed_ = true;
        std::error_code ignored;  // empty now; a failure to remove it leaves only an empty hidden directory
        fs::remove_all(staging_, ignored);
    }
}  // namespace ompl_formation::apps
