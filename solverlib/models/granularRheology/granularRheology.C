#include "granularRheology.H"
#include "granularProperties.H"
#include "fvcGrad.H"
#include "surfaceInterpolate.H"
#include "zeroGradientFvPatchFields.H"
#include "closures/SettledContacts.hpp"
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

// The face stiffness: the secant; bounded, only where it lies between 0
// and the larger of the two cells' tangents, as it does wherever c p_se is
// one increasing function of c across the face, and the interpolated
// tangent elsewhere
Foam::scalar faceSecant
(
    const bool bounded,
    const Foam::scalar cO,
    const Foam::scalar pseO,
    const Foam::scalar cN,
    const Foam::scalar pseN,
    const Foam::scalar tangent,
    const Foam::scalar largestTangent
)
{
    const Foam::scalar secant = secantStiffness(cO, pseO, cN, pseN, tangent);
    return !bounded || (secant >= 0 && secant <= largestTangent) ? secant : tangent;
}

//- filmFriction { active yes|no; } in dict; on when absent
bool filmFrictionSwitch(const Foam::dictionary& dict)
{
    return !dict.found("filmFriction")
        || dict.subDict("filmFriction").get<bool>("active");
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRheology::granularRheology
(
    const fvMesh& mesh,
    const dictionary& dict,
    const gc::closures::Material& material,
    const vector& g
)
:
    material_(material),
    params_(granularProperties::readModelParameters(dict)),
    regularisation_(granularProperties::readRegularisation(dict, params_)),
    contacts_(mesh, dict, material_, params_),
    pse_(cellField(mesh, "pse", dimPressure, IOobject::AUTO_WRITE)),
    psr_(cellField(mesh, "psr", dimPressure, IOobject::AUTO_WRITE)),
    cPsePrime_(cellField(mesh, "cPsePrime", dimPressure)),
    nus_(cellField(mesh, "nus", dimViscosity, IOobject::AUTO_WRITE)),
    film_(mesh, g),
    filmFrictionActive_(filmFrictionSwitch(dict)),
    gHat_(g/mag(g))
{
    Info<< "Solid rheology: D_small " << regularisation_.DSmall << ", nu_max "
        << regularisation_.nuMax << ", c_gap " << regularisation_.cGap
        << ", film friction " << (filmFrictionActive_ ? "on" : "off") << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRheology::correct
(
    const volScalarField& c,
    const volVectorField& Us,
    const volVectorField& grainLoad
)
{
    namespace cl = gc::closures;

    // Second invariant D = sqrt(D:D/2), regularised (docs/physics.md)
    const volScalarField D
    (
        sqrt(0.5*magSqr(symm(fvc::grad(Us)))
      + dimensionedScalar("DSmall2", dimless/sqr(dimTime), sqr(regularisation_.DSmall)))
    );
    contacts_.correct(c, D, Us);
    const volScalarField& onset = contacts_.onset();
    forAll(c, i)
    {
        const scalar ci = max(c[i], scalar(0));
        pse_[i] = cl::settledElasticPressure(ci, onset[i], contacts_.coeffs(), params_);  // Eq. (13)
        cPsePrime_[i] = pse_[i]
          + ci*cl::settledElasticPressureDerivative(ci, onset[i], contacts_.coeffs(), params_);
        psr_[i] = rheologicalPressure(ci, D[i]);
        nus_[i] = viscosity(ci, pse_[i], psr_[i], D[i], peakFriction(i));
    }
    pse_.correctBoundaryConditions();
    psr_.correctBoundaryConditions();
    cPsePrime_.correctBoundaryConditions();
    nus_.correctBoundaryConditions();
    if (filmFrictionActive_)
    {
        film_.correct(c, grainLoad, params_.c0);
    }
    correctWallViscosity(c, Us);
}


void Foam::granularRheology::correctWallViscosity
(
    const volScalarField& c,
    const volVectorField& Us
)
{
    // The bed's shear stress is c rho_s nu_s times the wall-face velocity
    // gradient. With the wall cell's nu_s, (c p_s eta)/(2 D) of Eq. (17) at
    // the cell's D and p_s, it is eta c p_s times gamma_wall/(2 D_cell) at
    // the cell centre's pressure: not the Coulomb stress of the bed's load,
    // and well below it where the wall cell is stretched (a spreading front
    // or toe) or is all of a thin layer (its centre pressure a fraction of
    // the load). At a no-slip wall the tangential derivatives of the
    // velocity vanish, the strain is simple shear: Eq. (17) is evaluated at
    // the wall face, with the face's shear rate and load.
    forAll(Us.boundaryField(), patchi)
    {
        const fvPatchVectorField& UsWall = Us.boundaryField()[patchi];
        if (!UsWall.fixesValue() || UsWall.patch().coupled())
        {
            continue;
        }
        // Shear rate at the wall face, from the tangential slip of the wall
        // cell over the wall distance: D = gamma/2 in simple shear
        const vectorField n(UsWall.patch().nf());
        const vectorField slip(UsWall.patchInternalField() - UsWall);
        const scalarField& deltaCoeffs = UsWall.patch().deltaCoeffs();
        const scalarField cWall(c.boundaryField()[patchi].patchInternalField());
        const labelUList& wallCells = UsWall.patch().faceCells();
        const scalarField pseWall(wallElasticPressure(c, patchi));
        scalarField& nusWall = nus_.boundaryFieldRef()[patchi];
        forAll(nusWall, facei)
        {
            nusWall[facei] = simpleShearViscosity
            (
                max(cWall[facei], scalar(0)),
                pseWall[facei],
                tangentialShearRate(slip[facei], n[facei], deltaCoeffs[facei]),
                peakFriction(wallCells[facei])
            );
        }
    }
}


Foam::tmp<Foam::scalarField> Foam::granularRheology::wallElasticPressure
(
    const volScalarField& c,
    const label patchi
) const
{
    const fvMesh& mesh = c.mesh();
    const fvPatch& patch = mesh.boundary()[patchi];
    const labelUList& wallCells = patch.faceCells();
    tmp<scalarField> tpse(new scalarField(pse_.boundaryField()[patchi].patchInternalField()));
    scalarField& pseWall = tpse.ref();
    forAll(wallCells, facei)
    {
        // The cell across the wall cell from the wall; where there is none
        // on this rank (not a hexahedron, or a processor face there) the
        // wall takes the wall cell's value
        const label P = wallCells[facei];
        const label opposite =
            mesh.cells()[P].opposingFaceLabel(patch.start() + facei, mesh.faces());
        if (opposite < 0 || !mesh.isInternalFace(opposite))
        {
            continue;
        }
        const label Q = mesh.faceOwner()[opposite] == P
            ? mesh.faceNeighbour()[opposite] : mesh.faceOwner()[opposite];
        const scalar ratio =
            mag(patch.Cf()[facei] - mesh.C()[P])/mag(mesh.C()[P] - mesh.C()[Q]);
        const scalar cP = max(c[P], SMALL);
        const scalar load = c[P]*pse_[P] + ratio*(c[P]*pse_[P] - c[Q]*pse_[Q]);
        pseWall[facei] = max(load, scalar(0))/cP;
    }
    return tpse;
}


Foam::scalar Foam::granularRheology::rheologicalPressure
(
    const scalar c,
    const scalar D
) const
{
    return gc::closures::rheologicalPressure
    (
        min(c, params_.cc - regularisation_.cGap), D, params_, material_
    );                                                                   // Eq. (16)
}


Foam::scalar Foam::granularRheology::viscosity
(
    const scalar c,
    const scalar pse,
    const scalar psr,
    const scalar D,
    const scalar peak
) const
{
    namespace cl = gc::closures;
    const scalar eta = cl::frictionCoefficientAt(c, pse + psr, D, params_, material_) + peak;  // Eq. (14)
    return min(cl::viscoPlasticViscosity(psr, pse, eta, D, material_), regularisation_.nuMax);   // Eq. (17)
}


Foam::scalar Foam::granularRheology::simpleShearViscosity
(
    const scalar c,
    const scalar pse,
    const scalar gamma,
    const scalar peak
) const
{
    // Simple shear: D = gamma/2
    const scalar D = sqrt(sqr(0.5*gamma) + sqr(regularisation_.DSmall));
    return viscosity(c, pse, rheologicalPressure(c, D), D, peak);
}


Foam::scalar Foam::granularRheology::tangentialShearRate
(
    const vector& jump,
    const vector& n,
    const scalar deltaCoeff
)
{
    return mag(jump - n*(n & jump))*deltaCoeff;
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
    // Where the cells' contacts start at different onsets, c p_se is not one
    // function of c across the face: the secant of two laws can be of
    // either sign and any size
    const bool bounded = pseDependsOnOnset();

    forAll(owner, facei)
    {
        const label o = owner[facei];
        const label n = neighbour[facei];
        stiffness[facei] = faceSecant
        (
            bounded, c[o], pse_[o], c[n], pse_[n], stiffness[facei],
            max(cPsePrime_[o], cPsePrime_[n])
        );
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
        const scalarField tO(cPsePrime_.boundaryField()[patchi].patchInternalField());
        const scalarField tN(cPsePrime_.boundaryField()[patchi].patchNeighbourField());
        scalarField& patchStiffness = stiffness.boundaryFieldRef()[patchi];
        forAll(patchStiffness, facei)
        {
            patchStiffness[facei] = faceSecant
            (
                bounded, cO[facei], pO[facei], cN[facei], pN[facei],
                patchStiffness[facei], max(tO[facei], tN[facei])
            );
        }
    }
    return tstiffness;
}


Foam::scalar Foam::granularRheology::peakFriction(const label celli) const
{
    return gc::closures::peakFriction
    (
        contacts_.onset()[celli], contacts_.peakShare()[celli], contacts_.coeffs(), params_
    );
}


// ************************************************************************* //
