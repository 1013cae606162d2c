// What the engines print while runs go on: one line per running case,
// redrawn in place on a terminal (with a bar), and plain lines, one per
// report, when the output is a file or a CI log, so logs stay greppable.
#pragma once

#include <iosfwd>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace gc {

class ProgressBoard {
public:
    // live: redraw the running cases' lines in place (a terminal).
    ProgressBoard(std::ostream& out, bool live);

    // True for standard output on a terminal, unless TERM is dumb or CI is set.
    static bool liveFor(const std::ostream& out);

    // A line that stays: started, done, failed. Thread-safe. A line about a
    // case ("name: ...") takes that case's row off the board until the next show.
    void say(const std::string& line);

    // The running cases' progress, as (case name, case directory) pairs;
    // an empty list clears the board. Thread-safe.
    void show(const std::vector<std::pair<std::string, std::string>>& running);

private:
    void erase();
    void draw();

    std::ostream& out_;
    const bool live_;
    std::mutex mutex_;
    std::vector<std::pair<std::string, std::string>> rows_;  // (case, line) below the lasting lines (live only)
};

// "[#########...........]  45 %": the part of the simulated time done.
std::string progressBar(double fraction, int width = 20);

}  // namespace gc
