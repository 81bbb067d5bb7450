// The two commands of tavs-profile. Each parses its own arguments and returns the exit code:
// 0 success, 2 bad arguments or input, 1 runtime failure, 130 interrupted by Ctrl-C (partial output written).
#pragma once

namespace tavs::profile {

int profileCommand(int argc, char** argv);
int sweepCommand(int argc, char** argv);  // argv[0] is "tavs-profile sweep"

}  // namespace tavs::profile
