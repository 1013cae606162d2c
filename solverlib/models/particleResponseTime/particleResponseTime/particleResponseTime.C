#include "particleResponseTime.H"
#include "granularProperties.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(particleResponseTime, 0);
    defineRunTimeSelectionTable(particleResponseTime, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleResponseTime::particleResponseTime
(
    const dictionary& dict,
    const gc::closures::Material& material
)
:
    coeffs_(dict.optionalSubDict(dict.get<word>("type") + "Coeffs")),
    material_(material)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::particleResponseTime::readCoeff(const word& key, scalar& value)
{
    value = coeffs_.lookupOrDefault<scalar>(key, value);
    Info<< "    " << key << " " << value << endl;
}


void Foam::particleResponseTime::validateCoeffs() const
{
    granularProperties::validateIn(coeffs_, params_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::particleResponseTime::tauP(scalar c, scalar Re) const
{
    return tauPStar(c, Re)*material_.responseTimeScale();
}


Foam::tmp<Foam::volScalarField> Foam::particleResponseTime::tauP
(
    const volScalarField& c,
    const volScalarField& Rep
) const
{
    auto tresult = tmp<volScalarField>::New
    (
        IOobject
        (
            "tauP",
            c.time().timeName(),
            c.mesh(),
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        c.mesh(),
        dimensionedScalar(dimTime, Zero)
    );
    volScalarField& result = tresult.ref();

    forAll(result, celli)
    {
        result[celli] = tauP(c[celli], Rep[celli]);
    }

    volScalarField::Boundary& bf = result.boundaryFieldRef();
    forAll(bf, patchi)
    {
        const scalarField& cp = c.boundaryField()[patchi];
        const scalarField& Rp = Rep.boundaryField()[patchi];
        forAll(bf[patchi], facei)
        {
            bf[patchi][facei] = tauP(cp[facei], Rp[facei]);
        }
    }

    return tresult;
}


// ************************************************************************* //
