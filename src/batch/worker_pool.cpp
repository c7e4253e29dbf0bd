/// @file worker_pool.cpp
#include "batch/worker_pool.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkPolyData.h>

#include "batch/figure_order.hpp"
#include "batch/huge_page_heap.hpp"
#include "batch/stop_signals.hpp"
#include "io/atomic_file.hpp"
#include "render/encode.hpp"
#include "render/figure.hpp"
#include "render/offscreen_window.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;

/// Writes a drawn figure's files (outputFiles): the .vti, .vtp and .csv with --data, then the
/// figure in each format.
void writeOutputs(const Scene& scene, const Figure& figure, const BatchOutputs& options) {
  // Every file encoded first, then each written: a figure that cannot be encoded in one format
  // leaves none of its files changed.
  std::vector<std::pair<fs::path, std::string>> encoded;
  for (const fs::path& file : outputFiles(scene, options)) {
    const std::string extension = file.extension().string();
    encoded.emplace_back(file, extension == ".vti"   ? encodeVti(figure.fields)
                               : extension == ".vtp" ? encodeVtp(figure.curves)
                               : extension == ".csv" ? encodeCurvesCsv(figure.curves)
                               : extension == ".pdf" ? encodePdf(*figure.page)
                               : extension == ".svg"
                                   ? encodeSvg(*figure.page)
                                   : encodePng(figure.image, provenanceOf(scene)));
  }
  for (const auto& [file, bytes] : encoded) writeFileAtomically(file, bytes);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Draws the scenes `indices` in one window, one after another, and writes each figure's files
/// on a second thread while the next one is drawn; calls report(outcome) once a figure's files
/// are written (or it failed).
void renderSequence(const std::vector<Scene>& scenes, const std::vector<std::size_t>& indices,
                    const BatchOutputs& options, const OutcomeReport& report) {
  keepAHugePageHeap();  // in the process that draws
  OffscreenWindow window;
  // The figure whose files are being written: its outcome, start, and the writing's result.
  SceneOutcome pending;
  std::chrono::steady_clock::time_point pendingStart;
  std::future<std::string> written;  // the error, or empty
  const auto settle = [&] {
    if (!written.valid()) return;
    pending.message = written.get();
    pending.ok = pending.message.empty();
    pending.seconds = secondsSince(pendingStart);
    report(pending);
  };
  for (std::size_t k : indices) {
    const auto start = std::chrono::steady_clock::now();
    SceneOutcome outcome{k, false, 0, "", {}};
    std::shared_ptr<Figure> figure;
    try {
      figure = std::make_shared<Figure>(computeFigure(scenes[k]));
      renderFigure(scenes[k], *figure, window, options.vectors());
    } catch (const std::exception& e) {
      outcome.message = e.what();
      figure.reset();
    }
    settle();  // the previous figure's files, written meanwhile
    if (!figure) {
      outcome.seconds = secondsSince(start);
      report(outcome);
      continue;
    }
    // The writing thread holds only what writeOutputs needs: without --data, the figure's
    // sampled grid, fields and curves are let go of now (with it, the fields' arrays read the
    // sampled grid in place).
    if (!options.dataDir) {
      figure->fields = nullptr;  // first: its arrays read the sampled grid
      figure->curves = nullptr;
      figure->sampled = {};
    }
    outcome.notes = figure->notes;
    pending = outcome;
    pendingStart = start;
    written = std::async(std::launch::async, [&scene = scenes[k], figure, &options] {
      try {
        writeOutputs(scene, *figure, options);
        return std::string();
      } catch (const std::exception& e) {
        return std::string(e.what());
      }
    });
  }
  settle();
}

/// Text for one field of a line over the pipe: newlines, tabs and unit separators flattened.
std::string flattened(std::string text) {
  for (char& ch : text)
    if (ch == '\n' || ch == '\t' || ch == '\x1f') ch = ' ';
  return text;
}

/// One line per outcome, over a pipe: index, ok, seconds, message, then the notes, each after
/// a unit separator (0x1F).
std::string serialise(const SceneOutcome& o) {
  std::ostringstream s;
  s.precision(17);
  s << o.index << '\t' << o.ok << '\t' << o.seconds << '\t' << flattened(o.message);
  for (const std::string& note : o.notes) s << '\x1f' << flattened(note);
  s << '\n';
  return s.str();
}

std::optional<SceneOutcome> deserialise(const std::string& line) {
  std::istringstream s(line);
  SceneOutcome o;
  if (!(s >> o.index >> o.ok >> o.seconds)) return std::nullopt;
  s.get();
  std::string rest;
  std::getline(s, rest);
  std::size_t at = rest.find('\x1f');
  o.message = rest.substr(0, at);
  while (at != std::string::npos) {
    const std::size_t next = rest.find('\x1f', at + 1);
    o.notes.push_back(rest.substr(at + 1, next == std::string::npos ? next : next - at - 1));
    at = next;
  }
  return o;
}

}  // namespace

std::vector<fs::path> outputFiles(const Scene& scene, const BatchOutputs& outputs) {
  std::vector<fs::path> files;
  if (outputs.dataDir) {
    for (const char* extension : {".vti", ".vtp"})
      files.push_back(fs::path(*outputs.dataDir) / (scene.name + extension));
    if (kindOf(scene.domain) == DomainKind::Plane)  // a volume's .vtp holds surfaces
      files.push_back(fs::path(*outputs.dataDir) / (scene.name + ".csv"));
  }
  for (const std::string& format : outputs.formats)
    files.push_back(fs::path(outputs.outputDir) / (scene.name + "." + format));
  return files;
}

bool BatchOutputs::vectors() const {
  return std::find(formats.begin(), formats.end(), "pdf") != formats.end() ||
         std::find(formats.begin(), formats.end(), "svg") != formats.end();
}

void renderScenes(const std::vector<Scene>& scenes, const BatchOutputs& options, int jobsWanted,
                  const OutcomeReport& report) {
  if (scenes.empty()) return;  // no context for nothing to draw
  const std::size_t jobs = std::min<std::size_t>(std::max(jobsWanted, 1), scenes.size());
  const std::vector<std::size_t> order = figureOrder(scenes);
  if (jobs <= 1) {
    renderSequence(scenes, order, options, report);
    return;
  }
  // Each worker renders scenes w, w + jobs, w + 2·jobs, ... of `order` with its own context,
  // and reports one line per scene on its pipe. Forked before any OpenGL exists here.
  std::vector<pid_t> workers;
  std::vector<FILE*> pipes;
  const auto abandon = [&](const char* what) {  // stop the workers started so far, then fail
    for (pid_t pid : workers) kill(pid, SIGTERM);
    for (FILE* p : pipes) fclose(p);
    for (pid_t pid : workers) waitpid(pid, nullptr, 0);
    throw std::runtime_error(what);
  };
  for (std::size_t w = 0; w < jobs; ++w) {
    int fds[2];
    if (pipe(fds) != 0) abandon("cannot create a pipe for -j");
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = fork();
    if (pid < 0) {
      close(fds[0]);
      close(fds[1]);
      abandon("cannot fork a worker for -j");
    }
    if (pid == 0) {
      forgetWorkersToStop();
      close(fds[0]);
      for (FILE* p : pipes) fclose(p);
      int status = 0;
      try {
        std::vector<std::size_t> mine;
        for (std::size_t n = w; n < order.size(); n += jobs) mine.push_back(order[n]);
        renderSequence(scenes, mine, options, [&](const SceneOutcome& o) {
          const std::string line = serialise(o);
          if (write(fds[1], line.data(), line.size()) != static_cast<ssize_t>(line.size()))
            status = 1;
        });
      } catch (const std::exception& e) {
        std::cerr << "loci: " << e.what() << "\n";
        status = 1;
      }
      close(fds[1]);
      _exit(status);
    }
    close(fds[1]);
    workers.push_back(pid);
    addWorkerToStop(pid);
    pipes.push_back(fdopen(fds[0], "r"));
  }
  // Read the workers' reports as they come (one poll loop over the pipes).
  std::vector<bool> seen(scenes.size(), false);
  std::vector<pollfd> fds;
  for (FILE* p : pipes) fds.push_back({fileno(p), POLLIN, 0});
  std::vector<std::string> partial(pipes.size());
  std::size_t open = pipes.size();
  while (open > 0) {
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t w = 0; w < fds.size(); ++w) {
      if (fds[w].fd < 0 || fds[w].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = read(fds[w].fd, buffer, sizeof buffer);
      if (n <= 0) {
        fds[w].fd = -1;
        --open;
        continue;
      }
      partial[w].append(buffer, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = partial[w].find('\n')) != std::string::npos;) {
        if (const auto o = deserialise(partial[w].substr(0, nl)); o && o->index < scenes.size()) {
          seen[o->index] = true;
          report(*o);
        }
        partial[w].erase(0, nl + 1);
      }
    }
  }
  for (FILE* p : pipes) fclose(p);
  std::vector<int> statuses(jobs, 0);
  for (std::size_t w = 0; w < jobs; ++w) waitpid(workers[w], &statuses[w], 0);
  // A scene never reported: say how its worker (position n in `order` → worker n mod jobs) ended.
  for (std::size_t n = 0; n < order.size(); ++n) {
    if (seen[order[n]]) continue;
    const int status = statuses[n % jobs];
    std::string how = "the worker rendering it stopped";
    if (WIFSIGNALED(status))
      how += std::string(" (killed by signal ") + std::to_string(WTERMSIG(status)) + ", " +
             strsignal(WTERMSIG(status)) + ")";
    else if (WIFEXITED(status))
      how += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    report(SceneOutcome{order[n], false, 0, how, {}});
  }
}

}  // namespace loci
