#include "noRestrict.H"   // first: see the header
#include "couplingProperties.H"

#include "bedflow/coupling/drag/DragLaw.hpp"
#include "bedflow/coupling/voidFraction/SubPoints.hpp"

#include <stdexcept>

void Foam::bedflow::couplingProperties::checkKeys
(
    const dictionary& dict,
    const wordList& allowed
)
{
    for (const word& key : dict.toc())
    {
        if (!allowed.found(key))
        {
            std::string valid;
            for (const word& w : allowed)
            {
                valid += (valid.empty() ? "" : ", ") + w;
            }
            FatalIOErrorInFunction(dict)
                << "Unknown key '" << key << "' in " << dict.name().c_str()
                << ". Allowed keys are: " << valid.c_str()
                << exit(FatalIOError);
        }
    }
}


void Foam::bedflow::couplingProperties::readAdvisor()
{
    // the checks and their defaults; a sub-dictionary may set any of them
    advisor_.set("responseTime", "refuse");
    advisor_.set("cellSize", "warn");
    advisor_.set("courant", "warn");
    advisor_.set("bedLift", "warn");
    if (!found("advisor"))
    {
        return;
    }
    const dictionary& dict = subDict("advisor");
    checkKeys(dict, wordList({"responseTime", "cellSize", "courant", "bedLift"}));
    for (const word& check : dict.toc())
    {
        const word action = dict.get<word>(check);
        if (action != "refuse" && action != "warn" && action != "off")
        {
            FatalIOErrorInFunction(dict)
                << "Unknown advisor action '" << action << "' for " << check
                << " in " << dict.name().c_str()
                << ". Valid actions are: refuse, warn, off"
                << exit(FatalIOError);
        }
        advisor_.set(check, action);
    }
}


const Foam::word& Foam::bedflow::couplingProperties::advisorAction
(
    const word& check
) const
{
    return advisor_[check];
}


void Foam::bedflow::couplingProperties::advise
(
    const word& check,
    const std::string& message
) const
{
    const word& action = advisorAction(check);
    if (action == "refuse")
    {
        FatalErrorInFunction
            << "Advisor (" << check << "): " << message.c_str()
            << ". Refused; set advisor { " << check << " warn; } in "
            << name().c_str() << " to run anyway"
            << exit(FatalError);
    }
    if (action == "warn" && warned_.insert(check))
    {
        Warning
            << "Advisor (" << check << "): " << message.c_str() << endl;
    }
}


Foam::bedflow::couplingProperties::couplingProperties(const fvMesh& mesh)
:
    IOdictionary
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    particles(get<word>("particles")),
    alphaMin(1),
    rhoGas(get<scalar>("rhoGas")),
    smoothingLength(0),
    momentumCoupling("semiImplicit"),
    momentumForm("alphaGradP"),
    gasMomentum("convective"),
    pressureGradient("faceFlux"),
    fixedBedDensity(0),
    fixedBedSmoothingLength(0)
{
    readAdvisor();
    // A key that names one of two forms; an unknown one is a fatal IO error
    // listing both (valid: what follows "Valid <noun> are: ")
    auto readForm = [this]
    (
        const word& key, const word& def, const word& other,
        const char* noun, const char* valid
    ) -> word
    {
        const word value = getOrDefault<word>(key, def);
        if (value != def && value != other)
        {
            FatalIOErrorInFunction(*this)
                << "Unknown " << key << " " << value << " in "
                << name().c_str() << ". Valid " << noun << " are: " << valid
                << exit(FatalIOError);
        }
        return value;
    };
    pressureGradient = readForm
    (
        "pressureGradient", "faceFlux", "cellCentred", "types",
        "faceFlux (default, DPMFoam's: the face fluxes of the pressure"
        " equation), cellCentred (pimpleFoam's cell gradient)"
    );

    if (!(rhoGas > 0))
    {
        FatalIOErrorInFunction(*this)
            << "rhoGas " << rhoGas << " in " << name()
            << " is not allowed: it must be > 0 [kg/m3]" << exit(FatalIOError);
    }

    if (particles == "none")
    {
        checkKeys(*this, wordList({"particles", "rhoGas", "advisor", "pressureGradient"}));
        return;
    }
    if (particles != "fixedBed" && particles != "liggghts")
    {
        FatalIOErrorInFunction(*this)
            << "Unknown particles type " << particles << " in " << name()
            << ". Valid types are: none, fixedBed, liggghts" << exit(FatalIOError);
    }

    checkKeys
    (
        *this,
        particles == "fixedBed"
      ? wordList
        ({"particles", "rhoGas", "dragLaw", "voidFraction", "alphaMin", "fixedBed",
          "momentumForm", "gasMomentum", "advisor", "pressureGradient"})
      : wordList
        ({"particles", "rhoGas", "dragLaw", "voidFraction", "alphaMin", "fixedBed",
          "liggghts", "smoothingLength", "momentumCoupling", "momentumForm",
          "gasMomentum", "advisor", "pressureGradient"})
    );
    gasMomentum = readForm
    (
        "gasMomentum", "convective", "conservative", "forms",
        "convective (default, DPMFoam's: the continuity error times U"
        " subtracted), conservative (ddt(alpha_f U) + div(alpha_f phi U))"
    );
    momentumForm = readForm
    (
        "momentumForm", "alphaGradP", "gradP", "forms",
        "alphaGradP (default: -alpha_f grad p on the gas), gradP (-grad p on"
        " the gas)"
    );
    dragLaw = get<word>("dragLaw");
    voidFraction = get<word>("voidFraction");
    alphaMin = get<scalar>("alphaMin");

    try
    {
        ::bedflow::coupling::DragLawRegistry::builtIn().create(dragLaw);
        ::bedflow::coupling::voidFractionModelFromName(voidFraction);
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(*this)
            << e.what() << " (in " << name() << ")" << exit(FatalIOError);
    }

    if (!(alphaMin > 0 && alphaMin < 1))
    {
        FatalIOErrorInFunction(*this)
            << "alphaMin " << alphaMin << " in " << name()
            << " is not allowed: it must lie in (0, 1)" << exit(FatalIOError);
    }

    if (particles == "liggghts")
    {
        const dictionary& dem = subDict("liggghts");
        checkKeys(dem, wordList({"inputScript", "group", "restartScript"}));
        demInputScript = dem.get<fileName>("inputScript");
        demRestartScript = dem.getOrDefault<fileName>("restartScript", fileName::null);
        demGroup = dem.getOrDefault<word>("group", "all");
        smoothingLength = getOrDefault<scalar>("smoothingLength", 0);
        momentumCoupling = getOrDefault<word>("momentumCoupling", "semiImplicit");
        if (momentumCoupling != "semiImplicit" && momentumCoupling != "explicit")
        {
            FatalIOErrorInFunction(*this)
                << "Unknown momentumCoupling type " << momentumCoupling
                << " in " << name().c_str()
                << ". Valid types are: semiImplicit, explicit"
                << exit(FatalIOError);
        }
        if (!(smoothingLength >= 0))
        {
            FatalIOErrorInFunction(*this)
                << "smoothingLength " << smoothingLength << " in "
                << name().c_str() << " is not allowed: it must be >= 0 [m]"
                << " (0: off)" << exit(FatalIOError);
        }
    }

    // A fixed bed is required for particles fixedBed, optional (cached
    // beside the moving particles) for liggghts
    if (particles == "fixedBed" || found("fixedBed"))
    {
        const dictionary& bed = subDict("fixedBed");
        checkKeys(bed, wordList({"file", "density", "smoothingLength", "voidFraction"}));
        fixedBedFile = bed.get<fileName>("file");
        fixedBedVoidFraction = bed.getOrDefault<word>("voidFraction", voidFraction);
        try
        {
            ::bedflow::coupling::voidFractionModelFromName(fixedBedVoidFraction);
        }
        catch (const std::invalid_argument& e)
        {
            FatalIOErrorInFunction(bed)
                << e.what() << " (fixedBed/voidFraction in " << name() << ")"
                << exit(FatalIOError);
        }
        fixedBedDensity = bed.getOrDefault<scalar>("density", 0);
        fixedBedSmoothingLength = bed.getOrDefault<scalar>("smoothingLength", 0);
        if (!(fixedBedSmoothingLength >= 0))
        {
            FatalIOErrorInFunction(bed)
                << "smoothingLength " << fixedBedSmoothingLength << " in "
                << bed.name().c_str() << " is not allowed: it must be >= 0 [m]"
                << " (0: off)" << exit(FatalIOError);
        }
        if (!(fixedBedDensity >= 0))
        {
            FatalIOErrorInFunction(bed)
                << "density " << fixedBedDensity << " in " << bed.name().c_str()
                << " is not allowed: it must be > 0 [kg/m3] (or left out)"
                << exit(FatalIOError);
        }
        fixedBedFile.expand();
        if (!fixedBedFile.isAbsolute())
        {
            fixedBedFile = mesh.time().globalPath()/fixedBedFile;
        }
    }
}
