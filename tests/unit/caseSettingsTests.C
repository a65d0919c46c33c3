// Errors of the run controls and schemes added with the Verlet scheme and stopAt steadyState:
// each names the file, the line and the keyword. Physical values in units (`K 1e-3 [cm/s];`).
#include "CaseSettings.H"
#include "RunControls.H"

#include "InputErrorText.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <unistd.h>

using namespace seep;

namespace {

const auto errorOf = test::inputErrorOf;

RunControls controls(const std::string& text)
{
    return readRunControls(Dictionary::parse("endTime 10;\nwriteInterval 1;\n" + text, "system/controlDict"));
}

SchemeSettings schemes(const std::string& text) { return readSchemes(Dictionary::parse(text, "system/sphSchemes")); }

// The one zone `dam` of a porousProperties whose entries, from line 6, are `entries`.
SoilZone zone(const std::string& entries, const std::string& law = "Darcy")
{
    const std::string text = "zones\n{\n    dam\n    {\n        dragLaw " + law + ";\n" + entries + "    }\n}\n";
    return readPorousProperties(Dictionary::parse(text, "constant/porousProperties"), PhysicalConstants{}, 9.81).at(0);
}

PhysicalConstants transport(const std::string& text)
{
    return readTransportProperties(Dictionary::parse(text, "constant/transportProperties"));
}

const std::string velocityUnits = "m/s, cm/s, mm/s, m/min, m/h, m/day, m/d, ft/s, ft/day, ft/d";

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

// particleShifting: off without its entry, its defaults with an empty one, each setting checked
// and named in the error.
TEST(Schemes, ParticleShifting)
{
    EXPECT_EQ(schemes("").shifting.coefficient, 0.0);
    const SchemeSettings d = schemes("particleShifting {}\n");
    EXPECT_EQ(d.shifting.coefficient, 1.0);
    EXPECT_EQ(d.shifting.surface, 0.75);
    EXPECT_EQ(d.shifting.maxShift, 0.05);
    const SchemeSettings s = schemes("particleShifting { coefficient 2; surface 0.8; maxShift 0.1; }\n");
    EXPECT_EQ(s.shifting.coefficient, 2.0);
    EXPECT_EQ(s.shifting.surface, 0.8);
    EXPECT_EQ(s.shifting.maxShift, 0.1);
    EXPECT_NE(errorOf([] {
                  schemes("particleShifting { coefficient -1; }\n");
              }).find("system/sphSchemes:1: keyword 'coefficient'"),
              std::string::npos);
    EXPECT_NE(errorOf([] { schemes("particleShifting { surface 1.5; }\n"); }).find("between 0 and 1"),
              std::string::npos);
    EXPECT_NE(errorOf([] { schemes("particleShifting { maxShift 0; }\n"); }).find("maxShift must lie"),
              std::string::npos);
    EXPECT_NE(errorOf([] { schemes("kernel cubicSpline;\nparticleShifting { coefficient 1; }\n"); })
                  .find("system/sphSchemes:2: keyword 'particleShifting': particleShifting is available with kernel "
                        "WendlandC6 only"),
              std::string::npos);
    EXPECT_NE(errorOf([] { schemes("particleShifting { coeficient 1; }\n"); }).find("coefficient"),
              std::string::npos); // misspelt: the suggestion names the right one
}

// Pore water's smoothing length varies with its water fraction, which the shift does not take:
// the case stops on sphSchemes' entry, naming it and the porousProperties choice.
TEST(CaseSettings, ParticleShiftingRefusesPoreWater)
{
    namespace fs = std::filesystem;
    const fs::path source = fs::path(SEEPSPH_SOURCE_DIR) / "tutorials/seepage/rectangularDam";
    const fs::path dir = fs::temp_directory_path() / ("seepShiftingPore" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    fs::copy(source / "constant", dir / "constant", fs::copy_options::recursive);
    fs::copy(source / "system/sphSchemes", dir / "system/sphSchemes");
    std::ofstream(dir / "system/sphSchemes", std::ios::app) << "\nparticleShifting { coefficient 1; }\n";
    EXPECT_EQ(readCaseSettings(dir).schemes.shifting.coefficient, 1.0); // superficial water: taken
    std::ofstream(dir / "constant/porousProperties", std::ios::app) << "\nwaterInSoil pore;\n";
    const std::string e = errorOf([&] { readCaseSettings(dir); });
    EXPECT_NE(e.find("system/sphSchemes"), std::string::npos) << e;
    EXPECT_NE(e.find("'particleShifting'"), std::string::npos) << e;
    EXPECT_NE(e.find("waterInSoil pore"), std::string::npos) << e;
    fs::remove_all(dir);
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
              "'[0 1 -1 0 0 0 0]'");
    EXPECT_NE(errorOf([&] { g("[0 1 -2 0 0 0 1e400]"); }).find("g is an acceleration"), std::string::npos);
}

// A zone's values in units read as the SI numbers they stand for: bit for bit where the unit is a
// power of ten of the SI one (the decimal exponent moves), to rounding otherwise.
TEST(CaseSettings, ZoneValuesInUnits)
{
    const SoilZone si = zone("K 1e-5;\nporosity 0.5;\n");
    for (const std::string K : {"1e-3 [cm/s]", "1e-2 [mm/s]", "[0 1 -1 0 0 0 0] 1e-5", "[0 1 -1 0 0] 1e-5"})
    {
        const SoilZone z = zone("K " + K + ";\nporosity 0.5;\n");
        EXPECT_EQ(z.permeability, si.permeability) << K;
        EXPECT_EQ(z.drag.linear, si.drag.linear) << K;
    }
    EXPECT_DOUBLE_EQ(zone("K 0.864 [m/day];\nporosity 0.5;\n").permeability, si.permeability);
    EXPECT_EQ(zone("K 0.864 [m/day];\nporosity 0.5;\n").permeability, 0.864 / 86400 * 1e-3 / (1000 * 9.81));
    EXPECT_EQ(zone("k 1 [darcy];\nporosity 0.4;\n").permeability, 9.869233e-13);
    EXPECT_EQ(zone("k 250 [mD];\nporosity 0.4;\n").permeability, 250 * 9.869233e-16);
    EXPECT_EQ(zone("k 1e-7 [cm2];\nporosity 0.4;\n").permeability, zone("k 1e-11;\nporosity 0.4;\n").permeability);
    EXPECT_EQ(zone("D50 10 [mm];\nporosity 0.4;\n", "Ergun").drag.quadratic,
              zone("D50 0.01;\nporosity 0.4;\n", "Ergun").drag.quadratic);
    const SoilZone densities = zone("K 1e-5;\nrhoPartial 1.35 [g/cm3];\nrhoIntrinsic 2.7 [t/m3];\n");
    EXPECT_EQ(densities.partialDensity, 1350.0);
    EXPECT_EQ(densities.porosity, 0.5);
    EXPECT_EQ(zone("K 1e-5;\nporosity [0 0 0 0 0 0 0] 0.35;\n").porosity, 0.35);
}

TEST(CaseSettings, ZoneUnitErrors)
{
    EXPECT_EQ(errorOf([] { zone("K 1e-5 [m];\nporosity 0.5;\n"); }),
              "constant/porousProperties:6: keyword 'K': K is a velocity (hydraulic conductivity): [m] is a length; "
              "use " +
                  velocityUnits);
    EXPECT_EQ(errorOf([] { zone("porosity 0.5;\nk 1 [darcys];\n"); }),
              "constant/porousProperties:7: keyword 'k': unknown unit [darcys]; did you mean 'darcy'? (units of an "
              "area (intrinsic permeability): m2, cm2, mm2, darcy, mD)");
    EXPECT_EQ(errorOf([] { zone("porosity 0.5;\nD50 1 [mm2];\n"); }),
              "constant/porousProperties:7: keyword 'D50': D50 is a length: [mm2] is an area; use m, cm, mm, km, ft, "
              "in");
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nporosity 0.5 [-];\n"); }),
              "constant/porousProperties:7: keyword 'porosity': unknown unit [-]; porosity is dimensionless: write "
              "the number alone");
    EXPECT_EQ(zone("K 1e-5;\nrhoPartial 1350 [kg/m3];\nrhoIntrinsic [1 -3 0 0 0 0 0] 2700;\n").porosity, 0.5);
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nrhoPartial 1350 [kg/m3];\nrhoIntrinsic [1 3 0 0 0 0 0] 2700;\n"); }),
              "constant/porousProperties:8: keyword 'rhoIntrinsic': rhoIntrinsic is a density: dimensions "
              "[1 -3 0 0 0 0 0]; the dimension set [1 3 0 0 0 0 0] differs");
    EXPECT_EQ(errorOf([] { zone("K 1e-5 [m/s;\nporosity 0.5;\n"); }),
              "constant/porousProperties:6: keyword 'K': unclosed '[' (missing ']'), found '1e-5 [m/s'");
    // a bare value's messages are those of before
    EXPECT_EQ(errorOf([] { zone("K notAValue;\nporosity 0.5;\n"); }),
              "constant/porousProperties:6: keyword 'K': expected a number, found 'notAValue'");
}

// A bedded zone: anisotropy (K across the bedding over K along it) and beddingAngle (degrees from
// +x, counterclockwise, stored in radians); the permeability given is along the bedding.
TEST(CaseSettings, ZoneBedding)
{
    const SoilZone plain = zone("K 1e-5;\nporosity 0.5;\n");
    EXPECT_EQ(plain.anisotropy, 1.0);
    EXPECT_EQ(plain.beddingAngle, 0.0);
    const SoilZone bedded = zone("K 1e-5;\nporosity 0.5;\nanisotropy 0.1;\nbeddingAngle 10;\n");
    EXPECT_EQ(bedded.anisotropy, 0.1);
    EXPECT_EQ(bedded.beddingAngle, 10.0 * (M_PI / 180.0));
    EXPECT_EQ(bedded.permeability, plain.permeability);
    EXPECT_EQ(bedded.drag.linear, plain.drag.linear);
    EXPECT_EQ(zone("K 1e-5;\nporosity 0.5;\nanisotropy 4;\nbeddingAngle -180;\n").beddingAngle, -M_PI);
    EXPECT_EQ(zone("K 1e-5;\nporosity 0.5;\nbeddingAngle [0 0 0 0 0 0 0] 180;\n").beddingAngle, M_PI);
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nporosity 0.5;\nanisotropy 0;\n"); }),
              "constant/porousProperties:8: keyword 'anisotropy': anisotropy (K across the bedding over K along "
              "it) must be positive; found '0'");
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nanisotropy -0.5;\nporosity 0.5;\n"); }),
              "constant/porousProperties:7: keyword 'anisotropy': anisotropy (K across the bedding over K along "
              "it) must be positive; found '-0.5'");
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nporosity 0.5;\nbeddingAngle 190;\n"); }),
              "constant/porousProperties:8: keyword 'beddingAngle': beddingAngle (degrees from +x, "
              "counterclockwise) must lie between -180 and 180; found '190'");
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nporosity 0.5;\nbeddingAngle -180.5;\n"); }),
              "constant/porousProperties:8: keyword 'beddingAngle': beddingAngle (degrees from +x, "
              "counterclockwise) must lie between -180 and 180; found '-180.5'");
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nporosity 0.5;\nbeddingAngle 10 [deg];\n"); }),
              "constant/porousProperties:8: keyword 'beddingAngle': unknown unit [deg]; beddingAngle is "
              "dimensionless: write the number alone");
    EXPECT_EQ(errorOf([] { zone("K 1e-5;\nporosity 0.5;\nanisotrophy 0.1;\n"); }),
              "constant/porousProperties:8: unknown keyword 'anisotrophy'; did you mean 'anisotropy'?");
}

TEST(CaseSettings, TransportPropertiesInUnits)
{
    const PhysicalConstants si = transport("rho0 1000;\nmu 1e-3;\nc0 20;\ngamma 7;\n");
    for (const std::string text : {"rho0 1 [g/cm3];\nmu 1 [cP];\nc0 2000 [cm/s];\ngamma [0 0 0 0 0 0 0] 7;\n",
                                   "rho0 [1 -3 0 0 0 0 0] 1000;\nmu 1 [mPa.s];\nc0 20 [m/s];\n",
                                   "rho0 1000 [kg/m3];\nmu [1 -1 -1 0 0] 1e-3;\nc0 [0 1 -1 0 0 0 0] 20;\n"})
    {
        const PhysicalConstants c = transport(text);
        EXPECT_EQ(c.eos.rho0, si.eos.rho0) << text;
        EXPECT_EQ(c.mu, si.mu) << text;
        EXPECT_EQ(c.eos.c0, si.eos.c0) << text;
        EXPECT_EQ(c.eos.gamma, si.eos.gamma) << text;
    }
    EXPECT_EQ(transport("B 2.2 [GPa];\n").eos.c0, transport("B 2.2e9;\n").eos.c0);
    EXPECT_EQ(transport("B 22000 [bar];\n").eos.c0, std::sqrt(2.2e9 * 7.0 / 1000.0));

    EXPECT_EQ(errorOf([] { transport("mu [0 2 -1 0 0 0 0] 1e-6;\nc0 20;\n"); }),
              "constant/transportProperties:1: keyword 'mu': mu is a dynamic viscosity: dimensions "
              "[1 -1 -1 0 0 0 0]; the dimension set [0 2 -1 0 0 0 0] differs");
    EXPECT_EQ(errorOf([] { transport("mu 1e-3;\nc0 20 [m];\n"); }),
              "constant/transportProperties:2: keyword 'c0': c0 is a velocity: [m] is a length; use " + velocityUnits);
    EXPECT_EQ(errorOf([] { transport("B 1 [bars];\n"); }),
              "constant/transportProperties:1: keyword 'B': unknown unit [bars]; did you mean 'bar'? (units of a "
              "pressure: Pa, kPa, MPa, GPa, bar)");
    EXPECT_EQ(errorOf([] { transport("c0 20;\ngamma 7 [s];\n"); }),
              "constant/transportProperties:2: keyword 'gamma': gamma is dimensionless: [s] is a time; write the "
              "number alone");
    EXPECT_EQ(errorOf([] { transport("c0 20;\nrho0 abc;\n"); }),
              "constant/transportProperties:2: keyword 'rho0': expected a number, found 'abc'");
}

TEST(CaseSettings, GravityInUnits)
{
    const auto g = [](const std::string& text) { return readGravity(Dictionary::parse(text, "constant/g")); };
    const Eigen::Vector3d si(0, -9.81, 0);
    EXPECT_EQ(g("value (0 -9.81 0);\n"), si);
    EXPECT_EQ(g("value (0 -981 0) [cm/s2];\n"), si);
    EXPECT_EQ(g("value (0 -9.81 0) [m/s2];\n"), si);
    EXPECT_EQ(g("value [0 1 -2 0 0 0 0] (0 -9.81 0);\n"), si);
    EXPECT_EQ(g("dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0) [m/s2];\n"), si);
    EXPECT_EQ(errorOf([&] { g("value (0 -9.81 0) [m/s];\n"); }),
              "constant/g:1: keyword 'value': value is an acceleration: [m/s] is a velocity; use m/s2, cm/s2, ft/s2");
    EXPECT_EQ(errorOf([&] { g("value [0 1 -1 0 0 0 0] (0 -9.81 0);\n"); }),
              "constant/g:1: keyword 'value': value is an acceleration: dimensions [0 1 -2 0 0 0 0]; the dimension "
              "set [0 1 -1 0 0 0 0] is a velocity");
    EXPECT_EQ(errorOf([&] { g("value (0 -9.81);\n"); }),
              "constant/g:1: keyword 'value': expected a vector of 3 numbers (x y z), found '(0 -9.81)'");
}

// constant/porousProperties' waterInSoil: the paper's model by default, pore water on request, and
// a misspelt word named with its file, line and keyword.
TEST(CaseSettings, WaterInSoil)
{
    const auto pore = [](const std::string& text) {
        return readPoreWater(Dictionary::parse(text, "constant/porousProperties"));
    };
    EXPECT_FALSE(pore("zones {}\n"));
    EXPECT_FALSE(pore("waterInSoil superficial;\n"));
    EXPECT_TRUE(pore("waterInSoil pore;\n"));
    const std::string e = errorOf([&] { pore("\nwaterInSoil pores;\n"); });
    EXPECT_NE(e.find("constant/porousProperties:2: keyword 'waterInSoil'"), std::string::npos) << e;
    EXPECT_NE(e.find("pore"), std::string::npos) << e;
}
