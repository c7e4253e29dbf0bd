/// @file render_command.cpp
#include "app/render_command.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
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
#include <numeric>
#include <optional>
#include <sstream>

#include <vtkImageData.h>
#include <vtkPolyData.h>

#include "app/arguments.hpp"
#include "app/cli.hpp"
#include "app/stop_signals.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/scene_file.hpp"
#include "render/encode.hpp"
#include "render/figure.hpp"
#include "render/offscreen_window.hpp"

namespace loci {
namespace {

namespace fs = std::filesystem;

/// The outcome of one scene, as a worker reports it.
struct SceneOutcome {
  std::size_t index = 0;
  bool ok = false;
  double seconds = 0;
  std::string message;  // the error, one line
};

/// Writes a drawn figure's files: DIR/NAME.png, and with --data the .vti and .vtp.
void writeOutputs(const Scene& scene, const Figure& figure, const RenderOptions& options) {
  if (options.dataDir) {
    writeFileAtomically(fs::path(*options.dataDir) / (scene.name + ".vti"),
                        encodeVti(figure.fields));
    writeFileAtomically(fs::path(*options.dataDir) / (scene.name + ".vtp"),
                        encodeVtp(figure.curves));
  }
  writeFileAtomically(fs::path(options.outputDir) / (scene.name + ".png"), encodePng(figure.image));
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Draws the scenes `indices` in one window, one after another, and writes each figure's files
/// on a second thread while the next one is drawn; calls report(outcome) once a figure's files
/// are written (or it failed).
template <typename Report>
void renderSequence(const std::vector<Scene>& scenes, const std::vector<std::size_t>& indices,
                    const RenderOptions& options, Report report) {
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
    SceneOutcome outcome{k, false, 0, ""};
    std::shared_ptr<Figure> figure;
    try {
      figure = std::make_shared<Figure>(computeFigure(scenes[k]));
      renderFigure(scenes[k], *figure, window);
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
    // The writing thread holds only what writeOutputs needs: the figure's sampled grid, and
    // without --data its fields and curves, are let go of now.
    figure->sampled = {};
    if (!options.dataDir) {
      figure->fields = nullptr;
      figure->curves = nullptr;
    }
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

/// One line per outcome, over a pipe: index, ok, seconds, message (newlines flattened).
std::string serialise(const SceneOutcome& o) {
  std::string message = o.message;
  for (char& ch : message)
    if (ch == '\n' || ch == '\t') ch = ' ';
  std::ostringstream s;
  s.precision(17);
  s << o.index << '\t' << o.ok << '\t' << o.seconds << '\t' << message << '\n';
  return s.str();
}

std::optional<SceneOutcome> deserialise(const std::string& line) {
  std::istringstream s(line);
  SceneOutcome o;
  if (!(s >> o.index >> o.ok >> o.seconds)) return std::nullopt;
  s.get();
  std::getline(s, o.message);
  return o;
}

/// Removes DIR/.NAME.XXXXXX files that a killed writeFileAtomically of `target` left.
void removeStaleTemporaries(const fs::path& target) {
  const std::string prefix = temporaryPrefix(target);
  const fs::path dir = fs::path(prefix).parent_path();
  const std::string name = fs::path(prefix).filename().string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir.empty() ? "." : dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() == name.size() + 6 && file.compare(0, name.size(), name) == 0)
      fs::remove(entry.path(), ec);
  }
}

void makeDirectory(const std::string& dir, const char* option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(std::string(option) + " '" + dir + "': cannot create the directory: " +
                     (ec ? ec.message() : "a file is in the way"));
}

/// Renders `scenes` in `jobs` forked processes (or in this one for jobs = 1), calling
/// `report` for each outcome as it arrives.
template <typename Report>
void renderAll(const std::vector<Scene>& scenes, const RenderOptions& options, Report report) {
  if (scenes.empty()) return;  // no context for nothing to draw
  const std::size_t jobs = std::min<std::size_t>(options.jobs, scenes.size());
  // Figures of one size one after the other, as each change of size rebuilds the window's
  // framebuffers; the largest first, while the heap is still small (smallest first, the peak was
  // 90 MB higher when measured: the new framebuffers came on top of memory malloc had kept).
  std::vector<std::size_t> order(scenes.size());
  std::iota(order.begin(), order.end(), 0);
  const auto larger = [&](std::size_t a, std::size_t b) {
    const auto area = [&](std::size_t k) { return 1.0 * scenes[k].size[0] * scenes[k].size[1]; };
    return area(a) != area(b) ? area(a) > area(b) : scenes[a].size > scenes[b].size;
  };
  std::stable_sort(order.begin(), order.end(), larger);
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
    report(SceneOutcome{order[n], false, 0, how});
  }
}

}  // namespace

CLI::App& addRenderCommand(CLI::App& app, RenderOptions& options) {
  CLI::App* render =
      app.add_subcommand("render", "Render scene files (TOML) into PNG figures, offscreen");
  render->add_option("scenes", options.scenes, "Scene files, NAME.toml → DIR/NAME.png")->required();
  render->add_option("-o,--output", options.outputDir, "Directory for the PNGs (default figures)");
  render->add_option("--data", options.dataDir,
                     "Also write DIR/NAME.vti (the sampled fields) and DIR/NAME.vtp (the curves)");
  render->add_option("-j,--jobs", options.jobs, "Render N scenes at a time, in N processes")
      ->check(CLI::Range(1, 64));
  render
      ->add_option("--memory-budget", options.memoryBudgetGiB,
                   "Refuse a scene estimated to need more memory than this, in GiB (default 2)")
      ->check(CLI::Range(0.1, 1024.0));
  return *render;
}

int runRender(const RenderOptions& options) {
  makeDirectory(options.outputDir, "-o");
  if (options.dataDir) makeDirectory(*options.dataDir, "--data");

  // Every scene is read first: bad ones are reported and skipped, the others rendered.
  std::vector<Scene> scenes;
  int badScenes = 0;
  for (const std::string& file : options.scenes) {
    try {
      Scene scene = loadSceneFile(file);
      const double bytes = estimateFigureBytes(scene);
      if (bytes > options.memoryBudgetGiB * (1 << 30)) {
        char message[256];
        std::snprintf(message, sizeof message,
                      ": a %d x %d grid with a %d x %d image needs about %.2f GiB, more than the "
                      "memory budget of %g GiB (--memory-budget)",
                      scene.plane.uCount(), scene.plane.vCount(), scene.size[0], scene.size[1],
                      bytes / (1 << 30), options.memoryBudgetGiB);
        throw InputError(file + message);
      }
      if (!scene.manipulatorFile.empty())
        warnAboutGeometry(scene.manipulator, file + ": manipulator " + scene.manipulatorFile);
      scenes.push_back(std::move(scene));
    } catch (const InputError& e) {
      std::cerr << "loci: " << e.what() << "\n";
      ++badScenes;
    }
  }

  // NAME.toml → DIR/NAME.png: two scenes of one name would overwrite each other's figure.
  for (std::size_t k = 0; k < scenes.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (scenes[j].name == scenes[k].name)
        throw InputError("scenes '" + scenes[j].file + "' and '" + scenes[k].file +
                         "' would both write " + scenes[k].name + ".png; rename one");

  // What a killed run left: temporaries of the files this run writes.
  for (const Scene& scene : scenes) {
    removeStaleTemporaries(fs::path(options.outputDir) / (scene.name + ".png"));
    if (options.dataDir)
      for (const char* extension : {".vti", ".vtp"})
        removeStaleTemporaries(fs::path(*options.dataDir) / (scene.name + extension));
  }

  const bool terminal = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::size_t done = 0, failed = 0;
  renderAll(scenes, options, [&](const SceneOutcome& o) {
    ++done;
    if (!o.ok) {
      ++failed;
      std::cerr << "loci: " << scenes[o.index].name << ": " << o.message << "\n";
    } else if (terminal) {
      char line[160];
      std::snprintf(line, sizeof line, "[%zu/%zu] %s  %.2f s\n", done, scenes.size(),
                    scenes[o.index].name.c_str(), o.seconds);
      std::cerr << line;
    }
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  char summary[200];
  std::snprintf(summary, sizeof summary, "loci render: %zu of %zu figures written to %s in %.2f s",
                done - failed, scenes.size() + badScenes, options.outputDir.c_str(), seconds);
  std::cerr << summary;
  if (failed + badScenes > 0) std::cerr << "; " << failed + badScenes << " failed";
  std::cerr << "\n";
  if (badScenes > 0) return kExitBadInput;
  return failed > 0 ? kExitFailure : kExitSuccess;
}

}  // namespace loci
