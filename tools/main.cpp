// collapse: the granular-collapse command line. Everything happens in the
// library; this only hands over the arguments and the streams.
#include "app/Collapse.hpp"

#include <iostream>

int main(int argc, char** argv) {
    gc::cli::Context ctx{std::cout, std::cerr};
    return gc::cli::run(gc::cli::Args(argv + 1, argv + argc), ctx);
}
