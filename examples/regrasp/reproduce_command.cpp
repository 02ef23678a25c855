// `regrasp reproduce`: the thesis's Tables 3.1–3.3 and 4.1–4.5 with both backends beside the
// thesis's numbers, and written comparisons of its conclusions (lib/experiments/ does the work).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "regrasp/io/report_html.hpp"
#include "regrasp/experiments/reproduction_plots.hpp"
#include "output_files.hpp"
#include "commands.hpp"
#include "graph_options.hpp"
#include "regrasp/experiments/chapter3_reproduction.hpp"
#include "regrasp/experiments/chapter4_reproduction.hpp"
#include "regrasp/experiments/thesis_tables.hpp"
#include "regrasp/io/builtin_data.hpp"

namespace regrasp::cli {

namespace {

// --chapters: which of chapters 3 and 4 are reproduced.
std::pair<bool, bool> chapters_of(const po::variables_map& vm) {
  bool chapter3 = false, chapter4 = false;
  for (const auto& c : split_commas(vm["chapters"].as<std::string>())) {
    if (c == "3")
      chapter3 = true;
    else if (c == "4")
      chapter4 = true;
    else
      throw UsageError("--chapters: \"" + c + "\" is not 3 or 4");
  }
  if (!chapter3 && !chapter4) throw UsageError("--chapters: give 3, 4 or 3,4");
  return {chapter3, chapter4};
}

// --polygons: each by name or file. A file named after a thesis polygon but holding other
// vertices is labelled by its path: it is compared with nothing of the thesis's.
std::vector<experiments::StudyPolygon> polygons_of(const po::variables_map& vm) {
  std::vector<experiments::StudyPolygon> polygons;
  for (const auto& name : split_commas(vm["polygons"].as<std::string>()))
    if (!name.empty()) {
      NamedPolygon p = resolve_polygon(name);
      if (p.name != name && !experiments::is_thesis_polygon(p.name, p.polygon) && builtin_polygon(p.name))
        p.name = name;
      for (const auto& other : polygons)
        if (other.name == p.name) throw UsageError("--polygons: " + p.name + " is given twice");
      polygons.push_back({p.name, std::move(p.polygon)});
    }
  if (polygons.empty()) throw UsageError("--polygons: give at least one polygon");
  return polygons;
}

// A quick run says so under each report's title, and above what is printed: its counts are
// small, its verdicts indicative.
void mark_quick(const std::string& what, std::vector<std::pair<std::string, std::string>>& files,
                std::string& printed) {
  const std::string note = "> **A quick run** (`regrasp reproduce --quick`): " + what +
                           ". Its figures are noisy and its verdicts on the thesis's conclusions indicative; the "
                           "full runs' reports are in examples/results/.\n\n";
  for (auto& [name, content] : files)
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".md") == 0)
      if (const std::size_t title = content.find("\n\n"); content.rfind("# ", 0) == 0 && title != std::string::npos)
        content.insert(title + 2, note);
  printed = note + printed;
}

// Chapter 3's tables into `files`, its reports and time into `printed`.
void run_chapter3(const std::vector<experiments::StudyPolygon>& polygons, int runs, const RandomGraphSpec& settings,
                  std::vector<std::pair<std::string, std::string>>& files, std::string& printed) {
  const auto started = std::chrono::steady_clock::now();
  Progress progress("reproduce: pairs");
  const experiments::Chapter3Reproduction reproduced = experiments::reproduce_chapter3(
      experiments::chapter3_study_spec(polygons, runs, settings), settings.options.threads, progress.callback());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  files.insert(files.end(), reproduced.files.begin(), reproduced.files.end());
  printed += reproduced.report + '\n' + reproduced.comparison + "\nchapter 3: " + fixed(seconds, 1) + " s\n\n";
}

// Chapter 4's tables into `files`, its reports and time into `printed`.
void run_chapter4(const experiments::RoadmapReproductionSpec& roadmaps,
                  std::vector<std::pair<std::string, std::string>>& files, std::string& printed) {
  const auto started = std::chrono::steady_clock::now();
  Progress progress("reproduce: roadmaps");
  for (auto& file : experiments::reproduce_chapter4(roadmaps, progress.callback())) {
    if (file.first == "chapter4.md" || file.first == "comparison_chapter4.md") printed += file.second + '\n';
    files.push_back(std::move(file));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  printed += "chapter 4: " + fixed(seconds, 1) + " s\n";
}

// Tables 3.2 and 4.1 drawn (reproduction_plots.hpp), each shown at the end of its report, so
// that report.html holds plots as well as tables.
void add_plots(std::vector<std::pair<std::string, std::string>>& files) {
  struct Plot {
    const char *table, *report, *svg, *caption;
    std::string (*draw)(const std::string&);
  };
  const Plot plots[] = {
      {"table_3_2.csv", "report.md", "table_3_2.svg", "Table 3.2 drawn: edges against o", &experiments::table_3_2_plot},
      {"table_4_1.csv", "chapter4.md", "table_4_1.svg", "Table 4.1 drawn: by connection method",
       &experiments::table_4_1_plot}};
  auto named = [&](const char* name) {
    return std::find_if(files.begin(), files.end(), [&](const auto& f) { return f.first == name; });
  };
  for (const Plot& p : plots) {
    const auto table = named(p.table);
    if (table == files.end() || named(p.report) == files.end()) continue;
    std::string svg = p.draw(table->second);
    if (svg.empty()) continue;
    std::string& report = named(p.report)->second;
    report.erase(report.find_last_not_of('\n') + 1);
    report += std::string("\n\n![") + p.caption + "](" + p.svg + ")\n";
    files.push_back({p.svg, std::move(svg)});
  }
}

}  // namespace

int reproduce_command(int argc, char** argv) {
  po::options_description options("reproduce options");
  // clang-format off
  options.add_options()
    ("runs", po::value<int>()->default_value(25), "grasp graphs per polygon and radius (the thesis: 25)")
    ("quick", "a short run (overrides the run counts): chapter 3 with 3 runs, chapter 4 with 1 run, sampled only")
    ("out", po::value<std::string>()->default_value("reproduce"), "directory for the Markdown and CSV tables")
    ("polygons", po::value<std::string>()->default_value("P1,P2,P3,P4"), "comma-separated polygons")
    ("chapters", po::value<std::string>()->default_value("3,4"), "which chapters' tables: 3 (grasp graphs), 4 (roadmaps), or both")
    ("exact-runs", po::value<int>()->default_value(3), "chapter 4: of the runs, how many also with the exact backend (--quick: none)")
    ("improvement-runs", po::value<int>()->default_value(3), "chapter 4: of the runs, how many also measure the section 5.2 options (--quick: none)");
  // clang-format on
  add_graph_options(options);
  auto vm = parse_subcommand(argc, argv, options, "regrasp reproduce [options]",
                             "Rebuilds the thesis's Tables 3.1 (tries per valid grasp), 3.2 (grasp-graph edges per\n"
                             "overlap) and 3.3 (largest component at o = 0.95) with both backends, on the same\n"
                             "grasps, and Tables 4.1-4.5 (roadmaps in the cluttered workspace, all eight connection\n"
                             "methods) with the §5.2 improvements measured; writes them beside the thesis's numbers\n"
                             "into --out as Markdown and CSV, with comparison.md and comparison_chapter4.md: which\n"
                             "of the thesis's conclusions hold here.");
  if (!vm) return kExitOk;
  const int runs = vm->count("quick") ? 3 : (*vm)["runs"].as<int>();
  if (runs < 1) throw UsageError("--runs: must be at least 1");
  const bool quick = vm->count("quick") > 0;
  const int roadmap_runs = quick ? 1 : runs;
  const int exact_runs = std::min(roadmap_runs, quick ? 0 : (*vm)["exact-runs"].as<int>());
  if (exact_runs < 0) throw UsageError("--exact-runs: must not be negative");
  const int improvement_runs = std::min(roadmap_runs, quick ? 0 : (*vm)["improvement-runs"].as<int>());
  if (improvement_runs < 0) throw UsageError("--improvement-runs: must not be negative");
  const auto [chapter3, chapter4] = chapters_of(*vm);
  const RandomGraphSpec settings = graph_spec_from_options(*vm);
  if (settings.grasps < 2) throw UsageError("--grasps: must be at least 2");
  const std::vector<experiments::StudyPolygon> polygons = polygons_of(*vm);
  const std::filesystem::path out_dir((*vm)["out"].as<std::string>());
  prepare_output_directory(out_dir, "--out");

  std::vector<std::pair<std::string, std::string>> files;
  std::string printed;
  if (chapter3) run_chapter3(polygons, runs, settings, files, printed);
  if (chapter4) {
    experiments::RoadmapReproductionSpec roadmaps;
    roadmaps.polygons = polygons;
    roadmaps.runs = roadmap_runs, roadmaps.exact_runs = exact_runs, roadmaps.improvement_runs = improvement_runs;
    roadmaps.graph = settings;
    run_chapter4(roadmaps, files, printed);
  }
  if (quick) {
    std::string what;
    if (chapter3) what += std::to_string(runs) + " runs of chapter 3";
    if (chapter4)
      what += std::string(chapter3 ? ", " : "") + std::to_string(roadmap_runs) +
              " run of chapter 4 with the sampled backend alone";
    mark_quick(what, files, printed);
  }
  add_plots(files);
  // One page with every report of the run, beside the Markdown.
  std::vector<std::string> reports;
  for (const char* name : {"report.md", "comparison.md", "chapter4.md", "comparison_chapter4.md"})
    if (std::any_of(files.begin(), files.end(), [&](const auto& f) { return f.first == name; }))
      reports.push_back(name);
  files.push_back({"report.html", report_html(files, reports)});
  // Everything is computed before anything is written.
  std::vector<std::pair<std::filesystem::path, std::string>> paths;
  for (auto& [name, content] : files) paths.emplace_back(out_dir / name, std::move(content));
  write_files_atomically(paths);
  std::cout << printed << "written to " << out_dir.string() << "/ (" << files.size()
            << " files: the reports printed above and their tables as Markdown and CSV)\n";
  return kExitOk;
}

}  // namespace regrasp::cli
