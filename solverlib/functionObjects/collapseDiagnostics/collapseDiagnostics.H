/*---------------------------------------------------------------------------*\
  granular-collapse: two-phase granular flow for OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::collapseDiagnostics

Description
    Diagnostics of a granular column collapse, written as one table row per
    write: height H and runout L of concentration contours (c = 0.5 is the
    definition of Tables 3 and 4 of Lee & Huang, c = 0.1 the visible front),
    the maximum concentration c_max (contractancy and dilatancy, Fig. 8),
    the extremes of the dynamic pore pressure p_d = p - rho_f g.x (Figs. 4,
    12), p_d at bed probes, the solid mass rho_s sum(c V) and, if solidBeyond
    is given, the share of the solid volume beyond that x (the grains that
    have left the column; cells straddling it count by the part of their
    width beyond it). Parallel-safe:
    cells are gathered to the master for the contours, the rest is reduced.

    The contour algorithm is gc::diagnostics::contourMetrics (plain C++,
    shared with offline extraction): it needs a mesh of vertical cell
    columns, as blockMesh makes.

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        collapse
        {
            type            collapseDiagnostics;
            libs            ("/path/to/libgranularCollapseFunctionObjects.so");
            writeControl    adjustableRunTime;
            writeInterval   0.01;

            c               c;          // concentration field
            p               p;          // pore pressure field (total) [Pa]
            rhoF            1010;       // fluid density [kg/m3]
            rhoS            2500;       // grain density [kg/m3]
            levels          (0.5 0.1);  // contours for H and L
            bedProbes       (0.02 0.05 0.1);  // x [m] of pressure probes on the bed
            solidBeyond     0.065;      // optional: x [m] of the shed share
            restWindow      2;          // optional: end the run once no L has
            restDistance    0.001;      // moved by 1 mm over 2 s (0: off)
        }
    }
    \endverbatim
    Output: postProcessing/<name>/<startTime>/collapseDiagnostics.dat, and
    profile_c<level>.dat with the contour height h(x) of every column at
    every write (rows: time x h); g comes from constant/g.

    With restWindow > 0 the run ends, its fields written, at the first write
    at which no level's L has moved by restDistance over the last
    restWindow seconds (gc::diagnostics::FrontRest): a deposit at rest.

SourceFiles
    collapseDiagnostics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_collapseDiagnostics_H
#define functionObjects_collapseDiagnostics_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFieldsFwd.H"
#include "dimensionedVector.H"
#include "OFstream.H"
#include "PtrList.H"
#include "diagnostics/ContourMetrics.hpp"
#include "diagnostics/FrontRest.hpp"

#include <vector>

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                    Class collapseDiagnostics Declaration
\*---------------------------------------------------------------------------*/

class collapseDiagnostics
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        word cName_;
        word pName_;
        scalar rhoF_;
        scalar rhoS_;
        scalarList levels_;
        scalarList bedProbes_;

        //- x beyond which the solid counts as shed (solidBeyond), if given
        bool hasSolidBeyond_;
        scalar solidBeyond_;

        //- Share of each cell's width beyond solidBeyond_ (0 to 1)
        scalarField beyondShare_;

        //- Gravity from constant/g, read once
        dimensionedVector g_;

        //- Cell of each bed probe on this processor (-1 elsewhere)
        labelList probeCells_;

        //- One file of profiles h(x) per level (master only)
        PtrList<OFstream> profileFiles_;

        //- The fronts' history, to end the run once they stand (master only)
        gc::diagnostics::FrontRest frontRest_;


    // Private Member Functions

        //- Cells of the bed probes; FatalIOError for a probe outside the mesh
        void findProbeCells(const dictionary& dict);

        //- Dynamic pore pressure p - rho_f g.x
        tmp<volScalarField> dynamicPressure() const;

        //- H, L and h(x) of every level (on the master; empty elsewhere)
        std::vector<gc::diagnostics::ContourMetrics> contours
        (
            const volScalarField& c
        ) const;

        //- Appends the profiles h(x) of this write (master only)
        void writeProfiles
        (
            const std::vector<gc::diagnostics::ContourMetrics>& metrics
        );

        //- Share of each cell's x-extent beyond solidBeyond_
        void findBeyondShares();

        //- Share of the solid volume beyond solidBeyond_, given the total
        scalar solidBeyondShare
        (
            const volScalarField& c,
            const scalar solidVolume
        ) const;

        //- p_d at the probes, from whichever processor holds each one
        scalarList probeValues(const volScalarField& pd) const;

        void writeFileHeader(Ostream& os);

        //- Ends the run, written, once every level's L has stood for
        //- restWindow (on all ranks, from the master's contours)
        void stopAtRest(const std::vector<gc::diagnostics::ContourMetrics>& metrics);

        collapseDiagnostics(const collapseDiagnostics&) = delete;
        void operator=(const collapseDiagnostics&) = delete;


public:

    //- Runtime type information
    TypeName("collapseDiagnostics");


    // Constructors

        collapseDiagnostics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~collapseDiagnostics() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Nothing to do between writes
        virtual bool execute();

        //- Computes and writes one row
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
