// Spheres in a uniform cell grid (compressed rows: the spheres sorted by
// cell), for "which spheres come within a distance of this point". Pure
// C++, no LIGGGHTS: bedflow/staticbed holds its beads in one.
#ifndef BEDFLOW_SPHERE_GRID_H
#define BEDFLOW_SPHERE_GRID_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace bedflow
{

template<class Sphere>
class SphereGrid
{
public:
    SphereGrid() = default;

    //- Sorts `spheres` (each with x[3] and radius) into cells of edge
    //  `cell` (> 0) over their bounding box.
    SphereGrid(std::vector<Sphere> spheres, double cell) : spheres_(std::move(spheres)), cell_(cell)
    {
        if (spheres_.empty())
        {
            for (int d = 0; d < 3; ++d) n_[d] = 1;
            start_.assign(2, 0);
            return;
        }
        double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
        for (const Sphere& s : spheres_)
            for (int d = 0; d < 3; ++d)
            {
                lo[d] = std::min(lo[d], s.x[d]);
                hi[d] = std::max(hi[d], s.x[d]);
            }
        for (int d = 0; d < 3; ++d)
        {
            lo_[d] = lo[d];
            n_[d] = 1 + static_cast<long>((hi[d] - lo[d]) / cell_);
        }
        const long cells = n_[0] * n_[1] * n_[2];
        std::vector<long> key(spheres_.size());
        start_.assign(static_cast<std::size_t>(cells) + 1, 0);
        for (std::size_t k = 0; k < spheres_.size(); ++k)
        {
            key[k] = cellOf(spheres_[k].x);
            ++start_[static_cast<std::size_t>(key[k]) + 1];
        }
        for (long c = 0; c < cells; ++c) start_[c + 1] += start_[c];
        std::vector<long> next(start_.begin(), start_.end() - 1);
        std::vector<Sphere> sorted(spheres_.size());
        for (std::size_t k = 0; k < spheres_.size(); ++k) sorted[static_cast<std::size_t>(next[key[k]]++)] = spheres_[k];
        spheres_.swap(sorted);
    }

    const std::vector<Sphere>& spheres() const { return spheres_; }

    //- Calls visit(index) for each sphere whose centre lies within
    //  `reach` of p in every axis (a superset of those within reach).
    template<class Visit>
    void near(const double p[3], double reach, Visit visit) const
    {
        if (spheres_.empty()) return;
        long a[3], b[3];
        for (int d = 0; d < 3; ++d)
        {
            a[d] = std::max(0L, static_cast<long>(std::floor((p[d] - reach - lo_[d]) / cell_)));
            b[d] = std::min(n_[d] - 1, static_cast<long>(std::floor((p[d] + reach - lo_[d]) / cell_)));
            if (a[d] > b[d]) return;
        }
        for (long i = a[0]; i <= b[0]; ++i)
            for (long j = a[1]; j <= b[1]; ++j)
            {
                const long row = (i * n_[1] + j) * n_[2];
                const long first = start_[static_cast<std::size_t>(row + a[2])];
                const long last = start_[static_cast<std::size_t>(row + b[2]) + 1];
                for (long k = first; k < last; ++k) visit(static_cast<std::size_t>(k));
            }
    }

private:
    long cellOf(const double x[3]) const
    {
        long c[3];
        for (int d = 0; d < 3; ++d)
            c[d] = std::min(n_[d] - 1, std::max(0L, static_cast<long>((x[d] - lo_[d]) / cell_)));
        return (c[0] * n_[1] + c[1]) * n_[2] + c[2];
    }

    std::vector<Sphere> spheres_;
    double cell_ = 1.0;
    double lo_[3] = {0.0, 0.0, 0.0};
    long n_[3] = {1, 1, 1};
    std::vector<long> start_;
};

}  // namespace bedflow

#endif
