#include "cli/ArgumentFiles.hpp"

#include "common/Errors.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace gc::cli {

namespace {

bool isArgumentFile(const std::string& arg) { return arg.size() > 1 && arg.front() == '@'; }

void appendWordsOf(const std::string& path, Args& out) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("argument file '{}' cannot be read", path));
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string word;
        if (!(words >> word) || word.front() == '#') continue;
        do {
            if (isArgumentFile(word))
                throw InputError(fmt::format("argument file '{}', line {}: '{}' names another argument "
                                             "file; write its arguments here instead",
                                             path, number, word));
            out.push_back(word);
        } while (words >> word);
    }
}

}  // namespace

Args expandArgumentFiles(const Args& args) {
    Args out;
    for (const auto& arg : args) {
        if (isArgumentFile(arg))
            appendWordsOf(arg.substr(1), out);
        else
            out.push_back(arg);
    }
    return out;
}

}  // namespace gc::cli
