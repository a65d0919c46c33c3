/*---------------------------------------------------------------------------*\
Description
    The physical and numerical settings of a case, read from constant/ and system/:
      constant/transportProperties  rho0, mu, c0 (or B), gamma
      constant/g                    gravity vector
      constant/porousProperties     soil zones, their drag law and bedding
      system/sphSchemes             kernel, h/dp, density diffusion, viscosity, time integration
\*---------------------------------------------------------------------------*/
#pragma once

#include "Dictionary.H"
#include "DragLaw.H"
#include "SchemeSettings.H"
#include "System.H"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace seep {

struct SoilZone
{
    std::string name;
    std::string law = "Ergun";   // the drag law's type (dragLaws/DragLawTable.H)
    double porosity = 0.5;       // n = 1 - soil volume fraction
    double partialDensity = 0.0; // soil mass per mixture volume [kg/m^3] (for the particle mass)
    double permeability = 0.0;   // k [m^2], from D50 by eq. (8), or given as k or K; along the bedding
    DragCoefficients drag;       // mu/k and beta (zero for Darcy), of k along the bedding
    double anisotropy = 1.0;     // K across the bedding over K along it (DragLaw.H: beddedLinearDrag)
    double beddingAngle = 0.0;   // radians: the bedding's angle from +x, counterclockwise
};

struct CaseSettings
{
    PhysicalConstants constants;
    Eigen::Vector3d g = Eigen::Vector3d(0.0, -9.81, 0.0);
    SchemeSettings schemes;
    std::vector<SoilZone> zones; // in file order; empty when there is no porousProperties
    // constant/porousProperties `waterInSoil`: pore (water fills the soil's pores and moves at
    // the pore velocity) or superficial (the paper's: water keeps the spacing of free water and
    // moves at the Darcy velocity); docs/model.md section 1
    bool poreWater = false;
    const SoilZone* zone(const std::string& name) const;
};

// Reads the four files of `caseDir` (porousProperties is optional). Throws InputError.
CaseSettings readCaseSettings(const std::filesystem::path& caseDir);

// The same from dictionaries already read (used by tests).
PhysicalConstants readTransportProperties(const Dictionary& d);
Eigen::Vector3d readGravity(const Dictionary& d);
SchemeSettings readSchemes(const Dictionary& d);
std::vector<SoilZone> readPorousProperties(const Dictionary& d, const PhysicalConstants& c, double g);
// porousProperties' `waterInSoil` (superficial by default): whether water fills the pores.
bool readPoreWater(const Dictionary& d);

} // namespace seep
