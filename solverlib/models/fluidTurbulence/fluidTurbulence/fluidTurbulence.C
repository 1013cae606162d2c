/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "fluidTurbulence.H"
#include "fvc.H"
#include "calculatedFvPatchFields.H"
#include "granularProperties.H"
#include "closures/SolidStress.hpp"
#include "closures/Turbulence.hpp"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(fluidTurbulence, 0);
    defineRunTimeSelectionTable(fluidTurbulence, dictionary);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// tau_c of Eq. (7), with the closures' default and range (tauC in earlier
// cases)
gc::closures::TurbulenceCoupling readCoupling(const Foam::dictionary& coeffs)
{
    gc::closures::TurbulenceCoupling t;
    t.tauC = coeffs.getOrDefaultCompat<Foam::scalar>("tau_c", {{"tauC", 1912}}, t.tauC);
    Foam::granularProperties::validateIn(coeffs, t);
    return t;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fluidTurbulence::fluidTurbulence
(
    const dictionary& dict,
    const volScalarField& c,
    const volVectorField& Uf,
    const surfaceScalarField& phif,
    const gc::closures::Material& material,
    const gc::closures::ModelParameters& params
)
:
    coeffs_
    (
        dict.optionalSubDict(dict.lookupOrDefault<word>("type", "laminar") + "Coeffs")
    ),
    c_(c),
    Uf_(Uf),
    phif_(phif),
    material_(material),
    params_(params),
    tauC_(readCoupling(coeffs_).tauC)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::fluidTurbulence::correlation(const volScalarField& tauP) const
{
    const tmp<volScalarField> tk(k());
    const tmp<volScalarField> teps(epsilon());
    const volScalarField& kf = tk();
    const volScalarField& epsf = teps();

    tmp<volScalarField> talpha
    (
        new volScalarField
        (
            IOobject("alphaTurbulence", c_.time().timeName(), c_.mesh()),
            c_.mesh(),
            dimensionedScalar("one", dimless, 1),
            calculatedFvPatchScalarField::typeName
        )
    );
    volScalarField& alpha = talpha.ref();

    // Eq. (7), cell by cell and face by face
    forAll(alpha, i)
    {
        alpha[i] = gc::closures::turbulenceCorrelation(tauP[i], kf[i], epsf[i], tauC_);
    }
    forAll(alpha.boundaryField(), patchi)
    {
        fvPatchScalarField& pa = alpha.boundaryFieldRef()[patchi];
        forAll(pa, facei)
        {
            pa[facei] = gc::closures::turbulenceCorrelation
            (
                tauP.boundaryField()[patchi][facei],
                kf.boundaryField()[patchi][facei],
                epsf.boundaryField()[patchi][facei],
                tauC_
            );
        }
    }
    return talpha;
}


Foam::tmp<Foam::volScalarField>
Foam::fluidTurbulence::pst(const volScalarField& alpha) const
{
    // Eq. (11); the closure turbulentPressure is linear in alpha k
    const dimensionedScalar rhoS("rhoS", dimDensity, material_.rhoS);
    return volScalarField::New("pst", 2.0/3.0*rhoS*alpha*k());
}


Foam::tmp<Foam::volScalarField>
Foam::fluidTurbulence::nust(const volScalarField& alpha) const
{
    return volScalarField::New("nust", alpha*nut());  // Eq. (12)
}


Foam::tmp<Foam::surfaceScalarField>
Foam::fluidTurbulence::dispersion(const volScalarField& tauP) const
{
    const dimensionedScalar rhoS("rhoS", dimDensity, material_.rhoS);
    return surfaceScalarField::New
    (
        "turbulentDispersion",
        -fvc::interpolate(rhoS/tauP*(1 - c_)*nut())/params_.sigmaC
        *fvc::snGrad(c_)*c_.mesh().magSf()
    );
}


// ************************************************************************* //
