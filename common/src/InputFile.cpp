#include "ompl_formation/common/InputFile.h"

#include "ompl_formation/common/ScenarioError.h"

#include <sys/stat.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace ompl_formation
{
    namespace
    {
        /** Closes a file descriptor on every path out. */
        struct Descriptor
        {
            int fd;
            ~Descriptor()
            {
                if (fd >= 0)
                    ::close(fd);
            }
        };
    }  // namespace

    std::string InputFile::read(const std::string &path, std::size_t limit)
    {
        // O_NONBLOCK: opening a FIFO without a writer must not hang before fstat() can refuse it.
        Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
        if (file.fd < 0)
            throw ScenarioError(path, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
        struct stat info
        {
        };
        if (::fstat(file.fd, &info) != 0)
            throw ScenarioError(path, 0, "", std::string("cannot read the file: ") + std::strerror(errno));
        if (S_ISDIR(info.st_mode))
            throw ScenarioError(path, 0, "", "expected a file, got a directory");
        if (!S_ISREG(info.st_mode))
            throw ScenarioError(path, 0, "", "expected a regular file (not a device, FIFO or socket)");
        const auto tooLarge = [&]
        {
            return ScenarioError(path, 0, "",
                                 "the file is larger than " + std::to_string(limit) + " bytes (the limit)");
        };
        if (static_cast<unsigned long long>(info.st_size) > limit)
            throw tooLarge();
        // Read up to one byte past the limit: a file that grows while read is caught as well.
        std::string text(static_cast<std::size_t>(info.st_size) + 1, '\0');
        std::size_t used = 0;
        for (;;)
        {
            if (used == text.size())
            {
                if (text.size() > limit)
                    throw tooLarge();
                text.resize(std::min(limit + 1, 2 * text.size()));
            }
            const ssize_t got = ::read(file.fd, &text[used], text.size() - used);
            if (got < 0 && errno == EINTR)
                continue;
            if (got < 0)
                throw ScenarioError(path, 0, "",
                                    std::string("cannot read the file: ") + std::strerror(errno));
            if (got == 0)
                break;
            used += static_cast<std::size_t>(got);
        }
        if (used > limit)
            throw tooLarge();
        text.resize(used);
        return text;
    }
}  // namespace ompl_formation
