/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "LaunderSharma.H"
#include "addToRunTimeSelectionTable.H"
#include "bound.H"
#include "fvc.H"
#include "fvm.H"
#include "fvMatrices.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fluidTurbulenceModels
{
    defineTypeNameAndDebug(LaunderSharma, 0);
    addToRunTimeSelectionTable(fluidTurbulence, LaunderSharma, dictionary);
}
}


namespace
{

//- f applied to every cell and boundary value of a, in place
template<class Function>
void applyToValues(Foam::volScalarField& a, Function f)
{
    forAll(a, i)
    {
        a[i] = f(a[i]);
    }
    forAll(a.boundaryField(), patchi)
    {
        Foam::fvPatchScalarField& pa = a.boundaryFieldRef()[patchi];
        forAll(pa, facei)
        {
            pa[facei] = f(pa[facei]);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fluidTurbulenceModels::LaunderSharma::LaunderSharma
(
    const dictionary& dict,
    const volScalarField& c,
    const volVectorField& Uf,
    const surfaceScalarField& phif,
    const gc::closures::Material& material,
    const gc::closures::ModelParameters& params
)
:
    fluidTurbulence(dict, c, Uf, phif, material, params),
    constants_(),
    kMin_("kMin", sqr(dimVelocity), coeffs_.lookupOrDefault<scalar>("kMin", 1e-15)),
    epsilonMin_
    (
        "epsilonMin",
        sqr(dimVelocity)/dimTime,
        coeffs_.lookupOrDefault<scalar>("epsilonMin", 1e-15)
    ),
    k_
    (
        IOobject("k", c.time().timeName(), c.mesh(), IOobject::MUST_READ, IOobject::AUTO_WRITE),
        c.mesh()
    ),
    epsilon_
    (
        IOobject
        (
            "epsilon",
            c.time().timeName(),
            c.mesh(),
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        c.mesh()
    ),
    nut_
    (
        IOobject("nut", c.time().timeName(), c.mesh(), IOobject::NO_READ, IOobject::AUTO_WRITE),
        c.mesh(),
        dimensionedScalar("zero", dimViscosity, 0),
        calculatedFvPatchScalarField::typeName
    )
{
    if (!(kMin_.value() > 0) || !(epsilonMin_.value() > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "kMin = " << kMin_.value() << ", epsilonMin = " << epsilonMin_.value()
            << ": allowed > 0" << exit(FatalIOError);
    }
    bound(k_, kMin_);
    bound(epsilon_, epsilonMin_);
    correctNut();
}


// * * * * * * * * * * * * * * Private Member Functions * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::fluidTurbulenceModels::LaunderSharma::Rt() const
{
    const dimensionedScalar nu("nu", dimViscosity, material_.nuF);
    return volScalarField::New("Rt", sqr(k_)/(nu*epsilon_));
}


void Foam::fluidTurbulenceModels::LaunderSharma::correctNut()
{
    volScalarField fMu(Rt());
    applyToValues(fMu, gc::closures::launderSharmaFmu);
    nut_ = constants_.Cmu*fMu*sqr(k_)/epsilon_;
    nut_.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::fluidTurbulenceModels::LaunderSharma::k() const
{
    return tmp<volScalarField>(k_);
}


Foam::tmp<Foam::volScalarField>
Foam::fluidTurbulenceModels::LaunderSharma::epsilon() const
{
    return tmp<volScalarField>(epsilon_);
}


Foam::tmp<Foam::volScalarField> Foam::fluidTurbulenceModels::LaunderSharma::nut() const
{
    return tmp<volScalarField>(nut_);
}


void Foam::fluidTurbulenceModels::LaunderSharma::correct(const volScalarField& tauP)
{
    const fvMesh& mesh = c_.mesh();
    const dimensionedScalar nu("nu", dimViscosity, material_.nuF);
    const dimensionedScalar rhoS("rhoS", dimDensity, material_.rhoS);
    const dimensionedScalar rhoF("rhoF", dimDensity, material_.rhoF);
    const scalar sigmaC = params_.sigmaC;
    const scalar Ce3 = params_.Ce3;
    const auto& g = mesh.time().lookupObject<uniformDimensionedVectorField>("g");

    // The fluid phase: fraction 1 - c, flux (1 - c) u_f
    const volScalarField alphaF("alphaF", 1 - c_);
    const surfaceScalarField alphaPhi("alphaPhif", fvc::interpolate(alphaF)*phif_);
    const volScalarField continuityError(fvc::ddt(alphaF) + fvc::div(alphaPhi));

    // Production T^f : grad u_f / rho_f, and Launder-Sharma's D and E
    const volTensorField gradU(fvc::grad(Uf_));
    const volScalarField G("G", nut_*(dev(twoSymm(gradU)) && gradU));
    const volScalarField D(2*nu*magSqr(fvc::grad(sqrt(k_))));
    const volScalarField E(2*nu*nut_*fvc::magSqrGradGrad(Uf_));

    // Particle terms of Eqs. (5)-(6), over rho_f: general buoyancy (positive
    // where c grows downwards: a stable stratification damps) and the drag
    // correlation 2 rho_s c (1 - alpha) k / tau_p as a rate times k
    const volScalarField buoyancy
    (
        "buoyancy",
        (rhoS - rhoF)/rhoF*alphaF*nut_/sigmaC*(fvc::grad(c_) & g)
    );
    const volScalarField alpha(correlation(tauP));
    // (c rho_s / tau_p first: tau_p is huge where there are no grains)
    const volScalarField damping("damping", 2*(1 - alpha)*(rhoS*c_/tauP)/rhoF);

    volScalarField f2(Rt());
    applyToValues(f2, gc::closures::launderSharmaF2);
    const volScalarField diffusivity("DkEff", alphaF*(nu + nut_/sigmaC));

    // Eq. (6), for epsilon tilde
    fvScalarMatrix epsEqn
    (
        fvm::ddt(alphaF, epsilon_)
      + fvm::div(alphaPhi, epsilon_)
      - fvm::Sp(continuityError, epsilon_)
      - fvm::laplacian(diffusivity, epsilon_)
     ==
        constants_.C1*alphaF*G*epsilon_/k_
      - fvm::Sp(constants_.C2*f2*alphaF*epsilon_/k_, epsilon_)
      + alphaF*E
      - fvm::SuSp(Ce3*buoyancy/k_, epsilon_)
      - fvm::Sp(Ce3*damping, epsilon_)
    );
    epsEqn.relax();
    solve(epsEqn);
    bound(epsilon_, epsilonMin_);

    // Eq. (5)
    fvScalarMatrix kEqn
    (
        fvm::ddt(alphaF, k_)
      + fvm::div(alphaPhi, k_)
      - fvm::Sp(continuityError, k_)
      - fvm::laplacian(diffusivity, k_)
     ==
        alphaF*G
      - fvm::Sp(alphaF*(epsilon_ + D)/k_, k_)
      - fvm::SuSp(buoyancy/k_, k_)
      - fvm::Sp(damping, k_)
    );
    kEqn.relax();
    solve(kEqn);
    bound(k_, kMin_);

    correctNut();
}


// ************************************************************************* //
