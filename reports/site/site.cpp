#include "arcverify/reports/site.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "arcverify/history/history_store.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/output_directory.hpp"
#include "arcverify/solver/problem.hpp"
#include "site_pages.hpp"

namespace arcverify::reports {
namespace {

namespace fs = std::filesystem;

// Writes `text` to OUT/NAME unless the file there already holds exactly these bytes.
class SiteWriter {
 public:
  SiteWriter(std::string out, SiteOutcome& outcome) : out_(std::move(out)), outcome_(outcome) {}
  void write(const std::string& name, const std::string& text) {
    const std::string path = out_ + "/" + name;
    if (fs::exists(path) && fs::file_size(path) == text.size()) {
      std::ifstream in(path, std::ios::binary);
      std::ostringstream held;
      held << in.rdbuf();
      if (held.str() == text) {
        ++outcome_.unchanged;
        return;
      }
    }
    fs::create_directories(fs::path(path).parent_path());
    write_text_atomically(path, text);
    ++outcome_.written;
  }

 private:
  std::string out_;
  SiteOutcome& outcome_;
};

std::vector<SiteSeries> read_series(history::HistoryStore& store) {
  std::vector<std::string> hashes;  // in order of each grid's latest run, newest first
  const auto all = store.runs();
  for (auto it = all.rbegin(); it != all.rend(); ++it)
    if (std::find(hashes.begin(), hashes.end(), it->grid_hash) == hashes.end())
      hashes.push_back(it->grid_hash);
  std::vector<SiteSeries> out;
  for (const auto& hash : hashes) {
    SiteSeries s;
    s.trend = history::build_trend(store, hash, 0);
    for (const auto& r : s.trend.runs) {
      s.details.push_back(store.detail(r.id));
      s.summaries.push_back(summary_from_json(store.summary(r.id), "run " + std::to_string(r.id)));
      s.hunts.push_back(store.hunt(r.id));
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The run's directory under --runs-root: by its recorded path when that lies inside the root,
// else by its base name.
std::string report_of(const std::string& runs_root, const history::RunRecord& r) {
  if (runs_root.empty()) return "";
  const fs::path root = fs::absolute(runs_root).lexically_normal();
  const fs::path dir = fs::path(r.run_dir);
  for (const fs::path& candidate : {dir, root / dir.filename()}) {
    const auto rel = candidate.lexically_relative(root);
    if (!rel.empty() && *rel.begin() != ".." && fs::is_regular_file(candidate / "report.html"))
      return (candidate / "report.html").string();
  }
  return "";
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Located {
  const SiteSeries* series = nullptr;
  std::size_t index = 0;
};

using ComparePairs = std::map<std::string, std::pair<Located, Located>>;  // by page name

void add_pair(ComparePairs& pairs, const Located& a, const Located& b) {
  pairs.emplace(compare_page(a.series->trend.runs[a.index].id, b.series->trend.runs[b.index].id),
                std::pair<Located, Located>{a, b});
}

// Each run against its predecessor and against its series' first.
void add_series_pairs(ComparePairs& pairs, const SiteSeries& s) {
  for (std::size_t i = 1; i < s.trend.runs.size(); ++i) {
    add_pair(pairs, {&s, i - 1}, {&s, i});
    if (i > 1) add_pair(pairs, {&s, 0}, {&s, i});
  }
}

void write_compare(SiteWriter& w, const std::string& name, const Located& a, const Located& b) {
  const auto c = history::compare_runs(a.series->details[a.index], a.series->summaries[a.index],
                                       b.series->details[b.index], b.series->summaries[b.index]);
  w.write(name, to_html(compare_document(c)));
}

void write_series(SiteWriter& w, const SiteSeries& s, const SiteOptions& o, Plotter& plotter) {
  w.write(series_page(s.trend.grid_hash), to_html(series_document(s, plotter)));
  for (std::size_t i = 0; i < s.trend.runs.size(); ++i) {
    const auto& r = s.trend.runs[i];
    const std::string report = report_of(o.runs_root, r);
    if (!report.empty()) w.write(run_report_copy(r.id), slurp(report));
    w.write(run_page(r.id), to_html(run_document(s, i, !report.empty())));
  }
}

std::map<long long, Located> locate(const std::vector<SiteSeries>& series) {
  std::map<long long, Located> where;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.trend.runs.size(); ++i) where[s.trend.runs[i].id] = {&s, i};
  return where;
}

// Every pair on request is of stored runs of one series: checked before anything is written.
void check_requested(const std::map<long long, Located>& where, const SiteOptions& o) {
  for (const auto& [a, b] : o.extra_compares) {
    for (const long long id : {a, b})
      if (!where.count(id))
        throw InvalidInput("--compare " + std::to_string(a) + "-" + std::to_string(b) + ": run " +
                           std::to_string(id) + ": no such run in " + o.db);
    if (where.at(a).series != where.at(b).series)
      throw InvalidInput("--compare " + std::to_string(a) + "-" + std::to_string(b) +
                         ": the runs are of different grids; compare two runs of one series");
  }
}

}  // namespace

SiteOutcome publish_site(const SiteOptions& o) {
  history::HistoryStore store(o.db);
  store.latest_id();  // an empty store: refused before anything is written
  const auto series = read_series(store);
  std::vector<SiteRegression> regressions;
  std::vector<SiteNewFlags> new_flags;
  SiteOutcome outcome;
  for (const auto& s : series) {
    for (auto& r : regressions_of(s)) regressions.push_back(std::move(r));
    for (auto& n : new_flags_of(s)) new_flags.push_back(std::move(n));
    for (const auto& r : s.trend.latest_regressions)
      outcome.latest_regressions.push_back(s.trend.grid_hash + " " + r);
    outcome.runs += static_cast<long long>(s.trend.runs.size());
  }
  outcome.series = static_cast<long long>(series.size());
  outcome.regressions = static_cast<long long>(regressions.size());
  const auto where = locate(series);
  check_requested(where, o);
  make_output_directory(o.out_dir);
  ComparePairs pairs;
  for (const auto& [a, b] : o.extra_compares) add_pair(pairs, where.at(a), where.at(b));
  for (const auto& s : series) add_series_pairs(pairs, s);
  std::vector<std::string> compare_names;
  for (const auto& entry : pairs) compare_names.push_back(entry.first);
  SiteWriter w(o.out_dir, outcome);
  // The index, its JSON and the feed first: a publish killed midway leaves a site this command
  // recognises as its own (index.json, regressions.xml) and completes when run again.
  w.write(site_marker, site_json(series, regressions, new_flags, compare_names).dump(1) + "\n");
  w.write("regressions.xml", atom_feed(series, regressions, new_flags));
  w.write("index.html", to_html(index_document(series, regressions)));
  Plotter plotter;
  for (const auto& s : series) write_series(w, s, o, plotter);
  for (const auto& [name, pair] : pairs) write_compare(w, name, pair.first, pair.second);
  return outcome;
}

}  // namespace arcverify::reports
