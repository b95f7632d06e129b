#pragma once
// Exit codes of the pedilab CLI.

namespace pedilab {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;    // the run failed (numerical error, solver failure, I/O)
inline constexpr int kExitBadInput = 2;   // the input was refused (bad file, key or value)

}  // namespace pedilab
