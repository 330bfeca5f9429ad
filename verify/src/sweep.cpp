#include "arcverify/verify/sweep.hpp"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <IpoptConfig.h>
#include <toml++/toml.h>
#include <boost/version.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "arcverify/verify/git_revision.hpp"
#include "progress.hpp"

namespace arcverify {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string host_name() {
  char buffer[256] = {};
  gethostname(buffer, sizeof buffer - 1);
  return buffer;
}

struct Task {
  std::uint32_t case_index;
  std::uint32_t method_index;
};

// Results already on disk, by a 64-bit hash of (case id, method): 8 bytes a result, however
// long the ids. A collision could only skip a result, and merge's exact check would catch it.
std::uint64_t task_key(const std::string& id, const std::string& method) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : id + '\x1f' + method) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

bool write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    done += static_cast<std::size_t>(w);
  }
  return true;
}

// A worker: reads task indices, one a line, and answers each with one results line.
[[noreturn]] void worker_main(int task_fd, int result_fd, const Grid& grid,
                              const std::vector<Task>& tasks) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the sweep (kill -9 of the parent)
  signal(SIGINT, SIG_IGN);           // the parent decides what an interrupt means
  std::string buffer;
  char chunk[256];
  while (true) {
    const std::size_t newline = buffer.find('\n');
    if (newline == std::string::npos) {
      const ssize_t r = ::read(task_fd, chunk, sizeof chunk);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) _exit(0);
      buffer.append(chunk, static_cast<std::size_t>(r));
      continue;
    }
    const std::size_t index = std::stoul(buffer.substr(0, newline));
    buffer.erase(0, newline + 1);
    const Task& t = tasks.at(index);
    const GridCase& c = grid.cases[t.case_index];
    const MethodSpec* spec = find_method(grid.methods[t.method_index]);
    const MethodResult r = run_method(*spec, c.problem, grid.options);
    if (!write_all(result_fd, result_line(c, r).dump() + "\n")) _exit(1);
  }
}

struct Worker {
  pid_t pid = -1;
  int to = -1;    // task pipe, parent's end
  int from = -1;  // result pipe, parent's end
  std::string buffer;
  bool busy = false;
  std::size_t task = 0;
  Clock::time_point started;
};

Worker spawn(const Grid& grid, const std::vector<Task>& tasks, std::vector<Worker>& others) {
  int task_pipe[2], result_pipe[2];
  if (pipe(task_pipe) != 0 || pipe(result_pipe) != 0) {
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    for (auto& w : others) {
      if (w.to >= 0) close(w.to);
      if (w.from >= 0) close(w.from);
    }
    close(task_pipe[1]);
    close(result_pipe[0]);
    worker_main(task_pipe[0], result_pipe[1], grid, tasks);
  }
  close(task_pipe[0]);
  close(result_pipe[1]);
  Worker w;
  w.pid = pid;
  w.to = task_pipe[1];
  w.from = result_pipe[0];
  return w;
}

void stop(Worker& w, bool kill_it) {
  if (w.to >= 0) close(w.to);
  if (w.from >= 0) close(w.from);
  w.to = w.from = -1;
  if (w.pid > 0) {
    if (kill_it) ::kill(w.pid, SIGKILL);
    int status = 0;
    waitpid(w.pid, &status, 0);
  }
  w.pid = -1;
}

MethodResult lost_result(const Grid& grid, const Task& t, Status status, const std::string& why) {
  MethodResult r;
  r.method = grid.methods[t.method_index];
  r.status = status;
  r.message = why;
  clear_numbers(r);
  r.options = merged_options(*find_method(r.method), grid.options);
  return r;
}

volatile sig_atomic_t interrupted = 0;
void on_interrupt(int) {
  interrupted = 1;
}

// Reads results.jsonl, keeps the complete lines, and truncates a torn last line (a kill in
// the middle of a write). Returns the keys already done.
std::unordered_set<std::uint64_t> load_done(const std::string& path, long long& lines) {
  std::unordered_set<std::uint64_t> done;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::streamoff good = 0;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: torn
    try {
      const Json j = Json::parse(line);
      done.insert(task_key(j.at("case_id").get<std::string>(), j.at("method").get<std::string>()));
      ++lines;
    } catch (const std::exception&) {
      break;
    }
    good = in.tellg();
  }
  in.close();
  if (fs::exists(path) && static_cast<std::uintmax_t>(good) != fs::file_size(path)) {
    fs::resize_file(path, static_cast<std::uintmax_t>(good));
  }
  return done;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.k >> slash >> s.n) || slash != '/' || !in.eof() || s.n < 1 || s.k < 1 ||
      s.k > s.n) {
    throw InvalidInput("--shard must be K/N with 1 <= K <= N, got '" + text + "'");
  }
  return s;
}

bool in_shard(std::size_t case_index, const Shard& shard) {
  return static_cast<int>(case_index % static_cast<std::size_t>(shard.n)) + 1 == shard.k;
}

Json result_line(const GridCase& c, const MethodResult& r) {
  Json j{{"case_id", c.id()}, {"case", case_to_json(c.problem)}};
  const Json fields = result_to_json(r);
  for (const auto& [key, value] : fields.items()) j[key] = value;
  return j;
}

Json tool_versions() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt::version(major, minor, bugfix);
  return Json{
      {"arcverify", ARCVERIFY_VERSION_STRING},
      {"git_revision", git_revision()},
      {"ipopt", IPOPT_VERSION},
      {"nlopt", fmt::format("{}.{}.{}", major, minor, bugfix)},
      {"eigen", "not linked (no part of arcverify needs it)"},
      {"boost", fmt::format("{}.{}.{}", BOOST_VERSION / 100000, BOOST_VERSION / 100 % 1000,
                            BOOST_VERSION % 100)},
      {"tomlplusplus", fmt::format("{}.{}.{}", TOML_LIB_MAJOR, TOML_LIB_MINOR, TOML_LIB_PATCH)},
      {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                    NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)},
      {"compiler", std::string("g++ ") + __VERSION__}};
}

void write_json_atomically(const std::string& path, const Json& j) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput(path + ": cannot be read");
  try {
    return Json::parse(in);
  } catch (const std::exception& e) {
    throw InvalidInput(path + ": not valid JSON: " + e.what());
  }
}

SweepSummary run_sweep(const Grid& grid, const SweepOptions& options) {
  if (options.jobs < 1 || options.jobs > 256) {
    throw InvalidInput("--jobs must be in [1, 256], got " + std::to_string(options.jobs));
  }
  const auto start = Clock::now();
  fs::create_directories(options.out_dir);
  const std::string results_path = options.out_dir + "/results.jsonl";
  const std::string manifest_path = options.out_dir + "/manifest.json";

  SweepSummary summary;
  std::unordered_set<std::uint64_t> done;
  long long previous_lines = 0;
  Json manifest;
  if (fs::exists(manifest_path) || fs::exists(results_path)) {
    if (!options.resume) {
      throw InvalidInput(options.out_dir +
                         " already holds a sweep: use --resume to complete it, or another --out");
    }
    if (!fs::exists(manifest_path)) {
      throw InvalidInput(options.out_dir + ": results.jsonl without manifest.json; cannot resume");
    }
    manifest = read_json_file(manifest_path);
    const std::string previous = manifest.at("grid").at("hash").get<std::string>();
    if (previous != grid.hash) {
      throw InvalidInput("refusing to resume " + options.out_dir + ": it holds grid " + previous +
                         ", this is grid " + grid.hash);
    }
    const Json shard = manifest.at("shard");
    if (shard.at("k").get<int>() != options.shard.k ||
        shard.at("n").get<int>() != options.shard.n) {
      throw InvalidInput("refusing to resume " + options.out_dir + ": it holds shard " +
                         std::to_string(shard.at("k").get<int>()) + "/" +
                         std::to_string(shard.at("n").get<int>()));
    }
    done = load_done(results_path, previous_lines);
    manifest["resumed"].push_back(now_iso());
  } else {
    Json method_options = Json::object();
    for (const auto& m : grid.methods) {
      Json o = Json::object();
      for (const auto& [k, v] : merged_options(*find_method(m), grid.options)) {
        std::visit([&](const auto& x) { o[k] = x; }, v);
      }
      method_options[m] = o;
    }
    manifest = Json{{"tool", "arcverify"},
                    {"versions", tool_versions()},
                    {"command", options.command},
                    {"grid",
                     {{"source", grid.source},
                      {"hash", grid.hash},
                      {"cases", grid.cases.size()},
                      {"text", grid.text}}},
                    {"methods", grid.methods},
                    {"options", method_options},
                    {"case_timeout_s", grid.case_timeout_s},
                    {"shard", {{"k", options.shard.k}, {"n", options.shard.n}}},
                    {"jobs", options.jobs},
                    {"host", host_name()},
                    {"start", now_iso()},
                    {"end", nullptr},
                    {"complete", false},
                    {"resumed", Json::array()}};
  }
  manifest["jobs"] = options.jobs;

  std::vector<Task> tasks;
  for (std::size_t i = 0; i < grid.cases.size(); ++i) {
    if (!in_shard(i, options.shard)) continue;
    for (std::size_t m = 0; m < grid.methods.size(); ++m) {
      ++summary.expected;
      if (done.count(task_key(grid.cases[i].id(), grid.methods[m]))) {
        ++summary.skipped;
        continue;
      }
      tasks.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(m)});
    }
  }
  write_json_atomically(manifest_path, manifest);

  std::FILE* results = std::fopen(results_path.c_str(), "ab");
  if (!results) throw std::runtime_error("cannot open " + results_path);

  const int jobs = std::min<int>(options.jobs, std::max<std::size_t>(tasks.size(), 1));
  Progress progress(static_cast<long long>(tasks.size()), options.progress);
  if (options.progress) {
    std::fprintf(stderr,
                 "sweep: grid %s (%s), %zu cases x %zu methods, shard %d/%d: %lld to run, %lld "
                 "already done; jobs %d; out %s\n",
                 grid.source.c_str(), grid.hash.c_str(), grid.cases.size(), grid.methods.size(),
                 options.shard.k, options.shard.n, static_cast<long long>(tasks.size()),
                 summary.skipped, jobs, options.out_dir.c_str());
  }

  interrupted = 0;
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  struct sigaction old_int {
  }, old_term{}, old_pipe{};
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);
  signal(SIGPIPE, SIG_IGN);
  sigaction(SIGPIPE, nullptr, &old_pipe);

  std::vector<Worker> workers;
  for (int i = 0; i < jobs && !tasks.empty(); ++i) workers.push_back(spawn(grid, tasks, workers));

  auto record = [&](const std::string& line, bool ok) {
    std::fwrite(line.data(), 1, line.size(), results);
    std::fputc('\n', results);
    std::fflush(results);  // one whole line at a time: a kill loses only what is in flight
    ++summary.written;
    if (!ok) ++summary.not_ok;
    progress.step(!ok);
  };
  auto record_lost = [&](const Worker& w, Status status, const std::string& why) {
    const Task& t = tasks[w.task];
    const MethodResult r = lost_result(grid, t, status, why);
    record(result_line(grid.cases[t.case_index], r).dump(), false);
  };

  std::size_t next = 0;
  std::size_t finished = 0;
  const auto timeout = std::chrono::duration<double>(grid.case_timeout_s);
  while (finished < tasks.size() && !interrupted) {
    for (auto& w : workers) {
      if (!w.busy && next < tasks.size()) {
        w.task = next++;
        w.busy = true;
        w.started = Clock::now();
        // A failed write means the worker is gone: the poll below sees its end and records
        // this task as crashed.
        write_all(w.to, std::to_string(w.task) + "\n");
      }
    }
    std::vector<pollfd> fds;
    for (auto& w : workers) fds.push_back({w.from, POLLIN, 0});
    const int ready = poll(fds.data(), fds.size(), 100);
    if (ready < 0 && errno != EINTR) throw std::runtime_error("poll failed");
    for (std::size_t i = 0; i < workers.size(); ++i) {
      Worker& w = workers[i];
      if (ready > 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR))) {
        char chunk[65536];
        const ssize_t r = ::read(w.from, chunk, sizeof chunk);
        if (r > 0) {
          w.buffer.append(chunk, static_cast<std::size_t>(r));
          std::size_t newline;
          while ((newline = w.buffer.find('\n')) != std::string::npos) {
            const std::string line = w.buffer.substr(0, newline);
            w.buffer.erase(0, newline + 1);
            bool ok = false;
            try {
              ok = Json::parse(line).at("status").get<std::string>() == "ok";
            } catch (const std::exception&) {
            }
            record(line, ok);
            w.busy = false;
            ++finished;
          }
          continue;
        }
        // End of file: the worker died. What it was doing is lost; say so.
        int status = 0;
        close(w.to);
        close(w.from);
        w.to = w.from = -1;  // or the replacement's child would close its own new pipes
        waitpid(w.pid, &status, 0);
        if (w.busy) {
          const std::string why =
              WIFSIGNALED(status) ? fmt::format("worker died on signal {} ({})", WTERMSIG(status),
                                                strsignal(WTERMSIG(status)))
                                  : fmt::format("worker exited with code {}", WEXITSTATUS(status));
          record_lost(w, Status::crashed, why);
          ++finished;
        }
        w = spawn(grid, tasks, workers);
        continue;
      }
      if (w.busy && Clock::now() - w.started > timeout) {
        stop(w, true);
        record_lost(w, Status::timeout,
                    fmt::format("no result within case_timeout_s = {} s; worker killed",
                                grid.case_timeout_s));
        ++finished;
        w = spawn(grid, tasks, workers);
      }
    }
  }
  for (auto& w : workers) stop(w, interrupted != 0);
  std::fclose(results);
  progress.finish();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  summary.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (interrupted) {
    throw Interrupted(fmt::format("interrupted after {} of {} results; `--resume` completes {}",
                                  summary.written, tasks.size(), options.out_dir));
  }
  manifest["end"] = now_iso();
  manifest["complete"] = true;
  manifest["results"] = {{"lines", previous_lines + summary.written},
                         {"expected", summary.expected}};
  write_json_atomically(manifest_path, manifest);
  return summary;
}

}  // namespace arcverify
