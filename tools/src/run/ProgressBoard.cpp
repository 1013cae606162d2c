#include "run/ProgressBoard.hpp"

#include "run/Engine.hpp"

#include <fmt/ostream.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace gc {

namespace {

constexpr const char* kPrefix = "[collapse run] ";
constexpr const char* kUpAndClear = "\x1b[1A\x1b[2K";  // cursor one line up, clear that line

}  // namespace

ProgressBoard::ProgressBoard(std::ostream& out, bool live) : out_(out), live_(live) {}

bool ProgressBoard::liveFor(const std::ostream& out) {
    if (&out != &std::cout || !::isatty(STDOUT_FILENO)) return false;
    const char* term = std::getenv("TERM");
    return !std::getenv("CI") && term && std::strcmp(term, "dumb") != 0;
}

void ProgressBoard::say(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    erase();
    fmt::print(out_, "{}{}\n", kPrefix, line);
    rows_.erase(std::remove_if(rows_.begin(), rows_.end(),
                               [&](const auto& row) { return line.rfind(row.first + ": ", 0) == 0; }),
                rows_.end());
    draw();
    out_.flush();
}

void ProgressBoard::show(const std::vector<std::pair<std::string, std::string>>& running) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!live_) {
        for (const auto& [name, dir] : running) fmt::print(out_, "{}{}: {}\n", kPrefix, name, progressLine(dir));
        out_.flush();
        return;
    }
    erase();
    rows_.clear();
    for (const auto& [name, dir] : running) {
        const RunProgress p = readProgress(dir);
        rows_.emplace_back(name, fmt::format("{}{} {}  {}", kPrefix, name, progressBar(p.fraction()),
                                             progressLine(p)));
    }
    draw();
    out_.flush();
}

void ProgressBoard::erase() {
    for (std::size_t i = 0; live_ && i < rows_.size(); ++i) out_ << kUpAndClear;
}

void ProgressBoard::draw() {
    for (const auto& row : rows_) out_ << row.second << '\n';
}

std::string progressBar(double fraction, int width) {
    const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
    const int filled = static_cast<int>(std::lround(f * width));
    return fmt::format("[{}{}] {:3.0f} %", std::string(filled, '#'), std::string(width - filled, '.'), 100 * f);
}

}  // namespace gc
