// The message of the InputError that `action` throws; a test failure, and "", if it throws none.
#pragma once

#include "Dictionary.H"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace seep::test {

inline std::string inputErrorOf(const std::function<void()>& action)
{
    try
    {
        action();
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
}

} // namespace seep::test
