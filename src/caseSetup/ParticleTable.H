/*---------------------------------------------------------------------------*\
Description
    All particles of a case as they are stored in a time directory: one row per particle, every
    kind together (fluid, wall, soil, inlet, outlet), fields as OpenFOAM-style files.
\*---------------------------------------------------------------------------*/
#pragma once

#include "FieldFile.H"
#include "OpenBoundary.H"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace seep {

struct ParticleTable
{
    std::vector<Vector3> positions, U;
    std::vector<double> p, rho, mass, porosity;
    std::vector<long> type, id, zone; // zone: index into zoneNames for soil, -1 otherwise
    std::vector<std::string> zoneNames;
    // The Verlet scheme's state of the step before (OpenFOAM's old-time fields U_0, rho_0 and
    // drhodtDiffusion_0): all three or none; a resumed run continues with them exactly.
    std::vector<Vector3> U0;
    std::vector<double> rho0, diffusion0;

    std::size_t size() const { return positions.size(); }
    void add(const Vector3& x, const Vector3& u, double pi, double rhoi, double mi, double phi, long t, long idi,
             long z)
    {
        positions.push_back(x);
        U.push_back(u);
        p.push_back(pi);
        rho.push_back(rhoi);
        mass.push_back(mi);
        porosity.push_back(phi);
        type.push_back(t);
        id.push_back(idi);
        zone.push_back(z);
    }
};

// The same rows read through functions of the row index: a table's vectors, or the solver's
// particle sets in place (SystemBuilder.H), so that writing a time directory copies nothing.
struct ParticleColumns
{
    std::size_t size = 0;
    std::function<Vector3(std::size_t)> position, U;
    std::function<double(std::size_t)> p, rho, mass, porosity;
    std::function<long(std::size_t)> type, id, zone;
    std::vector<std::string> zoneNames;
    std::function<Vector3(std::size_t)> U0; // old-time fields: written when set
    std::function<double(std::size_t)> rho0, diffusion0;
};

ParticleColumns columnsOf(const ParticleTable& t); // valid while `t` lives

// Solver state that is not a particle field (written to <time>/uniform/solverState).
struct SolverState
{
    double time = -1.0; // exact (the directory's name is rounded to timePrecision); < 0: not stored
    long step = 0;
    double deltaT = 0.0;
    long nextId = 0;
    BoundaryCounters counters;
};

// Writes the fields into `dir` (created), each file atomically.
void writeParticleFields(const std::filesystem::path& dir, const std::string& timeName, const ParticleColumns& c,
                         int precision);
void writeParticleTable(const std::filesystem::path& dir, const std::string& timeName, const ParticleTable& t,
                        int precision);
ParticleTable readParticleTable(const std::filesystem::path& dir);

void writeSolverState(const std::filesystem::path& dir, const std::string& timeName, const SolverState& s);
SolverState readSolverState(const std::filesystem::path& dir); // zeros when the file is absent

} // namespace seep
