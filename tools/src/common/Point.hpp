// A point of a curve: a measured series, a time series of a run, a profile.
// Its own header, so that the results and the validation stages share it
// without one including the other.
#pragma once

namespace gc {

struct Point {
    double x;
    double y;
};

}  // namespace gc
