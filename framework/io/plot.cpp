#include "framework/io/plot.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <locale>
#include <map>
#include <span>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "framework/error.h"
#include "framework/interrupt.h"
#include "framework/text.h"

extern char** environ;

namespace blocksim {
namespace {

namespace fs = std::filesystem;

// A file created with mkstemps that is removed when this goes out of scope, so
// every exit path (including exceptions) cleans up scripts and partial PNGs.
class TempFile {
 public:
  // pattern must end in "XXXXXX" followed by `suffix_len` characters.
  TempFile(const fs::path& pattern, int suffix_len) {
    std::string buf = pattern.string();
    fd_ = ::mkstemps(buf.data(), suffix_len);
    if (fd_ < 0) {
      throw IoError("plot: cannot create temporary file " + buf + ": " +
                               std::strerror(errno));
    }
    path_ = buf;
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    close();
    std::error_code ec;
    fs::remove(path_, ec);  // best effort; nothing useful to do on failure here
  }
  const fs::path& path() const { return path_; }
  int fd() const { return fd_; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  fs::path path_;
  int fd_ = -1;
};

// Removes a path when it goes out of scope unless released; for the PNG drawn under
// a temporary name, which gnuplot itself creates (so it gets the user's umask, not
// mkstemp's 0600).
class RemoveOnExit {
 public:
  explicit RemoveOnExit(fs::path p) : path_(std::move(p)) {}
  RemoveOnExit(const RemoveOnExit&) = delete;
  RemoveOnExit& operator=(const RemoveOnExit&) = delete;
  ~RemoveOnExit() {
    if (!released_) {
      std::error_code ec;
      fs::remove(path_, ec);
    }
  }
  const fs::path& path() const { return path_; }
  void release() { released_ = true; }

 private:
  fs::path path_;
  bool released_ = false;
};

// Unique within the process (counter) and across processes (pid).
fs::path temporary_sibling(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                std::to_string(counter++));
}

// A CSV header field, trimmed and without the quotes around it.
std::string header_field(const std::string& field) {
  std::string s = trim(field);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

// gnuplot single-quoted string: only '' is special, and a newline would end the
// command, so it is refused rather than escaped.
std::string quote(const std::string& s, const char* what) {
  if (s.find_first_of("\n\r") != std::string::npos) {
    throw std::invalid_argument(std::string("plot: ") + what + " must not contain a line break");
  }
  std::string out = "'";
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

std::string number(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());  // gnuplot wants '.' whatever the user's locale
  os.precision(17);
  os << v;
  return os.str();
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

bool has_png_signature(const fs::path& p) {
  static constexpr std::array<unsigned char, 8> sig{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::ifstream in(p, std::ios::binary);
  std::array<char, 8> head{};
  if (!in.read(head.data(), head.size())) return false;
  return std::equal(sig.begin(), sig.end(), head.begin(),
                    [](unsigned char a, char b) { return a == static_cast<unsigned char>(b); });
}

using Headers = std::map<fs::path, std::vector<std::string>>;

const fs::path& series_csv(const PlotSpec& spec, const PlotSeries& s) {
  return s.csv.empty() ? spec.csv : s.csv;
}

// The header of every CSV the spec reads, each checked to start with the x column.
Headers read_headers(const PlotSpec& spec) {
  Headers headers;
  auto add = [&](const fs::path& csv) {
    if (headers.count(csv)) return;
    std::vector<std::string> header = read_csv_header(csv);
    if (header.empty() || header.front() != spec.x_column) {
      throw std::invalid_argument("plot: " + csv.string() + ": first column must be '" + spec.x_column + "', got '" +
                                  (header.empty() ? std::string() : header.front()) + "'");
    }
    headers[csv] = std::move(header);
  };
  add(spec.csv);
  for (const PlotPanel& panel : spec.panels)
    for (const PlotSeries& s : panel.series) add(series_csv(spec, s));
  return headers;
}

void validate(const PlotSpec& spec, const Headers& headers) {
  if (spec.panels.empty()) throw std::invalid_argument("plot: no panels to draw");
  if (spec.width <= 0 || spec.panel_height <= 0) {
    throw std::invalid_argument("plot: width and panel_height must be positive");
  }
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    const PlotPanel& panel = spec.panels[p];
    if (panel.series.empty()) {
      throw std::invalid_argument("plot: panel " + std::to_string(p + 1) + " has no signals");
    }
    for (const PlotSeries& s : panel.series) {
      const auto& header = headers.at(series_csv(spec, s));
      if (std::find(header.begin(), header.end(), s.column) == header.end()) {
        const std::string known = join(std::span(header).subspan(1));  // after `time`
        throw std::invalid_argument("plot: unknown column '" + s.column + "' in " +
                                    series_csv(spec, s).string() + " (columns: " + known + ")");
      }
    }
    if (panel.x_range) {
      const auto [a, b] = *panel.x_range;
      if (!std::isfinite(a) || !std::isfinite(b) || !(a < b)) {
        throw std::invalid_argument("plot: panel " + std::to_string(p + 1) + " x range [" +
                                    number(a) + ", " + number(b) +
                                    "] must be finite with min < max");
      }
    }
  }
}

std::string make_script(const PlotSpec& spec, const Headers& headers, const fs::path& png_tmp) {
  const auto column_index = [&](const PlotSeries& s) {
    const auto& header = headers.at(series_csv(spec, s));
    return std::find(header.begin(), header.end(), s.column) - header.begin() + 1;  // gnuplot is 1-based
  };
  const int height = spec.panel_height * static_cast<int>(spec.panels.size()) + 40;
  std::ostringstream gp;
  gp.imbue(std::locale::classic());
  // noenhanced: signal names like x_ref must not turn into subscripts.
  gp << "set terminal pngcairo noenhanced size " << spec.width << "," << height << "\n"
     << "set output " << quote(png_tmp.string(), "PNG path") << "\n"
     << "set datafile separator comma\n"
     << "set datafile columnheaders\n"  // the header line is names, not a bad data row
     << "set grid\n"
     << (spec.log_x ? "set logscale x\n" : "")
     << "set key top right\n"
     << "set lmargin 12\n"                      // same left edge on every panel, so times line up
     << "set offsets graph 0, 0, 0.05, 0.05\n"  // a flat curve at its limit stays off the frame
     << "set multiplot layout " << spec.panels.size() << ",1 title " << quote(spec.title, "title")
     << "\n";
  for (const PlotPanel& panel : spec.panels) {
    gp << "set xlabel " << quote(spec.x_label, "x label") << "\n"
       << "set ylabel " << quote(panel.y_label, "y label") << "\n";
    if (panel.x_range) {
      gp << "set xrange [" << number(panel.x_range->first) << ":" << number(panel.x_range->second)
         << "]\n";
    } else {
      gp << "set autoscale x\nset autoscale xfix\n";  // the x axis ends where the data ends
    }
    gp << "plot ";
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const PlotSeries& s = panel.series[i];
      const bool same_file = i > 0 && series_csv(spec, s) == series_csv(spec, panel.series[i - 1]);
      gp << (same_file ? std::string("''") : quote(fs::absolute(series_csv(spec, s)).string(), "CSV path"))
         << " using 1:" << column_index(s)
         << " with lines linewidth 1.5"
         << (s.colour.empty() ? std::string() : " linecolor rgb " + quote(s.colour, "colour")) << " title "
         << quote(s.label.empty() ? s.column : s.label, "legend label")
         << (i + 1 < panel.series.size() ? ", \\\n     " : "\n");
    }
  }
  gp << "unset multiplot\nset output\n";
  return gp.str();
}

// gnuplot's exit status. An interrupt request (framework/interrupt.h) ends it:
// gnuplot is killed and reaped (no zombie, no orphan drawing on), then Interrupted.
// Polled every 10 ms rather than waited on, so no signal handler has to do it.
int wait_for_gnuplot(pid_t pid) {
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR)
      throw IoError(std::string("plot: waitpid for gnuplot failed: ") + std::strerror(errno));
    if (interrupt_requested()) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      throw Interrupted(interrupt_signal(), "plot interrupted");
    }
    ::usleep(10000);
  }
  // Ctrl-C on a terminal reaches gnuplot too: its death is the interrupt's, not a failure.
  throw_if_interrupted("plot interrupted");
  return status;
}

// Runs `gnuplot script` with stdin from /dev/null and stdout+stderr into a file;
// returns the exit status and what it printed.
std::pair<int, std::string> run_gnuplot(const std::string& program, const fs::path& script) {
  TempFile log(fs::temp_directory_path() / "blocksim-gnuplot-XXXXXX.log", 4);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log.fd(), 1);
  posix_spawn_file_actions_adddup2(&actions, log.fd(), 2);
  std::string arg0 = program;
  std::string arg1 = script.string();
  std::array<char*, 3> argv{arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw IoError("plot: cannot run '" + program + "': " + std::strerror(rc) +
                             (rc == ENOENT ? " (install it: apt-get install gnuplot-nox)" : ""));
  }
  const int status = wait_for_gnuplot(pid);
  log.close();
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return {code, read_all(log.path())};
}

}  // namespace

std::vector<std::string> read_csv_header(const fs::path& csv_path) {
  std::ifstream in(csv_path);
  if (!in) throw IoError("plot: cannot open CSV " + csv_path.string());
  std::string line;
  if (!std::getline(in, line)) {
    throw IoError("plot: CSV " + csv_path.string() + " is empty");
  }
  std::vector<std::string> names;
  std::istringstream fields(line);
  std::string field;
  while (std::getline(fields, field, ',')) names.push_back(header_field(field));
  return names;
}

void plot_csv(const PlotSpec& spec) {
  const Headers headers = read_headers(spec);
  validate(spec, headers);

  // Same directory as the target, so the final rename cannot cross file systems.
  RemoveOnExit png_tmp(temporary_sibling(spec.png));
  TempFile script(fs::temp_directory_path() / "blocksim-plot-XXXXXX.gp", 3);
  {
    const std::string text = make_script(spec, headers, png_tmp.path());
    std::ofstream out(script.path());
    out << text;
    if (!out.flush()) throw IoError("plot: cannot write " + script.path().string());
  }
  script.close();

  const auto [code, output] = run_gnuplot(spec.gnuplot, script.path());
  if (code != 0) {
    throw IoError("plot: gnuplot failed (exit " + std::to_string(code) +
                             ") drawing " + spec.png.string() + ":\n" + output);
  }
  if (!has_png_signature(png_tmp.path())) {
    throw IoError("plot: gnuplot exited normally but wrote no PNG for " +
                             spec.png.string() + ":\n" + output);
  }
  std::error_code ec;
  fs::rename(png_tmp.path(), spec.png, ec);
  if (ec) {
    throw IoError("plot: cannot rename " + png_tmp.path().string() + " to " +
                             spec.png.string() + ": " + ec.message());
  }
  png_tmp.release();
}

PlotSpec default_plot(const fs::path& csv_path, const fs::path& png_path,
                      const std::string& title, const std::vector<std::string>& columns,
                      const std::vector<std::string>& units) {
  if (columns.size() != units.size()) {
    throw std::invalid_argument("plot: " + std::to_string(columns.size()) + " columns but " +
                                std::to_string(units.size()) + " units");
  }
  PlotSpec spec;
  spec.csv = csv_path;
  spec.png = png_path;
  spec.title = title;
  std::vector<std::string> panel_units;  // parallel to spec.panels
  std::vector<std::vector<std::string>> panel_names;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == "time") continue;
    const std::string unit = units[i].empty() ? "-" : units[i];
    auto it = std::find(panel_units.begin(), panel_units.end(), unit);
    if (it == panel_units.end()) {
      panel_units.push_back(unit);
      panel_names.emplace_back();
      spec.panels.emplace_back();
      it = panel_units.end() - 1;
    }
    const auto p = static_cast<std::size_t>(it - panel_units.begin());
    spec.panels[p].series.push_back({columns[i], columns[i], {}});
    panel_names[p].push_back(columns[i]);
  }
  if (spec.panels.empty()) throw std::invalid_argument("plot: no signals to plot");
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    spec.panels[p].y_label = join(panel_names[p]) + " [" + panel_units[p] + "]";
  }
  return spec;
}

}  // namespace blocksim
