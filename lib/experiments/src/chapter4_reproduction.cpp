#include "regrasp/io/program_version.hpp"
#include "regrasp/experiments/chapter4_reproduction.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "regrasp/experiments/thesis_tables.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/exact/exact_checker.hpp"
#include "regrasp/plan/roadmap_query.hpp"
#include "regrasp/plan/roadmap.hpp"
#include "regrasp/sampled/sampled_checker.hpp"
#include "regrasp/experiments/sampling_study.hpp"
#include "regrasp/io/text_table.hpp"

namespace regrasp::experiments {
namespace {

// The eight methods in the thesis's row order: the four connection methods with M_p, then with M_s.
struct MethodRow {
  const char* name;
  Connection connection;
  Method method;
};
constexpr std::array<MethodRow, 8> kMethods{{{"Sp", Connection::start, Method::parallel},
                                             {"Ep", Connection::end, Method::parallel},
                                             {"Mp", Connection::midway, Method::parallel},
                                             {"Cp", Connection::continuous, Method::parallel},
                                             {"Ss", Connection::start, Method::sequential},
                                             {"Es", Connection::end, Method::sequential},
                                             {"Ms", Connection::midway, Method::sequential},
                                             {"Cs", Connection::continuous, Method::sequential}}};

// One roadmap configuration of the thesis's tables (§4.3): polygon, radius d/K, nodes, sd.
struct Setting {
  std::string polygon;
  int radius;
  int nodes;
  double sd;
  std::string label() const {
    return polygon + " d/" + std::to_string(radius) + ", " + std::to_string(nodes) + " nodes, sd " + fixed(sd, 1);
  }
};
const std::vector<Setting> kSettings{
    {"P3", 75, 50, 0.1},  {"P3", 75, 50, 0.5},  {"P3", 75, 50, 0.9},  // Table 4.1 (and 4.5's P3)
    {"P2", 25, 100, 0.1}, {"P2", 75, 100, 0.1},                       // Table 4.2
    {"P4", 25, 50, 0.1},  {"P4", 25, 100, 0.1},                       // Tables 4.3, 4.4
    {"P1", 75, 50, 0.1},  {"P2", 75, 50, 0.1},  {"P4", 75, 50, 0.1},  // Table 4.5
    {"L20", 75, 50, 0.1}};  // Table 4.6, not the thesis's: a body that is not convex beside P1-P4
// A setting's place in kSettings, by what it is (the tables name their settings so).
std::size_t setting_index(const char* polygon, int radius, int nodes, double sd) {
  for (std::size_t s = 0; s < kSettings.size(); ++s)
    if (kSettings[s].polygon == polygon && kSettings[s].radius == radius && kSettings[s].nodes == nodes &&
        kSettings[s].sd == sd)
      return s;
  throw std::logic_error("chapter 4: no setting " + std::string(polygon));
}
const std::size_t kP3Sd01 = setting_index("P3", 75, 50, 0.1), kP3Sd05 = setting_index("P3", 75, 50, 0.5),
                  kP3Sd09 = setting_index("P3", 75, 50, 0.9);
const std::array<std::size_t, 3> kSdSettings{kP3Sd01, kP3Sd05, kP3Sd09};  // Table 4.1, by sd
const std::size_t kP2R25 = setting_index("P2", 25, 100, 0.1), kP2R75 = setting_index("P2", 75, 100, 0.1);
const std::size_t kP4N50 = setting_index("P4", 25, 50, 0.1), kP4N100 = setting_index("P4", 25, 100, 0.1);
const std::size_t kP1D75 = setting_index("P1", 75, 50, 0.1), kP2D75 = setting_index("P2", 75, 50, 0.1),
                  kP4D75 = setting_index("P4", 75, 50, 0.1);
// The non-convex body's setting (Table 4.6), which the thesis's tables and conclusions leave out.
const std::size_t kL20D75 = setting_index("L20", 75, 50, 0.1);
// The settings the §5.2 options are measured on: P1 and P2 at d/75 with 50 nodes.
const std::vector<std::size_t> kImprovementSettings{kP1D75, kP2D75};

// A method's place in the thesis's row order, by its name.
std::size_t method_index(std::string_view name) {
  for (std::size_t m = 0; m < kMethods.size(); ++m)
    if (name == kMethods[m].name) return m;
  throw std::logic_error("chapter 4: no method " + std::string(name));
}
const std::size_t kMp = method_index("Mp"), kMs = method_index("Ms");

// The thesis's rule, and its §5.2 improvements alone and together.
struct Variant {
  const char* name;
  int regrasps;
  GraspChoice choice;
};
const std::vector<Variant> kVariants{{"thesis (1 regrasp, random grasp)", 1, GraspChoice::random},
                                     {"up to 2 regrasps", 2, GraspChoice::random},
                                     {"up to 3 regrasps", 3, GraspChoice::random},
                                     {"grasp at first connection", 1, GraspChoice::first_connection},
                                     {"both (3 regrasps, first connection)", 3, GraspChoice::first_connection}};

// The tally slot of the thesis's rule over the runs that measure the §5.2 variants.
constexpr std::size_t kThesisOnImprovementRuns = 100;
// The slot a §5.2 comparison reads for variant v: the thesis's rule on the same runs.
std::size_t slot(std::size_t v) { return v == 0 ? kThesisOnImprovementRuns : v; }

// Sums over runs of one (setting, backend, variant, method).
struct Tally {
  int runs = 0;
  double edges = 0, collisions = 0, not_adjacent = 0, largest = 0, regrasps = 0, changed = 0;
  /// Sampled roadmaps: the edges that pass through an obstacle (a step the exact backend decides
  /// collides), and those it leaves undecided.
  double false_edges = 0, undecided_edges = 0;
  void add(const Roadmap& m) {
    ++runs;
    edges += static_cast<double>(m.edges.size());
    collisions += static_cast<double>(m.collisions + m.undecided);
    not_adjacent += static_cast<double>(m.not_adjacent);
    largest += static_cast<double>(m.components.largest);
    regrasps += static_cast<double>(m.regrasps);
    changed += m.changed_grasps;
  }
  double mean(double Tally::*field) const { return runs ? this->*field / runs : std::nan(""); }
};

enum Backend { kSampled = 0, kExact = 1 };
using Key = std::array<std::size_t, 4>;  // setting, backend, variant, method

struct Results {
  std::map<Key, Tally> tallies;
  std::vector<bool> covered = std::vector<bool>(kSettings.size(), false);
  const Tally* find(std::size_t setting, int backend, std::size_t method, std::size_t variant = 0) const {
    const auto it = tallies.find({setting, static_cast<std::size_t>(backend), variant, method});
    return it == tallies.end() || it->second.runs == 0 ? nullptr : &it->second;
  }
  double mean(std::size_t setting, int backend, std::size_t method, double Tally::*field,
              std::size_t variant = 0) const {
    const Tally* t = find(setting, backend, method, variant);
    return t ? t->mean(field) : std::nan("");
  }
};

double pairs(const Setting& s) { return s.nodes * (s.nodes - 1) / 2.0; }

std::string cell(double v, int digits = 2) { return std::isnan(v) ? std::string("-") : fixed(v, digits); }

// A quantity in one of the thesis's columns: which setting, what, and as a share of all pairs.
struct Column {
  std::string thesis;  // the thesis CSV's column
  std::string label;   // what the reports call it
  std::size_t setting;
  double Tally::*field;
  bool percent = false;
};

TextTable roadmap_table(const Results& x, const CsvTable& thesis, const std::vector<Column>& columns) {
  std::vector<std::string> header{"method"};
  for (const Column& c : columns) header.insert(header.end(), {"thesis: " + c.label, "sampled", "exact"});
  TextTable t(header, 1);
  for (std::size_t m = 0; m < kMethods.size(); ++m) {
    std::vector<std::string> row{kMethods[m].name};
    const auto* th = thesis.find({kMethods[m].name});
    for (const Column& c : columns) {
      const double scale = c.percent ? 100 / pairs(kSettings[c.setting]) : 1;
      row.push_back(thesis_cell(th, thesis.column(c.thesis)));
      for (int b : {kSampled, kExact}) row.push_back(cell(x.mean(c.setting, b, m, c.field) * scale));
    }
    t.row(row);
  }
  return t;
}

// The same table as tidy CSV, one value a row (method, quantity, source, value), a missing value
// an empty cell: loadable by pandas as it is. `thesis` null: a table with no thesis figures.
std::string roadmap_tidy_csv(const Results& x, const CsvTable* thesis, const std::vector<Column>& columns) {
  std::ostringstream out;
  out << "method,quantity,source,value\n";
  auto number = [](double v) { return std::isnan(v) ? std::string() : fixed(v, 2); };
  for (std::size_t m = 0; m < kMethods.size(); ++m) {
    const auto* th = thesis ? thesis->find({kMethods[m].name}) : nullptr;
    for (const Column& c : columns) {
      const double scale = c.percent ? 100 / pairs(kSettings[c.setting]) : 1;
      if (thesis) {
        const std::string t = thesis_cell(th, thesis->column(c.thesis));
        out << kMethods[m].name << ',' << c.label << ",thesis," << (t == "-" ? "" : t) << '\n';
      }
      for (int b : {kSampled, kExact})
        out << kMethods[m].name << ',' << c.label << ',' << (b == kSampled ? "sampled" : "exact") << ','
            << number(x.mean(c.setting, b, m, c.field) * scale) << '\n';
    }
  }
  return out.str();
}

double thesis_value(const CsvTable& t, std::size_t method, const std::string& column) {
  return t.number({kMethods[method].name}, t.column(column));
}

// Mean over the four connection methods of M_p's edges over M_s's.
double parallel_over_sequential(const std::function<double(std::size_t)>& edges) {
  double p = 0, s = 0;
  for (std::size_t c = 0; c < 4; ++c) p += edges(c), s += edges(c + 4);
  return s > 0 ? p / s : std::nan("");
}

// (max − min) / mean over the four connection methods of one regrasp method.
double connection_spread(const std::function<double(std::size_t)>& edges, std::size_t first) {
  double lo = 1e300, hi = -1e300, sum = 0;
  for (std::size_t c = first; c < first + 4; ++c)
    lo = std::min(lo, edges(c)), hi = std::max(hi, edges(c)), sum += edges(c);
  return sum > 0 ? (hi - lo) / (sum / 4) : 0;
}

// Which runs the exact backend made, as the reports say it: none at all in a quick run.
std::string exact_runs_text(const RoadmapReproductionSpec& spec) {
  if (spec.exact_runs == 0) return "no run with the exact backend (its columns are empty)";
  return "the exact backend on the first " + std::to_string(spec.exact_runs) +
         " of those runs (same grasps, same nodes)";
}

// Chapter 4's conclusions (docs/reproductions.md), each checked against the runs and written as
// one numbered paragraph.
class Chapter4Conclusions {
 public:
  Chapter4Conclusions(const Results& results, const RoadmapReproductionSpec& setup, const std::vector<CsvTable>& tables,
                      std::ostream& stream)
      : x(results), spec(setup), thesis(tables), out(stream), t45(tables[4]) {}

  void write() {
    out << "# The thesis's chapter-4 conclusions under this model\n\n"
        << "Roadmaps in the built-in `" << spec.environment << "` workspace (the thesis's is not published), grasp "
        << "graphs of " << spec.graph.grasps << " grasps; sampled: the thesis's decisions (o = 0.95), means over "
        << spec.runs << " runs; exact: " << exact_runs_text(spec)
        << ". Trends and ratios are compared, not digits.\n\n";
    if (std::none_of(x.covered.begin(), x.covered.end(), [](bool c) { return c; }))
      out << "None of the polygons is one of the thesis's P1-P4 (compared by their vertices, not their names), and "
             "its chapter-4 tables are of those alone: no roadmap was built, and no conclusion is applicable.\n\n";
    density();
    connection_methods();
    midway_and_continuous();
    sample_distance();
    node_count();
    refusals();
    sampled_against_exact();
    improvements();
  }

 private:
  // A setting's mean edges with backend b, by method.
  auto edges_of(std::size_t s, int b) const {
    return [this, s, b](std::size_t m) { return x.mean(s, b, m, &Tally::edges); };
  }
  // 1. M_p about twice as dense as M_s.
  void density() {
    const ConclusionThreshold about_twice = conclusion_threshold("ch4_edges_parallel_over_sequential");
    std::ostringstream cells;
    bool denser = true, twice = true;
    std::size_t polygons = 0;
    for (const auto& [s, name] : per_polygon) {
      if (!x.covered[s]) continue;
      ++polygons;
      const std::string& polygon = name;  // (a structured binding is not captured by clang 14)
      const double th = parallel_over_sequential([&](std::size_t m) { return thesis_value(t45, m, polygon); });
      const double sa = parallel_over_sequential(edges_of(s, kSampled)),
                   ex = parallel_over_sequential(edges_of(s, kExact));
      denser &= sa > 1, twice &= about_twice.holds(sa);
      cells << (cells.tellp() ? "; " : "") << name << ": " << cell(th) << " / " << cell(sa) << " / " << cell(ex);
    }
    out << "1. **Roadmaps with M_p have about twice the edges of those with M_s** (§4.3, §4.4). Edges M_p / M_s "
           "(mean over S, E, M, C) at d/75, 50 nodes, thesis / sampled / exact: "
        << cells.str() << ". M_p denser: " << holds_text(polygons, denser) << "; about twice ("
        << significant(*about_twice.low) << "-" << significant(*about_twice.high)
        << "): " << holds_text(polygons, twice) << ".\n";
  }
  // 2. The four connection methods differ little for one regrasp method.
  void connection_methods() {
    // Only where there are edges enough for a share to mean something (20 on average).
    const ConclusionThreshold little = conclusion_threshold("ch4_connection_spread");
    const double enough = *conclusion_threshold("ch4_connection_spread_edges").low;
    double worst = 0, thesis_worst = 0;
    int counted = 0;
    for (std::size_t s = 0; s < kSettings.size(); ++s)
      if (x.covered[s])
        for (std::size_t first : {0u, 4u}) {
          double mean = 0;
          for (std::size_t c = first; c < first + 4; ++c) mean += edges_of(s, kSampled)(c) / 4;
          if (mean < enough) continue;
          worst = std::max(worst, connection_spread(edges_of(s, kSampled), first));
          ++counted;
        }
    for (const auto& entry : per_polygon)
      for (std::size_t first : {0u, 4u})
        thesis_worst = std::max(
            thesis_worst, connection_spread([&](std::size_t m) { return thesis_value(t45, m, entry.second); }, first));
    out << "2. **For one regrasp method the connection methods S, E, M, C differ little** (§4.4). The largest "
           "spread (max − min over their mean) of edges is "
        << fixed(100 * worst, 1) << " % here (sampled, over the " << counted
        << " (setting, regrasp method) cases with at least " << significant(enough) << " edges on average) and "
        << fixed(100 * thesis_worst, 1)
        << " % in the thesis's Table 4.5: " << holds_text(static_cast<std::size_t>(counted), little.holds(worst))
        << " (under " << significant(100 * *little.high) << " %).\n";
  }
  // 3. M slightly better; C no better than S.
  void midway_and_continuous() {
    int m_best = 0, c_over_s = 0, cases = 0;
    for (std::size_t s = 0; s < kSettings.size(); ++s) {
      if (!x.covered[s]) continue;
      const auto e = edges_of(s, kSampled);
      for (std::size_t first : {0u, 4u}) {
        ++cases;
        m_best += e(first + 2) >= std::max({e(first), e(first + 1), e(first + 3)});
        c_over_s += e(first + 3) > e(first);
      }
    }
    out << "3. **M (regrasp where the move is blocked) connects slightly more; C (regrasp while moving) no more than "
           "S** (§4.3, Table 4.5: M ahead for P1 and P2). M has the most edges among S, E, M, C in "
        << m_best << " of " << cases << " (setting, regrasp method) cases, and the claim needs at least half: "
        << holds_text(static_cast<std::size_t>(cases), m_best * 2 >= cases) << "; C has more than S in " << c_over_s
        << " of " << cases << ", and the claim needs fewer than half: "
        << holds_text(static_cast<std::size_t>(cases), c_over_s * 2 < cases) << ".\n";
  }
  // 4. sd hardly matters (Table 4.1).
  void sample_distance() {
    if (x.covered[kP3Sd01] && x.covered[kP3Sd05] && x.covered[kP3Sd09]) {
      const ConclusionThreshold hardly = conclusion_threshold("ch4_sd_change");
      double spread = 0, thesis_spread = 0, mean = 0, thesis_mean = 0;
      const CsvTable& t41 = thesis[0];
      for (std::size_t m = 0; m < 8; ++m) {
        double lo = 1e300, hi = -1e300, tlo = 1e300, thi = -1e300;
        for (std::size_t k = 0; k < 3; ++k) {
          const double v = x.mean(kSdSettings[k], kSampled, m, &Tally::edges);
          lo = std::min(lo, v), hi = std::max(hi, v), mean += v / 24;
          const double t = thesis_value(t41, m, "sd_" + fixed(kSettings[kSdSettings[k]].sd, 1) + "_edges");
          tlo = std::min(tlo, t), thi = std::max(thi, t), thesis_mean += t / 24;
        }
        spread += (hi - lo) / 8, thesis_spread += (thi - tlo) / 8;
      }
      out << "4. **The sample distance sd (0.1, 0.5, 0.9) hardly changes the roadmap** (Table 4.1, P3). Edges move by "
          << fixed(spread) << " on average between the three sd (of " << fixed(mean, 1)
          << "; thesis: " << fixed(thesis_spread) << " of " << fixed(thesis_mean, 1)
          << "): " << holds_text(mean > 0 ? hardly.holds(spread / mean) : true) << " (within "
          << significant(100 * *hardly.high)
          << " %). A coarser sd may only accept more: it checks fewer "
             "placements.\n";
    }
  }
  // 5. The edge share is about the same for 50 and 100 nodes (Table 4.3).
  void node_count() {
    if (x.covered[kP4N50] && x.covered[kP4N100]) {
      const ConclusionThreshold same = conclusion_threshold("ch4_nodes_share_change");
      double a = 0, b = 0, thesis_a = 0, thesis_b = 0;
      for (std::size_t m = 0; m < 8; ++m)
        a += x.mean(kP4N50, kSampled, m, &Tally::edges) / pairs(kSettings[kP4N50]) / 8,
            b += x.mean(kP4N100, kSampled, m, &Tally::edges) / pairs(kSettings[kP4N100]) / 8;
      // The thesis's shares with M_p: its Table 4.3's percentages, mean over S, E, M, C.
      const CsvTable& t43 = thesis[2];
      for (std::size_t m = 0; m < 4; ++m)
        thesis_a += thesis_value(t43, m, "n50_percent") / 4, thesis_b += thesis_value(t43, m, "n100_percent") / 4;
      out << "5. **The share of node pairs joined is about the same for 50 and 100 nodes** (Table 4.3, P4 d/25; thesis "
          << fixed(thesis_a, 1) << " % and " << fixed(thesis_b, 1) << " % with M_p). Here (all eight methods) "
          << fixed(100 * a) << " % and " << fixed(100 * b)
          << " %: " << holds_text(a > 0 && same.holds(std::abs(a - b) / a)) << " (within "
          << significant(100 * *same.high) << " % of each other).\n";
    }
  }
  // 6. What refuses connections.
  void refusals() {
    double na = 0, co = 0, all = 0;
    for (std::size_t s = 0; s < kSettings.size(); ++s)
      if (x.covered[s])
        for (std::size_t m = 0; m < 8; ++m)
          na += x.mean(s, kSampled, m, &Tally::not_adjacent), co += x.mean(s, kSampled, m, &Tally::collisions),
              all += pairs(kSettings[s]);
    // The thesis's shares: Table 4.1 (P3, 50 nodes, sd 0.1, M_p): pairs neither joined nor refused by a
    // collision, and those refused by one; Table 4.2 (P2, 100 nodes): "no regrasp", every method and radius.
    const CsvTable& t41 = thesis[0];
    const CsvTable& t42 = thesis[1];
    const double p3_pairs = pairs(kSettings[kP3Sd01]), p2_pairs = pairs(kSettings[kP2R25]);
    double p3_not_adjacent = 0, p3_collisions = 0, p2_lo = 1e300, p2_hi = -1e300;
    for (std::size_t m = 0; m < 4; ++m) {
      const double edges = thesis_value(t41, m, "sd_0.1_edges"), coll = thesis_value(t41, m, "sd_0.1_coll");
      p3_not_adjacent += (p3_pairs - edges - coll) / p3_pairs / 4, p3_collisions += coll / p3_pairs / 4;
    }
    for (std::size_t m = 0; m < 8; ++m)
      for (const char* column : {"r25_no_regrasp", "r75_no_regrasp"}) {
        const double share = thesis_value(t42, m, column) / p2_pairs;
        p2_lo = std::min(p2_lo, share), p2_hi = std::max(p2_hi, share);
      }
    out << "6. **Most refused connections are refused because the grasps are not adjacent** (Tables 4.1, 4.2: P3 "
        << fixed(100 * p3_not_adjacent, 0) << " %, P2 " << fixed(100 * p2_lo, 0) << "-" << fixed(100 * p2_hi, 0)
        << " % of all pairs, collisions " << fixed(100 * p3_collisions, 0)
        << " %). Here, over all settings and methods, " << fixed(100 * na / std::max(1.0, all), 1)
        << " % of the pairs are not adjacent and " << fixed(100 * co / std::max(1.0, all), 1)
        << " % collide: " << holds_text(all > 0 ? 1u : 0u, na > co) << ".\n";
  }
  // 7. Sampled against exact.
  void sampled_against_exact() {
    double diff = 0, total = 0, sampled_edges = 0, false_edges = 0, undecided_edges = 0;
    int n = 0;
    for (std::size_t s = 0; s < kSettings.size(); ++s)
      if (x.covered[s])
        for (std::size_t m = 0; m < 8; ++m) {
          const Tally* e = x.find(s, kExact, m);
          if (!e) continue;
          diff += x.mean(s, kSampled, m, &Tally::edges) - e->mean(&Tally::edges), total += e->mean(&Tally::edges), ++n;
        }
    for (const auto& [key, t] : x.tallies)
      if (key[1] == kSampled && key[2] == 0 && x.covered[key[0]])
        sampled_edges += t.edges, false_edges += t.false_edges, undecided_edges += t.undecided_edges;
    if (n)
      out << "7. **Sampling the regrasps (o = 0.95) against deciding them exactly.** Over " << n
          << " (setting, method) roadmaps the sampled backend has " << fixed(diff / n, 2)
          << " edges more than the exact one on average (exact mean " << fixed(total / n, 1)
          << " edges; the sampled means cover all " << spec.runs << " runs, the exact ones the first "
          << spec.exact_runs
          << "). The sampled backend checks motions at the sd samples, the exact one for every t; "
             "they differ in the grasp graph (sampled false accepts) and in the motions.\n";
    if (sampled_edges > 0)
      out << "\n**Sampled edges through obstacles.** Each edge of the sampled roadmaps (all runs, the thesis's "
             "rule) decided again for every t by the exact backend: "
          << fixed(false_edges, 0) << " of " << fixed(sampled_edges, 0)
          << " pass through an obstacle between their samples"
          << (undecided_edges > 0 ? " and " + fixed(undecided_edges, 0) + " are undecided" : std::string()) << ".\n\n";
  }
  // 8. §5.2.
  void improvements() {
    if (spec.improvement_runs > 0 && std::any_of(kImprovementSettings.begin(), kImprovementSettings.end(),
                                                 [&](std::size_t s) { return x.covered[s]; })) {
      out << "8. **Thesis §5.2: more regrasps per edge, and the node's grasp chosen at its first connection** (the "
             "thesis expects both to connect the roadmap better). Mean edges and largest component with Mp "
             "(table_5_2.md has all methods; the first "
          << spec.improvement_runs << " runs):";
      for (std::size_t s : kImprovementSettings) {
        if (!x.covered[s]) continue;
        out << ' ' << kSettings[s].polygon << ':';
        for (std::size_t v = 0; v < kVariants.size(); ++v)
          out << (v ? "," : "") << ' ' << kVariants[v].name << ' '
              << cell(x.mean(s, kSampled, kMp, &Tally::edges, slot(v)), 1) << " ("
              << cell(x.mean(s, kSampled, kMp, &Tally::largest, slot(v)), 1) << ")";
        out << ';';
      }
      out << " the expectation " << [&] {
        bool better = true;
        for (std::size_t s : kImprovementSettings)
          if (x.covered[s])
            for (std::size_t v = 1; v < kVariants.size(); ++v)
              better &= x.mean(s, kSampled, kMp, &Tally::edges, v) >= x.mean(s, kSampled, kMp, &Tally::edges, slot(0));
        return holds_text(better);
      }() << " (no variant loses edges).\n";
    }
  }

  const Results& x;
  const RoadmapReproductionSpec& spec;
  const std::vector<CsvTable>& thesis;
  std::ostream& out;
  // Where each setting's thesis figures are: Table 4.5 has every polygon at d/75, 50 nodes, sd 0.1.
  const CsvTable& t45;
  const std::vector<std::pair<std::size_t, std::string>> per_polygon{{7, "P1"}, {8, "P2"}, {0, "P3"}, {9, "P4"}};
};

std::string comparison(const Results& x, const RoadmapReproductionSpec& spec, const std::vector<CsvTable>& thesis) {
  std::ostringstream out;
  // The thesis's conclusions are of its polygons alone: Table 4.6's body is left out of them.
  Results thesis_settings = x;
  thesis_settings.covered[kL20D75] = false;
  Chapter4Conclusions(thesis_settings, spec, thesis, out).write();
  out << "\nWhy the numbers differ from the thesis's is discussed in docs/reproductions.md.\n";
  return out.str();
}

}  // namespace

namespace {

// How many §5.2 variants a setting is measured with in a run (the thesis's rule alone but for
// the sampled backend's first improvement runs of the improvement settings).
std::size_t variants_of(const RoadmapReproductionSpec& spec, std::size_t s, int backend, int run) {
  const bool measured =
      run < spec.improvement_runs && backend == kSampled &&
      std::find(kImprovementSettings.begin(), kImprovementSettings.end(), s) != kImprovementSettings.end();
  return measured ? kVariants.size() : 1;
}

// One roadmap of setting s, backend b, variant v, method m in a run: its tally, and for the
// sampled backend each edge decided again by the exact one.
void add_roadmap(Results& x, const RoadmapReproductionSpec& spec, const Checker& checker,
                 const exact::ExactChecker& exact_checker, const Environment& environment, const GraspGraph& graph,
                 const std::string& key, std::size_t s, int b, std::size_t v, std::size_t m, int run) {
  RoadmapOptions o;
  o.nodes = kSettings[s].nodes, o.sd = kSettings[s].sd;
  o.connection = kMethods[m].connection, o.method = kMethods[m].method;
  o.regrasps = kVariants[v].regrasps, o.grasp_choice = kVariants[v].choice;
  o.threads = spec.graph.options.threads;
  // The same nodes for every setting, method and backend of this polygon, radius and run
  // (a 50-node roadmap's nodes are the first 50 of the 100-node one's).
  Rng rng = Rng::stream(spec.graph.seed, stream_key("chapter4/nodes/" + key));
  const Roadmap map = build_roadmap(checker, environment, graph, o, rng);
  Tally& tally = x.tallies[{s, static_cast<std::size_t>(b), v, m}];
  tally.add(map);
  if (b == kSampled) {
    const auto exact_motions = exact_checker.motion_validator(o.sd);
    for (const RoadmapEdge& e : map.edges) {
      bool collides = false, undecided = false;
      for (const PathStep& step :
           edge_steps(e, map.nodes[static_cast<std::size_t>(e.a)], map.nodes[static_cast<std::size_t>(e.b)], o)) {
        const Clearance c = step_clearance(*exact_motions, environment, graph, step, o.rotation).clearance;
        collides |= c == Clearance::collides, undecided |= c == Clearance::undecided;
      }
      tally.false_edges += collides, tally.undecided_edges += !collides && undecided;
    }
  }
  // The §5.2 table compares the variants on the same runs: the thesis's rule again.
  if (v == 0 && variants_of(spec, s, b, run) > 1)
    x.tallies[{s, static_cast<std::size_t>(b), kThesisOnImprovementRuns, m}].add(map);
}

// Every roadmap of the covered settings, both backends (the exact one for its first runs), all
// eight methods and the §5.2 variants, tallied.
Results run_roadmaps(const RoadmapReproductionSpec& spec, const Environment& environment,
                     const ProgressCallback& progress) {
  Results x;
  for (std::size_t s = 0; s < kSettings.size(); ++s)
    x.covered[s] = std::any_of(spec.polygons.begin(), spec.polygons.end(), [&](const StudyPolygon& p) {
      return p.name == kSettings[s].polygon && is_thesis_polygon(p.name, p.polygon);
    });
  // The (polygon, radius) groups: one set of grasps and one node stream per run serve them all.
  std::vector<std::pair<std::string, int>> groups;
  for (std::size_t s = 0; s < kSettings.size(); ++s)
    if (x.covered[s] &&
        std::find(groups.begin(), groups.end(), std::pair{kSettings[s].polygon, kSettings[s].radius}) == groups.end())
      groups.push_back({kSettings[s].polygon, kSettings[s].radius});
  std::int64_t total = 0, done = 0;
  for (int run = 0; run < spec.runs; ++run)
    for (std::size_t s = 0; s < kSettings.size(); ++s)
      if (x.covered[s])
        for (int b : {kSampled, kExact})
          if (b == kSampled || run < spec.exact_runs)
            total += static_cast<std::int64_t>(8 * variants_of(spec, s, b, run));

  GraspGraphOptions graph_options = spec.graph.options;
  graph_options.progress = {};
  for (int run = 0; run < spec.runs; ++run)
    for (const auto& group : groups) {
      const auto& [polygon, radius] = group;
      const auto named = std::find_if(spec.polygons.begin(), spec.polygons.end(),
                                      [&](const StudyPolygon& p) { return p.name == group.first; });
      const Problem problem(named->polygon, FingerRadius::relative(Rational(radius)));
      const sampled::SampledChecker sampled_checker(problem, 0.95);
      const exact::ExactChecker exact_checker(problem);
      const Checker* checkers[2] = {&sampled_checker, &exact_checker};
      const std::string key = polygon + "/" + std::to_string(radius) + "/" + std::to_string(run);
      // Grasps valid for the exact backend serve both backends (as in chapter 3).
      Rng grasp_rng = Rng::stream(spec.graph.seed, stream_key("chapter4/grasps/" + key));
      const GeneratedGrasps grasps =
          generate_valid_grasps(exact_checker, spec.graph.grasps, grasp_rng, spec.graph.max_attempts);
      for (int b : {kSampled, kExact}) {
        if (b == kExact && run >= spec.exact_runs) continue;
        const GraspGraph graph = build_grasp_graph(*checkers[b], grasps, graph_options);
        for (std::size_t s = 0; s < kSettings.size(); ++s) {
          if (!x.covered[s] || kSettings[s].polygon != polygon || kSettings[s].radius != radius) continue;
          for (std::size_t v = 0; v < variants_of(spec, s, b, run); ++v)
            for (std::size_t m = 0; m < 8; ++m) {
              add_roadmap(x, spec, *checkers[b], exact_checker, environment, graph, key, s, b, v, m, run);
              ++done;
              if (progress) progress(done, total, "roadmaps, run " + std::to_string(run + 1) + " " + polygon);
            }
        }
      }
    }
  return x;
}

// The thesis's Tables 4.1-4.5: each column's name in the thesis's CSV, its caption, the setting
// and the tally it shows.
const std::vector<std::vector<Column>>& table_columns() {
  static const std::vector<std::vector<Column>> columns{
      {{"sd_0.1_edges", "edges (sd 0.1)", kP3Sd01, &Tally::edges},
       {"sd_0.1_coll", "collisions (sd 0.1)", kP3Sd01, &Tally::collisions},
       {"sd_0.5_edges", "edges (sd 0.5)", kP3Sd05, &Tally::edges},
       {"sd_0.5_coll", "collisions (sd 0.5)", kP3Sd05, &Tally::collisions},
       {"sd_0.9_edges", "edges (sd 0.9)", kP3Sd09, &Tally::edges},
       {"sd_0.9_coll", "collisions (sd 0.9)", kP3Sd09, &Tally::collisions}},
      {{"r25_edges", "edges (d/25)", kP2R25, &Tally::edges},
       {"r25_no_regrasp", "not adjacent (d/25)", kP2R25, &Tally::not_adjacent},
       {"r75_edges", "edges (d/75)", kP2R75, &Tally::edges},
       {"r75_no_regrasp", "not adjacent (d/75)", kP2R75, &Tally::not_adjacent}},
      {{"n50_edges", "edges (50 nodes)", kP4N50, &Tally::edges},
       {"n50_percent", "% of pairs (50 nodes)", kP4N50, &Tally::edges, true},
       {"n100_edges", "edges (100 nodes)", kP4N100, &Tally::edges},
       {"n100_percent", "% of pairs (100 nodes)", kP4N100, &Tally::edges, true}},
      {{"n50_collisions", "collisions (50 nodes)", kP4N50, &Tally::collisions},
       {"n50_percent", "% of pairs (50 nodes)", kP4N50, &Tally::collisions, true},
       {"n100_collisions", "collisions (100 nodes)", kP4N100, &Tally::collisions},
       {"n100_percent", "% of pairs (100 nodes)", kP4N100, &Tally::collisions, true}},
      {{"P1", "P1 edges", kP1D75, &Tally::edges},
       {"P2", "P2 edges", kP2D75, &Tally::edges},
       {"P3", "P3 edges", kP3Sd01, &Tally::edges},
       {"P4", "P4 edges", kP4D75, &Tally::edges}}};
  return columns;
}

// Table 4.6 (not the thesis's): edges per method at Table 4.5's setting for P1-P4 and the L20,
// and the L20's connections refused by a collision, both backends; only columns of polygons run.
std::vector<Column> nonconvex_columns(const Results& x) {
  std::vector<Column> out;
  for (std::size_t s : {kP1D75, kP2D75, kP3Sd01, kP4D75, kL20D75})
    if (x.covered[s]) out.push_back({"", kSettings[s].polygon + " edges", s, &Tally::edges});
  out.push_back({"", "L20 collisions", kL20D75, &Tally::collisions});
  return out;
}

// One setting's sampled roadmaps (all runs, the thesis's rule), each edge decided again for
// every t, as a sentence.
std::string false_edges_text(const Results& x, std::size_t setting) {
  double edges = 0, false_edges = 0;
  for (const auto& [key, t] : x.tallies)
    if (key[0] == setting && key[1] == kSampled && key[2] == 0) edges += t.edges, false_edges += t.false_edges;
  return "Of its sampled roadmaps' " + fixed(edges, 0) + " edges (all runs, all methods), decided again for every t, " +
         fixed(false_edges, 0) + " pass through an obstacle between their samples.";
}

TextTable nonconvex_table(const Results& x, const std::vector<Column>& columns) {
  std::vector<std::string> header{"method"};
  for (const Column& c : columns) header.insert(header.end(), {c.label + ", sampled", "exact"});
  TextTable t(header, 1);
  for (std::size_t m = 0; m < kMethods.size(); ++m) {
    std::vector<std::string> row{kMethods[m].name};
    for (const Column& c : columns)
      for (int b : {kSampled, kExact}) row.push_back(cell(x.mean(c.setting, b, m, c.field)));
    t.row(row);
  }
  return t;
}

// Thesis §5.2 measured: edges per method with several regrasps per edge and the grasp chosen at
// a node's first connection.
TextTable improvements_table(const Results& x, const RoadmapReproductionSpec& spec) {
  std::vector<std::string> head52{"polygon", "variant"};
  for (const MethodRow& m : kMethods) head52.push_back(m.name);
  head52.insert(head52.end(), {"largest Mp", "largest Ms", "regrasps/edge Mp", "grasps changed Mp"});
  TextTable t52(head52, 2);
  if (spec.improvement_runs > 0)
    for (std::size_t s : kImprovementSettings) {
      if (!x.covered[s]) continue;
      for (std::size_t v = 0; v < kVariants.size(); ++v) {
        std::vector<std::string> row{kSettings[s].polygon, kVariants[v].name};
        const std::size_t at = slot(v);
        for (std::size_t m = 0; m < 8; ++m) row.push_back(cell(x.mean(s, kSampled, m, &Tally::edges, at)));
        const double e = x.mean(s, kSampled, kMp, &Tally::edges, at);
        row.insert(row.end(), {cell(x.mean(s, kSampled, kMp, &Tally::largest, at)),
                               cell(x.mean(s, kSampled, kMs, &Tally::largest, at)),
                               e > 0 ? fixed(x.mean(s, kSampled, kMp, &Tally::regrasps, at) / e) : std::string("-"),
                               cell(x.mean(s, kSampled, kMp, &Tally::changed, at), 1)});
        t52.row(row);
      }
    }
  return t52;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> reproduce_chapter4(const RoadmapReproductionSpec& spec,
                                                                    const ProgressCallback& progress) {
  const std::optional<Environment> environment = builtin_environment(spec.environment);
  if (!environment) throw InputError("environment: \"" + spec.environment + "\" is not a built-in workspace");
  const Results x = run_roadmaps(spec, *environment, progress);
  std::vector<CsvTable> thesis;
  for (const char* name : {"4_1", "4_2", "4_3", "4_4", "4_5"}) thesis.push_back(thesis_table(name));
  const std::vector<std::vector<Column>>& columns = table_columns();
  std::vector<TextTable> tables;
  for (std::size_t k = 0; k < columns.size(); ++k) tables.push_back(roadmap_table(x, thesis[k], columns[k]));
  const std::vector<std::string> captions{
      "Table 4.1: P3, d/75, 50 nodes: edges and connections refused by a collision, per sd",
      "Table 4.2: P2, 100 nodes, sd 0.1: edges and connections refused because the grasps are not adjacent",
      "Table 4.3: P4, d/25, sd 0.1: edges and their share of all node pairs (%)",
      "Table 4.4: P4, d/25, sd 0.1: connections refused by a collision and their share of all node pairs (%)",
      "Table 4.5: edges per polygon, d/75, 50 nodes, sd 0.1"};
  const TextTable t52 = improvements_table(x, spec);

  std::ostringstream report;
  report << "# Thesis Tables 4.1-4.5 reproduced with both backends\n\n"
         << "Made by " << program_text() << ".\n\n"
         << "Roadmaps in the built-in `" << spec.environment << "` workspace, " << spec.graph.grasps
         << " grasps per grasp graph (valid for the exact backend; sampled decisions at o = 0.95), neighbourhood: all "
            "pairs (the thesis's runs). Sampled: means over "
         << spec.runs << " runs; exact: " << exact_runs_text(spec)
         << ". All eight methods of a run share their nodes; "
            "seed "
         << spec.graph.seed << ". The thesis's polygons and workspace are not published: compare trends, not digits. "
         << "Collisions include undecided connections (none in a sampled run). What holds of the thesis's conclusions: "
            "[comparison_chapter4.md](comparison_chapter4.md).\n\n";
  std::vector<std::pair<std::string, std::string>> files;
  for (std::size_t k = 0; k < tables.size(); ++k) {
    const std::string name = "table_4_" + std::to_string(k + 1);
    report << "## " << captions[k] << "\n\n" << tables[k].markdown() << '\n';
    files.push_back({name + ".md", tables[k].markdown()});
    files.push_back({name + ".csv", roadmap_tidy_csv(x, &thesis[k], columns[k])});
  }
  if (x.covered[kL20D75]) {
    const std::vector<Column> columns46 = nonconvex_columns(x);
    const TextTable t46 = nonconvex_table(x, columns46);
    report << "## Table 4.6 (not in the thesis): a body that is not convex beside P1-P4: edges per method, d/75, 50 "
              "nodes, sd 0.1\n\n"
           << "The L20 (the L at P1's size, diameter 20) in the same workspace and setting as Table 4.5, its "
              "motions decided for a simple polygon (docs/model.md §11); the thesis has no such table. "
           << false_edges_text(x, kL20D75) << "\n\n"
           << t46.markdown() << '\n';
    files.push_back({"table_4_6.md", t46.markdown()});
    files.push_back({"table_4_6.csv", roadmap_tidy_csv(x, nullptr, columns46)});
  }
  if (t52.rows()) {
    report << "## Thesis §5.2 measured: edges per method (sampled, the first " << spec.improvement_runs
           << " runs), with several regrasps per edge and the grasp chosen at a node's first connection (d/75, 50 "
              "nodes, sd 0.1)\n\n"
           << t52.markdown();
    files.push_back({"table_5_2.md", t52.markdown()});
    files.push_back({"table_5_2.csv", t52.csv()});
  }
  files.push_back({"chapter4.md", report.str()});
  files.push_back({"comparison_chapter4.md", comparison(x, spec, thesis)});
  return files;
}

}  // namespace regrasp::experiments
