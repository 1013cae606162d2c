#include "fluxMemory.H"
#include "fvcDdt.H"
#include "fvcFlux.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::fluxMemory::coupling readCoupling(const Foam::fvMesh& mesh, const Foam::dictionary& dict)
{
    const Foam::word name = dict.getOrDefault<Foam::word>("fluxMemory", "relative");
    if (name == "relative")
    {
        return Foam::fluxMemory::coupling::relative;
    }
    if (name != "courant")
    {
        FatalIOErrorInFunction(dict)
            << "fluxMemory " << name << ": allowed relative or courant"
            << exit(Foam::FatalIOError);
    }
    for (const Foam::word field : {"Us", "Uf"})
    {
        const Foam::word term("ddt(" + field + ')');
        const Foam::word ddt(mesh.ddtScheme(term));
        if (ddt != "Euler")
        {
            FatalIOErrorInFunction(dict)
                << "fluxMemory courant needs the Euler scheme for " << term
                << ", not " << ddt << exit(Foam::FatalIOError);
        }
    }
    return Foam::fluxMemory::coupling::courant;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fluxMemory::fluxMemory(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    coupling_(readCoupling(mesh, dict))
{
    Info<< "Face flux memory: "
        << (coupling_ == coupling::courant ? "courant" : "relative") << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::fluxMemory::courantShare
(
    const surfaceScalarField& phiCorr
) const
{
    tmp<surfaceScalarField> tshare
    (
        1 - min(mag(phiCorr)*mesh_.time().deltaT()*mesh_.deltaCoeffs()/mesh_.magSf(), scalar(1))
    );
    tshare.ref().setOriented(false);
    return tshare;
}


Foam::tmp<Foam::surfaceScalarField> Foam::fluxMemory::ddtCorr
(
    const volVectorField& U,
    const surfaceScalarField& phi
) const
{
    if (coupling_ == coupling::relative)
    {
        return fvc::ddtCorr(U, phi);
    }
    const surfaceScalarField phiCorr(phi.oldTime() - fvc::flux(U.oldTime()));
    const dimensionedScalar rDeltaT(1/mesh_.time().deltaT());
    return courantShare(phiCorr)*rDeltaT*phiCorr;
}


// ************************************************************************* //
