// The exit codes of every shadecheck command (idiff's, with its bugs fixed).
#pragma once

namespace shadecheck::cli {

enum ExitCode : int {
    exitPass = 0,
    exitWarn = 1,
    exitFail = 2,
    exitNotComparable = 3,  // images of different sizes or with no channels in common
    exitInputError = 4,     // missing or unreadable file, parse error, bad command line
    exitInternalError = 5,
};

}  // namespace shadecheck::cli
