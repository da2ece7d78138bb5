// Test support shared by the tests that read the files a writer or a program left.
#ifndef OMPL_FORMATION_TESTS_COMMON_TEST_FILES_
#define OMPL_FORMATION_TESTS_COMMON_TEST_FILES_

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ompl_formation::test
{
    /** \brief The whole content of \a file ("" if it cannot be read). */
    inline std::string readText(const std::filesystem::path &file)
    {
        std::ifstream in(file);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /** \brief How often \a what occurs in \a text (overlapping occurrences counted). */
    inline std::size_t occurrences(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
            ++n;
        return n;
    }

    /** \brief The names of the entries of \a dir that are not hidden (a result directory's lock file
        and staging directories are), sorted. */
    inline std::vector<std::string> visibleFiles(const std::filesystem::path &dir)
    {
        std::vector<std::string> out;
        for (const auto &e : std::filesystem::directory_iterator(dir))
            if (e.path().filename().string()[0] != '.')
                out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
}  // namespace ompl_formation::test

#endif
