// The three particle sets, each a structure of arrays (one std::vector per field).
//  - FluidParticles: everything that moves with the water: fluid particles and the inlet/outlet
//    buffer particles (whose state is imposed, not integrated).
//  - WallParticles: fixed dummy particles whose pressure follows the fluid (Adami et al. 2012).
//  - SoilParticles: fixed soil skeleton; the fluid only reads porosity and drag coefficients.
#pragma once

#include "Vector.H"

#include <cstdint>
#include <vector>

namespace seep {

// Values written to the `type` field (stable: they are stored in case files).
enum class Kind : int { fluid = 0, wall = 1, soil = 2, inlet = 3, outlet = 4 };

template<int D>
struct FluidParticles
{
    std::vector<Vec<D>> x, v;
    std::vector<double> rho, p, mass;
    std::vector<Kind> kind;
    std::vector<long> id;

    // rates of the current evaluation
    std::vector<Vec<D>> dvdt;
    std::vector<double> drhodt;
    std::vector<double> drhodtDiffusion; // the density diffusion's part of drhodt
    std::vector<double> drhodtWall;      // the walls' part of drhodt (continuity with wall particles)
    std::vector<char> isolated; // no fluid or wall particle within the support (a droplet in air)
    // state at the start of the step (the integrator's predictor/corrector needs it)
    std::vector<Vec<D>> x0, v0;
    std::vector<double> rho0;
    std::vector<double> diffusion0; // drhodtDiffusion of the step before (VerletIntegrator.H)
    // seen from the soil (filled only when the case has soil)
    std::vector<double> soilShepard, porosity, dragLinear, dragQuadratic;

    std::size_t size() const { return x.size(); }

    void add(const Vec<D>& xi, const Vec<D>& vi, double rhoi, double pi, double mi, Kind k, long idi)
    {
        x.push_back(xi);
        v.push_back(vi);
        rho.push_back(rhoi);
        p.push_back(pi);
        mass.push_back(mi);
        kind.push_back(k);
        id.push_back(idi);
        resizeWork();
    }

    // Work arrays follow the state arrays in length.
    void resizeWork()
    {
        const std::size_t n = x.size();
        dvdt.resize(n, Vec<D>::Zero());
        drhodt.resize(n, 0.0);
        drhodtDiffusion.resize(n, 0.0);
        drhodtWall.resize(n, 0.0);
        diffusion0.resize(n, 0.0);
        isolated.resize(n, 0);
        x0.resize(n, Vec<D>::Zero());
        v0.resize(n, Vec<D>::Zero());
        rho0.resize(n, 0.0);
        soilShepard.resize(n, 0.0);
        porosity.resize(n, 1.0);
        dragLinear.resize(n, 0.0);
        dragQuadratic.resize(n, 0.0);
    }

    // Removes the particles with remove[i] true, keeping the order of the rest.
    template<class Pred>
    std::size_t removeIf(Pred remove)
    {
        std::size_t w = 0;
        const std::size_t n = size();
        for (std::size_t r = 0; r < n; ++r)
        {
            if (remove(r)) continue;
            if (w != r) moveEntry(r, w);
            ++w;
        }
        shrink(w);
        return n - w;
    }

private:
    void moveEntry(std::size_t from, std::size_t to)
    {
        x[to] = x[from]; v[to] = v[from]; rho[to] = rho[from]; p[to] = p[from];
        mass[to] = mass[from]; kind[to] = kind[from]; id[to] = id[from];
        dvdt[to] = dvdt[from]; drhodt[to] = drhodt[from]; isolated[to] = isolated[from];
        drhodtDiffusion[to] = drhodtDiffusion[from]; diffusion0[to] = diffusion0[from];
        drhodtWall[to] = drhodtWall[from];
        x0[to] = x0[from]; v0[to] = v0[from]; rho0[to] = rho0[from];
        soilShepard[to] = soilShepard[from]; porosity[to] = porosity[from];
        dragLinear[to] = dragLinear[from]; dragQuadratic[to] = dragQuadratic[from];
    }
    void shrink(std::size_t n)
    {
        x.resize(n); v.resize(n); rho.resize(n); p.resize(n); mass.resize(n); kind.resize(n);
        id.resize(n);
        resizeWork();
    }
};

template<int D>
struct WallParticles
{
    std::vector<Vec<D>> x;
    std::vector<double> rho, p, mass;
    std::vector<Vec<D>> v;       // the wall's own velocity (walls are fixed: zero)
    std::vector<Vec<D>> vNoSlip; // velocity seen by the viscous term: 2 v_wall - fluid average
    std::vector<long> id;
    std::size_t size() const { return x.size(); }
};

template<int D>
struct SoilParticles
{
    std::vector<Vec<D>> x;
    std::vector<double> mass;
    std::vector<double> volume;   // m_j / rho_j: the mixture volume the particle stands for
    std::vector<double> porosity; // 1 - soil volume fraction
    std::vector<double> dragLinear;    // mu / k  [kg/(m^3 s)]
    std::vector<double> dragQuadratic; // beta    [1/m]
    std::vector<int> zone;
    std::vector<long> id;
    std::size_t size() const { return x.size(); }
};

} // namespace seep
