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
//            one cell, so larger particles need the spreading model.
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

enum class VoidFractionModel { centre, divided };

//- Model by name ("centre", "divided"); throws std::invalid_argument
//  listing the valid names otherwise
VoidFractionModel voidFractionModelFromName(const std::string& name);

//- The points of a model, for a unit sphere
const std::vector<SubPoint>& subPoints(VoidFractionModel model);

}  // namespace bedflow::coupling
