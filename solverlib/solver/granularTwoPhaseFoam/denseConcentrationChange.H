// Largest change of c over the last time step where the packing stayed
// dense (c > c_o before and after it): the third time-step limit (maxDeltaC,
// setPhaseDeltaT.H). A dense column at c_i = 0.58 starts with an elastic
// pressure some 700 times its overburden (Eq. (13)) and dilates explosively;
// the outer loop lags its fluxes by an iteration, so in that transient the
// step, not the Courant number, decides whether a packed row is pushed
// past c_c (docs/numerics.md, "Time step"). Cells crossing c_o are left
// out: a front filling or emptying a cell is the Courant number's business.

scalar denseDeltaC = 0;
{
    const scalarField& cNew = c.primitiveField();
    const scalarField& cOld = c.oldTime().primitiveField();
    denseDeltaC = gMax
    (
        pos(min(cNew, cOld) - c0)*mag(cNew - cOld)
    );
}

Info<< "Dense solid fraction change over the last step: " << denseDeltaC
    << endl;
