// Errors of the run controls and schemes added with the Verlet scheme and stopAt steadyState:
// each names the file, the line and the keyword.
#include "CaseSettings.H"
#include "RunControls.H"

#include "InputErrorText.H"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using namespace seep;

namespace {

const auto errorOf = test::inputErrorOf;

RunControls controls(const std::string& text)
{
    return readRunControls(Dictionary::parse("endTime 10;\nwriteInterval 1;\n" + text, "system/controlDict"));
}

SchemeSettings schemes(const std::string& text) { return readSchemes(Dictionary::parse(text, "system/sphSchemes")); }

} // namespace

TEST(RunControls, SteadyStateStop)
{
    const RunControls c = controls("stopAt steadyState;\nsteadyState { interval 2; surface 0.05; xRange (0 5); }\n");
    EXPECT_EQ(c.stopAt, StopAt::steadyState);
    EXPECT_EQ(c.steadyState.interval, 2.0);
    EXPECT_EQ(c.steadyState.discharge, 0.01);
    EXPECT_EQ(c.steadyState.surface, 0.05);
    EXPECT_EQ(c.steadyState.checks, 2);
    EXPECT_TRUE(c.steadyState.hasXRange);
    EXPECT_EQ(c.steadyState.xMax, 5.0);
    EXPECT_EQ(controls("").stopAt, StopAt::endTime);
}

TEST(RunControls, SteadyStateErrors)
{
    EXPECT_NE(errorOf([] { controls("stopAt steadyState;\n"); }).find("system/controlDict:3: keyword 'stopAt'"),
              std::string::npos);
    EXPECT_NE(errorOf([] { controls("stopAt steadyState;\nsteadyState { interval 2; }\n"); }).find("'surface'"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  controls("stopAt steadyState;\nsteadyState { surface -1; }\n");
              }).find("surface must be a positive length"),
              std::string::npos);
    EXPECT_NE(errorOf([] { controls("steadyState { surface 0.1; }\n"); }).find("stopAt steadyState only"),
              std::string::npos);
    EXPECT_NE(
        errorOf([] { controls("stopAt steadyState;\nsteadyState { surface 0.1; intervall 3; }\n"); }).find("interval"),
        std::string::npos); // misspelt keyword: the suggestion names the right one
    EXPECT_NE(errorOf([] { controls("stopAt steady;\n"); }).find("steadyState"), std::string::npos);
}

TEST(Schemes, VerletChoices)
{
    const SchemeSettings v = schemes("timeIntegration Verlet;\nVerletSteps 20;\n");
    EXPECT_EQ(v.timeScheme, TimeScheme::verlet);
    EXPECT_EQ(v.verletSteps, 20);
    EXPECT_EQ(v.drag, DragIntegration::exact);             // Verlet's default
    EXPECT_EQ(schemes("").timeScheme, TimeScheme::verlet); // the default (docs/accuracy.md)
    EXPECT_EQ(schemes("").drag, DragIntegration::exact);
    EXPECT_EQ(schemes("timeIntegration symplectic;\n").drag, DragIntegration::explicitEuler);
    EXPECT_NE(errorOf([] {
                  schemes("timeIntegration symplectic;\nVerletSteps 20;\n");
              }).find("system/sphSchemes:2: keyword 'VerletSteps'"),
              std::string::npos);
    EXPECT_NE(errorOf([] { schemes("timeIntegration Verlet;\nVerletSteps 0;\n"); }).find("at least 1"),
              std::string::npos);
    EXPECT_NE(errorOf([] { schemes("timeIntegration verlet;\n"); }).find("Verlet"), std::string::npos);
}

// g's dimensions: OpenFOAM's seven exponents or its older five, as numbers; anything else names them.
TEST(CaseSettings, GravityDimensions)
{
    const auto g = [](const std::string& dims) {
        return readGravity(Dictionary::parse("dimensions " + dims + ";\nvalue (0 -9.81 0);\n", "constant/g"));
    };
    EXPECT_DOUBLE_EQ(g("[0 1 -2 0 0 0 0]")[1], -9.81);
    EXPECT_DOUBLE_EQ(g("[0 1 -2.0 0 0]")[1], -9.81);
    EXPECT_EQ(errorOf([&] { g("[0 1 -1 0 0 0 0]"); }),
              "constant/g:1: keyword 'dimensions': g is an acceleration: dimensions [0 1 -2 0 0 0 0]; found "
              "'[ 0 1 -1 0 0 0 0 ]'");
    EXPECT_NE(errorOf([&] { g("[0 1 -2 0 0 0 1e400]"); }).find("g is an acceleration"), std::string::npos);
}
