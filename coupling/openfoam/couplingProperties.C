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
    rhoGas(get<scalar>("rhoGas"))
{
    if (!(rhoGas > 0))
    {
        FatalIOErrorInFunction(*this)
            << "rhoGas " << rhoGas << " in " << name()
            << " is not allowed: it must be > 0 [kg/m3]" << exit(FatalIOError);
    }

    if (particles == "none")
    {
        checkKeys(*this, wordList({"particles", "rhoGas"}));
        return;
    }
    if (particles != "fixedBed")
    {
        FatalIOErrorInFunction(*this)
            << "Unknown particles type " << particles << " in " << name()
            << ". Valid types are: none, fixedBed" << exit(FatalIOError);
    }

    checkKeys
    (
        *this,
        wordList
        ({"particles", "rhoGas", "dragLaw", "voidFraction", "alphaMin", "fixedBed"})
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

    const dictionary& bed = subDict("fixedBed");
    checkKeys(bed, wordList({"file"}));
    fixedBedFile = bed.get<fileName>("file");
    fixedBedFile.expand();
    if (!fixedBedFile.isAbsolute())
    {
        fixedBedFile = mesh.time().globalPath()/fixedBedFile;
    }
}
