// The sampling study's outputs from its units alone (docs/sampling-study.md): the CSV tables, the
// Markdown report with its findings, and the plots. One file because every output reads the same
// summary in the same unit order, which is what makes a merge of shards write the same bytes.
#include "regrasp/experiments/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include "regrasp/experiments/study_file.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/report_html.hpp"
#include "regrasp/io/svg_plot.hpp"
#include "regrasp/io/text_table.hpp"

namespace regrasp::experiments {
namespace {

std::string radius_text(int k) { return "d/" + std::to_string(k); }

void add(DecisionTally& a, const DecisionTally& b) {
  a.pairs += b.pairs, a.sampled_valid += b.sampled_valid, a.exact_valid += b.exact_valid;
  a.false_accepts += b.false_accepts, a.false_rejects += b.false_rejects, a.degenerate += b.degenerate;
  a.order_false_accepts += b.order_false_accepts, a.order_false_rejects += b.order_false_rejects;
  a.order_degenerate += b.order_degenerate, a.missed += b.missed;
  a.missed_steps_sum += b.missed_steps_sum, a.missed_radii_sum += b.missed_radii_sum;
  a.missed_steps_max = std::max(a.missed_steps_max, b.missed_steps_max);
  a.missed_radii_max = std::max(a.missed_radii_max, b.missed_radii_max);
  a.missed_epsilon_count += b.missed_epsilon_count, a.missed_epsilon_sum += b.missed_epsilon_sum;
  a.missed_epsilon_max = std::max(a.missed_epsilon_max, b.missed_epsilon_max);
  a.sampled_ns += b.sampled_ns, a.exact_ns += b.exact_ns;
}

// The mean grasp quality of the samples around the missed failures, or "" where none was measured
// (a study file from before the grasp quality).
std::string epsilon_mean(const DecisionTally& t) {
  return t.missed_epsilon_count ? significant(t.missed_epsilon_sum / static_cast<double>(t.missed_epsilon_count), 6)
                                : "";
}

// Truly invalid pairs: the base of the false-accept rate.
std::int64_t exact_invalid(const DecisionTally& t) { return t.pairs - t.exact_valid - t.degenerate; }

double false_accept_rate(const DecisionTally& t) {
  const std::int64_t base = exact_invalid(t);
  return base > 0 ? static_cast<double>(t.false_accepts) / static_cast<double>(base) : 0.0;
}

double per_decision_us(std::int64_t ns, std::int64_t decisions) {
  return decisions > 0 ? static_cast<double>(ns) / 1000.0 / static_cast<double>(decisions) : 0.0;
}

std::string overlap_text(double o) { return significant(o, 6); }

}  // namespace

LargestFigures largest_figures(const std::vector<GraphFigures>& runs) {
  LargestFigures f{0, 1e300, -1e300};
  for (const auto& r : runs) {
    f.mean += static_cast<double>(r.largest);
    f.min = std::min(f.min, static_cast<double>(r.largest));
    f.max = std::max(f.max, static_cast<double>(r.largest));
  }
  if (runs.empty()) return {};
  f.mean /= static_cast<double>(runs.size());
  return f;
}

namespace {

double mean_components(const std::vector<GraphFigures>& runs) {
  double s = 0;
  for (const auto& r : runs) s += static_cast<double>(r.components);
  return runs.empty() ? 0 : s / static_cast<double>(runs.size());
}

}  // namespace

double mean_edges(const std::vector<GraphFigures>& runs) {
  double s = 0;
  for (const auto& r : runs) s += static_cast<double>(r.edges);
  return runs.empty() ? 0 : s / static_cast<double>(runs.size());
}

double mean_largest(const std::vector<GraphFigures>& runs) { return largest_figures(runs).mean; }

// ---- summaries ----

StudySummary summarise(const StudyData& data) {
  const auto& spec = data.spec;
  StudySummary s(spec.polygons.size(),
                 std::vector<std::vector<std::array<std::vector<ConfigSummary>, 3>>>(
                     spec.radius_factors.size(),
                     std::vector<std::array<std::vector<ConfigSummary>, 3>>(spec.interpolations.size())));
  for (auto& by_radius : s)
    for (auto& by_interp : by_radius)
      for (auto& by_method : by_interp)
        for (auto& by_overlap : by_method) by_overlap.assign(spec.overlaps.size(), ConfigSummary{});
  const auto units = study_units(spec);
  for (const auto& r : data.units) {
    const StudyUnit& u = units[static_cast<std::size_t>(r.unit)];
    for (std::size_t i = 0; i < spec.interpolations.size(); ++i)
      for (int m = 0; m < 3; ++m)
        for (std::size_t o = 0; o < spec.overlaps.size(); ++o) {
          ConfigSummary& c = s[u.polygon][u.radius][i][m][o];
          const DecisionTally& t = r.tallies[i][m][o];
          add(c.total, t);
          c.sampled_runs.push_back(t.sampled_graph);
          c.exact_runs.push_back(t.exact_graph);
        }
  }
  return s;
}

namespace {

// The x position of an overlap on the plots: −log10(1 − o), so 0.9, 0.99, 0.999 are equally spaced.
double overlap_x(double o) { return -std::log10(1 - o); }

std::vector<std::pair<double, std::string>> overlap_ticks(const std::vector<double>& overlaps) {
  std::vector<std::pair<double, std::string>> ticks;
  double last = -1e300;
  for (double o : overlaps)
    if (overlap_x(o) - last > 0.3) {  // keep labels apart
      ticks.push_back({overlap_x(o), overlap_text(o)});
      last = overlap_x(o);
    }
  return ticks;
}

const char* const kColours[2] = {"#1f77b4", "#d95f02"};

struct Writer {
  const StudyData& data;
  const SamplingStudySpec& spec;
  StudySummary summary;
  std::vector<std::pair<std::string, std::string>> files;

  explicit Writer(const StudyData& d) : data(d), spec(d.spec), summary(summarise(d)) {}

  const ConfigSummary& at(std::size_t p, std::size_t r, std::size_t i, int m, std::size_t o) const {
    return summary[p][r][i][m][o];
  }

  // The sum over everything but the overlap and (optionally) the method.
  DecisionTally pooled(std::size_t o, int method = -1) const {
    DecisionTally t;
    for (std::size_t p = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
        for (std::size_t i = 0; i < spec.interpolations.size(); ++i)
          for (int m = 0; m < 2; ++m)
            if (method < 0 || method == m) add(t, at(p, r, i, m, o).total);
    return t;
  }

  void sampling_csv() {
    TextTable t({"polygon",
                 "radius_factor",
                 "method",
                 "interpolation",
                 "overlap",
                 "pairs",
                 "false_accepts",
                 "false_rejects",
                 "degenerate",
                 "sampled_valid",
                 "exact_valid",
                 "false_accept_rate",
                 "order_false_accepts",
                 "order_false_rejects",
                 "order_degenerate",
                 "missed",
                 "missed_mean_radii",
                 "missed_max_radii",
                 "missed_mean_steps",
                 "missed_max_steps",
                 "missed_epsilon_mean",
                 "missed_epsilon_max"});
    for_each_config([&](std::size_t p, std::size_t r, std::size_t i, int m, std::size_t o) {
      const DecisionTally& d = at(p, r, i, m, o).total;
      const double n = d.missed > 0 ? static_cast<double>(d.missed) : 1.0;
      t.row({spec.polygons[p].name,
             std::to_string(spec.radius_factors[r]),
             std::string(method_name(m)),
             std::string(to_string(spec.interpolations[i])),
             overlap_text(spec.overlaps[o]),
             std::to_string(d.pairs),
             std::to_string(d.false_accepts),
             std::to_string(d.false_rejects),
             std::to_string(d.degenerate),
             std::to_string(d.sampled_valid),
             std::to_string(d.exact_valid),
             significant(false_accept_rate(d), 6),
             std::to_string(d.order_false_accepts),
             std::to_string(d.order_false_rejects),
             std::to_string(d.order_degenerate),
             std::to_string(d.missed),
             significant(d.missed_radii_sum / n, 6),
             significant(d.missed_radii_max, 6),
             significant(d.missed_steps_sum / n, 6),
             significant(d.missed_steps_max, 6),
             epsilon_mean(d),
             d.missed_epsilon_count ? significant(d.missed_epsilon_max, 6) : ""});
    });
    files.push_back({"sampling.csv", t.csv()});
  }

  void graphs_csv() {
    TextTable t({"polygon", "radius_factor", "method", "interpolation", "overlap", "runs", "edges_sampled",
                 "edges_exact", "largest_sampled", "largest_exact", "largest_sampled_min", "largest_sampled_max",
                 "largest_exact_min", "largest_exact_max", "components_sampled", "components_exact"});
    for_each_config(
        [&](std::size_t p, std::size_t r, std::size_t i, int m, std::size_t o) {
          const ConfigSummary& c = at(p, r, i, m, o);
          const LargestFigures ls = largest_figures(c.sampled_runs), le = largest_figures(c.exact_runs);
          t.row({spec.polygons[p].name, std::to_string(spec.radius_factors[r]), std::string(method_name(m)),
                 std::string(to_string(spec.interpolations[i])), overlap_text(spec.overlaps[o]),
                 std::to_string(c.sampled_runs.size()), fixed(mean_edges(c.sampled_runs)),
                 fixed(mean_edges(c.exact_runs)), fixed(ls.mean), fixed(le.mean), fixed(ls.min, 0), fixed(ls.max, 0),
                 fixed(le.min, 0), fixed(le.max, 0), fixed(mean_components(c.sampled_runs)),
                 fixed(mean_components(c.exact_runs))});
        },
        3);
    files.push_back({"graphs.csv", t.csv()});
  }

  void timing_csv() {
    TextTable t({"polygon", "radius_factor", "method", "interpolation", "overlap", "decisions", "sampled_us",
                 "exact_us", "sampled_over_exact"});
    for_each_config([&](std::size_t p, std::size_t r, std::size_t i, int m, std::size_t o) {
      const DecisionTally& d = at(p, r, i, m, o).total;
      const double s = per_decision_us(d.sampled_ns, d.pairs), e = per_decision_us(d.exact_ns, d.pairs);
      t.row({spec.polygons[p].name, std::to_string(spec.radius_factors[r]), std::string(method_name(m)),
             std::string(to_string(spec.interpolations[i])), overlap_text(spec.overlaps[o]), std::to_string(d.pairs),
             significant(s, 4), significant(e, 4), significant(e > 0 ? s / e : 0, 3)});
    });
    files.push_back({"timing.csv", t.csv()});
  }

  template <class F>
  void for_each_config(F&& f, int methods = 2) const {
    for (std::size_t p = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
        for (int m = 0; m < methods; ++m)
          for (std::size_t i = 0; i < spec.interpolations.size(); ++i)
            for (std::size_t o = 0; o < spec.overlaps.size(); ++o) f(p, r, i, m, o);
  }

  std::vector<PlotPanel> panels() const {
    std::vector<PlotPanel> out;
    for (std::size_t p = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
        out.push_back({spec.polygons[p].name + ", r = " + radius_text(spec.radius_factors[r]), {}});
    return out;
  }

  void false_accept_plot() {
    std::vector<PlotPanel> ps = panels();
    for (std::size_t p = 0, k = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r, ++k)
        for (int m = 0; m < 2; ++m)
          for (std::size_t i = 0; i < spec.interpolations.size(); ++i) {
            PlotSeries s{std::string(m == 0 ? "M_p" : "M_s") + ", " + std::string(to_string(spec.interpolations[i])),
                         kColours[m],
                         i > 0,
                         {}};
            for (std::size_t o = 0; o < spec.overlaps.size(); ++o)
              s.points.push_back({overlap_x(spec.overlaps[o]), false_accept_rate(at(p, r, i, m, o).total)});
            ps[k].series.push_back(std::move(s));
          }
    PlotLayout layout{"False accepts of the sampled decision against the exact oracle",
                      "sample overlap o",
                      "false accepts / truly invalid regrasps",
                      "the same pairs at every overlap; x spaced by -log10(1-o); hollow markers on the floor: none",
                      overlap_ticks(spec.overlaps),
                      true,
                      static_cast<int>(std::max<std::size_t>(1, spec.radius_factors.size()))};
    files.push_back({"false_accepts.svg", svg_panel_grid(ps, layout)});
  }

  void time_plot() {
    std::vector<PlotPanel> ps = panels();
    for (std::size_t p = 0, k = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r, ++k)
        for (int m = 0; m < 2; ++m) {
          PlotSeries sampled{std::string(m == 0 ? "M_p" : "M_s") + " sampled", kColours[m], false, {}};
          PlotSeries exact{std::string(m == 0 ? "M_p" : "M_s") + " exact", kColours[m], true, {}};
          for (std::size_t o = 0; o < spec.overlaps.size(); ++o) {
            DecisionTally t;
            for (std::size_t i = 0; i < spec.interpolations.size(); ++i) add(t, at(p, r, i, m, o).total);
            sampled.points.push_back({overlap_x(spec.overlaps[o]), per_decision_us(t.sampled_ns, t.pairs)});
            exact.points.push_back({overlap_x(spec.overlaps[o]), per_decision_us(t.exact_ns, t.pairs)});
          }
          ps[k].series.push_back(std::move(sampled));
          ps[k].series.push_back(std::move(exact));
        }
    PlotLayout layout{"Time per regrasp decision",
                      "sample overlap o",
                      "microseconds per pair",
                      "M_s: all 24 orders; both interpolations pooled; dashed: the exact backend (no overlap)",
                      overlap_ticks(spec.overlaps),
                      true,
                      static_cast<int>(std::max<std::size_t>(1, spec.radius_factors.size()))};
    files.push_back({"time_per_decision.svg", svg_panel_grid(ps, layout)});
  }

  // Where sampling missed a failure, how close to losing form closure its samples were: their ε
  // against the grasps' (docs/model.md §15).
  std::string quality_finding(const DecisionTally& all) const {
    std::int64_t grasps = 0;
    double sum = 0;
    for (const auto& u : data.units) grasps += u.grasp_epsilon_count, sum += u.grasp_epsilon_sum;
    if (!all.missed_epsilon_count || !grasps) return "";
    const double missed = all.missed_epsilon_sum / static_cast<double>(all.missed_epsilon_count);
    const double typical = sum / static_cast<double>(grasps);
    std::ostringstream f;
    f << "- **Grasp quality where sampling misses.** The samples on either side of a missed failing interval (the "
      << "lesser of the two) have ε at most " << significant(all.missed_epsilon_max, 3) << ", mean "
      << significant(missed, 3) << ", " << significant(missed / typical, 2) << " times the study's grasps' mean ε "
      << significant(typical, 3) << " (docs/model.md §15)"
      << (all.missed_epsilon_max < typical / 2 ? ": every failure sampling missed lies where ε dips.\n"
          : missed < typical / 2               ? ": most failures sampling missed lie where ε dips, not all.\n"
                                               : ": sampling misses failures where ε looks sound too.\n");
    return f.str();
  }

  // The draws behind the grasps, and how often the backends classified one differently.
  std::string draws_summary() const {
    std::int64_t attempts = 0, disagreements = 0, undecided = 0;
    for (const auto& u : data.units)
      attempts += u.exact_draws.attempts, disagreements += u.grasp_disagreements, undecided += u.exact_draws.undecided;
    return std::to_string(attempts) + ", of which the two backends classified " + std::to_string(disagreements) +
           " differently and the exact backend left " + std::to_string(undecided) + " degenerate";
  }

  // Sampled minus exact graphs at every overlap, pooled over polygons, radii and interpolations.
  std::string graph_effect() const {
    std::vector<std::string> head{"graph (sampled − exact)"};
    for (double o : spec.overlaps) head.push_back("o=" + overlap_text(o));
    TextTable t(head);
    for (int m = 0; m < 3; ++m)
      for (int largest = 0; largest < 2; ++largest) {
        std::vector<std::string> row{std::string(method_name(m)) + (largest ? " largest component" : " edges")};
        for (std::size_t o = 0; o < spec.overlaps.size(); ++o) {
          double d = 0;
          int n = 0;
          for (std::size_t p = 0; p < spec.polygons.size(); ++p)
            for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
              for (std::size_t i = 0; i < spec.interpolations.size(); ++i, ++n) {
                const ConfigSummary& c = at(p, r, i, m, o);
                d += largest ? mean_largest(c.sampled_runs) - mean_largest(c.exact_runs)
                             : mean_edges(c.sampled_runs) - mean_edges(c.exact_runs);
              }
          row.push_back(std::string("+").append(fixed(n ? d / n : 0)));
        }
        t.row(row);
      }
    return "Mean difference per graph between the sampled and the exact grasp graph (all configurations):\n\n" +
           t.markdown();
  }

  std::string findings() const {
    std::ostringstream f;
    const std::size_t no = spec.overlaps.size();
    DecisionTally all;
    for (std::size_t o = 0; o < no; ++o) add(all, pooled(o));
    const DecisionTally first = pooled(0);
    f << "- **Decisions.** " << first.pairs << " regrasp decisions per overlap (pairs × methods × interpolations), "
      << "each made by the sampled backend at every overlap and by the exact backend.\n";
    f << "- **False accepts** (sampled valid, exact invalid), all configurations pooled:";
    for (std::size_t o = 0; o < no; ++o) {
      const DecisionTally t = pooled(o);
      f << (o ? "; " : " ") << "o = " << overlap_text(spec.overlaps[o]) << ": " << t.false_accepts << " ("
        << significant(100 * false_accept_rate(t), 3) << "% of the truly invalid)";
    }
    f << ".\n";
    for (int m = 0; m < 2; ++m) {
      const DecisionTally a = pooled(0, m), b = pooled(no - 1, m);
      f << "  - " << (m == 0 ? "M_p" : "M_s") << ": " << a.false_accepts << " at o = " << overlap_text(spec.overlaps[0])
        << ", " << b.false_accepts << " at o = " << overlap_text(spec.overlaps[no - 1]) << ".\n";
    }
    f << "- **False rejects** (sampled invalid, exact valid): " << all.false_rejects
      << (all.false_rejects == 0 ? " — none, as docs/model.md §8's contract and the sampling proof say"
                                 : " — see below")
      << "; (pair, order) false rejects: " << all.order_false_rejects << ".\n";
    f << "- **Degenerate** exact answers: " << first.degenerate << " of " << first.pairs
      << " decisions (excluded from both counts); orders found degenerate while checking false accepts: "
      << all.order_degenerate << ".\n";
    f << "- **Missed failing intervals** (" << all.missed << " measured): longest "
      << significant(all.missed_radii_max, 3) << " r of finger travel, at most " << significant(all.missed_steps_max, 3)
      << " of a sample step (a missed interval lies between two "
      << "samples, so it is always shorter than one step); mean "
      << significant(all.missed ? all.missed_radii_sum / static_cast<double>(all.missed) : 0, 3) << " r.\n";
    f << quality_finding(all);
    f << "- **Proportional to the step.** False-accept rate divided by (1 − o):";
    for (std::size_t o = 0; o < no; ++o)
      f << (o ? "," : "") << ' ' << significant(false_accept_rate(pooled(o)) / (1 - spec.overlaps[o]), 3);
    f << " — the rate falls about in proportion to the sample step.\n";
    if (spec.timing) {
      f << "- **Time per decision** (µs, all configurations pooled):";
      for (int m = 0; m < 2; ++m) {
        f << (m ? "; " : " ") << (m == 0 ? "M_p" : "M_s (all orders)") << " exact "
          << significant(per_decision_us(pooled(0, m).exact_ns, pooled(0, m).pairs), 3) << ", sampled";
        for (std::size_t o = 0; o < no; ++o)
          f << (o ? "," : "") << ' ' << significant(per_decision_us(pooled(o, m).sampled_ns, pooled(o, m).pairs), 3);
      }
      f << ".\n";
    }
    return f.str();
  }

  // What the study ran, and its grasp draws (and time).
  std::string introduction() {
    std::ostringstream md;
    std::string names;
    for (const auto& p : spec.polygons) names += (names.empty() ? "" : ", ") + p.name;
    std::string radii, overlaps, interps;
    for (int k : spec.radius_factors) radii += (radii.empty() ? "" : ", ") + radius_text(k);
    for (double o : spec.overlaps) overlaps += (overlaps.empty() ? "" : ", ") + overlap_text(o);
    for (auto i : spec.interpolations) interps += (interps.empty() ? "" : ", ") + std::string(to_string(i));
    md << "# Sampling against the exact oracle\n\n"
       << "Made by regrasp " << spec.program_version << " (commit " << spec.program_commit << ").\n\n"
       << "Polygons " << names << "; radii " << radii << "; overlaps " << overlaps << "; methods M_p and M_s; "
       << "interpolations " << interps << "; " << spec.runs << " runs of " << spec.grasps << " grasps ("
       << spec.grasps * (spec.grasps - 1) / 2 << " pairs each); seed " << spec.seed << "; mapping "
       << to_string(spec.mapping) << ". Grasps are drawn until " << spec.grasps
       << " are valid for the exact backend; every pair is decided by the sampled backend at every overlap and by the "
       << "exact backend (a paired design). A *false accept* is a pair the sampled backend accepts and the exact one "
       << "proves invalid; its rate is taken over the truly invalid pairs. For M_s a pair is accepted when some "
       << "order is; (pair, order) counts are in `sampling.csv`.\n";
    if (spec.timing) {
      double seconds = 0;
      std::set<int> threads;
      for (const auto& u : data.units) seconds += static_cast<double>(u.wall_ns) * 1e-9, threads.insert(u.threads);
      std::string t;
      for (int k : threads) t += (t.empty() ? "" : " or ") + std::to_string(k);
      md << "\nThe units took " << fixed(seconds, 1) << " s of wall time on " << t
         << " threads (summed over shards when merged). Grasp draws: " << draws_summary() << ".\n";
    } else {
      md << "\nGrasp draws: " << draws_summary() << ".\n";
    }
    return md.str();
  }

  // False accepts per configuration.
  std::string false_accepts_section() {
    std::ostringstream md;
    std::vector<std::string> head{"polygon", "radius", "method", "interpolation", "invalid"};
    for (double o : spec.overlaps) head.push_back("o=" + overlap_text(o));
    TextTable fa(head, 4);
    for (std::size_t p = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
        for (int m = 0; m < 2; ++m)
          for (std::size_t i = 0; i < spec.interpolations.size(); ++i) {
            std::vector<std::string> row{spec.polygons[p].name, radius_text(spec.radius_factors[r]),
                                         std::string(method_name(m)), std::string(to_string(spec.interpolations[i])),
                                         std::to_string(exact_invalid(at(p, r, i, m, 0).total))};
            for (std::size_t o = 0; o < spec.overlaps.size(); ++o)
              row.push_back(std::to_string(at(p, r, i, m, o).total.false_accepts));
            fa.row(row);
          }
    md << "\n## False accepts per configuration\n\nCounts of pairs over all runs; `invalid` is the number of truly "
          "invalid pairs (the rate's base).\n\n"
       << fa.markdown() << "\n![false-accept rate against overlap](false_accepts.svg)\n";

    return md.str();
  }

  // The longest failing intervals the samples stepped over.
  std::string missed_section() {
    std::ostringstream md;
    std::vector<std::string> mhead{"polygon", "radius", "method"};
    for (double o : spec.overlaps) mhead.push_back("o=" + overlap_text(o));
    TextTable mt(mhead, 3);
    for (std::size_t p = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
        for (int m = 0; m < 2; ++m) {
          std::vector<std::string> row{spec.polygons[p].name, radius_text(spec.radius_factors[r]),
                                       std::string(method_name(m))};
          for (std::size_t o = 0; o < spec.overlaps.size(); ++o) {
            DecisionTally t;
            for (std::size_t i = 0; i < spec.interpolations.size(); ++i) add(t, at(p, r, i, m, o).total);
            row.push_back(
                t.missed ? significant(t.missed_radii_max, 2) + " (" + significant(t.missed_steps_max, 2) + ")" : "-");
          }
          mt.row(row);
        }
    md << "\n## Missed failing intervals\n\nThe longest failing interval the samples stepped over, as the fastest "
          "finger's travel over it in units of r, and in brackets as a fraction of the sample step (both "
          "interpolations; `-`: none missed).\n\n"
       << mt.markdown();

    return md.str();
  }

  // The grasp graphs: edges and largest components (Tables 3.2 and 3.3).
  std::string graph_sections() {
    std::ostringstream md;
    std::vector<std::string> ghead{"polygon", "radius", "method", "interpolation", "exact"};
    for (double o : spec.overlaps) ghead.push_back("o=" + overlap_text(o));
    TextTable ge(ghead, 4), gl(ghead, 4);
    for (std::size_t p = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
        for (int m = 0; m < 3; ++m)
          for (std::size_t i = 0; i < spec.interpolations.size(); ++i) {
            const std::vector<std::string> lead{spec.polygons[p].name, radius_text(spec.radius_factors[r]),
                                                std::string(method_name(m)),
                                                std::string(to_string(spec.interpolations[i]))};
            std::vector<std::string> e = lead, l = lead;
            e.push_back(fixed(mean_edges(at(p, r, i, m, 0).exact_runs)));
            l.push_back(fixed(mean_largest(at(p, r, i, m, 0).exact_runs)));
            for (std::size_t o = 0; o < spec.overlaps.size(); ++o) {
              e.push_back(fixed(mean_edges(at(p, r, i, m, o).sampled_runs)));
              l.push_back(fixed(mean_largest(at(p, r, i, m, o).sampled_runs)));
            }
            ge.row(e);
            gl.row(l);
          }
    md << "\n## Grasp-graph edges (the quantity of Table 3.2)\n\nMean over runs, of "
       << spec.grasps * (spec.grasps - 1) / 2 << "; `combined` is the union graph M_p + M_s.\n\n"
       << ge.markdown() << "\n## Largest connected component (the quantity of Table 3.3)\n\nMean over runs, of "
       << spec.grasps << " grasps.\n\n"
       << gl.markdown();

    return md.str();
  }

  // Time per decision (a timed study only).
  std::string timing_section() {
    std::ostringstream md;
    std::vector<std::string> thead{"polygon", "radius", "method", "exact µs"};
    for (double o : spec.overlaps) thead.push_back("o=" + overlap_text(o));
    TextTable tt(thead, 3);
    for (std::size_t p = 0; p < spec.polygons.size(); ++p)
      for (std::size_t r = 0; r < spec.radius_factors.size(); ++r)
        for (int m = 0; m < 2; ++m) {
          DecisionTally base;
          for (std::size_t i = 0; i < spec.interpolations.size(); ++i) add(base, at(p, r, i, m, 0).total);
          const double exact = per_decision_us(base.exact_ns, base.pairs);
          std::vector<std::string> row{spec.polygons[p].name, radius_text(spec.radius_factors[r]),
                                       std::string(method_name(m)), significant(exact, 3)};
          for (std::size_t o = 0; o < spec.overlaps.size(); ++o) {
            DecisionTally t;
            for (std::size_t i = 0; i < spec.interpolations.size(); ++i) add(t, at(p, r, i, m, o).total);
            row.push_back(significant(exact > 0 ? per_decision_us(t.sampled_ns, t.pairs) / exact : 0, 3));
          }
          tt.row(row);
        }
    md << "\n## Time per decision\n\nThe exact backend's time per pair, and the sampled backend's as a multiple of "
          "it (M_s: all 24 orders; both interpolations pooled; measured while both threads worked).\n\n"
       << tt.markdown() << "\n![time per decision against overlap](time_per_decision.svg)\n";
    return md.str();
  }

  void report() {
    std::ostringstream md;
    md << introduction() << "\n## Findings\n\n"
       << findings() << "\n"
       << graph_effect() << false_accepts_section() << missed_section() << graph_sections();
    if (spec.timing) md << timing_section();
    files.push_back({"report.md", md.str()});
  }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> study_files(const StudyData& data) {
  Writer w(data);
  w.files.push_back({"study.jsonl", raw_study_text(data.spec, Shard{}, data.units)});
  w.sampling_csv();
  w.graphs_csv();
  w.false_accept_plot();
  if (data.spec.timing) {
    w.timing_csv();
    w.time_plot();
  }
  w.report();
  w.files.push_back({"report.html", report_html(w.files, {"report.md"})});
  return w.files;
}

}  // namespace regrasp::experiments
