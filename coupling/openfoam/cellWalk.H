/*---------------------------------------------------------------------------*\
  bedflow: the cell holding a point, found by walking from a nearby cell
\*---------------------------------------------------------------------------*/
#ifndef bedflow_cellWalk_H
#define bedflow_cellWalk_H

#include "polyMesh.H"

namespace Foam
{
namespace bedflow
{

//- Sf/|Sf| of every face of a static mesh, computed once for findCellFrom
//  (the walk tests each face of a cell: without it every test takes a
//  square root)
inline vectorField faceUnitNormals(const polyMesh& mesh)
{
    // a degenerate face (zero area) gets a zero normal: never an exit
    return mesh.faceAreas()/max(mag(mesh.faceAreas()), VSMALL);
}


//- Build what polyMesh::findCell with CELL_TETS builds on first use, the
//  face decomposition with parallel transfers among them: call it on every
//  rank together, before a search that some ranks may never make (a rank
//  that holds no particle, or whose box holds no bead)
inline void prepareCellSearch(const polyMesh& mesh)
{
    (void)mesh.tetBasePtIs();
    (void)mesh.cellTree();
}


//- The cell holding pt, -1 if none on this rank. From the hint cell (a
//  particle's last cell, or the cell of its previous kernel point), a walk:
//  in each cell the face whose plane pt lies furthest beyond leads to the
//  next; inside every face plane (polyMesh::FACE_PLANES' test, exact for
//  convex cells) ends it. A point two or three cells from its hint is found
//  in as many steps. A walk that meets a boundary face (a wall, or another
//  rank's part) or does not settle, or no hint, hands over to the octree
//  (polyMesh::findCell with CELL_TETS). nHat: faceUnitNormals(mesh).
inline label findCellFrom
(
    const polyMesh& mesh,
    const vectorField& nHat,
    const point& pt,
    label hint
)
{
    const labelUList& owner = mesh.faceOwner();
    const labelUList& neighbour = mesh.faceNeighbour();
    const vectorField& Cf = mesh.faceCentres();
    const cellList& cells = mesh.cells();
    constexpr label maxSteps = 16;
    label celli = hint;
    for (label step = 0; celli >= 0 && step < maxSteps; ++step)
    {
        scalar beyond = 0;
        label exitFace = -1;
        for (const label facei : cells[celli])
        {
            const scalar d = nHat[facei] & (pt - Cf[facei]);
            const scalar outward = owner[facei] == celli ? d : -d;
            if (outward > beyond)
            {
                beyond = outward;
                exitFace = facei;
            }
        }
        if (exitFace < 0)
        {
            return celli;
        }
        if (!mesh.isInternalFace(exitFace))
        {
            break;
        }
        celli = owner[exitFace] == celli ? neighbour[exitFace] : owner[exitFace];
    }
    return mesh.findCell(pt, polyMesh::CELL_TETS);
}

} // End namespace bedflow
} // End namespace Foam

#endif
