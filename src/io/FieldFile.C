// Field files in OpenFOAM's ASCII layout: writers format with std::to_chars (locale independent,
// fast) into a buffer that goes to an AtomicFile whenever it holds a megabyte; readers load the whole file
// and run a small hand-written scanner over it (std::from_chars, no iostreams per token).
#include "FieldFile.H"

#include "AtomicFile.H"

#include "Dictionary.H" // seep::InputError

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace seep {

namespace {

// ------------------------------------------------------------------------------------------
// Number formatting

int clampPrecision(int precision) { return std::clamp(precision, 1, 17); }

// printf("%.{precision}g") without the locale dependence of printf.
void appendDouble(std::string& out, double value, int precision)
{
    char buf[64];
    const auto res =
        std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::general, clampPrecision(precision));
    out.append(buf, res.ptr);
}

void appendLong(std::string& out, long value)
{
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof(buf), value);
    out.append(buf, res.ptr);
}

std::string header(const char* className, const std::string& location, const std::filesystem::path& file)
{
    std::string h;
    h += "// seepSph\n";
    h += "FoamFile\n{\n";
    h += "    version     2.0;\n";
    h += "    format      ascii;\n";
    h += "    class       ";
    h += className;
    h += ";\n";
    h += "    location    \"";
    h += location;
    h += "\";\n";
    h += "    object      ";
    h += file.filename().string();
    h += ";\n}\n";
    h += "// * * * //\n";
    return h;
}

// ------------------------------------------------------------------------------------------
// Reading

std::string readWholeFile(const std::filesystem::path& file)
{
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f)
    {
        throw InputError(file.string(), 0, std::string("cannot open field file: ") + std::strerror(errno));
    }
    std::string text;
    char buf[1 << 16];
    std::size_t n;
    // Size hint (the file may be a pipe or change under us; the loop below is what counts).
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec) text.reserve(static_cast<std::size_t>(size));
    while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0) text.append(buf, n);
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) throw InputError(file.string(), 0, "read error");
    return text;
}

bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Characters that end a number or a word.
bool isDelimiter(char c)
{
    return isSpace(c) || c == '(' || c == ')' || c == '{' || c == '}' || c == ';' || c == '/' || c == '"';
}

class Scanner
{
public:
    Scanner(const std::string& text, std::string fileName)
        : begin_(text.data()), p_(begin_), end_(text.data() + text.size()), file_(std::move(fileName))
    {}

    // At the end of the file the line is that of the last character (not the empty line after
    // a final newline).
    [[noreturn]] void fail(const std::string& message) const
    {
        const bool afterFinalNewline = p_ == end_ && p_ != begin_ && p_[-1] == '\n';
        fail(afterFinalNewline ? line_ - 1 : line_, message);
    }
    [[noreturn]] void fail(int line, const std::string& message) const { throw InputError(file_, line, message); }

    int line() const { return line_; }
    bool atEnd() const { return p_ == end_; }
    std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }
    char peek() const { return *p_; }

    // Skips white space and // and /* */ comments, counting lines.
    void skip()
    {
        while (p_ != end_)
        {
            const char c = *p_;
            if (c == '\n')
            {
                ++line_;
                ++p_;
            }
            else if (isSpace(c))
            {
                ++p_;
            }
            else if (c == '/' && p_ + 1 != end_ && p_[1] == '/')
            {
                p_ += 2;
                while (p_ != end_ && *p_ != '\n') ++p_;
            }
            else if (c == '/' && p_ + 1 != end_ && p_[1] == '*')
            {
                const int startLine = line_;
                p_ += 2;
                for (;;)
                {
                    if (p_ == end_) fail(startLine, "unterminated /* comment");
                    if (*p_ == '*' && p_ + 1 != end_ && p_[1] == '/')
                    {
                        p_ += 2;
                        break;
                    }
                    if (*p_ == '\n') ++line_;
                    ++p_;
                }
            }
            else
            {
                return;
            }
        }
    }

    // Text of the token at the current position, for messages.
    std::string describeNext() const
    {
        if (p_ == end_) return "end of file";
        const char* q = p_;
        if (isDelimiter(*q)) return std::string("'") + *q + "'";
        while (q != end_ && !isDelimiter(*q) && q - p_ < 40) ++q;
        return "'" + std::string(p_, q) + "'";
    }

    void expect(char c, const char* what)
    {
        skip();
        if (p_ == end_ || *p_ != c)
        {
            fail(std::string("expected '") + c + "' " + what + ", found " + describeNext());
        }
        ++p_;
    }

    bool tryConsume(char c)
    {
        skip();
        if (p_ != end_ && *p_ == c)
        {
            ++p_;
            return true;
        }
        return false;
    }

    // A word (keyword or unquoted value): everything up to a delimiter.
    std::string word()
    {
        skip();
        const char* start = p_;
        while (p_ != end_ && !isDelimiter(*p_)) ++p_;
        if (p_ == start) fail("expected a word, found " + describeNext());
        return std::string(start, p_);
    }

    // A double-quoted string (no escapes in field-file headers beyond \").
    std::string quoted()
    {
        skip();
        const int startLine = line_;
        ++p_; // opening quote
        std::string s;
        while (p_ != end_ && *p_ != '"')
        {
            if (*p_ == '\\' && p_ + 1 != end_) ++p_;
            if (*p_ == '\n') ++line_;
            s += *p_++;
        }
        if (p_ == end_) fail(startLine, "unterminated string");
        ++p_;
        return s;
    }

    double number()
    {
        skip();
        const char* start = p_;
        const char* q = p_;
        if (q != end_ && *q == '+') ++q; // from_chars does not take a leading '+'
        double v = 0.0;
        const auto res = std::from_chars(q, end_, v, std::chars_format::general);
        if (res.ec == std::errc::result_out_of_range)
        {
            fail("number out of range: " + describeNext());
        }
        if (res.ec != std::errc() || (res.ptr != end_ && !isDelimiter(*res.ptr)) ||
            (q != start && !(*q == '.' || (*q >= '0' && *q <= '9'))))
        {
            fail("expected a number, found " + describeNext());
        }
        p_ = res.ptr;
        return v;
    }

    long integer()
    {
        skip();
        const char* start = p_;
        const char* q = p_;
        if (q != end_ && *q == '+') ++q;
        long v = 0;
        const auto res = std::from_chars(q, end_, v);
        if (res.ec == std::errc::result_out_of_range)
        {
            fail("integer out of range: " + describeNext());
        }
        if (res.ec != std::errc() || (res.ptr != end_ && !isDelimiter(*res.ptr)) || (q != start && *q == '-'))
        {
            fail("expected an integer, found " + describeNext());
        }
        p_ = res.ptr;
        return v;
    }

private:
    const char* begin_;
    const char* p_;
    const char* end_;
    std::string file_;
    int line_ = 1;
};

// Reads `FoamFile { key value; ... }` and checks format and class.
void readHeader(Scanner& s, const char* expectedClass)
{
    s.skip();
    if (s.atEnd()) s.fail("empty file: expected a FoamFile header");
    const int headerLine = s.line();
    const std::string keyword = s.peek() == '"' ? std::string() : s.word();
    if (keyword != "FoamFile") s.fail(headerLine, "expected a FoamFile header");
    s.expect('{', "after FoamFile");

    struct Value
    {
        std::string text;
        int line;
    };
    std::map<std::string, Value> entries;
    for (;;)
    {
        s.skip();
        if (s.atEnd()) s.fail("missing '}' at end of the FoamFile header");
        if (s.tryConsume('}')) break;
        const int line = s.line();
        if (s.peek() == ';' || s.peek() == '(' || s.peek() == ')' || s.peek() == '{' || s.peek() == '"')
        {
            s.fail("expected a keyword in the FoamFile header, found " + s.describeNext());
        }
        const std::string key = s.word();
        std::string value;
        for (;;)
        {
            s.skip();
            if (s.atEnd()) s.fail(line, "missing ';' after FoamFile entry '" + key + "'");
            const char c = s.peek();
            if (c == ';')
            {
                s.expect(';', "");
                break;
            }
            if (c == '{' || c == '}' || c == '(' || c == ')')
            {
                s.fail("unexpected '" + std::string(1, c) + "' in FoamFile entry '" + key + "'");
            }
            if (!value.empty()) value += ' ';
            value += c == '"' ? s.quoted() : s.word();
        }
        entries[key] = Value{value, line};
    }

    if (auto it = entries.find("format"); it != entries.end() && it->second.text != "ascii")
    {
        s.fail(it->second.line, "format '" + it->second.text + "' is not supported (only ascii field files)");
    }
    const auto it = entries.find("class");
    if (it == entries.end())
    {
        s.fail(headerLine, std::string("FoamFile header has no class (expected ") + expectedClass + ")");
    }
    if (it->second.text != expectedClass)
    {
        s.fail(it->second.line, "wrong class '" + it->second.text + "': expected " + expectedClass);
    }
}

// Reads `N ( e0 e1 ... )` or the uniform form `N{e}`, then checks that only comments follow.
template<class T, class ReadElement>
std::vector<T> readList(Scanner& s, ReadElement readElement)
{
    s.skip();
    if (s.atEnd()) s.fail("missing list size after the FoamFile header");
    const int sizeLine = s.line();
    const long n = s.integer();
    if (n < 0) s.fail(sizeLine, "negative list size " + std::to_string(n));

    std::vector<T> values;
    if (s.tryConsume('{'))
    {
        const T v = readElement(s);
        s.expect('}', "after the value of a uniform list");
        values.assign(static_cast<std::size_t>(n), v);
    }
    else
    {
        s.expect('(', "after the list size");
        // Each entry takes at least two characters: do not trust a huge size blindly.
        values.reserve(std::min(static_cast<std::size_t>(n), s.remaining() / 2 + 1));
        for (long i = 0; i < n; ++i)
        {
            s.skip();
            if (s.atEnd())
            {
                s.fail("missing ')' at end of list: end of file after " + std::to_string(i) + " of " +
                       std::to_string(n) + " entries");
            }
            if (s.peek() == ')')
            {
                s.fail("count mismatch: list has " + std::to_string(i) + " entries but its size (line " +
                       std::to_string(sizeLine) + ") says " + std::to_string(n));
            }
            values.push_back(readElement(s));
        }
        s.skip();
        if (s.atEnd())
        {
            s.fail("missing ')' at end of list of " + std::to_string(n) + " entries");
        }
        if (s.peek() != ')')
        {
            s.fail("count mismatch: list has more than the " + std::to_string(n) + " entries its size (line " +
                   std::to_string(sizeLine) + ") says (or a missing ')'), found " + s.describeNext());
        }
        s.expect(')', "");
    }
    s.skip();
    if (!s.atEnd()) s.fail("unexpected " + s.describeNext() + " after the end of the list");
    return values;
}

template<class T, class ReadElement>
std::vector<T> readField(const std::filesystem::path& file, const char* className, ReadElement readElement)
{
    const std::string text = readWholeFile(file);
    Scanner s(text, file.string());
    readHeader(s, className);
    return readList<T>(s, readElement);
}

template<class T, class AppendElement>
void writeField(const std::filesystem::path& file, const char* className, const std::string& location, std::size_t n,
                const std::function<T(std::size_t)>& value, AppendElement appendElement)
{
    constexpr std::size_t flushAt = 1 << 20;
    AtomicFile out(file);
    std::string text = header(className, location, file);
    text.reserve(flushAt + 256);
    appendLong(text, static_cast<long>(n));
    text += "\n(\n";
    for (std::size_t i = 0; i < n; ++i)
    {
        appendElement(text, value(i));
        text += '\n';
        if (text.size() >= flushAt)
        {
            out.write(text);
            text.clear();
        }
    }
    text += ")\n";
    out.write(text);
    out.commit();
}

} // namespace

// ------------------------------------------------------------------------------------------

void writeScalarField(const std::filesystem::path& file, const std::string& location, std::size_t n,
                      const std::function<double(std::size_t)>& value, int precision)
{
    writeField<double>(file, "scalarField", location, n, value,
                       [precision](std::string& out, double v) { appendDouble(out, v, precision); });
}

void writeVectorField(const std::filesystem::path& file, const std::string& location, std::size_t n,
                      const std::function<Vector3(std::size_t)>& value, int precision)
{
    writeField<Vector3>(file, "vectorField", location, n, value, [precision](std::string& out, const Vector3& v) {
        out += '(';
        appendDouble(out, v[0], precision);
        out += ' ';
        appendDouble(out, v[1], precision);
        out += ' ';
        appendDouble(out, v[2], precision);
        out += ')';
    });
}

void writeLabelField(const std::filesystem::path& file, const std::string& location, std::size_t n,
                     const std::function<long(std::size_t)>& value)
{
    writeField<long>(file, "labelField", location, n, value, [](std::string& out, long v) { appendLong(out, v); });
}

void writeScalarField(const std::filesystem::path& file, const std::string& location, const std::vector<double>& values,
                      int precision)
{
    writeScalarField(
        file, location, values.size(), [&](std::size_t i) { return values[i]; }, precision);
}

void writeVectorField(const std::filesystem::path& file, const std::string& location,
                      const std::vector<Vector3>& values, int precision)
{
    writeVectorField(
        file, location, values.size(), [&](std::size_t i) { return values[i]; }, precision);
}

void writeLabelField(const std::filesystem::path& file, const std::string& location, const std::vector<long>& values)
{
    writeLabelField(file, location, values.size(), [&](std::size_t i) { return values[i]; });
}

std::vector<double> readScalarField(const std::filesystem::path& file)
{
    return readField<double>(file, "scalarField", [](Scanner& s) { return s.number(); });
}

std::vector<Vector3> readVectorField(const std::filesystem::path& file)
{
    return readField<Vector3>(file, "vectorField", [](Scanner& s) {
        s.expect('(', "at the start of a vector");
        Vector3 v;
        for (int k = 0; k < 3; ++k)
        {
            s.skip();
            if (!s.atEnd() && s.peek() == ')')
            {
                s.fail("vector has " + std::to_string(k) + " components, expected 3");
            }
            v[k] = s.number();
        }
        s.expect(')', "after the 3 components of a vector");
        return v;
    });
}

std::vector<long> readLabelField(const std::filesystem::path& file)
{
    return readField<long>(file, "labelField", [](Scanner& s) { return s.integer(); });
}

void writeFileAtomically(const std::filesystem::path& file, const std::string& text)
{
    AtomicFile out(file);
    out.write(text);
    out.commit();
}

std::string timeName(double time, int precision)
{
    if (time == 0.0) return "0"; // also for -0
    std::string s;
    appendDouble(s, time, precision);
    return s;
}

} // namespace seep
