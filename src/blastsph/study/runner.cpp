/// \file runner.cpp
/// Process pool of the design runs (docs/study.md 6): fork + exec of
/// `blastsph run`, waitpid for the next one to end.
#include "blastsph/study/runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "blastsph/study/ranks.hpp"

namespace blastsph::study {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// Starts `blastsph run` of design k; returns the child's pid.
pid_t start_design(const StudySpec& spec, const StudyFolder& folder, std::size_t k, const fs::path& exe) {
  std::error_code ec;
  fs::remove_all(folder.run_dir(k), ec);  // an unfinished run: start afresh
  if (ec) throw std::runtime_error(fmt::format("{}: cannot remove: {}", folder.run_dir(k).string(), ec.message()));
  std::vector<std::string> args = {exe.string(),
                                   "run",
                                   folder.deck(k).string(),
                                   "-o",
                                   folder.run_dir(k).string(),
                                   "--threads",
                                   std::to_string(spec.threads),
                                   "--scale",
                                   fmt::format("{}", spec.scale),
                                   "-q"};
  const std::string log = folder.log(k).string();
  // a design run is one process even when the study runs under mpirun: it
  // must not join the launcher's MPI job (parallel/comm.hpp)
  ::setenv("BLASTSPH_NO_MPI", "1", 1);
  const pid_t parent = ::getpid();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot fork a design run");
  if (pid == 0) {
    // the child dies with the study (a killed study leaves no run behind)
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot start %s\n", argv[0]);
    ::_exit(127);
  }
  return pid;
}

// The last non-empty line of a design's log, for messages.
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string clock_text(double seconds) {
  const auto s = static_cast<long>(seconds + 0.5);
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

}  // namespace

RunnerResult run_designs(const StudySpec& spec, const Designs& designs, const StudyFolder& folder,
                         const RunnerOptions& options) {
  RunnerResult result;
  const int size = std::max(1, options.size);
  auto mine = [&](std::size_t k) { return static_cast<int>(k % static_cast<std::size_t>(size)) == options.rank; };
  // the other ranks rewrite the same tables: one at a time
  auto refresh = [&] {
    FolderLock lock(folder.root);
    return refresh_tables(spec, designs, folder);
  };
  const std::string who = size > 1 ? fmt::format("study[rank {}/{}]", options.rank, size) : "study";
  std::vector<DesignStatus> status = refresh();
  std::vector<std::size_t> todo;
  if (options.only) {
    if (*options.only >= designs.size())
      throw std::invalid_argument(fmt::format("--design {}: the study has designs 0 to {}", *options.only,
                                              designs.size() - 1));
    if (mine(*options.only)) todo.push_back(*options.only);
  } else {
    for (std::size_t k = 0; k < designs.size(); ++k)
      if (status[k] == DesignStatus::pending && mine(k)) todo.push_back(k);
  }
  auto count = [&](DesignStatus s) {
    std::size_t n = 0;
    for (auto v : status) n += v == s ? 1 : 0;
    return n;
  };
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  double busy_seconds = 0.0;  // summed wall time of the runs ended in this call
  std::size_t ended = 0, next = 0;
  if (!options.quiet)
    fmt::print("{}: {} designs, {} finished, {} to run, {} at a time\n", who, designs.size(),
               count(DesignStatus::finished), todo.size(), jobs);
  while (next < todo.size() || !running.empty()) {
    while (!result.bad_deck && next < todo.size() && running.size() < jobs) {
      const std::size_t k = todo[next++];
      running[start_design(spec, folder, k, options.executable)] = {k, Clock::now()};
      ++result.ran;
    }
    if (running.empty()) break;
    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed while running the designs");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const auto [k, started] = it->second;
    running.erase(it);
    busy_seconds += std::chrono::duration<double>(Clock::now() - started).count();
    ++ended;
    const int rc = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    if (rc == 2) {
      result.bad_deck = true;
      fmt::print(stderr, "blastsph study: design {}: bad input (see {}): {}\n", design_label(k),
                 folder.log(k).string(), last_line(folder.log(k)));
    } else if (rc != 0 && rc != 3) {
      fmt::print(stderr, "blastsph study: design {}: blastsph run exited with {} (see {}): {}\n", design_label(k),
                 rc, folder.log(k).string(), last_line(folder.log(k)));
    }
    if (rc != 0 && rc != 3) ++result.errors;
    status = refresh();
    if (size > 1) fmt::print("{}: design {} ended with exit {}\n", who, design_label(k), rc);
    if (!options.quiet) {
      const std::size_t left = (todo.size() - next) + running.size();
      const double eta = busy_seconds / static_cast<double>(ended) * static_cast<double>(left) /
                         static_cast<double>(std::min(jobs, std::max<std::size_t>(left, 1)));
      fmt::print("{}: {}/{} designs done ({} failed), {} running, ETA {}\n", who,
                 count(DesignStatus::finished) + count(DesignStatus::failed), designs.size(),
                 count(DesignStatus::failed), running.size(), clock_text(eta));
      std::fflush(stdout);
    }
  }
  result.finished = count(DesignStatus::finished);
  result.failed = count(DesignStatus::failed);
  return result;
}

}  // namespace blastsph::study
