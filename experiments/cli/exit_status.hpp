#pragma once
// The one place where an exception escaping a command becomes an exit status (exit_codes.hpp) and
// one line on stderr: a command never ends in std::terminate.
//
//   2 (refused input): ConfigError (bad or unreadable files, keys, values), InvalidCommand and
//     every other std::invalid_argument (OptionError, a refused option combination),
//     OutputFolderRefused (an --out that cannot be a folder);
//   1 (the run failed): everything else (NumericalError, SimulationDiverged, I/O, plotting,
//     std::bad_alloc, and exceptions that are not std::exception at all).

#include <functional>
#include <ostream>
#include <string>

namespace pedilab {

// The exit status of an exception (rethrown from std::current_exception()) and its message.
struct ExitReport {
  int status;
  // One line (embedded line breaks folded into "; "); a refused robot's, one line per problem.
  std::string message;
};
ExitReport report_current_exception();

// `text` on one line: line breaks folded into "; ", trailing separators dropped.
std::string one_line(std::string text);

// Runs `command` and returns its exit status; an escaping exception is reported as
// "<prefix>: <message>" on `err` (unless it is a refusal and `report_refusals` is false: the other
// MPI ranks, which refuse the same input as rank 0) and mapped as above.
int run_guarded(const std::string& prefix, std::ostream& err, const std::function<int()>& command,
                bool report_refusals = true);

}  // namespace pedilab
