#include "packingPimpleControl.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::packingPimpleControl::readQuietControls()
{
    // After pimpleControl::read(): nCorrPIMPLE_ is the dictionary's count
    const dictionary& pimpleDict = dict();
    if (!pimpleDict.found("nQuietOuterCorrectors"))
    {
        nQuietCorr_ = nCorrPIMPLE_;
        quietDeltaC_ = 0;
        return;
    }
    nQuietCorr_ = pimpleDict.get<label>("nQuietOuterCorrectors");
    if (nQuietCorr_ < 1)
    {
        FatalIOErrorInFunction(pimpleDict)
            << "nQuietOuterCorrectors " << nQuietCorr_ << ": allowed 1 or more"
            << exit(FatalIOError);
    }
    quietDeltaC_ = pimpleDict.get<scalar>("quietDeltaC");
    if (quietDeltaC_ <= 0 || quietDeltaC_ >= 1)
    {
        FatalIOErrorInFunction(pimpleDict)
            << "quietDeltaC " << quietDeltaC_ << ": allowed 0 < quietDeltaC < 1"
            << exit(FatalIOError);
    }
}


void Foam::packingPimpleControl::readPredictorControls()
{
    const dictionary& pimpleDict = dict();
    const word residual(pimpleDict.getOrDefault<word>("predictorResidual", "cell"));
    if (residual == "cell")
    {
        faceResidualShare_ = 0;
        return;
    }
    if (residual != "face")
    {
        FatalIOErrorInFunction(pimpleDict)
            << "predictorResidual " << residual << ": allowed cell or face"
            << exit(FatalIOError);
    }
    faceResidualShare_ = pimpleDict.get<scalar>("predictorRelaxation");
    if (faceResidualShare_ <= 0 || faceResidualShare_ > 1)
    {
        FatalIOErrorInFunction(pimpleDict)
            << "predictorRelaxation " << faceResidualShare_
            << ": allowed 0 < predictorRelaxation <= 1"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

bool Foam::packingPimpleControl::read()
{
    pimpleControl::read();
    readQuietControls();
    readPredictorControls();
    if (quiet_)
    {
        nCorrPIMPLE_ = nQuietCorr_;
    }
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::packingPimpleControl::packingPimpleControl(fvMesh& mesh)
:
    pimpleControl(mesh, "PIMPLE"),
    nQuietCorr_(nCorrPIMPLE_),
    quietDeltaC_(0),
    startTimeIndex_(mesh.time().timeIndex()),
    quiet_(false),
    faceResidualShare_(0)
{
    readQuietControls();
    readPredictorControls();
    if (quietDeltaC_ > 0)
    {
        Info<< "PIMPLE: " << nQuietCorr_ << " outer correctors in a step after"
            << " one in which the dense packing changed by less than "
            << quietDeltaC_ << nl << endl;
    }
    if (faceResidualShare_ > 0)
    {
        Info<< "PIMPLE: the mixture predictor takes " << faceResidualShare_
            << " of the face system's residual" << nl << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::packingPimpleControl::setDenseChange(const scalar denseDeltaC)
{
    quiet_ =
        quietDeltaC_ > 0
     && mesh_.time().timeIndex() > startTimeIndex_
     && denseDeltaC < quietDeltaC_;
}


// ************************************************************************* //
