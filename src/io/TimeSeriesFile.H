/*---------------------------------------------------------------------------*\
Description
    A time series of text lines (postProcessing/<name>/<startTime>/p, flowRate.dat, ...): each
    append goes to the file with one write(2) of whole lines, so a kill at any instant leaves the
    lines written so far and nothing of the next (the kernel writes one call to a regular file whole
    or, out of space, fails it). The file is created, or emptied, by the first append: a run that
    stops on bad input writes nothing.
\*---------------------------------------------------------------------------*/
#pragma once

#include <filesystem>
#include <string>

namespace seep {

class TimeSeriesFile
{
public:
    explicit TimeSeriesFile(std::filesystem::path path = {}) : path_(std::move(path)) {}
    TimeSeriesFile(const TimeSeriesFile&) = delete;
    TimeSeriesFile& operator=(const TimeSeriesFile&) = delete;
    ~TimeSeriesFile();

    bool started() const { return fd_ >= 0; }
    const std::filesystem::path& path() const { return path_; }
    // `lines` ends with '\n'. Throws std::runtime_error naming the file if it cannot be written.
    void append(const std::string& lines);

private:
    std::filesystem::path path_;
    int fd_ = -1;
};

} // namespace seep
