// `collapse closures ...`: the paper's closures from the command line.
#pragma once

#include "cli/Options.hpp"
#include "closures/Parameters.hpp"

namespace gc::cli::closures {

// The tau_p coefficients every closures command accepts (--n), bound to p.
void addResponseTimeOptions(po::options_description& desc,
                            gc::closures::ResponseTimeParameters& p);

int taup(const Args& args, Context& ctx);
int cr(const Args& args, Context& ctx);
int table(const Args& args, Context& ctx);
int plot(const Args& args, Context& ctx);

}  // namespace gc::cli::closures
