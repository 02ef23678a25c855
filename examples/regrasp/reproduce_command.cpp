// `regrasp reproduce`: the thesis's Tables 3.1–3.3 with this project's numbers beside them.
//
// Design: for every polygon, radius and run, one set of grasps is generated and the graph is
// built from the *same* grasps at every overlap (a paired design; the thesis drew new grasps for
// each overlap, §3.7.2, and could not separate the overlap's effect from that noise).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "builtin_data.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "graph_report.hpp"

namespace regrasp::cli {
namespace {

const std::vector<double> kOverlaps{0.80, 0.90, 0.95, 0.97};
const std::vector<int> kRadiusFactors{25, 75};
constexpr double kComponentOverlap = 0.95;  // Table 3.3 is at o = 0.95 (thesis §3.7.2)

// A thesis table: the header and its rows, comment lines dropped.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  const std::vector<std::string>* find(const std::vector<std::string>& key) const {
    for (const auto& r : rows)
      if (std::equal(key.begin(), key.end(), r.begin())) return &r;
    return nullptr;
  }
};

CsvTable parse_csv(std::string_view text) {
  CsvTable t;
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (t.header.empty())
      t.header = std::move(cells);
    else
      t.rows.push_back(std::move(cells));
  }
  return t;
}

std::string fmt(double v, int digits = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

struct Stats {
  double sum = 0, min = 1e300, max = -1e300;
  int count = 0;
  void add(double v) {
    sum += v, ++count;
    min = std::min(min, v), max = std::max(max, v);
  }
  double mean() const { return count ? sum / count : 0; }
};

// Everything measured for one polygon and radius.
struct Cell {
  RejectionCounts counts;
  std::int64_t valid = 0;
  std::map<std::pair<int, double>, Stats> edges;    // (method 0 parallel / 1 sequential, overlap)
  std::array<Stats, 3> largest;                     // parallel, sequential, both at o = 0.95
};

struct Markdown {
  std::ostringstream md, csv;
  void table(const std::vector<std::string>& head) {
    md << '|';
    for (const auto& h : head) md << ' ' << h << " |";
    md << "\n|";
    for (std::size_t k = 0; k < head.size(); ++k) md << (k < 1 ? " --- |" : " ---: |");
    md << '\n';
    for (std::size_t k = 0; k < head.size(); ++k) csv << (k ? "," : "") << head[k];
    csv << '\n';
  }
  void row(const std::vector<std::string>& cells) {
    md << '|';
    for (const auto& c : cells) md << ' ' << c << " |";
    md << '\n';
    for (std::size_t k = 0; k < cells.size(); ++k) csv << (k ? "," : "") << cells[k];
    csv << '\n';
  }
};

std::string thesis_cell(const std::vector<std::string>* row, std::size_t column) {
  return row && column < row->size() ? (*row)[column] : std::string("-");
}

}  // namespace

int reproduce_command(int argc, char** argv) {
  po::options_description options("reproduce options");
  options.add_options()
    ("runs", po::value<int>()->default_value(25), "grasp graphs per polygon and radius (the thesis: 25)")
    ("quick", "a short run: 3 runs (overrides --runs)")
    ("out", po::value<std::string>()->default_value("reproduce"), "directory for the Markdown and CSV tables")
    ("polygons", po::value<std::string>()->default_value("P1,P2,P3,P4"), "comma-separated polygons");
  add_graph_options(options);
  auto vm = parse_subcommand(argc, argv, options, "regrasp reproduce [options]",
                             "Rebuilds the thesis's Tables 3.1 (tries per valid grasp), 3.2 (grasp-graph edges per\n"
                             "overlap) and 3.3 (largest component at o = 0.95) with the sampled backend and\n"
                             "writes them beside the thesis's numbers into --out as Markdown and CSV.");
  if (!vm) return kExitOk;
  const int runs = vm->count("quick") ? 3 : (*vm)["runs"].as<int>();
  if (runs < 1) throw UsageError("--runs: must be at least 1");
  GraphSettings settings = graph_settings_from_options(*vm);
  std::vector<std::string> polygons;
  {
    std::stringstream in((*vm)["polygons"].as<std::string>());
    std::string p;
    while (std::getline(in, p, ','))
      if (!p.empty()) polygons.push_back(p);
  }
  std::vector<NamedPolygon> resolved;
  for (const auto& p : polygons) resolved.push_back(resolve_polygon(p));
  const std::filesystem::path out_dir((*vm)["out"].as<std::string>());
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw UsageError("--out: cannot create " + out_dir.string() + ": " + ec.message());

  const auto started = std::chrono::steady_clock::now();
  std::map<std::pair<std::string, int>, Cell> cells;
  const std::int64_t total = static_cast<std::int64_t>(resolved.size() * kRadiusFactors.size()) * runs *
                             static_cast<std::int64_t>(kOverlaps.size());
  std::int64_t done = 0;
  Progress progress("reproduce: graphs");
  std::uint64_t stream = 0;
  for (const auto& named : resolved) {
    for (int k : kRadiusFactors) {
      const Problem problem(named.polygon, FingerRadius::relative(Rational(k)));
      Cell& cell = cells[{named.name, k}];
      for (int run = 0; run < runs; ++run, ++stream) {
        // The grasp test does not depend on the overlap: one generation serves every overlap.
        sampled::SampledChecker generator(kOverlaps.front());
        Rng rng = Rng::stream(settings.seed, stream);
        const GeneratedGrasps grasps =
            generate_valid_grasps(generator, problem, settings.grasps, rng, settings.max_attempts);
        cell.counts.attempts += grasps.counts.attempts;
        cell.counts.form_closure += grasps.counts.form_closure;
        cell.counts.distance += grasps.counts.distance;
        cell.counts.both += grasps.counts.both;
        cell.valid += static_cast<std::int64_t>(grasps.grasps.size());
        for (double o : kOverlaps) {
          sampled::SampledChecker checker(o);
          const GraspGraph g = build_grasp_graph(checker, problem, grasps, settings.options);
          cell.edges[{0, o}].add(static_cast<double>(g.parallel.edges));
          cell.edges[{1, o}].add(static_cast<double>(g.sequential.edges));
          if (o == kComponentOverlap) {
            cell.largest[0].add(static_cast<double>(g.parallel.largest));
            cell.largest[1].add(static_cast<double>(g.sequential.largest));
            cell.largest[2].add(static_cast<double>(g.combined.largest));
          }
          progress.update(++done, total, named.name + " d/" + std::to_string(k) + " run " + std::to_string(run + 1));
        }
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const CsvTable t31 = parse_csv(thesis_table("3_1")), t32 = parse_csv(thesis_table("3_2")), t33 = parse_csv(thesis_table("3_3"));
  auto per_grasp = [](std::int64_t n, std::int64_t valid) { return fmt(static_cast<double>(n) / static_cast<double>(valid)); };

  Markdown m31;
  m31.table({"polygon", "radius", "thesis attempts", "attempts", "thesis fc", "fc", "thesis dist", "dist", "thesis both", "both"});
  for (int k : kRadiusFactors)
    for (const auto& named : resolved) {
      const Cell& c = cells[{named.name, k}];
      const auto* th = t31.find({named.name, std::to_string(k)});
      m31.row({named.name, "d/" + std::to_string(k), thesis_cell(th, 2), per_grasp(c.counts.attempts, c.valid),
               thesis_cell(th, 3), per_grasp(c.counts.form_closure, c.valid), thesis_cell(th, 4),
               per_grasp(c.counts.distance, c.valid), thesis_cell(th, 5), per_grasp(c.counts.both, c.valid)});
    }

  Markdown m32;
  std::vector<std::string> head32{"polygon", "radius", "method"};
  for (double o : kOverlaps) {
    head32.push_back("thesis o=" + fmt(o));
    head32.push_back("o=" + fmt(o));
  }
  m32.table(head32);
  for (const auto& named : resolved)
    for (int k : kRadiusFactors)
      for (int method = 0; method < 2; ++method) {
        const Cell& c = cells[{named.name, k}];
        const char* mname = method == 0 ? "parallel" : "sequential";
        const auto* th = t32.find({named.name, std::to_string(k), mname});
        std::vector<std::string> row{named.name, "d/" + std::to_string(k), mname};
        for (std::size_t oi = 0; oi < kOverlaps.size(); ++oi) {
          row.push_back(thesis_cell(th, 3 + oi));
          row.push_back(fmt(c.edges.at({method, kOverlaps[oi]}).mean()));
        }
        m32.row(row);
      }

  Markdown m33;
  m33.table({"polygon", "method", "thesis d/25 avg", "d/25 avg", "d/25 min", "d/25 max", "thesis d/75 avg",
             "d/75 avg", "d/75 min", "d/75 max"});
  const char* methods33[3] = {"parallel", "sequential", "both"};
  for (const auto& named : resolved)
    for (int method = 0; method < 3; ++method) {
      const auto* th = t33.find({named.name, methods33[method]});
      const Stats& a = cells[{named.name, 25}].largest[method];
      const Stats& b = cells[{named.name, 75}].largest[method];
      m33.row({named.name, methods33[method], thesis_cell(th, 2), fmt(a.mean()), fmt(a.min, 0), fmt(a.max, 0),
               thesis_cell(th, 5), fmt(b.mean()), fmt(b.min, 0), fmt(b.max, 0)});
    }

  std::ostringstream report;
  report << "# Thesis Tables 3.1-3.3 reproduced\n\n"
         << "Backend: sampled; " << runs << " runs of " << settings.grasps << " grasps per polygon and radius; seed "
         << settings.seed << "; interpolation " << to_string(settings.options.interpolation) << "; mapping "
         << to_string(settings.options.mapping) << ". Each run's grasps are shared by all overlaps (paired design). "
         << "The thesis's polygons are not published, so P1-P4 here match its descriptions only: compare trends, "
         << "not digits. Wall time " << fmt(seconds, 1) << " s.\n\n"
         << "## Table 3.1: tries per valid grasp (rejections per valid grasp)\n\n" << m31.md.str()
         << "\n## Table 3.2: grasp-graph edges (of " << settings.grasps * (settings.grasps - 1) / 2 << "), mean over runs\n\n"
         << m32.md.str() << "\n## Table 3.3: largest connected component at o = 0.95\n\n" << m33.md.str();
  write_file_atomically((out_dir / "table_3_1.csv").string(), m31.csv.str());
  write_file_atomically((out_dir / "table_3_2.csv").string(), m32.csv.str());
  write_file_atomically((out_dir / "table_3_3.csv").string(), m33.csv.str());
  write_file_atomically((out_dir / "table_3_1.md").string(), m31.md.str());
  write_file_atomically((out_dir / "table_3_2.md").string(), m32.md.str());
  write_file_atomically((out_dir / "table_3_3.md").string(), m33.md.str());
  write_file_atomically((out_dir / "report.md").string(), report.str());
  std::cout << report.str() << "\nwritten to " << out_dir.string() << "/ (report.md, table_3_*.md, table_3_*.csv)\n";
  return kExitOk;
}

}  // namespace regrasp::cli
