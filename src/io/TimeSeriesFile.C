#include "TimeSeriesFile.H"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace seep {

TimeSeriesFile::~TimeSeriesFile()
{
    if (fd_ >= 0) ::close(fd_);
}

void TimeSeriesFile::append(const std::string& lines)
{
    const auto fail = [&](const char* what) {
        throw std::runtime_error(path_.string() + ": cannot " + what + ": " + std::strerror(errno));
    };
    if (fd_ < 0)
    {
        std::filesystem::create_directories(path_.parent_path());
        fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
        if (fd_ < 0) fail("create it");
    }
    const off_t before = ::lseek(fd_, 0, SEEK_END);
    const ssize_t n = ::write(fd_, lines.data(), lines.size());
    if (n < 0) fail("write to it");
    if (std::size_t(n) != lines.size()) // the disk is full: take the part of a line back
    {
        if (::ftruncate(fd_, before) != 0) fail("write to it");
        errno = ENOSPC;
        fail("write to it");
    }
}

} // namespace seep
