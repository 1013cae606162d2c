#include "collapseDiagnostics.H"
#include "addToRunTimeSelectionTable.H"
#include "diagnostics/ContourMetrics.hpp"
#include "uniformDimensionedFields.H"
#include "volFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(collapseDiagnostics, 0);
    addToRunTimeSelectionTable(functionObject, collapseDiagnostics, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::collapseDiagnostics::findProbeCells
(
    const dictionary& dict
)
{
    const scalar yBed = mesh_.bounds().min().y();
    const scalar zMid = 0.5*(mesh_.bounds().min().z() + mesh_.bounds().max().z());
    const scalar dy = 1e-6*mesh_.bounds().span().y();

    probeCells_.setSize(bedProbes_.size());
    forAll(bedProbes_, i)
    {
        probeCells_[i] = mesh_.findCell(point(bedProbes_[i], yBed + dy, zMid));
        if (!returnReduce(probeCells_[i] >= 0, orOp<bool>()))
        {
            FatalIOErrorInFunction(dict)
                << "bedProbes: x = " << bedProbes_[i] << " is outside the mesh "
                << mesh_.bounds() << exit(FatalIOError);
        }
    }
}


void Foam::functionObjects::collapseDiagnostics::findBeyondShares()
{
    beyondShare_.setSize(mesh_.nCells());
    forAll(beyondShare_, celli)
    {
        const boundBox box
        (
            mesh_.cells()[celli].points(mesh_.faces(), mesh_.points()),
            false  // this cell only, no parallel reduction
        );
        const scalar width = box.max().x() - box.min().x();
        beyondShare_[celli] =
            min(max((box.max().x() - solidBeyond_)/width, scalar(0)), scalar(1));
    }
}


Foam::scalar Foam::functionObjects::collapseDiagnostics::solidBeyondShare
(
    const volScalarField& c,
    const scalar solidVolume
) const
{
    return gSum(c.primitiveField()*mesh_.V()*beyondShare_)/max(solidVolume, VSMALL);
}


Foam::tmp<Foam::volScalarField>
Foam::functionObjects::collapseDiagnostics::dynamicPressure() const
{
    const volScalarField& p = lookupObject<volScalarField>(pName_);
    return p - dimensionedScalar("rhoF", dimDensity, rhoF_)*(g_ & mesh_.C());
}


std::vector<gc::diagnostics::ContourMetrics>
Foam::functionObjects::collapseDiagnostics::contours
(
    const volScalarField& c
) const
{
    List<List<vector>> samples(Pstream::nProcs());
    List<vector>& mine = samples[Pstream::myProcNo()];
    mine.setSize(c.size());
    forAll(c, celli)
    {
        mine[celli] = vector(mesh_.C()[celli].x(), mesh_.C()[celli].y(), c[celli]);
    }
    Pstream::gatherList(samples);

    std::vector<gc::diagnostics::ContourMetrics> result;
    if (!Pstream::master())
    {
        return result;
    }
    std::vector<gc::diagnostics::CellSample> cells;
    for (const List<vector>& proc : samples)
    {
        for (const vector& s : proc)
        {
            cells.push_back({s.x(), s.y(), s.z()});
        }
    }
    const scalar yTop = mesh_.bounds().max().y();
    for (const scalar level : levels_)
    {
        result.push_back(gc::diagnostics::contourMetrics(cells, level, yTop));
    }
    return result;
}


void Foam::functionObjects::collapseDiagnostics::writeProfiles
(
    const std::vector<gc::diagnostics::ContourMetrics>& metrics
)
{
    forAll(profileFiles_, i)
    {
        OFstream& os = profileFiles_[i];
        for (const auto& p : metrics[i].profile)
        {
            os  << time_.timeName() << tab << p.x << tab << p.h << nl;
        }
        os.flush();
    }
}


Foam::scalarList Foam::functionObjects::collapseDiagnostics::probeValues
(
    const volScalarField& pd
) const
{
    scalarList values(probeCells_.size(), -GREAT);
    forAll(probeCells_, i)
    {
        if (probeCells_[i] >= 0)
        {
            values[i] = pd[probeCells_[i]];
        }
    }
    Pstream::listCombineGather(values, maxEqOp<scalar>());
    return values;
}


void Foam::functionObjects::collapseDiagnostics::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Granular collapse diagnostics (SI units)");
    writeCommented(os, "Time");
    for (const scalar level : levels_)
    {
        writeTabbed(os, "H(c=" + Foam::name(level) + ")");
        writeTabbed(os, "L(c=" + Foam::name(level) + ")");
    }
    writeTabbed(os, "c_max");
    writeTabbed(os, "pd_max");
    writeTabbed(os, "pd_min");
    for (const scalar x : bedProbes_)
    {
        writeTabbed(os, "pd_bed(x=" + Foam::name(x) + ")");
    }
    writeTabbed(os, "solid_mass");
    if (hasSolidBeyond_)
    {
        writeTabbed(os, "solid_beyond(x=" + Foam::name(solidBeyond_) + ")");
    }
    os  << endl;
}


void Foam::functionObjects::collapseDiagnostics::stopAtRest
(
    const std::vector<gc::diagnostics::ContourMetrics>& metrics
)
{
    // Off on every rank alike: no history, no communication
    if (!(frontRest_.criterion().window > 0))
    {
        return;
    }
    bool atRest = false;
    if (Pstream::master())
    {
        std::vector<double> fronts;
        for (const auto& m : metrics)
        {
            fronts.push_back(m.runout);
        }
        atRest = frontRest_.add(time_.value(), fronts);
    }
    Pstream::scatter(atRest);
    if (atRest)
    {
        Info<< type() << ' ' << name() << ": the deposit is at rest at t = "
            << time_.timeName() << " s (no L moved by " << frontRest_.criterion().distance
            << " m over the last " << frontRest_.criterion().window << " s); ending the run"
            << endl;
        time_.stopAt(Time::stopAtControls::saWriteNow);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::collapseDiagnostics::collapseDiagnostics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    hasSolidBeyond_(false),
    solidBeyond_(0),
    frontRest_(gc::diagnostics::RestCriterion{}),
    g_
    (
        uniformDimensionedVectorField
        (
            IOobject
            (
                "g",
                runTime.constant(),
                mesh_,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        )
    )
{
    read(dict);
    if (Pstream::master())
    {
        writeFileHeader(file());
        profileFiles_.setSize(levels_.size());
        forAll(levels_, i)
        {
            profileFiles_.set
            (
                i,
                new OFstream(baseTimeDir()/("profile_c" + Foam::name(levels_[i]) + ".dat"))
            );
            profileFiles_[i]
                << "# Contour c = " << levels_[i]
                << ": height h [m] of each cell column at x [m]" << nl
                << "# time\tx\th" << nl;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::collapseDiagnostics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    cName_ = dict.lookupOrDefault<word>("c", "c");
    pName_ = dict.lookupOrDefault<word>("p", "p");
    rhoF_ = dict.get<scalar>("rhoF");
    rhoS_ = dict.get<scalar>("rhoS");
    levels_ = dict.lookupOrDefault<scalarList>("levels", scalarList({0.5, 0.1}));
    bedProbes_ = dict.lookupOrDefault<scalarList>("bedProbes", scalarList());
    findProbeCells(dict);
    gc::diagnostics::RestCriterion rest;
    rest.window = dict.lookupOrDefault<scalar>("restWindow", rest.window);
    rest.distance = dict.lookupOrDefault<scalar>("restDistance", rest.distance);
    if (!(rest.window >= 0) || !(rest.distance > 0))
    {
        FatalIOErrorInFunction(dict)
            << "restWindow " << rest.window << ", restDistance " << rest.distance
            << ": allowed restWindow >= 0 (0: off) and restDistance > 0"
            << exit(FatalIOError);
    }
    frontRest_ = gc::diagnostics::FrontRest(rest);
    hasSolidBeyond_ = dict.readIfPresent("solidBeyond", solidBeyond_);
    if (hasSolidBeyond_)
    {
        findBeyondShares();
    }
    return true;
}


bool Foam::functionObjects::collapseDiagnostics::execute()
{
    return true;
}


bool Foam::functionObjects::collapseDiagnostics::write()
{
    const volScalarField& c = lookupObject<volScalarField>(cName_);
    const tmp<volScalarField> tpd = dynamicPressure();

    const std::vector<gc::diagnostics::ContourMetrics> metrics = contours(c);
    const scalar cMax = gMax(c.primitiveField());
    const scalar pdMax = gMax(tpd().primitiveField());
    const scalar pdMin = gMin(tpd().primitiveField());
    const scalarList probes = probeValues(tpd());
    const scalar solidVolume = gSum(c.primitiveField()*mesh_.V());
    const scalar mass = rhoS_*solidVolume;
    const scalar beyond = hasSolidBeyond_ ? solidBeyondShare(c, solidVolume) : 0;

    if (Pstream::master())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        for (const auto& m : metrics)
        {
            os  << tab << m.height << tab << m.runout;
        }
        os  << tab << cMax << tab << pdMax << tab << pdMin;
        for (const scalar v : probes)
        {
            os  << tab << v;
        }
        os  << tab << mass;
        if (hasSolidBeyond_)
        {
            os  << tab << beyond;
        }
        os  << endl;
        writeProfiles(metrics);
    }
    stopAtRest(metrics);
    return true;
}


// ************************************************************************* //
