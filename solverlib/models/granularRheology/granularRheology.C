#include "granularRheology.H"
#include "granularProperties.H"
#include "fvcGrad.H"
#include "surfaceInterpolate.H"
#include "zeroGradientFvPatchFields.H"
#include "closures/SolidStress.hpp"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

Foam::volScalarField cellField
(
    const Foam::fvMesh& mesh,
    const Foam::word& name,
    const Foam::dimensionSet& dims,
    Foam::IOobject::writeOption write = Foam::IOobject::NO_WRITE
)
{
    return Foam::volScalarField
    (
        Foam::IOobject(name, mesh.time().timeName(), mesh, Foam::IOobject::NO_READ, write),
        mesh,
        Foam::dimensionedScalar(name, dims, 0),
        Foam::zeroGradientFvPatchScalarField::typeName
    );
}

// d(c p_se)/dc across a face as the secant between its two cells; the
// interpolated tangent where they hold (nearly) the same c
Foam::scalar secantStiffness
(
    const Foam::scalar cO,
    const Foam::scalar pseO,
    const Foam::scalar cN,
    const Foam::scalar pseN,
    const Foam::scalar tangent
)
{
    const Foam::scalar dc = cN - cO;
    return Foam::mag(dc) > 1e-9 ? (cN*pseN - cO*pseO)/dc : tangent;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRheology::granularRheology
(
    const fvMesh& mesh,
    const dictionary& dict,
    const gc::closures::Material& material
)
:
    material_(material),
    params_(granularProperties::readModelParameters(dict)),
    DSmall_(dict.lookupOrDefault<scalar>("DSmall", 1e-6)),
    nuMax_(dict.lookupOrDefault<scalar>("nuMax", 1)),
    cGap_(dict.lookupOrDefault<scalar>("cGap", 1e-3)),
    pse_(cellField(mesh, "pse", dimPressure, IOobject::AUTO_WRITE)),
    psr_(cellField(mesh, "psr", dimPressure, IOobject::AUTO_WRITE)),
    cPsePrime_(cellField(mesh, "cPsePrime", dimPressure)),
    nus_(cellField(mesh, "nus", dimViscosity, IOobject::AUTO_WRITE))
{
    if (DSmall_ <= 0 || nuMax_ <= 0 || cGap_ <= 0 || cGap_ >= params_.cc)
    {
        FatalIOErrorInFunction(dict)
            << "DSmall (" << DSmall_ << ") and nuMax (" << nuMax_
            << ") must be > 0, and 0 < cGap (" << cGap_ << ") < c_c"
            << exit(FatalIOError);
    }
    Info<< "Solid rheology: DSmall " << DSmall_ << ", nuMax " << nuMax_
        << ", cGap " << cGap_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRheology::correct
(
    const volScalarField& c,
    const volVectorField& Us
)
{
    namespace cl = gc::closures;

    // Second invariant D = sqrt(D:D/2), regularised (docs/physics.md)
    const volScalarField D
    (
        sqrt(0.5*magSqr(symm(fvc::grad(Us)))
      + dimensionedScalar("DSmall2", dimless/sqr(dimTime), sqr(DSmall_)))
    );
    const scalar cCap = params_.cc - cGap_;

    forAll(c, i)
    {
        const scalar ci = max(c[i], scalar(0));
        pse_[i] = cl::elasticPressure(ci, params_);                      // Eq. (13)
        cPsePrime_[i] = pse_[i] + ci*cl::elasticPressureDerivative(ci, params_);
        psr_[i] = cl::rheologicalPressure(min(ci, cCap), D[i], params_, material_);  // Eq. (16)
        const scalar eta = cl::frictionCoefficientAt
        (
            ci, pse_[i] + psr_[i], D[i], params_, material_
        );                                                               // Eq. (14)
        nus_[i] = min
        (
            cl::viscoPlasticViscosity(psr_[i], pse_[i], eta, D[i], material_),
            nuMax_
        );                                                               // Eq. (17)
    }
    pse_.correctBoundaryConditions();
    psr_.correctBoundaryConditions();
    cPsePrime_.correctBoundaryConditions();
    nus_.correctBoundaryConditions();
}


Foam::tmp<Foam::surfaceScalarField> Foam::granularRheology::faceStiffness
(
    const volScalarField& c
) const
{
    const fvMesh& mesh = c.mesh();
    tmp<surfaceScalarField> tstiffness(fvc::interpolate(cPsePrime_));
    surfaceScalarField& stiffness = tstiffness.ref();
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();

    forAll(owner, facei)
    {
        const label o = owner[facei];
        const label n = neighbour[facei];
        stiffness[facei] =
            secantStiffness(c[o], pse_[o], c[n], pse_[n], stiffness[facei]);
    }

    // Processor faces are interior faces too: the same secant, with the
    // neighbour rank's cells
    forAll(mesh.boundary(), patchi)
    {
        if (!mesh.boundary()[patchi].coupled())
        {
            continue;
        }
        const scalarField cO(c.boundaryField()[patchi].patchInternalField());
        const scalarField cN(c.boundaryField()[patchi].patchNeighbourField());
        const scalarField pO(pse_.boundaryField()[patchi].patchInternalField());
        const scalarField pN(pse_.boundaryField()[patchi].patchNeighbourField());
        scalarField& patchStiffness = stiffness.boundaryFieldRef()[patchi];
        forAll(patchStiffness, facei)
        {
            patchStiffness[facei] = secantStiffness
            (
                cO[facei], pO[facei], cN[facei], pN[facei], patchStiffness[facei]
            );
        }
    }
    return tstiffness;
}


// ************************************************************************* //
