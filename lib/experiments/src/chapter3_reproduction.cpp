#include "regrasp/experiments/chapter3_reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "regrasp/experiments/study_report.hpp"
#include "regrasp/experiments/thesis_tables.hpp"
#include "regrasp/io/program_version.hpp"
#include "regrasp/io/text_table.hpp"

namespace regrasp::experiments {
namespace {

const std::vector<double> kThesisOverlaps{0.80, 0.90, 0.95, 0.97};
const std::vector<int> kRadiusFactors{25, 75};
constexpr std::size_t kComponentOverlap = 2;  // Tables 3.3 and the comparison are at o = 0.95 (thesis §3.7.2)

// Everything the tables and the comparison read, for one polygon and radius.
struct Reproduction {
  const SamplingStudySpec& spec;
  const StudyData& data;
  StudySummary summary;
  CsvTable t31, t32, t33;

  const ConfigSummary& at(std::size_t p, std::size_t r, int m, std::size_t o) const { return summary[p][r][0][m][o]; }
  double sampled_edges(std::size_t p, std::size_t r, int m, std::size_t o = kComponentOverlap) const {
    return mean_edges(at(p, r, m, o).sampled_runs);
  }
  double exact_edges(std::size_t p, std::size_t r, int m) const { return mean_edges(at(p, r, m, 0).exact_runs); }
  // The thesis's row for polygon p (its name, then `rest`), none when p is not the thesis's
  // polygon of that name (a file called P1.json is compared with nothing).
  const std::vector<std::string>* thesis_row(const CsvTable& t, std::size_t p, std::vector<std::string> rest) const {
    if (!is_thesis_polygon(spec.polygons[p].name, spec.polygons[p].polygon)) return nullptr;
    rest.insert(rest.begin(), spec.polygons[p].name);
    return t.find(rest);
  }
  // The thesis's figure for polygon p, NaN when p is not the thesis's polygon of that name.
  double thesis_edges(std::size_t p, std::size_t r, int m, std::size_t o = kComponentOverlap) const {
    if (!is_thesis_polygon(spec.polygons[p].name, spec.polygons[p].polygon)) return std::nan("");
    return t32.number({spec.polygons[p].name, std::to_string(spec.radius_factors[r]), std::string(method_name(m))},
                      3 + o);
  }
  // Rejection counts summed over runs.
  RejectionCounts draws(std::size_t p, std::size_t r, bool exact, std::int64_t& valid) const {
    RejectionCounts c;
    valid = 0;
    const auto units = study_units(spec);
    for (const auto& u : data.units) {
      const StudyUnit& su = units[static_cast<std::size_t>(u.unit)];
      if (static_cast<std::size_t>(su.polygon) != p || static_cast<std::size_t>(su.radius) != r) continue;
      const RejectionCounts& d = exact ? u.exact_draws : u.sampled_draws;
      c.attempts += d.attempts, c.form_closure += d.form_closure, c.distance += d.distance, c.both += d.both;
      valid += exact ? spec.grasps : u.sampled_valid_draws;
    }
    return c;
  }
};

std::string per(std::int64_t n, std::int64_t valid) {
  return valid ? fixed(static_cast<double>(n) / static_cast<double>(valid)) : std::string("-");
}

// Whether the study's polygons are the thesis's four, P1–P4 (each exactly the built-in): its
// claims about their order ("P1 first") say nothing about other polygons.
bool thesis_polygons(const SamplingStudySpec& spec) {
  std::set<std::string> names;
  for (const auto& p : spec.polygons)
    if (is_thesis_polygon(p.name, p.polygon)) names.insert(p.name);
  return spec.polygons.size() == 4 && names.size() == 4;
}

// The thesis's conclusions of §3.7–3.8, each checked against both backends.
// Chapter 3's conclusions (docs/reproductions.md), each checked against the study and written
// as one numbered paragraph.
class Chapter3Conclusions {
 public:
  Chapter3Conclusions(const Reproduction& reproduction, std::ostream& stream)
      : x(reproduction),
        spec(reproduction.spec),
        ordering(thesis_polygons(spec) ? 1 : 0),
        np(spec.polygons.size()),
        nr(spec.radius_factors.size()),
        out(stream) {}

  void write() {
    out << "# The thesis's chapter-3 conclusions under this model\n\n"
        << "Sampled figures at o = 0.95 (the thesis's choice), exact figures for the continuum; means over "
        << spec.runs << " runs of " << spec.grasps << " grasps, interpolation "
        << to_string(spec.interpolations.front())
        << ". The thesis's polygons are not published, so P1-P4 match its descriptions only: trends and ratios are "
           "compared, not digits.\n\n";
    density();
    finger_size();
    shape();
    overlap();
    components();
    radius_and_draws();
  }

 private:
  // 1. M_p about twice as dense as M_s.
  void density() {
    const ConclusionThreshold about_twice = conclusion_threshold("ch3_edges_parallel_over_sequential");
    bool denser_s = true, denser_e = true, twice = true;
    std::ostringstream cells;
    for (std::size_t p = 0; p < np; ++p)
      for (std::size_t r = 0; r < nr; ++r) {
        const double th = x.thesis_edges(p, r, 0) / x.thesis_edges(p, r, 1);
        const double s = x.sampled_edges(p, r, 0) / std::max(1e-9, x.sampled_edges(p, r, 1));
        const double e = x.exact_edges(p, r, 0) / std::max(1e-9, x.exact_edges(p, r, 1));
        denser_s &= s > 1, denser_e &= e > 1, twice &= about_twice.holds(s);
        cells << (cells.tellp() ? "; " : "") << spec.polygons[p].name << " d/" << spec.radius_factors[r] << ": "
              << (std::isnan(th) ? std::string("-") : fixed(th)) << " / " << fixed(s) << " / " << fixed(e);
      }
    out << "1. **M_p gives about twice the edges of M_s** (§3.7.2). Ratio M_p/M_s of edges, thesis / sampled / exact: "
        << cells.str() << ". M_p denser: sampled " << holds_text(denser_s) << ", exact " << holds_text(denser_e)
        << "; about twice (" << significant(*about_twice.low) << "-" << significant(*about_twice.high) << ", sampled) "
        << holds_text(twice) << ".\n";
  }
  // 2. Smaller fingers give denser graphs.
  void finger_size() {
    if (nr >= 2) {
      bool smaller_denser = true;
      std::ostringstream cells;
      for (std::size_t p = 0; p < np; ++p)
        for (int m = 0; m < 2; ++m) {
          const double a = x.exact_edges(p, 0, m), b = x.exact_edges(p, nr - 1, m);
          smaller_denser &= b > a;
          cells << (cells.tellp() ? "; " : "") << spec.polygons[p].name << ' ' << (m ? "M_s" : "M_p") << ": "
                << fixed(a, 1) << " → " << fixed(b, 1);
        }
      out << "2. **Smaller fingers give denser graphs** (§3.7.2, thesis: every polygon and method). Exact edges d/"
          << spec.radius_factors.front() << " → d/" << spec.radius_factors.back() << ": " << cells.str() << ". "
          << holds_text(smaller_denser) << ".\n";
    }
  }
  // 3. Polygon shape: P1 best, then P2, then P3 ≈ P4.
  void shape() {
    std::vector<std::pair<double, std::string>> rank;
    for (std::size_t p = 0; p < np; ++p) {
      double e = 0;
      for (std::size_t r = 0; r < nr; ++r) e += x.exact_edges(p, r, 0) + x.exact_edges(p, r, 1);
      rank.push_back({e / static_cast<double>(2 * nr), spec.polygons[p].name});
    }
    std::sort(rank.rbegin(), rank.rend());
    std::string order;
    for (const auto& [e, n] : rank) order += (order.empty() ? "" : " > ") + n + " (" + fixed(e, 1) + ")";
    const bool p1_first = !rank.empty() && rank.front().second == "P1";
    out << "3. **P1 suits regrasping best, then P2; P3 and P4 alike** (§3.7.2: one long edge helps, fat or thin "
           "does not matter). Exact edges, both methods and radii averaged: "
        << order << ". P1 first: " << holds_text(ordering, p1_first)
        << (ordering ? "" : " (the polygons are not P1-P4)") << ".\n";
  }
  // 4. Overlap.
  void overlap() {
    int changed = 0, increasing = 0, configs = 0;
    double drop = 0, gap = 0, thesis_spread = 0;
    const std::size_t last = spec.overlaps.size() - 1;
    for (std::size_t p = 0; p < np; ++p)
      for (std::size_t r = 0; r < nr; ++r)
        for (int m = 0; m < 2; ++m) {
          bool up = false;
          for (std::size_t o = 1; o <= last; ++o) up |= x.sampled_edges(p, r, m, o) > x.sampled_edges(p, r, m, o - 1);
          increasing += up, ++configs;
          changed += x.sampled_edges(p, r, m, 0) != x.sampled_edges(p, r, m, last);
          drop += x.sampled_edges(p, r, m, 0) - x.sampled_edges(p, r, m, last);
          gap += x.sampled_edges(p, r, m, last) - x.exact_edges(p, r, m);
          double lo = 1e300, hi = -1e300;
          for (std::size_t o = 0; o <= last; ++o)
            lo = std::min(lo, x.thesis_edges(p, r, m, o)), hi = std::max(hi, x.thesis_edges(p, r, m, o));
          if (hi >= lo) thesis_spread += hi - lo;
        }
    const double n = std::max(1, configs);
    out << "4. **The overlap makes no clear difference** (§3.7.2, with new grasps drawn per overlap). With the same "
           "pairs at every overlap, a higher overlap never adds edges in "
        << configs - increasing << " of " << configs << " configurations and removes some in " << changed
        << "; from o = " << significant(spec.overlaps.front()) << " to " << significant(spec.overlaps.back())
        << " a graph loses " << fixed(drop / n) << " edges on average, and at o = " << significant(spec.overlaps.back())
        << " it still has " << fixed(gap / n) << " more than the exact graph. The thesis's tables move by "
        << fixed(thesis_spread / n, 1)
        << " edges between overlaps on average: noise of other grasps, far larger "
           "than the effect. As a statement about the decision it "
        << holds_text(changed == 0) << "; the effect exists and is small (`regrasp study sampling` measures it).\n";
  }
  // 5. Largest components: M_p > M_s; both slightly more than M_p.
  void components() {
    bool p_over_s = true, both_over_p = true;
    std::ostringstream cells;
    for (std::size_t p = 0; p < np; ++p)
      for (std::size_t r = 0; r < nr; ++r) {
        const double a = mean_largest(x.at(p, r, 0, 0).exact_runs), b = mean_largest(x.at(p, r, 1, 0).exact_runs),
                     c = mean_largest(x.at(p, r, 2, 0).exact_runs);
        p_over_s &= a > b, both_over_p &= c >= a;
        cells << (cells.tellp() ? "; " : "") << spec.polygons[p].name << " d/" << spec.radius_factors[r] << ": "
              << fixed(a, 1) << ", " << fixed(b, 1) << ", " << fixed(c, 1);
      }
    out << "5. **Largest components: M_p larger than M_s; M_p + M_s only slightly larger than M_p** (§3.7.2, §3.8). "
           "Exact largest component M_p, M_s, M_p + M_s: "
        << cells.str() << ". M_p larger than M_s: " << holds_text(p_over_s)
        << "; the union at least M_p (true by construction): " << holds_text(both_over_p) << ".\n";
  }
  // 6. Finger radius and the largest component; Table 3.1's trends.
  void radius_and_draws() {
    if (nr >= 2) {
      double diff = 0;
      int n = 0;
      bool more_attempts = true, p1_fewest = true;
      std::vector<double> att(np);
      for (std::size_t p = 0; p < np; ++p) {
        for (int m = 0; m < 3; ++m, ++n)
          diff += std::abs(mean_largest(x.at(p, nr - 1, m, 0).exact_runs) - mean_largest(x.at(p, 0, m, 0).exact_runs));
        std::int64_t v0 = 0, v1 = 0;
        const auto a = x.draws(p, 0, true, v0), b = x.draws(p, nr - 1, true, v1);
        const double a0 = double(a.attempts) / double(std::max<std::int64_t>(1, v0));
        const double a1 = double(b.attempts) / double(std::max<std::int64_t>(1, v1));
        more_attempts &= a1 > a0;
        att[p] = a0;
      }
      for (std::size_t p = 0; p < np; ++p)
        if (spec.polygons[p].name != "P1")
          for (std::size_t q = 0; q < np; ++q)
            if (spec.polygons[q].name == "P1") p1_fewest &= att[q] < att[p];
      const ConclusionThreshold hardly = conclusion_threshold("ch3_largest_component_change");
      out << "6. **The finger radius hardly changes the largest component** (§3.7.2): mean change "
          << fixed(diff / std::max(1, n)) << " grasps (exact). " << holds_text(hardly.holds(diff / std::max(1, n)))
          << " (within " << significant(*hardly.high) << " of " << spec.grasps << ").\n";
      out << "7. **Table 3.1: smaller fingers need more draws; P1 the fewest.** More draws at d/"
          << spec.radius_factors.back() << ": " << holds_text(more_attempts)
          << "; P1 fewest: " << holds_text(ordering, p1_fewest) << " (draws per valid grasp at d/"
          << spec.radius_factors.front() << ":";
      for (std::size_t p = 0; p < np; ++p) out << ' ' << spec.polygons[p].name << ' ' << fixed(att[p]);
      // The thesis's range: its Table 3.1's draws per valid grasp of P1-P4 at the same radius.
      double lo = 1e300, hi = -1e300;
      for (const auto& row : x.t31.rows)
        if (row[0] != "average" && row[1] == std::to_string(spec.radius_factors.front())) {
          const double v = x.t31.number({row[0], row[1]}, x.t31.column("attempts"));
          lo = std::min(lo, v), hi = std::max(hi, v);
        }
      out << "; thesis " << fixed(lo, 0) << "-" << fixed(hi, 0) << ").\n";
    }
  }

  const Reproduction& x;
  const SamplingStudySpec& spec;
  const std::size_t ordering;  // cases for the ordering claims
  const std::size_t np, nr;
  std::ostream& out;
};

std::string comparison(const Reproduction& x) {
  std::ostringstream out;
  Chapter3Conclusions(x, out).write();
  out << "\nWhy the numbers differ from the thesis's is discussed in docs/reproductions.md.\n";
  return out.str();
}

}  // namespace

SamplingStudySpec chapter3_study_spec(std::vector<StudyPolygon> polygons, int runs, const RandomGraphSpec& graph) {
  SamplingStudySpec spec;
  spec.polygons = std::move(polygons);
  spec.radius_factors = kRadiusFactors;
  spec.overlaps = kThesisOverlaps;
  spec.interpolations = {graph.options.interpolation};
  spec.runs = runs;
  spec.grasps = graph.grasps;
  spec.seed = graph.seed;
  spec.max_attempts = graph.max_attempts;
  spec.mapping = graph.options.mapping;
  spec.timing = false;
  return spec;
}

namespace {

// Table 3.1: tries per valid grasp and rejections per valid grasp, thesis / sampled / exact.
TextTable table_3_1(const Reproduction& x) {
  const SamplingStudySpec& spec = x.spec;
  const std::size_t np = spec.polygons.size();
  TextTable m31({"polygon", "radius", "thesis attempts", "sampled", "exact", "thesis fc", "sampled", "exact",
                 "thesis dist", "sampled", "exact", "thesis both", "sampled", "exact"},
                2);
  for (std::size_t r = 0; r < kRadiusFactors.size(); ++r)
    for (std::size_t p = 0; p < np; ++p) {
      std::int64_t vs = 0, ve = 0;
      const RejectionCounts s = x.draws(p, r, false, vs), e = x.draws(p, r, true, ve);
      const auto* th = x.thesis_row(x.t31, p, {std::to_string(kRadiusFactors[r])});
      m31.row({spec.polygons[p].name, "d/" + std::to_string(kRadiusFactors[r]), thesis_cell(th, 2), per(s.attempts, vs),
               per(e.attempts, ve), thesis_cell(th, 3), per(s.form_closure, vs), per(e.form_closure, ve),
               thesis_cell(th, 4), per(s.distance, vs), per(e.distance, ve), thesis_cell(th, 5), per(s.both, vs),
               per(e.both, ve)});
    }
  return m31;
}

// Table 3.2: grasp-graph edges per overlap, thesis / sampled, and exact.
TextTable table_3_2(const Reproduction& x) {
  const SamplingStudySpec& spec = x.spec;
  const std::size_t np = spec.polygons.size();
  std::vector<std::string> head32{"polygon", "radius", "method"};
  for (double o : kThesisOverlaps) {
    head32.push_back("thesis o=" + fixed(o));
    head32.push_back("sampled o=" + fixed(o));
  }
  head32.push_back("exact");
  TextTable m32(head32, 3);
  for (std::size_t p = 0; p < np; ++p)
    for (std::size_t r = 0; r < kRadiusFactors.size(); ++r)
      for (int m = 0; m < 2; ++m) {
        const auto* th = x.thesis_row(x.t32, p, {std::to_string(kRadiusFactors[r]), std::string(method_name(m))});
        std::vector<std::string> row{spec.polygons[p].name, "d/" + std::to_string(kRadiusFactors[r]),
                                     std::string(method_name(m))};
        for (std::size_t o = 0; o < kThesisOverlaps.size(); ++o) {
          row.push_back(thesis_cell(th, 3 + o));
          row.push_back(fixed(x.sampled_edges(p, r, m, o)));
        }
        row.push_back(fixed(x.exact_edges(p, r, m)));
        m32.row(row);
      }
  return m32;
}

// Table 3.3: the largest connected component, sampled at o = 0.95 and exact.
TextTable table_3_3(const Reproduction& x) {
  const SamplingStudySpec& spec = x.spec;
  const std::size_t np = spec.polygons.size();
  TextTable m33({"polygon", "method", "thesis d/25 avg", "sampled avg", "min", "max", "exact avg", "min", "max",
                 "thesis d/75 avg", "sampled avg", "min", "max", "exact avg", "min", "max"},
                2);
  for (std::size_t p = 0; p < np; ++p)
    for (int m = 0; m < 3; ++m) {
      const auto* th = x.thesis_row(x.t33, p, {std::string(method_name(m))});
      std::vector<std::string> row{spec.polygons[p].name, std::string(method_name(m))};
      for (std::size_t r = 0; r < kRadiusFactors.size(); ++r) {
        row.push_back(thesis_cell(th, 2 + 3 * r));
        for (const auto* runs_of : {&x.at(p, r, m, kComponentOverlap).sampled_runs, &x.at(p, r, m, 0).exact_runs}) {
          const LargestFigures f = largest_figures(*runs_of);
          row.insert(row.end(), {fixed(f.mean), fixed(f.min, 0), fixed(f.max, 0)});
        }
      }
      m33.row(row);
    }
  return m33;
}

}  // namespace

Chapter3Reproduction reproduce_chapter3(const SamplingStudySpec& spec, int threads, const ProgressCallback& progress) {
  const StudyData data{spec, run_units(spec, Shard{}, threads, progress)};
  const Reproduction x{spec, data, summarise(data), thesis_table("3_1"), thesis_table("3_2"), thesis_table("3_3")};

  const TextTable m31 = table_3_1(x);
  const TextTable m32 = table_3_2(x);
  const TextTable m33 = table_3_3(x);
  std::ostringstream report;
  report << "# Thesis Tables 3.1-3.3 reproduced with both backends\n\n"
         << "Made by " << program_text() << ".\n\n"
         << spec.runs << " runs of " << spec.grasps << " grasps per polygon and radius; seed " << spec.seed
         << "; interpolation " << to_string(spec.interpolations.front()) << "; mapping " << to_string(spec.mapping)
         << ". Grasps are drawn until they are valid for the exact backend; "
         << "each run's grasps serve every overlap and the exact backend (paired design). The thesis's polygons are "
         << "not published, so P1-P4 here match its descriptions only: compare trends, not digits. "
         << "What holds of the thesis's conclusions: [comparison.md](comparison.md).\n\n"
         << "## Table 3.1: tries per valid grasp (rejections per valid grasp), each backend classifying the same "
            "draws\n\n"
         << m31.markdown() << "\n## Table 3.2: grasp-graph edges (of " << spec.grasps * (spec.grasps - 1) / 2
         << "), mean over runs; exact: the continuum\n\n"
         << m32.markdown() << "\n## Table 3.3: largest connected component, sampled at o = 0.95 and exact\n\n"
         << m33.markdown();
  Chapter3Reproduction result;
  result.report = report.str();
  result.comparison = comparison(x);
  // The CSVs tidy, a value a row: (quantity, source) of each value column.
  std::vector<std::array<std::string, 2>> v31, v32, v33;
  for (const char* q :
       {"draws per valid grasp", "rejected by form closure", "rejected by distance", "rejected by both"})
    for (const char* source : {"thesis", "sampled", "exact"}) v31.push_back({q, source});
  for (double o : kThesisOverlaps)
    for (const char* source : {"thesis", "sampled"}) v32.push_back({"edges (o = " + fixed(o) + ")", source});
  v32.push_back({"edges", "exact"});
  for (std::size_t r = 0; r < kRadiusFactors.size(); ++r) {
    const std::string at = " (d/" + std::to_string(kRadiusFactors[r]) + ")";
    v33.push_back({"largest component mean" + at, "thesis"});
    for (const char* source : {"sampled", "exact"})
      for (const char* what : {"largest component mean", "largest component min", "largest component max"})
        v33.push_back({what + at, source});
  }
  result.files = {{"table_3_1.csv", m31.tidy_csv(v31)}, {"table_3_2.csv", m32.tidy_csv(v32)},
                  {"table_3_3.csv", m33.tidy_csv(v33)}, {"table_3_1.md", m31.markdown()},
                  {"table_3_2.md", m32.markdown()},     {"table_3_3.md", m33.markdown()},
                  {"report.md", result.report},         {"comparison.md", result.comparison}};
  return result;
}

}  // namespace regrasp::experiments
