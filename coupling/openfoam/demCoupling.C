#include "noRestrict.H"   // first: see the header
#include "demCoupling.H"
#include "IFstream.H"
#include "OFstream.H"
#include "cellWalk.H"

#include "DemSession.hpp"
#include "bedflow/coupling/drag/DragLaw.hpp"
#include "bedflow/coupling/exchange/ParticleExchange.hpp"
#include "bedflow/coupling/voidFraction/SubPoints.hpp"

#include "fvcGrad.H"
#include "OStringStream.H"
#include "uniformDimensionedFields.H"
#include "mathematicalConstants.H"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace
{
double now()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}

}


Foam::bedflow::demCoupling::demCoupling
(
    const fvMesh& mesh,
    const couplingProperties& props
)
:
    mesh_(mesh),
    props_(props),
    ownsMpi_(false),
    drag_(::bedflow::coupling::DragLawRegistry::builtIn().create(props.dragLaw)),
    voidFractionModel_
    (
        ::bedflow::coupling::voidFractionModelFromName(props.voidFraction)
    ),
    nDemSteps_(0),
    restarted_(false),
    minResponseTime_(VGREAT),
    advised_(false),
    faceNormals_(faceUnitNormals(mesh))
{
    // Without -parallel OpenFOAM leaves MPI alone: LIGGGHTS needs it
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        MPI_Init(nullptr, nullptr);
        ownsMpi_ = true;
    }

    const fileName caseDir = mesh.time().globalPath();
    const fileName logDir = mesh.time().path();

    // A run that starts from a written time resumes the DEM from the restart
    // file written with it
    fileName script = caseDir/props.demInputScript;
    std::vector<std::pair<std::string, std::string>> variables;
    if (mesh.time().timeIndex() > 0 || mesh.time().value() > 0)
    {
        const fileName restart = restartFile(mesh.time().timeName());
        if (props.demRestartScript.empty())
        {
            FatalIOErrorInFunction(props)
                << "The run starts from time " << mesh.time().timeName()
                << ": liggghts/restartScript in " << props.name().c_str()
                << " must name the DEM script that reads the restart file"
                << exit(FatalIOError);
        }
        if (!isFile(restart))
        {
            FatalErrorInFunction
                << "The run starts from time " << mesh.time().timeName()
                << " but the DEM restart file " << restart << " of that time"
                << " does not exist: start from a time written by a coupled"
                << " run" << exit(FatalError);
        }
        script = caseDir/props.demRestartScript;
        variables.emplace_back("restartFile", restart);
        // the DEM's output fixes keep their earlier rows
        variables.emplace_back("bedflowResume", "1");
        Info<< "demCoupling: resuming the DEM from " << restart << nl;
    }
    try
    {
        dem_.reset
        (
            new ::bedflow::coupling::DemSession
            (
                MPI_COMM_WORLD,
                script,
                logDir/"log.liggghts",
                logDir/"screen.liggghts",
                props.demGroup,
                variables,
                variables.empty() ? -1.0 : mesh.time().value()
            )
        );
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(props)
            << e.what() << " (liggghts/inputScript in " << props.name().c_str()
            << ")" << exit(FatalIOError);
    }
    restarted_ = !variables.empty();  // the DEM's clock was set to the CFD time

    // The CFD step must hold a whole number of DEM steps
    const scalar dtCfd = mesh.time().deltaTValue();
    const scalar dtDem = dem_->timeStep();
    const scalar ratio = dtCfd/dtDem;
    nDemSteps_ = label(std::round(ratio));
    if (nDemSteps_ < 1 || mag(ratio - nDemSteps_) > 1e-6*ratio)
    {
        FatalErrorInFunction
            << "The CFD time step " << dtCfd << " s (deltaT in system/controlDict)"
            << " is not a multiple of the DEM time step " << dtDem
            << " s (timestep in " << props.demInputScript << "): their ratio is "
            << ratio << ". Choose deltaT = N x " << dtDem << exit(FatalError);
    }
    dtDem_ = dtDem;
    plannedSteps_ = nDemSteps_;
    const scalar t0 = mesh.time().value();
    stepCount_ = std::llround(t0/dtDem);
    if (mag(stepCount_*dtDem - t0) > 1e-6*dtDem)
    {
        FatalErrorInFunction
            << "The run starts at time " << t0 << " s, which is not a whole"
            << " number of DEM steps of " << dtDem << " s" << exit(FatalError);
    }
    adjustTimeStep_ =
        mesh.time().controlDict().getOrDefault<bool>("adjustTimeStep", false);
    if (adjustTimeStep_)
    {
        const dictionary& cd = mesh.time().controlDict();
        const word control = cd.get<word>("writeControl");
        if (control == "runTime" || control == "adjustableRunTime")
        {
            const scalar interval = cd.get<scalar>("writeInterval");
            const scalar k = interval/dtDem;
            if (mag(k - std::round(k)) > 1e-6*k)
            {
                FatalIOErrorInFunction(cd)
                    << "with adjustTimeStep yes and particles liggghts the"
                    << " writeInterval " << interval << " s must be a whole"
                    << " number of DEM steps of " << dtDem << " s (the CFD"
                    << " steps land on the write times): their ratio is " << k
                    << exit(FatalIOError);
            }
        }
        if (restarted_)
        {
            const fileName planned =
                plannedStepsFile(restartFile(mesh.time().timeName()));
            if (isFile(planned))
            {
                IFstream is(planned);
                label n = 0;
                is >> n;
                if (n >= 1)
                {
                    plannedSteps_ = n;
                }
            }
        }
    }

    // on every rank together, not later on whichever rank first holds a
    // particle
    prepareCellSearch(mesh);
    (void)mesh.cells();

    // Each rank's CFD box, shared once
    const boundBox bb(mesh.points(), false);
    ::bedflow::coupling::Box box
    {
        {bb.min().x(), bb.min().y(), bb.min().z()},
        {bb.max().x(), bb.max().y(), bb.max().z()}
    };
    if (mesh.nCells() == 0)
    {
        box = {{1, 1, 1}, {0, 0, 0}};   // empty: touches nothing
    }
    exchange_.reset(new ::bedflow::coupling::ParticleExchange(MPI_COMM_WORLD, box));

    Info<< "demCoupling: LIGGGHTS from " << props.demInputScript << ", "
        << dem_->totalParticles() << " particles (coupled group "
        << props.demGroup << "), DEM step " << dtDem
        << " s, " << nDemSteps_ << " DEM steps per CFD step"
        << (adjustTimeStep_ ? " (adjustTimeStep: from the Courant number)" : "")
        << ", drag law "
        << props.dragLaw << ", void fraction " << props.voidFraction << nl << endl;
}


Foam::bedflow::demCoupling::~demCoupling()
{
    dem_.reset();
    exchange_.reset();
    if (ownsMpi_)
    {
        MPI_Finalize();
    }
}


Foam::fileName Foam::bedflow::demCoupling::restartFile(const word& timeName) const
{
    return mesh_.time().globalPath()/"restart"/("liggghts." + timeName);
}


void Foam::bedflow::demCoupling::checkBedNotCoupled() const
{
    const auto [n, group] = dem_->coupledFrozen();
    if (n > 0)
    {
        FatalIOErrorInFunction(props_)
            << "the coupled DEM group '" << props_.demGroup << "' holds " << label(n)
            << " particles of the frozen bed (fix bedflow/frozen, group '"
            << group.c_str() << "'), and the gas has the bed as fixedBed too:"
            << " the bed would be counted twice (its volume and drag from"
            << " both). Couple only the moving particles: liggghts { group"
            << " fines; } in " << props_.name().c_str() << exit(FatalIOError);
    }
}


void Foam::bedflow::demCoupling::write() const
{
    if (mesh_.time().writeTime())
    {
        const fileName file = restartFile(mesh_.time().timeName());
        if (Pstream::master())
        {
            mkDir(file.path());
        }
        if (dem_->totalParticles() == 0)
        {
            // LIGGGHTS 3.8 cannot write a restart without atoms
            Warning
                << "demCoupling: no particles left at time "
                << mesh_.time().timeName() << ": no DEM restart written"
                << endl;
            return;
        }
        if (adjustTimeStep_ && Pstream::master())
        {
            OFstream os(plannedStepsFile(file));
            os << plannedSteps_ << nl;
        }
        dem_->writeRestart(file);
    }
}


Foam::fileName Foam::bedflow::demCoupling::plannedStepsFile(const fileName& restart)
{
    return restart + ".steps";
}


void Foam::bedflow::demCoupling::setDeltaT
(
    Time& runTime,
    scalar CoNum,
    scalar maxCo,
    scalar maxDeltaT
)
{
    if (!adjustTimeStep_)
    {
        return;
    }
    // Courant number per DEM step of the step just taken (Co grows linearly
    // with the step); CoNum is the maximum over all ranks
    const scalar coPerStep = CoNum/max(nDemSteps_, label(1));
    label n = plannedSteps_;
    if (coPerStep*n > maxCo)
    {
        n = label(maxCo/coPerStep);
    }
    else if (coPerStep*(n + 1) <= maxCo/1.05)
    {
        ++n;
    }
    label limit = label(maxDeltaT/dtDem_*(1 + 1e-9));
    const scalar tau = returnReduce(minResponseTime_, minOp<scalar>());
    if (tau < VGREAT)
    {
        limit = min(limit, label(0.1*tau/dtDem_*(1 + 1e-9)));
    }
    plannedSteps_ = max(label(1), min(n, limit));

    // Land on the next write time and on the end time. OpenFOAM writes (and
    // stops) at the step that ends no more than half a step before them: a
    // remainder of up to 1.5 steps is split into two, the first ending more
    // than half of itself before the target, the second landing on it.
    label take = plannedSteps_;
    const auto land = [&take](long long toTarget)
    {
        if (toTarget >= 1 && toTarget <= take)
        {
            take = label(toTarget);
        }
        else if (toTarget > take && 2*toTarget <= 3*static_cast<long long>(take))
        {
            take = label((2*toTarget - 1)/3);
        }
    };
    const word control = runTime.controlDict().get<word>("writeControl");
    const scalar t = stepCount_*dtDem_;
    if (control == "runTime" || control == "adjustableRunTime")
    {
        const scalar interval = runTime.controlDict().get<scalar>("writeInterval");
        const long long perWrite = std::llround(interval/dtDem_);
        const long long start = std::llround(runTime.startTime().value()/dtDem_);
        land(perWrite - (stepCount_ - start) % perWrite);
    }
    land(std::llround(runTime.endTime().value()/dtDem_) - stepCount_);
    nDemSteps_ = take;
    runTime.setDeltaT(take*dtDem_, false);
    Info<< "deltaT = " << runTime.deltaTValue() << " (" << take << " DEM steps; planned "
        << plannedSteps_ << ", Courant number " << CoNum << " at t = " << t << ")" << endl;
}


void Foam::bedflow::demCoupling::alignTime(Time& runTime)
{
    stepCount_ += nDemSteps_;
    runTime.setTime(stepCount_*dtDem_, runTime.timeIndex());
}


void Foam::bedflow::demCoupling::evolve()
{
    const double t0 = now();
    dem_->run(nDemSteps_);
    const double t1 = now();
    receive();
    demSeconds_ += t1 - t0;
    couplingSeconds_ += now() - t1;
    ++couplingSteps_;
}


void Foam::bedflow::demCoupling::reportTiming() const
{
    const label n = max(couplingSteps_, label(1));
    Info<< "demCoupling timing: " << couplingSteps_ << " coupling steps, DEM "
        << demSeconds_ << " s, coupling (exchange, location, void fraction,"
        << " drag, forces) " << couplingSeconds_ << " s = "
        << 1e3*couplingSeconds_/n << " ms per step (rank 0)" << endl;
}


void Foam::bedflow::demCoupling::kernelRadiusOverCell()
{
    const labelList& centres = centres_;
    radiusOverCell_.assign(received_.size(), 0.0);
    if (voidFractionModel_ != ::bedflow::coupling::VoidFractionModel::spread)
    {
        return;
    }

    const scalarField& V = mesh_.V();
    std::vector<double> dx(received_.size(), 0.0);
    bool anyElsewhere = false;
    forAll(centres, k)
    {
        if (centres[k] >= 0)
        {
            dx[k] = Foam::cbrt(V[centres[k]]);
        }
        else
        {
            anyElsewhere = true;
        }
    }
    // A kernel must be one point set on every rank that holds part of it:
    // a particle whose centre is on another rank takes the size of the cell
    // there (the mean, should two ranks hold the centre on their common
    // face). Most steps every centre is local: one reduction tells, and the
    // two exchanges are skipped
    if (returnReduce(anyElsewhere, orOp<bool>()))
    {
        std::vector<double> held(2*received_.size());
        forAll(centres, k)
        {
            held[2*k] = dx[k];
            held[2*k + 1] = centres[k] >= 0;
        }
        const std::vector<double> sum = exchange_->gather(held, 2);
        std::vector<double> mean(sum.size()/2, 0.0);
        for (std::size_t i = 0; i < mean.size(); ++i)
        {
            if (sum[2*i + 1] > 0)
            {
                mean[i] = sum[2*i]/sum[2*i + 1];
            }
        }
        dx = exchange_->scatter(mean, 1);
    }

    // A centre in no cell (beyond a wall) leaves 0: the divided set
    const scalar L = props_.smoothingLength;
    forAll(centres, k)
    {
        if (dx[k] > 0)
        {
            radiusOverCell_[k] = max(received_[k].radius, L)/dx[k];
        }
    }
}


void Foam::bedflow::demCoupling::locateCentres()
{
    // Most steps the particles arrive in the last step's order: the tags
    // are compared in place, and a table by tag is built only on a step
    // where the order changed (a DEM re-sort, particles crossing ranks)
    labelList& centres = centres_;
    centres.setSize(label(received_.size()));
    Map<label> cellByTag;
    bool tableBuilt = false;
    forAll(centres, k)
    {
        const auto& q = received_[k];
        label hint = -1;
        if (k < lastCell_.size() && lastTag_[k] == q.tag)
        {
            hint = lastCell_[k];
        }
        else
        {
            if (!tableBuilt)
            {
                cellByTag.resize(2*lastCell_.size() + 1);
                forAll(lastCell_, i)
                {
                    if (lastCell_[i] >= 0)
                    {
                        cellByTag.set(label(lastTag_[i]), lastCell_[i]);
                    }
                }
                tableBuilt = true;
            }
            hint = cellByTag.lookup(label(q.tag), -1);
        }
        // A particle new here: its neighbour in the DEM's order (inserted
        // with it, or sorted next to it by position) is usually a few cells
        // away; a walk that does not reach it goes to the octree
        if (hint < 0 && k > 0)
        {
            hint = centres[k - 1];
        }
        centres[k] = findCellFrom
        (
            mesh_,
            faceNormals_,
            point(q.position[0], q.position[1], q.position[2]),
            hint
        );
    }
    lastTag_.resize(received_.size());
    forAll(centres, k)
    {
        lastTag_[k] = received_[k].tag;
    }
    lastCell_ = centres;
}


void Foam::bedflow::demCoupling::receive()
{
    const scalar L = props_.smoothingLength;
    dem_->localParticles(local_);
    exchange_->toCfd(local_, L, received_);

    const label nOutside = returnReduce(label(exchange_->outside().size()), sumOp<label>());
    if (nOutside)
    {
        Warning
            << "demCoupling: " << nOutside << " particles at time "
            << mesh_.time().timeName() << " lie outside the mesh; they feel"
            << " no gas and give none of their volume" << endl;
    }

    locateCentres();
    kernelRadiusOverCell();
    const labelList& centres = centres_;

    kernelStart_.setSize(label(received_.size()) + 1);
    kernelCell_.clear();
    kernelWeight_.clear();
    forAll(received_, k)
    {
        kernelStart_[k] = kernelCell_.size();
        const auto& q = received_[k];
        const point c(q.position[0], q.position[1], q.position[2]);
        const label centre = centres[k];
        const scalar R = max(q.radius, L);
        // consecutive kernel points are lattice neighbours (spread): the
        // last point's cell is the best first guess for the next
        label hint = centre;
        for
        (
            const auto& sp
          : ::bedflow::coupling::subPoints(voidFractionModel_, radiusOverCell_[k])
        )
        {
            const point pt
            (
                c.x() + R*sp.offset[0], c.y() + R*sp.offset[1], c.z() + R*sp.offset[2]
            );
            const bool atCentre =
                sp.offset[0] == 0 && sp.offset[1] == 0 && sp.offset[2] == 0;
            const label celli =
                atCentre ? centre : findCellFrom(mesh_, faceNormals_, pt, hint);
            if (celli >= 0)
            {
                hint = celli;
                kernelCell_.append(celli);
                kernelWeight_.append(sp.share);
            }
        }
    }
    kernelStart_.last() = kernelCell_.size();

    // Kernel points outside the mesh (beyond a wall) give their weight to
    // the others: the weights are renormalised with their sum over all CFD
    // ranks, so that volume and drag are conserved
    std::vector<double>& partial = kernelSums_;
    partial.assign(received_.size(), 0.0);
    bool anyPartial = false;
    forAll(received_, k)
    {
        for (label j = kernelStart_[k]; j < kernelStart_[k+1]; ++j)
        {
            partial[k] += kernelWeight_[j];
        }
        anyPartial = anyPartial || mag(partial[k] - 1) > 1e-12;
    }
    // Most steps every kernel lies whole on its ranks: one reduction tells,
    // and the two exchanges are skipped
    if (!returnReduce(anyPartial, orOp<bool>()))
    {
        lastKernelMissed_ = 0;
        return;
    }
    exchange_->gather(partial, 1, kernelSumsLocal_);
    std::vector<double>& sum = partial;
    exchange_->scatter(kernelSumsLocal_, 1, sum);
    forAll(received_, k)
    {
        for (label j = kernelStart_[k]; j < kernelStart_[k+1]; ++j)
        {
            kernelWeight_[j] /= sum[k];
        }
    }

    // A kernel with every point outside the mesh (a smoothing length larger
    // than the distance to the walls) would leave its particle without drag
    // and volume: it goes whole to the centre's cell (on the one rank that
    // holds the centre), and such particles are counted and reported
    label nMissed = 0;
    label nHere = 0;
    forAll(received_, k)
    {
        if (centres[k] >= 0)
        {
            ++nHere;
            if (!(sum[k] > 0)) ++nMissed;
        }
    }
    const label nMissedAll = returnReduce(nMissed, sumOp<label>());
    if (nMissedAll == 0)
    {
        lastKernelMissed_ = 0;
        return;
    }
    labelList start(label(received_.size()) + 1);
    DynamicList<label> cells(kernelCell_.size() + nMissed);
    DynamicList<scalar> weights(kernelCell_.size() + nMissed);
    forAll(received_, k)
    {
        start[k] = cells.size();
        if (!(sum[k] > 0))
        {
            if (centres[k] >= 0)
            {
                cells.append(centres[k]);
                weights.append(1);
            }
            continue;
        }
        for (label j = kernelStart_[k]; j < kernelStart_[k+1]; ++j)
        {
            cells.append(kernelCell_[j]);
            weights.append(kernelWeight_[j]);
        }
    }
    start.last() = cells.size();
    kernelStart_.transfer(start);
    kernelCell_.transfer(cells);
    kernelWeight_.transfer(weights);

    const label nAll = returnReduce(nHere, sumOp<label>());
    if (nMissedAll == nAll)
    {
        FatalErrorInFunction
            << "At time " << mesh_.time().timeName() << " every one of the " << nAll
            << " coupled particles has its whole smoothing kernel (radius"
            << " max(particle radius, smoothingLength " << props_.smoothingLength
            << " m)) outside the mesh: the coupling would act only through their"
            << " centres' cells. Set a smoothingLength of 1-2 cells in "
            << props_.name().c_str() << " (the last written time is the last"
            << " good state)" << exit(FatalError);
    }
    if (nMissedAll != lastKernelMissed_)
    {
        Warning
            << "demCoupling: at time " << mesh_.time().timeName() << " " << nMissedAll
            << " of " << nAll << " particles have their whole smoothing kernel"
            << " (smoothingLength " << props_.smoothingLength << " m) outside the"
            << " mesh; their volume and drag go to their centre's cell"
            << " (reported again when the number changes)" << endl;
    }
    lastKernelMissed_ = nMissedAll;
}


Foam::tmp<Foam::volScalarField::Internal>
Foam::bedflow::demCoupling::solidFraction() const
{
    tmp<volScalarField::Internal> talphap
    (
        new volScalarField::Internal
        (
            IOobject("alphaDem", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimless, Zero)
        )
    );
    const double tStart = now();
    scalarField& alphap = talphap.ref().field();
    forAll(received_, k)
    {
        const scalar vp = 4.0/3.0*constant::mathematical::pi*pow3(received_[k].radius);
        for (label j = kernelStart_[k]; j < kernelStart_[k+1]; ++j)
        {
            alphap[kernelCell_[j]] += kernelWeight_[j]*vp;
        }
    }
    alphap /= mesh_.V().field();
    couplingSeconds_ += now() - tStart;
    return talphap;
}


void Foam::bedflow::demCoupling::advise()
{
    // Once, at the first coupling step with particles (they may be injected
    // later than the start)
    if (advised_ || returnReduce(label(local_.size()), sumOp<label>()) == 0)
    {
        return;
    }
    advised_ = true;

    // Coupling interval against the fastest particle response time: the DEM
    // integrates a drag frozen over the CFD step, which is only stable and
    // accurate while the step is short against m_p/C_p
    const scalar tau = returnReduce(minResponseTime_, minOp<scalar>());
    const scalar dt = mesh_.time().deltaTValue();
    const scalar ratio = tau < VGREAT ? dt/tau : 0;

    // Particle size against cell size where the particles are
    scalar ratioMax = 0;
    const scalarField& V = mesh_.V();
    forAll(received_, k)
    {
        const label first = kernelStart_[k];
        if (first < kernelStart_[k+1])
        {
            const scalar dx = Foam::cbrt(V[kernelCell_[first]]);
            ratioMax = max(ratioMax, 2*received_[k].radius/dx);
        }
    }
    reduce(ratioMax, maxOp<scalar>());
    const scalar kernelOverCell =
        props_.smoothingLength > 0 && ratioMax > 0 ? 0 : ratioMax;
    const bool spread =
        voidFractionModel_ == ::bedflow::coupling::VoidFractionModel::spread;
    // spread's cost: its points per particle grow as (R/dx)^3
    label maxPoints = 0;
    forAll(received_, k)
    {
        maxPoints = max(maxPoints, kernelStart_[k+1] - kernelStart_[k]);
    }
    reduce(maxPoints, maxOp<label>());

    Info<< "demCoupling advisor:" << nl
        << "    coupling interval / fastest particle response time m_p/C_p: "
        << ratio << " (" << props_.advisorAction("responseTime")
        << " above 1, accurate below 0.1)" << nl
        << "    largest particle diameter / cell size: " << ratioMax
        << " (void fraction " << props_.voidFraction
        << (spread ? ": each particle over the cells it overlaps" : "")
        << ", smoothingLength " << props_.smoothingLength << " m)" << nl
        << "    kernel points per particle on a rank: up to " << maxPoints
        << endl;

    if (ratio > 1)
    {
        OStringStream msg;
        msg << "the CFD step " << dt << " s is " << ratio << " times the"
            << " fastest particle response time " << tau << " s: the DEM"
            << " would integrate a drag frozen over more than one response"
            << " time (unstable). Use deltaT <= " << 0.1*tau
            << " s for accuracy, or a shorter coupling interval";
        props_.advise("responseTime", msg.str());
    }
    else if (ratio > 0.1)
    {
        Warning
            << "demCoupling: the CFD step is " << ratio << " of the fastest"
            << " particle response time; below 0.1 keeps the lag error small"
            << endl;
    }
    if (props_.voidFraction == "centre" && kernelOverCell > 0.3)
    {
        OStringStream msg;
        msg << "particles up to " << kernelOverCell
            << " cell sizes across with the centre void-fraction model: it"
            << " lumps each particle into one cell (fit below 0.3); use"
            << " voidFraction divided and a smoothingLength of 1-2 cells"
            << " (spread for particles as large as cells or larger)";
        props_.advise("cellSize", msg.str());
    }
    else if (!spread && kernelOverCell > 1)
    {
        OStringStream msg;
        msg << "particles up to " << kernelOverCell
            << " cell sizes across and no smoothingLength: set a"
            << " smoothingLength of at least one particle radius plus a cell,"
            << " or use voidFraction spread";
        props_.advise("cellSize", msg.str());
    }
}


void Foam::bedflow::demCoupling::updateDrag
(
    const volScalarField& alphaf,
    const volVectorField& U,
    const volScalarField& nu,
    volScalarField& Kd,
    volVectorField& KdUp
)
{
    const double tStart = now();
    // Partial kernel sums on this rank: weight (1 in all), alpha_f, nu, U
    constexpr int width = 6;
    std::vector<double>& partial = dragSums_;
    partial.resize(width*received_.size());
    forAll(received_, k)
    {
        double s[width] = {0, 0, 0, 0, 0, 0};
        for (label j = kernelStart_[k]; j < kernelStart_[k+1]; ++j)
        {
            const label celli = kernelCell_[j];
            const scalar w = kernelWeight_[j];
            s[0] += w;
            s[1] += w*alphaf[celli];
            s[2] += w*nu[celli];
            s[3] += w*U[celli].x();
            s[4] += w*U[celli].y();
            s[5] += w*U[celli].z();
        }
        std::copy(s, s + width, &partial[width*k]);
    }
    exchange_->gather(partial, width, kernelSumsLocal_);
    const std::vector<double>& total = kernelSumsLocal_;

    // On the particle's own DEM rank: the drag law with the kernel averages
    const auto& local = local_;
    std::vector<double>& Cp = CpLocal_;
    Cp.resize(local.size());
    // C_p = alpha_f beta V_p; in the gradP form the particle feels the
    // drag over alpha_f (the pressure-gradient force it then lacks)
    const bool gradPForm = props_.gradPForm();
    for (std::size_t i = 0; i < local.size(); ++i)
    {
        const double* s = &total[width*i];
        if (s[0] <= 0)
        {
            Cp[i] = 0;
            continue;   // outside the mesh
        }
        const vector Ubar(s[3]/s[0], s[4]/s[0], s[5]/s[0]);
        const vector Up(local[i].velocity[0], local[i].velocity[1], local[i].velocity[2]);
        const scalar d = 2*local[i].radius;
        const scalar af = s[1]/s[0];
        const ::bedflow::coupling::DragInput in
        {
            af, mag(Ubar - Up), d, props_.rhoGas, s[2]/s[0]*props_.rhoGas
        };
        scalar beta = 0;
        try
        {
            beta = drag_->beta(in);
        }
        catch (const std::exception& e)
        {
            // name the particle and the inputs, not only the law's words
            FatalErrorInFunction
                << "the drag law " << props_.dragLaw << " (dragLaw in "
                << props_.name().c_str() << ") cannot be evaluated at time "
                << mesh_.time().timeName() << " for DEM particle "
                << label(local[i].tag) << " at (" << local[i].position[0] << ' '
                << local[i].position[1] << ' ' << local[i].position[2]
                << "): diameter " << d << " m, density " << local[i].density
                << " kg/m3, alpha_f " << af << ", slip speed " << in.slipSpeed
                << " m/s: " << e.what() << ". Check the particles' diameters and"
                << " densities in the DEM script and the gas viscosity; the last"
                << " written time is the last good state" << exit(FatalError);
        }
        Cp[i] = (gradPForm ? 1 : af)*beta*constant::mathematical::pi/6*d*d*d;
        // response time of the particle to the gas: m_p / C_p
        const scalar mp = local[i].density*constant::mathematical::pi/6*d*d*d;
        if (Cp[i] > 0)
        {
            minResponseTime_ = min(minResponseTime_, mp/Cp[i]);
        }
    }
    exchange_->scatter(Cp, 1, Cp_);

    Kd.primitiveFieldRef() = 0;
    KdUp.primitiveFieldRef() = Zero;
    const scalarField& V = mesh_.V();
    const scalar rho = props_.rhoGas;
    forAll(received_, k)
    {
        const auto& q = received_[k];
        const vector Up(q.velocity[0], q.velocity[1], q.velocity[2]);
        for (label j = kernelStart_[k]; j < kernelStart_[k+1]; ++j)
        {
            const label celli = kernelCell_[j];
            const scalar c = kernelWeight_[j]*Cp_[k]/(rho*V[celli]);
            Kd[celli] += c;
            KdUp[celli] += c*Up;
        }
    }
    Kd.correctBoundaryConditions();
    KdUp.correctBoundaryConditions();
    couplingSeconds_ += now() - tStart;
}


void Foam::bedflow::demCoupling::sendForces
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& Kd,
    const volVectorField& KdUp
)
{
    const double tStart = now();
    // the pressure-gradient force (alphaGradP) or buoyancy (gradP)
    const bool gradPForm = props_.gradPForm();
    const tmp<volVectorField> tgradp
    (
        gradPForm ? tmp<volVectorField>() : fvc::grad(p)
    );
    const vector g =
        gradPForm
      ? mesh_.time().lookupObject<uniformDimensionedVectorField>("g").value()
      : vector::zero;
    const vectorField* gradpCells =
        gradPForm ? nullptr : &tgradp().primitiveField();
    const scalarField& V = mesh_.V();
    const scalar rho = props_.rhoGas;
    std::vector<std::array<double, 3>>& forces = forcesReceived_;
    forces.resize(received_.size());
    vector dragOnParticles(Zero), sourceOnGas(Zero), forceOnParticles(Zero);
    forAll(received_, k)
    {
        const auto& q = received_[k];
        const vector Up(q.velocity[0], q.velocity[1], q.velocity[2]);
        const scalar vp = 4.0/3.0*constant::mathematical::pi*pow3(q.radius);
        // per kernel weight (the weights of a particle sum to 1 over the
        // CFD ranks its kernel touches; toDem sums the ranks' parts)
        vector drag(Zero), gradpForce(Zero);
        for (label j = kernelStart_[k]; j < kernelStart_[k+1]; ++j)
        {
            const label celli = kernelCell_[j];
            const scalar w = kernelWeight_[j];
            drag += w*Cp_[k]*(U[celli] - Up);
            gradpForce -= w*vp*rho*(gradPForm ? g : (*gradpCells)[celli]);
        }
        const vector F = drag + gradpForce;
        forces[k] = {F.x(), F.y(), F.z()};
        dragOnParticles += drag;
        forceOnParticles += F;
    }
    // What the gas equation removed, from its own fields:
    // rho sum_cells (Kd U - KdUp) V
    forAll(V, celli)
    {
        sourceOnGas -= rho*V[celli]*(Kd[celli]*U[celli] - KdUp[celli]);
    }
    reduce(dragOnParticles, sumOp<vector>());
    reduce(sourceOnGas, sumOp<vector>());
    reduce(forceOnParticles, sumOp<vector>());
    // the whole gas force too (drag and pressure gradient), which the DEM
    // applies over the next CFD step: the particles' momentum change checks it
    Info<< "demCoupling: drag on particles " << dragOnParticles
        << " N, momentum source on gas " << sourceOnGas
        << " N, gas force on particles " << forceOnParticles << " N" << endl;

    exchange_->toDem(forces, forcesLocal_);
    dem_->setCouplingForces(forcesLocal_);
    couplingSeconds_ += now() - tStart;
}
