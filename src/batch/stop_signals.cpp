/// @file stop_signals.cpp
#include "batch/stop_signals.hpp"

#include <signal.h>

#include <csignal>

#include "io/atomic_file.hpp"

namespace loci {
namespace {

constexpr int kMaxWorkers = 64;
pid_t workers[kMaxWorkers];
volatile std::sig_atomic_t workerCount = 0;

// Async-signal-safe only: unlink, kill, signal, raise.
void onStop(int signal) {
  removePendingTemporary();
  for (int k = 0; k < workerCount; ++k) kill(workers[k], signal);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStop;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  for (int signal : {SIGINT, SIGTERM}) {
    // A signal ignored from the start stays ignored: a shell starts background jobs with
    // SIGINT ignored, so that Ctrl-C in the terminal leaves them running (as nohup does).
    struct sigaction inherited {};
    if (sigaction(signal, nullptr, &inherited) == 0 && inherited.sa_handler == SIG_IGN) continue;
    sigaction(signal, &action, nullptr);
  }
}

void addWorkerToStop(pid_t pid) {
  if (workerCount < kMaxWorkers) {
    workers[workerCount] = pid;
    workerCount = workerCount + 1;
  }
}

void forgetWorkersToStop() {
  workerCount = 0;
}

}  // namespace loci
