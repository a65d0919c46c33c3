// libFuzzer target for the dictionary parser (etc/fuzzTests runs it; corpus/dictionary/ seeds it).
// Any text must either parse or raise an InputError that names the file; every typed read of every
// entry must likewise return or raise an InputError. Anything else (another exception, a crash, a
// sanitizer report, a hang, memory beyond libFuzzer's limit) is a finding.
#include "Dictionary.H"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

const std::string fileName = "fuzz/system/caseDict";

void expectNamesFile(const seep::InputError& e)
{
    const std::string what = e.what();
    if (e.file().empty() || what.rfind(e.file(), 0) != 0 || e.message().empty())
    {
        std::fprintf(stderr, "InputError without a file or message: '%s'\n", what.c_str());
        std::abort();
    }
}

template<class Read>
void attempt(Read read)
{
    try
    {
        read();
    }
    catch (const seep::InputError& e)
    {
        expectNamesFile(e);
    }
}

// Every reader of Dictionary.H on every entry, sub-dictionaries and list dictionaries included.
void readEverything(const seep::Dictionary& dict, int depth)
{
    attempt([&] { dict.checkKeywords({"type", "value", "startTime", "endTime", "dp"}); });
    for (const std::string& key : dict.keys())
    {
        if (dict.isDict(key))
        {
            attempt([&] { readEverything(dict.subDict(key), depth + 1); });
            continue;
        }
        attempt([&] { dict.get<double>(key); });
        attempt([&] { dict.get<int>(key); });
        attempt([&] { dict.get<long>(key); });
        attempt([&] { dict.get<bool>(key); });
        attempt([&] { dict.get<std::string>(key); });
        attempt([&] { dict.getOrDefault<double>(key, 1.0); });
        attempt([&] { dict.getNumbers(key, 2); });
        attempt([&] { dict.getNumbers(key, 3); });
        attempt([&] { dict.getScalarList(key); });
        attempt([&] { dict.getVectorList(key, 2); });
        attempt([&] { dict.getVectorList(key, 3); });
        attempt([&] { dict.getQuantity(key, seep::Dimension::hydraulicConductivity); });
        attempt([&] { dict.getQuantity(key, seep::Dimension::dimensionless); });
        attempt([&] { dict.getVectorQuantity(key, 3, seep::Dimension::acceleration); });
        attempt([&] { dict.getWord(key, {"on", "off", "Verlet", "symplectic"}); });
        attempt([&] {
            if (depth < 8)
            {
                for (const auto& element : dict.getDictList(key)) readEverything(element.second, depth + 1);
            }
        });
    }
    attempt([&] { dict.entry("missingKeyword"); });
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try
    {
        const seep::Dictionary dict = seep::Dictionary::parse(text, fileName);
        readEverything(dict, 0);
    }
    catch (const seep::InputError& e)
    {
        expectNamesFile(e);
    }
    return 0;
}
