// A run directory with known output, written by hand for the pipeline tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace gc::test {

inline const char* kHeader =
    "# Granular collapse diagnostics (SI units)\n"
    "# Time        \tH(c=0.5)      \tL(c=0.5)      \tH(c=0.1)      \tL(c=0.1)      \tc_max\tpd_max"
    "\tpd_min\tpd_bed(x=0.02)\tsolid_mass\n";

// A run whose L(c=0.5) at 0.66 s is 0.1 m (paper: 0.111) and H 0.033 (paper: 0.033).
inline std::filesystem::path syntheticRun(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(::testing::TempDir()) / ("gc-run-" + name);
    fs::remove_all(dir);
    const fs::path out = dir / "postProcessing/collapse/0";
    fs::create_directories(out);
    std::ofstream(out / "collapseDiagnostics.dat")
        << kHeader << "0.01\t0.048\t0.06\t0.05\t0.062\t0.553\t250\t-40\t230\t1\n"
        << "0.66\t0.033\t0.10\t0.04\t0.16\t0.554\t200\t-20\t180\t1\n";
    std::ofstream(out / "profile_c0.5.dat")
        << "# c = 0.5\n0.01\t0.0\t0.048\n0.01\t0.1\t0.0\n0.66\t0.0\t0.03\n0.66\t0.1\t0.01\n";
    std::ofstream(dir / "case-spec.ini") << "case.name = synthetic\ntau_p.model = c1\nmodel.K = 100000000\n";
    std::ofstream(dir / "log.solver") << "Build  : OPENFOAM=1912 patch=200626\n\nTime = 0.01\n\nTime = 0.66\n";
    return dir;
}

}  // namespace gc::test
