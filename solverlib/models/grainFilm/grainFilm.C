#include "grainFilm.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Sweeps in parallel before the loads stop changing: more than the ranks
// a film can cross downwards on any sane decomposition
const Foam::label maxSweeps = 100;
const Foam::scalar converged = 1e-9;   // [Pa]

Foam::labelList cellsTopDown(const Foam::fvMesh& mesh, const Foam::vector& gHat)
{
    // Along gravity the highest cell has the smallest C . g_hat
    return Foam::sortedOrder(Foam::scalarField(mesh.C().primitiveField() & gHat));
}

Foam::scalarField thicknessAlong(const Foam::fvMesh& mesh, const Foam::vector& gHat)
{
    // A cell's projected area along gravity is half the sum over its faces
    Foam::scalarField projected(mesh.nCells(), 0);
    const Foam::scalarField area(Foam::mag(mesh.faceAreas() & gHat));
    const Foam::labelUList& owner = mesh.faceOwner();
    const Foam::labelUList& neighbour = mesh.faceNeighbour();
    forAll(owner, facei)
    {
        projected[owner[facei]] += area[facei];
        if (facei < mesh.nInternalFaces())
        {
            projected[neighbour[facei]] += area[facei];
        }
    }
    return mesh.V().field()/Foam::max(0.5*projected, Foam::VSMALL);
}

Foam::volScalarField loadField(const Foam::fvMesh& mesh, const Foam::word& name)
{
    return Foam::volScalarField
    (
        Foam::IOobject(name, mesh.time().timeName(), mesh),
        mesh,
        Foam::dimensionedScalar(name, Foam::dimPressure, 0),
        Foam::zeroGradientFvPatchScalarField::typeName
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::grainFilm::grainFilm(const fvMesh& mesh, const vector& g)
:
    gHat_(g/max(mag(g), VSMALL)),
    topDown_(cellsTopDown(mesh, gHat_)),
    thickness_(thicknessAlong(mesh, gHat_)),
    load_(loadField(mesh, "filmLoad")),
    passed_(loadField(mesh, "filmLoadPassed"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::grainFilm::correct
(
    const volScalarField& c,
    const volVectorField& f,
    const scalar c0
)
{
    const scalarField ownLoad((f.primitiveField() & gHat_)*thickness_);
    const scalarField film(neg(c.primitiveField() - c0));
    bool settled = false;
    for (label sweepi = 0; sweepi < maxSweeps && !settled; ++sweepi)
    {
        passed_.correctBoundaryConditions();
        const scalar change = sweep(ownLoad, film);
        settled = !Pstream::parRun() || returnReduce(change, maxOp<scalar>()) < converged;
    }
    if (!settled)
    {
        WarningInFunction
            << "film loads still changing after " << maxSweeps << " sweeps" << endl;
    }
    load_.correctBoundaryConditions();
    passed_.correctBoundaryConditions();
}


Foam::scalar Foam::grainFilm::sweep
(
    const scalarField& ownLoad,
    const scalarField& film
)
{
    // What the cells across the processor faces pass down, as last exchanged
    const fvBoundaryMesh& patches = load_.mesh().boundary();
    List<scalarField> across(patches.size());
    forAll(patches, patchi)
    {
        if (patches[patchi].coupled())
        {
            across[patchi] = passed_.boundaryField()[patchi].patchNeighbourField();
        }
    }
    scalar change = 0;
    forAll(topDown_, i)
    {
        const label celli = topDown_[i];
        const scalar L = max(ownLoad[celli] + loadFromAbove(celli, across), scalar(0));
        change = max(change, mag(L - load_[celli]));
        load_[celli] = L;
        passed_[celli] = film[celli] > 0.5 ? L : 0;
    }
    return change;
}


Foam::scalar Foam::grainFilm::loadFromAbove
(
    const label celli,
    const List<scalarField>& across
) const
{
    const fvMesh& mesh = load_.mesh();
    const labelUList& owner = mesh.faceOwner();
    const labelUList& neighbour = mesh.faceNeighbour();
    scalar force = 0;
    scalar area = 0;
    for (const label facei : mesh.cells()[celli])
    {
        // Outward normal of celli; a top face points against gravity
        const vector& S = mesh.faceAreas()[facei];
        const scalar up = owner[facei] == celli ? -(S & gHat_) : (S & gHat_);
        if (up <= SMALL*mag(S))
        {
            continue;
        }
        area += up;
        if (facei < mesh.nInternalFaces())
        {
            const label above = owner[facei] == celli ? neighbour[facei] : owner[facei];
            force += up*passed_[above];
            continue;
        }
        // A processor face: the load of the cell above on the other rank;
        // any other boundary (the lid) loads nothing
        const label patchi = mesh.boundaryMesh().whichPatch(facei);
        if (across[patchi].size())
        {
            force += up*across[patchi][facei - mesh.boundaryMesh()[patchi].start()];
        }
    }
    return area > 0 ? force/area : 0;
}


// ************************************************************************* //
