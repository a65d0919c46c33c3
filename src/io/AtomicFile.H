/*---------------------------------------------------------------------------*\
Description
    A file written under a temporary name in its own directory and renamed into place by
    commit(), so that a reader never sees half a file and a failed write leaves the old file (or
    none). Destroyed without commit() (an exception on the way), the temporary is removed.
    Errors are std::runtime_error naming the file and the system's reason.
\*---------------------------------------------------------------------------*/
#pragma once

#include <cstdio>
#include <filesystem>
#include <string_view>

namespace seep {

class AtomicFile
{
public:
    explicit AtomicFile(std::filesystem::path file); // creates missing parent directories
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const void* data, std::size_t bytes);
    void write(std::string_view text) { write(text.data(), text.size()); }
    long position() const;                           // bytes written so far (the end: writes append)
    void overwrite(long at, std::string_view bytes); // patch earlier bytes, then back to the end
    void commit();                                   // close and rename into place

private:
    std::filesystem::path file_, tmp_;
    std::FILE* f_ = nullptr;
    [[noreturn]] void fail(const std::string& what, int err);
};

// `<file>.tmp<pid>`: the name AtomicFile writes `file` under (its directory is created if missing).
std::filesystem::path temporaryPathFor(const std::filesystem::path& file);

// A directory written under a hidden temporary name (`.<name>.tmp<pid>` beside it) and renamed
// into place, so that a kill leaves either the whole old directory or the whole new one:
//   const auto tmp = temporaryDirectoryFor(dir); ...write into tmp...; replaceDirectory(tmp, dir);
// replaceDirectory moves an existing `dir` aside first and removes it after.
std::filesystem::path temporaryDirectoryFor(const std::filesystem::path& dir);
void replaceDirectory(const std::filesystem::path& from, const std::filesystem::path& to);
// Removes the `.<name>.tmp<pid>` and `.<name>.old<pid>` directories in `parent` that a process
// killed inside temporaryDirectoryFor / replaceDirectory left behind.
void removeStaleTemporaryDirectories(const std::filesystem::path& parent);

} // namespace seep
