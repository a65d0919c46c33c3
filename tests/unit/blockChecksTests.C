// The checks of system/blockParticlesDict before anything is written (ParticleBlocks.C,
// BlockOverlaps.C): errors name the file, the line and the keyword; warnings go to stderr.
#include "BlockType.H"
#include "ParticleBlocks.H"

#include "InputErrorText.H"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using namespace seep;

namespace {

// the paper's dam: its constants and zones; the kernel support 2h is 3 dp (h = 1.5 dp)
const std::filesystem::path damCase = std::filesystem::path(SEEPSPH_SOURCE_DIR) / "tutorials/seepage/rectangularDam";

const auto errorOf = test::inputErrorOf;

ParticleTable generate(const std::string& blocks, double dp = 0.5, bool poreWater = false)
{
    CaseSettings settings = readCaseSettings(damCase);
    settings.poreWater = poreWater;
    const std::string text = "dp " + std::to_string(dp) + ";\nblocks\n(\n" + blocks + ");\n";
    return generateParticles(Dictionary::parse(text, "system/blockParticlesDict"), settings, damCase);
}

// What generate() printed to stderr.
std::string warningsOf(const std::string& blocks, double dp = 0.5)
{
    testing::internal::CaptureStderr();
    generate(blocks, dp);
    return testing::internal::GetCapturedStderr();
}

const std::string base = "    base { type wall; box (-8 0) (8 12); sides (bottom); layers 4; }\n";

} // namespace

TEST(BlockChecks, OverlappingWaterBlocksAreAnError)
{
    const std::string blocks = "    left  { type fluid; box (-4 0) (0 4); }\n"
                               "    right { type fluid; box (-2 0) (2 4); }\n" +
                               base;
    EXPECT_EQ(errorOf([&] { generate(blocks); }),
              "system/blockParticlesDict:5: blocks 'left' (fluid, line 4) and 'right' (fluid) overlap: 32 particles "
              "of 'right' lie closer than 0.75 dp to those of 'left', one at (-1.75 0.25). Only soil may share its "
              "space (with water, its pores, or a wall); move or shrink one of the boxes");
}

TEST(BlockChecks, ShiftedLatticesOverlapToo)
{
    // the right block's lattice shifted by dp/2 along both axes: in the overlap its particles lie
    // dp/sqrt(2) from the left block's, never on them: 3 columns of 8 (x = -1, -0.5, 0; y = 0.5 .. 4)
    const std::string blocks = "    left  { type fluid; box (-4 0) (0 4); }\n"
                               "    right { type fluid; box (-1.25 0.25) (0.75 4.25); }\n" +
                               base;
    EXPECT_NE(errorOf([&] { generate(blocks); }).find("blocks 'left' (fluid, line 4) and 'right' (fluid) overlap: 24 "),
              std::string::npos)
        << errorOf([&] { generate(blocks); });
    // an overlap of a quarter spacing leaves them 0.75 dp apart: the least that is not reported
    EXPECT_NO_THROW(generate("    left  { type fluid; box (-4 0) (0 4); }\n"
                             "    right { type fluid; box (-0.125 0) (1.875 4); }\n" +
                             base));
    // water inside a wall
    EXPECT_NE(errorOf([&] {
                  generate("    water { type fluid; box (0 -1) (5 5); }\n" + base);
              }).find("blocks 'water' (fluid, line 4) and 'base' (wall) overlap"),
              std::string::npos);
}

TEST(BlockChecks, TouchingBlocksAndWaterOrWallsInSoilAreNot)
{
    const std::string blocks = "    reservoir { type fluid; box (-4 0) (0 4); }\n"
                               "    damWater  { type fluid; box (0 0) (5 4); }\n" // in the dam's pores
                               "    dam       { type soil; box (0 0) (5 10); zone dam; }\n"
                               "    core      { type wall; box (2 5) (3.5 8); }\n" +
                               base; // a wall in the soil, above the water
    ParticleTable t;
    EXPECT_NO_THROW(t = generate(blocks));
    EXPECT_EQ(t.size(), std::size_t(8 * 8 + 10 * 8 + 10 * 20 + 3 * 6 + 32 * 4));
}

TEST(BlockChecks, WallsThinnerThanTheKernelSupportAreAnError)
{
    EXPECT_EQ(errorOf([&] { generate("    base { type wall; box (-8 0) (8 12); sides (bottom); layers 2; }\n"); }),
              "system/blockParticlesDict:4: keyword 'layers': a wall needs at least 3 layers to fill the kernel "
              "support (2h) of the water beside it");
    // a filled box one particle thick may be backed by another wall block: a warning
    const std::string warnings = warningsOf("    plate { type wall; box (-8 -0.5) (8 0); }\n");
    EXPECT_NE(warnings.find("Warning: system/blockParticlesDict:4: keyword 'box': block 'plate': the wall (unless "
                            "another wall block backs it) is 1 dp thick, fewer than the 3 dp of the kernel support"),
              std::string::npos)
        << warnings;
}

TEST(BlockChecks, AFluidLevelBelowTheTopOfItsBoxIsAnError)
{
    EXPECT_EQ(errorOf([&] { generate("    water { type fluid; box (-4 0) (0 4); level 3; }\n" + base); }),
              "system/blockParticlesDict:4: keyword 'level': level 3 lies inside of the box (y from 0 to 4): the "
              "water above it would hang without pressure; the level is the free surface, at or above the box's top "
              "(lower the box's top to the level)");
    EXPECT_NE(errorOf([&] {
                  generate("    water { type fluid; box (-4 1) (0 4); level 0.5; }\n" + base);
              }).find("level 0.5 lies below the bottom of the box"),
              std::string::npos);
    // above the top: a block under pressure (below a lid, say), legal
    EXPECT_NO_THROW(generate("    water { type fluid; box (-4 0) (0 4); level 6; }\n" + base));
}

TEST(BlockChecks, UnresolvedFeaturesAreWarnings)
{
    // 2 m of tail water at dp 1: two particles deep, the support is three
    const std::string warnings = warningsOf("    tail { type fluid; box (5 0) (8 2); }\n" + base, 1.0);
    EXPECT_NE(warnings.find("Warning: system/blockParticlesDict:4: keyword 'box': block 'tail': its water is 2 dp "
                            "thick, fewer than the 3 dp of the kernel support (2h): dp = 1 m does not resolve it; "
                            "dp <= 0.666667 m would"),
              std::string::npos)
        << warnings;
    EXPECT_EQ(warningsOf("    tail { type fluid; box (5 0) (8 2); }\n" + base, 0.5), "");
}

TEST(BlockChecks, LevelsAboveTheCrestOrBelowTheBaseAreWarnings)
{
    const std::string dam = "    dam { type soil; box (0 0) (5 10); zone dam; }\n" + base;
    std::string warnings = warningsOf(dam + "    up { type inlet; plane -7; level 11; layers 4; }\n");
    EXPECT_NE(
        warnings.find(
            "Warning: system/blockParticlesDict:6: keyword 'level': up's level 11 lies above the dam "
            "crest (y = 10, the top of the soil, filled wall blocks and sheet piles): water will flow over the dam"),
        std::string::npos)
        << warnings;
    // a level table that rises above it
    warnings = warningsOf(dam + "    up { type inlet; plane -7; levelTable ((0 8) (10 12)); layers 4; }\n");
    EXPECT_NE(warnings.find("keyword 'levelTable': up's level 12 lies above the dam crest"), std::string::npos)
        << warnings;
    // a closed conduit: its level is a head
    EXPECT_EQ(warningsOf(dam + "    up { type inlet; plane -7; level 11; top 10; layers 4; }\n"), "");
    // a weir (a filled wall) on a soil foundation: its top is the crest
    EXPECT_EQ(warningsOf("    foundation { type soil; box (0 0) (5 3); zone dam; }\n"
                         "    weir { type wall; box (1 3) (2.5 10); }\n" +
                         base + "    up { type inlet; plane -7; level 8; layers 4; }\n"),
              "");
    // below the soil's base (a dam on a raised foundation)
    warnings = warningsOf("    dam { type soil; box (0 3) (5 10); zone dam; }\n" + base +
                          "    up { type inlet; plane -7; level 2; layers 4; }\n");
    EXPECT_NE(warnings.find("up's level 2 lies below the base of the soil blocks (y = 3): its water does not reach "
                            "them"),
              std::string::npos)
        << warnings;
}

TEST(BlockChecks, ACornerOutOfRangeIsAnInputError)
{
    // std::stod threw std::out_of_range, which reached the user without file, line or keyword
    EXPECT_NE(errorOf([&] { generate("    water { type fluid; box (0 0) (2 1e400); }\n" + base); })
                  .find("system/blockParticlesDict:4: keyword 'box': a corner of box is out of range for a double; "
                        "found '(0 0) (2 1e400)'"),
              std::string::npos);
}

// A block type is one class and its registration line, here in this file: blockParticlesDict
// selects it by name, it fills its own particles, and the checks after every block (overlaps)
// apply to it through its material.
namespace {

class PointWall final : public BlockType
{
public:
    BlockMaterial material() const override { return BlockMaterial::wall; }
    void generate(const std::string&, const Dictionary& b, BlockBuild& build) const override
    {
        b.checkKeywords({"type", "at"});
        const auto x = b.getNumbers("at", 2);
        build.add({x[0], x[1], 0.0}, {0.0, 0.0, 0.0}, 0.0, build.settings.constants.eos.rho0, build.wallMass(), 0.0,
                  Kind::wall);
    }
};

} // namespace

SEEP_ADD_TO_RUN_TIME_SELECTION_TABLE(BlockTypeTable, testPointWall, [] { return std::make_unique<PointWall>(); })

TEST(BlockChecks, ANewBlockTypeIsOneClassAndOneRegistration)
{
    const ParticleTable t = generate("    post { type testPointWall; at (1.25 2.25); }\n" + base);
    ASSERT_GT(t.size(), 1u);
    EXPECT_EQ(t.positions[0][0], 1.25);
    EXPECT_EQ(t.type[0], long(Kind::wall));
    // a wall of the new type inside water overlaps it, as any wall would
    EXPECT_NE(errorOf([&] {
                  generate(
                      "    water { type fluid; box (0 0) (4 4); }\n    post { type testPointWall; at (1.25 2.25); }\n" +
                      base);
              }).find("blocks 'water' (fluid, line 4) and 'post' (testPointWall) overlap"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { generate("    post { type testPointWal; at (1 2); }\n" + base); })
                  .find("keyword 'type': unknown value 'testPointWal'; did you mean 'testPointWall'? (valid: drain, "
                        "fluid, inlet, "
                        "outlet, sheetPile, soil, testPointWall, wall)"),
              std::string::npos);
}

// Each buffer claims a band along x (its depth and two spacings on either side): two bands that
// overlap would make a particle belong to two reservoirs; refused at the later block's plane.
TEST(BlockChecks, OverlappingBuffersAreRefused)
{
    const std::string dam = "    dam { type soil; box (0 0) (5 10); zone dam; }\n" + base;
    // dp 0.5, 4 layers: the inlet at x = -7 claims x from -10 to -6, an outlet at -6.5 (flowing
    // +x, buffer downstream) claims -7.5 to -3.5
    EXPECT_EQ(errorOf([&] {
                  generate(dam + "    up { type inlet; plane -7; level 8; layers 4; }\n"
                                 "    down { type outlet; plane -6.5; level 2; layers 4; }\n");
              }),
              "system/blockParticlesDict:7: keyword 'plane': the buffers of up and down overlap along x (x from -10 to "
              "-6 and from -7.5 to -3.5, each buffer with two spacings on either side): water there would belong to "
              "both; move one plane");
    // apart: accepted
    EXPECT_NO_THROW(generate(dam + "    up { type inlet; plane -7; level 8; layers 4; }\n"
                                   "    down { type outlet; plane 8; level 2; layers 4; }\n"));
}

// Pore water (waterInSoil pore, docs/model.md section 1): the walls must cover the kernel of water
// spread through the pores (the dam's porosity 0.5: h = 1.5 dp / sqrt(0.5), 5 layers), and the
// water on the soil's lattice holds its place's pore space: volume m/rho = phi dp^2 inside the
// soil (rho its hydrostatic density), the block's velocity over phi; dp^2 and the block's velocity
// in free water.
TEST(BlockChecks, PoreWaterNeedsWiderWallsAndHoldsThePoreSpace)
{
    EXPECT_EQ(errorOf([&] { generate(base, 0.5, true); }),
              "system/blockParticlesDict:4: keyword 'layers': a wall needs at least 5 layers to fill the kernel "
              "support (2h) of the water beside it (with waterInSoil pore, water spreads through the pores of the "
              "least porous zone, porosity 0.5, to h = 2.12132 dp)");
    const ParticleTable t = generate("    dam  { type soil; box (0 0) (5 10); zone dam; }\n"
                                     "    wet  { type fluid; box (-4 0) (5 8); U (0.1 0); }\n"
                                     "    base { type wall; box (-8 0) (8 12); sides (bottom); layers 5; }\n",
                                     0.5, true);
    const double cell = 0.5 * 0.5;
    const auto eos = readCaseSettings(damCase).constants.eos;
    int inside = 0, outside = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
    {
        if (t.type[i] != long(Kind::fluid)) continue;
        const double x = t.positions[i][0], y = t.positions[i][1];
        if (x > 1.6 && x < 3.4 && y > 1.6) // beyond the soil kernel's reach of the faces: phi_w = 0.5
        {
            EXPECT_NEAR(t.mass[i] / t.rho[i], 0.5 * cell, 1e-3 * cell) << x << " " << y;
            EXPECT_NEAR(t.U[i][0], 0.2, 1e-3) << x << " " << y;
            ++inside;
        }
        if (x < -1.6)
        {
            EXPECT_DOUBLE_EQ(t.mass[i] / t.rho[i], cell);
            EXPECT_GT(t.mass[i], 1000.0 * cell); // rho dp^2 under the surface
            EXPECT_EQ(t.U[i][0], 0.1);
            ++outside;
        }
        EXPECT_EQ(t.rho[i], eos.density(t.p[i])) << "the water's own density, as without pore water";
    }
    EXPECT_GT(inside, 10);
    EXPECT_GT(outside, 10);
}
