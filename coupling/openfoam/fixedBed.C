#include "noRestrict.H"   // first: see the header
#include "fixedBed.H"
#include "cellWalk.H"

#include "bedflow/coupling/drag/DragLaw.hpp"
#include "bedflow/coupling/voidFraction/SubPoints.hpp"

#include "IFstream.H"
#include "mathematicalConstants.H"
#include "fvcGrad.H"
#include "OStringStream.H"
#include "Map.H"

#include <fstream>
#include <sstream>

namespace
{
//- Per bead: its radius over the size of the cell holding its centre, the
//  same on every rank (reduced over them), since it sets the kernel points
//  each rank locates (the sets must agree). A bead whose centre lies
//  outside the mesh (a periodic image straddling a side) takes the size of
//  the cell nearest to its centre over all ranks. The kernel radius is the
//  bead's, or L if larger. localBb: this rank's points' box.
Foam::scalarList spreadRadiusOverCell
(
    const Foam::fvMesh& mesh,
    const Foam::UList<Foam::point>& centres,
    const Foam::UList<Foam::scalar>& diameters,
    const Foam::scalar L,
    const Foam::boundBox& localBb
)
{
    using namespace Foam;
    const scalarField& V = mesh.V();
    // a centre outside this rank's box is in none of its cells: the octree
    // (whose search for a point outside its box still ends in a leaf and
    // tests every cell there) is not asked
    scalarList cellSize(centres.size(), 0.0);
    scalarList nHolding(centres.size(), 0.0);
    forAll(centres, i)
    {
        const label celli =
            localBb.contains(centres[i])
          ? mesh.findCell(centres[i], polyMesh::CELL_TETS) : -1;
        if (celli >= 0)
        {
            cellSize[i] = Foam::cbrt(V[celli]);
            nHolding[i] = 1;
        }
    }
    // a centre on a face between ranks may be held twice: the mean
    Pstream::listCombineGather(cellSize, plusEqOp<scalar>());
    Pstream::listCombineScatter(cellSize);
    Pstream::listCombineGather(nHolding, plusEqOp<scalar>());
    Pstream::listCombineScatter(nHolding);

    // a centre in no rank's cells (a periodic image) takes the size of the
    // cell nearest to it over all ranks (the smallest on a tie), as in serial
    scalarList nearestSize(centres.size(), GREAT);
    scalarList nearestDistance(centres.size(), GREAT);
    scalarList localDistance(centres.size(), GREAT);
    if (mesh.nCells())
    {
        forAll(centres, i)
        {
            if (nHolding[i] == 0)
            {
                const label nearest = mesh.findNearestCell(centres[i]);
                nearestSize[i] = Foam::cbrt(V[nearest]);
                localDistance[i] = mag(mesh.C()[nearest] - centres[i]);
            }
        }
    }
    nearestDistance = localDistance;
    Pstream::listCombineGather(nearestDistance, minEqOp<scalar>());
    Pstream::listCombineScatter(nearestDistance);
    forAll(centres, i)
    {
        if (localDistance[i] > nearestDistance[i])
        {
            nearestSize[i] = GREAT;   // another rank has a nearer cell
        }
    }
    Pstream::listCombineGather(nearestSize, minEqOp<scalar>());
    Pstream::listCombineScatter(nearestSize);

    scalarList radiusOverCell(centres.size());
    forAll(centres, i)
    {
        const scalar dx = nHolding[i] > 0 ? cellSize[i]/nHolding[i] : nearestSize[i];
        radiusOverCell[i] = max(0.5*diameters[i], L)/dx;
    }
    return radiusOverCell;
}
}


Foam::bedflow::fixedBed::fixedBed
(
    const fvMesh& mesh,
    const couplingProperties& props
)
:
    mesh_(mesh),
    props_(props),
    drag_(::bedflow::coupling::DragLawRegistry::builtIn().create(props.dragLaw)),
    nParticles_(0),
    nOutside_(0),
    volumeInMesh_(0)
{
    // on every rank together: a rank whose box holds no bead never searches
    prepareCellSearch(mesh);

    const fileName& file = props.fixedBedFile;
    std::ifstream in(file.c_str());
    if (!in)
    {
        FatalErrorInFunction
            << "Cannot open the fixed-bed file " << file
            << " (fixedBed/file in " << props.name() << ")" << exit(FatalError);
    }

    DynamicList<point> centres;
    DynamicList<scalar> diameters;
    std::string line;
    label lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (lineNo == 1 || line.empty() || line[0] == '#')
        {
            continue;  // header (x,y,z,d)
        }
        for (char& c : line) { if (c == ',') c = ' '; }
        std::istringstream is(line);
        double x, y, z, d;
        std::string extra;
        if (!(is >> x >> y >> z >> d) || (is >> extra) || !(d > 0))
        {
            FatalErrorInFunction
                << file << " line " << lineNo << ": expected four numbers"
                << " x,y,z,d [m] with d > 0, got '" << line.c_str() << "'"
                << exit(FatalError);
        }
        centres.append(point(x, y, z));
        diameters.append(d);
    }

    // this rank's part of the mesh lies in its points' box
    const boundBox localBb(mesh.points(), false);
    const auto model =
        ::bedflow::coupling::voidFractionModelFromName(props.fixedBedVoidFraction);
    const scalarList radiusOverCell
    (
        model == ::bedflow::coupling::VoidFractionModel::spread
      ? spreadRadiusOverCell
        (
            mesh, centres, diameters, props.fixedBedSmoothingLength, localBb
        )
      : scalarList(centres.size(), 0.0)
    );

    // per local cell: the particles with points in it and their shares
    List<DynamicList<label>> cellParticles(mesh.nCells());
    List<DynamicList<scalar>> cellShares(mesh.nCells());
    label nLocated = 0;
    const vectorField nHat(faceUnitNormals(mesh));
    scalarList placed(centres.size(), 0.0);  // per particle: share located on this rank
    Map<scalar> beadShares;  // one bead's: its share in each local cell
    forAll(centres, particlei)
    {
        const point& c = centres[particlei];
        // the kernel: the bead, or a sphere of radius smoothingLength
        const scalar r = max(0.5*diameters[particlei], props.fixedBedSmoothingLength);
        // every kernel point lies within r of the centre: a kernel clear of
        // this rank's box has none here (with thousands of points per bead,
        // each one a failed octree search, that was most of the set-up time
        // of a large bed on several ranks)
        if (!localBb.overlaps(c, sqr(r*(1 + 1e-6) + ROOTVSMALL)))
        {
            continue;
        }
        // consecutive kernel points are neighbours: each starts the walk
        // to the next
        label hint = -1;
        for
        (
            const auto& sp
          : ::bedflow::coupling::subPoints(model, radiusOverCell[particlei])
        )
        {
            const point pt
            (
                c.x() + r*sp.offset[0], c.y() + r*sp.offset[1], c.z() + r*sp.offset[2]
            );
            const label celli =
                localBb.contains(pt) ? findCellFrom(mesh, nHat, pt, hint) : -1;
            if (celli >= 0)
            {
                hint = celli;
                beadShares(celli, 0.0) += sp.share;
                placed[particlei] += sp.share;
            }
        }
        // one share per cell the bead reaches: the spread kernel has
        // thousands of points per bead (a 12 mm kernel over 3.5 mm cells:
        // about 7,000), kept one by one they took about 12 bytes a point,
        // over 20 GB for case 1's 264,000 beads
        forAllConstIters(beadShares, iter)
        {
            cellParticles[iter.key()].append(particlei);
            cellShares[iter.key()].append(iter.val());
        }
        beadShares.clear();
        if (placed[particlei] > 0) ++nLocated;
    }
    diameters_.transfer(diameters);
    nParticles_ = diameters_.size();

    // A particle's shares must be found exactly once over all ranks
    Pstream::listCombineGather(placed, plusEqOp<scalar>());
    Pstream::listCombineScatter(placed);
    // A smoothing kernel reaching beyond a wall gives its points there to
    // the others, so that each bead's volume and drag are conserved (beads
    // left out of the mesh as a whole stay out). Without smoothing the
    // shares stay as they are: a bead cut by the mesh's side is a periodic
    // image's part (tutorials/validation/ergun writes them).
    if (props.fixedBedSmoothingLength > 0)
    {
        forAll(cellParticles, celli)
        {
            forAll(cellParticles[celli], k)
            {
                cellShares[celli][k] /= placed[cellParticles[celli][k]];
            }
        }
        forAll(placed, i)
        {
            if (placed[i] > 0) placed[i] = 1;
        }
    }
    scalar lostVolume = 0;
    forAll(placed, i)
    {
        if (placed[i] < 1 - 1e-9)
        {
            ++nOutside_;
            lostVolume += (1 - placed[i])*pow3(diameters_[i]);
        }
    }

    // The drag law depends on a bead only through its diameter: per cell,
    // one volume per distinct diameter (a bed holds a few sizes, a cell
    // tens of beads' shares), so that each CFD step evaluates the law a few
    // times per cell instead of once per share
    cellDiameters_.setSize(mesh.nCells());
    cellVolumes_.setSize(mesh.nCells());
    forAll(cellParticles, celli)
    {
        DynamicList<scalar> ds, vs;
        forAll(cellParticles[celli], k)
        {
            const scalar d = diameters_[cellParticles[celli][k]];
            const scalar v = cellShares[celli][k]*constant::mathematical::pi/6*pow3(d);
            const label j = ds.find(d);
            if (j < 0)
            {
                ds.append(d);
                vs.append(v);
            }
            else
            {
                vs[j] += v;
            }
        }
        cellDiameters_[celli].transfer(ds);
        cellVolumes_[celli].transfer(vs);
    }

    // the bed's solid fraction and its volume inside the mesh, as the void
    // fraction counts them; the bed never moves, so once
    alphaBed_.setSize(mesh.nCells());
    const scalarField& V = mesh.V();
    forAll(alphaBed_, celli)
    {
        alphaBed_[celli] = sum(cellVolumes_[celli])/V[celli];
    }
    volumeInMesh_ = gSum(alphaBed_*V);

    Info<< "fixedBed: " << nParticles_ << " particles from " << file
        << ", void-fraction model " << props.fixedBedVoidFraction
        << ", smoothingLength " << props.fixedBedSmoothingLength << " m"
        << ", drag law " << props.dragLaw << nl;
    if (nOutside_)
    {
        // Expected for periodic images of beads that straddle a side
        Info<< "fixedBed: " << nOutside_ << " particles lie partly or wholly"
            << " outside the mesh; their outside volume ("
            << constant::mathematical::pi/6*lostVolume << " m3) is not counted"
            << nl;
    }
}


Foam::bedflow::fixedBed::~fixedBed() = default;


Foam::tmp<Foam::volScalarField::Internal>
Foam::bedflow::fixedBed::solidFraction() const
{
    tmp<volScalarField::Internal> talphap
    (
        new volScalarField::Internal
        (
            IOobject("alphaBed", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimless, Zero)
        )
    );
    talphap.ref().field() = alphaBed_;
    return talphap;
}


void Foam::bedflow::fixedBed::updateDragCoefficient
(
    const volScalarField& alphaf,
    const volVectorField& U,
    const volScalarField& nu,
    volScalarField& Kd
) const
{
    const scalarField& V = mesh_.V();
    scalarField& K = Kd.primitiveFieldRef();
    forAll(K, celli)
    {
        scalar sum = 0;
        forAll(cellDiameters_[celli], j)
        {
            const ::bedflow::coupling::DragInput in
            {
                alphaf[celli], mag(U[celli]), cellDiameters_[celli][j],
                props_.rhoGas, nu[celli]*props_.rhoGas
            };
            // alpha_f beta V_p (the beads' volume of this diameter in the
            // cell); over alpha_f in the gradP form
            sum += cellVolumes_[celli][j]*drag_->beta(in);
        }
        K[celli] = (props_.gradPForm() ? 1 : alphaf[celli])*sum/(V[celli]*props_.rhoGas);
    }
    Kd.correctBoundaryConditions();
}


void Foam::bedflow::fixedBed::reportForces
(
    const volVectorField& U,
    const volScalarField& alphaf,
    const volScalarField& Kd,
    const volScalarField& p,
    const vector& g
) const
{
    const scalarField& V = mesh_.V();
    // the pressure-gradient force (alphaGradP) or buoyancy (gradP form)
    const bool gradPForm = props_.gradPForm();
    const tmp<volVectorField> tgradp
    (
        gradPForm ? tmp<volVectorField>() : fvc::grad(p)
    );
    vector drag(Zero), gradpForce(Zero);
    forAll(V, celli)
    {
        drag += props_.rhoGas*Kd[celli]*U[celli]*V[celli];
        // the bed's own volume (1 - alpha_f also holds moving particles)
        gradpForce -= props_.rhoGas*alphaBed_[celli]
            *(gradPForm ? g : tgradp()[celli])*V[celli];
    }
    reduce(drag, sumOp<vector>());
    reduce(gradpForce, sumOp<vector>());
    Info<< "fixedBed: force of the gas on the bed [N]: drag " << drag
        << (gradPForm ? " buoyancy " : " pressure-gradient ") << gradpForce
        << " total " << drag + gradpForce << endl;
    if (props_.fixedBedDensity > 0 && mag(g) > 0)
    {
        // the gas force includes buoyancy, so it is compared with the
        // beads' full weight (their volume inside the mesh, computed once)
        const scalar weight = props_.fixedBedDensity*volumeInMesh_*mag(g);
        const scalar lift = ((drag + gradpForce) & (-g/mag(g)))/weight;
        Info<< "fixedBed: gas force (buoyancy included) / weight of the bed = " << lift
            << (lift > 1 ? " (> 1: an unrestrained bed would lift; it is"
                           " held as restrained)" : "") << endl;
        if (lift > 1)
        {
            OStringStream msg;
            msg << "the gas force on the fixed bed is " << lift
                << " times its weight at time " << mesh_.time().timeName()
                << ": an unrestrained bed would lift (the bed is held as"
                << " restrained)";
            props_.advise("bedLift", msg.str());
        }
    }
}
