// Replays files through a fuzz harness's LLVMFuzzerTestOneInput without libFuzzer, so that every
// build (g++ alone included) runs the corpus and the reproducers as an ordinary test:
//   fuzz-replay-NAME FILE_OR_DIRECTORY...
// Exit code 0 when every input is answered (a ScenarioError is an answer); an escaped exception fails
// the run with the input's name, a crash or sanitizer report ends it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace fs = std::filesystem;

int main(int argc, char **argv)
{
    std::vector<fs::path> inputs;
    for (int i = 1; i < argc; ++i)
    {
        if (fs::is_directory(argv[i]))
        {
            for (const auto &e : fs::recursive_directory_iterator(argv[i]))
                if (e.is_regular_file())
                    inputs.push_back(e.path());
        }
        else
            inputs.emplace_back(argv[i]);
    }
    std::sort(inputs.begin(), inputs.end());
    if (inputs.empty())
    {
        std::cerr << argv[0] << ": no inputs\n";
        return 1;
    }
    for (const fs::path &input : inputs)
    {
        std::ifstream in(input, std::ios::binary);
        if (!in)
        {
            std::cerr << argv[0] << ": cannot read " << input << "\n";
            return 1;
        }
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        try
        {
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
        }
        catch (const std::exception &e)
        {
            std::cerr << argv[0] << ": " << input << ": escaped exception: " << e.what() << "\n";
            return 1;
        }
    }
    std::cout << argv[0] << ": " << inputs.size() << " inputs answered\n";
    return 0;
}
