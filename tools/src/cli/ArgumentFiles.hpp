// Argument files: "@FILE" on any command line stands for the arguments
// written in FILE, so that a set of options (the settings of a study, a
// cluster's engine options) is named once and reused, as with gcc's @file.
#pragma once

#include "cli/Command.hpp"

namespace gc::cli {

// args with every "@FILE" replaced, in place, by FILE's arguments: the
// words of its lines, split at white space; blank lines and lines starting
// with '#' are skipped. A relative FILE is read from the working directory.
// Throws InputError naming the file (and the line) when it cannot be read
// or names another argument file.
Args expandArgumentFiles(const Args& args);

}  // namespace gc::cli
