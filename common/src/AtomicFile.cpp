#include "ompl_formation/common/AtomicFile.h"

#include <sys/stat.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace ompl_formation
{
    namespace
    {
        /** A new, empty file "<path>.partial-XXXXXX" of a name no other writer has (mkstemp). */
        std::string uniquePartial(const std::string &path)
        {
            std::string name = path + ".partial-XXXXXX";
            const int fd = ::mkstemp(name.data());
            if (fd < 0)
                throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
            ::fchmod(fd, 0644);  // mkstemp's 0600 would hide results from other users
            ::close(fd);
            return name;
        }
    }  // namespace

    AtomicFile::AtomicFile(std::string path)
        : path_(std::move(path)), partial_(uniquePartial(path_)), out_(partial_)
    {
        if (!out_)
        {
            std::remove(partial_.c_str());
            throw std::runtime_error("cannot write " + partial_);
        }
        out_.precision(17);
    }

    AtomicFile::~AtomicFile()
    {
        if (!committed_)
        {
            out_.close();
            std::remove(partial_.c_str());
        }
    }

    void AtomicFile::commit()
    {
        // close() flushes: a full disk shows there at the latest.
        out_.close();
        if (!out_)
            throw std::runtime_error("writing " + path_ + " failed (disk full?); the file was not written");
        if (std::rename(partial_.c_str(), path_.c_str()) != 0)
            throw std::runtime_error("cannot rename " + partial_ + " to " + path_ + ": " +
                                     std::strerror(errno));
        committed_ = true;
    }
}  // namespace ompl_formation
