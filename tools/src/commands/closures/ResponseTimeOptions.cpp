#include "commands/closures/ClosuresCommands.hpp"

namespace gc::cli::closures {

void addResponseTimeOptions(po::options_description& desc,
                            gc::closures::ResponseTimeParameters& p) {
    desc.add_options()("n", po::value(&p.n)->default_value(p.n),
                       "Richardson-Zaki exponent (Eq. (20)), > 0");
}

}  // namespace gc::cli::closures
