// The table of a case spec's keys: each key described once, its default in
// its range, carried by the generated case, and read by the solver where
// the solver's dictionary holds it.
#include "casegen/CaseWriter.hpp"
#include "spec/CaseSpec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const fs::path kSource(GC_SOURCE_DIR);

fs::path emptySpec() {
    const fs::path dir = fs::path(::testing::TempDir()) / "gc-spec-keys";
    fs::create_directories(dir);
    std::ofstream(dir / "empty.ini") << "";
    return dir / "empty.ini";
}

// Every source file of the solver and its libraries, in one text.
std::string solverSources() {
    std::string text;
    for (const auto& f : fs::recursive_directory_iterator(kSource / "solverlib")) {
        const auto ext = f.path().extension();
        if (ext != ".C" && ext != ".H" && ext != ".cpp" && ext != ".hpp") continue;
        std::ifstream in(f.path());
        text += std::string(std::istreambuf_iterator<char>(in), {});
    }
    return text;
}

// "granularProperties" -> "constant/granularProperties", "0/c" -> "0/c".
const std::string* caseFile(const std::map<std::string, std::string>& files, const std::string& name) {
    for (const auto& [path, text] : files) {
        if (path == name || (path.size() > name.size() && path.compare(path.size() - name.size(), name.size(), name) == 0 &&
                             path[path.size() - name.size() - 1] == '/')) {
            return &text;
        }
    }
    return nullptr;
}

}  // namespace

TEST(SpecKeys, EachKeyOnceSnakeCaseDescribedWithAType) {
    std::set<std::string> names;
    const std::regex form(R"([a-z_]+\.[A-Za-z0-9_]+)");
    const std::regex camel("[a-z][A-Z]");
    const std::set<std::string> types{"number", "integer", "switch", "choice", "text", "list"};
    for (const auto& k : gc::specKeys()) {
        EXPECT_TRUE(names.insert(k.name).second) << k.name << " twice";
        EXPECT_TRUE(std::regex_match(k.name, form)) << k.name;
        EXPECT_FALSE(std::regex_search(k.name, camel)) << k.name << " is not snake_case";
        EXPECT_TRUE(types.count(k.type)) << k.name << ": " << k.type;
        EXPECT_FALSE(k.meaning.empty()) << k.name;
        EXPECT_FALSE(k.allowed.empty()) << k.name;
        EXPECT_FALSE(k.defaultValue.empty()) << k.name;
    }
    EXPECT_GE(names.size(), 50u);
}

TEST(SpecKeys, EveryDefaultLiesInItsRange) {
    // An empty spec takes every default, and is checked as any spec is
    const gc::CaseSpec defaults = gc::readCaseSpec(emptySpec(), {});
    for (const auto& k : gc::specKeys()) {
        if (k.type == "list") continue;  // a list is not one --set value
        EXPECT_NO_THROW(gc::readCaseSpec(emptySpec(), {k.name + "=" + k.defaultValue})) << k.name;
        if (k.type == "number" || k.type == "integer" || k.type == "switch") {
            EXPECT_DOUBLE_EQ(gc::specValue(defaults, k.name), std::stod(k.defaultValue)) << k.name;
        }
    }
}

TEST(SpecKeys, TheAllowedRangeIsTheOneErrorsState) {
    // A key the closures check, one checked against another key, one the spec checks
    const std::map<std::string, std::string> outOfRange{
        {"model.c_c", "0.7"}, {"regularisation.c_gap", "0.6"}, {"time.max_co", "-5"}};
    for (const auto& k : gc::specKeys()) {
        const auto bad = outOfRange.find(k.name);
        if (bad == outOfRange.end()) continue;
        try {
            gc::readCaseSpec(emptySpec(), {k.name + "=" + bad->second});
            ADD_FAILURE() << k.name << " = " << bad->second << " accepted";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find(k.allowed), std::string::npos) << e.what() << " vs " << k.allowed;
        }
    }
}

TEST(SpecKeys, TheCaseCarriesEachKeyAndTheSolverReadsItsOwn) {
    const auto spec = gc::readCaseSpec(kSource / "cases" / "case2-loose.ini",
                                       {"turbulence.model=LaunderSharma", "time.quiet_outer_correctors=1"});
    const auto files = gc::caseFiles(spec);
    const std::string sources = solverSources();
    for (const auto& k : gc::specKeys()) {
        if (k.entry.empty()) continue;
        const auto colon = k.entry.find(": ");
        ASSERT_NE(colon, std::string::npos) << k.name << ": " << k.entry;
        const std::string file = k.entry.substr(0, colon);
        const std::string keyword = k.entry.substr(colon + 2);
        const std::string* text = caseFile(files, file);
        ASSERT_NE(text, nullptr) << k.name << ": no " << file << " in the case";
        EXPECT_NE(text->find(keyword), std::string::npos) << k.name << ": " << keyword << " not in " << file;
        if (file == "granularProperties") {
            EXPECT_NE(sources.find("\"" + keyword + "\""), std::string::npos)
                << k.name << ": the solver does not read '" << keyword << "'";
        }
    }
}
