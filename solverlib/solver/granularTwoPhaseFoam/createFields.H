// Fields, properties and models of granularTwoPhaseFoam.

Info<< "Reading constant/granularProperties" << endl;
IOdictionary granularProperties
(
    IOobject
    (
        "granularProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

#include "readGravitationalAcceleration.H"

const gc::closures::Material material
(
    granularProperties::readMaterial(granularProperties, mag(g).value())
);
const dimensionedScalar rhoF("rhoF", dimDensity, material.rhoF);
const dimensionedScalar rhoS("rhoS", dimDensity, material.rhoS);
const dimensionedScalar nuF("nuF", dimViscosity, material.nuF);

granularRheology rheology(mesh, granularProperties, material, g.value());

// Unit vector along gravity, and the share 1 - (n . g_hat)^2 of each face's
// normal that lies across gravity: the part of a face's flux that the films'
// friction acts on (momentumEqns.H, faceCoefficients.H). The mesh is static.
const vector gHat(g.value()/mag(g.value()));
const surfaceScalarField filmShare("filmShare", 1 - sqr((mesh.Sf()/mesh.magSf()) & gHat));
// The coordinate axis gravity lies along (-1: none) and the others: the
// mixture predictor solves them from different matrices (mixturePredictor.H)
const label gAxis(gravityAxis(gHat));
labelList acrossGravity;
for (label cmpt = 0; cmpt < label(vector::nComponents); ++cmpt)
{
    if (cmpt != gAxis)
    {
        acrossGravity.append(cmpt);
    }
}
const scalar cc = rheology.parameters().cc;
const scalar c0 = rheology.parameters().c0;

autoPtr<particleResponseTime> responseTime
(
    particleResponseTime::New
    (
        granularProperties.subDict("particleResponseTime"),
        material
    )
);

// Optional compression of a packing's face zone, numerical (docs/numerics.md,
// "Compressing the face zone")
const packingCompression compression(rheology.regularisation(), c0, mesh);

// Residual concentration: keeps the solid momentum equation defined where
// c -> 0 (docs/numerics.md)
const dimensionedScalar cResidual
(
    "cResidual",
    dimless,
    rheology.regularisation().cResidual
);

Info<< "Reading field c (solid volume fraction)" << endl;
volScalarField c
(
    IOobject("c", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field Us (solid velocity)" << endl;
volVectorField Us
(
    IOobject("Us", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field Uf (fluid velocity)" << endl;
volVectorField Uf
(
    IOobject("Uf", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field p_rgh (dynamic pore pressure p - rho_f g.x)" << endl;
volScalarField p_rgh
(
    IOobject("p_rgh", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

// Total pore pressure p_f, for output and the diagnostics
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    p_rgh + rhoF*(g & mesh.C())
);

// Volumetric face fluxes of each phase's velocity
surfaceScalarField phis
(
    IOobject("phis", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(Us)
);
surfaceScalarField phif
(
    IOobject("phif", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    fvc::flux(Uf)
);

// Drag: tau_p and the momentum exchange coefficient K = c rho_s / tau_p
volScalarField tauP
(
    IOobject("tauP", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("tauP", dimTime, 1),
    zeroGradientFvPatchScalarField::typeName
);
volScalarField K
(
    IOobject("K", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar("K", dimDensity/dimTime, 0),
    zeroGradientFvPatchScalarField::typeName
);

// Consolidation mobility of the faces, from the last pressure solve
// (faceCoefficients.H); zero until the first one
surfaceScalarField solidFaceMobility
(
    IOobject("solidFaceMobility", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar("zero", dimVolume*dimTime/dimMass, 0)
);

// Solid face flux without the elastic-pressure part, which solidMassEqn.H
// adds implicitly in c
surfaceScalarField phisNonElastic
(
    IOobject("phisNonElastic", runTime.timeName(), mesh),
    phis
);

// Fluid turbulence (Eqs. (5)-(7), (11), (12)): laminar unless granularProperties
// selects a model
autoPtr<fluidTurbulence> turbulence
(
    fluidTurbulence::New
    (
        granularProperties.subOrEmptyDict("fluidTurbulence"),
        c,
        Uf,
        phif,
        material,
        rheology.parameters()
    )
);

// Cell velocities and forces from face values (fvc::reconstruct, with the
// mesh part computed once)
const faceReconstruction reconstruct(mesh);

// The share of the old face fluxes a step keeps in the momentum's time
// derivative (fluxMemory.H): PIMPLE's fluxMemory, relative or courant
const fluxMemory faceFluxMemory(mesh, pimple.dict());

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p_rgh, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p_rgh.name());

// Solid mass at the start, for the conservation check
const scalar solidVolume0 = fvc::domainIntegrate(c).value();
