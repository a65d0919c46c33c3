/*---------------------------------------------------------------------------*\
Description
    Run-time selection by `type` (OpenFOAM's addToRunTimeSelectionTable): a table of the
    constructors of the types derived from Base, filled by one registration line in each
    derived type's own file, and read by the code that builds them from a dictionary. An unknown
    type is an InputError at the file and line of the keyword, listing the registered types and
    suggesting the nearest.

    The table is a function-local static (filled during static initialisation, in any order). A
    library with registrations is an OBJECT library (CMake), so that the linker keeps the objects
    whose only use is their registration.

Usage
    // the base: its constructor arguments
    using FunctionObjectTable = RunTimeSelectionTable<FunctionObject<2>, const FunctionObjectArgs&>;

    // in Probes.C: one line
    SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(FunctionObjectTable, probes, [](const FunctionObjectArgs& a) {
        return std::make_unique<Probes<2>>(a);
    });

    // building one from controlDict's functions { p { type probes; ... } }
    auto object = FunctionObjectTable::select(dict, "type")(args);
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

namespace seep {

template<class Base, class... Args>
class RunTimeSelectionTable
{
public:
    using Constructor = std::function<std::unique_ptr<Base>(Args...)>;

    // Registers `type` (at static initialisation); a type registered twice is a programming error.
    struct Add
    {
        Add(const std::string& type, Constructor c)
        {
            if (!table().emplace(type, std::move(c)).second)
                throw std::logic_error("RunTimeSelectionTable: type '" + type + "' registered twice");
        }
    };

    static std::set<std::string> types()
    {
        std::set<std::string> t;
        for (const auto& [name, c] : table()) t.insert(name);
        return t;
    }

    // The constructor of the type named by d's `keyword`; an unknown one fails at its file and line.
    static const Constructor& select(const Dictionary& d, const std::string& keyword = "type")
    {
        return table().at(d.getWord(keyword, types()));
    }

    static const Constructor& constructor(const std::string& type) { return table().at(type); }

private:
    static std::map<std::string, Constructor>& table()
    {
        static std::map<std::string, Constructor> t;
        return t;
    }
};

} // namespace seep

#define SEEP_RTS_CONCAT_(a, b) a##b
#define SEEP_RTS_CONCAT(a, b) SEEP_RTS_CONCAT_(a, b)

// Registers `type` (a bare word) in Table with the callable `make` (a lambda or function
// returning std::unique_ptr<Base>).
#define SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(Table, type, make)                                                        \
    namespace {                                                                                                        \
    const Table::Add SEEP_RTS_CONCAT(addToTable_, __LINE__)(#type, make);                                              \
    }
