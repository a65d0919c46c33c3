/*---------------------------------------------------------------------------*\
Description
    Cell-linked neighbour list: a uniform grid of cells 1/Reach of the kernel support wide,
    particles bucketed by cell with a counting sort, so that the neighbours of a point are found in
    the (2 Reach + 1)^D cells around it. Reach 2 (the water, the soil): in 2-D 25 h^2 of area
    against 36 h^2 for 3x3 cells of the full support, fewer candidates per neighbour. Reach 1 (the
    walls, a thin band over a large box): a quarter of the cells to store (in the matched dam break
    Reach 2 took 3.9 MB for 12 000 wall particles) and 9 cells instead of 25 to look into where
    there is no wall. build() allocates only when the particle count or the grid grows.
\*---------------------------------------------------------------------------*/
#pragma once

#include "Vector.H"

#include <algorithm>
#include <cmath>
#include <vector>

namespace seep {

template<int D, int Reach = 2>
class CellList
{
public:
    CellList() = default;

    // Grid over [lower, upper] for neighbours closer than `support`. Points outside are clamped
    // to the border cells (callers remove particles that leave the domain).
    void setGrid(const Vec<D>& lower, const Vec<D>& upper, double support)
    {
        lower_ = lower;
        cell_ = support / reach;
        nCells_ = 1;
        for (int d = 0; d < D; ++d)
        {
            n_[d] = std::max(1, int(std::ceil((upper[d] - lower[d]) / cell_)));
            nCells_ *= n_[d];
        }
        start_.assign(nCells_ + 1, 0);
    }

    void build(const std::vector<Vec<D>>& x)
    {
        const int n = int(x.size());
        cellOf_.resize(n);
        order_.resize(n);
        std::fill(start_.begin(), start_.end(), 0);
#pragma omp parallel for schedule(static)
        for (int i = 0; i < n; ++i) cellOf_[i] = cellIndex(x[i]);
        for (int i = 0; i < n; ++i) ++start_[cellOf_[i] + 1];
        for (int c = 0; c < nCells_; ++c) start_[c + 1] += start_[c];
        // start_[c] is the first place of cell c; filling moves it to the first place of c + 1,
        // so the array is shifted back afterwards (no second array of the grid's size)
        for (int i = 0; i < n; ++i) order_[start_[cellOf_[i]]++] = i;
        for (int c = nCells_; c > 0; --c) start_[c] = start_[c - 1];
        start_[0] = 0;
    }

    static constexpr int reach = Reach; // cells per support radius

    // Calls f(j) for every particle j in the cells around point xi (a superset of the
    // neighbours: callers test the distance).
    // Always inlined: the pair passes call it with their per-pair work as f, which the compiler
    // must see inside its loop (out of line, GCC 12 kept the pass's captures in memory: 26 % more
    // instructions in the matched dam break's pass).
    template<class Fn>
    [[gnu::always_inline]] inline void forEachCandidate(const Vec<D>& xi, Fn&& f) const
    {
        int c[3] = {0, 0, 0};
        for (int d = 0; d < D; ++d) c[d] = coord(xi, d);
        int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        for (int d = 0; d < D; ++d)
        {
            lo[d] = std::max(0, c[d] - reach);
            hi[d] = std::min(n_[d] - 1, c[d] + reach);
        }
        if constexpr (D == 2)
        {
            for (int cy = lo[1]; cy <= hi[1]; ++cy)
            {
                // cells lo[0]..hi[0] of one row are contiguous in the sorted order
                const int first = start_[cy * n_[0] + lo[0]];
                const int last = start_[cy * n_[0] + hi[0] + 1];
                for (int k = first; k < last; ++k) f(order_[k]);
            }
        }
        else
        {
            for (int cz = lo[2]; cz <= hi[2]; ++cz)
                for (int cy = lo[1]; cy <= hi[1]; ++cy)
                {
                    const int row = (cz * n_[1] + cy) * n_[0];
                    const int first = start_[row + lo[0]];
                    const int last = start_[row + hi[0] + 1];
                    for (int k = first; k < last; ++k) f(order_[k]);
                }
        }
    }

    // Particle indices sorted by cell: iterating in this order visits neighbours close together.
    const std::vector<int>& order() const { return order_; }

private:
    Vec<D> lower_ = Vec<D>::Zero();
    double cell_ = 1.0;
    int n_[3] = {1, 1, 1};
    int nCells_ = 1;
    std::vector<int> start_, cellOf_, order_;

    int coord(const Vec<D>& x, int d) const
    {
        const double s = (x[d] - lower_[d]) / cell_;
        if (!(s > 0.0)) return 0; // also NaN: the divergence check reports such particles
        return s >= n_[d] ? n_[d] - 1 : int(s);
    }
    int cellIndex(const Vec<D>& x) const
    {
        int idx = 0;
        for (int d = D - 1; d >= 0; --d) idx = idx * n_[d] + coord(x, d);
        return idx;
    }
};

} // namespace seep
