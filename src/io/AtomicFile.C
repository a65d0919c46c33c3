#include "AtomicFile.H"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace seep {

std::filesystem::path temporaryPathFor(const std::filesystem::path& file)
{
    const std::filesystem::path dir = file.parent_path();
    if (!dir.empty())
    {
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec) throw std::runtime_error("cannot create directory " + dir.string() + ": " + ec.message());
    }
    std::filesystem::path tmp = file;
    tmp += ".tmp" + std::to_string(static_cast<long>(::getpid()));
    return tmp;
}

std::filesystem::path temporaryDirectoryFor(const std::filesystem::path& dir)
{
    return dir.parent_path() / ("." + dir.filename().string() + ".tmp" + std::to_string(static_cast<long>(::getpid())));
}

void replaceDirectory(const std::filesystem::path& from, const std::filesystem::path& to)
{
    std::error_code ec;
    std::filesystem::path aside;
    if (std::filesystem::exists(to))
    {
        aside =
            to.parent_path() / ("." + to.filename().string() + ".old" + std::to_string(static_cast<long>(::getpid())));
        std::filesystem::remove_all(aside, ec);
        std::filesystem::rename(to, aside, ec);
        if (ec) throw std::runtime_error("cannot move " + to.string() + " aside: " + ec.message());
    }
    std::filesystem::rename(from, to, ec);
    if (ec) throw std::runtime_error("cannot rename " + from.string() + " to " + to.string() + ": " + ec.message());
    if (!aside.empty()) std::filesystem::remove_all(aside, ec);
}

void removeStaleTemporaryDirectories(const std::filesystem::path& parent)
{
    std::vector<std::filesystem::path> stale;
    for (const auto& e : std::filesystem::directory_iterator(parent))
    {
        const std::string n = e.path().filename().string();
        const std::size_t at = n.rfind('.'); // .<name>.<tag><pid>
        if (!e.is_directory() || n[0] != '.' || at == 0 || at == std::string::npos || at == 1) continue;
        const std::string tag = n.substr(at + 1, 3), pid = n.substr(at + 4);
        if ((tag == "tmp" || tag == "old") && !pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos)
            stale.push_back(e.path());
    }
    for (const auto& p : stale) std::filesystem::remove_all(p);
}

AtomicFile::AtomicFile(std::filesystem::path file) : file_(std::move(file)), tmp_(temporaryPathFor(file_))
{
    f_ = std::fopen(tmp_.c_str(), "wb");
    if (!f_) throw std::runtime_error("cannot write " + tmp_.string() + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile()
{
    if (!f_) return;
    std::fclose(f_);
    std::remove(tmp_.c_str());
}

void AtomicFile::fail(const std::string& what, int err)
{
    if (f_) std::fclose(f_);
    f_ = nullptr;
    std::remove(tmp_.c_str());
    throw std::runtime_error(what + " " + file_.string() + ": " + std::strerror(err));
}

void AtomicFile::write(const void* data, std::size_t bytes)
{
    if (bytes > 0 && std::fwrite(data, 1, bytes, f_) != bytes) fail("cannot write", errno);
}

long AtomicFile::position() const { return std::ftell(f_); }

void AtomicFile::overwrite(long at, std::string_view bytes)
{
    if (std::fseek(f_, at, SEEK_SET) != 0) fail("cannot seek in", errno);
    write(bytes);
    if (std::fseek(f_, 0, SEEK_END) != 0) fail("cannot seek in", errno);
}

void AtomicFile::commit()
{
    std::FILE* f = f_;
    f_ = nullptr;
    if (std::fclose(f) != 0)
    {
        const int err = errno;
        std::remove(tmp_.c_str());
        throw std::runtime_error("cannot write " + file_.string() + ": " + std::strerror(err));
    }
    std::error_code ec;
    std::filesystem::rename(tmp_, file_, ec);
    if (ec)
    {
        std::remove(tmp_.c_str());
        throw std::runtime_error("cannot rename " + tmp_.string() + " to " + file_.string() + ": " + ec.message());
    }
}

} // namespace seep
