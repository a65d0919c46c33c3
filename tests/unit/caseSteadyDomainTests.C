// The steady problem a case's blocks describe (CaseSteadyDomain.H): zones, walls, drains and
// which soil faces each reservoir's water covers, found by flooding the open space from its buffer.
#include "CaseSteadyDomain.H"
#include "FiniteElementSeepage.H"

#include "InputErrorText.H"

#include <gtest/gtest.h>

#include <string>

using namespace seep;

namespace {

const std::filesystem::path damCase = std::filesystem::path(SEEPSPH_SOURCE_DIR) / "tutorials/seepage/rectangularDam";

// The tutorial's embankment (4 m high, 2:1 slopes, toes at x = 0 and 18) between a reservoir at
// H1 and tail water at H2, on a base wall; `extra` blocks appended.
SteadyDomain embankment(double H1, double H2, const std::string& extra = "")
{
    const CaseSettings settings = readCaseSettings(damCase);
    const std::string text = "dp 0.2;\nblocks\n(\n"
                             "    dam  { type soil; polygon ((0 0) (18 0) (10 4) (8 4) (0 0)); zone dam; }\n"
                             "    up   { type inlet; plane -4; level " +
                             std::to_string(H1) +
                             "; layers 4; }\n"
                             "    down { type outlet; plane 22; level " +
                             std::to_string(H2) +
                             "; layers 4; }\n"
                             "    base { type wall; box (-6 0) (24 6); sides (bottom); layers 4; }\n" +
                             extra + ");\n";
    return readSteadyDomain(Dictionary::parse(text, "system/blockParticlesDict"), settings, 0.2);
}

} // namespace

TEST(CaseSteadyDomain, ReservoirsCoverTheFacesTheirWaterReaches)
{
    const SteadyDomain d = embankment(3.5, 0.5);
    ASSERT_EQ(d.zones.size(), 1u);
    EXPECT_EQ(d.zones[0].polygon.size(), 4u);
    ASSERT_EQ(d.reservoirs.size(), 2u);
    EXPECT_EQ(d.reservoirs[0].name, "up");
    EXPECT_DOUBLE_EQ(d.reservoirs[0].level, 3.5);
    EXPECT_EQ(d.walls.size(), 1u); // the base's layers under y = 0
    // beside the upstream slope (x = 2 y there): under the level upstream's, above it none
    EXPECT_EQ(d.reservoirAt({1.9, 1.0}), 0);
    EXPECT_EQ(d.reservoirAt({6.9, 3.49}), 0);
    EXPECT_EQ(d.reservoirAt({7.3, 3.6}), -1);
    // beside the downstream slope (x = 18 - 2 y): the tail water below 0.5, the air above
    EXPECT_EQ(d.reservoirAt({17.5, 0.2}), 1);
    EXPECT_EQ(d.reservoirAt({16.1, 1.0}), -1);
    // under the base: no water (the base wall's layers hold it off)
    EXPECT_EQ(d.reservoirAt({5.0, -0.1}), -1);
}

TEST(CaseSteadyDomain, ADrainIsAHoleAndNotOpenWater)
{
    const SteadyDomain d = embankment(3.5, 0.3, "    toe { type drain; box (14 0) (18 1); }\n");
    ASSERT_EQ(d.drains.size(), 1u);
    EXPECT_EQ(d.drains[0].name, "toe");
    EXPECT_EQ(d.drains[0].polygon.size(), 4u);
    EXPECT_EQ(d.reservoirAt({15.0, 0.5}), -1); // in the drain
}

TEST(CaseSteadyDomain, WaterOverTheCrestIsRefused)
{
    EXPECT_EQ(
        test::inputErrorOf([] { embankment(4.5, 0.5); }),
        "system/blockParticlesDict:6: keyword 'level': the water of down (level 0.5) meets that of up (level 4.5) "
        "in the open at (22.025 0.025): the two levels cannot both hold (water over the dam); seepPotentialFoam "
        "solves seepage through the soil");
}

TEST(CaseSteadyDomain, ABufferFullOfSoilTouchesNothing)
{
    const CaseSettings settings = readCaseSettings(damCase);
    const std::string text = "dp 0.2;\nblocks\n(\n"
                             "    dam  { type soil; box (-5 0) (5 4); zone dam; }\n"
                             "    up   { type inlet; plane -4; level 3; layers 4; }\n"
                             ");\n";
    EXPECT_EQ(
        test::inputErrorOf(
            [&] { readSteadyDomain(Dictionary::parse(text, "system/blockParticlesDict"), settings, 0.2); }),
        "system/blockParticlesDict:5: keyword 'plane': the buffer of up holds no open water below its level (soil, "
        "walls or drains fill it): its reservoir touches nothing");
}

// The finite element solution of the Darcy dam tutorial's own dictionaries: Charny's discharge
// K (H1^2 - H2^2) / (2 L) = 0.96 m2/s holds exactly for the continuous problem; on these meshes
// the discrete one is within 1e-4 of it (measured 2026-12-15: -1.2e-5 at elements of 0.5 to
// 0.0625 m, the wet fraction's smoothing and the dry factor), water conserved to rounding, the tail water receiving.
TEST(CaseSteadyDomain, TheDarcyDamsDischargeIsCharnys)
{
    const auto dir = std::filesystem::path(SEEPSPH_SOURCE_DIR) / "tutorials/seepage/rectangularDam";
    CaseSettings settings = readCaseSettings(dir);
    for (auto& z : settings.zones) // the Darcy variant's zone: K = 0.1 m/s, Darcy law
    {
        z.permeability = 0.1 * settings.constants.mu / (settings.constants.eos.rho0 * settings.g.norm());
        z.drag.quadratic = 0.0;
    }
    const SteadyDomain d = readSteadyDomain(Dictionary::readFile(dir / "system/blockParticlesDict"), settings, 0.25);
    const FiniteElementSolution s = solveFiniteElementSeepage(d);
    ASSERT_EQ(s.flows.reservoirInflow.size(), 2u);
    EXPECT_NEAR(s.flows.reservoirInflow[0] / 0.96, 1.0, 1e-4);
    EXPECT_LT(s.flows.reservoirInflow[1], 0.0);
    EXPECT_NEAR(s.flows.imbalance, 0.0, 1e-12);
}
