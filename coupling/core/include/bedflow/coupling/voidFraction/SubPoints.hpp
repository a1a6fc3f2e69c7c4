// bedflow coupling core: how a particle's volume is split between cells.
//
// A void-fraction model maps each particle to points, each carrying a share
// of the particle's volume; the caller locates every point in the mesh and
// adds the share to that cell's solid volume:
//   centre   one point at the centre carrying the whole volume. Exact only
//            while particles are much smaller than cells (d_p/dx < ~0.3);
//   divided  points inside the sphere carrying equal shares (the sphere cut
//            into equal-volume pieces, each represented by its centroid-like
//            point). Smooth for d_p/dx up to about 1; a point still sits in
//            one cell, so larger particles need the spreading model;
//   spread   for particles as large as cells or larger: the sphere cut by
//            a cubic lattice of spacing h = dx/4 (dx the size of the cell
//            holding the centre), one point per lattice cube at the cube's
//            centre carrying the volume the cube and the sphere share
//            (centres outside the sphere are moved just inside, so that
//            points stay in the mesh). h divides dx exactly, so a cubic
//            cell inside the particle holds exactly 4^3 points and gets
//            exactly its volume wherever the centre lies (a spacing that
//            does not divide dx aliases: a cell could hold 5^3 points, 1.7
//            times its volume). A cubic cell gets at most its volume
//            (+0.5 %); cells cut by the surface are right to the lattice
//            resolution, about h/2 times the cut area (measured up to 17 %
//            of a cell). For d_p <= dx it falls back to the divided set
//            (fit there). Cap: at most 16 spacings per radius, about
//            20 000 points (184 at R/dx = 0.75, 1 136 at 1.44, 8 504 at 3).
//            Up to R = 4 dx the spacing is dx/4; up to 8 dx, dx/2; up
//            to 16 dx, dx (powers of two, so that the halved cells of a
//            refined mesh next to the centre cell still hold whole layers
//            down to the spacing); beyond R = 16 dx, R/16, which no longer
//            divides dx. Halved cells next to the centre cell get at most
//            1.08 of their volume up to R = 4 dx (two layers each); beyond,
//            one layer, up to 1.37, and 8 when the centre sits on a
//            half-cell plane (points on faces): on refined meshes keep R
//            below 4 times the smallest cell the kernel reaches.
//
// Offsets are in units of the particle radius; shares sum to 1 exactly.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace bedflow::coupling {

struct SubPoint {
    std::array<double, 3> offset;  //!< position relative to the centre / radius [-]
    double share;                  //!< fraction of the particle volume [-]
};

enum class VoidFractionModel { centre, divided, spread };

//- Model by name ("centre", "divided", "spread"); throws
//  std::invalid_argument listing the valid names otherwise
VoidFractionModel voidFractionModelFromName(const std::string& name);

//- The points of a model, for a unit sphere. radiusOverCell is R/dx, the
//  particle (kernel) radius over the size of the cell holding its centre;
//  only spread uses it. Spread sets are cached per lattice spacing, so a bed
//  of one bead size in a uniform mesh builds its set once; past 64 cached
//  spacings (graded meshes) a set is built per call and the reference is
//  valid until the next call. Not thread-safe (one thread per rank).
const std::vector<SubPoint>& subPoints(VoidFractionModel model, double radiusOverCell);

//- The points of centre or divided (spread needs the cell size: throws
//  std::invalid_argument)
const std::vector<SubPoint>& subPoints(VoidFractionModel model);

}  // namespace bedflow::coupling
