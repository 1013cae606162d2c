// A spec fuzzer: a few hundred mutations of a Table 2 spec (lines dropped,
// duplicated or swapped, keys misspelled, values empty, non-numeric, NaN,
// infinite, negative, huge, of the wrong type, INI syntax broken, sections
// lost) through `collapse generate`. Each either writes a whole case or is
// refused with exit status 3 naming the spec file, and a refused one leaves
// nothing behind: no case directory, no staging directory. The mutations
// are drawn from a fixed seed, so a failure reproduces. Whether OpenFOAM
// reads the written cases is cli.generate.fuzzedCasesParse.
#include "app/Collapse.hpp"
#include "common/Errors.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream is(text);
    for (std::string line; std::getline(is, line);) out.push_back(line);
    return out;
}

std::string joined(const std::vector<std::string>& ls) {
    std::string text;
    for (const auto& l : ls) text += l + "\n";
    return text;
}

// The lines that set a key: "key = value  # comment".
std::vector<std::size_t> keyLines(const std::vector<std::string>& ls) {
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < ls.size(); ++i) {
        if (ls[i].find('=') != std::string::npos && ls[i].front() != '#') at.push_back(i);
    }
    return at;
}

const std::vector<std::string> kBadValues{
    "", "abc", "nan", "NaN", "inf", "-inf", "-1", "1e308", "1e-308", "0", "0x10", "1,5",
    "3 4", "true", "1e", "--", "0.0.1", "1e400", "-0", "  "};

// One mutation of the spec's lines, described for the failure message.
std::string mutate(std::vector<std::string>& ls, std::mt19937& rng) {
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    const auto keys = keyLines(ls);
    const std::size_t k = keys[pick(keys.size())];
    switch (pick(8)) {
        case 0:
            ls.erase(ls.begin() + static_cast<long>(k));
            return "dropped a key line";
        case 1:
            ls.insert(ls.begin() + static_cast<long>(k), ls[k]);
            return "duplicated '" + ls[k] + "'";
        case 2: {
            std::string& l = ls[k];
            l[pick(l.find('='))] = "xqz_"[pick(4)];
            return "misspelled into '" + l + "'";
        }
        case 3: {
            const std::string value = kBadValues[pick(kBadValues.size())];
            ls[k] = ls[k].substr(0, ls[k].find('=') + 1) + " " + value;
            return "value set to '" + value + "' in '" + ls[k] + "'";
        }
        case 4:
            ls[k].erase(ls[k].find('='), 1);
            return "no '=' in '" + ls[k] + "'";
        case 5: {
            for (auto& l : ls) {
                if (!l.empty() && l.front() == '[') {
                    l = pick(2) ? l.substr(1) : "";
                    return "a section header broken or removed";
                }
            }
            return "nothing";
        }
        case 6: {
            const std::size_t other = keys[pick(keys.size())];
            std::swap(ls[k], ls[other]);
            return "swapped two key lines";
        }
        default:
            ls.insert(ls.begin() + static_cast<long>(pick(ls.size())), "[" + std::string(1, "abc"[pick(3)]));
            return "an unclosed section header";
    }
}

}  // namespace

TEST(SpecFuzz, EveryMutatedSpecIsWrittenWholeOrRefusedByNameWithNothingLeft) {
    std::ifstream in(fs::path(GC_SOURCE_DIR) / "cases/case3-dense.ini");
    std::stringstream text;
    text << in.rdbuf();
    const auto base = lines(text.str());
    // GC_SPEC_FUZZ_DIR keeps the cases where cli.generate.fuzzedCasesParse
    // reads every written one with foamDictionary
    const char* keep = std::getenv("GC_SPEC_FUZZ_DIR");
    const fs::path work = keep ? fs::path(keep) : fs::path(::testing::TempDir()) / "gc-spec-fuzz";
    fs::remove_all(work);
    fs::create_directories(work);
    std::mt19937 rng(20261218);
    int written = 0, refused = 0;
    for (int i = 0; i < 300; ++i) {
        auto ls = base;
        std::string what = mutate(ls, rng);
        if (i % 3 == 0) what += "; " + mutate(ls, rng);
        const fs::path spec = work / ("spec" + std::to_string(i) + ".ini");
        std::ofstream(spec) << joined(ls);
        const fs::path out = work / ("case" + std::to_string(i));
        std::ostringstream o, e;
        gc::cli::Context ctx{o, e};
        const int code = gc::cli::run({"generate", spec.string(), "--out", out.string()}, ctx);
        const std::string context = "mutation " + std::to_string(i) + " (" + what + "): " + e.str();
        if (code == 0) {
            ++written;
            EXPECT_TRUE(fs::exists(out / "system/controlDict")) << context;
            EXPECT_TRUE(fs::exists(out / "case-spec.ini")) << context;
        } else {
            ++refused;
            EXPECT_EQ(code, static_cast<int>(gc::ExitCode::InvalidInput)) << context;
            EXPECT_NE(e.str().find(spec.filename().string()), std::string::npos) << context;
            EXPECT_FALSE(fs::exists(out)) << context;
        }
        EXPECT_FALSE(fs::exists(out.string() + ".tmp")) << context;
    }
    // Both outcomes are exercised, or the fuzzer tests nothing
    EXPECT_GT(written, 10);
    EXPECT_GT(refused, 100);
}
