// `collapse report` on a synthetic run and the real experiments.
#include "SyntheticRun.hpp"
#include "app/Collapse.hpp"
#include "common/Process.hpp"
#include "common/Table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(Report, MarkdownHtmlAndFiguresFromTheRun) {
    if (!gc::programAvailable("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
    const std::string experiments = GC_REFERENCE_DATA_DIR;
    if (!fs::is_directory(experiments)) GTEST_SKIP() << "no reference data at " << experiments;
    const fs::path run = gc::test::syntheticRun("report");
    const fs::path out = fs::path(::testing::TempDir()) / "gc-report";
    fs::remove_all(out);
    std::ostringstream o, e;
    gc::cli::Context ctx{o, e};
    ASSERT_EQ(gc::cli::run({"report", run.string(), "--packing", "loose", "--experiments", experiments,
                            "--out", out.string()},
                           ctx),
              0)
        << e.str();
    const std::string md = gc::readTextFile(out / "report.md");
    EXPECT_NE(md.find("2 mm grid (150 x 50 cells of 0.002 m), tau_p model c1 (Eq. (C.1)), turbulence laminar, "
                      "to t = 1.32 s; run state: pending."),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| paper_L@0.66 | 10.00 cm | 11.10 cm | 9.91 % | - | report |"), std::string::npos) << md;
    EXPECT_NE(md.find("![free surface at t = 0.66 s](gc-run-report_profile_0.66s.png)"), std::string::npos) << md;
    const std::string html = gc::readTextFile(out / "report.html");
    EXPECT_NE(html.find("<table>"), std::string::npos);
    EXPECT_NE(html.find("<img src=\"gc-run-report_front.png\">"), std::string::npos) << html;
    for (const char* png : {"gc-run-report_profile_0.66s.png", "gc-run-report_front.png",
                            "gc-run-report_c_max.png", "gc-run-report_pd_extremes.png"}) {
        std::ifstream is(out / png, std::ios::binary);
        char magic[4] = {};
        is.read(magic, 4);
        EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
    }
}

TEST(Report, DenseRunsPlotTheirDilationOnALogTimeAxis) {
    if (!gc::programAvailable("gnuplot")) GTEST_SKIP() << "gnuplot not installed";
    const std::string experiments = GC_REFERENCE_DATA_DIR;
    if (!fs::is_directory(experiments)) GTEST_SKIP() << "no reference data at " << experiments;
    const fs::path run = gc::test::syntheticRun("report-dense");
    for (const std::string packing : {"dense", "loose"}) {
        const fs::path out = fs::path(::testing::TempDir()) / ("gc-report-" + packing);
        fs::remove_all(out);
        std::ostringstream o, e;
        gc::cli::Context ctx{o, e};
        ASSERT_EQ(gc::cli::run({"report", run.string(), "--packing", packing, "--experiments",
                                experiments, "--out", out.string()},
                               ctx),
                  0)
            << e.str();
        const bool logTime = packing == "dense";
        for (const char* slug : {"c_max", "pd_extremes"}) {
            const std::string script = gc::readTextFile(out / ("gc-run-report-dense_" + std::string(slug) + ".gp"));
            EXPECT_EQ(script.find("set logscale x") != std::string::npos, logTime) << packing << " " << slug;
        }
        const std::string bed = gc::readTextFile(out / "gc-run-report-dense_pd_bed_2cm.gp");
        EXPECT_EQ(bed.find("set logscale x"), std::string::npos) << packing;
    }
}
