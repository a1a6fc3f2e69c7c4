// Void-fraction sub-points: the shares must conserve the particle volume
// exactly, the points must lie inside the sphere, and their volume-weighted
// second moment must match the solid sphere's, <r^2> = 3/5 R^2 (the moment
// of inertia of a uniform ball; a point set that misses it would smear
// volume too far out or keep it too central). Tolerance on the moment 3 %:
// 2 shells resolve r^2 to that order.
//
// spread is checked against references that share no code with it: the
// volume of the sphere between two planes (spherical caps) and the overlap
// of the sphere with cubic cells by a fine midpoint rule. Its points are
// inside the sphere too (cube centres outside are moved in).
#include "bedflow/coupling/voidFraction/SubPoints.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

using namespace bedflow::coupling;

namespace {

//- Radii over cell size checked: a bead of 1.5 cells, the 12 mm bead in
//  4.17 mm cells, 3 and 5 (past the 16 spacings per radius cap)
const double ratios[] = {0.75, 6 / 4.17, 3.0, 5.0};

//- Volume of the unit ball below z = t (a spherical cap of height t + 1)
double ballBelow(double t)
{
    const double h = std::clamp(t + 1, 0.0, 2.0);
    return M_PI * h * h * (3 - h) / 3;
}

using Cell = std::array<int, 3>;

//- Volume of the unit ball in the cubic cells of side dx, the ball's centre
//  at (offset) dx in cell (0 0 0), as fractions of a cell: the points'
//  shares binned
std::map<Cell, double> cellFill(const std::vector<SubPoint>& pts, double dx,
                                const std::array<double, 3>& offset)
{
    std::map<Cell, double> fill;
    const double toCell = 4 * M_PI / 3 / (dx * dx * dx);
    for (const auto& p : pts) {
        Cell c;
        for (int d = 0; d < 3; ++d) c[d] = static_cast<int>(std::floor(offset[d] + p.offset[d] / dx));
        fill[c] += p.share * toCell;
    }
    return fill;
}

//- The same by the midpoint rule on m^3 subcells per cell
std::map<Cell, double> cellFillReference(double dx, const std::array<double, 3>& offset, int m)
{
    std::map<Cell, double> fill;
    const int n = static_cast<int>(std::ceil(1 / dx)) + 1;
    for (int i = -n; i <= n; ++i) {
        for (int j = -n; j <= n; ++j) {
            for (int k = -n; k <= n; ++k) {
                long inside = 0;
                for (int a = 0; a < m; ++a) {
                    const double x = (i + (a + 0.5) / m - offset[0]) * dx;
                    for (int b = 0; b < m; ++b) {
                        const double y = (j + (b + 0.5) / m - offset[1]) * dx;
                        for (int c = 0; c < m; ++c) {
                            const double z = (k + (c + 0.5) / m - offset[2]) * dx;
                            inside += x * x + y * y + z * z < 1;
                        }
                    }
                }
                if (inside) fill[{i, j, k}] = double(inside) / (double(m) * m * m);
            }
        }
    }
    return fill;
}

struct CellErrors {
    double maxFill = 0;    //!< largest fill of a cell [cell volumes]
    double maxError = 0;   //!< largest |fill - reference| [cell volumes]
    double misplaced = 0;  //!< sum of |fill - reference| [particle volumes]
};

CellErrors compare(const std::map<Cell, double>& fill, const std::map<Cell, double>& ref, double dx)
{
    CellErrors e;
    std::map<Cell, double> diff = ref;
    for (auto& [c, v] : diff) v = -v;
    for (const auto& [c, v] : fill) {
        diff[c] += v;
        e.maxFill = std::max(e.maxFill, v);
    }
    for (const auto& [c, v] : diff) {
        e.maxError = std::max(e.maxError, std::abs(v));
        e.misplaced += std::abs(v);
    }
    e.misplaced *= dx * dx * dx / (4 * M_PI / 3);
    return e;
}

//- Worst of the errors over particle centres on and off the cell grid
//  (as fractions of a cell)
CellErrors worstOverOffsets(const std::vector<SubPoint>& pts, double dx)
{
    const std::array<double, 3> offsets[] = {
        {0.0, 0.0, 0.0}, {0.5, 0.5, 0.5}, {0.1, 0.2, 0.3},
        {0.93, 0.41, 0.07}, {0.25, 0.75, 0.6}, {0.99, 0.01, 0.5}};
    CellErrors worst;
    for (const auto& offset : offsets) {
        const CellErrors e = compare(cellFill(pts, dx, offset), cellFillReference(dx, offset, 32), dx);
        worst.maxFill = std::max(worst.maxFill, e.maxFill);
        worst.maxError = std::max(worst.maxError, e.maxError);
        worst.misplaced = std::max(worst.misplaced, e.misplaced);
    }
    return worst;
}

}  // namespace

TEST(VoidFraction, SharesSumToOneAndPointsInside)
{
    std::vector<std::pair<VoidFractionModel, double>> sets{
        {VoidFractionModel::centre, 0}, {VoidFractionModel::divided, 0}};
    for (double q : ratios) sets.emplace_back(VoidFractionModel::spread, q);
    for (const auto& [model, q] : sets) {
        double sum = 0.0, r2 = 0.0;
        std::array<double, 3> centroid{0, 0, 0};
        for (const auto& p : subPoints(model, q)) {
            const double rr = p.offset[0] * p.offset[0] + p.offset[1] * p.offset[1]
                            + p.offset[2] * p.offset[2];
            EXPECT_LT(rr, 1.0);
            sum += p.share;
            r2 += p.share * rr;
            for (int i = 0; i < 3; ++i) centroid[i] += p.share * p.offset[i];
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
        for (double c : centroid) EXPECT_NEAR(c, 0.0, 1e-14);
        if (model == VoidFractionModel::divided) {
            EXPECT_NEAR(r2 / 0.6, 1.0, 0.03);
        }
    }
}

TEST(VoidFraction, UnknownModelNamesValidOnes)
{
    EXPECT_EQ(voidFractionModelFromName("spread"), VoidFractionModel::spread);
    EXPECT_THROW(voidFractionModelFromName("center"), std::invalid_argument);
    try {
        voidFractionModelFromName("center");
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(),
                     "Unknown voidFraction type center. Valid types are: centre, divided, spread");
    }
}

TEST(VoidFraction, SpreadFallsBackToDividedAndIsCachedPerSpacing)
{
    const auto& divided = subPoints(VoidFractionModel::divided);
    EXPECT_EQ(&subPoints(VoidFractionModel::spread, 0.5), &divided);
    EXPECT_EQ(&subPoints(VoidFractionModel::divided, 3.0), &divided);
    EXPECT_NE(&subPoints(VoidFractionModel::spread, 0.51), &divided);
    EXPECT_THROW(subPoints(VoidFractionModel::spread), std::invalid_argument);

    // cells of one size but volumes differing by round-off share one set
    const double q = 6 / 4.17;
    const auto& set = subPoints(VoidFractionModel::spread, q);
    EXPECT_EQ(&subPoints(VoidFractionModel::spread, q * (1 + 4e-16)), &set);
    EXPECT_NE(&subPoints(VoidFractionModel::spread, 1.5), &set);
}

// Slabs of width dx along z against the spherical caps' volumes. A slab
// of width dx holds exactly 4 lattice layers (a point moved into the
// sphere stays in its cube): the sphere between planes shifted by less
// than h/2 (h = dx/4), so its error is at most
// (h/2) max|A(top) - A(bottom)| <= (h/2) pi R^2, i.e. 3h/(8R) of the
// particle volume. With the planes on lattice faces there is no shift and
// what is left is the cut cubes' volume integration: tolerance 1e-7.
TEST(VoidFraction, SpreadSlabsMatchSphericalCaps)
{
    // measured worst, R/dx = 1.5, 2, 3: off the lattice faces 0.050, 0.030,
    // 0.015 of the particle volume (bounds 0.0625, 0.047, 0.031); on them
    // 5e-10
    for (double q : {1.5, 2.0, 3.0}) {
        const auto& pts = subPoints(VoidFractionModel::spread, q);
        const double dx = 1 / q;
        const int n = static_cast<int>(std::ceil(4 * q));
        // planes on lattice faces (every quarter of a cell), then off them
        // (0.37 is near the worst, a shift of h/2)
        for (double f : {0.0, 0.25, 0.5, 0.75, 0.03, 0.11, 0.2, 0.37, 0.49, 0.62, 0.8, 0.93}) {
            const double shift = f * dx;
            std::map<int, double> slab;
            for (const auto& p : pts) {
                slab[static_cast<int>(std::floor((p.offset[2] + shift) / dx))] += p.share;
            }
            const double tol = std::fmod(4 * f, 1.0) == 0 ? 1e-7 : 3.0 / (8 * n);
            for (int j = -n; j <= n; ++j) {
                const double exact =
                    (ballBelow((j + 1) * dx - shift) - ballBelow(j * dx - shift)) / (4 * M_PI / 3);
                EXPECT_NEAR(slab[j], exact, tol) << "R/dx " << q << " shift " << shift << " slab " << j;
            }
        }
    }
}

// Cubic cells against the midpoint rule on 32^3 subcells per cell (its own
// error: under 0.2 % of a cell). The cubes in a cell are one box as large
// as the cell, shifted by less than h/2 from it: no cell gets more than its
// volume but for the few cube centres moved into the sphere (tolerance 1 %,
// measured 0.5 %), and the shift is the per-cell error. Measured worst over
// the six centres, in cell volumes (misplaced: the sum over cells of
// |error|, in particle volumes):
//   R/dx 0.75  max fill 0.988  max error 0.100  misplaced 0.217
//              (divided: 0.884, 0.142, 0.262)
//   R/dx 1.44  max fill 1.0012 max error 0.160  misplaced 0.133
//   R/dx 3     max fill 1.0047 max error 0.174  misplaced 0.066
TEST(VoidFraction, SpreadCellsMatchOverlap)
{
    for (const auto& [q, misplacedTol] :
         std::vector<std::pair<double, double>>{{0.75, 0.25}, {6 / 4.17, 0.15}, {3.0, 0.08}}) {
        const CellErrors e = worstOverOffsets(subPoints(VoidFractionModel::spread, q), 1 / q);
        EXPECT_LT(e.maxFill, 1.01) << "R/dx " << q;
        EXPECT_LT(e.maxError, 0.2) << "R/dx " << q;
        EXPECT_LT(e.misplaced, misplacedTol) << "R/dx " << q;
    }
}

// The case spread is for: a 12 mm bead in 4.17 mm cells. The divided set
// puts 1.56 cell volumes into one cell (a bed of such beads went to
// alpha_f = -0.82); spread at most 1.0012.
TEST(VoidFraction, SpreadKeepsBeadLargerThanCellsInItsCells)
{
    const double q = 6 / 4.17;
    const CellErrors divided = worstOverOffsets(subPoints(VoidFractionModel::divided), 1 / q);
    EXPECT_GT(divided.maxFill, 1.5);
    const CellErrors spread = worstOverOffsets(subPoints(VoidFractionModel::spread, q), 1 / q);
    EXPECT_LT(spread.maxFill, 1.01);
    EXPECT_LT(spread.misplaced, divided.misplaced / 4);  // measured 0.133 against 0.606
}

// A refined mesh (snappyHexMesh): the centre's cell of size dx next to
// cells of dx/2. Up to R = 4 dx the spacing is dx/4, two layers per halved
// cell: measured at most 1.084 of their volume (the cut cubes' points moved
// inside the sphere crowd some cells). Tolerance 1.1. Beyond R = 4 dx a
// halved cell holds one layer and reaches 1.37, or 8 when the centre sits
// on a half-cell offset (points on faces): documented, not supported.
TEST(VoidFraction, SpreadKeepsHalvedNeighbourCellsNearlyFull)
{
    const std::array<double, 3> offsets[] = {
        {0.0, 0.0, 0.0}, {0.5, 0.5, 0.5}, {0.1, 0.2, 0.3}, {0.93, 0.41, 0.07}, {0.99, 0.01, 0.5}};
    for (const double q : {2.5, 3.0, 4.0}) {
        double maxFill = 0;
        for (const auto& offset : offsets) {
            for (const auto& cell : cellFill(subPoints(VoidFractionModel::spread, q), 0.5 / q, offset)) {
                maxFill = std::max(maxFill, cell.second);
            }
        }
        EXPECT_LT(maxFill, 1.1) << "R/dx " << q;
    }
    // R = 5 dx, off the half-cell planes: one layer per halved cell, 1.24
    // and 1.34 measured; an odd 3 spacings per cell gave 2.4
    for (const auto& offset : {std::array<double, 3>{0.1, 0.2, 0.3}, std::array<double, 3>{0.93, 0.41, 0.07}}) {
        double maxFill = 0;
        for (const auto& cell : cellFill(subPoints(VoidFractionModel::spread, 5.0), 0.1, offset)) {
            maxFill = std::max(maxFill, cell.second);
        }
        EXPECT_LT(maxFill, 1.4);
    }
}
