#include "ompl_formation/common/AtomicFile.h"

#include <cstdio>
#include <stdexcept>

namespace ompl_formation
{
    AtomicFile::AtomicFile(std::string path)
        : path_(std::move(path)), partial_(path_ + ".partial"), out_(partial_)
    {
        if (!out_)
            throw std::runtime_error("cannot write " + partial_);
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
        out_.flush();
        if (!out_)
            throw std::runtime_error("writing " + partial_ + " failed");
        out_.close();
        if (std::rename(partial_.c_str(), path_.c_str()) != 0)
            throw std::runtime_error("cannot rename " + partial_ + " to " + path_);
        committed_ = true;
    }
}  // namespace ompl_formation
