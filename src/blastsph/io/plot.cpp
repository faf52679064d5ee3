/// \file plot.cpp
/// Runs tools/plot_csv.py and tools/field_image.py through /usr/bin/python3,
/// started with posix_spawn and an argument vector (no shell). The tools
/// folder is found relative to the executable (tools_dir()).
#include "blastsph/io/plot.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

extern char** environ;

namespace blastsph::io {

namespace {

constexpr const char* kPython = "/usr/bin/python3";

bool warn(const std::filesystem::path& png, const std::string& why) {
  std::string line = why;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  fmt::print(stderr, "blastsph: warning: plot {} not written: {}\n", png.string(), line);
  return false;
}

/// Runs argv[0] with `argv` (no shell), stdout and stderr of the child
/// collected in `output`. Returns the wait status, or -1 with `output` set
/// to the reason when the child could not be started.
int spawn_collect(const std::vector<std::string>& args, std::string& output) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) {
    output = std::string("pipe: ") + std::strerror(errno);
    return -1;
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  std::fflush(nullptr);  // keep our buffered output ahead of the child's
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (rc != 0) {
    ::close(fds[0]);
    output = fmt::format("cannot start {}: {}", args[0], std::strerror(rc));
    return -1;
  }
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n > 0) {
      output.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

/// Directory of the running executable, from /proc/self/exe; empty if unknown.
std::filesystem::path exe_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return std::filesystem::weakly_canonical(exe, ec).parent_path();
}

}  // namespace

std::filesystem::path tools_dir() {
  const char* env = std::getenv("BLASTSPH_TOOLS_DIR");
  if (env != nullptr && *env != '\0') return std::filesystem::path(env);
  const std::filesystem::path dir = exe_dir();
  if (dir.empty()) return {};
  std::error_code ec;
  for (const std::filesystem::path& d : {dir / "tools", dir.parent_path() / "share" / "blastsph" / "tools"})
    if (std::filesystem::is_regular_file(d / "plot_csv.py", ec)) return d;
  return {};
}

namespace {

// Runs /usr/bin/python3 tools/<script> with "--name=value" options (so that
// values starting with '-' are not taken for options) and bare flags.
bool run_script(const std::string& script_name, const std::vector<std::pair<std::string, std::string>>& options,
                const std::vector<std::string>& flags, const std::filesystem::path& png) {
  if (::access(kPython, X_OK) != 0) return warn(png, std::string(kPython) + " not found");
  const std::filesystem::path dir = tools_dir();
  if (dir.empty()) return warn(png, "plotting helpers not found beside the executable (set BLASTSPH_TOOLS_DIR)");
  const std::filesystem::path script = dir / script_name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec)) return warn(png, script.string() + " not found");

  std::vector<std::string> args = {kPython, script.string()};
  for (const auto& [name, value] : options) args.push_back(fmt::format("--{}={}", name, value));
  for (const auto& f : flags) args.push_back(fmt::format("--{}", f));

  std::string output;
  const int status = spawn_collect(args, output);
  if (status < 0) return warn(png, output);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;

  // Report the last non-empty line the script printed (its error message).
  while (!output.empty() && (output.back() == '\n' || output.back() == ' ')) output.pop_back();
  const auto nl = output.find_last_of('\n');
  std::string last = nl == std::string::npos ? output : output.substr(nl + 1);
  if (last.empty()) {
    last = WIFEXITED(status) ? fmt::format("{} exited with status {}", script_name, WEXITSTATUS(status))
                             : script_name + " was killed";
  }
  return warn(png, last);
}

bool run_plot(const std::filesystem::path& csv, const std::filesystem::path& png,
              const std::string& x_column, const std::vector<std::string>& y_columns,
              const std::string& title, const std::string& xlabel, const std::string& ylabel,
              bool log_y, bool polar) {
  if (y_columns.empty()) return warn(png, "no y columns given");
  std::vector<std::pair<std::string, std::string>> o = {{"csv", csv.string()}, {"png", png.string()},
                                                        {"x", x_column}};
  for (const auto& y : y_columns) o.emplace_back("y", y);
  o.emplace_back("title", title);
  o.emplace_back("xlabel", xlabel);
  o.emplace_back("ylabel", ylabel);
  std::vector<std::string> flags;
  if (log_y) flags.emplace_back("logy");
  if (polar) flags.emplace_back("polar");
  return run_script("plot_csv.py", o, flags, png);
}

}  // namespace

bool plot_csv(const std::filesystem::path& csv, const std::filesystem::path& png,
              const std::string& x_column, const std::vector<std::string>& y_columns,
              const std::string& title, const std::string& xlabel, const std::string& ylabel,
              bool log_y) {
  return run_plot(csv, png, x_column, y_columns, title, xlabel, ylabel, log_y, false);
}

bool plot_csv_polar(const std::filesystem::path& csv, const std::filesystem::path& png,
                    const std::string& angle_column, const std::vector<std::string>& r_columns,
                    const std::string& title, const std::string& rlabel, bool log_r) {
  return run_plot(csv, png, angle_column, r_columns, title, "", rlabel, log_r, true);
}

}  // namespace blastsph::io

namespace blastsph::io {

bool draw_field_image(const std::filesystem::path& csv, const std::filesystem::path& png,
                      const std::vector<std::pair<std::string, std::string>>& options) {
  std::vector<std::pair<std::string, std::string>> o = {{"csv", csv.string()}, {"png", png.string()}};
  o.insert(o.end(), options.begin(), options.end());
  return run_script("field_image.py", o, {}, png);
}

}  // namespace blastsph::io

namespace blastsph::io {

bool run_plot_script(const std::string& script, const std::filesystem::path& png,
                     const std::vector<std::pair<std::string, std::string>>& options) {
  return run_script(script, options, {}, png);
}

}  // namespace blastsph::io
