/*---------------------------------------------------------------------------*\
Description
    OpenFOAM-syntax dictionaries: `key value;`, sub-dictionaries `{ }`, lists `( )`,
    vectors `(x y z)`, comments, `#include "file"`, `$macro` and scoped `$sub.key` / `$:a.b`.
    Every entry remembers the file and line it came from so that each error can name them.
    Physical quantities may carry a unit, `K 1e-3 [cm/s];`, or OpenFOAM's dimension set before the
    value, `nu [0 2 -1 0 0 0 0] 1e-06;` (getQuantity); a bare number is in SI units.
\*---------------------------------------------------------------------------*/
#pragma once

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace seep {

// A user error in a case file. what() is one ready-to-print message of the form
//   "<file>:<line>: <message>"   (or "<file>: <message>" when no line applies).
class InputError : public std::runtime_error
{
public:
    InputError(const std::string& file, int line, const std::string& message);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    int line_;
    std::string message_;
};

// Where a piece of input came from.
struct SourcePosition
{
    std::string file;
    int line = 0;
};

// One token of a primitive entry: a word, a number, a quoted string or punctuation `( ) { } ;`.
struct Token
{
    enum class Type { word, number, string, punctuation };
    Type type = Type::word;
    std::string text; // as written (strings without quotes)
    SourcePosition where;
    std::string macro; // the `$name` it was copied from where it is used, if any (for messages)
};

class Dictionary;

// The physical dimension of a quantity: the exponents of OpenFOAM's base units kg m s K mol A cd,
// and the name messages call it by ("K is a velocity (hydraulic conductivity): ..."). Two
// dimensions are equal when their exponents are; the names only differ in what a message says.
struct Dimension
{
    std::array<int, 7> exponents{};
    const char* name = "dimensionless";

    bool operator==(const Dimension& other) const { return exponents == other.exponents; }
    bool operator!=(const Dimension& other) const { return !(*this == other); }

    static const Dimension dimensionless;
    static const Dimension length;
    static const Dimension area;
    static const Dimension permeability; // intrinsic permeability k: an area
    static const Dimension velocity;
    static const Dimension hydraulicConductivity; // K: a velocity
    static const Dimension time;
    static const Dimension acceleration;
    static const Dimension density;
    static const Dimension pressure;
    static const Dimension dynamicViscosity;
};

inline constexpr Dimension Dimension::dimensionless{{0, 0, 0, 0, 0, 0, 0}, "dimensionless"};
inline constexpr Dimension Dimension::length{{0, 1, 0, 0, 0, 0, 0}, "a length"};
inline constexpr Dimension Dimension::area{{0, 2, 0, 0, 0, 0, 0}, "an area"};
inline constexpr Dimension Dimension::permeability{{0, 2, 0, 0, 0, 0, 0}, "an area (intrinsic permeability)"};
inline constexpr Dimension Dimension::velocity{{0, 1, -1, 0, 0, 0, 0}, "a velocity"};
inline constexpr Dimension Dimension::hydraulicConductivity{{0, 1, -1, 0, 0, 0, 0},
                                                            "a velocity (hydraulic conductivity)"};
inline constexpr Dimension Dimension::time{{0, 0, 1, 0, 0, 0, 0}, "a time"};
inline constexpr Dimension Dimension::acceleration{{0, 1, -2, 0, 0, 0, 0}, "an acceleration"};
inline constexpr Dimension Dimension::density{{1, -3, 0, 0, 0, 0, 0}, "a density"};
inline constexpr Dimension Dimension::pressure{{1, -1, -2, 0, 0, 0, 0}, "a pressure"};
inline constexpr Dimension Dimension::dynamicViscosity{{1, -1, -1, 0, 0, 0, 0}, "a dynamic viscosity"};

// The units a quantity of dimension `d` may be written in (`value [unit]`), in the order messages
// and the README list them; empty for a dimensionless one.
std::vector<std::string> unitNames(const Dimension& d);

// A value: either a sub-dictionary or a sequence of tokens (a primitive entry, which may be a list).
class Entry
{
public:
    std::string keyword;
    SourcePosition where;
    std::vector<Token> tokens;        // empty for a dictionary entry
    std::shared_ptr<Dictionary> dict; // non-null for a dictionary entry
    // Set when a `$macro` named this entry: such user parameters (`H1 10;` used as `$H1`)
    // are not unknown keywords to checkKeywords.
    mutable bool usedAsMacro = false;

    bool isDict() const { return dict != nullptr; }
};

class Dictionary
{
public:
    Dictionary() = default;

    // Parse a file. Handles the FoamFile header (read, checked for syntax, then dropped from the
    // entries), #include "relative/to/this/file", #includeEtc is not supported (error),
    // $macro expansion (at parse time, from entries seen earlier in this or enclosing
    // dictionaries, `$a.b` for nested, `$:a.b` from the top). Throws InputError.
    static Dictionary readFile(const std::filesystem::path& file);
    // Same for text held in memory; `fileName` is used in messages and to resolve #include.
    static Dictionary parse(const std::string& text, const std::string& fileName);

    // Name used in messages: the file path, plus "/sub/dict" for sub-dictionaries.
    const std::string& name() const { return name_; }
    const SourcePosition& where() const { return where_; }

    bool found(const std::string& keyword) const;
    bool isDict(const std::string& keyword) const;
    const Entry& entry(const std::string& keyword) const;        // InputError if missing
    const Dictionary& subDict(const std::string& keyword) const; // InputError if missing / not a dict
    // "found '<value>'" as the errors say it (with the macro it came from, if any), for callers' messages
    std::string foundText(const std::string& keyword) const;
    std::vector<std::string> keys() const; // in file order
    const std::vector<Entry>& entries() const { return entries_; }

    // Typed reads of a single-valued entry `key value;`. Errors (missing, wrong type, extra tokens)
    // name file, line and keyword. Supported T: double, int, long, bool (true/false on/off yes/no),
    // std::string (a word or a quoted string). A unit or dimension set (`key 1 [m];`) is an error:
    // "keyword 'key' takes no unit" (read physical quantities with getQuantity).
    template<class T>
    T get(const std::string& keyword) const;
    template<class T>
    T getOrDefault(const std::string& keyword, const T& deflt) const;

    // A physical quantity of dimension `d`, in SI units: `key 1e-5;` (SI), `key 1e-3 [cm/s];` (a
    // unit of that dimension, unitNames(d)) or `key [0 1 -1 0 0 0 0] 1e-5;` (OpenFOAM's dimension
    // set, 7 or the older 5 exponents of kg m s K mol A cd, which must be d's; the value is SI).
    // A unit that is a power of ten of the SI one shifts the number's decimal exponent, so
    // `1e-3 [cm/s]` is the same double as `1e-5`; any other factor is one rounded multiplication or
    // division (`1 [m/day]` is 1.0 / 86400). Errors name file, line and keyword: an unknown unit
    // (the nearest of that dimension suggested, its units listed), a unit or a dimension set of
    // another dimension, unbalanced or misplaced brackets; a bare value reads as get<double>.
    double getQuantity(const std::string& keyword, const Dimension& d) const;
    double getQuantityOrDefault(const std::string& keyword, const Dimension& d, double deflt) const;
    // The same for a vector, `key (x y z) [unit];` or `key [dimension set] (x y z);`: n numbers.
    std::vector<double> getVectorQuantity(const std::string& keyword, std::size_t n, const Dimension& d) const;

    // `key (x y z);` or `key (x y);` -> a vector of exactly n numbers (n = 2 or 3).
    std::vector<double> getNumbers(const std::string& keyword, std::size_t n) const;
    // `key (a b c ...);` -> any number of scalars
    std::vector<double> getScalarList(const std::string& keyword) const;
    // `key ((x y z) (x y z) ...);` -> list of n-vectors
    std::vector<std::vector<double>> getVectorList(const std::string& keyword, std::size_t n) const;
    // `key ( name1 { ... } name2 { ... } { ... } );` -> (name, dictionary) pairs in list order; the
    // name is empty for an element written as `{ ... }`. Each dictionary keeps its own lines.
    std::vector<std::pair<std::string, Dictionary>> getDictList(const std::string& keyword) const;
    // A word that must be one of `allowed`; otherwise an error listing them.
    std::string getWord(const std::string& keyword, const std::set<std::string>& allowed) const;
    std::string getWordOrDefault(const std::string& keyword, const std::set<std::string>& allowed,
                                 const std::string& deflt) const;

    // Errors if any keyword here is not in `allowed` (entries used as macros excepted), suggesting the nearest allowed
    // one (Levenshtein distance <= 3) as "did you mean 'xxx'?".
    void checkKeywords(const std::set<std::string>& allowed) const;

    // An error about this dictionary or one of its entries (for range checks done by callers).
    [[noreturn]] void fail(const std::string& keyword, const std::string& message) const;
    // The same as a warning (warnInput): the input is legal but probably not what was meant.
    void warn(const std::string& keyword, const std::string& message) const;

    // Building in code (tests, defaults)
    void set(const std::string& keyword, const std::string& valueText);

private:
    friend class DictionaryParser;
    std::string name_;
    SourcePosition where_;
    std::vector<Entry> entries_;

    const Entry* lookup(const std::string& keyword) const;
    void add(Entry entry); // a later duplicate keyword replaces the earlier one
};

// Prints "Warning: <file>:<line>: <message>" to stderr at once (the run's log holds it above the
// run). Counted by inputWarningCount() for the summary at the end of a run.
void warnInput(const std::string& file, int line, const std::string& message);
int inputWarningCount();

// Nearest of `candidates` to `word` by edit distance, or "" when none is within 3 edits.
std::string nearestWord(const std::string& word, const std::set<std::string>& candidates);

} // namespace seep
