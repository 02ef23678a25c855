// The scorecard of another program's answers to a conformance suite (conformance_score.hpp,
// docs/conformance.md).
#include "regrasp/experiments/conformance_score.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "regrasp/io/json_input.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

// The verdict answered for each case id ("" for one that is not a verdict, or a case answered
// twice), with the lines and ids that could not be scored put in `score`.
std::map<std::string, std::string> answered_verdicts(const std::vector<ConformanceCase>& suite,
                                                     const std::vector<std::string>& answers,
                                                     const ConformanceSubset& subset, ConformanceScore& score) {
  std::map<std::string, bool> scored;  // every case id: whether the subset holds it
  for (const ConformanceCase& c : suite) scored[c.query["id"].get<std::string>()] = subset.holds(c);
  std::map<std::string, std::string> verdict;
  std::set<std::string> repeated;
  for (std::size_t n = 0; n < answers.size(); ++n) {
    const std::string& line = answers[n];
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    json a;
    try {
      a = parse_json(line, "line " + std::to_string(n + 1));
    } catch (const InputError&) {
      score.malformed_lines.push_back(static_cast<std::int64_t>(n + 1));
      continue;
    }
    if (!a.is_object() || !a.contains("id") || !a["id"].is_string()) {
      score.malformed_lines.push_back(static_cast<std::int64_t>(n + 1));
      continue;
    }
    const std::string id = a["id"].get<std::string>();
    const auto known = scored.find(id);
    if (known == scored.end()) {
      score.unknown_ids.push_back(id);
      continue;
    }
    if (!known->second) {
      ++score.outside_subset;
      continue;
    }
    const json v = a.value("verdict", json());
    const std::string said =
        v.is_string() && (v == "valid" || v == "invalid" || v == "degenerate") ? v.get<std::string>() : "";
    // An id answered twice is a conflict, whatever the answers: its case counts as malformed.
    if (!verdict.emplace(id, said).second && repeated.insert(id).second) score.repeated_ids.push_back(id);
  }
  for (const std::string& id : repeated) verdict[id] = "";
  return verdict;
}

// What became of a case: agreed, missing, malformed, undecided, a false accept or reject.
std::string outcome(const std::map<std::string, std::string>& verdict, const std::string& id,
                    const std::string& expected) {
  const auto it = verdict.find(id);
  if (it == verdict.end()) return "missing";
  if (it->second.empty()) return "malformed";
  if (it->second == expected) return "agreed";
  if (it->second == "degenerate") return "undecided";
  return it->second == "valid" ? "false accept" : "false reject";
}

int ConformanceScore::Counts::*counter(const std::string& kind) {
  return kind == "agreed"         ? &ConformanceScore::Counts::agreed
         : kind == "missing"      ? &ConformanceScore::Counts::missing
         : kind == "malformed"    ? &ConformanceScore::Counts::malformed
         : kind == "undecided"    ? &ConformanceScore::Counts::undecided
         : kind == "false accept" ? &ConformanceScore::Counts::false_accepts
                                  : &ConformanceScore::Counts::false_rejects;
}

}  // namespace

ConformanceScore score_conformance(const std::vector<ConformanceCase>& suite, const std::vector<std::string>& answers,
                                   const ConformanceSubset& subset) {
  ConformanceScore score;
  const std::map<std::string, std::string> verdict = answered_verdicts(suite, answers, subset, score);
  std::vector<ConformanceScore::Disagreement> accepts, rejects, others;
  for (const ConformanceCase& c : suite) {
    if (!subset.holds(c)) continue;
    const std::string id = c.query["id"].get<std::string>(), expected = c.answer["verdict"].get<std::string>();
    const std::string query_kind = conformance_kind(c.query), kind = outcome(verdict, id, expected);
    for (ConformanceScore::Counts* counts : {&score.by_category[c.category], &score.by_kind[query_kind], &score.total})
      ++counts->cases, ++(counts->*counter(kind));
    if (kind == "agreed") continue;
    const auto it = verdict.find(id);
    ConformanceScore::Disagreement d{
        id, c.category, query_kind, kind, expected, it == verdict.end() ? "" : it->second, c.query.dump()};
    auto& list = kind == "missing"        ? score.missing
                 : kind == "false accept" ? accepts
                 : kind == "false reject" ? rejects
                                          : others;
    list.push_back(std::move(d));
  }
  for (auto* list : {&accepts, &rejects, &others}) score.worst.insert(score.worst.end(), list->begin(), list->end());
  return score;
}

namespace {

template <class Items>
std::string first_twenty(const Items& items) {
  std::string out;
  for (std::size_t k = 0; k < items.size() && k < 20; ++k) {
    std::ostringstream one;
    one << items[k];
    out += (k ? ", " : "") + one.str();
  }
  return out + (items.size() > 20 ? ", …" : "");
}

// The answer lines that were not scored, if any (ConformanceScore's three lists), and the
// answers to cases outside the subset.
std::string unscored_markdown(const ConformanceScore& score) {
  std::ostringstream out;
  if (!score.malformed_lines.empty() || !score.unknown_ids.empty() || !score.repeated_ids.empty()) {
    out << "\nAnswer lines not scored:\n\n";
    if (!score.malformed_lines.empty())
      out << "- " << score.malformed_lines.size() << " not an answer (not JSON the strict reader takes, or no string "
          << "\"id\"): lines " << first_twenty(score.malformed_lines) << "\n";
    if (!score.unknown_ids.empty())
      out << "- " << score.unknown_ids.size() << " for no case of the suite: " << first_twenty(score.unknown_ids)
          << "\n";
    if (!score.repeated_ids.empty())
      out << "- " << score.repeated_ids.size()
          << " cases answered more than once (counted malformed): " << first_twenty(score.repeated_ids) << "\n";
  }
  if (score.outside_subset > 0)
    out << "\n" << score.outside_subset << " answers to cases outside the subset scored were left aside.\n";
  return out.str();
}

std::string summary_markdown(const ConformanceScore& score) {
  if (score.all_agree()) return "Every verdict agrees with the oracle's.\n\n";
  const ConformanceScore::Counts& t = score.total;
  std::ostringstream out;
  out << "Of " << t.cases << " cases, " << t.agreed << " agree with the oracle and "
      << t.false_accepts + t.false_rejects + t.undecided + t.malformed << " disagree (" << t.false_accepts
      << " false accepts, " << t.false_rejects << " false rejects, " << t.undecided << " undecided, " << t.malformed
      << " malformed)" << (t.missing > 0 ? "; " + std::to_string(t.missing) + " have no answer" : std::string())
      << ".\n\n";
  return out.str();
}

std::string counts_markdown(const ConformanceScore& score) {
  std::ostringstream out;
  auto header = [&](const char* first) {
    out << "| " << first << " | cases | agreed | false accepts | false rejects | undecided | missing | malformed |\n"
        << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  };
  auto row = [&](const std::string& name, const ConformanceScore::Counts& c) {
    out << "| " << name << " | " << c.cases << " | " << c.agreed << " | " << c.false_accepts << " | " << c.false_rejects
        << " | " << c.undecided << " | " << c.missing << " | " << c.malformed << " |\n";
  };
  header("category");
  for (const auto& [name, what] : conformance_categories())
    if (auto it = score.by_category.find(name); it != score.by_category.end()) row(name, it->second);
  row("**all**", score.total);
  out << "\n";
  header("kind");
  for (const std::string& kind : conformance_kinds())
    if (auto it = score.by_kind.find(kind); it != score.by_kind.end()) row(kind, it->second);
  return out.str();
}

// Each listed disagreement labelled, its query a line of its own to copy.
std::string disagreements_markdown(const ConformanceScore& score, int worst) {
  if (score.worst.empty()) return "";
  const std::size_t shown = std::min<std::size_t>(score.worst.size(), static_cast<std::size_t>(std::max(worst, 0)));
  std::ostringstream out;
  out << "\nA false accept calls valid what is not; a false reject the converse. The first " << shown << " of "
      << score.worst.size()
      << " disagreements, false accepts first, each with its query as a line for `regrasp check` (`regrasp explain` "
         "takes it as it is, at the witness's instant):\n\n";
  auto said = [](const std::string& v) { return v.empty() ? std::string("no verdict") : "`" + v + "`"; };
  for (std::size_t k = 0; k < shown; ++k) {
    const ConformanceScore::Disagreement& d = score.worst[k];
    out << (k ? "\n" : "") << k + 1 << ". **" << d.kind << "** in `" << d.category << "` (" << d.query_kind
        << "): answered " << said(d.answered) << ", expected " << said(d.expected) << "\n\n   ```\n   " << d.line
        << "\n   ```\n";
  }
  return out.str();
}

std::string missing_markdown(const ConformanceScore& score) {
  if (score.missing.empty()) return "";
  std::map<std::string, int> by_kind;
  std::vector<std::string> ids;
  for (const auto& d : score.missing) ++by_kind[d.query_kind], ids.push_back("`" + d.id + "`");
  std::ostringstream out;
  out << "\n" << score.missing.size() << " cases have no answer (";
  bool first = true;
  for (const std::string& kind : conformance_kinds())
    if (by_kind.count(kind)) out << (first ? "" : ", ") << kind << ": " << by_kind[kind], first = false;
  out << "; `--kinds` scores a part of the suite): " << first_twenty(ids) << "\n";
  return out.str();
}

json counts_json(const ConformanceScore::Counts& c) {
  return {{"cases", c.cases},
          {"agreed", c.agreed},
          {"false_accepts", c.false_accepts},
          {"false_rejects", c.false_rejects},
          {"undecided", c.undecided},
          {"missing", c.missing},
          {"malformed", c.malformed}};
}

}  // namespace

std::string scorecard_markdown(const ConformanceScore& score, int worst) {
  return "# Conformance scorecard\n\n" + summary_markdown(score) + counts_markdown(score) +
         disagreements_markdown(score, worst) + missing_markdown(score) + unscored_markdown(score);
}

json scorecard_json(const ConformanceScore& score) {
  json by_category = json::object(), by_kind = json::object();
  for (const auto& [name, c] : score.by_category) by_category[name] = counts_json(c);
  for (const auto& [name, c] : score.by_kind) by_kind[name] = counts_json(c);
  json worst = json::array(), missing = json::array();
  for (const auto& d : score.worst)
    worst.push_back({{"id", d.id},
                     {"category", d.category},
                     {"query_kind", d.query_kind},
                     {"kind", d.kind},
                     {"expected", d.expected},
                     {"answered", d.answered},
                     {"query", json::parse(d.line)}});
  for (const auto& d : score.missing)
    missing.push_back({{"id", d.id}, {"category", d.category}, {"query_kind", d.query_kind}});
  return {{"all_agree", score.all_agree()},
          {"total", counts_json(score.total)},
          {"categories", by_category},
          {"kinds", by_kind},
          {"disagreements", worst},
          {"missing", missing},
          {"malformed_lines", score.malformed_lines},
          {"unknown_ids", score.unknown_ids},
          {"repeated_ids", score.repeated_ids},
          {"outside_subset", score.outside_subset}};
}

}  // namespace regrasp
