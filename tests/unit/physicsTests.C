// Equation of state, drag law and the soil interpolation (paper eq. 5, 7-8, 16-17 as corrected
// in docs/model.md).
#include "Dictionary.H"
#include "DragLaw.H"
#include "EquationOfState.H"
#include "Exchange.H"
#include "FluidForces.H"
#include "Kernel.H"
#include "OpenBoundaryCondition.H"
#include "RateEvaluator.H"
#include "SoilCoupling.H"
#include "TimeStepControl.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <set>

using namespace seep;

TEST(EquationOfState, TaitRoundTripAndSoundSpeed)
{
    TaitEquationOfState eos;
    eos.rho0 = 1000.0;
    eos.c0 = 100.0;
    eos.gamma = 7.0;
    EXPECT_DOUBLE_EQ(eos.B(), 1000.0 * 100.0 * 100.0 / 7.0);
    EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
    for (double p : {-1e4, 0.0, 1e3, 9.81e4, 5e5})
        EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * (1e3 + std::abs(p)));
    // c^2 = dp/drho
    const double rho = 1010.0, e = 1e-4;
    const double dpdrho = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
    EXPECT_NEAR(eos.soundSpeed(rho), std::sqrt(dpdrho), 1e-6);
    // 10 m of water at c0 = 100 m/s: (1 + gamma g H / c0^2)^(1/gamma) - 1 = 0.9533 % (to first
    // order rho0 g H / (B gamma) = 0.981 %)
    EXPECT_NEAR(eos.hydrostaticDensity(10.0, 9.81) / 1000.0 - 1.0, std::pow(1.0 + 7.0 * 98.1 / 1e4, 1.0 / 7.0) - 1.0,
                1e-12);
    EXPECT_NEAR(eos.hydrostaticDensity(10.0, 9.81) / 1000.0 - 1.0, 0.009533, 1e-6);
    // the enthalpy: de/drho = c^2 / rho, its inverse, and the continuation at rest 10 m down from
    // the surface is the hydrostatic density (to first order in g H / c^2 the two agree: their
    // difference is second order, 1e-4 here)
    EXPECT_NEAR((eos.enthalpy(rho + e) - eos.enthalpy(rho - e)) / (2 * e), dpdrho / rho, 1e-6);
    EXPECT_NEAR(eos.densityOfEnthalpy(eos.enthalpy(rho)), rho, 1e-9);
    const double rho10 = eos.continuedDensity(1000.0, 98.1);
    EXPECT_NEAR(rho10, eos.hydrostaticDensity(10.0, 9.81), 1e-4 * rho10);
    EXPECT_EQ(eos.continuedDensity(rho, 0.0), rho);
    // integrated in 1000 steps, dp = rho g dz; for gamma 7 and for the isothermal gamma 1 (the
    // logarithmic enthalpy); the pair loop's form of e equals enthalpy(rho)
    for (const double gamma : {7.0, 1.0})
    {
        SCOPED_TRACE("gamma " + std::to_string(gamma));
        eos.gamma = gamma;
        const double rhoDeep = eos.continuedDensity(1000.0, 98.1);
        double p = 0.0;
        for (int i = 0; i < 1000; ++i) p += eos.density(p + 0.5 * eos.density(p) * 98.1e-3) * 98.1e-3;
        EXPECT_NEAR(eos.pressure(rhoDeep), p, 1e-6 * p);
        EXPECT_NEAR(eos.enthalpy(1000.0), 0.0, 1e-12);
        const auto e = eos.enthalpyOfState();
        for (double r : {990.0, 1000.0, 1012.0})
        {
            EXPECT_NEAR(e(eos.pressure(r), r, 1.0 / r), eos.enthalpy(r), 1e-9 * eos.c0 * eos.c0);
            EXPECT_NEAR(eos.densityOfEnthalpy(eos.enthalpy(r)), r, 1e-9 * r);
        }
    }
}

TEST(DragLaw, PaperNumbers)
{
    // docs/model.md section 3: phi = 0.5, D50 = 10 mm
    const double k = kozenyCarman(0.5, 0.01);
    EXPECT_NEAR(k, 3.3333e-7, 1e-11);
    EXPECT_NEAR(ergunBeta(k, 0.5), 700.0, 0.5);
    EXPECT_NEAR(1e-3 / 1000.0 / k, 3.0, 1e-9);          // nu/k
    EXPECT_NEAR(k * 1000.0 * 9.81 / 1e-3, 3.27, 0.005); // K = k rho g / mu
    // unit gradient: Ergun Darcy velocity 0.116 m/s
    DragCoefficients c{1e-3 / k, ergunBeta(k, 0.5)};
    EXPECT_NEAR(balancedDarcySpeed(c, 1000.0, 1000.0 * 9.81), 0.116, 0.0005);
}

TEST(DragLaw, MatchesErgunEquation)
{
    // Ergun (1952) per unit volume: 150 mu (1-n)^2/(n^3 d^2) q + 1.75 rho (1-n)/(n^3 d) q^2.
    // Our form (mu/k) q + beta rho q^2 with k from Kozeny-Carman differs from it only in the
    // n^{3/2} of beta (Ergun: (1-n)/n^3 / d ; ours: 1/(sqrt(150 k) n^{3/2}) = (1-n)/(n^3 d)) -
    // which is the same: check both terms for several porosities and grain sizes.
    const double mu = 1e-3, rho = 1000.0;
    for (double n : {0.3, 0.4, 0.5})
        for (double d : {2e-4, 1e-3, 1e-2})
        {
            const double k = kozenyCarman(n, d);
            const double q = 0.05;
            const double ours = mu / k * q + ergunBeta(k, n) * rho * q * q;
            const double ergun = 150.0 * mu * (1 - n) * (1 - n) / (n * n * n * d * d) * q +
                                 1.75 * rho * (1 - n) / (n * n * n * d) * q * q;
            EXPECT_NEAR(ours / ergun, 1.0, 1e-12) << "n " << n << " d " << d;
        }
}

TEST(DragLaw, BalancedSpeedSolvesTheQuadratic)
{
    const DragCoefficients c{3000.0, 700.0};
    const double f = 1000.0 * 9.81 * 1.6;
    const double q = balancedDarcySpeed(c, 1000.0, f);
    EXPECT_NEAR(c.linear * q + c.quadratic * 1000.0 * q * q, f, 1e-9 * f);
    const DragCoefficients darcy{9.81e4, 0.0}; // K = 0.1 m/s
    EXPECT_NEAR(balancedDarcySpeed(darcy, 1000.0, 1000.0 * 9.81), 0.1, 1e-12);
}

namespace {

// A fluid particle at `xf` near a square lattice of soil particles filling x < 0.
System<2> soilHalfPlane(double xf, double porosity, bool pore = false)
{
    System<2> sys;
    sys.dp = 0.1;
    sys.h = 0.15;
    sys.fluid.add(Vec<2>(xf, 0.0), Vec<2>(0.1, 0.0), 1000.0, 0.0, 10.0, Kind::fluid, 0);
    for (int i = -20; i < 0; ++i)
        for (int j = -10; j <= 10; ++j)
        {
            sys.soil.x.push_back(Vec<2>((i + 0.5) * 0.1, j * 0.1));
            sys.soil.volume.push_back(0.01);
            sys.soil.mass.push_back(13.5);
            sys.soil.porosity.push_back(porosity);
            sys.soil.dragLinear.push_back(3000.0);
            sys.soil.dragQuadratic.push_back(700.0);
            sys.soil.zone.push_back(0);
            sys.soil.id.push_back(1 + i * 100 + j);
        }
    sys.fluid.use({false, true, false, pore});
    if (pore) sys.hMaxOverH = poreSmoothingRatio(porosity);
    sys.domainMin = Vec<2>(-3, -2);
    sys.domainMax = Vec<2>(3, 2);
    sys.setUpCellLists(0.3);
    return sys;
}

} // namespace

// Pore water (waterInSoil pore): the water fraction 1 - S (1 - phi) goes from the porosity inside
// the soil to 1 in free water; a particle of free water's mass (10 kg here, rho0 dp^2) takes the
// smoothing length of its pore space, h phi^-1/2, where the soil holds it; the drag acts on the
// pore velocity v with the Darcy velocity phi v: linear coefficient phi mu/k, quadratic phi^2 beta.
TEST(SoilCoupling, PoreWaterFractionSmoothingLengthAndDrag)
{
    const WendlandC6<2> k(0.15);
    auto inside = soilHalfPlane(-1.0, 0.4, true);
    interpolateSoil(inside, k);
    EXPECT_NEAR(inside.fluid.waterFraction[0], 0.4, 1e-3);
    EXPECT_NEAR(inside.fluid.h[0], 0.15 / std::sqrt(0.4), 1e-3);
    EXPECT_NEAR(inside.fluid.dragLinear[0], 0.4 * 3000.0, 1.0);
    EXPECT_NEAR(inside.fluid.dragQuadratic[0], 0.16 * 700.0, 0.1);
    // on the face half the kernel is soil: 1 - (1 - 0.4)/2
    auto face = soilHalfPlane(0.0, 0.4, true);
    interpolateSoil(face, k);
    EXPECT_NEAR(face.fluid.waterFraction[0], 0.7, 0.01);
    // beyond the support: free water, the lattice's h
    auto outside = soilHalfPlane(0.31, 0.4, true);
    interpolateSoil(outside, k);
    EXPECT_EQ(outside.fluid.waterFraction[0], 1.0);
    EXPECT_EQ(outside.fluid.h[0], 0.15);
    // water of the soil's own lattice (mass phi rho0 dp^2) keeps the lattice's h inside the soil,
    // and where it leaves the soil (a smaller rest volume than dp^2) it is not taken below h
    auto light = soilHalfPlane(-1.0, 0.4, true);
    light.fluid.mass[0] = 0.4 * 10.0;
    interpolateSoil(light, k);
    EXPECT_NEAR(light.fluid.h[0], 0.15, 1e-3);
    auto lightOut = soilHalfPlane(0.31, 0.4, true);
    lightOut.fluid.mass[0] = 0.4 * 10.0;
    interpolateSoil(lightOut, k);
    EXPECT_EQ(lightOut.fluid.h[0], 0.15);
}

TEST(SoilCoupling, PorosityAndShepardInsideAndOutside)
{
    const WendlandC6<2> k(0.15);
    // deep inside: S = 1 to the lattice error, phi = the soil's porosity (eq. 17)
    auto inside = soilHalfPlane(-1.0, 0.4);
    interpolateSoil(inside, k);
    EXPECT_NEAR(inside.fluid.soilShepard[0], 1.0, 1e-3);
    EXPECT_NEAR(inside.fluid.porosity[0], 0.4, 1e-12);
    EXPECT_NEAR(inside.fluid.dragLinear[0], 3000.0, 1e-9);
    // on the soil's face: half a kernel of soil, porosity still that of the soil
    auto face = soilHalfPlane(0.0, 0.4);
    interpolateSoil(face, k);
    EXPECT_NEAR(face.fluid.soilShepard[0], 0.5, 0.01);
    EXPECT_NEAR(face.fluid.porosity[0], 0.4, 1e-12);
    // beyond the support: no soil, free water (phi = 1, no drag)
    auto outside = soilHalfPlane(0.31, 0.4);
    interpolateSoil(outside, k);
    EXPECT_EQ(outside.fluid.soilShepard[0], 0.0);
    EXPECT_EQ(outside.fluid.porosity[0], 1.0);
    addDrag(outside);
    EXPECT_EQ(outside.fluid.dvdt[0].norm(), 0.0);
}

namespace {

// Soil filling x in [-2, soilRight], y in [0, 2] (lattice points at the cells' centres, dp = 0.1)
// on a wall filling y in [-0.3, 0] (three layers, the support at h = 1.5 dp), or on a drain's
// lattice there (System::drainX), with one water particle at `xf`.
System<2> soilOnABase(const Vec<2>& xf, double soilRight, bool drain = false)
{
    System<2> sys;
    sys.dp = 0.1;
    sys.h = 0.15;
    sys.fluid.add(xf, Vec<2>(0.0, 0.0), 1000.0, 0.0, 10.0, Kind::fluid, 0);
    for (int i = -20; i < 20; ++i)
    {
        const double x = (i + 0.5) * 0.1;
        for (int k = 0; k < 3; ++k)
            if (drain)
                sys.drainX.push_back(Vec<2>(x, -(k + 0.5) * 0.1));
            else
            {
                sys.wall.x.push_back(Vec<2>(x, -(k + 0.5) * 0.1));
                sys.wall.mass.push_back(1000.0 * 0.01);
            }
        if (x > soilRight) continue;
        for (int j = 0; j < 20; ++j)
        {
            sys.soil.x.push_back(Vec<2>(x, (j + 0.5) * 0.1));
            sys.soil.volume.push_back(0.01);
            sys.soil.mass.push_back(13.5);
            sys.soil.porosity.push_back(0.4);
            sys.soil.dragLinear.push_back(3000.0);
            sys.soil.dragQuadratic.push_back(700.0);
            sys.soil.zone.push_back(0);
            sys.soil.id.push_back(sys.soil.x.size());
        }
    }
    sys.fluid.use({false, true});
    sys.domainMin = Vec<2>(-3, -1);
    sys.domainMax = Vec<2>(3, 3);
    sys.setUpCellLists(0.3);
    return sys;
}

double soilShepardAt(const Vec<2>& xf, double soilRight, bool drain = false)
{
    const WendlandC6<2> k(0.15);
    auto sys = soilOnABase(xf, soilRight, drain);
    interpolateSoil(sys, k);
    return sys.fluid.soilShepard[0];
}

} // namespace

TEST(SoilCoupling, TheWallCompletesTheSoilBesideIt)
{
    // Each row of water on the base, from the first (dp/2 above the wall's face) up, sees a full
    // soil: the wall's share of its kernel counts as soil. Without it the first row read
    // S = 0.82 (the wall's share 18 %) and the second 0.997: a skin of 18 % less drag. Tolerance:
    // the lattice's own Shepard error, 0.3 % deep inside (Wendland C6 at h = 1.5 dp), twice over.
    const double deep = soilShepardAt(Vec<2>(-1.0, 1.0), 2.0);
    EXPECT_NEAR(deep, 1.0, 3e-3);
    for (const double y : {0.05, 0.15, 0.25, 0.35})
        EXPECT_NEAR(soilShepardAt(Vec<2>(-1.0, y), 2.0), deep, 6e-3) << "y " << y;
    // free water on the same base beyond the soil's reach: no soil, whatever the wall's share
    EXPECT_EQ(soilShepardAt(Vec<2>(1.0, 0.05), 0.0), 0.0);
    // on a vertical face of the soil (x = 0), the sum falls across the face as it does away from
    // the base: half a kernel at the face, at the base as at mid-height (it read 0.41 at the
    // base, 0.50 above it)
    const double faceAbove = soilShepardAt(Vec<2>(0.0, 1.0), 0.0);
    EXPECT_NEAR(faceAbove, 0.5, 0.01);
    for (const double y : {0.05, 0.15}) EXPECT_NEAR(soilShepardAt(Vec<2>(0.0, y), 0.0), faceAbove, 0.01) << "y " << y;
    for (const double x : {-0.1, 0.1})
        EXPECT_NEAR(soilShepardAt(Vec<2>(x, 0.05), 0.0), soilShepardAt(Vec<2>(x, 1.0), 0.0), 0.015) << "x " << x;
}

TEST(SoilCoupling, ADrainCompletesTheSoilOnItsFace)
{
    // Soil on a drain: each row of water from the first (dp/2 above the drain's face) up sees a
    // full soil, as on a wall (the test above; the same tolerance), so that water seeping into
    // the drain meets the soil's whole drag up to the face. Without the drain's share the first
    // row read 0.82 and the second 0.997, and the fringe's drag below the face left with the
    // water the drain takes (a drained column's pressure then flat over its last rows, its zero
    // half a spacing above the face: tests/integration/drainTest.C).
    const double deep = soilShepardAt(Vec<2>(-1.0, 1.0), 2.0, true);
    for (const double y : {0.05, 0.15, 0.25})
    {
        EXPECT_NEAR(soilShepardAt(Vec<2>(-1.0, y), 2.0, true), deep, 6e-3) << "y " << y;
        EXPECT_NEAR(soilShepardAt(Vec<2>(-1.0, y), 2.0, true), soilShepardAt(Vec<2>(-1.0, y), 2.0), 1e-12) << "y " << y;
    }
    // free water over the drain beyond the soil's reach: none
    EXPECT_EQ(soilShepardAt(Vec<2>(1.0, 0.05), 0.0, true), 0.0);
}

TEST(SoilCoupling, DragAccelerationIsTheCorrectedEquation15)
{
    const WendlandC6<2> k(0.15);
    auto sys = soilHalfPlane(-1.0, 0.5);
    interpolateSoil(sys, k);
    sys.fluid.dvdt[0].setZero();
    addDrag(sys);
    const double S = sys.fluid.soilShepard[0], v = 0.1;
    // -S (mu/(k rho) + beta |v|) v with mu/k = 3000, rho = 1000, beta = 700, computed in double
    // and stored in single precision (Particles.H): equal to within float's rounding (4 ulp,
    // 5e-7 relative; a wrong coefficient or sign would be off by far more)
    EXPECT_FLOAT_EQ(sys.fluid.dvdt[0][0], float(-S * (3.0 + 700.0 * v) * v));
    EXPECT_EQ(sys.fluid.dvdt[0][1], 0.0);
}

namespace {

// mu k^-1 = R diag(c, c/a) R^T written out, for the bedding at theta from +x.
Eigen::Matrix2d beddedTensor(double c, double a, double theta)
{
    Eigen::Matrix2d R;
    R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    return R * Eigen::Vector2d(c, c / a).asDiagonal() * R.transpose();
}

Eigen::Matrix2d tensorOf(double isotropic, const Deviator<2>& t)
{
    Eigen::Matrix2d T;
    T << isotropic + t[0], t[1], t[1], isotropic - t[0];
    return T;
}

// soilHalfPlane's soil bedded: every soil particle with the linear drag b (DragLaw.H).
System<2> beddedHalfPlane(double xf, const BeddedLinearDrag& b)
{
    System<2> sys = soilHalfPlane(xf, 0.5);
    for (std::size_t j = 0; j < sys.soil.size(); ++j)
    {
        sys.soil.dragLinear[j] = b.isotropic;
        sys.soil.dragDeviator.push_back(Deviator<2>(b.xx, b.xy));
    }
    sys.fluid.use({false, true, true});
    return sys;
}

} // namespace

TEST(SoilCoupling, BeddedLinearDragIsTheRotatedTensor)
{
    // isotropic I + T against R diag(c, c/a) R^T, to round-off (1e-15 of c: a few operations in
    // double); its eigenvalues c along the bedding, c/a across it; a = 1 gives c exactly and no T
    const double c = 3000.0;
    for (double a : {0.1, 0.25, 1.0, 4.0})
        for (double degrees : {-180.0, -60.0, 0.0, 10.0, 30.0, 45.0, 90.0, 135.0, 180.0})
        {
            const double theta = degrees * M_PI / 180.0;
            const BeddedLinearDrag b = beddedLinearDrag(c, a, theta);
            const Eigen::Matrix2d T = tensorOf(b.isotropic, Deviator<2>(b.xx, b.xy));
            EXPECT_LT((T - beddedTensor(c, a, theta)).norm(), 1e-15 * c / std::min(a, 1.0))
                << "a " << a << " angle " << degrees;
            const Eigen::Vector2d along(std::cos(theta), std::sin(theta)), across(-std::sin(theta), std::cos(theta));
            EXPECT_LT((T * along - c * along).norm(), 1e-12 * c);
            EXPECT_LT((T * across - (c / a) * across).norm(), 1e-12 * c / a);
        }
    const BeddedLinearDrag isotropic = beddedLinearDrag(c, 1.0, 0.3);
    EXPECT_EQ(isotropic.isotropic, c);
    EXPECT_EQ(isotropic.xx, 0.0);
    EXPECT_EQ(isotropic.xy, 0.0);
}

TEST(SoilCoupling, UniformBeddedSoilGivesTheZoneTensor)
{
    // Deep inside a uniform bedded soil the Shepard-interpolated tensor is the zone's: a
    // normalised average of one value, equal to it to the round-off of the sums (1e-13 relative:
    // some 70 terms in double)
    const WendlandC6<2> k(0.15);
    const double c = 3000.0, a = 0.1, theta = 10.0 * M_PI / 180.0;
    const BeddedLinearDrag b = beddedLinearDrag(c, a, theta);
    auto inside = beddedHalfPlane(-1.0, b);
    interpolateSoil(inside, k);
    const auto& f = inside.fluid;
    EXPECT_LT((tensorOf(f.dragLinear[0], f.dragDeviator[0]) - beddedTensor(c, a, theta)).norm(), 1e-13 * c / a);
    EXPECT_NEAR(f.dragQuadratic[0], 700.0, 1e-9);
    // beyond the support: no soil, no tensor
    auto outside = beddedHalfPlane(0.31, b);
    interpolateSoil(outside, k);
    EXPECT_EQ(outside.fluid.dragDeviator[0], Deviator<2>::Zero());
    // the explicit drag: -S (mu k^-1 / rho + beta |v|) v, the quadratic part isotropic; stored in
    // single precision (Particles.H), so to float's rounding (1e-6 of the largest component)
    inside.fluid.dvdt[0].setZero();
    addDrag(inside);
    const Vec<2> v = inside.fluid.v[0];
    const double S = f.soilShepard[0];
    const Vec<2> expected = -S * (beddedTensor(c, a, theta) / 1000.0 * v + 700.0 * v.norm() * v);
    EXPECT_LT((f.dvdt[0].cast<double>() - expected).norm(), 1e-6 * expected.norm());
    // the velocity along x is slowed across it too: the tensor is not diagonal at 10 degrees
    EXPECT_GT(std::abs(f.dvdt[0][1]), 0.01 * expected.norm());
}

TEST(SoilCoupling, ExplicitDragStepLimitTakesTheLargestEigenvalue)
{
    // dt = C / (S ((m + |Dev|) / rho + 2 beta |v|)): m + |Dev| is mu/k across the bedding, the
    // largest eigenvalue of mu k^-1 (anisotropy below 1); equal to round-off (1e-12 relative)
    const WendlandC6<2> k(0.15);
    const double c = 1e7, a = 0.25;
    auto sys = beddedHalfPlane(-1.0, beddedLinearDrag(c, a, 0.4));
    interpolateSoil(sys, k);
    sys.fluid.dvdt[0].setZero();
    TimeStepCoefficients coefficients;
    const TimeStepChoice choice = selectTimeStep(sys, coefficients, false, true);
    const auto& f = sys.fluid;
    const double lambda = f.soilShepard[0] * (c / a / 1000.0 + 2.0 * 700.0 * f.v[0].norm());
    EXPECT_STREQ(choice.limit, "drag");
    EXPECT_NEAR(choice.dt, coefficients.drag / lambda, 1e-12 * choice.dt);
}

// Water beyond the automatic domain box escaped (through a wall, or flung out): a divergence that
// names the particle. Beyond a box the case gave (`domain`), it is removed and counted lost.
TEST(Divergence, WaterLeavingTheDomain)
{
    const auto escaping = [](bool given) {
        System<2> sys;
        sys.fluid.add(Vec<2>(0.0, 0.0), Vec<2>::Zero(), 1000.0, 0.0, 10.0, Kind::fluid, 7);
        sys.fluid.add(Vec<2>(3.5, 0.0), Vec<2>(40.0, 0.0), 1000.0, 0.0, 10.0, Kind::fluid, 8);
        sys.fluid.use({false, false});
        sys.domainMin = Vec<2>(-3, -2);
        sys.domainMax = Vec<2>(3, 2);
        sys.removeOutsideDomain = given;
        sys.setUpCellLists(0.3);
        return sys;
    };
    System<2> automatic = escaping(false);
    try
    {
        exchangeAfterStep(automatic);
        ADD_FAILURE() << "expected a DivergenceError";
    }
    catch (const DivergenceError& e)
    {
        EXPECT_EQ(e.index(), 1);
        EXPECT_EQ(std::string(e.what()).rfind("particle 8 at (3.5   0) has velocity (40  0)", 0), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("it left the domain box (-3 -2) to (3 2)"), std::string::npos) << e.what();
    }
    System<2> given = escaping(true);
    exchangeAfterStep(given);
    EXPECT_EQ(given.fluid.size(), 1u);
    EXPECT_EQ(given.counters.lost, 1);
}

// explain() sums each term of the fused pass alone: its parts add up to the pass's rates (in
// single precision, as the pass stores them), at the walls and in the bulk, with every term on.
TEST(Divergence, TermsAddUpToTheFusedRates)
{
    System<2> sys;
    sys.dp = 0.1;
    sys.h = 0.13;
    sys.g = Vec<2>(0.0, -9.81);
    sys.constants.eos.c0 = 20.0;
    long id = 0;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i)
        {
            const double x = (i + 0.5) * 0.1, y = (j + 0.5) * 0.1;
            // a compressed, sheared column: every term is non-zero
            const double rho = 1000.0 * (1.0 + 0.002 * (8 - j) + 0.001 * std::sin(7.0 * x));
            sys.fluid.add(Vec<2>(x, y), Vec<2>(0.3 * y, -0.1 * x), rho, sys.constants.eos.pressure(rho), 10.0,
                          Kind::fluid, id++);
        }
    for (int j = -3; j < 0; ++j)
        for (int i = -3; i < 11; ++i)
        {
            sys.wall.x.emplace_back((i + 0.5) * 0.1, (j + 0.5) * 0.1);
            sys.wall.v.push_back(Vec<2>::Zero());
            sys.wall.vNoSlip.push_back(Vec<2>(-0.05, 0.0));
            sys.wall.rho.push_back(1010.0);
            sys.wall.p.push_back(sys.constants.eos.pressure(1010.0));
            sys.wall.mass.push_back(10.0);
            sys.wall.id.push_back(id++);
        }
    sys.fluid.use({false, false});
    sys.domainMin = Vec<2>(-1, -1);
    sys.domainMax = Vec<2>(2, 2);
    const WendlandC6<2> kernel(sys.h);
    SchemeSettings schemes;
    schemes.delta = 0.1;
    schemes.artificialAlpha = 0.02;
    sys.constants.mu = 1e-3;
    const auto forces =
        FluidForces<2, WendlandC6<2>>::make(kernel, {schemes, sys.h, sys.constants.eos, 1e-3, Vec<3>(0.0, -9.81, 0.0)});
    sys.setUpCellLists(kernel.support());
    sys.fluidCells.build(sys.fluid.x);
    forces(sys);
    for (std::size_t a : {std::size_t(0), std::size_t(3), std::size_t(27), std::size_t(63)})
    {
        SCOPED_TRACE("particle " + std::to_string(a));
        const RateBreakdown<2> t = forces.explain(sys, int(a));
        const Vec<2> dvdt = t.acceleration();
        const Vec<2> fused = sys.fluid.dvdt[a].cast<double>();
        EXPECT_NEAR(dvdt[0], fused[0], 1e-6 * fused.norm());
        EXPECT_NEAR(dvdt[1], fused[1], 1e-6 * fused.norm());
        // every term of the list is on, each part has its label
        for (const char* label :
             {"continuity (water)", "continuity (walls)", "density diffusion", "pressure gradient (water)",
              "pressure gradient (walls)", "laminar viscosity", "artificial viscosity", "gravity", "wall limiter"})
            EXPECT_NE(t.find(label), nullptr) << label;
        ASSERT_EQ(t.parts.size(), 9u);
        EXPECT_NE(t.find("laminar viscosity")->dvdt.norm(), 0.0);
        EXPECT_NE(t.find("density diffusion")->drhodt, 0.0);
        const double drhodt = t.densityRate();
        EXPECT_NEAR(drhodt, sys.fluid.drhodt[a], 1e-6 * std::abs(drhodt) + 1e-9);
        if (a < 8) // the bottom row sees the wall
        {
            EXPECT_NE(t.find("pressure gradient (walls)")->dvdt.norm(), 0.0);
        }
    }
}

// Steady seepage sees no density diffusion (terms/DensityDiffusion.H): water on a disordered
// lattice, every particle dragged at the same deceleration Lambda v = (5, 0) m/s^2, its density
// the steady state's, grad p = rho (g - Lambda v) (the pressure gradient that balances gravity
// and the drag: the enthalpy linear, grad e = g - Lambda v, EquationOfState.H). Every pair's
// density difference is then the one subtracted, to the third order in the pair's distance, and
// the diffusion is zero at every particle to round-off, at the block's edges (truncated kernels)
// too. With the hydrostatic part alone subtracted (the drag left out, as Fourtakas et al. 2019
// write it) the edges diffuse the seepage's own gradient: where water enters soil that moves
// mass out of every particle that crosses the face, by delta h g / (c0 K) of its density (the
// Darcy dam at dp = 0.5 m: 3.7 %; docs/accuracy.md, "The pressure bias").
TEST(DensityDiffusion, SteadySeepageSeesNone)
{
    System<2> sys;
    sys.dp = 0.05;
    sys.h = 0.075;
    sys.g = Vec<2>(0.0, -9.81);
    const auto& eos = sys.constants.eos; // c0 = 100 m/s
    const Vec<2> drag(5.0, 0.0);
    std::mt19937 random(11);
    std::uniform_real_distribution<double> jitter(-0.2 * sys.dp, 0.2 * sys.dp);
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 40; ++i)
        {
            const Vec<2> x((i + 0.5) * sys.dp + jitter(random), (j + 0.5) * sys.dp + jitter(random));
            const double rho = eos.continuedDensity(eos.rho0, (sys.g - drag).dot(x - Vec<2>(0.0, 1.0)));
            sys.fluid.add(x, Vec<2>(0.1, 0.0), rho, eos.pressure(rho), rho * sys.dp * sys.dp, Kind::fluid,
                          sys.nextId++);
        }
    sys.fluid.use({false, true});
    sys.domainMin = Vec<2>(-1, -1);
    sys.domainMax = Vec<2>(3, 2);
    const WendlandC6<2> kernel(sys.h);
    const SchemeSettings schemes; // Fourtakas, delta 0.05
    const auto forces =
        FluidForces<2, WendlandC6<2>>::make(kernel, {schemes, sys.h, eos, 1e-3, Vec<3>(0.0, -9.81, 0.0)});
    sys.setUpCellLists(kernel.support());
    sys.fluidCells.build(sys.fluid.x);
    const auto diffusion = [&](std::size_t a) { return forces.explain(sys, int(a)).find("density diffusion")->drhodt; };
    const auto largest = [&] {
        double worst = 0.0;
        for (std::size_t a = 0; a < sys.fluid.size(); ++a) worst = std::max(worst, std::abs(diffusion(a)));
        return worst;
    };
    for (auto& d : sys.fluid.drag) d = drag.cast<float>();
    const double seepage = largest();
    for (auto& d : sys.fluid.drag) d = VecF<2>::Zero();
    const double hydrostaticOnly = largest();
    // the drag's part of the gradient diffused at a truncated kernel: delta c0 rho0 |Lambda v| / c0^2
    // in order of magnitude, 0.05 100 0.5 kg/m^4 = 2.5 kg/(m^3 s)
    EXPECT_GT(hydrostaticOnly, 0.5);
    EXPECT_LT(seepage, 1e-6 * hydrostaticOnly) << seepage << " against " << hydrostaticOnly;
}

namespace {

// Water at rest 1 m deep over x in (0, 1), exactly hydrostatic for the equation of state (its
// enthalpy linear in depth), on a base and between side walls of dummies 3 rows thick.
System<2> tankAtRest(double gamma = 7.0)
{
    System<2> sys;
    sys.dp = 0.05;
    sys.h = 0.075;
    sys.g = Vec<2>(0.0, -9.81);
    sys.constants.eos.c0 = 20.0; // compressible: the state far from linear in p
    sys.constants.eos.gamma = gamma;
    const auto& eos = sys.constants.eos;
    for (int j = -3; (j + 0.5) * sys.dp < 1.0; ++j)
        for (int i = -3; i < 23; ++i)
        {
            const Vec<2> x((i + 0.5) * sys.dp, (j + 0.5) * sys.dp);
            const double rho = eos.continuedDensity(eos.rho0, 9.81 * (1.0 - x[1]));
            const double mass = eos.rho0 * sys.dp * sys.dp;
            const bool side = i < 0 || i >= 20;
            if (side || j < 0)
            {
                sys.wall.x.push_back(x);
                sys.wall.v.push_back(Vec<2>::Zero());
                sys.wall.vNoSlip.push_back(Vec<2>::Zero());
                sys.wall.rho.push_back(eos.rho0);
                sys.wall.p.push_back(0.0);
                sys.wall.mass.push_back(mass);
                sys.wall.id.push_back(sys.nextId++);
            }
            else
                sys.fluid.add(x, Vec<2>::Zero(), rho, eos.pressure(rho), mass, Kind::fluid, sys.nextId++);
        }
    sys.fluid.use({false, false});
    sys.domainMin = Vec<2>(-1, -1);
    sys.domainMax = Vec<2>(2, 2);
    return sys;
}

} // namespace

// The dummies continue the water they see to themselves exactly at rest (walls/WallPressure.H):
// the enthalpy is linear in depth, where Adami's first-order pressure continuation is off by
// p'' <dy^2> / 2 with p'' = rho g^2 / c^2 (for this tank's 0.5-1 m deep dummies at c0 = 20 m/s
// about 1 Pa, 2.5e-3 kg/m3). Every dummy that sees water reads the density of water at rest at
// its depth to round-off (1e-9 of rho0), above the water too (below rho0 there), and its
// pressure, cut at zero.
TEST(WallPressure, DummiesContinueWaterAtRestExactly)
{
    System<2> sys = tankAtRest();
    const WendlandC6<2> kernel(sys.h);
    sys.setUpCellLists(kernel.support());
    sys.fluidCells.build(sys.fluid.x);
    updateWallState(sys, kernel);
    const auto& eos = sys.constants.eos;
    int checked = 0;
    double firstOrder = 0.0; // Adami's: the largest departure of the first-order continuation
    for (std::size_t i = 0; i < sys.wall.size(); ++i)
    {
        const Vec<2> x = sys.wall.x[i];
        bool sees = false;
        double sumW = 0.0, sumP = 0.0;
        for (std::size_t j = 0; j < sys.fluid.size(); ++j)
        {
            const Vec<2> r = x - sys.fluid.x[j];
            if (r.norm() >= kernel.support()) continue;
            sees = true;
            const double W = kernel.W(r.norm());
            sumW += W;
            sumP += (sys.fluid.p[j] + sys.fluid.rho[j] * sys.g.dot(r)) * W;
        }
        if (!sees) continue;
        const double exact = eos.continuedDensity(eos.rho0, 9.81 * (1.0 - x[1]));
        EXPECT_NEAR(sys.wall.rho[i], exact, 1e-9 * eos.rho0) << "dummy at (" << x[0] << ", " << x[1] << ")";
        const double p = std::max(0.0, eos.pressure(exact));
        EXPECT_NEAR(sys.wall.p[i], p, 1e-6 * p + 1e-9);
        firstOrder = std::max(firstOrder, std::abs(eos.density(sumP / sumW) - exact));
        ++checked;
    }
    EXPECT_GT(checked, 100);
    EXPECT_GT(firstOrder, 1e-3); // what the first-order form would have read
    std::cout << "the first-order continuation's largest density error " << firstOrder << " kg/m3\n";
}

// Water at rest sees no density diffusion anywhere (terms/DensityDiffusion.H): in the tank at
// rest, compressible (c0 = 20 m/s), every particle's diffusion is zero to round-off
// (1e-9 kg/m3/s), in the bottom rows, beside the walls and in the top row, where the walls and the
// surface cut its kernel: each pair's enthalpy difference is the subtracted g . r exactly; with
// gamma 7 and with the isothermal gamma 1.
// Fourtakas' linear form, rho_a - rho_b - rho0 g . r / c0^2, is not: over the same pairs it reads
// up to 3.6 kg/m3/s where the kernel is cut, 0.2 in full kernels, where the excess of rho0/c0^2
// over the actual gradient nearly sums away (measured on 2026-12-24).
TEST(DensityDiffusion, WaterAtRestSeesNoneAtWallsOrSurface)
{
    System<2> sys = tankAtRest();
    const WendlandC6<2> kernel(sys.h);
    const SchemeSettings schemes; // Fourtakas, delta 0.05
    const auto& eos = sys.constants.eos;
    const auto forces =
        FluidForces<2, WendlandC6<2>>::make(kernel, {schemes, sys.h, eos, 1e-3, Vec<3>(0.0, -9.81, 0.0)});
    sys.setUpCellLists(kernel.support());
    sys.fluidCells.build(sys.fluid.x);
    updateWallState(sys, kernel);
    const double deltaHC0 = schemes.delta * sys.h * eos.c0, c02 = eos.c0 * eos.c0;
    double largest = 0.0, linear = 0.0, linearInside = 0.0;
    for (std::size_t a = 0; a < sys.fluid.size(); ++a)
    {
        const Vec<2> xa = sys.fluid.x[a];
        const double rate = forces.explain(sys, int(a)).find("density diffusion")->drhodt;
        EXPECT_NEAR(rate, 0.0, 1e-9) << "particle at (" << xa[0] << ", " << xa[1] << ")";
        largest = std::max(largest, std::abs(rate));
        // the linear form over the same pairs
        double sum = 0.0;
        for (std::size_t b = 0; b < sys.fluid.size(); ++b)
        {
            const Vec<2> r = xa - sys.fluid.x[b];
            if (b == a || r.squaredNorm() >= kernel.support() * kernel.support()) continue;
            const double psi =
                2.0 * (sys.fluid.rho[a] - sys.fluid.rho[b] - eos.rho0 * sys.g.dot(r) / c02) / r.squaredNorm();
            sum += deltaHC0 * sys.fluid.mass[b] / sys.fluid.rho[b] * psi * r.dot(kernel.F(r.norm()) * r);
        }
        linear = std::max(linear, std::abs(sum));
        const double s = kernel.support();
        if (xa[1] > s && xa[1] < 1.0 - s && xa[0] > s && xa[0] < 1.0 - s)
            linearInside = std::max(linearInside, std::abs(sum));
    }
    EXPECT_GT(linear, 0.1);
    EXPECT_LT(linearInside, 0.1 * linear);
    std::cout << "at rest: largest diffusion " << largest << " kg/m3/s; Fourtakas' linear form " << linear
              << " (in full kernels " << linearInside << ")\n";
    // the isothermal equation of state (gamma 1, accepted by constant/transportProperties): the
    // same, its enthalpy logarithmic
    System<2> iso = tankAtRest(1.0);
    const auto isoForces =
        FluidForces<2, WendlandC6<2>>::make(kernel, {schemes, iso.h, iso.constants.eos, 1e-3, Vec<3>(0.0, -9.81, 0.0)});
    iso.setUpCellLists(kernel.support());
    iso.fluidCells.build(iso.fluid.x);
    updateWallState(iso, kernel);
    for (std::size_t a = 0; a < iso.fluid.size(); ++a)
        EXPECT_NEAR(isoForces.explain(iso, int(a)).find("density diffusion")->drhodt, 0.0, 1e-9) << "gamma 1";
}

// A pair term is one type, here in this file, and the list of terms it joins: the pass adds
// it on the neighbour sets it names, and explain() reports it under its name.
namespace {

struct WaterNeighbourCount // adds 1 to dv/dt along x for every water neighbour within the support
{
    static constexpr const char* name = "water neighbour count";
    static constexpr RateSlot slot = RateSlot::acceleration;
    static constexpr unsigned actsOn = water;
    static constexpr bool splitBySet = false;
    static constexpr const char* keyword = nullptr;
    static WaterNeighbourCount make(const TermContext&) { return {}; }
    static constexpr bool active() { return true; }
    template<int D>
    void add(const Pair<D>&, Rates<D>& R) const
    {
        R.dvdt[0] += 1.0;
    }
};

} // namespace

TEST(FusedPass, ANewTermIsOneTypeInTheList)
{
    System<2> sys;
    sys.dp = 0.1;
    sys.h = 0.15;
    long id = 0;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i)
            sys.fluid.add(Vec<2>((i + 0.5) * 0.1, (j + 0.5) * 0.1), Vec<2>::Zero(), 1000.0, 0.0, 10.0, Kind::fluid,
                          id++);
    sys.fluid.use({false, false});
    sys.domainMin = Vec<2>(-1, -1);
    sys.domainMax = Vec<2>(2, 2);
    const WendlandC6<2> kernel(sys.h);
    const SchemeSettings schemes;
    using Terms = std::tuple<Continuity, PressureGradient, WaterNeighbourCount>;
    const auto forces =
        FluidForces<2, WendlandC6<2>, Terms>::make(kernel, {schemes, sys.h, sys.constants.eos, 1e-3, Vec<3>::Zero()});
    sys.setUpCellLists(kernel.support());
    sys.fluidCells.build(sys.fluid.x);
    forces(sys);
    // the centre particle of the 5 x 5 block sees the 24 others (the corners 2.83 dp away, within 2h = 3 dp)
    const int centre = 12;
    int neighbours = 0;
    for (std::size_t b = 0; b < sys.fluid.size(); ++b)
        if (int(b) != centre && (sys.fluid.x[b] - sys.fluid.x[centre]).norm() < kernel.support()) ++neighbours;
    EXPECT_EQ(neighbours, 24); // the 5 x 5 block holds 24 others, all within reach
    // at rest, without pressure: the new term is the whole acceleration
    EXPECT_FLOAT_EQ(sys.fluid.dvdt[centre][0], float(neighbours));
    const RateBreakdown<2> t = forces.explain(sys, centre);
    ASSERT_NE(t.find("water neighbour count"), nullptr);
    EXPECT_EQ(t.find("water neighbour count")->dvdt[0], double(neighbours));
    EXPECT_NE(t.find("continuity (water)"), nullptr);
    EXPECT_EQ(t.find("density diffusion"), nullptr); // not in this list
}

// A boundary condition is one type: the step calls it at the start, before the rates and after
// the update (its exchange and refill). Here a sink that takes every water particle beyond
// x = 1 out of the domain and counts its volume as outflow, then adds one particle back at the
// origin: the exchange removes what it flags, and the refill comes after the removal.
namespace {

class Sink final : public BoundaryCondition<2>
{
public:
    const std::string& name() const override { return name_; }
    void startStep(System<2>&, double time) override { started = time; }
    void exchange(System<2>& sys, std::vector<char>& remove) override
    {
        for (std::size_t i = 0; i < sys.fluid.size(); ++i)
            if (sys.fluid.x[i][0] > 1.0)
            {
                remove[i] = 1;
                sys.counters.volumeOut += sys.fluid.mass[i] / sys.constants.eos.rho0;
            }
    }
    void refill(System<2>& sys) override
    {
        sizeBeforeRefill = sys.fluid.size();
        sys.fluid.add(Vec<2>::Zero(), Vec<2>::Zero(), 1000.0, 0.0, 10.0, Kind::fluid, sys.nextId++);
    }
    double started = -1.0;
    std::size_t sizeBeforeRefill = 0;

private:
    std::string name_ = "sink";
};

} // namespace

TEST(BoundaryConditions, ANewConditionIsOneType)
{
    System<2> sys;
    for (int i = 0; i < 4; ++i)
        sys.fluid.add(Vec<2>(0.6 * i, 0.0), Vec<2>::Zero(), 1000.0, 0.0, 10.0, Kind::fluid, i); // x 0, 0.6, 1.2, 1.8
    sys.nextId = 4;
    sys.fluid.use({false, false});
    sys.domainMin = Vec<2>(-3, -2);
    sys.domainMax = Vec<2>(3, 2);
    sys.setUpCellLists(0.3);
    const auto sink = std::make_shared<Sink>();
    sys.conditions.push_back(sink);
    for (const auto& c : sys.conditions) c->startStep(sys, 2.5);
    EXPECT_EQ(sink->started, 2.5);
    exchangeAfterStep(sys);
    EXPECT_EQ(sink->sizeBeforeRefill, 2u); // the two beyond x = 1 removed before the refill
    ASSERT_EQ(sys.fluid.size(), 3u);
    EXPECT_EQ(sys.fluid.id[2], 4);
    EXPECT_DOUBLE_EQ(sys.counters.volumeOut, 2 * 10.0 / 1000.0);
}

// A term with a setting of its own reads it from its keyword's entry of system/sphSchemes
// (SchemeSettings::dictionary), and the list's keywords are what readSchemes accepts besides its own.
namespace {

struct WeightedCount
{
    static constexpr const char* name = "weighted count";
    static constexpr RateSlot slot = RateSlot::acceleration;
    static constexpr unsigned actsOn = water;
    static constexpr bool splitBySet = false;
    static constexpr const char* keyword = "weightedCount";
    double weight = 0.0;
    static WeightedCount make(const TermContext& c)
    {
        const Dictionary* d = c.schemes.dictionary.get();
        return {d && d->found(keyword) ? d->subDict(keyword).get<double>("weight") : 0.0};
    }
    bool active() const { return weight != 0.0; }
    template<int D>
    void add(const Pair<D>&, Rates<D>& R) const
    {
        R.dvdt[1] += weight;
    }
};

} // namespace

TEST(FusedPass, ATermReadsItsOwnEntry)
{
    using Terms = std::tuple<Continuity, WeightedCount>;
    EXPECT_EQ(termKeywords<Terms>(), std::set<std::string>{"weightedCount"});
    EXPECT_EQ(termKeywords<WeaklyCompressibleTerms>(), (std::set<std::string>{"densityDiffusion", "viscosity"}));
    SchemeSettings schemes;
    const TaitEquationOfState eos;
    const TermContext none{schemes, 0.15, eos, 1e-3, Vec<3>::Zero()};
    EXPECT_FALSE(WeightedCount::make(none).active()); // no dictionary: its default, off
    schemes.dictionary =
        std::make_shared<const Dictionary>(Dictionary::parse("weightedCount { weight 2.5; }\n", "system/sphSchemes"));
    const TermContext given{schemes, 0.15, eos, 1e-3, Vec<3>::Zero()};
    EXPECT_EQ(WeightedCount::make(given).weight, 2.5);
}

namespace {

// Water in x in (0, 2) at rest under a free surface at y = 2 (lattice dp = 0.1) in front of an
// inlet plane at x = 0, its buffer four layers deep behind it; the water's pressure
// slope rho0 g (2 - y) below the surface's layer, and `surfaceExcess` more in the top support.
struct BufferFront
{
    System<2> sys;
    std::unique_ptr<RateEvaluator<2>> rates;
    OpenBoundary inlet;

    BufferFront(double depth, double slope, double surfaceExcess)
    {
        sys.dp = 0.1;
        sys.h = 0.15;
        sys.g = Vec<2>(0.0, -9.81);
        inlet.name = "inlet";
        inlet.kind = Kind::inlet;
        inlet.plane = 0.0;
        inlet.level = depth;
        inlet.top = 1e9;
        inlet.layers = 4;
        inlet.dp = 0.1;
        const double rho0 = sys.constants.eos.rho0, g = 9.81, support = 0.3;
        for (int i = -4; i < 20; ++i)
            for (int j = 0; (j + 0.5) * 0.1 < depth; ++j)
            {
                const Vec<2> x((i + 0.5) * 0.1, (j + 0.5) * 0.1);
                double p = slope * rho0 * g * (depth - x[1]);
                if (x[1] > depth - support) p += surfaceExcess;
                const double rho = sys.constants.eos.density(p);
                sys.fluid.add(x, Vec<2>::Zero(), rho, p, rho * 0.01, i < 0 ? Kind::inlet : Kind::fluid, sys.nextId++);
            }
        sys.fluid.use({false, false});
        sys.domainMin = Vec<2>(-1, -1);
        sys.domainMax = Vec<2>(3, depth + 1);
        sys.setUpCellLists(support);
        sys.fluidCells.build(sys.fluid.x);
        rates = makeRateEvaluator(SchemeSettings{}, sys);
        // the pass sets the water's pressure from its density first: keep the one given
        OpenBoundaryCondition<2>(inlet).imposeState(sys, *rates);
    }
    // the largest deviation of the buffer's pressure from s rho0 g (level - y)
    double deviationFrom(double s) const
    {
        double worst = 0.0;
        for (std::size_t i = 0; i < sys.fluid.size(); ++i)
            if (sys.fluid.kind[i] == Kind::inlet)
                worst =
                    std::max(worst, std::abs(sys.fluid.p[i] - s * 1000.0 * 9.81 * (inlet.level - sys.fluid.x[i][1])));
        return worst;
    }
};

} // namespace

// The buffer holds the pressure of the reservoir at rest under its level, rho0 g (level - y),
// whatever the water in front shows: here water whose pressure rises 2 % faster with depth and
// carries 100 Pa more in its surface's layer. (A buffer that took the water's own gradient in
// front of its plane drifted with it: the Darcy dam's reservoir settled 4 % steep, its heads 0.4 m
// high at depth; docs/stability.md, "The open inlet".) To round-off: 1e-9 of the deepest pressure.
// Refilled rows fill their lattice cells at their pressure (volume m/rho = dp^2, as blockParticles
// fills them), so that the water they become holds its volume at any depth.
TEST(OpenBoundary, BufferHoldsTheReservoirsPressureAtRest)
{
    const BufferFront steep(2.0, 1.02, 100.0);
    EXPECT_LT(steep.deviationFrom(1.0), 1e-9 * 2e4);
    BufferFront exact(2.0, 1.0, 0.0);
    EXPECT_LT(exact.deviationFrom(1.0), 1e-9 * 2e4);

    // every row moved a spacing into the domain: a new particle at the far end of each
    auto& f = exact.sys.fluid;
    const std::size_t before = f.size();
    for (std::size_t i = 0; i < before; ++i)
        if (f.kind[i] == Kind::inlet) f.x[i][0] += 0.1;
    OpenBoundaryCondition<2>(exact.inlet).refill(exact.sys);
    ASSERT_EQ(f.size(), before + 20); // 20 rows below the level of 2 m
    for (std::size_t i = before; i < f.size(); ++i)
    {
        EXPECT_EQ(f.kind[i], Kind::inlet);
        EXPECT_NEAR(f.p[i], 1000.0 * 9.81 * (2.0 - f.x[i][1]), 1e-9 * 2e4);
        EXPECT_NEAR(f.mass[i] / f.rho[i], 0.01, 1e-15); // dp^2
        EXPECT_GT(f.mass[i], 10.0);                     // rho dp^2 at p > 0
    }
}

namespace {

// Water 2 m x 1 m on a lattice of dp = 0.05 m over three rows of dummy wall, each particle
// displaced at random by up to 0.2 dp, its density a hydrostatic-like profile rho0 + a (1 - y),
// its velocity 1 m/s.
struct DisorderedBlock
{
    System<2> sys;
    static constexpr double a = 5.0; // kg/m^4: the density's slope
    DisorderedBlock()
    {
        sys.dp = 0.05;
        sys.h = 0.075;
        sys.g = Vec<2>(0.0, -9.81);
        std::mt19937 random(7);
        std::uniform_real_distribution<double> jitter(-0.2 * sys.dp, 0.2 * sys.dp);
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 40; ++i)
            {
                const Vec<2> x((i + 0.5) * sys.dp + jitter(random), (j + 0.5) * sys.dp + jitter(random));
                const double rho = rho0(x[1]);
                // moving at 1 m/s: the speed that sets each particle's rate of shifting (its
                // position is not integrated here)
                sys.fluid.add(x, Vec<2>(1.0, 0.0), rho, sys.constants.eos.pressure(rho), 1000.0 * sys.dp * sys.dp,
                              Kind::fluid, sys.nextId++);
            }
        for (int j = -3; j < 0; ++j)
            for (int i = -3; i < 43; ++i)
            {
                sys.wall.x.emplace_back((i + 0.5) * sys.dp, (j + 0.5) * sys.dp);
                sys.wall.v.push_back(Vec<2>::Zero());
                sys.wall.vNoSlip.push_back(Vec<2>::Zero());
                sys.wall.rho.push_back(rho0(sys.wall.x.back()[1])); // the profile continued (WallPressure.H)
                sys.wall.p.push_back(sys.constants.eos.pressure(sys.wall.rho.back()));
                sys.wall.mass.push_back(1000.0 * sys.dp * sys.dp);
                sys.wall.id.push_back(sys.nextId++);
            }
        sys.fluid.use({false, false, false, false, true});
        sys.domainMin = Vec<2>(-1, -1);
        sys.domainMax = Vec<2>(3, 2);
    }
    static double rho0(double y) { return 1000.0 + a * (1.0 - y); }
};

} // namespace

// Shifting takes the disorder out of the water's inside and leaves its free surface where it
// is: the concentration's gradient of the particles beyond the surfaces' reach (their disorder)
// falls by more than 3 in 60 shifts (a diffusion of coefficient A h |v|; here A h |v| dt =
// 0.05 h^2 a shift, well inside the explicit limit); the surface particles (divergence below
// 0.75 D, D = 2) do not move and those within their reach move along the surface; no shift
// exceeds maxShift h; each particle's density follows it, within 5 % of the density's own change
// along its path (the gradient's discrete error on this disorder is a few per cent), so that a
// hydrostatic state stays hydrostatic.
TEST(ParticleShifting, RelaxesTheDisorderInsideAndKeepsTheSurface)
{
    DisorderedBlock b;
    System<2>& sys = b.sys;
    const WendlandC6<2> kernel(sys.h);
    SchemeSettings schemes;
    schemes.shifting.coefficient = 1.0;
    const auto forces =
        FluidForces<2, WendlandC6<2>>::make(kernel, {schemes, sys.h, sys.constants.eos, 1e-3, Vec<3>(0.0, -9.81, 0.0)});
    sys.setUpCellLists(kernel.support());
    const double dt = 0.05 * sys.h / schemes.shifting.coefficient; // at |v| = 1 m/s
    const auto disorder = [&] {
        double sum = 0.0;
        int n = 0;
        for (std::size_t i = 0; i < sys.fluid.size(); ++i)
            if (std::abs(sys.fluid.x[i][0] - 1.0) < 0.7 && sys.fluid.x[i][1] < 0.7) // beyond the surfaces' reach
            {
                sum += sys.fluid.shiftGradC[i].cast<double>().squaredNorm();
                ++n;
            }
        EXPECT_GT(n, 300); // the inside: about half of the block
        return std::sqrt(sum / n) * sys.h;
    };
    const std::vector<Vec<2>> start = sys.fluid.x;
    double before = 0.0;
    for (int k = 0; k < 60; ++k)
    {
        sys.fluidCells.build(sys.fluid.x);
        forces(sys);
        if (k == 0) before = disorder();
        const std::vector<Vec<2>> x = sys.fluid.x;
        shiftParticles(sys, schemes.shifting, dt, kernel.support());
        for (std::size_t i = 0; i < sys.fluid.size(); ++i)
        {
            const double moved = (sys.fluid.x[i] - x[i]).norm();
            EXPECT_LE(moved, schemes.shifting.maxShift * sys.h * (1.0 + 1e-12));
            if (sys.fluid.shiftDivR[i] < schemes.shifting.surface * 2)
            {
                EXPECT_EQ(moved, 0.0) << i;
            }
        }
    }
    sys.fluidCells.build(sys.fluid.x);
    forces(sys);
    const double after = disorder();
    EXPECT_LT(after, before / 3.0) << before << " -> " << after;
    double largestMove = 0.0;
    for (std::size_t i = 0; i < sys.fluid.size(); ++i)
    {
        const double dy = sys.fluid.x[i][1] - start[i][1];
        largestMove = std::max(largestMove, (sys.fluid.x[i] - start[i]).norm());
        EXPECT_NEAR(sys.fluid.rho[i], DisorderedBlock::rho0(sys.fluid.x[i][1]),
                    0.05 * DisorderedBlock::a * std::abs(dy) + 1e-9)
            << i;
    }
    EXPECT_GT(largestMove, 0.1 * sys.dp); // the particles did move
    // Under the flat top, within the surface particles' reach (y 0.8-0.9, away from the sides),
    // the shift is along the surface: the concentration's gradient there is mostly the water's
    // end, which would push the particles up and the surface with them.
    double along = 0.0, across = 0.0;
    for (std::size_t i = 0; i < sys.fluid.size(); ++i)
        if (std::abs(start[i][0] - 1.0) < 0.7 && start[i][1] > 0.8 && start[i][1] < 0.9)
        {
            along += std::abs(sys.fluid.x[i][0] - start[i][0]);
            across += std::abs(sys.fluid.x[i][1] - start[i][1]);
        }
    EXPECT_GT(along, 0.0);
    EXPECT_LT(across, 0.3 * along) << along << " " << across;
}
