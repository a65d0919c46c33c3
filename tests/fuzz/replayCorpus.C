// Runs a fuzz target's corpus through it without libFuzzer (ctest, in the normal and the
// sanitizer builds): every file of the directories given must pass LLVMFuzzerTestOneInput.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
    long inputs = 0;
    for (int a = 1; a < argc; ++a)
        for (const auto& file : std::filesystem::directory_iterator(argv[a]))
        {
            std::ifstream in(file.path(), std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            ++inputs;
        }
    std::cout << inputs << " inputs passed\n";
    return inputs > 0 ? 0 : 1;
}
