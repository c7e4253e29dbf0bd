/// @file stop_signals.hpp
/// @brief SIGINT and SIGTERM stop loci cleanly: the temporary file being written is removed,
/// the workers of `-j` are passed the signal, and the process ends by that signal (so a shell
/// sees 130 or 143). Finished outputs are whole: each was renamed into place complete.
#pragma once

#include <sys/types.h>

namespace loci {

/// Installs the handlers; call once, before any output is written or worker forked.
void installStopHandlers();

/// Passes a stop to `pid` as well (a worker of `-j`); at most 64.
void addWorkerToStop(pid_t pid);

/// Forgets the workers (in a newly forked worker, which has none).
void forgetWorkersToStop();

}  // namespace loci
