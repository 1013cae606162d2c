// The options that choose and steer an engine (run/Engine.hpp), shared by
// `collapse run` and the campaigns so that a campaign goes to a cluster
// with the same flags as a single run.
#pragma once

#include "cli/Options.hpp"
#include "run/Engine.hpp"

#include <string>

namespace gc::cli {

class EngineOptions {
public:
    // --jobs, --ranks, --retry-failed, --progress, --engine and the SLURM options.
    void addTo(po::options_description& desc);

    // The run options, range-checked, with the engine's own defaults filled in.
    RunOptions resolve(const po::variables_map& vm) const;

private:
    RunOptions options_;
    std::string engine_ = "local";
};

}  // namespace gc::cli
